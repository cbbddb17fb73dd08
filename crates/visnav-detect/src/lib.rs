//! Detectors for VisNav: what in an image is a marker.
//!
//! - [`led`]: differential on/off LED detection (Micro-RoSA-2) and IR-blob detection for
//!   filtered cameras (the lander and dock missions).
//! - [`fiducial`]: square binary fiducials (every OpenCV ArUco and AprilTag dictionary), their
//!   sub-pixel corners, grid boards and ChArUco (the follow mission, calibration).
//! - [`chessboard`]: chessboard inner corners in OpenCV's order, refined to their saddle points
//!   (calibration).
#![deny(missing_docs)]

pub mod chessboard;
pub mod fiducial;
pub mod led;
