"""Chessboard corners and cv2.calibrateCamera-compatible calibration.

Example::

    >>> found, corners = visnav.calib.find_chessboard_corners(grey, (9, 6))
    >>> cal = visnav.calib.calibrate_images(paths, "chessboard:9x6:0.025")
"""
from typing import Dict, List, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

from ._typing import F64, Image, Path, Points
from .camera import Camera

def find_chessboard_corners(image: Image, pattern_size: Tuple[int, int]) -> Tuple[bool, Optional[npt.NDArray[np.float32]]]: ...

class Calibration:
    @property
    def rms_px(self) -> float: ...
    @property
    def camera(self) -> Camera: ...
    @property
    def camera_matrix(self) -> F64: ...
    @property
    def dist_coeffs(self) -> F64: ...
    @property
    def per_view_rms_px(self) -> List[Optional[float]]: ...
    @property
    def poses(self) -> List[Optional[Tuple[F64, F64]]]: ...
    @property
    def std_dev(self) -> Dict[str, float]: ...
    @property
    def views_used(self) -> List[int]: ...
    @property
    def corners_used(self) -> int: ...
    @property
    def rejected_corners(self) -> List[Tuple[int, int, float]]: ...

def calibrate_camera(
    object_points: Sequence[Points],
    image_points: Sequence[Points],
    image_size: Tuple[int, int],
    *,
    model: str = "standard",
    fix_aspect_ratio: bool = False,
    fix_principal_point: bool = False,
    zero_tangent: bool = False,
    fix_k3: bool = False,
    keep_outliers: bool = False,
) -> Calibration: ...
def calibrate_images(
    images: Sequence[Union[Image, Path]],
    board: str,
    *,
    model: str = "standard",
    fix_aspect_ratio: bool = False,
    fix_principal_point: bool = False,
    zero_tangent: bool = False,
    fix_k3: bool = False,
    keep_outliers: bool = False,
) -> Calibration: ...
