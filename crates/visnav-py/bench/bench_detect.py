#!/usr/bin/env python3
"""What `visnav.aruco.detect` costs from Python on 640x480 frames, against the bare Rust call
and against OpenCV's ArucoDetector, all on the same pixels.

    python3 crates/visnav-py/bench/bench_detect.py [--rounds N] [--markdown] [--json]

Run it with the interpreter of a virtual environment that has the built wheel, numpy and
opencv-contrib-python-headless installed (see the package README). It times, per image:

- **Python**: `Detector.detect(image)` called from Python (a reused detector, the GIL released
  inside; what a video loop calls), and the module function `visnav.aruco.detect(image)`.
- **Rust, in process**: `visnav._visnav.aruco._time_rust_detect`, the same `Detector::detect_into`
  timed in Rust inside this process on the same NumPy buffer (no Python in the loop).
- **Rust, peer_fiducial**: visnav-detect's `peer_fiducial` example (release), the program the
  fiducial table of BENCHMARKS.md comes from, as a separate process on the same file.
- **OpenCV**: `cv2.aruco.ArucoDetector.detectMarkers` in this process, one thread
  (`cv2.setNumThreads(1)`), no corner refinement.

Each is the median of single calls over at least 0.4 s and 101 calls; the rounds interleave
the methods, and the best round's median is kept (the machine is shared and noisy). The
overhead is Python's median over the in-process Rust median, minus one.
"""
import argparse
import json
import os
import platform
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

import cv2
import numpy as np

import visnav
from visnav._visnav import aruco as native

ROOT = Path(__file__).resolve().parents[3]
REALDATA = ROOT.parent / "shared" / "realdata"
DICT = "DICT_6X6_250"


