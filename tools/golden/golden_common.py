"""Shared by the golden-vector scripts in this folder: the OpenCV version the vectors are made
with, and the test cameras (two real calibrations from the data sets in /work/shared/realdata,
an 8-coefficient rational model, and the lander's portrait camera, 50 deg vertical FOV)."""
import sys

import cv2

EXPECTED_CV = "5.1.0"


def require_opencv(script):
    """Stops `script` unless it runs on the pinned OpenCV."""
    if cv2.__version__ != EXPECTED_CV:
        sys.exit(f"{script}: expected OpenCV {EXPECTED_CV}, found {cv2.__version__}")


CAMERAS = {
    "opencv_stereo_left": dict(
        width=640, height=480,
        K=[535.91573396163199, 0.0, 342.28315473308373, 0.0, 535.91573396163199, 235.57082909788173, 0.0, 0.0, 1.0],
        D=[-0.26637260909660682, -0.038588898922304653, 0.0017831947042852964, -0.00028122100441115472, 0.23839153080878486],
    ),
    "aruco_charuco": dict(
        width=640, height=480,
        K=[452.51072219637672, 0.0, 317.70297317353277, 0.0, 456.76707935146891, 277.75155919135995, 0.0, 0.0, 1.0],
        D=[0.12136925618707872, -1.0854664722560681, 0.0001178684379666846, -0.00046240686046485508, 2.9542589406810080],
    ),
    "rational8": dict(
        width=800, height=600,
        K=[520.0, 0.0, 401.5, 0.0, 518.0, 298.25, 0.0, 0.0, 1.0],
        D=[1.8, 0.9, 0.0012, -0.0009, 0.05, 2.1, 1.4, 0.25],
    ),
    "lander_portrait": dict(
        width=480, height=640,
        K=[686.2, 0.0, 239.5, 0.0, 686.2, 319.5, 0.0, 0.0, 1.0],
        D=[-0.12, 0.05, 0.0004, -0.0003, 0.0],
    ),
}
