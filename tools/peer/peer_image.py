#!/usr/bin/env python3
"""Peer benchmark: visnav-image against OpenCV, single-threaded, on the same 640x480 input.

Run from the repository root:

    python3 tools/peer/peer_image.py [--keep DIR]

Writes a seeded, smoothed random texture (so it looks like a camera image) as PNG plus the
remap maps to a temporary directory, times OpenCV with cv2.setNumThreads(1) (median of many
repeats), runs `cargo run --release -p visnav-image --example peer_image -- DIR` for the same
operations, and prints a markdown table: op, VisNav time, OpenCV time, ratio (VisNav / OpenCV;
below 1 means VisNav is faster).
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

W, H = 640, 480


def texture(rng, channels=1):
    base = rng.random((H // 8 + 3, W // 8 + 3, channels)).astype(np.float32)
    big = cv2.resize(base, (W, H), interpolation=cv2.INTER_CUBIC)
    if big.ndim == 2:
        big = big[:, :, None]
    noise = rng.normal(0.0, 0.05, (H, W, channels)).astype(np.float32)
    img = np.clip((big + noise) * 255.0, 0, 255).astype(np.uint8)
    return img[:, :, 0] if channels == 1 else img


def median_ns(fn, budget_s=0.4, min_repeats=21):
    return peer_common.median_ns(fn, budget_s, min_repeats, warmup=5)


fmt = peer_common.fmt_us

# How each op reads in the table.
LABELS = {
    "gaussian_5x5_s1.0": "Gaussian 5x5, sigma 1.0",
    "gaussian_7x7_s1.5": "Gaussian 7x7, sigma 1.5",
    "pyr_down": "pyrDown",
    "integral_sum": "integral (sum)",
    "integral_sum_sqsum": "integral (sum and squared sum)",
    "absdiff": "absdiff",
    "gray_from_rgb": "gray from RGB",
    "remap_bilinear": "remap bilinear",
    "remap_nearest": "remap nearest",
}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--keep", help="write inputs here instead of a temporary directory")
    ap.add_argument("--workspace", help="directory to run cargo in (default: repository root)")
    ap.add_argument("--rustflags", help="RUSTFLAGS for the VisNav build, e.g. '-C target-cpu=native' "
                    "(built in target/peer-rustflags so the normal build is not invalidated)")
    args = ap.parse_args()
    cv2.setNumThreads(1)
    rng = np.random.default_rng(640480)
    src = texture(rng)
    src2 = texture(rng)
    rgb = texture(rng, 3)
    yy, xx = np.mgrid[0:H, 0:W].astype(np.float32)
    # A lens-distortion-like smooth map, like cv2.initUndistortRectifyMap gives.
    cx, cy = W / 2, H / 2
    r2 = ((xx - cx) ** 2 + (yy - cy) ** 2) / (cx * cx)
    k = 1.0 + 0.08 * r2
    map_x = ((xx - cx) * k + cx).astype(np.float32)
    map_y = ((yy - cy) * k + cy).astype(np.float32)

    tmp = args.keep or tempfile.mkdtemp(prefix="visnav-peer-image-")
    os.makedirs(tmp, exist_ok=True)
    cv2.imwrite(os.path.join(tmp, "input.png"), src)
    cv2.imwrite(os.path.join(tmp, "input2.png"), src2)
    cv2.imwrite(os.path.join(tmp, "input_rgb.png"), cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))
    map_x.astype("<f4").tofile(os.path.join(tmp, "map_x.f32"))
    map_y.astype("<f4").tofile(os.path.join(tmp, "map_y.f32"))

    out = np.empty_like(src)
    ops = {
        "gaussian_5x5_s1.0": lambda: cv2.GaussianBlur(src, (5, 5), 1.0, dst=out),
        "gaussian_7x7_s1.5": lambda: cv2.GaussianBlur(src, (7, 7), 1.5, dst=out),
        "pyr_down": lambda: cv2.pyrDown(src),
        "integral_sum": lambda: cv2.integral(src, sdepth=cv2.CV_32S),
        "integral_sum_sqsum": lambda: cv2.integral2(src, sdepth=cv2.CV_32S,
                                                    sqdepth=cv2.CV_64F),
        "absdiff": lambda: cv2.absdiff(src, src2, dst=out),
        "gray_from_rgb": lambda: cv2.cvtColor(rgb, cv2.COLOR_RGB2GRAY, dst=out),
        "remap_bilinear": lambda: cv2.remap(src, map_x, map_y, cv2.INTER_LINEAR, dst=out,
                                            borderMode=cv2.BORDER_CONSTANT, borderValue=0),
        "remap_nearest": lambda: cv2.remap(src, map_x, map_y, cv2.INTER_NEAREST, dst=out,
                                           borderMode=cv2.BORDER_CONSTANT, borderValue=0),
    }
    opencv = {name: median_ns(fn) for name, fn in ops.items()}

    root = args.workspace or os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
    env = dict(os.environ)
    if args.rustflags:
        env["RUSTFLAGS"] = args.rustflags
        env["CARGO_TARGET_DIR"] = os.path.join(
            env.get("CARGO_TARGET_DIR", os.path.join(root, "target")), "peer-rustflags")
    proc = subprocess.run(
        ["cargo", "run", "--quiet", "--release", "-p", "visnav-image", "--example",
         "peer_image", "--", tmp],
        cwd=root, capture_output=True, text=True, env=env)
    if proc.returncode != 0:
        sys.stderr.write(proc.stderr)
        sys.exit(f"peer_image failed with status {proc.returncode}")
    visnav = {}
    for line in proc.stdout.splitlines():
        rec = json.loads(line)
        visnav[rec["op"]] = rec["ns"]

    flags = f", RUSTFLAGS={args.rustflags!r}" if args.rustflags else ", default target (SSE2)"
    print(f"640x480 u8, single thread; OpenCV {cv2.__version__}{flags}; median of repeats\n")
    print("| op | VisNav | OpenCV | ratio (VisNav/OpenCV) |")
    print("|---|---:|---:|---:|")
    for name in ops:
        v = visnav.get(name)
        o = opencv[name]
        label = LABELS.get(name, name)
        if v is None:
            print(f"| {label} | n/a | {fmt(o)} | n/a |")
        else:
            print(f"| {label} | {fmt(v)} | {fmt(o)} | {v / o:.2f} |")


if __name__ == "__main__":
    main()