def median_ns(fn, budget_s=0.4, min_calls=101, warmup=20):
    for _ in range(warmup):
        fn()
    samples = []
    start = time.perf_counter()
    while time.perf_counter() - start < budget_s or len(samples) < min_calls:
        t = time.perf_counter_ns()
        fn()
        samples.append(time.perf_counter_ns() - t)
    samples.sort()
    return samples[len(samples) // 2]


def target_dir():
    return Path(os.environ.get("CARGO_TARGET_DIR") or ROOT / "target")


def peer_fiducial():
    """Builds (if needed) and returns visnav-detect's peer_fiducial example (release)."""
    subprocess.run(["cargo", "build", "--release", "-q", "-p", "visnav-detect", "--example",
                    "peer_fiducial"], cwd=ROOT, check=True)
    return target_dir() / "release" / "examples" / "peer_fiducial"


def images(exe, tmp):
    """The simulated follow frame and the empty frame that BENCHMARKS.md's fiducial table
    uses, and the ArUco tutorial photo (640x480, 6 markers)."""
    subprocess.run([str(exe), "--write-sim", tmp], check=True)
    return [Path(tmp) / "sim_follow.png", Path(tmp) / "sim_empty.png",
            REALDATA / "opencv_contrib_aruco_tutorial/images/singlemarkersoriginal.jpg"]


def rust_peer_ns(exe, path):
    out = subprocess.run([str(exe), str(path), DICT], check=True, capture_output=True,
                         text=True)
    return json.loads(out.stdout)["ns_median"]


def rust_in_process_ns(grey):
    best = None
    for _ in range(3):
        times = sorted(native._time_rust_detect(grey, DICT, 301, 20))
        m = times[len(times) // 2]
        best = m if best is None else min(best, m)
    return best


def threads_speedup(grey, seconds=1.0):
    """Detections per second with two Python threads (one detector each) over one thread:
    about 2 when the GIL is released and two cores are free."""
    def rate(n):
        counts = [0] * n
        stop = time.perf_counter() + seconds

        def work(i):
            det = visnav.aruco.Detector(DICT)
            while time.perf_counter() < stop:
                det.detect(grey)
                counts[i] += 1

        ts = [threading.Thread(target=work, args=(i,)) for i in range(n)]
        for t in ts:
            t.start()
        for t in ts:
            t.join()
        return sum(counts) / seconds

    return rate(2) / rate(1)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--markdown", action="store_true", help="print BENCHMARKS.md's table")
    ap.add_argument("--json", action="store_true", help="print the figures as JSON")
    args = ap.parse_args()
    cv2.setNumThreads(1)
    exe = peer_fiducial()
    ocv = cv2.aruco.ArucoDetector(cv2.aruco.getPredefinedDictionary(cv2.aruco.DICT_6X6_250))
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for path in images(exe, tmp):
            grey = visnav.image.load_gray(path)  # the pixels peer_fiducial reads
            assert grey.shape == (480, 640), grey.shape
            det = visnav.aruco.Detector(DICT)
            found = len(det.detect(grey)[1])
            ocv_found = len(ocv.detectMarkers(grey)[1])
            best = {}
            for _ in range(args.rounds):
                round_ = {
                    "python_detector_ns": median_ns(lambda: det.detect(grey)),
                    "python_function_ns": median_ns(lambda: visnav.aruco.detect(grey, DICT)),
                    "rust_in_process_ns": rust_in_process_ns(grey),
                    "rust_peer_ns": rust_peer_ns(exe, path),
                    "opencv_ns": median_ns(lambda: ocv.detectMarkers(grey)),
                }
                for k, v in round_.items():
                    best[k] = min(best.get(k, v), v)
            row = {"image": path.name, "found": found, "opencv_found": ocv_found, **best}
            row["overhead"] = best["python_detector_ns"] / best["rust_in_process_ns"] - 1
            row["overhead_vs_peer"] = best["python_detector_ns"] / best["rust_peer_ns"] - 1
            row["ratio_opencv"] = best["python_detector_ns"] / best["opencv_ns"]
            rows.append(row)
        speedup = threads_speedup(visnav.image.load_gray(images(exe, tmp)[0]))
    machine = {
        "python": platform.python_version(),
        "numpy": np.__version__,
        "opencv": cv2.__version__,
        "visnav": visnav.__version__,
        "cpus": os.cpu_count(),
        "load": os.getloadavg()[0],
        "two_thread_speedup": speedup,
    }
    if args.json:
        print(json.dumps({"machine": machine, "rows": rows}, indent=1))
        return
    ms = lambda ns: f"{ns / 1e6:.3f} ms"
    print(f"Python {machine['python']}, numpy {machine['numpy']}, OpenCV {machine['opencv']} "
          f"(one thread); load average {machine['load']:.2f}; two Python threads run "
          f"{speedup:.2f}x the detections of one (the GIL is released).\n")
    if args.markdown:
        print("| image (640x480) | found | Python `Detector.detect` | Python `aruco.detect` | "
              "Rust in process | Rust `peer_fiducial` | overhead vs Rust | OpenCV "
              "ArucoDetector | ratio (Python/OpenCV) |")
        print("|---|---|---:|---:|---:|---:|---:|---:|---:|")
        for r in rows:
            print(f"| {r['image']} | {r['found']} / {r['opencv_found']} | "
                  f"{ms(r['python_detector_ns'])} | {ms(r['python_function_ns'])} | "
                  f"{ms(r['rust_in_process_ns'])} | {ms(r['rust_peer_ns'])} | "
                  f"{100 * r['overhead']:+.1f} % | {ms(r['opencv_ns'])} | "
                  f"{r['ratio_opencv']:.2f} |")
        return
    for r in rows:
        print(f"{r['image']:28} found {r['found']}/{r['opencv_found']}  "
              f"py {ms(r['python_detector_ns'])}  fn {ms(r['python_function_ns'])}  "
              f"rust {ms(r['rust_in_process_ns'])}  peer {ms(r['rust_peer_ns'])}  "
              f"overhead {100 * r['overhead']:+.1f} %  cv2 {ms(r['opencv_ns'])}  "
              f"ratio {r['ratio_opencv']:.2f}")


if __name__ == "__main__":
    sys.exit(main())
