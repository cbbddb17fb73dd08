#!/usr/bin/env python3
"""Peak resident memory of `visnav demo` and of each detector on a 1920x1080 frame, VisNav
against OpenCV (and AprilTag 3 for tags), one fresh process per figure.

Run from the repository root:

    python3 tools/peer/peer_memory.py [--keep DIR] [--skip-demo]

Builds `cargo build --release -p visnav-detect --example peak_memory` and `cargo build
--release -p visnav`, writes the 1920x1080 frames (the simulator's lander on/off pair and dock
IR frame from the example; three photos from ../shared/realdata scaled to 1080 rows with
bicubic interpolation and padded to 1920 columns with grey 128: OpenCV's ArUco tutorial photo
choriginal.jpg, 17 DICT_6X6_250 markers; AprilTag 3's test photo 34085369442, tag36h11; OpenCV's
chessboard left01.jpg, 9x6 inner corners), then runs each job in a process of its own and reads
that process's peak resident set when it exits (GNU time's `%M`, the child's `ru_maxrss`; see
measure() for why not this interpreter's own `os.wait4`):

- VisNav: the `peak_memory` example decodes the PNG(s) and runs the detector once.
- OpenCV / AprilTag 3: this script again (`--child`), in a fresh interpreter that imports cv2
  (and pupil_apriltags), decodes the same PNG(s) with cv2.imread and runs the detector once.
- Each side's baseline: the same process decoding the same PNG(s) and running no detector. The
  table gives the whole process's peak and, in brackets, its excess over that baseline (what the
  detector added to the peak; nothing else is subtracted).
- `visnav demo`: `target/release/visnav demo`, the whole run (the lander experiment and the
  traverse in one process on simulated time), its peak and its wall time.

Prints a markdown table; exits 1 when any figure could not be measured (its cell says why).
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time

import peer_common

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
REAL = os.path.join(ROOT, "..", "shared", "realdata")
W, H = 1920, 1080
PHOTOS = {
    "aruco.png": "opencv_contrib_aruco_tutorial/images/choriginal.jpg",
    "apriltag.png": "apriltag3_test_data/34085369442_304b6bafd9_c.jpg",
    "chessboard.png": "opencv_stereo_chessboard_9x6/left01.jpg",
}
# (label, job, files; the OpenCV and AprilTag 3 jobs, None where that peer has no such detector)
ROWS = [
    ("square fiducials, DICT_6X6_250 (ArUco tutorial photo)", "aruco", ["aruco.png"],
     "aruco", None),
    ("square fiducials, tag36h11 (AprilTag 3 test photo)", "apriltag", ["apriltag.png"],
     "apriltag", "apriltag"),
    ("LED on/off pair, differential (lander)", "led-pair", ["lander_on.png", "lander_off.png"],
     "led-pair", None),
    ("IR blobs (dock)", "ir", ["dock_ir.png"], "ir", None),
    ("chessboard 9x6, sub-pixel corners", "chessboard", ["chessboard.png"], "chessboard", None),
]


def child(lib, job, files, threshold):
    """One job in this fresh interpreter; prints `{"found"}`."""
    import cv2
    cv2.setNumThreads(1)
    if lib == "apriltag3":
        import pupil_apriltags
    imgs = [cv2.imread(f, cv2.IMREAD_GRAYSCALE) for f in files]
    if any(i is None for i in imgs):
        sys.exit(f"cannot read {files}")
    found = 0
    if job == "load":
        pass
    elif lib == "apriltag3" and job == "apriltag":
        det = pupil_apriltags.Detector(families="tag36h11", nthreads=1, quad_decimate=1.0)
        found = len(det.detect(imgs[0]))
    elif job in ("aruco", "apriltag"):
        name = "DICT_6X6_250" if job == "aruco" else "DICT_APRILTAG_36h11"
        det = cv2.aruco.ArucoDetector(cv2.aruco.getPredefinedDictionary(getattr(cv2.aruco, name)),
                                      cv2.aruco.DetectorParameters())
        _, ids, _ = det.detectMarkers(imgs[0])
        found = 0 if ids is None else len(ids)
    elif job in ("led-pair", "ir"):
        # As tools/peer/peer_led.py: VisNav's threshold, absdiff + threshold +
        # connectedComponentsWithStats (8-connected).
        src = cv2.absdiff(imgs[0], imgs[1]) if job == "led-pair" else imgs[0]
        _, binary = cv2.threshold(src, threshold - 1, 255, cv2.THRESH_BINARY)
        n, _, _, _ = cv2.connectedComponentsWithStats(binary, connectivity=8)
        found = n - 1
    elif job == "chessboard":
        # As tools/peer/peer_calib.py.
        ok, c = cv2.findChessboardCorners(
            imgs[0], (9, 6), flags=cv2.CALIB_CB_ADAPTIVE_THRESH | cv2.CALIB_CB_NORMALIZE_IMAGE)
        if ok:
            crit = (cv2.TERM_CRITERIA_EPS + cv2.TERM_CRITERIA_MAX_ITER, 30, 0.01)
            found = len(cv2.cornerSubPix(imgs[0], c, (11, 11), (-1, -1), crit))
    else:
        sys.exit(f"unknown job {lib} {job}")
    print(json.dumps({"found": found}))


class Measured:
    """A child's peak resident memory (KiB), its JSON output and wall time, or why not."""

    def __init__(self, kib=None, out=None, wall_s=None, error=None):
        self.kib, self.out, self.wall_s, self.error = kib, out, wall_s, error


