//! General PnP (issue 5): the pose of a known 3-D point set (a board, a constellation, any
//! rigid target, planar or not) from 4 or more pixel correspondences, with the pose
//! covariance from the corner noise.
//!
//! # Principal items
//! - [`solve_pnp`]: EPnP (Lepetit, Moreno-Noguer, Fua 2009) on undistorted normalised points
//!   for the start, then Levenberg-Marquardt on the pixel reprojection error through the full
//!   camera model, distortion included (the equivalent of OpenCV's `SOLVEPNP_ITERATIVE`: the
//!   maximum-likelihood pose under isotropic Gaussian corner noise). Planar and nearly planar
//!   targets also start from both IPPE solutions (Collins and Bartoli 2014, as in
//!   [`crate::marker`]) and from EPnP's three-control-point planar variant; the refined start
//!   with the lowest error wins.
//! - [`epnp`]: EPnP alone (the equivalent of `SOLVEPNP_EPNP`), no refinement.
//! - [`refine_pnp`]: Levenberg-Marquardt from a pose the caller has (`solvePnPRefineLM`, or
//!   `solvePnP(useExtrinsicGuess = true)`).
//! - [`PnpSolution`]: `camera_from_object`, OpenCV's `rvec` and `tvec`, the RMS reprojection
//!   error in pixels, iterations, and [`PnpSolution::covariance`]: `sigma^2 (J^T J)^-1` of
//!   `(rvec, tvec)`, in the order and units of [`crate::marker::covariance`].
//!
//! Point counts: 4 or more, planar or not. EPnP's general case with 4 or 5 points relies on the
//! `N = 3, 4` null-space starts and is less reliable than with 6 or more (OpenCV's `ITERATIVE`
//! needs 6 for non-planar targets); the refinement does not care.
//!
//! # Accuracy and speed (measured)
//! Against OpenCV 5.1.0 on the golden vectors (`tests/pnp_golden.rs`; 4 distorted cameras,
//! 6 point sets, planar and not): noise-free poses equal the truth to 1e-9 (worst 1e-14
//! rad over 200 random scenes, `tests/pnp_props.rs`); with 0.5 px noise the RMS is never worse
//! than `SOLVEPNP_ITERATIVE`'s + 1e-6 px and the pose lies within 2.1e-3 standard deviations
//! of its pose where both reach the same minimum (in one case of 24 OpenCV stops in a worse
//! one, 1.40 px against 0.76 px). [`epnp`] agrees with `SOLVEPNP_EPNP` to 1e-7 noise-free
//! (non-planar) and reprojects better on planar targets. The covariance predicts the scatter
//! of 400 noisy solutions (mean chi-square 6.01 for 6 degrees of freedom). Time on a shared
//! 2-core machine, single-threaded (`tools/peer/peer_pnp.py`): [`solve_pnp`] 0.25 to 0.33 of
//! `SOLVEPNP_ITERATIVE`'s, [`epnp`] 0.3 to 0.6 of `SOLVEPNP_EPNP`'s.
//!
//! # Example
//! ```
//! use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};
//! use visnav_geom::{CameraModel, Distortion, Intrinsics};
//! use visnav_pose::pnp::{PnpConfig, solve_pnp};
//!
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! let k = Intrinsics { fx: 600.0, fy: 600.0, cx: 320.0, cy: 240.0, skew: 0.0 };
//! let camera = CameraModel::new(640, 480, k, Distortion { k1: -0.2, k2: 0.05, ..Distortion::default() })?;
//! let camera_from_object = Isometry3::from_parts(
//!     Translation3::new(0.05, -0.02, 1.2),
//!     UnitQuaternion::from_euler_angles(0.3, -0.4, 0.1),
//! );
//! let object = [
//!     [0.0, 0.0, 0.0], [0.2, 0.0, 0.0], [0.0, 0.2, 0.0], [0.0, 0.0, 0.2],
//!     [0.2, 0.2, 0.1], [0.1, 0.2, 0.2], [0.2, 0.05, 0.2],
//! ];
//! let mut image = Vec::new();
//! for p in &object {
//!     let q = camera.project(&(camera_from_object * Point3::from(*p)))?;
//!     image.push([q.x, q.y]);
//! }
//! let pose = solve_pnp(&camera, &object, &image, &PnpConfig::default())?;
//! let t = pose.camera_from_object.translation.vector;
//! assert!((t - Vector3::new(0.05, -0.02, 1.2)).norm() < 1e-9);
//! assert!(pose.rms_px < 1e-9);
//! let covariance = pose.covariance(0.1)?; // 0.1 px corner noise
//! assert!(covariance[(5, 5)] > 0.0);
//! # Ok(())
//! # }
//! ```

