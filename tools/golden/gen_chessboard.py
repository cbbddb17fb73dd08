#!/usr/bin/env python3
"""Generate the OpenCV golden vectors that crates/visnav-detect/tests/chessboard_realdata.rs
compares against: chessboard inner corners of the 28 photos of
../shared/realdata/opencv_stereo_chessboard_9x6 (9x6 inner corners).

Run from the repository root:

    python3 tools/golden/gen_chessboard.py          # writes the JSON
    python3 tools/golden/gen_chessboard.py --time   # also times OpenCV on one thread
    python3 tools/golden/gen_chessboard.py --peers OURS.json

`--peers` compares detectors by what calibration needs: cv2.calibrateCamera (5 coefficients)
on the 13 canonical views of each camera (pair 10 left out, as OpenCV's sample does) from
OpenCV's cornerSubPix corners, SB's (on the views SB finds), the `calib-targets` package's
(PyPI, when installed: `pip install calib-targets`) and ours, which
`VISNAV_CHESSBOARD_DUMP=OURS.json cargo test -p visnav-detect --test chessboard_realdata`
writes. A lower RMS reprojection error on the same views means corners that fit one camera
model better. It writes nothing.

Per image, three corner lists (OpenCV's order, pixel centres at integers):
- `corners`: cv2.findChessboardCorners(img, (9, 6), CALIB_CB_ADAPTIVE_THRESH |
  CALIB_CB_NORMALIZE_IMAGE) as it returns them (OpenCV's own quad corners, already refined
  inside findChessboardCorners);
- `subpix`: those corners after cv2.cornerSubPix(img, corners, (11, 11), (-1, -1),
  (EPS + MAX_ITER, 30, 0.01)), the classic calibration recipe;
- `sb`: cv2.findChessboardCornersSB(img, (9, 6)) with its own sub-pixel refinement.
A list is null where OpenCV does not find the board (`found` / `sb_found` false).

The photos are JPEG, and OpenCV's libjpeg and the Rust decoder differ by one grey level on
about 0.7 % of the pixels, so `subpix_parity` also holds a lossless case for exact parity of
cv2.cornerSubPix: a synthetic 400x300 board (drawn through a homography at 4x and area-averaged,
blurred, with an illumination ramp; `chessboard_subpix_parity.png`, made here, not a photo),
starting points a seeded 0.5 to 1.5 px from the true corners, and cornerSubPix's results for
three windows and zero zones.

`rotated` holds findChessboardCorners' corners on eight of the photos turned by 90, 180 and
270 deg (np.rot90, k = 1, 2, 3: lossless, so the Rust test turns the pixels the same way): the
order is the board's own, whatever the view.

`orders` checks the corner order on other pattern parities (OpenCV's order depends on them:
even x even, odd x odd, even x odd, square): synthetic boards with a white margin, rotated in
the image by 30, 150 and 250 deg with a mild perspective (`chessboard_order_COLSxROWS_DEG.png`,
made here), and findChessboardCorners' corners.

Deterministic: no randomness; a rerun with the same OpenCV writes the same file.
"""

import json
import os
import sys
import time

import cv2
import numpy as np

from golden_common import require_opencv

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
DATA = os.path.join(ROOT, "..", "shared", "realdata", "opencv_stereo_chessboard_9x6")
OUT = os.path.join(ROOT, "crates", "visnav-detect", "tests", "golden", "chessboard_9x6.json")
PATTERN = (9, 6)
FLAGS = cv2.CALIB_CB_ADAPTIVE_THRESH | cv2.CALIB_CB_NORMALIZE_IMAGE
CRITERIA = (cv2.TERM_CRITERIA_EPS + cv2.TERM_CRITERIA_MAX_ITER, 30, 0.01)
FILES = [f"{side}{i:02d}.jpg" for side in ("left", "right") for i in range(1, 15)]
ROTATED = [f"{side}{i:02d}.jpg" for side in ("left", "right") for i in range(1, 5)]


