//! The dock mission's pose from three LEDs (AUDASS): the target's three IR LEDs
//! `L1 = (0, -a, 0)`, `L2 = (0, 0, -b)`, `L3 = (0, a, 0)` in the target frame, seen by one
//! calibrated camera on the chaser.
//!
//! # Solvers
//! - [`planar_closed_form`]: the paper's closed-form solution for a chaser that stays on the
//!   table (`camera_from_target = (R_y(beta), t)`), derived with its sign conventions in
//!   [`planar`]. From undistorted normalised points, no iteration: the fast start.
//! - [`p3p`]: the general three-dimensional solution, every pose of three points from their
//!   rays (Grunert's quartic, see [`p3p`](mod@p3p)); [`choose`] resolves the up-to-four-fold
//!   ambiguity by a prior pose or a fourth LED.
//! - [`solve`]: the fix. The LEDs' pixels are undistorted, the closed form gives the start,
//!   and Levenberg-Marquardt minimises the pixel error through the distorted camera
//!   ([`refine`]) in the [`Model`] asked for: [`Model::Planar`] (yaw and translation, four
//!   unknowns from six coordinates) or [`Model::General`] (six degrees of freedom; P3P when
//!   the closed form has no answer, the solution nearest the prior kept). The fix carries
//!   the covariance of `(t_x, t_y, t_z, yaw)` for the centroid noise
//!   [`ThreeLedConfig::centroid_sigma_px`].
//! - [`order_leds`]: three blob centroids in `L1, L2, L3` order (by image row: `L1` is the
//!   top one, `L3` the bottom one, for a camera whose y axis is the target's).
//!
//! # Accuracy and speed (measured)
//! `tests/three_led_sim.rs` renders the dock target with the simulator's noisy sensor at
//! 0.5 to 2 m on a 1280x1024 camera (the paper's 1.3 Mpixel) and runs the lander's blob
//! detector (visnav-detect's `LedDetector::detect_ir`, with a 10 px centroid margin) and
//! [`solve`] on 100 frames: position error median 0.027 mm, 95th percentile 0.11 mm; yaw
//! median 0.0027 deg, 95th percentile 0.012 deg; no failures (paper: 2 mm, 0.2 deg).
//! `benches/three_led.rs` times a fix (detection and solve) from such a frame.
//!
//! # Example
//! ```
//! use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
//! use visnav_geom::{CameraModel, Distortion, Intrinsics};
//! use visnav_pose::three_led::{ThreeLedConfig, ThreeLedTarget, solve};
//!
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! let k = Intrinsics { fx: 800.0, fy: 800.0, cx: 319.5, cy: 239.5, skew: 0.0 };
//! let camera = CameraModel::new(640, 480, k, Distortion { k1: -0.1, ..Distortion::default() })?;
//! let target = ThreeLedTarget::new(0.15, 0.10)?;
//! let truth = Isometry3::from_parts(
//!     Translation3::new(-0.1, 0.01, 1.2),
//!     UnitQuaternion::from_axis_angle(&Vector3::y_axis(), 0.2),
//! );
//! let px = target.leds().map(|p| {
//!     let q = camera.project(&(truth * p)).unwrap();
//!     [q.x, q.y]
//! });
//! let fix = solve(&camera, &target, &px, &ThreeLedConfig::default())?;
//! assert!((fix.t_m - truth.translation.vector).norm() < 1e-9);
//! assert!((fix.yaw_rad - 0.2).abs() < 1e-9);
//! # Ok(())
//! # }
//! ```

mod error;
pub mod p3p;
pub mod planar;
pub mod refine;

pub use error::ThreeLedError;
pub use p3p::p3p;
pub use planar::{PlanarPose, planar_closed_form};

use nalgebra::{
    Isometry3, Matrix4, Point2, Point3, SMatrix, Translation3, UnitQuaternion, Vector3,
};
use refine::{General, Planar, levenberg_marquardt, yaw_of};
use visnav_geom::CameraModel;

/// The target's LED layout: `L1 = (0, -a, 0)`, `L2 = (0, 0, -b)`, `L3 = (0, a, 0)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ThreeLedTarget {
    a_m: f64,
    b_m: f64,
}

impl ThreeLedTarget {
    /// A target with half-spacing `a_m` and middle offset `b_m` (metres, both finite > 0).
    pub fn new(a_m: f64, b_m: f64) -> Result<Self, ThreeLedError> {
        for (field, value) in [("a_m", a_m), ("b_m", b_m)] {
            if !(value.is_finite() && value > 0.0) {
                return Err(ThreeLedError::InvalidConfig {
                    field,
                    value,
                    why: "must be finite and > 0",
                });
            }
        }
        Ok(Self { a_m, b_m })
    }