mod epnp;
mod frame;
mod refine;

use crate::marker::ippe;
use frame::PrincipalFrame;
use nalgebra::{
    Isometry3, Matrix3, Matrix6, Point2, Point3, Rotation3, Translation3, UnitQuaternion, Vector2,
    Vector3,
};
use visnav_geom::CameraModel;
use visnav_geom::so3::{matrix_from_rvec, rvec_from_matrix};

/// Fewest correspondences any method here accepts.
pub const MIN_POINTS: usize = 4;

/// The object points are collinear (or coincident) when the second principal variance is below
/// this fraction of the first.
const COLLINEAR_RATIO: f64 = 1e-12;
/// EPnP's general (four control point) case runs only when the third principal variance is at
/// least this fraction of the first; below it the target is planar to rounding.
const GENERAL_MIN_RATIO: f64 = 1e-10;

/// Everything that can go wrong in PnP.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum PnpError {
    /// Fewer correspondences than the method needs.
    #[error("need at least {needed} point pairs, got {found}")]
    TooFewPoints {
        /// Pairs given.
        found: usize,
        /// Pairs needed.
        needed: usize,
    },
    /// Object and image lists of different lengths.
    #[error("{object} object points but {image} image points")]
    LengthMismatch {
        /// Object points given.
        object: usize,
        /// Image points given.
        image: usize,
    },
    /// A NaN or infinity in the input.
    #[error("non-finite {what}")]
    NonFinite {
        /// Which input held it.
        what: &'static str,
    },
    /// A configuration that admits no pose (collinear or coincident points, a target seen
    /// edge-on, a rank-deficient Jacobian).
    #[error("degenerate configuration: {why}")]
    Degenerate {
        /// What was degenerate.
        why: &'static str,
    },
    /// A configuration value outside its documented range.
    #[error("invalid {what}: {why}")]
    InvalidConfig {
        /// Which field.
        what: &'static str,
        /// Why it was rejected.
        why: &'static str,
    },
    /// No start led to a pose with every point in front of the camera.
    #[error("no pose found: {why}")]
    NoSolution {
        /// Why.
        why: &'static str,
    },
    /// The camera model rejected a pixel or the camera itself.
    #[error(transparent)]
    Geom(#[from] visnav_geom::GeomError),
}

/// PnP settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PnpConfig {
    /// Most Levenberg-Marquardt steps per start (accepted and rejected; 0 leaves the start as
    /// it is). Default 50; convergence normally takes 3 to 10.
    pub max_iterations: usize,
    /// Planar starts (IPPE and planar EPnP) are tried as well when the object's third principal
    /// variance is below this fraction of its second. Default `1e-3` (the target's thickness
    /// below about 3% of its width). In `[0, 1]`.
    pub near_planar_ratio: f64,
}

impl Default for PnpConfig {
    fn default() -> Self {
        Self {
            max_iterations: 50,
            near_planar_ratio: 1e-3,
        }
    }
}

impl PnpConfig {
    /// A validated configuration.
    ///
    /// # Errors
    /// [`PnpError::InvalidConfig`] for a ratio outside `[0, 1]` or not finite.
    pub fn new(max_iterations: usize, near_planar_ratio: f64) -> Result<Self, PnpError> {
        let c = Self {
            max_iterations,
            near_planar_ratio,
        };
        c.validate()?;
        Ok(c)
    }

