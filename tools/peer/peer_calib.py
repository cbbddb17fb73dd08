#!/usr/bin/env python3
"""Peer benchmark: VisNav's chessboard finding and calibration against OpenCV's, single-threaded,
on OpenCV's 13 stereo pairs (/work/shared/realdata/opencv_stereo_chessboard_9x6).

Run from the repository root:

    python3 tools/peer/peer_calib.py

OpenCV: findChessboardCorners (adaptive threshold, normalise) + cornerSubPix (11x11, 30
iterations / 0.01 px) on the 26 grey images already decoded, calibrateCamera (flags 0) on the
left views, and stereoCalibrate (USE_INTRINSIC_GUESS from both mono calibrations, which it
includes), best of 5. VisNav: `cargo run --release -p visnav-calib --example peer_calib`, the
same steps (its stereo time includes its two mono solves too). Prints the table for
BENCHMARKS.md; ratios below 1 mean VisNav is faster.
"""

import json
import os
import subprocess
import sys
import time

import cv2
import numpy as np

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
DATA = os.path.join(ROOT, "..", "shared", "realdata", "opencv_stereo_chessboard_9x6")
PAIRS = ["01", "02", "03", "04", "05", "06", "07", "08", "09", "11", "12", "13", "14"]
REPEATS = 5


def best(fn):
    t = float("inf")
    out = None
    for _ in range(REPEATS):
        t0 = time.perf_counter()
        out = fn()
        t = min(t, time.perf_counter() - t0)
    return t, out


def main():
    cv2.setNumThreads(1)
    imgs = [cv2.imread(os.path.join(DATA, f"{s}{p}.jpg"), cv2.IMREAD_GRAYSCALE) for s in ("left", "right") for p in PAIRS]
    if any(i is None for i in imgs):
        sys.exit("peer_calib.py: cannot read the images")
    crit = (cv2.TERM_CRITERIA_EPS + cv2.TERM_CRITERIA_MAX_ITER, 30, 0.01)

    def find_all():
        out = []
        for img in imgs:
            ok, c = cv2.findChessboardCorners(img, (9, 6), flags=cv2.CALIB_CB_ADAPTIVE_THRESH | cv2.CALIB_CB_NORMALIZE_IMAGE)
            if not ok:
                sys.exit("OpenCV missed a board")
            out.append(cv2.cornerSubPix(img, c, (11, 11), (-1, -1), crit))
        return out

    t_find, corners = best(find_all)
    obj = np.zeros((54, 3), np.float32)
    obj[:, :2] = np.mgrid[0:9, 0:6].T.reshape(-1, 2) * 0.025
    objs = [obj] * len(PAIRS)
    lp, rp = corners[:len(PAIRS)], corners[len(PAIRS):]
    t_mono, res = best(lambda: cv2.calibrateCamera(objs, lp, (640, 480), None, None))
    rms_mono = res[0]

    def stereo():
        _, k1, d1, _, _ = cv2.calibrateCamera(objs, lp, (640, 480), None, None)
        _, k2, d2, _, _ = cv2.calibrateCamera(objs, rp, (640, 480), None, None)
        return cv2.stereoCalibrate(objs, lp, rp, k1, d1, k2, d2, (640, 480), flags=cv2.CALIB_USE_INTRINSIC_GUESS)

    t_stereo, sres = best(stereo)
    out = subprocess.run(["cargo", "run", "-q", "--release", "-p", "visnav-calib", "--example", "peer_calib", "--", DATA],
                         cwd=ROOT, capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit(f"VisNav example failed:\n{out.stderr}")
    v = json.loads(out.stdout)
    rows = [
        ("find 26 boards (detect + refine)", v["find_26_s"], t_find),
        ("calibrate left camera (13 views)", v["mono_left_s"], t_mono),
        ("calibrate the pair (2 mono + stereo)", v["stereo_s"], t_stereo),
        ("find + calibrate left", v["find_26_s"] / 2 + v["mono_left_s"], t_find / 2 + t_mono),
    ]
    print(f"OpenCV {cv2.__version__}; rms left {rms_mono:.4f} (VisNav {v['mono_left_rms_px']:.4f}), "
          f"stereo {sres[0]:.4f} (VisNav {v['stereo_rms_px']:.4f})\n")
    print("| step | VisNav | OpenCV | ratio (VisNav/OpenCV) |\n|---|---:|---:|---:|")
    for name, ours, theirs in rows:
        print(f"| {name} | {ours * 1e3:.1f} ms | {theirs * 1e3:.1f} ms | {ours / theirs:.2f} |")


if __name__ == "__main__":
    main()