    /// Half-spacing `a`, metres.
    pub fn a_m(&self) -> f64 {
        self.a_m
    }

    /// Middle LED offset `b`, metres.
    pub fn b_m(&self) -> f64 {
        self.b_m
    }

    /// `L1, L2, L3` in the target frame, metres.
    pub fn leds(&self) -> [Point3<f64>; 3] {
        [
            Point3::new(0.0, -self.a_m, 0.0),
            Point3::new(0.0, 0.0, -self.b_m),
            Point3::new(0.0, self.a_m, 0.0),
        ]
    }
}

/// Which degrees of freedom the refinement estimates.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Model {
    /// Yaw about the camera's y axis and translation (the air-bearing table).
    Planar,
    /// All six degrees of freedom.
    General,
}

/// How [`solve`] works.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ThreeLedConfig {
    /// The refinement's model. Default [`Model::Planar`].
    pub model: Model,
    /// Most damped solves of the refinement. Default 20.
    pub max_iterations: usize,
    /// Centroid noise per coordinate for the covariance, pixels. Default 0.02 (the IR
    /// detector's error on the simulator's noisy dock frames).
    pub centroid_sigma_px: f64,
    /// General model only: the pose to prefer among P3P's solutions (the last fix); without
    /// one the closed form's answer is the prior.
    pub prior: Option<Isometry3<f64>>,
}

impl Default for ThreeLedConfig {
    fn default() -> Self {
        Self {
            model: Model::Planar,
            max_iterations: 20,
            centroid_sigma_px: 0.02,
            prior: None,
        }
    }
}

/// How the refinement was started.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Start {
    /// The planar closed form.
    ClosedForm,
    /// The P3P solution nearest the prior.
    P3p,
}

/// A three-LED fix.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ThreeLedFix {
    /// `point_in_camera = camera_from_target * point_in_target`.
    pub camera_from_target: Isometry3<f64>,
    /// The target origin in the camera frame, metres.
    pub t_m: Vector3<f64>,
    /// Rotation about the camera's y axis, `atan2(R[0][2], R[2][2])`, radians.
    pub yaw_rad: f64,
    /// RMS over the three LEDs of the pixel distance to the reprojection, pixels.
    pub rms_px: f64,
    /// Covariance of `(t_x, t_y, t_z, yaw)` (square metres, radians) for
    /// [`ThreeLedConfig::centroid_sigma_px`].
    pub covariance: Matrix4<f64>,
    /// The model refined.
    pub model: Model,
    /// The start.
    pub start: Start,
    /// Damped solves of the refinement.
    pub iterations: usize,
}

/// Three blob centroids in `L1, L2, L3` order: sorted by image row (`L1` on top).
///
/// # Errors
/// [`ThreeLedError::WrongLedCount`] unless exactly three; [`ThreeLedError::NonFinite`].
pub fn order_leds(centroids_px: &[[f64; 2]]) -> Result<[[f64; 2]; 3], ThreeLedError> {
    let &[a, b, c] = centroids_px else {
        return Err(ThreeLedError::WrongLedCount {
            found: centroids_px.len(),
        });
    };
    let mut out = [a, b, c];
    if out.iter().flatten().any(|v| !v.is_finite()) {
        return Err(ThreeLedError::NonFinite { what: "centroid" });
    }
    out.sort_by(|p, q| p[1].total_cmp(&q[1]));
    Ok(out)
}

/// How [`choose`] picks among P3P's poses.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Choice<'a> {
    /// The pose nearest this one (translation distance in metres plus rotation angle in
    /// radians times 0.1 m).
    Prior(&'a Isometry3<f64>),
    /// The pose that reprojects a fourth LED (`point` in the target frame) nearest its
    /// `pixel` through `camera`.
    FourthLed {
        /// The camera.
        camera: &'a CameraModel,
        /// The fourth LED in the target frame, metres.
        point: Point3<f64>,
        /// Its pixel.
        pixel: [f64; 2],
    },
}