    /// Checks the fields (see [`PnpConfig::new`]).
    ///
    /// # Errors
    /// [`PnpError::InvalidConfig`].
    pub fn validate(&self) -> Result<(), PnpError> {
        if !(0.0..=1.0).contains(&self.near_planar_ratio) {
            return Err(PnpError::InvalidConfig {
                what: "near_planar_ratio",
                why: "must be in [0, 1]",
            });
        }
        Ok(())
    }
}

/// Where a pose came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum PnpStart {
    /// EPnP with four control points; `null_space_dim` is the `N` of the winning betas.
    Epnp {
        /// Number of null-space vectors (1 to 4).
        null_space_dim: usize,
    },
    /// EPnP's planar variant with three control points.
    EpnpPlanar {
        /// Number of null-space vectors (1 to 3).
        null_space_dim: usize,
    },
    /// One of the two IPPE solutions (0 or 1, in the order IPPE returns them).
    Ippe {
        /// Which of the two.
        index: usize,
    },
    /// The caller's pose ([`refine_pnp`]).
    Given,
}

/// A PnP pose.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PnpSolution {
    /// The object's pose in the camera frame: `point_in_camera = camera_from_object *
    /// point_in_object`.
    pub camera_from_object: Isometry3<f64>,
    /// Rodrigues vector of `camera_from_object`'s rotation (OpenCV's `rvec`, `|rvec| <= pi`),
    /// radians.
    pub rvec: Vector3<f64>,
    /// `camera_from_object`'s translation (OpenCV's `tvec`), metres.
    pub tvec: Vector3<f64>,
    /// Root mean square over the points of the pixel distance between each image point and the
    /// projection of its object point, pixels. (OpenCV's `solvePnPGeneric` reports this divided
    /// by `sqrt(2)`, a per-coordinate RMS.)
    pub rms_px: f64,
    /// Levenberg-Marquardt steps taken (accepted and rejected); 0 for [`epnp`].
    pub iterations: usize,
    /// The start that led to this pose.
    pub start: PnpStart,
    /// True when the planar starts were tried (the object is planar or nearly so).
    pub planar: bool,
    /// Number of correspondences.
    pub points: usize,
    /// `J^T J` at the pose, `J` the Jacobian of the `2n` pixel residuals with respect to
    /// `(rvec, tvec)` (pixels per radian and pixels per metre).
    pub normal_matrix: Matrix6<f64>,
}

impl PnpSolution {
    /// Covariance of `(rvec, tvec)` (radians and metres, in that order, as
    /// [`crate::marker::covariance`]) for independent Gaussian corner noise of `sigma_px` per
    /// coordinate: `sigma^2 (J^T J)^-1` at the pose (first order).
    ///
    /// # Errors
    /// [`PnpError::InvalidConfig`] for a negative or non-finite `sigma_px`;
    /// [`PnpError::Degenerate`] when `J^T J` is not positive definite.
    pub fn covariance(&self, sigma_px: f64) -> Result<Matrix6<f64>, PnpError> {
        if !(sigma_px.is_finite() && sigma_px >= 0.0) {
            return Err(PnpError::InvalidConfig {
                what: "sigma_px",
                why: "must be finite and non-negative",
            });
        }
        let chol = self.normal_matrix.cholesky().ok_or(PnpError::Degenerate {
            why: "the pose Jacobian is rank-deficient",
        })?;
        Ok(chol.inverse() * (sigma_px * sigma_px))
    }

    /// The covariance with the noise estimated from the residuals:
    /// `sigma^2 = 2 n rms^2 / (2 n - 6)` (`n >= 4`, so the denominator is at least 2).
    ///
    /// # Errors
    /// As [`PnpSolution::covariance`].
    pub fn covariance_from_residuals(&self) -> Result<Matrix6<f64>, PnpError> {
        let dof = (2 * self.points).saturating_sub(6).max(1) as f64;
        let sse = self.rms_px * self.rms_px * self.points as f64;
        self.covariance((sse / dof).sqrt())
    }
}

/// Validated, undistorted input.
struct Prepared {
    object: Vec<Point3<f64>>,
    normalised: Vec<Vector2<f64>>,
    frame: PrincipalFrame,
}