def as_list(corners):
    return [[float(x), float(y)] for x, y in corners.reshape(-1, 2)]


def load(name):
    img = cv2.imread(os.path.join(DATA, name), cv2.IMREAD_GRAYSCALE)
    if img is None:
        sys.exit(f"gen_chessboard.py: cannot read {name} in {os.path.normpath(DATA)}")
    return img


def parity_image():
    """The synthetic board and its 54 true corners (pixel centres at integers)."""
    w, h, ss = 400, 300, 4
    board = np.zeros((7 * 64, 10 * 64), np.uint8)
    for j in range(7):
        for i in range(10):
            if (i + j) % 2 == 1:
                board[j * 64:(j + 1) * 64, i * 64:(i + 1) * 64] = 255
    # Board texel (u, v) to image: a mild perspective view, 64 texels a square.
    src = np.float32([[0, 0], [640, 0], [640, 448], [0, 448]])
    dst = np.float32([[70, 40], [335, 62], [318, 262], [58, 238]])
    hom = cv2.getPerspectiveTransform(src, dst)
    # Pixel centres at integers throughout (warpPerspective's convention): image pixel x is
    # 4x pixel 4 x + 1.5, and a square's edge lies between texels, at 64 i - 0.5.
    scale = np.array([[ss, 0, (ss - 1) / 2], [0, ss, (ss - 1) / 2], [0, 0, 1]])
    big_h = scale @ hom
    canvas = np.full((h * ss, w * ss), 200, np.uint8)
    warped = cv2.warpPerspective(board, big_h, (w * ss, h * ss), flags=cv2.INTER_LINEAR,
                                 borderMode=cv2.BORDER_CONSTANT, borderValue=200)
    mask = cv2.warpPerspective(np.full_like(board, 255), big_h, (w * ss, h * ss),
                               flags=cv2.INTER_NEAREST, borderValue=0)
    canvas[mask > 0] = warped[mask > 0]
    img = cv2.resize(canvas.astype(np.float32), (w, h), interpolation=cv2.INTER_AREA)
    img = 30 + img * 0.8 * (0.7 + 0.3 * np.linspace(0, 1, w)[None, :])
    img = cv2.GaussianBlur(img, (0, 0), 0.8)
    img = np.clip(np.round(img), 0, 255).astype(np.uint8)
    uv = np.float64([[64 * (i + 1) - 0.5, 64 * (j + 1) - 0.5] for j in range(6) for i in range(9)])
    pts = cv2.perspectiveTransform(uv.reshape(-1, 1, 2), hom).reshape(-1, 2)
    return img, pts


def order_image(cols, rows, angle_deg, w=256, h=192, ss=4, tex_sq=32):
    """A board of (cols + 1) x (rows + 1) squares, top-left dark, one square of white margin,
    turned by `angle_deg` in the image with a mild perspective, drawn at 4x and area-averaged."""
    sx, sy = cols + 3, rows + 3
    tex = np.full((sy * tex_sq, sx * tex_sq), 235, np.uint8)
    for j in range(rows + 1):
        for i in range(cols + 1):
            if (i + j) % 2 == 0:
                tex[(j + 1) * tex_sq:(j + 2) * tex_sq, (i + 1) * tex_sq:(i + 2) * tex_sq] = 20
    bw, bh = sx * tex_sq, sy * tex_sq
    scale = 0.8 * min(w, h) / max(bw, bh)
    a = np.deg2rad(angle_deg)
    rot = np.array([[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]])
    src = np.float32([[0, 0], [bw, 0], [bw, bh], [0, bh]])
    centre = np.array([bw / 2, bh / 2])
    dst = np.float32([rot @ ((q - centre) * scale) + [w / 2, h / 2] for q in src])
    dst[1] += [6, -4]
    dst[2] += [-5, 3]
    hom = cv2.getPerspectiveTransform(src, dst)
    up = np.array([[ss, 0, (ss - 1) / 2], [0, ss, (ss - 1) / 2], [0, 0, 1]])
    big = cv2.warpPerspective(tex, up @ hom, (w * ss, h * ss), flags=cv2.INTER_LINEAR,
                              borderValue=120)
    img = cv2.resize(big.astype(np.float32), (w, h), interpolation=cv2.INTER_AREA)
    img = cv2.GaussianBlur(img, (0, 0), 0.7)
    return np.clip(np.round(img), 0, 255).astype(np.uint8)


