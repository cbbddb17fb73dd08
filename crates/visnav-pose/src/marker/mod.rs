//! Marker and board pose (issue 5): IPPE for squares and other planar targets with both
//! solutions, their reprojection errors, the one recommended and an `ambiguous` flag; the
//! pose covariance from the corner noise.
//!
//! # Principal items
//! - [`solve_square`]: a square marker of side `side_m` from its four corners in OpenCV's order
//!   (top-left, top-right, bottom-right, bottom-left); the marker frame is OpenCV's (origin at
//!   the centre, x right, y up, z out of the marker towards the viewer).
//! - [`solve_planar`]: any planar target (grid boards, ChArUco) from 4 or more points on its
//!   `z = 0` plane.
//! - [`MarkerPose`]: `best` and `alternative` [`PlanarSolution`]s and the `ambiguous` flag.
//! - [`covariance`]: the 6x6 covariance of `(rvec, t)` from isotropic corner noise.
//!
//! Both IPPE solutions are refined by Levenberg-Marquardt on the pixel reprojection error
//! through the full camera model (distortion included), so the recommended solution is the
//! maximum-likelihood pose under Gaussian corner noise.
//!
//! # Example
//! ```
//! use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};
//! use visnav_geom::{CameraModel, Distortion, Intrinsics};
//! use visnav_pose::marker::{solve_square, square_object_points, MarkerPoseConfig};
//!
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! let k = Intrinsics { fx: 600.0, fy: 600.0, cx: 320.0, cy: 240.0, skew: 0.0 };
//! let camera = CameraModel::new(640, 480, k, Distortion::default())?;
//! let camera_from_marker = Isometry3::from_parts(
//!     Translation3::new(0.05, -0.02, 0.8),
//!     UnitQuaternion::from_euler_angles(3.0, 0.4, 0.1),
//! );
//! let corners = square_object_points(0.07)
//!     .map(|p| camera.project(&(camera_from_marker * p)).map(|q| [q.x, q.y]));
//! let corners = [corners[0].clone()?, corners[1].clone()?, corners[2].clone()?, corners[3].clone()?];
//! let pose = solve_square(&camera, &corners, 0.07, &MarkerPoseConfig::default())?;
//! let t = pose.best.camera_from_marker.translation.vector;
//! assert!((t - Vector3::new(0.05, -0.02, 0.8)).norm() < 1e-6);
//! assert!(pose.best.reprojection_error_px < 1e-6);
//! # Ok(())
//! # }
//! ```

pub(crate) mod ippe;

use nalgebra::{
    Isometry3, Matrix3, Matrix6, Point2, Point3, Rotation3, SMatrix, SVector, Translation3,
    UnitQuaternion, Vector2, Vector3,
};
use visnav_geom::CameraModel;
use visnav_geom::so3::{matrix_from_rvec, rvec_from_matrix};

/// Everything that can go wrong in marker pose.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum MarkerPoseError {
    /// Too few points, or mismatched lists.
    #[error("need at least 4 point pairs (got {object} object and {image} image points)")]
    TooFewPoints {
        /// Object points given.
        object: usize,
        /// Image points given.
        image: usize,
    },
    /// The marker side is not finite and positive.
    #[error("invalid marker side {side_m} m")]
    InvalidSide {
        /// The side given, metres.
        side_m: f64,
    },
    /// The points are degenerate (collinear, coincident or non-finite).
    #[error("degenerate point configuration: {why}")]
    Degenerate {
        /// What failed.
        why: &'static str,
    },
    /// The camera model failed (a pixel it cannot undistort, a point behind it).
    #[error(transparent)]
    Geom(#[from] visnav_geom::GeomError),
}

/// Pose settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MarkerPoseConfig {
    /// Levenberg-Marquardt iterations per solution (0: the closed-form IPPE poses).
    pub refine_iterations: usize,
    /// The two solutions are `ambiguous` when the alternative's RMS reprojection error is
    /// below `ambiguity_ratio` times the best's ...
    pub ambiguity_ratio: f64,
    /// ... or below the best's plus `ambiguity_margin_px` (pixels): a difference that corner
    /// noise of that size can reverse.
    pub ambiguity_margin_px: f64,
}