fn prepare(
    camera: &CameraModel,
    object: &[[f64; 3]],
    image_px: &[[f64; 2]],
) -> Result<Prepared, PnpError> {
    camera.validate()?;
    if object.len() != image_px.len() {
        return Err(PnpError::LengthMismatch {
            object: object.len(),
            image: image_px.len(),
        });
    }
    if object.len() < MIN_POINTS {
        return Err(PnpError::TooFewPoints {
            found: object.len(),
            needed: MIN_POINTS,
        });
    }
    if object.iter().flatten().any(|v| !v.is_finite()) {
        return Err(PnpError::NonFinite {
            what: "object point",
        });
    }
    if image_px.iter().flatten().any(|v| !v.is_finite()) {
        return Err(PnpError::NonFinite {
            what: "image point",
        });
    }
    let points: Vec<Point3<f64>> = object.iter().map(|p| Point3::from(*p)).collect();
    let frame = PrincipalFrame::new(&points).ok_or(PnpError::Degenerate {
        why: "object points' principal axes",
    })?;
    let v = frame.variances;
    if v.x.is_nan() || v.x <= 0.0 || v.y <= COLLINEAR_RATIO * v.x {
        return Err(PnpError::Degenerate {
            why: "object points are collinear or coincident",
        });
    }
    let mut normalised = Vec::with_capacity(image_px.len());
    for p in image_px {
        let q = camera.undistort_pixel(&Point2::new(p[0], p[1]))?;
        normalised.push(Vector2::new(q.x, q.y));
    }
    // Image points on one line: the target is seen edge-on (or the input is junk).
    let n = normalised.len() as f64;
    let c = normalised.iter().sum::<Vector2<f64>>() / n;
    let scatter = normalised.iter().fold(nalgebra::Matrix2::zeros(), |s, q| {
        s + (q - c) * (q - c).transpose()
    });
    let ev = scatter.symmetric_eigenvalues();
    let (lo, hi) = (ev.min(), ev.max());
    if hi.is_nan() || hi <= 0.0 || lo <= COLLINEAR_RATIO * hi {
        return Err(PnpError::Degenerate {
            why: "image points are collinear or coincident",
        });
    }
    Ok(Prepared {
        object: points,
        normalised,
        frame,
    })
}

fn is_planar(frame: &PrincipalFrame, config: &PnpConfig) -> bool {
    frame.variances.z <= config.near_planar_ratio * frame.variances.y
}

/// Pose of a rigid target from `object` points (its frame, metres) and their pixels:
/// EPnP (and, for planar targets, IPPE) starts refined by Levenberg-Marquardt on the pixel
/// reprojection error through the full camera model; the refined start with the lowest error.
///
/// # Errors
/// [`PnpError::TooFewPoints`], [`PnpError::LengthMismatch`], [`PnpError::NonFinite`],
/// [`PnpError::Degenerate`] (collinear object or image points), [`PnpError::NoSolution`], or a
/// camera error (a pixel the distortion model cannot invert).
pub fn solve_pnp(
    camera: &CameraModel,
    object: &[[f64; 3]],
    image_px: &[[f64; 2]],
    config: &PnpConfig,
) -> Result<PnpSolution, PnpError> {
    config.validate()?;
    let prep = prepare(camera, object, image_px)?;
    let planar = is_planar(&prep.frame, config);
    let starts = starts(&prep, planar);
    let mut best: Option<PnpSolution> = None;
    let mut minima: Vec<(UnitQuaternion<f64>, Vector3<f64>)> = Vec::with_capacity(starts.len());
    for (r, t, start) in starts {
        // A start already close to a minimum found from an earlier start would only find it
        // again (within 1e-3 rad and 1e-3 of the range).
        let q = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(r));
        if minima
            .iter()
            .any(|(qm, tm)| qm.angle_to(&q) < 1e-3 && (tm - t).norm() < 1e-3 * tm.norm())
        {
            continue;
        }
        let Ok(rvec) = rvec_from_matrix(&r) else {
            continue;
        };
        let Some(refined) = refine::levenberg_marquardt(
            camera,
            &prep.object,
            image_px,
            rvec,
            t,
            config.max_iterations,
        ) else {
            continue;
        };
        let sol = solution(&refined, start, planar, prep.object.len());
        minima.push((sol.camera_from_object.rotation, sol.tvec));
        if best.as_ref().is_none_or(|b| sol.rms_px < b.rms_px) {
            best = Some(sol);
        }
    }
    best.ok_or(PnpError::NoSolution {
        why: "every start left a point behind the camera",
    })
}

