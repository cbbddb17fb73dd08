#!/usr/bin/python3
"""Generate mrcal's reference for the projection uncertainty that
crates/visnav-calib/tests/opencv_chessboard.rs compares against: mrcal 2.2 (Debian's
`mrcal`/`python3-mrcal`, run with the system /usr/bin/python3) calibrates the left camera of
OpenCV's 13 chessboard pairs from the same corners as OpenCV (tests/golden/
opencv_chessboard_9x6.json, written by gen_calib.py), with OpenCV's 5-coefficient model
(LENSMODEL_OPENCV5), no regularization, no outlier rejection and no board warp (so the problem is
the one calibrateCamera and VisNav solve), and reports `mrcal.projection_uncertainty` (worst-direction
standard deviation, at infinity, mean-frames method) over a grid of pixels.

Run from the repository root (needs `apt-get install mrcal python3-mrcal`):

    /usr/bin/python3 tools/golden/gen_calib_mrcal.py
"""

import json
import os
import subprocess
import sys
import tempfile

import mrcal
import numpy as np

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
GOLDEN = os.path.join(ROOT, "crates", "visnav-calib", "tests", "golden")


def solve_with_warp(g, side):
    """mrcal's default solve (board warp fitted) of one camera; its intrinsics and the warp."""
    with tempfile.TemporaryDirectory() as tmp:
        vnl = os.path.join(tmp, "corners.vnl")
        with open(vnl, "w") as f:
            f.write("# filename x y level\n")
            for v in g["views"]:
                for x, y in v[f"{side}_corners"]:
                    f.write(f"{v[side]} {x:.6f} {y:.6f} 0\n")
        cmd = ["mrcal-calibrate-cameras", "--corners-cache", vnl, "--lensmodel", "LENSMODEL_OPENCV5",
               "--focal", "536", "--object-spacing", str(g["square_m"]),
               "--object-width-n", str(g["pattern"][0]), "--object-height-n", str(g["pattern"][1]),
               "--imagersize", "640", "480", "--skip-regularization", "--skip-outlier-rejection",
               "--outdir", tmp, f"{side}*.jpg"]
        out = subprocess.run(cmd, capture_output=True, text=True)
        if out.returncode != 0:
            sys.exit(f"mrcal-calibrate-cameras failed:\n{out.stderr}")
        m = mrcal.cameramodel(os.path.join(tmp, "camera-0.cameramodel"))
        return {"intrinsics": m.intrinsics()[1].tolist(),
                "calobject_warp_m": [float(x) for x in m.optimization_inputs()["calobject_warp"]]}


def main():
    with open(os.path.join(GOLDEN, "opencv_chessboard_9x6.json")) as f:
        g = json.load(f)
    with tempfile.TemporaryDirectory() as tmp:
        vnl = os.path.join(tmp, "corners.vnl")
        names = []
        with open(vnl, "w") as f:
            f.write("# filename x y level\n")
            for v in g["views"]:
                names.append(v["left"])
                for x, y in v["left_corners"]:
                    f.write(f"{v['left']} {x:.6f} {y:.6f} 0\n")
        cmd = ["mrcal-calibrate-cameras", "--corners-cache", vnl, "--lensmodel", "LENSMODEL_OPENCV5",
               "--focal", "536", "--object-spacing", str(g["square_m"]),
               "--object-width-n", str(g["pattern"][0]), "--object-height-n", str(g["pattern"][1]),
               "--imagersize", "640", "480", "--skip-regularization", "--skip-outlier-rejection",
               "--outdir", tmp, "left*.jpg"]
        out = subprocess.run(cmd, capture_output=True, text=True)
        if out.returncode != 0:
            sys.exit(f"mrcal-calibrate-cameras failed:\n{out.stderr}")
        solved = mrcal.cameramodel(os.path.join(tmp, "camera-0.cameramodel"))
    # The tool also solves for the board's warp, which OpenCV and VisNav do not model: solve
    # again without it, so the problem is calibrateCamera's.
    oi = solved.optimization_inputs()
    with_warp = {"intrinsics": solved.intrinsics()[1].tolist(),
                 "calobject_warp_m": [float(x) for x in oi["calobject_warp"]]}
    oi["do_optimize_calobject_warp"] = False
    oi["calobject_warp"] = None
    stats = mrcal.optimize(**oi)
    model = mrcal.cameramodel(optimization_inputs=oi, icam_intrinsics=0)
    lensmodel, intrinsics = model.intrinsics()
    grid = []
    for v in [30.0, 120.0, 240.0, 360.0, 450.0]:
        for u in [30.0, 160.0, 320.0, 480.0, 610.0]:
            q = np.array([u, v])
            p = mrcal.unproject(q, lensmodel, intrinsics)
            s = mrcal.projection_uncertainty(p, model, atinfinity=True, what="worstdirection-stdev")
            grid.append({"pixel": [u, v], "stdev_px": float(s)})
    result = {
        "generator": "tools/golden/gen_calib_mrcal.py",
        "mrcal_version": getattr(mrcal, "__version__", "2.2"),
        "lensmodel": lensmodel,
        "intrinsics": intrinsics.tolist(),
        "rms_reproj_error_px": float(stats["rms_reproj_error__pixels"]),
        # mrcal's default solve, which also fits the board's warp (a paraboloid, metres at the
        # centre): the intrinsics the corners give once the board's flatness is not assumed.
        "with_board_warp": with_warp,
        "right_with_board_warp": solve_with_warp(g, "right"),
        "uncertainty_at_infinity": grid,
    }
    with open(os.path.join(GOLDEN, "mrcal_left_uncertainty.json"), "w") as f:
        json.dump(result, f, indent=1)
        f.write("\n")
    print(json.dumps({k: result[k] for k in ("intrinsics", "rms_reproj_error_px")}))
    print([round(p["stdev_px"], 4) for p in grid])


if __name__ == "__main__":
    main()
