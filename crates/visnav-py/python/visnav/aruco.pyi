"""Square fiducials (every OpenCV ArUco and AprilTag dictionary) and the pose of one marker
with both IPPE solutions.

Example::

    >>> corners, ids = visnav.aruco.detect(cv2.imread("markers.jpg"), "DICT_6X6_250")
    >>> cv2.aruco.drawDetectedMarkers(image, corners, ids)
    >>> pose = visnav.aruco.estimate_pose(corners[0], 0.07, camera)
"""
from typing import List, Optional, Tuple, Union

import numpy as np
import numpy.typing as npt

from ._typing import F64, Image, Points
from .camera import Camera

class Dictionary:
    """A marker dictionary: OpenCV's predefined ones by name (bit-identical codes)."""
    def __init__(self, name: str) -> None: ...
    @staticmethod
    def from_opencv_yaml(text: str, name: str = "custom") -> Dictionary: ...
    @staticmethod
    def names() -> List[str]: ...
    @property
    def name(self) -> str: ...
    @property
    def marker_size(self) -> int: ...
    @property
    def max_correction_bits(self) -> int: ...
    def __len__(self) -> int: ...
    def render(self, id: int, side_px: int, border_bits: int = 1) -> npt.NDArray[np.uint8]:
        """The marker as ``cv2.aruco.generateImageMarker`` draws it (bit-identical)."""

def get_predefined_dictionary(name: str) -> Dictionary: ...

class Marker:
    """A detection with what OpenCV's tuple leaves out."""
    id: int
    hamming: int
    confidence: float
    @property
    def corners(self) -> F64:
        """(4, 2) float64 pixels, OpenCV's order."""

Corners = Tuple[npt.NDArray[np.float32], ...]
Ids = npt.NDArray[np.int32]

class Detector:
    """A reusable detector (buffers kept between frames); thread-safe.

    Example::

        >>> det = visnav.aruco.Detector("DICT_6X6_250")
        >>> corners, ids = det.detect(frame)
    """
    def __init__(
        self,
        dictionary: Union[Dictionary, str, None] = None,
        *,
        threshold_window_px: Optional[int] = None,
        threshold_constant: Optional[int] = None,
        min_side_px: Optional[float] = None,
        max_levels: Optional[int] = None,
        error_correction_rate: Optional[float] = None,
        refine_iterations: Optional[int] = None,
    ) -> None: ...
    @property
    def dictionary(self) -> Dictionary: ...
    def detect(self, image: Image) -> Tuple[Corners, Ids]:
        """``(corners, ids)``: a tuple of (1, 4, 2) float32 arrays and an (N,) int32 array,
        OpenCV 5.1's shapes, sorted by id."""
    def detect_markers(self, image: Image) -> List[Marker]: ...

def detect(image: Image, dictionary: Union[Dictionary, str, None] = None) -> Tuple[Corners, Ids]:
    """``Detector(dictionary).detect(image)`` with a detector kept between calls
    (default dictionary DICT_6X6_250)."""

class PlanarSolution:
    @property
    def R(self) -> F64:
        """camera_from_marker rotation, (3, 3)."""
    @property
    def t_m(self) -> F64:
        """The marker's centre in the camera frame, (3,) metres."""
    @property
    def tvec(self) -> F64:
        """OpenCV's tvec, (3, 1) metres."""
    @property
    def rvec(self) -> F64:
        """OpenCV's rvec, (3, 1) radians."""
    @property
    def reprojection_error_px(self) -> float: ...

class MarkerPose:
    best: PlanarSolution
    alternative: PlanarSolution
    ambiguous: bool

def estimate_pose(corners: Points, marker_length_m: float, camera: Camera) -> MarkerPose:
    """Both IPPE solutions (refined) for one marker's 4 corners, (4, 2) or (1, 4, 2)."""