/// EPnP alone (no refinement), like `cv2.solvePnP(..., flags=SOLVEPNP_EPNP)`: four control
/// points, or three for a planar target (third principal variance below `1e-10` of the
/// first).
///
/// # Errors
/// As [`solve_pnp`].
pub fn epnp(
    camera: &CameraModel,
    object: &[[f64; 3]],
    image_px: &[[f64; 2]],
) -> Result<PnpSolution, PnpError> {
    let prep = prepare(camera, object, image_px)?;
    let v = prep.frame.variances;
    let planar = v.z < GENERAL_MIN_RATIO * v.x;
    let pose = epnp::solve(&prep.frame, &prep.object, &prep.normalised, planar).ok_or(
        PnpError::NoSolution {
            why: "EPnP found no finite pose",
        },
    )?;
    let start = if planar {
        PnpStart::EpnpPlanar {
            null_space_dim: pose.null_space_dim,
        }
    } else {
        PnpStart::Epnp {
            null_space_dim: pose.null_space_dim,
        }
    };
    let rvec = rvec_from_matrix(&pose.rotation)?;
    let refined =
        refine::levenberg_marquardt(camera, &prep.object, image_px, rvec, pose.translation, 0)
            .ok_or(PnpError::NoSolution {
                why: "a point is behind the camera at the EPnP pose",
            })?;
    Ok(solution(&refined, start, planar, prep.object.len()))
}

/// Levenberg-Marquardt from the caller's `camera_from_object = (rvec, tvec)` (OpenCV's
/// convention), like `cv2.solvePnPRefineLM`.
///
/// # Errors
/// As [`solve_pnp`]; [`PnpError::NonFinite`] for a non-finite start;
/// [`PnpError::NoSolution`] when the start has a point behind the camera.
pub fn refine_pnp(
    camera: &CameraModel,
    object: &[[f64; 3]],
    image_px: &[[f64; 2]],
    rvec: &Vector3<f64>,
    tvec: &Vector3<f64>,
    config: &PnpConfig,
) -> Result<PnpSolution, PnpError> {
    config.validate()?;
    if rvec.iter().chain(tvec.iter()).any(|v| !v.is_finite()) {
        return Err(PnpError::NonFinite { what: "rvec/tvec" });
    }
    let prep = prepare(camera, object, image_px)?;
    let planar = is_planar(&prep.frame, config);
    let refined = refine::levenberg_marquardt(
        camera,
        &prep.object,
        image_px,
        *rvec,
        *tvec,
        config.max_iterations,
    )
    .ok_or(PnpError::NoSolution {
        why: "a point is behind the camera at the given pose",
    })?;
    Ok(solution(
        &refined,
        PnpStart::Given,
        planar,
        prep.object.len(),
    ))
}

/// The starts for the refinement: general EPnP unless the target is planar to rounding; the
/// planar starts (both IPPE solutions, planar EPnP) when it is planar or nearly so.
fn starts(prep: &Prepared, planar: bool) -> Vec<(Matrix3<f64>, Vector3<f64>, PnpStart)> {
    let mut out = Vec::with_capacity(4);
    let v = prep.frame.variances;
    if v.z >= GENERAL_MIN_RATIO * v.x
        && let Some(p) = epnp::solve(&prep.frame, &prep.object, &prep.normalised, false)
    {
        out.push((
            p.rotation,
            p.translation,
            PnpStart::Epnp {
                null_space_dim: p.null_space_dim,
            },
        ));
    }
    if planar {
        if let Some(p) = epnp::solve(&prep.frame, &prep.object, &prep.normalised, true) {
            out.push((
                p.rotation,
                p.translation,
                PnpStart::EpnpPlanar {
                    null_space_dim: p.null_space_dim,
                },
            ));
        }
        out.extend(ippe_starts(prep));
    }
    out
}

