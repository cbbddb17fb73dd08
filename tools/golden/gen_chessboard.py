#!/usr/bin/env python3
"""Generate the OpenCV golden vectors that crates/visnav-detect/tests/chessboard_realdata.rs
compares against: chessboard inner corners of the 28 photos of
../shared/realdata/opencv_stereo_chessboard_9x6 (9x6 inner corners).

Run from the repository root:

    python3 tools/golden/gen_chessboard.py          # writes the JSON
    python3 tools/golden/gen_chessboard.py --time   # also times OpenCV on one thread

Per image, three corner lists (OpenCV's order, pixel centres at integers):
- `corners`: cv2.findChessboardCorners(img, (9, 6), CALIB_CB_ADAPTIVE_THRESH |
  CALIB_CB_NORMALIZE_IMAGE) as it returns them (OpenCV's own quad corners, already refined
  inside findChessboardCorners);
- `subpix`: those corners after cv2.cornerSubPix(img, corners, (11, 11), (-1, -1),
  (EPS + MAX_ITER, 30, 0.01)), the classic calibration recipe;
- `sb`: cv2.findChessboardCornersSB(img, (9, 6)) with its own sub-pixel refinement.
A list is null where OpenCV does not find the board (`found` / `sb_found` false).

Deterministic: no randomness; a rerun with the same OpenCV writes the same file.
"""

import json
import os
import sys
import time

import cv2
import numpy as np

from golden_common import require_opencv

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
DATA = os.path.join(ROOT, "..", "shared", "realdata", "opencv_stereo_chessboard_9x6")
OUT = os.path.join(ROOT, "crates", "visnav-detect", "tests", "golden", "chessboard_9x6.json")
PATTERN = (9, 6)
FLAGS = cv2.CALIB_CB_ADAPTIVE_THRESH | cv2.CALIB_CB_NORMALIZE_IMAGE
CRITERIA = (cv2.TERM_CRITERIA_EPS + cv2.TERM_CRITERIA_MAX_ITER, 30, 0.01)
FILES = [f"{side}{i:02d}.jpg" for side in ("left", "right") for i in range(1, 15)]


def as_list(corners):
    return [[float(x), float(y)] for x, y in corners.reshape(-1, 2)]


def load(name):
    img = cv2.imread(os.path.join(DATA, name), cv2.IMREAD_GRAYSCALE)
    if img is None:
        sys.exit(f"gen_chessboard.py: cannot read {name} in {os.path.normpath(DATA)}")
    return img


def time_opencv(images):
    """Seconds for findChessboardCorners + cornerSubPix over `images`, best of 5."""
    best = float("inf")
    for _ in range(5):
        t0 = time.perf_counter()
        for img in images:
            found, c = cv2.findChessboardCorners(img, PATTERN, FLAGS)
            if found:
                cv2.cornerSubPix(img, c, (11, 11), (-1, -1), CRITERIA)
        best = min(best, time.perf_counter() - t0)
    return best


def main():
    require_opencv("gen_chessboard.py")
    cv2.setNumThreads(1)
    out = {"opencv_version": cv2.__version__, "numpy_version": np.__version__,
           "generator": "tools/golden/gen_chessboard.py", "pattern": list(PATTERN),
           "flags": "CALIB_CB_ADAPTIVE_THRESH | CALIB_CB_NORMALIZE_IMAGE",
           "subpix": {"win": [11, 11], "zero_zone": [-1, -1], "max_iter": 30, "eps": 0.01},
           "images": []}
    for name in FILES:
        img = load(name)
        found, corners = cv2.findChessboardCorners(img, PATTERN, FLAGS)
        rec = {"file": name, "found": bool(found), "corners": None, "subpix": None}
        if found:
            rec["corners"] = as_list(corners)
            sub = cv2.cornerSubPix(img, corners.copy(), (11, 11), (-1, -1), CRITERIA)
            rec["subpix"] = as_list(sub)
        sb_found, sb = cv2.findChessboardCornersSB(img, PATTERN)
        rec["sb_found"] = bool(sb_found)
        rec["sb"] = as_list(sb) if sb_found else None
        out["images"].append(rec)
    with open(OUT, "w") as f:
        json.dump(out, f, indent=1)
        f.write("\n")
    n = sum(r["found"] for r in out["images"])
    nsb = sum(r["sb_found"] for r in out["images"])
    print(f"found {n}/{len(FILES)} (SB {nsb}); wrote {os.path.normpath(OUT)}")
    if "--time" in sys.argv:
        images = [load(f) for f in FILES]
        t = time_opencv(images)
        print(f"OpenCV {cv2.__version__}, 1 thread: findChessboardCorners + cornerSubPix over "
              f"{len(images)} images: {t:.3f} s ({1e3 * t / len(images):.2f} ms per image)")


if __name__ == "__main__":
    main()