TIME = "/usr/bin/time"


def measure(argv, work):
    """Runs argv alone under GNU time and reads its peak resident set when it exits.

    Not `os.wait4` on a child of this process: Linux carries a process's peak over `exec`, so a
    child forked from this interpreter (cv2 imported, about 60 MiB) would report at least this
    interpreter's size. GNU time's own image, from which it forks the job, is about 1 MiB, under
    every figure here."""
    out_path, err_path = os.path.join(work, "child.out"), os.path.join(work, "child.err")
    rusage_path = os.path.join(work, "child.rusage")
    with open(out_path, "w") as out, open(err_path, "w") as err:
        t0 = time.perf_counter()
        rc = subprocess.run([TIME, "-f", "%M", "-o", rusage_path, "--"] + argv, stdout=out,
                            stderr=err, cwd=ROOT).returncode
        wall = time.perf_counter() - t0
    text = read(out_path)
    if rc != 0:
        tail = read(err_path).strip().splitlines()[-3:]
        sys.stderr.write(f"peer_memory: {' '.join(argv)} failed ({rc}): {tail}\n")
        return Measured(error=f"failed (exit {rc})")
    try:
        kib = int(read(rusage_path).split()[-1])  # %M: KiB
    except (OSError, ValueError, IndexError):
        return Measured(error="no figure from GNU time")
    lines = text.strip().splitlines()
    try:
        out = json.loads(lines[-1]) if lines and lines[-1].startswith("{") else {}
    except json.JSONDecodeError:
        out = {}
    return Measured(kib=kib, out=out, wall_s=wall)


def read(path):
    with open(path) as f:
        return f.read()


def mib(kib):
    return f"{kib / 1024:.1f}"


def cell(m, base):
    if m is None:
        return "-"
    if m.error:
        return m.error
    if base is None or base.error:
        return f"{mib(m.kib)} (baseline {base.error if base else 'missing'})"
    d = (m.kib - base.kib) / 1024
    return f"{mib(m.kib)} ({d:+.1f})"


