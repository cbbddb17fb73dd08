#!/usr/bin/env python3
"""Peer benchmark: visnav-track against OpenCV, single-threaded.

Run from the repository root:

    python3 tools/peer/peer_track.py [--keep DIR] [--rustflags '-C target-cpu=native'] [--no-trackers]

1. Template matching: writes a seeded, smoothed random texture as a 141x141 window and a 21x21
   template cut from it, times cv2.matchTemplate(TM_CCOEFF_NORMED) with cv2.setNumThreads(1)
   (alone and with cv2.minMaxLoc), runs `cargo run --release -p visnav-track --example
   peer_track -- DIR` for the same, and prints VisNav / OpenCV ratios (below 1: VisNav faster).
2. OTB Crossing (/work/shared/realdata/otb2013_crossing): OpenCV's CSRT and KCF trackers
   (opencv-contrib) from the first box, precision at 20 px, success AUC and time per frame,
   next to VisNav's best method and pure NCC (from the same Rust run). Frames are decoded
   before timing; OpenCV's trackers get the colour frames, VisNav the grey ones.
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

import peer_common

REALDATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "shared",
                        "realdata")


def texture(rng, w, h):
    base = rng.random((h // 4 + 3, w // 4 + 3)).astype(np.float32)
    big = cv2.resize(base, (w, h), interpolation=cv2.INTER_CUBIC)
    noise = rng.normal(0.0, 0.05, (h, w)).astype(np.float32)
    return np.clip((big + noise) * 255.0, 0, 255).astype(np.uint8)


def otb_scores(track, truth):
    """Precision at 20 px and success AUC (21 thresholds), lost frames (None) as failures."""
    errors, overlaps = [], []
    for t, g in zip(track, truth):
        if t is None:
            errors.append(float("inf"))
            overlaps.append(0.0)
            continue
        cx, cy = t[0] + t[2] / 2, t[1] + t[3] / 2
        gx, gy = g[0] + g[2] / 2, g[1] + g[3] / 2
        errors.append(((cx - gx) ** 2 + (cy - gy) ** 2) ** 0.5)
        ix = max(0.0, min(t[0] + t[2], g[0] + g[2]) - max(t[0], g[0]))
        iy = max(0.0, min(t[1] + t[3], g[1] + g[3]) - max(t[1], g[1]))
        inter = ix * iy
        union = t[2] * t[3] + g[2] * g[3] - inter
        overlaps.append(inter / union if union > 0 else 0.0)
    precision = sum(e < 20 for e in errors) / len(errors)
    thresholds = [i / 20 for i in range(21)]
    auc = sum(sum(o > th for o in overlaps) / len(overlaps) for th in thresholds) / 21
    return precision, auc, sum(t is None for t in track)


def opencv_trackers():
    seq = os.path.join(REALDATA, "otb2013_crossing")
    truth = []
    with open(os.path.join(seq, "groundtruth_rect.txt")) as f:
        for line in f:
            if line.strip():
                x, y, w, h = (float(v) for v in line.replace("\t", ",").split(","))
                truth.append((x - 1, y - 1, w, h))
    frames = [cv2.imread(os.path.join(seq, "img", f"{i:04d}.jpg")) for i in range(1, len(truth) + 1)]
    if any(f is None for f in frames):
        sys.exit(f"cannot read the frames in {seq}")
    out = {}
    for name, make in [("CSRT", cv2.TrackerCSRT_create), ("KCF", cv2.TrackerKCF_create)]:
        tracker = make()
        x, y, w, h = truth[0]
        tracker.init(frames[0], (int(round(x)), int(round(y)), int(round(w)), int(round(h))))
        track = [truth[0]]
        t0 = time.perf_counter()
        for f in frames[1:]:
            ok, box = tracker.update(f)
            track.append(tuple(float(v) for v in box) if ok else None)
        ms = (time.perf_counter() - t0) * 1e3 / (len(frames) - 1)
        out[name] = otb_scores(track, truth) + (ms,)
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--keep", help="write inputs here instead of a temporary directory")
    ap.add_argument("--workspace", help="directory to run cargo in (default: repository root)")
    ap.add_argument("--rustflags", help="RUSTFLAGS for the VisNav build, e.g. '-C target-cpu=native' "
                    "(built in target/peer-rustflags so the normal build is not invalidated)")
    ap.add_argument("--no-trackers", action="store_true", help="skip CSRT and KCF")
    args = ap.parse_args()
    cv2.setNumThreads(1)
    rng = np.random.default_rng(141021)
    window = texture(rng, 141, 141)
    template = window[57:78, 63:84].copy()
    tmp = args.keep or tempfile.mkdtemp(prefix="visnav-peer-track-")
    os.makedirs(tmp, exist_ok=True)
    cv2.imwrite(os.path.join(tmp, "window.png"), window)
    cv2.imwrite(os.path.join(tmp, "template.png"), template)

    res = np.empty((121, 121), np.float32)
    ops = {
        "ncc_21_in_141": lambda: cv2.matchTemplate(window, template, cv2.TM_CCOEFF_NORMED,
                                                   result=res),
        "ncc_21_in_141_peak": lambda: cv2.minMaxLoc(
            cv2.matchTemplate(window, template, cv2.TM_CCOEFF_NORMED, result=res)),
    }
    opencv = {name: peer_common.median_ns(fn, 1.0, 101, warmup=20) for name, fn in ops.items()}

    root = args.workspace or os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
    env = dict(os.environ)
    if args.rustflags:
        env["RUSTFLAGS"] = args.rustflags
        env["CARGO_TARGET_DIR"] = os.path.join(
            env.get("CARGO_TARGET_DIR", os.path.join(root, "target")), "peer-rustflags")
    proc = subprocess.run(
        ["cargo", "run", "--quiet", "--release", "-p", "visnav-track", "--example",
         "peer_track", "--", tmp],
        cwd=root, capture_output=True, text=True, env=env)
    if proc.returncode != 0:
        sys.stderr.write(proc.stderr)
        sys.exit(f"peer_track failed with status {proc.returncode}")
    visnav, seqs = {}, []
    for line in proc.stdout.splitlines():
        rec = json.loads(line)
        if "op" in rec:
            visnav[rec["op"]] = rec["ns"]
        else:
            seqs.append(rec)
    # OpenCV timed again after the Rust run, and the faster of the two kept: the machine is
    # shared, and this keeps a burst of load from favouring either side.
    again = {name: peer_common.median_ns(fn, 1.0, 101, warmup=20) for name, fn in ops.items()}
    opencv = {k: min(v, again[k]) for k, v in opencv.items()}

    flags = f", RUSTFLAGS={args.rustflags!r}" if args.rustflags else ", default target (SSE2)"
    print(f"21x21 template in a 141x141 window, single thread; OpenCV {cv2.__version__}{flags}\n")
    print("| op | VisNav | OpenCV `matchTemplate(TM_CCOEFF_NORMED)` | ratio |")
    print("|---|---:|---:|---:|")
    labels = {"ncc_21_in_141": "score map",
              "ncc_21_in_141_peak": "score map + peak (VisNav: sub-pixel fit, second peak; "
                                    "OpenCV: `minMaxLoc`)"}
    for name in ops:
        v, o = visnav.get(name), opencv[name]
        if v is None:
            print(f"| {labels[name]} | n/a | {peer_common.fmt_us(o)} | n/a |")
        else:
            print(f"| {labels[name]} | {peer_common.fmt_us(v)} | {peer_common.fmt_us(o)} | "
                  f"{v / o:.2f} |")
    print("\nOTB 2013 Crossing (120 frames, 360x240), from the first box\n")
    print("| tracker | precision@20px | success AUC | lost | ms/frame |")
    print("|---|---:|---:|---:|---:|")
    for r in seqs:
        print(f"| VisNav {r['method']} | {r['precision_20px']:.3f} | {r['success_auc']:.3f} | "
              f"{r['lost']} | {r['ms_per_frame']:.2f} |")
    if not args.no_trackers:
        for name, (p, auc, lost, ms) in opencv_trackers().items():
            print(f"| OpenCV {name} | {p:.3f} | {auc:.3f} | {lost} | {ms:.2f} |")


if __name__ == "__main__":
    main()
