"""NCC template matching (cv2.TM_CCOEFF_NORMED) and the target tracker.

Example::

    >>> tr = visnav.track.Tracker("ncc")
    >>> tr.designate(frame0, [(1, (320.0, 240.0))])
    >>> tr.track(frame1)[0].position
"""
from typing import Any, Iterable, List, Mapping, Optional, Tuple, Union

import numpy as np
import numpy.typing as npt

from ._typing import Image

def match_template(image: Image, template: Image) -> npt.NDArray[np.float32]: ...

class TargetState:
    id: int
    status: str
    centre: Tuple[float, float]
    scale: float
    bbox: Tuple[float, float, float, float]
    score: float
    template_updated: bool
    @property
    def position(self) -> Optional[Tuple[float, float]]: ...

Target = Union[
    Tuple[int, Tuple[float, float]],
    Tuple[int, Tuple[float, float], Tuple[float, float, float, float]],
    Mapping[str, Any],
]

class Tracker:
    def __init__(self, method: str = "best", *, template_size: Optional[int] = None, search_size: Optional[int] = None) -> None: ...
    def designate(self, frame: Image, targets: Iterable[Target], range_m: Optional[float] = None) -> None: ...
    def track(self, frame: Image, range_m: Optional[float] = None) -> List[TargetState]: ...
