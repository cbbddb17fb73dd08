"""The simulator: a scenario's frames with exact ground truth.

Example::

    >>> for frame in visnav.sim.Simulation("follow", frames=3):
    ...     view = frame.views["camera"]
    ...     corners, ids = visnav.aruco.detect(view.image)
"""
from typing import Any, Dict, Iterator, Optional, Union

import numpy as np
import numpy.typing as npt

from ._typing import Path
from .camera import Camera

def scenario(mission: str) -> Dict[str, Any]: ...

class View:
    camera_name: str
    image: npt.NDArray[np.uint8]
    image_u16: Optional[npt.NDArray[np.uint16]]
    truth: Dict[str, Any]

class Frame:
    index: int
    time_s: float
    views: Dict[str, View]
    vehicles: Dict[str, Any]

class Simulation:
    def __init__(self, scenario: Union[str, Dict[str, Any], Path], frames: Optional[int] = None, seed: Optional[int] = None) -> None: ...
    @property
    def scenario(self) -> Dict[str, Any]: ...
    @property
    def cameras(self) -> Dict[str, Camera]: ...
    def step(self) -> Optional[Frame]: ...
    def __iter__(self) -> Iterator[Frame]: ...
    def __next__(self) -> Frame: ...
