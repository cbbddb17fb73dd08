//! Levenberg-Marquardt on the pixel error of the three LEDs through the full (distorted)
//! camera, with the covariance of the result.
//!
//! Two models ([`super::Model`]):
//! - planar, 4 parameters `(beta, t_x, t_y, t_z)` of `camera_from_target = (R_y(beta), t)`
//!   (the table keeps the camera's y axis parallel to the target's): six residuals for four
//!   unknowns, so the noise of all six image coordinates is averaged;
//! - general, 6 parameters: a rotation increment `w` applied on the left,
//!   `R <- exp([w]x) R`, and `t`: six residuals for six unknowns, an exact fit (the refined
//!   P3P), whose covariance says how the noise maps into all six degrees of freedom.
//!
//! The covariance is `sigma^2 (J^T J)^-1` at the solution (first order, independent Gaussian
//! centroid noise of `sigma` pixels per coordinate). Marquardt's damping scales the diagonal
//! (K. Levenberg 1944; D. Marquardt 1963).

use nalgebra::{Isometry3, Point3, SMatrix, SVector, Translation3, UnitQuaternion, Vector3};
use visnav_geom::CameraModel;

/// The refined pose and its normal matrix.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Refined<const N: usize> {
    pub camera_from_target: Isometry3<f64>,
    pub jtj: SMatrix<f64, N, N>,
    pub sse: f64,
    pub iterations: usize,
}

/// A parametrisation of the pose: how a step updates it and how a point moves with it.
pub(crate) trait PoseModel<const N: usize> {
    /// The pose after `step`.
    fn apply(pose: &Isometry3<f64>, step: &SVector<f64, N>) -> Isometry3<f64>;
    /// `d(point_in_camera) / d(step)` at `step = 0`, for the point `x` in the target frame.
    fn d_point(pose: &Isometry3<f64>, x: &Point3<f64>) -> SMatrix<f64, 3, N>;
}

/// Yaw about the camera's y axis and translation.
pub(crate) struct Planar;
/// Full rotation and translation.
pub(crate) struct General;

/// The yaw of a rotation about y: `atan2(R[0][2], R[2][2])`.
pub(crate) fn yaw_of(rotation: &UnitQuaternion<f64>) -> f64 {
    let r = rotation.to_rotation_matrix();
    r[(0, 2)].atan2(r[(2, 2)])
}

impl PoseModel<4> for Planar {
    fn apply(pose: &Isometry3<f64>, step: &SVector<f64, 4>) -> Isometry3<f64> {
        let yaw = yaw_of(&pose.rotation) + step[0];
        Isometry3::from_parts(
            Translation3::from(pose.translation.vector + Vector3::new(step[1], step[2], step[3])),
            UnitQuaternion::from_axis_angle(&Vector3::y_axis(), yaw),
        )
    }
    fn d_point(pose: &Isometry3<f64>, x: &Point3<f64>) -> SMatrix<f64, 3, 4> {
        // d(R_y(b) x)/db = y_hat x (R_y(b) x).
        let rx = pose.rotation * x.coords;
        let d_yaw = Vector3::y().cross(&rx);
        let mut j = SMatrix::<f64, 3, 4>::zeros();
        j.set_column(0, &d_yaw);
        j.fixed_view_mut::<3, 3>(0, 1)
            .copy_from(&nalgebra::Matrix3::identity());
        j
    }
}

impl PoseModel<6> for General {
    fn apply(pose: &Isometry3<f64>, step: &SVector<f64, 6>) -> Isometry3<f64> {
        let w = Vector3::new(step[0], step[1], step[2]);
        Isometry3::from_parts(
            Translation3::from(pose.translation.vector + Vector3::new(step[3], step[4], step[5])),
            UnitQuaternion::from_scaled_axis(w) * pose.rotation,
        )
    }
    fn d_point(pose: &Isometry3<f64>, x: &Point3<f64>) -> SMatrix<f64, 3, 6> {
        // d(exp([w]x) R x)/dw = -[R x]x.
        let rx = pose.rotation * x.coords;
        let mut j = SMatrix::<f64, 3, 6>::zeros();
        j.fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&(-visnav_geom::so3::skew(&rx)));
        j.fixed_view_mut::<3, 3>(0, 3)
            .copy_from(&nalgebra::Matrix3::identity());
        j
    }
}

fn linearise<M: PoseModel<N>, const N: usize>(
    camera: &CameraModel,
    object: &[Point3<f64>; 3],
    pixels: &[[f64; 2]; 3],
    pose: &Isometry3<f64>,
) -> Option<(SMatrix<f64, N, N>, SVector<f64, N>, f64)> {
    let mut jtj = SMatrix::<f64, N, N>::zeros();
    let mut jtr = SVector::<f64, N>::zeros();
    let mut sse = 0.0;
    for (x, q) in object.iter().zip(pixels) {
        let pc = pose * x;
        let proj = camera.project_with_jacobians(&pc).ok()?;
        let r = nalgebra::Vector2::new(proj.pixel.x - q[0], proj.pixel.y - q[1]);
        let j = proj.d_pixel_d_point * M::d_point(pose, x);
        jtj += j.transpose() * j;
        jtr += j.transpose() * r;
        sse += r.norm_squared();
    }
    (sse.is_finite() && jtj.iter().all(|v| v.is_finite())).then_some((jtj, jtr, sse))
}

/// Levenberg-Marquardt from `start`, at most `max_iterations` damped solves; `None` when the
/// start puts an LED behind the camera.
pub(crate) fn levenberg_marquardt<M: PoseModel<N>, const N: usize>(
    camera: &CameraModel,
    object: &[Point3<f64>; 3],
    pixels: &[[f64; 2]; 3],
    start: Isometry3<f64>,
    max_iterations: usize,
) -> Option<Refined<N>> {
    let mut pose = start;
    let (mut jtj, mut jtr, mut sse) = linearise::<M, N>(camera, object, pixels, &pose)?;
    let mut lambda = 1e-4;
    let mut iterations = 0;
    while iterations < max_iterations && sse > 1e-24 {
        iterations += 1;
        let mut a = jtj;
        for k in 0..N {
            a[(k, k)] = a[(k, k)] * (1.0 + lambda) + 1e-18;
        }
        let Some(step) = a.cholesky().map(|c| c.solve(&(-jtr))) else {
            break;
        };
        let candidate = M::apply(&pose, &step);
        let tiny = step.norm() <= 1e-13 * (1.0 + pose.translation.vector.norm());
        match linearise::<M, N>(camera, object, pixels, &candidate) {
            Some((j2, r2, s2)) if s2 <= sse => {
                let flat = sse - s2 <= 1e-12 * sse;
                (pose, jtj, jtr, sse) = (candidate, j2, r2, s2);
                lambda = (lambda * 0.1).max(1e-12);
                if tiny || flat {
                    break;
                }
            }
            _ => {
                lambda *= 10.0;
                if tiny || lambda > 1e8 {
                    break;
                }
            }
        }
    }
    Some(Refined {
        camera_from_target: pose,
        jtj,
        sse,
        iterations,
    })
}