def orders():
    cases = []
    for cols, rows in [(8, 6), (7, 5), (8, 5), (6, 6), (9, 6)]:
        for angle in (30, 150, 250):
            img = order_image(cols, rows, angle)
            name = f"chessboard_order_{cols}x{rows}_{angle}.png"
            cv2.imwrite(os.path.join(os.path.dirname(OUT), name), img)
            found, corners = cv2.findChessboardCorners(img, (cols, rows), FLAGS)
            cases.append({"image": name, "pattern": [cols, rows], "angle_deg": angle,
                          "found": bool(found), "corners": as_list(corners) if found else None})
    return cases


def subpix_parity():
    img, truth = parity_image()
    name = "chessboard_subpix_parity.png"
    cv2.imwrite(os.path.join(os.path.dirname(OUT), name), img)
    rng = np.random.default_rng(20261220)
    ang = rng.uniform(0, 2 * np.pi, len(truth))
    rad = rng.uniform(0.5, 1.5, len(truth))
    start = (truth + np.c_[rad * np.cos(ang), rad * np.sin(ang)]).astype(np.float32)
    cases = []
    for win, zero, iters, eps in [((11, 11), (-1, -1), 30, 0.01), ((5, 5), (-1, -1), 40, 0.001),
                                  ((7, 4), (1, 1), 30, 0.01)]:
        crit = (cv2.TERM_CRITERIA_EPS + cv2.TERM_CRITERIA_MAX_ITER, iters, eps)
        res = cv2.cornerSubPix(img, start.reshape(-1, 1, 2).copy(), win, zero, crit)
        cases.append({"win": list(win), "zero_zone": list(zero), "max_iter": iters, "eps": eps,
                      "result": as_list(res)})
    return {"image": name, "truth": as_list(truth), "start": as_list(start), "cases": cases}


def time_opencv(images):
    """Seconds for findChessboardCorners + cornerSubPix over `images`, best of 5."""
    best = float("inf")
    for _ in range(5):
        t0 = time.perf_counter()
        for img in images:
            found, c = cv2.findChessboardCorners(img, PATTERN, FLAGS)
            if found:
                cv2.cornerSubPix(img, c, (11, 11), (-1, -1), CRITERIA)
        best = min(best, time.perf_counter() - t0)
    return best