impl Default for MarkerPoseConfig {
    fn default() -> Self {
        Self {
            refine_iterations: 10,
            ambiguity_ratio: 2.0,
            ambiguity_margin_px: 0.1,
        }
    }
}

/// One planar pose solution.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlanarSolution {
    /// The target's pose in the camera frame.
    pub camera_from_marker: Isometry3<f64>,
    /// Rodrigues vector of `camera_from_marker`'s rotation (OpenCV's `rvec`), radians.
    pub rvec: Vector3<f64>,
    /// RMS reprojection error over the points, pixels.
    pub reprojection_error_px: f64,
}

/// Both planar solutions, the recommended one first.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MarkerPose {
    /// The solution with the lower reprojection error: the one to use.
    pub best: PlanarSolution,
    /// The other planar solution (the "flip").
    pub alternative: PlanarSolution,
    /// True when the two errors are too close to call (see [`MarkerPoseConfig`]): the
    /// recommendation may be the flip, so fuse with other information (motion, other markers).
    pub ambiguous: bool,
}

/// The corners of a square marker of side `side_m` in its frame, in OpenCV's order:
/// `(-s/2, s/2, 0)`, `(s/2, s/2, 0)`, `(s/2, -s/2, 0)`, `(-s/2, -s/2, 0)`.
pub fn square_object_points(side_m: f64) -> [Point3<f64>; 4] {
    let h = side_m / 2.0;
    [
        Point3::new(-h, h, 0.0),
        Point3::new(h, h, 0.0),
        Point3::new(h, -h, 0.0),
        Point3::new(-h, -h, 0.0),
    ]
}

/// Pose of a square marker from its corners (pixels, OpenCV's order).
///
/// # Errors
/// [`MarkerPoseError::InvalidSide`], [`MarkerPoseError::Degenerate`] or a camera error.
pub fn solve_square(
    camera: &CameraModel,
    corners_px: &[[f64; 2]; 4],
    side_m: f64,
    config: &MarkerPoseConfig,
) -> Result<MarkerPose, MarkerPoseError> {
    if !(side_m.is_finite() && side_m > 0.0) {
        return Err(MarkerPoseError::InvalidSide { side_m });
    }
    let obj = square_object_points(side_m).map(|p| [p.x, p.y]);
    solve_planar(camera, &obj, corners_px, config)
}

/// Pose of a planar target from points `object_xy` on its `z = 0` plane (metres) and their
/// pixels.
///
/// # Errors
/// [`MarkerPoseError::TooFewPoints`], [`MarkerPoseError::Degenerate`] or a camera error.
pub fn solve_planar(
    camera: &CameraModel,
    object_xy: &[[f64; 2]],
    image_px: &[[f64; 2]],
    config: &MarkerPoseConfig,
) -> Result<MarkerPose, MarkerPoseError> {
    if object_xy.len() < 4 || object_xy.len() != image_px.len() {
        return Err(MarkerPoseError::TooFewPoints {
            object: object_xy.len(),
            image: image_px.len(),
        });
    }
    if object_xy
        .iter()
        .chain(image_px)
        .any(|p| !(p[0].is_finite() && p[1].is_finite()))
    {
        return Err(MarkerPoseError::Degenerate {
            why: "non-finite coordinates",
        });
    }
    // IPPE works about the plane's origin: centre the object points there.
    let n = object_xy.len() as f64;
    let centre = object_xy
        .iter()
        .fold(Vector2::zeros(), |a, p| a + Vector2::new(p[0], p[1]))
        / n;
    let plane: Vec<Vector2<f64>> = object_xy
        .iter()
        .map(|p| Vector2::new(p[0], p[1]) - centre)
        .collect();
    let mut normalised = Vec::with_capacity(image_px.len());
    for p in image_px {
        let q = camera.undistort_pixel(&Point2::new(p[0], p[1]))?;
        normalised.push(Vector2::new(q.x, q.y));
    }
    let h = ippe::homography(&plane, &normalised).ok_or(MarkerPoseError::Degenerate {
        why: "no homography (collinear or coincident points)",
    })?;
    let rs = ippe::rotations(&h).ok_or(MarkerPoseError::Degenerate {
        why: "the homography's Jacobian is singular",
    })?;
    let object: Vec<Point3<f64>> = object_xy
        .iter()
        .map(|p| Point3::new(p[0], p[1], 0.0))
        .collect();
    let centre3 = Vector3::new(centre.x, centre.y, 0.0);
    let mut sols = Vec::with_capacity(2);
    for r in rs {
        let t_c =
            ippe::translation(&r, &plane, &normalised).ok_or(MarkerPoseError::Degenerate {
                why: "translation system singular",
            })?;
        // Undo the centring: X_centred = X - c, so t = t_c - R c.
        let t = t_c - r * centre3;
        let rvec = rvec_from_matrix(&r)?;
        let (rvec, t) = refine(camera, &object, image_px, rvec, t, config.refine_iterations);
        sols.push(solution(camera, &object, image_px, rvec, t)?);
    }
    let (a, b) = (sols[0], sols[1]);
    let (best, alternative) = if a.reprojection_error_px <= b.reprojection_error_px {
        (a, b)
    } else {
        (b, a)
    };
    let (eb, ea) = (
        best.reprojection_error_px,
        alternative.reprojection_error_px,
    );
    let ambiguous = ea < config.ambiguity_ratio * eb || ea < eb + config.ambiguity_margin_px;
    Ok(MarkerPose {
        best,
        alternative,
        ambiguous,
    })
}

