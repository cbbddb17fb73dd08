//! File formats for VisNav: OpenCV FileStorage (YAML and XML) and calibration files.
//!
//! - [`filestorage`]: a reader and a byte-exact writer of OpenCV's FileStorage dialects, over a
//!   generic [`Node`] tree ([`Map`], [`Seq`], [`Mat`], ...).
//! - [`read_camera`] / [`write_camera`]: a mono calibration as OpenCV's calibration sample,
//!   `cv2.calibrateCamera` users and the rover follower save it (`camera_matrix`,
//!   `distortion_coefficients`, `image_width`, `image_height`), as a
//!   [`visnav_geom::CameraModel`].
//! - [`read_stereo`] / [`write_stereo`]: a [`StereoCalibration`] (`K1 D1 K2 D2 R T`, optional
//!   `R1 R2 P1 P2 Q`; `M1`/`M2` as OpenCV's `stereo_calib.cpp` writes them).
//! - [`read_ros_camera_info`] / [`write_ros_camera_info`]: ROS `camera_info` YAML.
//! - [`markerboard`]: the Micro-RoSA-2 marker board's RS232 protocol, driver (feature
//!   `serial`, on by default) and firmware emulator (the brightness law and loop are in
//!   `visnav_control::brightness`, blink identification in `visnav_detect::led::blink`).
//!
//! - [`source`]: image sources behind two traits, [`source::FrameSource`] and
//!   [`source::StereoSource`]: image files, the lander's on/off sets (`sets.json`), image
//!   sequences (`sequence.json`), MCAP frame recordings (feature `recording`) and V4L2 cameras
//!   (feature `v4l`), with one conversion of camera buffers to grey.
//! - [`mavlink`] (feature `mavlink`): a MAVLink client for a ground rover (ArduPilot Rover,
//!   PX4): heartbeats, mode and arming with acknowledgement, velocity or manual-control driving,
//!   gyro, range and pose telemetry in VisNav's frame.
//!
//! Every reader returns a typed [`IoError`] that names the file, the key and the line; no input
//! makes them panic.
//!
//! ```
//! use visnav_io::{camera_from_document, camera_to_map, filestorage};
//! use visnav_geom::{CameraModel, Distortion, Intrinsics};
//!
//! let camera = CameraModel {
//!     width: 640,
//!     height: 480,
//!     intrinsics: Intrinsics { fx: 612.0, fy: 611.5, cx: 320.5, cy: 240.25, skew: 0.0 },
//!     distortion: Distortion { k1: -0.1, k2: 0.02, ..Distortion::default() },
//! };
//! let text = filestorage::to_string(&camera_to_map(&camera), filestorage::Format::Yaml)?;
//! let back = camera_from_document(&filestorage::parse(&text)?)?;
//! assert_eq!(back, camera);
//! # Ok::<(), visnav_io::IoError>(())
//! ```
#![deny(missing_docs)]

mod calib;
mod error;
pub mod filestorage;
pub mod markerboard;
#[cfg(feature = "mavlink")]
pub mod mavlink;
#[cfg(feature = "recording")]
pub mod recording;
mod ros;
pub mod source;

pub use calib::{
    FisheyeStereo, Rectification, StereoCalibration, camera_from_document, camera_to_map,
    fisheye_to_map, read_camera, read_camera_with_fallback_size, read_fisheye_camera,
    read_fisheye_stereo, read_stereo, read_stereo_pair, stereo_from_document, stereo_to_map,
    write_camera, write_camera_as, write_fisheye_camera, write_fisheye_stereo, write_stereo,
    write_stereo_as,
};
pub use error::IoError;
pub use filestorage::{Document, Format, Map, Mat, Node, Seq};
pub use ros::{
    RosCameraInfo, parse_ros_camera_info, read_ros_camera_info, ros_camera_info_to_string,
    write_ros_camera_info,
};