def peers(ours_path):
    """Calibration RMS and fx from each detector's corners (see the module docstring)."""
    with open(OUT) as f:
        golden = {r["file"]: r for r in json.load(f)["images"]}
    with open(ours_path) as f:
        ours = {k: np.array(v) for k, v in json.load(f).items()}
    sources = {"opencv cornerSubPix": {k: np.array(r["subpix"]) for k, r in golden.items()
                                       if r["subpix"]},
               "ours (saddle)": ours}
    # SB starts from the other end on these photos: orient it by our corners.
    sb = {}
    for k, r in golden.items():
        if r["sb"] and k in ours:
            c = np.array(r["sb"])
            sb[k] = c if np.linalg.norm(c[0] - ours[k][0]) < np.linalg.norm(c[0] - ours[k][-1]) \
                else c[::-1]
    sources["opencv SB"] = sb
    try:
        import calib_targets
        ct, t = {}, 0.0
        for k in ours:
            img = load(k)
            t0 = time.perf_counter()
            res = calib_targets.detect_chessboard(img)
            t += time.perf_counter() - t0
            n = 0 if res is None else len(res.corners)
            if n != 54:
                print(f"calib-targets: {k}: {n} corners, not 54: left out")
                continue
            pos = np.array([c.position for c in res.corners])
            # Its labelling is its own: take the corner nearest each of ours.
            ct[k] = pos[[int(np.argmin(np.linalg.norm(pos - p, axis=1))) for p in ours[k]]]
        print(f"calib-targets: {len(ct)} of {len(ours)} boards with 54 corners, {t:.3f} s")
        sources["calib-targets"] = ct
    except ImportError:
        print("calib-targets not installed: left out")
    obj = np.zeros((54, 3), np.float32)
    obj[:, :2] = np.mgrid[0:9, 0:6].T.reshape(-1, 2) * 0.025
    for side in ("left", "right"):
        views = [f"{side}{i:02d}.jpg" for i in range(1, 15) if i != 10]
        common = [v for v in views if all(v in s for s in sources.values())]
        for name, src in sources.items():
            for label, vs in (("13 views", [v for v in views if v in src]),
                              (f"{len(common)} common", common)):
                pts = [src[v].astype(np.float32).reshape(-1, 1, 2) for v in vs]
                rms, k, _, _, _ = cv2.calibrateCamera([obj] * len(vs), pts, (640, 480), None,
                                                      None)
                print(f"{side:5} {name:20} {label:10} ({len(vs):2} views): RMS {rms:.4f} px, "
                      f"fx {k[0, 0]:.2f}")


def main():
    require_opencv("gen_chessboard.py")
    cv2.setNumThreads(1)
    out = {"opencv_version": cv2.__version__, "numpy_version": np.__version__,
           "generator": "tools/golden/gen_chessboard.py", "pattern": list(PATTERN),
           "flags": "CALIB_CB_ADAPTIVE_THRESH | CALIB_CB_NORMALIZE_IMAGE",
           "subpix": {"win": [11, 11], "zero_zone": [-1, -1], "max_iter": 30, "eps": 0.01},
           "images": []}
    for name in FILES:
        img = load(name)
        found, corners = cv2.findChessboardCorners(img, PATTERN, FLAGS)
        rec = {"file": name, "found": bool(found), "corners": None, "subpix": None}
        if found:
            rec["corners"] = as_list(corners)
            sub = cv2.cornerSubPix(img, corners.copy(), (11, 11), (-1, -1), CRITERIA)
            rec["subpix"] = as_list(sub)
        sb_found, sb = cv2.findChessboardCornersSB(img, PATTERN)
        rec["sb_found"] = bool(sb_found)
        rec["sb"] = as_list(sb) if sb_found else None
        out["images"].append(rec)
    out["rotated"] = []
    for name in ROTATED:
        img = load(name)
        for k in (1, 2, 3):
            rot = np.ascontiguousarray(np.rot90(img, k))
            found, corners = cv2.findChessboardCorners(rot, PATTERN, FLAGS)
            out["rotated"].append({"file": name, "rot90": k, "found": bool(found),
                                   "corners": as_list(corners) if found else None})
    out["subpix_parity"] = subpix_parity()
    out["orders"] = orders()
    with open(OUT, "w") as f:
        json.dump(out, f, indent=1)
        f.write("\n")
    n = sum(r["found"] for r in out["images"])
    nsb = sum(r["sb_found"] for r in out["images"])
    print(f"found {n}/{len(FILES)} (SB {nsb}); wrote {os.path.normpath(OUT)}")
    if "--time" in sys.argv:
        images = [load(f) for f in FILES]
        t = time_opencv(images)
        print(f"OpenCV {cv2.__version__}, 1 thread: findChessboardCorners + cornerSubPix over "
              f"{len(images)} images: {t:.3f} s ({1e3 * t / len(images):.2f} ms per image)")


if __name__ == "__main__":
    if "--peers" in sys.argv:
        require_opencv("gen_chessboard.py")
        peers(sys.argv[sys.argv.index("--peers") + 1])
    else:
        main()