fn solution(
    camera: &CameraModel,
    object: &[Point3<f64>],
    image_px: &[[f64; 2]],
    rvec: Vector3<f64>,
    t: Vector3<f64>,
) -> Result<PlanarSolution, MarkerPoseError> {
    let r = matrix_from_rvec(&rvec);
    let mut sse = 0.0;
    for (p, q) in object.iter().zip(image_px) {
        let pc = Point3::from(r * p.coords + t);
        let e = match camera.project_checked(&pc) {
            Some(px) => (px.x - q[0]).powi(2) + (px.y - q[1]).powi(2),
            None => 1e12,
        };
        sse += e;
    }
    let rot = Rotation3::from_matrix_unchecked(orthonormalise(&r));
    Ok(PlanarSolution {
        camera_from_marker: Isometry3::from_parts(
            Translation3::from(t),
            UnitQuaternion::from_rotation_matrix(&rot),
        ),
        rvec,
        reprojection_error_px: (sse / object.len() as f64).sqrt(),
    })
}

fn orthonormalise(r: &Matrix3<f64>) -> Matrix3<f64> {
    let svd = r.svd(true, true);
    match (svd.u, svd.v_t) {
        (Some(u), Some(vt)) => u * vt,
        _ => *r,
    }
}

/// Residuals and the 2N x 6 Jacobian with respect to `(rvec, t)`; `None` for a point behind
/// the camera.
fn linearise(
    camera: &CameraModel,
    object: &[Point3<f64>],
    image_px: &[[f64; 2]],
    rvec: &Vector3<f64>,
    t: &Vector3<f64>,
) -> Option<(Matrix6<f64>, SVector<f64, 6>, f64)> {
    let mut jtj = Matrix6::zeros();
    let mut jtr = SVector::<f64, 6>::zeros();
    let mut sse = 0.0;
    for (p, q) in object.iter().zip(image_px) {
        let pp = camera.project_with_pose_jacobians(p, rvec, t).ok()?;
        let r = Vector2::new(pp.pixel.x - q[0], pp.pixel.y - q[1]);
        let mut j = SMatrix::<f64, 2, 6>::zeros();
        j.fixed_view_mut::<2, 3>(0, 0).copy_from(&pp.d_pixel_d_rvec);
        j.fixed_view_mut::<2, 3>(0, 3).copy_from(&pp.d_pixel_d_tvec);
        jtj += j.transpose() * j;
        jtr += j.transpose() * r;
        sse += r.norm_squared();
    }
    Some((jtj, jtr, sse))
}

