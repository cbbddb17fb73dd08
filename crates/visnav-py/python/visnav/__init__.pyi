from . import aruco as aruco
from . import calib as calib
from . import camera as camera
from . import image as image
from . import lander as lander
from . import sim as sim
from . import track as track

__version__: str

class VisnavError(Exception):
    """A VisNav computation or file read failed; the message is the Rust error's."""