def write_frames(exe, d):
    import cv2
    subprocess.run([exe, "write", d], check=True)
    for name, rel in PHOTOS.items():
        img = cv2.imread(os.path.join(REAL, rel), cv2.IMREAD_GRAYSCALE)
        if img is None:
            sys.exit(f"peer_memory: cannot read {rel} under {REAL}")
        s = min(H / img.shape[0], W / img.shape[1])
        w, h = round(img.shape[1] * s), round(img.shape[0] * s)
        big = cv2.resize(img, (w, h), interpolation=cv2.INTER_CUBIC)
        top, left = (H - h) // 2, (W - w) // 2
        big = cv2.copyMakeBorder(big, top, H - h - top, left, W - w - left, cv2.BORDER_CONSTANT,
                                 value=128)
        cv2.imwrite(os.path.join(d, name), big)
    for name in ["lander_on.png", "lander_off.png", "dock_ir.png", *PHOTOS]:
        img = cv2.imread(os.path.join(d, name), cv2.IMREAD_GRAYSCALE)
        if img is None or img.shape != (H, W):
            sys.exit(f"peer_memory: {name} is not {W}x{H}")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--keep", help="write the frames here instead of a temporary directory")
    ap.add_argument("--skip-demo", action="store_true", help="do not build or run `visnav demo`")
    ap.add_argument("--child", nargs="+", metavar="ARG", help=argparse.SUPPRESS)
    ap.add_argument("--threshold", type=int, default=0, help=argparse.SUPPRESS)
    a = ap.parse_args()
    if a.child:
        lib, job, *files = a.child
        child(lib, job, files, a.threshold)
        return
    if not os.access(TIME, os.X_OK):
        sys.exit(f"peer_memory: needs GNU time at {TIME} (Debian: apt-get install time)")
    import cv2
    target = peer_common.target_dir(ROOT)
    cargo = ["cargo", "build", "--release", "-q"]
    subprocess.run(cargo + ["-p", "visnav-detect", "--example", "peak_memory"], cwd=ROOT,
                   check=True)
    exe = os.path.join(target, "release", "examples", "peak_memory")
    d = a.keep or tempfile.mkdtemp(prefix="visnav-peer-memory-")
    os.makedirs(d, exist_ok=True)
    write_frames(exe, d)
    work = tempfile.mkdtemp(prefix="visnav-peer-memory-run-")
    py = [sys.executable, os.path.abspath(__file__), "--child"]

    def visnav(job, files):
        return measure([exe, job] + [os.path.join(d, f) for f in files], work)

    def peer(lib, job, files, threshold=0):
        return measure(py + [lib, job] + [os.path.join(d, f) for f in files]
                       + ["--threshold", str(threshold)], work)

    failed = False
    body = []
    baselines = {"visnav": [], "opencv": [], "apriltag3": []}
    for label, job, files, cv_job, at_job in ROWS:
        vb, v = visnav("load", files), visnav(job, files)
        threshold = (v.out or {}).get("threshold", 0)
        if cv_job in ("led-pair", "ir") and not threshold:
            ob, o = None, Measured(error="no VisNav threshold")
        else:
            ob, o = peer("opencv", "load", files), peer("opencv", cv_job, files, threshold)
        ab = peer("apriltag3", "load", files) if at_job else None
        at = peer("apriltag3", at_job, files) if at_job else None
        for side, m in (("visnav", vb), ("opencv", ob), ("apriltag3", ab)):
            if m is not None and not m.error:
                baselines[side].append((len(files), m.kib))
        found = [str((m.out or {}).get("found", "?")) if m and not m.error else "-"
                 for m in (v, o, at) if m is not None]
        failed |= any(m is not None and m.error for m in (vb, v, ob, o, ab, at))
        body.append(f"| {label} | {cell(v, vb)} | {cell(o, ob)} | {cell(at, ab)} | "
                    f"{' / '.join(found)} |")

    def span(side):
        parts = []
        for n, what in ((1, "one frame"), (2, "the pair")):
            vals = [k for c, k in baselines[side] if c == n]
            if vals:
                lo, hi = mib(min(vals)), mib(max(vals))
                parts.append(f"{lo if lo == hi else lo + '-' + hi} ({what})")
        return ", ".join(parts) or "-"

    bare = measure([sys.executable, "-c", "pass"], work)
    bare_txt = bare.error or f"{mib(bare.kib)} MiB"
    demo_row = "| `visnav demo` (whole run, one process) | not run (--skip-demo) | | | |"
    if not a.skip_demo:
        subprocess.run(cargo + ["-p", "visnav"], cwd=ROOT, check=True)
        m = measure([os.path.join(target, "release", "visnav"), "demo"], work)
        failed |= bool(m.error)
        demo = m.error or f"{mib(m.kib)}"
        wall = f"{m.wall_s:.1f} s wall" if not m.error else ""
        demo_row = f"| `visnav demo` (whole run, one process) | {demo} | | | {wall} |"

    try:
        from importlib.metadata import version
        at3 = f"pupil-apriltags {version('pupil-apriltags')}"
    except Exception:  # noqa: BLE001 - the version is only reported
        at3 = "pupil-apriltags (version unknown)"
    py_ver = ".".join(map(str, sys.version_info[:3]))
    print(f"Peak resident memory in MiB (GNU time's `%M`, one fresh process per figure), frames "
          f"1920x1080 grey; in brackets the excess over the same process decoding the same "
          f"frame(s) without detecting. OpenCV {cv2.__version__} and {at3} (quad_decimate 1, one "
          f"thread) run in Python {py_ver} (the interpreter alone: {bare_txt}); VisNav in the "
          "`peak_memory` example (release).\n")
    print("| job | VisNav | OpenCV | AprilTag 3 | found (VisNav / OpenCV / AprilTag 3) |")
    print("|---|---:|---:|---:|---|")
    print(f"| baseline: the frame(s) decoded, no detector | {span('visnav')} | {span('opencv')} | "
          f"{span('apriltag3')} | |")
    for line in body:
        print(line)
    print(demo_row)
    shutil.rmtree(work)
    if not a.keep:
        shutil.rmtree(d)
    if failed:
        sys.exit("peer_memory: some figures could not be measured (see the table)")


if __name__ == "__main__":
    main()