/// Levenberg-Marquardt on the pixel reprojection error.
fn refine(
    camera: &CameraModel,
    object: &[Point3<f64>],
    image_px: &[[f64; 2]],
    mut rvec: Vector3<f64>,
    mut t: Vector3<f64>,
    iterations: usize,
) -> (Vector3<f64>, Vector3<f64>) {
    let mut lambda = 1e-3;
    let Some((mut jtj, mut jtr, mut sse)) = linearise(camera, object, image_px, &rvec, &t) else {
        return (rvec, t);
    };
    for _ in 0..iterations {
        let mut a = jtj;
        for k in 0..6 {
            a[(k, k)] *= 1.0 + lambda;
            a[(k, k)] += 1e-12;
        }
        let Some(step) = a.cholesky().map(|c| c.solve(&(-jtr))) else {
            break;
        };
        let (nr, nt) = (
            rvec + step.fixed_rows::<3>(0).into_owned(),
            t + step.fixed_rows::<3>(3).into_owned(),
        );
        match linearise(camera, object, image_px, &nr, &nt) {
            Some((j2, r2, s2)) if s2 <= sse => {
                let done = sse - s2 <= 1e-12 * sse.max(1e-30) || step.norm() < 1e-12;
                (rvec, t, jtj, jtr, sse) = (nr, nt, j2, r2, s2);
                lambda = (lambda * 0.3).max(1e-9);
                if done {
                    break;
                }
            }
            _ => {
                lambda *= 10.0;
                if lambda > 1e8 {
                    break;
                }
            }
        }
    }
    (rvec, t)
}

/// Covariance of `(rvec, t)` (radians and metres, in that order) for isotropic Gaussian corner
/// noise of `sigma_px` per coordinate: `sigma^2 (J^T J)^-1` at the solution (first order).
///
/// # Errors
/// [`MarkerPoseError::Degenerate`] when the Jacobian is rank-deficient or a point is behind
/// the camera.
pub fn covariance(
    camera: &CameraModel,
    solution: &PlanarSolution,
    object: &[Point3<f64>],
    sigma_px: f64,
) -> Result<Matrix6<f64>, MarkerPoseError> {
    let t = solution.camera_from_marker.translation.vector;
    let dummy: Vec<[f64; 2]> = vec![[0.0, 0.0]; object.len()];
    let (jtj, _, _) = linearise(camera, object, &dummy, &solution.rvec, &t).ok_or(
        MarkerPoseError::Degenerate {
            why: "a point projects behind the camera",
        },
    )?;
    let inv = jtj.try_inverse().ok_or(MarkerPoseError::Degenerate {
        why: "the pose Jacobian is rank-deficient",
    })?;
    Ok(inv * (sigma_px * sigma_px))
}

#[cfg(test)]
mod tests {
    use super::*;
    use visnav_geom::{Distortion, Intrinsics};

    fn cam() -> CameraModel {
        let k = Intrinsics {
            fx: 612.0,
            fy: 612.0,
            cx: 319.5,
            cy: 239.5,
            skew: 0.0,
        };
        CameraModel::new(640, 480, k, Distortion::default()).unwrap()
    }

    #[test]
    fn exact_corners_give_the_exact_pose_and_a_distinct_flip() {
        let camera = cam();
        let truth = Isometry3::from_parts(
            Translation3::new(0.1, 0.05, 0.9),
            UnitQuaternion::from_euler_angles(std::f64::consts::PI + 0.3, 0.5, 0.2),
        );
        let corners = square_object_points(0.07).map(|p| {
            let q = camera.project(&(truth * p)).unwrap();
            [q.x, q.y]
        });
        let pose = solve_square(&camera, &corners, 0.07, &MarkerPoseConfig::default()).unwrap();
        let err = pose
            .best
            .camera_from_marker
            .rotation
            .angle_to(&truth.rotation);
        assert!(err < 1e-8, "rotation error {err}");
        assert!(pose.best.reprojection_error_px < 1e-8);
        assert!(pose.alternative.reprojection_error_px > 0.0);
    }
}
