"""The OpenCV camera model (projection, undistortion) and its files: OpenCV FileStorage YAML/XML and ROS camera_info."""

from ._visnav import camera as _native

Camera = _native.Camera
StereoCalibration = _native.StereoCalibration
read = _native.read
write = _native.write
read_ros = _native.read_ros
write_ros = _native.write_ros
read_stereo = _native.read_stereo
write_stereo = _native.write_stereo

__all__ = ["Camera", "StereoCalibration", "read", "write", "read_ros", "write_ros", "read_stereo", "write_stereo"]
