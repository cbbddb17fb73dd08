#!/usr/bin/env python3
"""Golden vectors for visnav-geom, produced by OpenCV.

Writes JSON files under crates/visnav-geom/tests/golden/ (each records the OpenCV version and
the seed). Run from the repository root:

    python3 tools/golden/gen_geom.py

Pinned to OpenCV 5.1.0 (opencv-contrib-python-headless==5.1.0.95) and numpy's seeded
generator, so a rerun reproduces the files byte for byte on the same versions.
"""
import json
import os

import cv2
import numpy as np

from golden_common import CAMERAS, require_opencv

SEED = 20261213
OUT = os.path.join(os.path.dirname(__file__), "..", "..", "crates", "visnav-geom", "tests", "golden")

require_opencv("gen_geom.py")

rng = np.random.default_rng(SEED)
cv2.setNumThreads(1)



def kmat(c):
    return np.array(c["K"], dtype=np.float64).reshape(3, 3)


def dvec(c):
    return np.array(c["D"], dtype=np.float64)


def rows(m):
    return np.asarray(m, dtype=np.float64).reshape(-1).tolist()


def write(name, payload):
    payload = {"opencv_version": cv2.__version__, "generator": "tools/golden/gen_geom.py",
               "seed": SEED, **payload}
    path = os.path.join(OUT, name)
    with open(path, "w") as f:
        json.dump(payload, f, separators=(",", ":"))
    print(f"wrote {path} ({os.path.getsize(path)} bytes)")


def camera_json(name):
    c = CAMERAS[name]
    return {"name": name, "width": c["width"], "height": c["height"], "K": c["K"], "D": c["D"]}


def random_pixels(c, n, margin=0.0):
    u = rng.uniform(-margin, c["width"] - 1 + margin, n)
    v = rng.uniform(-margin, c["height"] - 1 + margin, n)
    # Always include the four corners and the centre.
    extra = np.array([[0, 0], [c["width"] - 1, 0], [0, c["height"] - 1],
                      [c["width"] - 1, c["height"] - 1], [(c["width"] - 1) / 2, (c["height"] - 1) / 2]])
    return np.vstack([extra, np.stack([u, v], axis=1)])


def gen_project():
    cases = []
    for name, c in CAMERAS.items():
        K, D = kmat(c), dvec(c)
        # Points spread over the field of view (normalized coords from undistorting pixels
        # slightly inside the image) at depths 0.1 to 15 m, then moved into a world frame.
        px = random_pixels(c, 300, margin=-5.0)
        und = cv2.undistortPoints(px.reshape(-1, 1, 2), K, D, criteria=(
            cv2.TERM_CRITERIA_COUNT | cv2.TERM_CRITERIA_EPS, 1000, 1e-15)).reshape(-1, 2)
        z = rng.uniform(0.1, 15.0, len(und))
        pc = np.stack([und[:, 0] * z, und[:, 1] * z, z], axis=1)
        pc[:, :2] += rng.normal(0, 0.01, (len(pc), 2)) * z[:, None]
        rvec = rng.normal(0, 0.6, 3)
        tvec = rng.normal(0, 1.0, 3)
        Rm, _ = cv2.Rodrigues(rvec)
        pw = (Rm.T @ (pc - tvec).T).T  # camera_from_world = (rvec, tvec)
        out, _ = cv2.projectPoints(pw.reshape(-1, 1, 3), rvec, tvec, K, D)
        cases.append({"camera": camera_json(name), "rvec": rvec.tolist(), "tvec": tvec.tolist(),
                      "points_world": pw.tolist(), "pixels": out.reshape(-1, 2).tolist()})
    write("project.json", {"cases": cases})


