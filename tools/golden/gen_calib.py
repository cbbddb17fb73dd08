#!/usr/bin/env python3
"""Generate the OpenCV reference that crates/visnav-calib/tests/opencv_chessboard.rs compares
against: OpenCV's chessboard corners on the 13 canonical pairs of
../shared/realdata/opencv_stereo_chessboard_9x6 (the list in stereo_calib.xml), and OpenCV's
mono and stereo calibrations from those corners.

Run from the repository root:

    python3 tools/golden/gen_calib.py

Deterministic (no randomness). Corners: findChessboardCorners (adaptive threshold, normalise)
then cornerSubPix (11x11 window, 30 iterations or 0.01 px), as OpenCV's stereo_calib.cpp sample
does. Square 0.025 m (the value of OpenCV's left_intrinsics.yml).

Calibrations, each with its flags written next to the result:
- mono, flags 0 (fx, fy, cx, cy, k1 k2 p1 p2 k3), for each camera;
- stereo with both cameras' intrinsics fixed at their mono results (CALIB_FIX_INTRINSIC);
- stereo with the intrinsics refined jointly from the mono results (CALIB_USE_INTRINSIC_GUESS).
"""

import json
import os
import time
import xml.etree.ElementTree as ET

import cv2
import numpy as np

from golden_common import require_opencv

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
DATA = os.path.join(ROOT, "..", "shared", "realdata", "opencv_stereo_chessboard_9x6")
OUT = os.path.join(ROOT, "crates", "visnav-calib", "tests", "golden", "opencv_chessboard_9x6.json")
PATTERN = (9, 6)
SQUARE = 0.025
CRITERIA = (cv2.TERM_CRITERIA_EPS + cv2.TERM_CRITERIA_MAX_ITER, 30, 0.01)


def image_list():
    root = ET.parse(os.path.join(DATA, "opencv_samples_data", "stereo_calib.xml")).getroot()
    names = root.find("imagelist").text.split()
    names = [n.strip('"') for n in names]
    return list(zip(names[0::2], names[1::2]))


def find(path):
    img = cv2.imread(path, cv2.IMREAD_GRAYSCALE)
    if img is None:
        raise SystemExit(f"gen_calib.py: cannot read {path}")
    flags = cv2.CALIB_CB_ADAPTIVE_THRESH | cv2.CALIB_CB_NORMALIZE_IMAGE
    ok, corners = cv2.findChessboardCorners(img, PATTERN, flags=flags)
    if not ok:
        return img, None
    corners = cv2.cornerSubPix(img, corners, (11, 11), (-1, -1), CRITERIA)
    return img, corners


def board_points():
    pts = np.zeros((PATTERN[0] * PATTERN[1], 3), np.float32)
    pts[:, :2] = np.mgrid[0:PATTERN[0], 0:PATTERN[1]].T.reshape(-1, 2) * SQUARE
    return pts


def mono(obj, img_pts, size):
    t0 = time.perf_counter()
    res = cv2.calibrateCameraExtended(obj, img_pts, size, None, None, flags=0)
    dt = time.perf_counter() - t0
    rms, k, d, rvecs, tvecs, std_in, _std_ex, per_view = res
    return {
        "flags": 0, "rms_px": rms, "camera_matrix": k.reshape(-1).tolist(),
        "distortion_coefficients": d.reshape(-1).tolist(),
        "std_dev_intrinsics": std_in.reshape(-1)[:9].tolist(),
        "per_view_rms_px": per_view.reshape(-1).tolist(),
        "rvecs": [r.reshape(-1).tolist() for r in rvecs],
        "tvecs": [t.reshape(-1).tolist() for t in tvecs],
        "seconds": dt,
    }, k, d


def stereo(obj, lp, rp, k1, d1, k2, d2, size, flags, name):
    t0 = time.perf_counter()
    res = cv2.stereoCalibrate(obj, lp, rp, k1.copy(), d1.copy(), k2.copy(), d2.copy(), size,
                              flags=flags, criteria=(cv2.TERM_CRITERIA_COUNT + cv2.TERM_CRITERIA_EPS, 100, 1e-6))
    dt = time.perf_counter() - t0
    rms, k1o, d1o, k2o, d2o, r, t, e, f = res
    return {
        "flags": name, "rms_px": rms, "K1": k1o.reshape(-1).tolist(), "D1": d1o.reshape(-1).tolist(),
        "K2": k2o.reshape(-1).tolist(), "D2": d2o.reshape(-1).tolist(),
        "R": r.reshape(-1).tolist(), "T": t.reshape(-1).tolist(),
        "E": e.reshape(-1).tolist(), "F": f.reshape(-1).tolist(), "seconds": dt,
    }


