"""LED detection on an on/off pair and the lander's stereo LED-line fix.

Example::

    >>> loc = visnav.lander.Localizer("stereo.yml")
    >>> fix = loc.fix(left_on, left_off, right_on, right_off)
    >>> fix.position_m, fix.heading
"""
from typing import List, Optional, Tuple, Union

from ._typing import F64, Image, Path
from .camera import StereoCalibration

class LedBlob:
    centroid_px: Tuple[float, float]
    peak: int
    sum: int
    pixel_count: int
    bbox: Tuple[int, int, int, int]
    elongation: float
    split_from: Optional[int]

class LedDetector:
    def __init__(self, expected_leds: int = 3, expected_pixels_per_led: int = 12) -> None: ...
    def detect_pair(self, on: Image, off: Image) -> List[LedBlob]: ...
    def detect_ir(self, image: Image) -> List[LedBlob]: ...

def detect_leds(on: Image, off: Image, expected_leds: int = 3, expected_pixels_per_led: int = 12) -> List[LedBlob]: ...

class LineFix:
    mode: str
    @property
    def position_m(self) -> F64: ...
    @property
    def heading(self) -> F64: ...
    @property
    def leds_m(self) -> F64: ...
    @property
    def residual_m(self) -> float: ...
    @property
    def segment_lengths_m(self) -> F64: ...
    @property
    def covariance(self) -> F64: ...

class Localizer:
    def __init__(self, calibration: Union[StereoCalibration, Path], lbm_m: float = 0.10, lmf_m: float = 0.30) -> None: ...
    def fix(self, left_on: Image, left_off: Image, right_on: Image, right_off: Image) -> LineFix: ...
