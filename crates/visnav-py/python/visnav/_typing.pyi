from os import PathLike
from typing import Any, Sequence, Union

import numpy as np
import numpy.typing as npt

#: uint8 grey (H, W) or BGR (H, W, 3), C-contiguous.
Image = npt.NDArray[np.uint8]
#: float64 (or float32) points, shape (N, k); also (N, 1, k) or a nested sequence.
Points = Union[npt.NDArray[np.float64], npt.NDArray[np.float32], Sequence[Sequence[float]]]
Path = Union[str, "PathLike[str]"]
F64 = npt.NDArray[np.float64]