FISHEYE_OUT = os.path.join(ROOT, "crates", "visnav-calib", "tests", "golden", "fisheye_synthetic.json")


def fisheye_synthetic():
    """A 1280x960 fisheye camera (about 170 degrees) sees a 9x6 board of 25 mm squares from 16
    poses that bring corners out to 75 degrees off axis; corners are projected with
    cv2.fisheye.projectPoints plus Gaussian noise (0.15 px, seeded), then cv2.fisheye.calibrate
    (CALIB_RECOMPUTE_EXTRINSIC | CALIB_FIX_SKEW) calibrates from them."""
    rng = np.random.default_rng(20261220)
    K = np.array([[370.0, 0.0, 644.5], [0.0, 371.2, 477.0], [0.0, 0.0, 1.0]])
    D = np.array([-0.0213, 0.0041, -0.00112, 0.00021])
    obj = board_points().astype(np.float64)
    centre = obj.mean(axis=0)
    views, obj_list, img_list = [], [], []
    while len(views) < 16:
        rvec = rng.normal(0, 0.5, 3)
        R, _ = cv2.Rodrigues(rvec)
        # Board centre placed along a ray up to 65 degrees off axis, 0.15-0.4 m away.
        th, ph = np.radians(rng.uniform(0, 65)), rng.uniform(-np.pi, np.pi)
        d = rng.uniform(0.15, 0.4)
        c = d * np.array([np.sin(th) * np.cos(ph), np.sin(th) * np.sin(ph), np.cos(th)])
        tvec = c - R @ centre
        pc = (R @ obj.T).T + tvec
        if np.any(pc[:, 2] <= 0.02) or (R @ np.array([0, 0, 1.0]))[2] > -0.2:
            continue  # behind the camera, or the board seen from its back
        px, _ = cv2.fisheye.projectPoints(obj.reshape(-1, 1, 3), rvec, tvec, K, D)
        px = px.reshape(-1, 2) + rng.normal(0, 0.15, (len(obj), 2))
        if np.any(px < 0) or np.any(px[:, 0] > 1279) or np.any(px[:, 1] > 959):
            continue
        views.append({"rvec": rvec.tolist(), "tvec": tvec.tolist(), "pixels": px.tolist()})
        obj_list.append(obj.reshape(-1, 1, 3))
        img_list.append(px.reshape(-1, 1, 2))
    flags = cv2.fisheye.CALIB_RECOMPUTE_EXTRINSIC | cv2.fisheye.CALIB_FIX_SKEW
    crit = (cv2.TERM_CRITERIA_COUNT + cv2.TERM_CRITERIA_EPS, 200, 1e-12)
    t0 = time.perf_counter()
    rms, k, d, _, _ = cv2.fisheye.calibrate(obj_list, img_list, (1280, 960), None, None, flags=flags, criteria=crit)
    dt = time.perf_counter() - t0
    out = {"generator": "tools/golden/gen_calib.py", "opencv_version": cv2.__version__,
           "image_size": [1280, 960], "noise_px": 0.15, "truth": {"K": K.reshape(-1).tolist(), "D": D.tolist()},
           "views": views, "opencv": {"flags": "CALIB_RECOMPUTE_EXTRINSIC|CALIB_FIX_SKEW", "rms_px": rms,
                                      "K": k.reshape(-1).tolist(), "D": d.reshape(-1).tolist(), "seconds": dt}}
    with open(FISHEYE_OUT, "w") as f:
        json.dump(out, f, indent=1)
        f.write("\n")
    print(f"fisheye: {len(views)} views, OpenCV rms {rms:.4f}, fx {k[0, 0]:.3f} (truth 370), D {d.ravel()}")


THIN_PRISM_OUT = os.path.join(ROOT, "crates", "visnav-calib", "tests", "golden", "thin_prism_synthetic.json")
TILTED_OUT = os.path.join(ROOT, "crates", "visnav-calib", "tests", "golden", "tilted_synthetic.json")


