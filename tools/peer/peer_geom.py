#!/usr/bin/env python3
"""Peer benchmark: visnav-geom against OpenCV on the same inputs, in the same run.

Writes seeded random inputs (JSON) to a temporary directory, times OpenCV single-threaded
(cv2.setNumThreads(1), best of several repeats) on projectPoints, undistortPoints (default and
iterated to convergence), triangulatePoints and stereoRectify, runs

    cargo run --release -p visnav-geom --example peer_geom -- DIR

and prints a markdown table: op, VisNav time, OpenCV time, ratio (VisNav / OpenCV; below 1
means VisNav is faster). Usage: python3 tools/peer/peer_geom.py [--cargo-dir DIR]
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

SEED = 7
N = 1000
REPEATS = 7
CALLS = 200


def best_ns(fn, repeats=REPEATS, calls=CALLS):
    return peer_common.best_ns(fn, repeats, calls)


def make_inputs(rng):
    K = np.array([[535.91573396163199, 0, 342.28315473308373],
                  [0, 535.91573396163199, 235.57082909788173], [0, 0, 1]])
    D = np.array([-0.26637260909660682, -0.038588898922304653, 0.0017831947042852964,
                  -0.00028122100441115472, 0.23839153080878486])
    K2 = K.copy()
    K2[0, 0] *= 1.01
    K2[1, 1] *= 1.01
    K2[0, 2] += 4.0
    D2 = D * 0.95
    # World points in front of a camera at (rvec, tvec), pixels spread over the image.
    z = rng.uniform(0.5, 10.5, N)
    pc = np.stack([(rng.uniform(size=N) - 0.5) * 1.1 * z, (rng.uniform(size=N) - 0.5) * 0.8 * z, z], 1)
    rvec = np.array([0.01, -0.02, 0.005])
    tvec = np.array([0.02, 0.01, 0.0])
    Rm, _ = cv2.Rodrigues(rvec)
    pw = (Rm.T @ (pc - tvec).T).T
    pixels = np.stack([rng.uniform(0, 639, N), rng.uniform(0, 479, N)], 1)
    R, _ = cv2.Rodrigues(np.array([0.01, 0.02, -0.01]))
    T = np.array([-0.4, 0.01, 0.0])
    P1 = K @ np.hstack([np.eye(3), np.zeros((3, 1))])
    P2 = K @ np.hstack([R, T.reshape(3, 1)])
    Xh = np.hstack([pc, np.ones((N, 1))])
    h1 = (P1 @ Xh.T)
    h2 = (P2 @ Xh.T)
    x1 = (h1[:2] / h1[2]).T + rng.normal(0, 0.3, (N, 2))
    x2 = (h2[:2] / h2[2]).T + rng.normal(0, 0.3, (N, 2))
    cam = lambda K, D: {"width": 640, "height": 480, "K": K.reshape(-1).tolist(), "D": D.tolist()}
    return {
        "camera": cam(K, D), "camera_right": cam(K2, D2), "points_world": pw.tolist(),
        "rvec": rvec.tolist(), "tvec": tvec.tolist(), "pixels": pixels.tolist(),
        "P1": P1.reshape(-1).tolist(), "P2": P2.reshape(-1).tolist(), "x1": x1.tolist(),
        "x2": x2.tolist(), "R": R.reshape(-1).tolist(), "T": T.tolist(),
    }


def time_opencv(inp):
    K = np.array(inp["camera"]["K"]).reshape(3, 3)
    D = np.array(inp["camera"]["D"])
    K2 = np.array(inp["camera_right"]["K"]).reshape(3, 3)
    D2 = np.array(inp["camera_right"]["D"])
    pw = np.array(inp["points_world"]).reshape(-1, 1, 3)
    rvec, tvec = np.array(inp["rvec"]), np.array(inp["tvec"])
    px = np.array(inp["pixels"]).reshape(-1, 1, 2)
    P1 = np.array(inp["P1"]).reshape(3, 4)
    P2 = np.array(inp["P2"]).reshape(3, 4)
    x1 = np.array(inp["x1"]).T.copy()
    x2 = np.array(inp["x2"]).T.copy()
    R = np.array(inp["R"]).reshape(3, 3)
    T = np.array(inp["T"]).reshape(3, 1)
    # "Converged": iterate until the reprojection error is below 1e-9 px (at most 100 steps),
    # comparable with VisNav's Newton acceptance (1e-12 normalized, ~5e-10 px here).
    crit = (cv2.TERM_CRITERIA_COUNT | cv2.TERM_CRITERIA_EPS, 100, 1e-9)
    return {
        "projectPoints": best_ns(lambda: cv2.projectPoints(pw, rvec, tvec, K, D)),
        "undistortPoints (default, 5 fixed-point iterations)": best_ns(lambda: cv2.undistortPoints(px, K, D)),
        "undistortPoints (converged; VisNav Newton)": best_ns(
            lambda: cv2.undistortPoints(px, K, D, criteria=crit), calls=20),
        "triangulatePoints": best_ns(lambda: cv2.triangulatePoints(P1, P2, x1, x2)),
        "stereoRectify (alpha 0)": best_ns(lambda: cv2.stereoRectify(
            K, D, K2, D2, (640, 480), R, T, flags=cv2.CALIB_ZERO_DISPARITY, alpha=0.0)),
    }


fmt = peer_common.fmt_ns


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cargo-dir", default=os.path.join(os.path.dirname(__file__), "..", ".."))
    args = ap.parse_args()
    cv2.setNumThreads(1)
    rng = np.random.default_rng(SEED)
    inp = make_inputs(rng)
    with tempfile.TemporaryDirectory() as d:
        with open(os.path.join(d, "inputs.json"), "w") as f:
            json.dump(inp, f)
        ocv = time_opencv(inp)
        res = subprocess.run(["cargo", "run", "--release", "-q", "-p", "visnav-geom", "--example",
                              "peer_geom", "--", d], cwd=args.cargo_dir, capture_output=True, text=True)
        if res.returncode != 0:
            sys.exit(f"peer_geom failed:\n{res.stderr}")
    ours = {o["op"]: o for o in map(json.loads, res.stdout.splitlines())}
    print(f"OpenCV {cv2.__version__}, single thread; {N} points per call; best of {REPEATS} repeats.\n")
    print("| op | points | VisNav | OpenCV | ratio (VisNav/OpenCV) |")
    print("|---|---|---|---|---|")
    for op, t in ocv.items():
        o = ours[op]
        print(f"| {op} | {o['n']} | {fmt(o['ns_per_call'])} | {fmt(t)} | {o['ns_per_call'] / t:.2f} |")


if __name__ == "__main__":
    main()
