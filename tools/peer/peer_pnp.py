#!/usr/bin/env python3
"""Peer benchmark: visnav-pose's general PnP against OpenCV's solvePnP on the same inputs, in
the same run, single-threaded.

Writes seeded inputs (a distorted 640x480 camera; 20 random non-planar points, a 7x5
chessboard and a 7 cm square marker, each with 0.5 px Gaussian pixel noise) to a temporary
directory, times cv2.solvePnP with SOLVEPNP_EPNP, SOLVEPNP_ITERATIVE and SOLVEPNP_SQPNP
(cv2.setNumThreads(1), best of several repeats), runs

    cargo run --release -p visnav-pose --example peer_pnp -- DIR

and prints a markdown table: set, VisNav method and time, OpenCV method and time, the ratio
(VisNav / OpenCV; below 1 means VisNav is faster), and both RMS reprojection errors (RMS over
the points of the pixel distance). `epnp` is compared with SOLVEPNP_EPNP; `solve_pnp` (EPnP or
IPPE starts + Levenberg-Marquardt through the distorted camera) with SOLVEPNP_ITERATIVE and,
for reference, SOLVEPNP_SQPNP (a different, global method without pixel-error refinement).

Usage: python3 tools/peer/peer_pnp.py [--cargo-dir DIR]
(`--cargo-dir`: the workspace to run cargo in, default the repository root).
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

import cv2
import numpy as np

import peer_common

SEED = 11
REPEATS = 7
CALLS = 200
NOISE_PX = 0.5
K = np.array([[535.91573396163199, 0, 342.28315473308373],
              [0, 535.91573396163199, 235.57082909788173], [0, 0, 1]])
D = np.array([-0.26637260909660682, -0.038588898922304653, 0.0017831947042852964,
              -0.00028122100441115472, 0.23839153080878486])


def best_ns(fn, repeats=REPEATS, calls=CALLS):
    return peer_common.best_ns(fn, repeats, calls)


def make_sets(rng):
    rvec = np.array([2.6, 0.4, -0.3])
    tvec = np.array([0.05, -0.03, 1.6])
    box = rng.uniform(-0.3, 0.3, (20, 3))
    xs, ys = np.meshgrid(np.arange(7) * 0.04, np.arange(5) * 0.04)
    board = np.stack([xs.ravel(), ys.ravel(), np.zeros(35)], axis=1)
    h = 0.035
    square = np.array([[-h, h, 0], [h, h, 0], [h, -h, 0], [-h, -h, 0]], dtype=np.float64)
    sets = []
    for name, obj, t in (("box20", box, tvec), ("chessboard7x5", board, tvec + [-0.12, -0.08, 0]),
                         ("square", square, np.array([0.02, 0.01, 0.5]))):
        px, _ = cv2.projectPoints(obj.reshape(-1, 1, 3), rvec, t, K, D)
        px = px.reshape(-1, 2) + rng.normal(0, NOISE_PX, (len(obj), 2))
        sets.append({"name": name, "object": obj.tolist(), "image_px": px.tolist()})
    return sets


def rms_px(obj, px, r, t):
    proj, _ = cv2.projectPoints(obj.reshape(-1, 1, 3), r, t, K, D)
    d = proj.reshape(-1, 2) - px
    return float(np.sqrt(np.mean(np.sum(d * d, axis=1))))


fmt = peer_common.fmt_ns


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cargo-dir", default=os.path.join(os.path.dirname(__file__), "..", ".."))
    args = ap.parse_args()
    cv2.setNumThreads(1)
    rng = np.random.default_rng(SEED)
    sets = make_sets(rng)
    ocv = {}
    for s in sets:
        obj = np.array(s["object"]).reshape(-1, 1, 3)
        img = np.array(s["image_px"]).reshape(-1, 1, 2)
        for m, flag in (("EPNP", cv2.SOLVEPNP_EPNP), ("ITERATIVE", cv2.SOLVEPNP_ITERATIVE),
                        ("SQPNP", cv2.SOLVEPNP_SQPNP)):
            ok, r, t = cv2.solvePnP(obj, img, K, D, flags=flag)
            ns = best_ns(lambda: cv2.solvePnP(obj, img, K, D, flags=flag))
            ocv[(s["name"], m)] = (ns, rms_px(obj, img.reshape(-1, 2), r, t) if ok else float("nan"))
    cam = {"width": 640, "height": 480, "K": K.reshape(-1).tolist(), "D": D.tolist()}
    with tempfile.TemporaryDirectory() as d:
        with open(os.path.join(d, "inputs.json"), "w") as f:
            json.dump({"camera": cam, "sets": sets, "repeats": REPEATS, "calls": CALLS}, f)
        res = subprocess.run(["cargo", "run", "--release", "-q", "-p", "visnav-pose", "--example",
                              "peer_pnp", "--", d], cwd=args.cargo_dir, capture_output=True, text=True)
        if res.returncode != 0:
            sys.exit(f"peer_pnp failed:\n{res.stderr}")
    ours = {(o["set"], o["method"]): o for o in map(json.loads, res.stdout.splitlines())}
    print(f"OpenCV {cv2.__version__}, single thread; best of {REPEATS} repeats of {CALLS} calls; "
          f"{NOISE_PX} px pixel noise; distorted 640x480 camera.\n")
    print("| set | points | VisNav | time | OpenCV | time | ratio (VisNav/OpenCV) | RMS VisNav px | RMS OpenCV px |")
    print("|---|---|---|---|---|---|---|---|---|")
    for s in sets:
        for ours_m, cv_m in (("epnp", "EPNP"), ("solve_pnp", "ITERATIVE"), ("solve_pnp", "SQPNP")):
            o = ours[(s["name"], ours_m)]
            ns, rms = ocv[(s["name"], cv_m)]
            print(f"| {s['name']} | {o['n']} | {ours_m} | {fmt(o['ns_per_call'])} | {cv_m} | {fmt(ns)} | "
                  f"{o['ns_per_call'] / ns:.2f} | {o['rms_px']:.4f} | {rms:.4f} |")


if __name__ == "__main__":
    main()
