//! Camera and stereo calibration for VisNav, compatible with OpenCV's `calibrateCamera` and
//! `stereoCalibrate` (same models, same flags, same files), with what OpenCV leaves out:
//! outlier rejection as Kalibr does it and parameter uncertainty.
//!
//! * [`board`]: board specifications (`chessboard:9x6:0.025`) and finding boards in images.
//! * [`views`]: the input, board points found in each image ([`BoardView`]).
//! * [`homography`]: Zhang's closed-form initialisation.
//! * [`solver`] (crate-internal): Levenberg-Marquardt with the Schur complement of the poses.
//! * [`mono`]: [`calibrate_mono`]; [`stereo`]: [`calibrate_stereo`]. [`model`]: which
//!   parameters are free ([`CameraOptions`]).
//!
//! ```
//! use nalgebra::{Point2, Point3, Vector3};
//! use visnav_calib::{BoardView, MonoOptions, calibrate_mono};
//! use visnav_geom::{CameraModel, Distortion, Intrinsics};
//! use visnav_geom::so3::matrix_from_rvec;
//!
//! // A 9x6 board of 25 mm squares seen from three poses by a known camera.
//! let truth = CameraModel::new(
//!     640, 480,
//!     Intrinsics { fx: 530.0, fy: 532.0, cx: 322.0, cy: 238.0, skew: 0.0 },
//!     Distortion { k1: -0.2, k2: 0.05, ..Default::default() },
//! )?;
//! let board: Vec<Point3<f64>> = (0..6)
//!     .flat_map(|j| (0..9).map(move |i| Point3::new(i as f64 * 0.025, j as f64 * 0.025, 0.0)))
//!     .collect();
//! let poses = [
//!     (Vector3::new(0.3, -0.2, 0.05), Vector3::new(-0.1, -0.06, 0.5)),
//!     (Vector3::new(-0.25, 0.35, -0.1), Vector3::new(-0.08, -0.05, 0.45)),
//!     (Vector3::new(0.1, 0.4, 1.5), Vector3::new(0.02, -0.1, 0.6)),
//!     (Vector3::new(-0.4, -0.1, 0.2), Vector3::new(-0.12, 0.0, 0.55)),
//! ];
//! let mut views = Vec::new();
//! for (rvec, tvec) in &poses {
//!     let px = truth.project_points(&board, rvec, tvec)?;
//!     views.push(BoardView::from_points(&board, &px)?);
//! }
//! let cal = calibrate_mono(&views, (640, 480), &MonoOptions::default())?;
//! assert!((cal.camera.intrinsics().fx - 530.0).abs() < 1e-6);
//! assert!(cal.rms_px < 1e-6);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
#![deny(missing_docs)]

pub mod board;
pub mod coverage;
pub mod diff;
mod error;
pub mod homography;
pub mod model;
pub mod mono;
mod solver;
pub mod stereo;
pub mod uncertainty;
pub mod views;

pub use board::{BoardFinder, BoardSpec, CharucoLayout, FoundBoard};
pub use coverage::Coverage;
pub use diff::{DiffAlignment, ProjectionDifference, projection_difference};
pub use error::CalibError;
pub use model::{CameraOptions, DistortionModel, Lens};
pub use mono::{
    MonoCalibration, MonoOptions, OutlierPolicy, RejectedCorner, RejectedView, calibrate_mono,
};
pub use stereo::{StereoCalibration, StereoIntrinsics, StereoOptions, calibrate_stereo};
pub use uncertainty::UncertaintyBasis;
pub use views::{BoardPose, BoardView, Observation};
