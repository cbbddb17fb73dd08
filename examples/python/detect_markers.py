#!/usr/bin/env python3
"""Detect ArUco/AprilTag markers with VisNav in a webcam's frames or a folder of images, and
draw them with OpenCV.

    python3 examples/python/detect_markers.py --camera 0                 # webcam, a window
    python3 examples/python/detect_markers.py --images DIR --out OUT     # files, drawn copies
    python3 examples/python/detect_markers.py --images DIR --calib cam.yml --marker-length 0.07

Needs the `visnav` package (see crates/visnav-py/README.md) and OpenCV
(`pip install opencv-contrib-python`, or the -headless wheel without windows: then pass --out).
"""
import argparse
import sys
from pathlib import Path

import cv2
import numpy as np

import visnav

IMAGE_SUFFIXES = {".png", ".jpg", ".jpeg", ".bmp", ".pgm", ".ppm", ".tif", ".tiff"}


def draw(frame, detector, camera, marker_length_m):
    """Detects markers in `frame` (BGR), draws them and, with a camera of the frame's size,
    each one's axes; returns the drawn copy and a line per marker."""
    corners, ids = detector.detect(frame)
    out = frame.copy()
    cv2.aruco.drawDetectedMarkers(out, corners, ids)
    lines = []
    for c, marker_id in zip(corners, ids):
        line = f"id {marker_id}: corners {np.round(c[0].astype(np.float64), 2).tolist()}"
        if camera is not None and camera.image_size == (frame.shape[1], frame.shape[0]):
            pose = visnav.aruco.estimate_pose(c, marker_length_m, camera)
            cv2.drawFrameAxes(out, camera.camera_matrix, camera.dist_coeffs, pose.best.rvec,
                              pose.best.tvec, marker_length_m / 2)
            t = pose.best.t_m
            line += (f"  t_m [{t[0]:.3f}, {t[1]:.3f}, {t[2]:.3f}]"
                     f"{'  (ambiguous)' if pose.ambiguous else ''}")
        lines.append(line)
    return out, lines


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    src = ap.add_mutually_exclusive_group(required=True)
    src.add_argument("--camera", type=int, help="webcam index for cv2.VideoCapture")
    src.add_argument("--images", type=Path, help="folder of images (or one image)")
    ap.add_argument("--dict", default="DICT_6X6_250", help="OpenCV dictionary name")
    ap.add_argument("--calib", type=Path, help="camera calibration (OpenCV YAML/XML or ROS "
                    "camera_info): draw each marker's pose")
    ap.add_argument("--marker-length", type=float, default=0.07,
                    help="marker side, metres (with --calib)")
    ap.add_argument("--out", type=Path, help="write the drawn images here instead of showing them")
    ap.add_argument("--frames", type=int, default=0, help="with --camera: stop after N frames")
    args = ap.parse_args()

    detector = visnav.aruco.Detector(args.dict)
    camera = None
    if args.calib is not None:
        camera = visnav.camera.read(args.calib)
    if args.out is not None:
        args.out.mkdir(parents=True, exist_ok=True)

    def show(name, frame):
        drawn, lines = draw(frame, detector, camera, args.marker_length)
        print(f"{name}: {len(lines)} markers")
        for line in lines:
            print("  " + line)
        if args.out is not None:
            cv2.imwrite(str(args.out / f"{Path(name).stem}_markers.png"), drawn)
            return True
        cv2.imshow("visnav markers", drawn)
        return cv2.waitKey(0 if args.images else 1) & 0xFF not in (27, ord("q"))

    if args.images is not None:
        files = [args.images] if args.images.is_file() else sorted(
            p for p in args.images.iterdir() if p.suffix.lower() in IMAGE_SUFFIXES)
        if not files:
            sys.exit(f"no images in {args.images}")
        for f in files:
            frame = cv2.imread(str(f))
            if frame is None:
                print(f"{f}: not an image, skipped", file=sys.stderr)
                continue
            if not show(f.name, frame):
                break
        return
    cap = cv2.VideoCapture(args.camera)
    if not cap.isOpened():
        sys.exit(f"cannot open camera {args.camera}")
    n = 0
    while True:
        ok, frame = cap.read()
        if not ok or not show(f"frame_{n:05d}", frame):
            break
        n += 1
        if args.frames and n >= args.frames:
            break
    cap.release()


if __name__ == "__main__":
    main()
