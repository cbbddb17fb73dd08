"""Image files decoded as the visnav command line decodes them."""
import numpy as np
import numpy.typing as npt

from ._typing import Path

def load_gray(path: Path) -> npt.NDArray[np.uint8]: ...
