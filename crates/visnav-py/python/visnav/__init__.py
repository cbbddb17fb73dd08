"""VisNav from Python: square-marker detection and pose, camera files, the lander's LED
localization, calibration, tracking and a simulator with exact ground truth, all computed by
VisNav's Rust crates on NumPy arrays (images borrowed without a copy, the GIL released).

Modules mirror the Rust crates:

- :mod:`visnav.aruco` -- ArUco/AprilTag dictionaries, ``detect`` in OpenCV's shapes, IPPE pose.
- :mod:`visnav.camera` -- the OpenCV camera model, its YAML/XML and ROS ``camera_info`` files.
- :mod:`visnav.lander` -- LED detection on on/off pairs, the stereo LED-line fix.
- :mod:`visnav.calib` -- chessboard corners, ``calibrateCamera``-compatible calibration.
- :mod:`visnav.track` -- NCC template matching and the target tracker.
- :mod:`visnav.sim` -- rendered frames of a scenario with their ground truth.
- :mod:`visnav.image` -- image files decoded as the ``visnav`` command line decodes them.

Errors: ``TypeError``/``ValueError`` for bad arguments (wrong dtype, shape, non-contiguous
array, empty image, settings out of range); :class:`VisnavError` when a computation or a
file read fails, with the Rust message.

Example::

    >>> import cv2, visnav
    >>> frame = cv2.imread("markers.jpg")
    >>> corners, ids = visnav.aruco.detect(frame, "DICT_6X6_250")
    >>> cv2.aruco.drawDetectedMarkers(frame, corners, ids)
"""

from ._visnav import VisnavError, __version__
from . import aruco, calib, camera, image, lander, sim, track

__all__ = [
    "VisnavError",
    "__version__",
    "aruco",
    "calib",
    "camera",
    "image",
    "lander",
    "sim",
    "track",
]
