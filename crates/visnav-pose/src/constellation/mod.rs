//! LED constellations from stereo (issue 4): LED centroids from a calibrated stereo pair to 3-D
//! points with covariances, and the fit of a known constellation to them.
//!
//! The method is that of the Micro-RoSA-2 rover localization system (ESA's Micro Robots for
//! Scientific Applications 2: a stereo head on the lander localizes the micro-rover by three
//! LEDs on a line, back-middle 0.10 m and middle-front 0.30 m; the published system reached
//! 4 cm accuracy and 2 cm precision at 7.5 m): undistort the centroids, rotate both cameras
//! into the *common parallel configuration*, match by the epipolar constraint, triangulate,
//! label the LEDs from the triangle's sides and solve a linear least-squares problem for the
//! middle LED's position `P` and the heading `O`.
//!
//! Principal types and functions:
//!
//! * [`StereoTriangulator`] ([`StereoConfig`]) → [`StereoMatches`] of [`StereoPoint`]s: every
//!   epipolar-consistent left/right pairing, triangulated by the optimal correction and by the
//!   midpoint method, each with a 3x3 covariance in the left camera frame ([`stereo`]).
//! * [`fit_line`] ([`LineConstellation`], [`LineFitConfig`]) → [`LineFix`]: the asymmetric line
//!   fit with a 6x6 covariance of position and heading ([`mod@line`]).
//! * [`MergedLineFitter`] ([`MergedFitConfig`], [`SpotObservation`]) → [`MergedLineFix`]:
//!   the line's five-parameter pose fitted to the blobs of both images when LEDs merge or
//!   one is unseen in one image ([`merged`]).
//! * [`fit_rigid`] ([`RigidConstellation`], [`RigidFitConfig`]) → [`RigidFix`]: any rigid
//!   constellation of 3 to 12 LEDs, correspondence search, weighted Kabsch/Umeyama and a
//!   Gauss-Newton refinement with the full point covariances; a 6-DOF pose and its covariance
//!   ([`rigid`]).
//! * [`StereoLineLocalizer`]: the whole lander fix, pixels in, [`LineFix`] out, no allocation
//!   per frame once warm.
//!
//! Frames: every point is in the left camera frame (OpenCV axes: x right, y down, z forward),
//! metres; [`RigidFix`] gives `left_from_body`.
//!
//! ```
//! use nalgebra::{Isometry3, Matrix3, Point2, Point3, Vector3};
//! use visnav_geom::{CameraModel, Distortion, Intrinsics, StereoRig};
//! use visnav_pose::constellation::{LineConstellation, LineFitConfig, StereoConfig, StereoLineLocalizer};
//!
//! let k = Intrinsics { fx: 686.0, fy: 686.0, cx: 239.5, cy: 319.5, skew: 0.0 };
//! let cam = CameraModel::new(480, 640, k, Distortion::default())?;
//! // Right camera 0.40 m to the left camera's right: x_right = x_left - (0.4, 0, 0).
//! let rig = StereoRig::from_r_t(cam, cam, &Matrix3::identity(), &Vector3::new(-0.4, 0.0, 0.0))?;
//! let line = LineConstellation::micro_rosa_2();
//! let mut localizer =
//!     StereoLineLocalizer::new(&rig, StereoConfig::default(), line, LineFitConfig::default())?;
//! // LEDs 5 m ahead, heading along x.
//! let leds = line.offsets_m().map(|s| Point3::new(s, 0.3, 5.0));
//! let right_from_left = rig.right_from_left;
//! let left: Vec<Point2<f64>> = leds.iter().map(|p| cam.project(p)).collect::<Result<_, _>>()?;
//! let right: Vec<Point2<f64>> =
//!     leds.iter().map(|p| cam.project(&(right_from_left * p))).collect::<Result<_, _>>()?;
//! let fix = localizer.fix(&left, &right)?;
//! assert!((fix.position_in_left_m[2] - 5.0).abs() < 1e-9 && (fix.heading_in_left[0] - 1.0).abs() < 1e-9);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod error;
pub mod line;
pub mod merged;
pub mod rigid;
pub mod stereo;

pub use error::ConstellationError;
pub use line::{LineConstellation, LineFitConfig, LineFix, fit_line};
pub use merged::{MergedFitConfig, MergedLineFitter, MergedLineFix, SpotObservation};
pub use rigid::{RigidConstellation, RigidFitConfig, RigidFix, fit_rigid};
pub use stereo::{
    StereoConfig, StereoMatches, StereoPoint, StereoTriangulator, TriangulationMethod,
};

use nalgebra::Point2;
use visnav_geom::StereoRig;

/// The lander's fix: centroids of both cameras in, [`LineFix`] out.
///
/// Holds the triangulator and the buffers of the candidates, so that a loop over frames does
/// not allocate once warm. [`Self::last_matches`] keeps the candidates of the last frame for
/// inspection (ambiguity flags, unusable centroids).
#[derive(Debug, Clone)]
pub struct StereoLineLocalizer {
    triangulator: StereoTriangulator,
    constellation: LineConstellation,
    fit: LineFitConfig,
    matches: StereoMatches,
}

impl StereoLineLocalizer {
    /// A localizer for `rig` (validated) with validated configs.
    pub fn new(
        rig: &StereoRig,
        stereo: StereoConfig,
        constellation: LineConstellation,
        fit: LineFitConfig,
    ) -> Result<Self, ConstellationError> {
        fit.validate()?;
        Ok(Self {
            triangulator: StereoTriangulator::new(rig, stereo)?,
            constellation,
            fit,
            matches: StereoMatches::default(),
        })
    }

    /// The fix from left and right LED centroids (distorted pixels; any order, extra
    /// detections allowed).
    pub fn fix(
        &mut self,
        left_px: &[Point2<f64>],
        right_px: &[Point2<f64>],
    ) -> Result<LineFix, ConstellationError> {
        self.triangulator
            .triangulate_into(left_px, right_px, &mut self.matches)?;
        fit_line(&self.constellation, &self.matches.points, &self.fit)
    }

    /// The candidates of the last call to [`Self::fix`].
    pub fn last_matches(&self) -> &StereoMatches {
        &self.matches
    }

    /// The triangulator (for [`fit_rigid`] on other constellations with the same rig).
    pub fn triangulator_mut(&mut self) -> &mut StereoTriangulator {
        &mut self.triangulator
    }
}
