#!/usr/bin/env python3
"""Golden vectors for visnav-geom's lens models beyond the 5/8-coefficient ones gen_geom.py
covers, produced by OpenCV:

- crates/visnav-geom/tests/golden/fisheye.json: cv2.fisheye.projectPoints with its Jacobian,
  and cv2.fisheye.undistortPoints solved to convergence;
- crates/visnav-geom/tests/golden/thin_prism.json and tilted.json: cv2.projectPoints with a
  12-coefficient (rational + thin prism) and a 14-coefficient (tilted sensor) model and its
  Jacobian, and cv2.undistortPoints to convergence.

Run from the repository root:

    python3 tools/golden/gen_lens_models.py

Seeded; pinned to OpenCV 5.1.0, so a rerun reproduces the file on the same versions.
Cameras: a 1280x960 navcam-like lens of about 180 degrees (fx 380) and a 640x480 wide lens
with skew (alpha 0.002), points up to 80 degrees off axis.
"""
import json
import os

import cv2
import numpy as np

from golden_common import require_opencv

SEED = 20261220
GOLDEN = os.path.join(os.path.dirname(__file__), "..", "..", "crates", "visnav-geom", "tests", "golden")
OUT = os.path.join(GOLDEN, "fisheye.json")
CAMERAS = [
    {"name": "navcam_1280", "width": 1280, "height": 960, "fx": 380.0, "fy": 381.5, "cx": 641.0,
     "cy": 478.0, "alpha": 0.0, "D": [-0.0213, 0.0041, -0.00112, 0.00021]},
    {"name": "wide_640", "width": 640, "height": 480, "fx": 250.0, "fy": 249.0, "cx": 318.0,
     "cy": 243.5, "alpha": 0.002, "D": [0.052, -0.031, 0.012, -0.0023]},
]


def main():
    require_opencv("gen_lens_models.py")
    cv2.setNumThreads(1)
    rng = np.random.default_rng(SEED)
    cases = []
    for c in CAMERAS:
        K = np.array([[c["fx"], c["alpha"] * c["fx"], c["cx"]], [0, c["fy"], c["cy"]], [0, 0, 1.0]])
        D = np.array(c["D"], dtype=np.float64)
        n = 100
        theta = np.radians(rng.uniform(0.0, 80.0, n))
        phi = rng.uniform(-np.pi, np.pi, n)
        depth = rng.uniform(0.2, 20.0, n)
        pc = np.stack([np.tan(theta) * np.cos(phi), np.tan(theta) * np.sin(phi), np.ones(n)], axis=1) * depth[:, None]
        rvec = rng.normal(0, 0.5, 3)
        tvec = rng.normal(0, 1.0, 3)
        R, _ = cv2.Rodrigues(rvec)
        pw = (R.T @ (pc - tvec).T).T
        px, jac = cv2.fisheye.projectPoints(pw.reshape(-1, 1, 3), rvec, tvec, K, D, alpha=c["alpha"])
        px = px.reshape(-1, 2)
        crit = (cv2.TERM_CRITERIA_COUNT | cv2.TERM_CRITERIA_EPS, 100, 1e-15)
        und = cv2.fisheye.undistortPoints(px.reshape(-1, 1, 2), K, D, criteria=crit).reshape(-1, 2)
        cases.append({
            "camera": {**c, "K": K.reshape(-1).tolist()},
            "rvec": rvec.tolist(), "tvec": tvec.tolist(), "points_world": pw.tolist(),
            "points_camera": pc.tolist(), "pixels": px.tolist(),
            # Columns f (2), c (2), k (4), om (3), T (3), alpha (1), rows u0 v0 u1 v1 ...
            "jacobian": jac.tolist(), "undistorted": und.tolist(),
        })
    payload = {"opencv_version": cv2.__version__, "generator": "tools/golden/gen_lens_models.py",
               "seed": SEED, "undistort_criteria": "COUNT|EPS, 100, 1e-15", "cases": cases}
    with open(OUT, "w") as f:
        json.dump(payload, f, separators=(",", ":"))
    print(f"wrote {os.path.normpath(OUT)} ({os.path.getsize(OUT)} bytes)")
    thin_prism(rng)


def thin_prism(rng):
    standard_model(rng, "thin_prism.json",
                   [-0.21, 0.08, 0.0011, -0.0006, -0.01, 0.02, -0.01, 0.004, 0.0031, -0.0012, -0.0024, 0.0009])
    # The same with a sensor tilted by 2 and -1.1 degrees (CALIB_TILTED_MODEL, 14 coefficients).
    standard_model(rng, "tilted.json",
                   [-0.21, 0.08, 0.0011, -0.0006, -0.01, 0.02, -0.01, 0.004, 0.0031, -0.0012, -0.0024, 0.0009,
                    0.035, -0.02])


def standard_model(rng, name, dist):
    K = np.array([[610.0, 0.0, 398.0], [0.0, 612.0, 301.0], [0.0, 0.0, 1.0]])
    D = np.array(dist)
    n = 150
    u = rng.uniform(0, 799, n)
    v = rng.uniform(0, 599, n)
    crit = (cv2.TERM_CRITERIA_COUNT | cv2.TERM_CRITERIA_EPS, 1000, 1e-15)
    und = cv2.undistortPoints(np.stack([u, v], 1).reshape(-1, 1, 2), K, D, criteria=crit).reshape(-1, 2)
    z = rng.uniform(0.3, 10.0, n)
    pc = np.stack([und[:, 0] * z, und[:, 1] * z, z], axis=1)
    rvec = rng.normal(0, 0.4, 3)
    tvec = rng.normal(0, 1.0, 3)
    R, _ = cv2.Rodrigues(rvec)
    pw = (R.T @ (pc - tvec).T).T
    px, jac = cv2.projectPoints(pw.reshape(-1, 1, 3), rvec, tvec, K, D)
    px = px.reshape(-1, 2)
    back = cv2.undistortPoints(px.reshape(-1, 1, 2), K, D, criteria=crit).reshape(-1, 2)
    payload = {"opencv_version": cv2.__version__, "generator": "tools/golden/gen_lens_models.py",
               "camera": {"width": 800, "height": 600, "K": K.reshape(-1).tolist(), "D": D.tolist()},
               "rvec": rvec.tolist(), "tvec": tvec.tolist(), "points_world": pw.tolist(),
               "points_camera": pc.tolist(), "pixels": px.tolist(),
               # Columns rvec (3), tvec (3), f (2), c (2), then the 12 coefficients.
               "jacobian": jac.tolist(), "undistorted": back.tolist()}
    out = os.path.join(GOLDEN, name)
    with open(out, "w") as f:
        json.dump(payload, f, separators=(",", ":"))
    print(f"wrote {os.path.normpath(out)} ({os.path.getsize(out)} bytes)")


if __name__ == "__main__":
    main()