/// The pose of `poses` that `choice` prefers; `None` when there is none (or no pose puts
/// the fourth LED in front of the camera).
pub fn choose(poses: &[Isometry3<f64>], choice: Choice<'_>) -> Option<Isometry3<f64>> {
    let cost = |p: &Isometry3<f64>| -> f64 {
        match choice {
            Choice::Prior(prior) => {
                (p.translation.vector - prior.translation.vector).norm()
                    + 0.1 * p.rotation.angle_to(&prior.rotation)
            }
            Choice::FourthLed {
                camera,
                point,
                pixel,
            } => camera
                .project(&(p * point))
                .map_or(f64::INFINITY, |q| (q.x - pixel[0]).hypot(q.y - pixel[1])),
        }
    };
    poses
        .iter()
        .map(|p| (cost(p), *p))
        .filter(|(c, _)| c.is_finite())
        .min_by(|a, b| a.0.total_cmp(&b.0))
        .map(|(_, p)| p)
}

/// The fix from the three LEDs' pixels in `L1, L2, L3` order (see [`order_leds`]).
///
/// # Errors
/// [`ThreeLedError::NonFinite`], [`ThreeLedError::Camera`] when a pixel cannot be
/// undistorted, [`ThreeLedError::NoSolution`] when neither the closed form nor P3P gives a
/// pose or the refinement puts an LED behind the camera.
pub fn solve(
    camera: &CameraModel,
    target: &ThreeLedTarget,
    leds_px: &[[f64; 2]; 3],
    config: &ThreeLedConfig,
) -> Result<ThreeLedFix, ThreeLedError> {
    if !(config.centroid_sigma_px.is_finite() && config.centroid_sigma_px >= 0.0) {
        return Err(ThreeLedError::InvalidConfig {
            field: "centroid_sigma_px",
            value: config.centroid_sigma_px,
            why: "must be finite and >= 0",
        });
    }
    if leds_px.iter().flatten().any(|v| !v.is_finite()) {
        return Err(ThreeLedError::NonFinite { what: "LED pixel" });
    }
    let mut normalised = [Point2::origin(); 3];
    for (n, q) in normalised.iter_mut().zip(leds_px) {
        *n = camera.undistort_pixel(&Point2::new(q[0], q[1]))?;
    }
    let closed = planar_closed_form(target, &normalised).map(|p| {
        Isometry3::from_parts(
            Translation3::from(p.t),
            UnitQuaternion::from_axis_angle(&Vector3::y_axis(), p.yaw),
        )
    });
    let object = target.leds();
    let sigma2 = config.centroid_sigma_px * config.centroid_sigma_px;
    let behind = ThreeLedError::NoSolution {
        why: "the refinement put an LED behind the camera",
    };
    match config.model {
        Model::Planar => {
            let start = closed?;
            let r = levenberg_marquardt::<Planar, 4>(
                camera,
                &object,
                leds_px,
                start,
                config.max_iterations,
            )
            .ok_or(behind)?;
            let cov = invert(&r.jtj).map(|c| c * sigma2);
            // Parameters (yaw, t): reorder to (t, yaw).
            let perm = SMatrix::<f64, 4, 4>::from_fn(|i, j| f64::from(u8::from(j == (i + 1) % 4)));
            let covariance = perm * cov? * perm.transpose();
            Ok(fix(
                r.camera_from_target,
                r.sse,
                covariance,
                config,
                Start::ClosedForm,
                r.iterations,
            ))
        }
        Model::General => {
            let (start, how) = match (closed, config.prior) {
                (Ok(c), None) => (c, Start::ClosedForm),
                (closed, prior) => {
                    let rays = normalised.map(|n| Vector3::new(n.x, n.y, 1.0));
                    let poses = p3p(&object, &rays)?;
                    let prior = prior.or(closed.ok());
                    let pick = match prior {
                        Some(p) => choose(&poses, Choice::Prior(&p)),
                        None => poses.first().copied(),
                    };
                    (
                        pick.ok_or(ThreeLedError::NoSolution {
                            why: "P3P found no pose",
                        })?,
                        Start::P3p,
                    )
                }
            };
            let r = levenberg_marquardt::<General, 6>(
                camera,
                &object,
                leds_px,
                start,
                config.max_iterations,
            )
            .ok_or(behind)?;
            let cov6 = invert(&r.jtj)? * sigma2;
            let j = general_to_t_yaw(&r.camera_from_target);
            let covariance = j * cov6 * j.transpose();
            Ok(fix(
                r.camera_from_target,
                r.sse,
                covariance,
                config,
                how,
                r.iterations,
            ))
        }
    }
}

