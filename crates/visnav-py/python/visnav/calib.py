"""Chessboard corners and camera calibration compatible with cv2.calibrateCamera."""

from ._visnav import calib as _native

Calibration = _native.Calibration
find_chessboard_corners = _native.find_chessboard_corners
calibrate_camera = _native.calibrate_camera
calibrate_images = _native.calibrate_images

__all__ = ["Calibration", "find_chessboard_corners", "calibrate_camera", "calibrate_images"]