def thin_prism_synthetic():
    """A 800x600 camera with a 12-coefficient model (rational + thin prism) sees the 9x6 board
    from 20 poses; corners projected with cv2.projectPoints plus 0.1 px noise (seeded), then
    calibrateCamera (CALIB_RATIONAL_MODEL | CALIB_THIN_PRISM_MODEL) from them; the same with
    the sensor tilted (14 coefficients, CALIB_TILTED_MODEL too)."""
    prism = [-0.21, 0.08, 0.0011, -0.0006, -0.01, 0.02, -0.01, 0.004, 0.0031, -0.0012, -0.0024, 0.0009]
    synthetic_standard(THIN_PRISM_OUT, prism, cv2.CALIB_RATIONAL_MODEL | cv2.CALIB_THIN_PRISM_MODEL,
                       "CALIB_RATIONAL_MODEL|CALIB_THIN_PRISM_MODEL")
    synthetic_standard(TILTED_OUT, prism + [0.035, -0.02],
                       cv2.CALIB_RATIONAL_MODEL | cv2.CALIB_THIN_PRISM_MODEL | cv2.CALIB_TILTED_MODEL,
                       "CALIB_RATIONAL_MODEL|CALIB_THIN_PRISM_MODEL|CALIB_TILTED_MODEL")


def synthetic_standard(path, dist, flags, flag_names):
    rng = np.random.default_rng(20261221)
    K = np.array([[610.0, 0.0, 398.0], [0.0, 612.0, 301.0], [0.0, 0.0, 1.0]])
    D = np.array(dist)
    obj = board_points().astype(np.float64)
    centre = obj.mean(axis=0)
    views, obj_list, img_list = [], [], []
    while len(views) < 20:
        rvec = rng.normal(0, 0.45, 3)
        R, _ = cv2.Rodrigues(rvec)
        c = np.array([rng.uniform(-0.12, 0.12), rng.uniform(-0.09, 0.09), rng.uniform(0.3, 0.5)])
        tvec = c - R @ centre
        if (R @ np.array([0, 0, 1.0]))[2] > -0.3:
            continue
        px, _ = cv2.projectPoints(obj.reshape(-1, 1, 3), rvec, tvec, K, D)
        px = px.reshape(-1, 2) + rng.normal(0, 0.1, (len(obj), 2))
        if np.any(px < 0) or np.any(px[:, 0] > 799) or np.any(px[:, 1] > 599):
            continue
        views.append({"pixels": px.tolist()})
        obj_list.append(obj.astype(np.float32))
        img_list.append(px.astype(np.float32).reshape(-1, 1, 2))
    res = cv2.calibrateCameraExtended(obj_list, img_list, (800, 600), None, None, flags=flags)
    out = {"generator": "tools/golden/gen_calib.py", "opencv_version": cv2.__version__,
           "image_size": [800, 600], "noise_px": 0.1, "truth": {"K": K.reshape(-1).tolist(), "D": D.tolist()},
           "views": views, "opencv": {"flags": flag_names, "rms_px": res[0],
                                      "K": res[1].reshape(-1).tolist(), "D": res[2].reshape(-1).tolist()}}
    with open(path, "w") as f:
        json.dump(out, f, indent=1)
        f.write("\n")
    print(f"{os.path.basename(path)}: OpenCV rms {res[0]:.4f}, fx {res[1][0, 0]:.3f} (truth 610)")


FISHEYE_STEREO_OUT = os.path.join(ROOT, "crates", "visnav-calib", "tests", "golden", "fisheye_stereo_synthetic.json")


def fisheye_stereo_synthetic():
    """Two fisheye cameras 12 cm apart (the right one turned 3 degrees about y) see the 9x6
    board from 16 poses; corners by cv2.fisheye.projectPoints plus 0.15 px noise, with the
    truth (cv2.fisheye.stereoCalibrate is not run: OpenCV 5.1's fisheye.calibrate asserts on
    these views)."""
    rng = np.random.default_rng(20261222)
    K = np.array([[370.0, 0.0, 644.5], [0.0, 371.2, 477.0], [0.0, 0.0, 1.0]])
    D = np.array([-0.0213, 0.0041, -0.00112, 0.00021])
    R_rl, _ = cv2.Rodrigues(np.array([0.0, 0.0524, 0.0]))
    T_rl = np.array([-0.12, 0.0, 0.0])
    obj = board_points().astype(np.float64)
    centre = obj.mean(axis=0)
    views = []
    while len(views) < 16:
        rvec = rng.normal(0, 0.5, 3)
        R, _ = cv2.Rodrigues(rvec)
        th, ph = np.radians(rng.uniform(0, 50)), rng.uniform(-np.pi, np.pi)
        d = rng.uniform(0.25, 0.5)
        c = d * np.array([np.sin(th) * np.cos(ph), np.sin(th) * np.sin(ph), np.cos(th)])
        tvec = c - R @ centre
        if (R @ np.array([0, 0, 1.0]))[2] > -0.2:
            continue
        Rr = R_rl @ R
        tr = R_rl @ tvec + T_rl
        if np.any(((R @ obj.T).T + tvec)[:, 2] <= 0.05) or np.any(((Rr @ obj.T).T + tr)[:, 2] <= 0.05):
            continue
        rr, _ = cv2.Rodrigues(Rr)
        pl, _ = cv2.fisheye.projectPoints(obj.reshape(-1, 1, 3), rvec, tvec, K, D)
        pr, _ = cv2.fisheye.projectPoints(obj.reshape(-1, 1, 3), rr, tr, K, D)
        pl = pl.reshape(-1, 2) + rng.normal(0, 0.15, (len(obj), 2))
        pr = pr.reshape(-1, 2) + rng.normal(0, 0.15, (len(obj), 2))
        if any(np.any(p < 0) or np.any(p[:, 0] > 1279) or np.any(p[:, 1] > 959) for p in (pl, pr)):
            continue
        views.append({"left": pl.tolist(), "right": pr.tolist()})
    out = {"generator": "tools/golden/gen_calib.py", "opencv_version": cv2.__version__,
           "image_size": [1280, 960], "noise_px": 0.15,
           "truth": {"K": K.reshape(-1).tolist(), "D": D.tolist(), "R": R_rl.reshape(-1).tolist(), "T": T_rl.tolist()},
           "views": views}
    with open(FISHEYE_STEREO_OUT, "w") as f:
        json.dump(out, f, indent=1)
        f.write("\n")
    print(f"fisheye stereo: {len(views)} views")