fn fix(
    camera_from_target: Isometry3<f64>,
    sse: f64,
    covariance: Matrix4<f64>,
    config: &ThreeLedConfig,
    start: Start,
    iterations: usize,
) -> ThreeLedFix {
    ThreeLedFix {
        camera_from_target,
        t_m: camera_from_target.translation.vector,
        yaw_rad: yaw_of(&camera_from_target.rotation),
        rms_px: (sse / 3.0).sqrt(),
        covariance,
        model: config.model,
        start,
        iterations,
    }
}

fn invert<const N: usize>(m: &SMatrix<f64, N, N>) -> Result<SMatrix<f64, N, N>, ThreeLedError> {
    m.cholesky()
        .map(|c| c.inverse())
        .ok_or(ThreeLedError::NoSolution {
            why: "the pose is not determined by the LEDs (singular normal matrix)",
        })
}

/// `d(t, yaw) / d(w, t)` of the general model at `pose`; the yaw column by central
/// differences of [`refine::yaw_of`] (1e-6 rad steps).
fn general_to_t_yaw(pose: &Isometry3<f64>) -> SMatrix<f64, 4, 6> {
    let mut j = SMatrix::<f64, 4, 6>::zeros();
    for k in 0..3 {
        j[(k, k + 3)] = 1.0;
        let mut w = Vector3::zeros();
        w[k] = 1e-6;
        let plus = yaw_of(&(UnitQuaternion::from_scaled_axis(w) * pose.rotation));
        let minus = yaw_of(&(UnitQuaternion::from_scaled_axis(-w) * pose.rotation));
        j[(3, k)] = wrap(plus - minus) / 2e-6;
    }
    j
}

