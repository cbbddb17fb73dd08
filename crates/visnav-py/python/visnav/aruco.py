"""Square fiducials (OpenCV's ArUco and AprilTag dictionaries) and single-marker pose (see the stubs, aruco.pyi, for the API)."""

from ._visnav import aruco as _native

Dictionary = _native.Dictionary
Detector = _native.Detector
Marker = _native.Marker
MarkerPose = _native.MarkerPose
PlanarSolution = _native.PlanarSolution
get_predefined_dictionary = _native.get_predefined_dictionary
detect = _native.detect
estimate_pose = _native.estimate_pose

__all__ = ["Dictionary", "Detector", "Marker", "MarkerPose", "PlanarSolution", "get_predefined_dictionary", "detect", "estimate_pose"]
