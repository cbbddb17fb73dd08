#!/usr/bin/env python3
"""Peer benchmark: visnav-detect's differential LED detector against OpenCV, single-threaded,
on the same simulated 480x640 lander on/off pair.

Run from the repository root:

    python3 tools/peer/peer_led.py [--keep DIR]

Asks `cargo run --release -p visnav-detect --example peer_led -- --write DIR` to write the
pair (DIR/on.png, DIR/off.png) and a dock IR frame (DIR/ir.png), times OpenCV with cv2.setNumThreads(1) on them (absdiff +
threshold + connectedComponentsWithStats with 8-connectivity, the usual OpenCV pipeline;
median of many repeats), runs the example on the same files for VisNav's time, and prints a
markdown table with the ratio (IR: threshold + connectedComponentsWithStats on ir.png) (VisNav / OpenCV; below 1 means VisNav is faster) and the
centroids both found.

OpenCV's pipeline is given VisNav's threshold (from the example's JSON) so both segment the
same pixels; it computes no histogram threshold and no sub-pixel weighted centroid, so the
comparison flatters OpenCV slightly.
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


def median_ns(fn, budget_s=0.5, min_repeats=101):
    return peer_common.median_ns(fn, budget_s, min_repeats, warmup=20)


fmt = peer_common.fmt_us


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--keep", help="write inputs here instead of a temporary directory")
    ap.add_argument("--workspace", help="directory to run cargo in (default: repository root)")
    args = ap.parse_args()
    cv2.setNumThreads(1)
    root = args.workspace or os.path.dirname(os.path.dirname(os.path.dirname(
        os.path.abspath(__file__))))
    tmp = args.keep or tempfile.mkdtemp(prefix="visnav-peer-led-")
    os.makedirs(tmp, exist_ok=True)
    cargo = ["cargo", "run", "--quiet", "--release", "-p", "visnav-detect", "--example",
             "peer_led", "--"]
    subprocess.run(cargo + ["--write", tmp], cwd=root, check=True)
    on = cv2.imread(os.path.join(tmp, "on.png"), cv2.IMREAD_GRAYSCALE)
    off = cv2.imread(os.path.join(tmp, "off.png"), cv2.IMREAD_GRAYSCALE)
    if on is None or off is None:
        sys.exit(f"could not read the pair from {tmp}")

    out = subprocess.run(cargo + [tmp], cwd=root, check=True, capture_output=True, text=True)
    ours = json.loads(out.stdout.strip().splitlines()[-1])
    thr = int(ours["threshold"])

    def opencv():
        # Saturating on - off (what VisNav computes) is cv2.subtract; absdiff is the common
        # choice in OpenCV code and costs the same.
        d = cv2.absdiff(on, off)
        _, binary = cv2.threshold(d, thr - 1, 255, cv2.THRESH_BINARY)
        return cv2.connectedComponentsWithStats(binary, connectivity=8)

    cv_ns = median_ns(opencv)

    ir = cv2.imread(os.path.join(tmp, "ir.png"), cv2.IMREAD_GRAYSCALE)
    ir_thr = int(ours["ir_threshold"])

    def opencv_ir():
        _, binary = cv2.threshold(ir, ir_thr - 1, 255, cv2.THRESH_BINARY)
        return cv2.connectedComponentsWithStats(binary, connectivity=8)

    cv_ir_ns = median_ns(opencv_ir)

    def read_pair():
        cv2.imread(os.path.join(tmp, "on.png"), cv2.IMREAD_GRAYSCALE)
        cv2.imread(os.path.join(tmp, "off.png"), cv2.IMREAD_GRAYSCALE)

    read_ns = median_ns(read_pair, budget_s=0.3, min_repeats=21)
    n, _, stats, centroids = opencv()
    ours_ns = ours["led_differential_ns"]
    h, w = on.shape
    print(f"OpenCV {cv2.__version__}, one thread; {w}x{h} on/off pair from the lander "
          f"scenario (threshold {thr})\n")
    print("| op | VisNav | OpenCV | ratio |")
    print("|---|---|---|---|")
    print(f"| differential LED detection (diff + threshold + regions + centroids) | "
          f"{fmt(ours_ns)} | {fmt(cv_ns)} | {ours_ns / cv_ns:.3f} |")
    ir_ns = ours["led_ir_ns"]
    print(f"| IR blob detection, dock frame {ir.shape[1]}x{ir.shape[0]} (threshold + regions "
          f"+ centroids) | {fmt(ir_ns)} | {fmt(cv_ir_ns)} | {ir_ns / cv_ir_ns:.3f} |")
    print(f"| (for scale: decoding the two PNGs, cv2.imread) | | {fmt(read_ns)} | |")
    print()
    cv_c = [[float(c[0]), float(c[1])] for c in centroids[1:]]
    print(f"VisNav blobs (weighted centroids): "
          f"{[[round(x, 3) for x in b] for b in ours['blobs']]}")
    print(f"OpenCV components (binary centroids, {n - 1}): "
          f"{[[round(x, 3) for x in c] for c in cv_c]}")


if __name__ == "__main__":
    main()