/// Both IPPE solutions for the points projected onto their best-fit plane.
fn ippe_starts(prep: &Prepared) -> Vec<(Matrix3<f64>, Vector3<f64>, PnpStart)> {
    let f = &prep.frame;
    let (e1, e2) = (f.axes.column(0), f.axes.column(1));
    let plane: Vec<Vector2<f64>> = prep
        .object
        .iter()
        .map(|p| {
            let d = p.coords - f.centroid;
            Vector2::new(d.dot(&e1), d.dot(&e2))
        })
        .collect();
    let Some(h) = ippe::homography(&plane, &prep.normalised) else {
        return Vec::new();
    };
    let Some(rs) = ippe::rotations(&h) else {
        return Vec::new();
    };
    // camera_from_object = camera_from_plane * plane_from_object, where
    // point_in_plane = axes^T (point_in_object - centroid).
    let mut out = Vec::with_capacity(2);
    for (index, r) in rs.into_iter().enumerate() {
        let Some(t) = ippe::translation(&r, &plane, &prep.normalised) else {
            continue;
        };
        let rot = r * f.axes.transpose();
        out.push((rot, t - rot * f.centroid, PnpStart::Ippe { index }));
    }
    out
}

fn solution(refined: &refine::Refined, start: PnpStart, planar: bool, n: usize) -> PnpSolution {
    let r = matrix_from_rvec(&refined.rvec);
    let rot = Rotation3::from_matrix_unchecked(r);
    PnpSolution {
        camera_from_object: Isometry3::from_parts(
            Translation3::from(refined.t),
            UnitQuaternion::from_rotation_matrix(&rot),
        ),
        rvec: refined.rvec,
        tvec: refined.t,
        rms_px: (refined.lin.sse / n.max(1) as f64).sqrt(),
        iterations: refined.iterations,
        start,
        planar,
        points: n,
        normal_matrix: refined.lin.jtj,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use visnav_geom::{Distortion, Intrinsics};

    fn camera() -> CameraModel {
        let k = Intrinsics {
            fx: 600.0,
            fy: 610.0,
            cx: 320.0,
            cy: 240.0,
            skew: 0.0,
        };
        let d = Distortion {
            k1: -0.25,
            k2: 0.08,
            p1: 0.001,
            p2: -0.0005,
            ..Distortion::default()
        };
        CameraModel::new(640, 480, k, d).unwrap()
    }

    fn project(cam: &CameraModel, pose: &Isometry3<f64>, obj: &[[f64; 3]]) -> Vec<[f64; 2]> {
        obj.iter()
            .map(|p| {
                let q = cam.project(&(pose * Point3::from(*p))).unwrap();
                [q.x, q.y]
            })
            .collect()
    }

    #[test]
    fn epnp_alone_is_exact_on_exact_points_planar_and_not() {
        let cam = camera();
        let pose = Isometry3::from_parts(
            Translation3::new(0.1, -0.05, 1.5),
            UnitQuaternion::from_euler_angles(2.8, 0.3, -0.4),
        );
        let general: Vec<[f64; 3]> = (0..12)
            .map(|i| {
                let f = i as f64;
                [
                    (f * 0.37).sin() * 0.3,
                    (f * 0.91).cos() * 0.2,
                    (f * 1.7).sin() * 0.25,
                ]
            })
            .collect();
        let planar: Vec<[f64; 3]> = (0..12)
            .map(|i| [(i % 4) as f64 * 0.05, (i / 4) as f64 * 0.05, 0.0])
            .collect();
        for obj in [general, planar] {
            let img = project(&cam, &pose, &obj);
            let s = epnp(&cam, &obj, &img).unwrap();
            let angle = s.camera_from_object.rotation.angle_to(&pose.rotation);
            let dt = (s.tvec - pose.translation.vector).norm();
            assert!(
                angle < 1e-9 && dt < 1e-9,
                "angle {angle} dt {dt} {:?}",
                s.start
            );
        }
    }
}
