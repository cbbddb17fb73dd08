#!/usr/bin/env python3
"""Peer benchmark: visnav-terrain's semi-global matching against OpenCV's StereoSGBM on the same
rectified pair, in the same run, single-threaded, both scored against the exact disparity.

The pair is the lander scenario's stereo head looking at the simulated regolith (480x640
portrait, rectified by Bouguet); the truth is the ground plane's disparity from the geometry.
The Rust example writes the images, the truth and its own result; this script runs
cv2.StereoSGBM (MODE_HH: 8 paths like VisNav; MODE_SGBM: OpenCV's default 5 paths) with the
same disparity range, and scores every result identically: the fraction of pixels with a valid
disparity inside the valid rectified region, the median |error| and the fraction over 1 px.

Usage: python3 tools/peer/peer_sgm.py [--cargo-dir DIR] [--repeats N]
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

import cv2
import numpy as np


def score(d, truth, mask):
    m = mask & np.isfinite(truth)
    valid = m & np.isfinite(d)
    err = np.abs(d[valid] - truth[valid])
    return {
        "valid": valid.sum() / max(m.sum(), 1),
        "median": float(np.median(err)) if err.size else float("nan"),
        "over1": float((err > 1.0).mean()) if err.size else float("nan"),
    }


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cargo-dir", default=os.path.join(os.path.dirname(__file__), "..", ".."))
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args()
    cv2.setNumThreads(1)
    with tempfile.TemporaryDirectory() as d:
        res = subprocess.run(["cargo", "run", "--release", "-q", "-p", "visnav-terrain",
                              "--example", "peer_sgm", "--", d, str(args.repeats)],
                             cwd=args.cargo_dir, capture_output=True, text=True)
        if res.returncode != 0:
            sys.exit(f"peer_sgm failed:\n{res.stderr}")
        ours_s = json.loads(res.stdout.strip().splitlines()[-1])["seconds"]
        meta = json.load(open(os.path.join(d, "meta.json")))
        w, h = meta["width"], meta["height"]
        truth = np.fromfile(os.path.join(d, "truth.f32"), dtype="<f4").reshape(h, w)
        ours = np.fromfile(os.path.join(d, "visnav.f32"), dtype="<f4").reshape(h, w)
        left = cv2.imread(os.path.join(d, "left.png"), cv2.IMREAD_GRAYSCALE)
        right = cv2.imread(os.path.join(d, "right.png"), cv2.IMREAD_GRAYSCALE)
    x, y, rw, rh = meta["roi"]
    lo, n = meta["min_disparity"], meta["num_disparities"]
    mask = np.zeros((h, w), bool)
    mask[y + 4:y + rh - 4, x + 4:x + rw - 4] = True
    mask &= (truth >= lo) & (truth < lo + n)
    rows = [("VisNav SGM (census, 8 paths, LR check, speckle filter)", ours_s, score(ours, truth, mask))]
    for name, mode in (("OpenCV StereoSGBM MODE_HH (8 paths)", cv2.STEREO_SGBM_MODE_HH),
                       ("OpenCV StereoSGBM MODE_SGBM (5 paths)", cv2.STEREO_SGBM_MODE_SGBM)):
        bs = 5
        sgbm = cv2.StereoSGBM_create(minDisparity=lo, numDisparities=n, blockSize=bs,
                                     P1=8 * bs * bs, P2=32 * bs * bs, disp12MaxDiff=1,
                                     uniquenessRatio=10, speckleWindowSize=400, speckleRange=16,
                                     mode=mode)
        best = float("inf")
        for _ in range(args.repeats):
            t0 = time.perf_counter()
            raw = sgbm.compute(left, right)
            best = min(best, time.perf_counter() - t0)
        disp = raw.astype(np.float32) / 16.0
        disp[raw < lo * 16] = np.nan
        rows.append((name, best, score(disp, truth, mask)))
    print(f"OpenCV {cv2.__version__}, one thread; {w}x{h}, disparities {lo}..{lo + n}; "
          f"best of {args.repeats}.\n")
    print("| matcher | time | ratio (VisNav/this) | valid | median error | over 1 px |")
    print("|---|---|---|---|---|---|")
    for name, s, sc in rows:
        print(f"| {name} | {s * 1e3:.0f} ms | {ours_s / s:.2f} | {sc['valid']:.3f} | "
              f"{sc['median']:.3f} px | {sc['over1']:.3f} |")


if __name__ == "__main__":
    main()