def main():
    require_opencv("gen_calib.py")
    fisheye_stereo_synthetic()
    fisheye_synthetic()
    thin_prism_synthetic()
    cv2.setNumThreads(1)
    pairs = image_list()
    out = {"opencv_version": cv2.__version__, "generator": "tools/golden/gen_calib.py",
           "pattern": list(PATTERN), "square_m": SQUARE, "subpix_window": [11, 11], "views": []}
    t0 = time.perf_counter()
    size = None
    lp, rp = [], []
    for left, right in pairs:
        limg, lc = find(os.path.join(DATA, left))
        rimg, rc = find(os.path.join(DATA, right))
        size = (limg.shape[1], limg.shape[0])
        out["views"].append({
            "left": left, "right": right,
            "left_corners": None if lc is None else lc.reshape(-1, 2).tolist(),
            "right_corners": None if rc is None else rc.reshape(-1, 2).tolist(),
        })
        if lc is not None and rc is not None:
            lp.append(lc)
            rp.append(rc)
    out["find_seconds"] = time.perf_counter() - t0
    out["image_size"] = list(size)
    obj = [board_points() for _ in lp]
    out["pairs_used"] = len(lp)
    out["mono_left"], k1, d1 = mono(obj, lp, size)
    out["mono_right"], k2, d2 = mono(obj, rp, size)
    # The 8- and 12-coefficient models on the left camera.
    for key, flags in [("mono_left_rational", cv2.CALIB_RATIONAL_MODEL),
                       ("mono_left_thin_prism", cv2.CALIB_RATIONAL_MODEL | cv2.CALIB_THIN_PRISM_MODEL)]:
        res = cv2.calibrateCameraExtended(obj, lp, size, None, None, flags=flags)
        out[key] = {"flags": int(flags), "rms_px": res[0], "camera_matrix": res[1].reshape(-1).tolist(),
                    "distortion_coefficients": res[2].reshape(-1).tolist()}
    out["stereo_fix_intrinsic"] = stereo(obj, lp, rp, k1, d1, k2, d2, size,
                                         cv2.CALIB_FIX_INTRINSIC, "CALIB_FIX_INTRINSIC")
    out["stereo_refined"] = stereo(obj, lp, rp, k1, d1, k2, d2, size,
                                   cv2.CALIB_USE_INTRINSIC_GUESS, "CALIB_USE_INTRINSIC_GUESS")
    os.makedirs(os.path.dirname(OUT), exist_ok=True)
    with open(OUT, "w") as f:
        json.dump(out, f, indent=1)
        f.write("\n")
    print(f"{len(lp)} pairs; find {out['find_seconds']:.3f} s; left rms {out['mono_left']['rms_px']:.4f} "
          f"fx {k1[0, 0]:.3f}; right rms {out['mono_right']['rms_px']:.4f}; stereo fixed "
          f"{out['stereo_fix_intrinsic']['rms_px']:.4f}, refined {out['stereo_refined']['rms_px']:.4f} "
          f"T {out['stereo_refined']['T']}; mono {out['mono_left']['seconds']:.4f} s")
    print(f"wrote {os.path.normpath(OUT)}")


if __name__ == "__main__":
    main()