def gen_undistort():
    cases = []
    crit = (cv2.TERM_CRITERIA_COUNT | cv2.TERM_CRITERIA_EPS, 1000, 1e-15)
    for name, c in CAMERAS.items():
        K, D = kmat(c), dvec(c)
        px = random_pixels(c, 300)
        for variant in ("plain", "RP"):
            if variant == "plain":
                R, P = None, None
            else:
                R, _ = cv2.Rodrigues(rng.normal(0, 0.05, 3))
                P = K.copy()
                P[0, 0] *= 0.9
                P[1, 1] *= 0.9
                P[0, 2] += 3.0
            out = cv2.undistortPoints(px.reshape(-1, 1, 2), K, D, R=R, P=P, criteria=crit).reshape(-1, 2)
            default = cv2.undistortPoints(px.reshape(-1, 1, 2), K, D, R=R, P=P).reshape(-1, 2)
            # Keep only points where OpenCV's answer reprojects to the input (it converged).
            und = cv2.undistortPoints(px.reshape(-1, 1, 2), K, D, criteria=crit).reshape(-1, 2)
            pts3 = np.hstack([und, np.ones((len(und), 1))])
            back, _ = cv2.projectPoints(pts3.reshape(-1, 1, 3), np.zeros(3), np.zeros(3), K, D)
            err = np.linalg.norm(back.reshape(-1, 2) - px, axis=1)
            keep = err < 1e-9
            cases.append({"camera": camera_json(name), "R": None if R is None else rows(R),
                          "P": None if P is None else rows(P), "pixels": px[keep].tolist(),
                          "undistorted": out[keep].tolist(),
                          "opencv_default_5_iterations": default[keep].tolist(),
                          "dropped_not_converged": int((~keep).sum())})
    write("undistort.json", {"criteria": "COUNT|EPS, 1000, 1e-15", "cases": cases})


def random_rig(vertical=False):
    names = ["opencv_stereo_left", "aruco_charuco", "lander_portrait"]
    base = CAMERAS[names[rng.integers(0, len(names))]]
    K1 = kmat(base).copy()
    K2 = kmat(base).copy()
    for K in (K1, K2):
        K[0, 0] *= rng.uniform(0.97, 1.03)
        K[1, 1] = K[0, 0] * rng.uniform(0.99, 1.01)
        K[0, 2] += rng.uniform(-8, 8)
        K[1, 2] += rng.uniform(-8, 8)
    D1 = dvec(base) * rng.uniform(0.8, 1.2, 5)
    D2 = dvec(base) * rng.uniform(0.8, 1.2, 5)
    R, _ = cv2.Rodrigues(rng.normal(0, 0.05, 3))
    if vertical:
        T = np.array([rng.normal(0, 0.01), -rng.uniform(0.2, 0.5), rng.normal(0, 0.01)])
    else:
        T = np.array([-rng.uniform(0.1, 0.5), rng.normal(0, 0.01), rng.normal(0, 0.01)])
    return base["width"], base["height"], K1, D1, K2, D2, R, T


def gen_rectify():
    cases = []
    maps = []
    for i in range(10):
        w, h, K1, D1, K2, D2, R, T = random_rig(vertical=(i % 5 == 4))
        for alpha in (-1.0, 0.0, 0.5, 1.0):
            for zero in (True, False):
                for new_size in ((0, 0), (int(w * 1.25), int(h * 1.25))) if alpha == 0.5 else ((0, 0),):
                    flags = cv2.CALIB_ZERO_DISPARITY if zero else 0
                    R1, R2, P1, P2, Q, roi1, roi2 = cv2.stereoRectify(
                        K1, D1, K2, D2, (w, h), R, T.reshape(3, 1), flags=flags, alpha=alpha, newImageSize=new_size)
                    cases.append({"width": w, "height": h, "K1": rows(K1), "D1": D1.tolist(),
                                  "K2": rows(K2), "D2": D2.tolist(), "R": rows(R), "T": T.tolist(),
                                  "zero_disparity": zero, "alpha": alpha, "new_size": list(new_size),
                                  "R1": rows(R1), "R2": rows(R2), "P1": rows(P1), "P2": rows(P2),
                                  "Q": rows(Q), "roi1": list(roi1), "roi2": list(roi2)})
                    if i < 3 and alpha in (0.0, 1.0) and zero:
                        size = (w, h)
                        mx, my = cv2.initUndistortRectifyMap(K1, D1, R1, P1, size, cv2.CV_32FC1)
                        idx = rng.choice(w * h, 1500, replace=False)
                        idx = np.sort(np.concatenate([idx, [0, w - 1, w * h - w, w * h - 1]]))
                        maps.append({"K": rows(K1), "D": D1.tolist(), "R": rows(R1), "P": rows(P1),
                                     "width": w, "height": h, "indices": idx.tolist(),
                                     "map_x": mx.reshape(-1)[idx].astype(np.float64).tolist(),
                                     "map_y": my.reshape(-1)[idx].astype(np.float64).tolist()})
    write("rectify.json", {"cases": cases})
    write("maps.json", {"map_type": "CV_32FC1", "cases": maps})


