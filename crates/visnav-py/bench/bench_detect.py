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

It also checks that detection releases the GIL: how fast a pure-Python loop runs while
another thread detects markers, beside the same loop while another thread sleeps (GIL
released) and while one runs a backtracking regular expression (GIL held).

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


def binding_cost_ns():
    """The fixed cost of one call through Python: `Detector.detect` on a blank 32x32 frame
    (the detector finds nothing in microseconds) minus the Rust call on the same frame."""
    tiny = np.full((32, 32), 255, np.uint8)
    det = visnav.aruco.Detector(DICT)
    costs = []
    for _ in range(5):
        py = median_ns(lambda: det.detect(tiny), budget_s=0.2, min_calls=1001)
        times = sorted(native._time_rust_detect(tiny, DICT, 1001, 100))
        costs.append((py, times[len(times) // 2]))
    return min(costs)


def gil_fractions(grey):
    """How much of its solo speed a pure-Python loop keeps while another thread runs: ten
    detections in a large frame (the 640x480 frame tiled 6x6), against two references on
    the same machine at the same moment: `time.sleep` (releases the GIL, uses no CPU) and a
    backtracking regular expression (holds the GIL throughout). Near the sleep's figure means
    the detector releases the GIL; near 0 would mean it holds it."""
    import re
    big = np.tile(grey, (6, 6))
    det = visnav.aruco.Detector(DICT)
    det.detect(big)

    def spin(seconds):
        n, stop = 0, time.perf_counter() + seconds
        while time.perf_counter() < stop:
            n += 1
        return n

    def kept(work):
        solo = spin(0.5) / 0.5
        worker = threading.Thread(target=work)
        n, t0 = 0, time.perf_counter()
        worker.start()
        while worker.is_alive():
            n += 1
            time.perf_counter()
        during = n / (time.perf_counter() - t0)
        worker.join()
        return during / solo

    return {
        "detect": kept(lambda: [det.detect(big) for _ in range(10)]),
        "sleep": kept(lambda: time.sleep(0.5)),
        "regex_holding_gil": kept(lambda: re.match(r"(a+)+$", "a" * 24 + "b")),
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--rounds", type=int, default=5)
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
        gil = gil_fractions(visnav.image.load_gray(images(exe, tmp)[0]))
        tiny_py, tiny_rust = binding_cost_ns()
    machine = {
        "python": platform.python_version(),
        "numpy": np.__version__,
        "opencv": cv2.__version__,
        "visnav": visnav.__version__,
        "cpus": os.cpu_count(),
        "load": os.getloadavg()[0],
        "python_speed_kept": gil,
        "tiny_python_ns": tiny_py,
        "tiny_rust_ns": tiny_rust,
    }
    if args.json:
        print(json.dumps({"machine": machine, "rows": rows}, indent=1))
        return
    ms = lambda ns: f"{ns / 1e6:.3f} ms"
    print(f"Python {machine['python']}, numpy {machine['numpy']}, OpenCV {machine['opencv']} "
          f"(one thread); load average {machine['load']:.2f}.\n\nA pure-Python loop kept "
          f"{100 * gil['detect']:.0f} % of its speed while another thread detected markers, "
          f"{100 * gil['sleep']:.0f} % while another slept (GIL released) and "
          f"{100 * gil['regex_holding_gil']:.1f} % while another ran a regular expression "
          f"(GIL held).\n\nThe fixed cost of a call through Python (a blank 32x32 frame): "
          f"{tiny_py / 1e3:.2f} us from Python against {tiny_rust / 1e3:.2f} us in Rust, "
          f"{(tiny_py - tiny_rust) / 1e3:.2f} us a call.\n")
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
