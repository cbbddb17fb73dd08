"""The OpenCV camera model and its files (OpenCV FileStorage YAML/XML, ROS camera_info).

Example::

    >>> cam = visnav.camera.read("camera.yml")
    >>> px = cam.project(numpy.array([[0.1, 0.0, 2.0]]))
    >>> visnav.camera.write_ros("camera.yaml", cam, camera_name="left")
"""
from typing import Optional, Tuple

import numpy as np
import numpy.typing as npt

from ._typing import F64, Image, Path, Points

class Camera:
    def __init__(
        self,
        fx: float,
        fy: float,
        cx: float,
        cy: float,
        width: int,
        height: int,
        dist_coeffs: Optional[Points] = None,
        skew: float = 0.0,
    ) -> None: ...
    @staticmethod
    def from_matrix(camera_matrix: Points, dist_coeffs: Optional[Points], width: int, height: int) -> Camera: ...
    @property
    def width(self) -> int: ...
    @property
    def height(self) -> int: ...
    @property
    def image_size(self) -> Tuple[int, int]: ...
    @property
    def fx(self) -> float: ...
    @property
    def fy(self) -> float: ...
    @property
    def cx(self) -> float: ...
    @property
    def cy(self) -> float: ...
    @property
    def camera_matrix(self) -> F64: ...
    @property
    def dist_coeffs(self) -> F64: ...
    def project(self, points_in_camera: Points) -> F64:
        """(N, 3) metres in the camera frame -> (N, 2) pixels."""
    def project_points(self, object_points: Points, rvec: Points, tvec: Points) -> F64:
        """``cv2.projectPoints``: (N, 3) -> (N, 2)."""
    def undistort_points(self, pixels: Points, R: Optional[Points] = None, P: Optional[Points] = None) -> F64:
        """``cv2.undistortPoints`` (converged): (N, 2) -> (N, 2)."""
    def undistort_image(self, image: Image) -> npt.NDArray[np.uint8]:
        """``cv2.undistort``: grey out."""

class StereoCalibration:
    def __init__(self, left: Camera, right: Camera, R: Points, T: Points) -> None: ...
    @property
    def left(self) -> Optional[Camera]: ...
    @property
    def right(self) -> Optional[Camera]: ...
    @property
    def image_size(self) -> Optional[Tuple[int, int]]: ...
    @property
    def R(self) -> F64: ...
    @property
    def T(self) -> F64: ...
    @property
    def baseline_m(self) -> float: ...

def read(path: Path, fallback_size: Optional[Tuple[int, int]] = None) -> Camera: ...
def write(path: Path, camera: Camera, format: Optional[str] = None) -> None:
    """format: "yaml" (OpenCV 5), "yaml1.0" (OpenCV 3/4), "xml", or None (by extension)."""
def read_ros(path: Path) -> Tuple[Camera, str]: ...
def write_ros(path: Path, camera: Camera, camera_name: str = "camera") -> None: ...
def read_stereo(path: Path) -> StereoCalibration: ...
def write_stereo(path: Path, stereo: StereoCalibration, format: Optional[str] = None) -> None: ...