def gen_triangulate():
    cases = []
    for i in range(4):
        K = kmat(CAMERAS["opencv_stereo_left"])
        R, _ = cv2.Rodrigues(rng.normal(0, 0.1, 3))
        T = np.array([-rng.uniform(0.1, 0.6), rng.normal(0, 0.02), rng.normal(0, 0.02)])
        P1 = K @ np.hstack([np.eye(3), np.zeros((3, 1))])
        P2 = K @ np.hstack([R, T.reshape(3, 1)])
        n = 150
        X = np.stack([rng.uniform(-2, 2, n), rng.uniform(-1.5, 1.5, n), rng.uniform(0.5, 15, n)], axis=1)
        Xh = np.hstack([X, np.ones((n, 1))])
        x1 = (P1 @ Xh.T)
        x2 = (P2 @ Xh.T)
        x1 = (x1[:2] / x1[2]).T + rng.normal(0, 0.5 if i % 2 else 0.0, (n, 2))
        x2 = (x2[:2] / x2[2]).T + rng.normal(0, 0.5 if i % 2 else 0.0, (n, 2))
        H = cv2.triangulatePoints(P1, P2, x1.T.copy(), x2.T.copy())
        Xo = (H[:3] / H[3]).T
        cases.append({"P1": rows(P1), "P2": rows(P2), "x1": x1.tolist(), "x2": x2.tolist(),
                      "points": Xo.tolist(), "homogeneous": H.T.tolist()})
    write("triangulate.json", {"cases": cases})


def gen_rodrigues():
    rvecs = []
    for _ in range(200):
        axis = rng.normal(size=3)
        axis /= np.linalg.norm(axis)
        rvecs.append(axis * rng.uniform(0, np.pi))
    # Angles near 0 and pi on both sides of OpenCV's sin(theta) < 1e-5 branch, but not on its
    # knife edge (eps = 1e-5 itself), where the last bits of the SVD decide the branch.
    for eps in (0.0, 1e-17, 1e-12, 1e-8, 1e-6, 5e-6, 2e-5, 1e-4):
        for _ in range(3):
            axis = rng.normal(size=3)
            axis /= np.linalg.norm(axis)
            rvecs.append(axis * eps)
            rvecs.append(axis * (np.pi - eps))
    for axis in np.eye(3).tolist() + [[1, 1, 0], [0, -1, 1], [1, -1, -1]]:
        a = np.array(axis, dtype=np.float64)
        rvecs.append(a / np.linalg.norm(a) * np.pi)
    vec_to_mat = []
    mat_to_vec = []
    for r in rvecs:
        M, _ = cv2.Rodrigues(np.asarray(r, dtype=np.float64))
        back, _ = cv2.Rodrigues(M)
        vec_to_mat.append({"rvec": list(map(float, r)), "R": rows(M)})
        mat_to_vec.append({"R": rows(M), "rvec": back.reshape(-1).tolist()})
    write("rodrigues.json", {"vec_to_mat": vec_to_mat, "mat_to_vec": mat_to_vec})


if __name__ == "__main__":
    os.makedirs(OUT, exist_ok=True)
    gen_project()
    gen_undistort()
    gen_rectify()
    gen_triangulate()
    gen_rodrigues()
