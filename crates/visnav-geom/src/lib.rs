//! Camera geometry for VisNav: rigid transforms, OpenCV-compatible camera models, projection
//! and undistortion with Jacobians, stereo rigs, rectification and triangulation.
//!
//! Everything here follows OpenCV's conventions (camera frame x right, y down, z forward;
//! pixel centres at integer coordinates; distortion coefficients in OpenCV's order), so that
//! calibration files and results move between OpenCV and VisNav unchanged. Parity with OpenCV
//! 5.1 is checked against committed golden vectors (`tests/parity.rs`).
//!
//! Principal types and functions:
//!
//! * [`CameraModel`] ([`Intrinsics`], [`Distortion`]): [`CameraModel::project`],
//!   [`CameraModel::project_with_jacobians`], [`CameraModel::project_points`],
//!   [`CameraModel::undistort_pixel`], [`CameraModel::undistort_points`].
//! * [`so3`]: [`so3::matrix_from_rvec`], [`so3::rvec_from_matrix`] (= `cv2.Rodrigues`);
//!   [`se3`]: `target_from_source` transforms on [`nalgebra::Isometry3`];
//!   [`euler`]: ZYX Euler angles after Slabaugh.
//! * [`StereoRig`]; [`rectify::stereo_rectify`] (= `cv2.stereoRectify`),
//!   [`rectify::parallel_configuration`], [`rectify::init_undistort_rectify_map`].
//! * [`triangulate`]: midpoint, DLT (= `cv2.triangulatePoints`), depth from disparity.
//!
//! ```
//! use nalgebra::{Point2, Point3};
//! use visnav_geom::{CameraModel, Distortion, Intrinsics};
//!
//! let camera = CameraModel::new(
//!     640,
//!     480,
//!     Intrinsics { fx: 535.9, fy: 535.9, cx: 342.3, cy: 235.6, skew: 0.0 },
//!     Distortion::from_opencv(&[-0.266, -0.0386, 0.00178, -0.00028, 0.238])?,
//! )?;
//! let point_in_camera = Point3::new(0.3, -0.2, 2.0);
//! let pixel: Point2<f64> = camera.project(&point_in_camera)?;
//! let ray = camera.undistort_pixel(&pixel)?; // (X/Z, Y/Z)
//! assert!((ray.x - 0.15).abs() < 1e-10 && (ray.y + 0.1).abs() < 1e-10);
//! # Ok::<(), visnav_geom::GeomError>(())
//! ```
#![deny(missing_docs)]

pub mod camera;
mod error;
pub mod euler;
pub mod fisheye;
pub mod homography;
pub mod project;
pub mod rectify;
pub mod se3;
pub mod so3;
pub mod stereo;
pub mod triangulate;
pub mod undistort;

pub use camera::{CameraModel, Distortion, Intrinsics};
pub use error::GeomError;
pub use euler::{EulerDecomposition, EulerZyx, euler_zyx_from_matrix};
pub use fisheye::{FisheyeDistortion, FisheyeModel, FisheyeProjection};
pub use homography::homography_dlt;
pub use project::{PointProjection, PoseProjection, Projection};
pub use rectify::{
    ParallelConfiguration, PixelRect, RectifyMap, RectifyOptions, StereoRectification,
    init_undistort_rectify_map, parallel_configuration, stereo_rectify,
};
pub use stereo::StereoRig;
pub use triangulate::{
    DltTriangulation, MidpointTriangulation, point_from_disparity, triangulate_dlt,
    triangulate_midpoint, triangulate_points,
};
