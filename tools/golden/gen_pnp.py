#!/usr/bin/env python3
"""Golden vectors for visnav-pose's general PnP, produced by OpenCV's solvePnP.

Writes crates/visnav-pose/tests/golden/pnp.json (with the OpenCV version and the seed). Run
from the repository root:

    python3 tools/golden/gen_pnp.py

Pinned to OpenCV 5.1.0 (opencv-contrib-python-headless==5.1.0.95) and numpy's seeded
generator, so a rerun reproduces the file byte for byte on the same versions.

Cases: four cameras with distortion (two real calibrations, an 8-coefficient rational model,
the lander's portrait camera) times six point sets (random non-planar boxes of 6, 12 and 40
points; a 7x5 chessboard with its origin at a corner, a 7 cm square marker, 10 random points on
a plane), each noise-free and with Gaussian pixel noise of 0.5 px per coordinate. Each case
stores the truth (rvec, tvec: camera_from_object) and cv2.solvePnP's result for
SOLVEPNP_EPNP, SOLVEPNP_ITERATIVE and SOLVEPNP_SQPNP with the RMS over the points of the pixel
distance to its reprojection (cv2.projectPoints), `rms_px`.
"""
import json
import os

import cv2
import numpy as np

from golden_common import CAMERAS, require_opencv

SEED = 20261214
NOISE_PX = 0.5
OUT = os.path.join(os.path.dirname(__file__), "..", "..", "crates", "visnav-pose", "tests", "golden")

require_opencv("gen_pnp.py")

rng = np.random.default_rng(SEED)
cv2.setNumThreads(1)


METHODS = {"epnp": cv2.SOLVEPNP_EPNP, "iterative": cv2.SOLVEPNP_ITERATIVE, "sqpnp": cv2.SOLVEPNP_SQPNP}


def kmat(c):
    return np.array(c["K"], dtype=np.float64).reshape(3, 3)


def dvec(c):
    return np.array(c["D"], dtype=np.float64)


def random_rotation():
    axis = rng.normal(size=3)
    axis /= np.linalg.norm(axis)
    return axis * rng.uniform(0.0, np.pi)


def visible(c, obj, rvec, tvec, margin=10.0):
    """Pixels of obj, or None when a point is behind the camera or outside the image (less a
    margin), where the distortion polynomial is no longer a lens model."""
    R, _ = cv2.Rodrigues(rvec)
    pc = obj @ R.T + tvec
    if np.any(pc[:, 2] < 0.2):
        return None
    px, _ = cv2.projectPoints(obj.reshape(-1, 1, 3), rvec, tvec, kmat(c), dvec(c))
    px = px.reshape(-1, 2)
    ok = ((px[:, 0] >= margin) & (px[:, 0] <= c["width"] - 1 - margin)
          & (px[:, 1] >= margin) & (px[:, 1] <= c["height"] - 1 - margin))
    # Stay inside the normalised radius where the lens model is monotonic (OpenCV's and
    # VisNav's undistortion both need it): well inside the field of view.
    x = pc[:, :2] / pc[:, 2:]
    ok &= np.hypot(x[:, 0], x[:, 1]) < 0.55
    return px if np.all(ok) else None


def object_set(kind):
    if kind.startswith("box"):
        n = int(kind[3:])
        size = rng.uniform(0.2, 0.6)
        centre = rng.normal(0, 0.3, 3)
        return centre + rng.uniform(-size, size, (n, 3))
    if kind == "chessboard":
        xs, ys = np.meshgrid(np.arange(7) * 0.03, np.arange(5) * 0.03)
        return np.stack([xs.ravel(), ys.ravel(), np.zeros(35)], axis=1)
    if kind == "square":
        h = 0.035
        return np.array([[-h, h, 0], [h, h, 0], [h, -h, 0], [-h, -h, 0]], dtype=np.float64)
    if kind == "plane10":
        return np.concatenate([rng.uniform(-0.25, 0.25, (10, 2)), np.zeros((10, 1))], axis=1)
    raise ValueError(kind)


def pose_for(c, obj):
    """A random pose that puts every point well inside the image."""
    ext = np.max(np.linalg.norm(obj - obj.mean(axis=0), axis=1))
    for _ in range(100000):
        rvec = random_rotation()
        R, _ = cv2.Rodrigues(rvec)
        z = rng.uniform(3.0, 8.0) * ext + 0.1
        centre_in_camera = np.array([rng.uniform(-0.2, 0.2) * z, rng.uniform(-0.2, 0.2) * z, z])
        tvec = centre_in_camera - R @ obj.mean(axis=0)
        # Planar targets: keep the plane within 75 deg of facing the camera.
        if np.allclose(obj[:, 2], 0.0):
            normal = R[:, 2]
            view = centre_in_camera / np.linalg.norm(centre_in_camera)
            if abs(normal @ view) < np.cos(np.radians(75)):
                continue
        px = visible(c, obj, rvec, tvec)
        if px is not None:
            return rvec, tvec, px
    raise RuntimeError("no visible pose")


def rms_px(obj, px, K, D, rvec, tvec):
    proj, _ = cv2.projectPoints(obj.reshape(-1, 1, 3), rvec, tvec, K, D)
    d = proj.reshape(-1, 2) - px
    return float(np.sqrt(np.mean(np.sum(d * d, axis=1))))


def main():
    cases = []
    for cam_name, c in CAMERAS.items():
        K, D = kmat(c), dvec(c)
        for kind in ("box6", "box12", "box40", "chessboard", "square", "plane10"):
            obj = object_set(kind)
            rvec, tvec, px = pose_for(c, obj)
            for noise in (0.0, NOISE_PX):
                img = px + rng.normal(0, noise, px.shape) if noise > 0 else px.copy()
                results = {}
                for mname, flag in METHODS.items():
                    ok, r, t = cv2.solvePnP(obj.reshape(-1, 1, 3), img.reshape(-1, 1, 2), K, D, flags=flag)
                    if not ok:
                        results[mname] = None
                        continue
                    r, t = r.reshape(-1), t.reshape(-1)
                    results[mname] = {"rvec": r.tolist(), "tvec": t.tolist(),
                                      "rms_px": rms_px(obj, img, K, D, r, t)}
                cases.append({
                    "name": f"{cam_name}/{kind}/noise{noise}",
                    "camera": {"name": cam_name, "width": c["width"], "height": c["height"],
                               "K": c["K"], "D": c["D"]},
                    "planar": bool(np.allclose(obj[:, 2], 0.0)), "noise_px": noise,
                    "object": obj.tolist(), "image_px": img.tolist(),
                    "truth": {"rvec": rvec.tolist(), "tvec": tvec.tolist()},
                    "opencv": results,
                })
    payload = {"opencv_version": cv2.__version__, "generator": "tools/golden/gen_pnp.py",
               "seed": SEED, "cases": cases}
    os.makedirs(OUT, exist_ok=True)
    path = os.path.join(OUT, "pnp.json")
    with open(path, "w") as f:
        json.dump(payload, f, separators=(",", ":"))
    print(f"wrote {path} ({os.path.getsize(path)} bytes, {len(cases)} cases)")


if __name__ == "__main__":
    main()
