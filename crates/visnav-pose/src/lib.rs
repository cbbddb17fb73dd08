//! Pose from markers for VisNav.
//!
//! - [`constellation`]: LED centroids from a stereo pair to 3-D points (common parallel
//!   configuration, epipolar matching, triangulation) and the fit of a known LED constellation
//!   to them (the Micro-RoSA-2 line fit, weighted Kabsch/Umeyama), with covariances.
//! - [`marker`]: single-marker and planar-board pose by IPPE with both planar solutions, the
//!   pose covariance from corner noise.
//! - [`pnp`]: general PnP for boards and other rigid targets, planar or not, from 4 or more
//!   points: EPnP (and IPPE for planar targets) refined by Levenberg-Marquardt on the pixel
//!   reprojection error through the full camera model, with the pose covariance from the
//!   corner noise (parity with OpenCV 5.1's `solvePnP` in `tests/pnp_golden.rs`).
//! - [`three_led`]: the dock mission's pose from three LEDs: the AUDASS paper's planar closed
//!   form, general P3P with its ambiguity resolved by a prior or a fourth LED, and
//!   Levenberg-Marquardt on the pixel error through the distorted camera, with covariance.
#![deny(missing_docs)]

pub mod constellation;
pub mod marker;
pub mod pnp;
pub mod three_led;