fn wrap(a: f64) -> f64 {
    (a + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI
}

#[cfg(test)]
mod tests {
    use super::*;
    use visnav_geom::{Distortion, Intrinsics};

    fn camera() -> CameraModel {
        let k = Intrinsics {
            fx: 1500.0,
            fy: 1500.0,
            cx: 639.5,
            cy: 511.5,
            skew: 0.0,
        };
        let d = Distortion {
            k1: -0.12,
            k2: 0.05,
            p1: 1e-4,
            ..Distortion::default()
        };
        CameraModel::new(1280, 1024, k, d).unwrap()
    }

    fn pixels(cam: &CameraModel, target: &ThreeLedTarget, pose: &Isometry3<f64>) -> [[f64; 2]; 3] {
        target.leds().map(|p| {
            let q = cam.project(&(pose * p)).unwrap();
            [q.x, q.y]
        })
    }

    #[test]
    fn closed_form_and_both_refinements_recover_exact_poses() {
        let cam = camera();
        let target = ThreeLedTarget::new(0.15, 0.10).unwrap();
        for (x, z, yaw) in [
            (0.0, 0.5, 0.0),
            (-0.2, 1.0, 0.4),
            (0.3, 2.0, -0.6),
            (0.05, 0.7, 1.2),
        ] {
            let truth = Isometry3::from_parts(
                Translation3::new(x, 0.02, z),
                UnitQuaternion::from_axis_angle(&Vector3::y_axis(), yaw),
            );
            let px = pixels(&cam, &target, &truth);
            for model in [Model::Planar, Model::General] {
                let cfg = ThreeLedConfig {
                    model,
                    ..ThreeLedConfig::default()
                };
                let f = solve(&cam, &target, &px, &cfg).unwrap();
                assert!(
                    (f.t_m - truth.translation.vector).norm() < 1e-9,
                    "{model:?} {f:?}"
                );
                assert!((f.yaw_rad - yaw).abs() < 1e-9);
                assert!(f.rms_px < 1e-8);
                assert!(f.covariance[(2, 2)] > 0.0 && f.covariance[(3, 3)] > 0.0);
            }
        }
    }

    #[test]
    fn general_model_follows_roll_and_pitch_that_the_closed_form_cannot() {
        let cam = camera();
        let target = ThreeLedTarget::new(0.15, 0.10).unwrap();
        let truth = Isometry3::from_parts(
            Translation3::new(0.1, -0.05, 1.3),
            UnitQuaternion::from_euler_angles(0.05, 0.3, -0.04),
        );
        let px = pixels(&cam, &target, &truth);
        let cfg = ThreeLedConfig {
            model: Model::General,
            ..ThreeLedConfig::default()
        };
        let f = solve(&cam, &target, &px, &cfg).unwrap();
        assert!((f.t_m - truth.translation.vector).norm() < 1e-9, "{f:?}");
        assert!(f.camera_from_target.rotation.angle_to(&truth.rotation) < 1e-9);
        // The planar model fits the same pixels with an error it cannot remove.
        let p = solve(&cam, &target, &px, &ThreeLedConfig::default()).unwrap();
        assert!(p.rms_px > 1.0, "{}", p.rms_px);
    }

    #[test]
    fn covariance_predicts_the_scatter_of_noisy_fixes() {
        let cam = camera();
        let target = ThreeLedTarget::new(0.15, 0.10).unwrap();
        let truth = Isometry3::from_parts(
            Translation3::new(0.1, 0.0, 1.5),
            UnitQuaternion::from_axis_angle(&Vector3::y_axis(), 0.1),
        );
        let px = pixels(&cam, &target, &truth);
        let sigma = 0.05;
        let cfg = ThreeLedConfig {
            centroid_sigma_px: sigma,
            ..ThreeLedConfig::default()
        };
        // Box-Muller on a xorshift generator.
        let mut s = 0x1234_5678_9ABC_DEF1u64;
        let mut uniform = || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            ((s >> 11) as f64 + 0.5) / (1u64 << 53) as f64
        };
        let mut gauss =
            || (-2.0 * uniform().ln()).sqrt() * (std::f64::consts::TAU * uniform()).cos();
        let n = 2000;
        let mut sum_var_z = 0.0;
        let mut sum_var_yaw = 0.0;
        let reference = solve(&cam, &target, &px, &cfg).unwrap();
        for _ in 0..n {
            let noisy = px.map(|q| [q[0] + sigma * gauss(), q[1] + sigma * gauss()]);
            let f = solve(&cam, &target, &noisy, &cfg).unwrap();
            sum_var_z += (f.t_m.z - 1.5).powi(2);
            sum_var_yaw += (f.yaw_rad - 0.1).powi(2);
        }
        let ratio_z = sum_var_z / f64::from(n) / reference.covariance[(2, 2)];
        let ratio_yaw = sum_var_yaw / f64::from(n) / reference.covariance[(3, 3)];
        assert!((0.85..1.15).contains(&ratio_z), "z {ratio_z}");
        assert!((0.85..1.15).contains(&ratio_yaw), "yaw {ratio_yaw}");
    }

    #[test]
    fn p3p_ambiguity_is_resolved_by_a_prior_or_a_fourth_led() {
        let cam = camera();
        let target = ThreeLedTarget::new(0.15, 0.10).unwrap();
        let truth = Isometry3::from_parts(
            Translation3::new(0.1, -0.05, 1.3),
            UnitQuaternion::from_euler_angles(0.05, 0.3, -0.04),
        );
        let object = target.leds();
        let rays = object.map(|p| {
            let c = truth * p;
            c.coords / c.z
        });
        let poses = p3p(&object, &rays).unwrap();
        assert!(!poses.is_empty());
        let prior =
            Isometry3::from_parts(Translation3::new(0.1, 0.0, 1.2), UnitQuaternion::identity());
        let by_prior = choose(&poses, Choice::Prior(&prior)).unwrap();
        assert!((by_prior.translation.vector - truth.translation.vector).norm() < 1e-9);
        let fourth = Point3::new(0.1, 0.05, 0.0);
        let q = cam.project(&(truth * fourth)).unwrap();
        let by_fourth = choose(
            &poses,
            Choice::FourthLed {
                camera: &cam,
                point: fourth,
                pixel: [q.x, q.y],
            },
        )
        .unwrap();
        assert!(by_fourth.rotation.angle_to(&truth.rotation) < 1e-9);
    }

    #[test]
    fn bad_input_is_an_error_not_a_panic() {
        let cam = camera();
        let target = ThreeLedTarget::new(0.15, 0.10).unwrap();
        assert!(ThreeLedTarget::new(0.0, 0.1).is_err());
        assert!(order_leds(&[[1.0, 2.0], [3.0, 4.0]]).is_err());
        assert!(order_leds(&[[1.0, 2.0], [3.0, f64::NAN], [0.0, 0.0]]).is_err());
        let cfg = ThreeLedConfig::default();
        assert!(solve(&cam, &target, &[[f64::NAN, 0.0]; 3], &cfg).is_err());
        // All three on one pixel: no pose, an error.
        assert!(solve(&cam, &target, &[[600.0, 500.0]; 3], &cfg).is_err());
        // L3 above L1.
        let upside = [[640.0, 700.0], [650.0, 512.0], [640.0, 300.0]];
        assert!(solve(&cam, &target, &upside, &cfg).is_err());
    }
}
