//! Levenberg-Marquardt on the pixel reprojection error through the full camera model
//! (K. Levenberg, Q. Appl. Math. 2(2), 1944; D. Marquardt, SIAM J. Appl. Math. 11(2), 1963),
//! over `(rvec, t)` of `camera_from_object` as OpenCV's `SOLVEPNP_ITERATIVE` and
//! `solvePnPRefineLM` parametrise it. Marquardt's scaling: the damping multiplies the diagonal
//! of `J^T J`.

use nalgebra::{Matrix3, Matrix6, Point3, SMatrix, SVector, Vector2, Vector3};
use visnav_geom::CameraModel;
use visnav_geom::so3::{matrix_from_rvec, rvec_from_matrix, skew};

/// The normal equations at one pose.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Linearisation {
    /// `J^T J`, `J` the `2n x 6` Jacobian of the pixel residuals by `(rvec, t)`.
    pub jtj: Matrix6<f64>,
    /// `J^T r`.
    pub jtr: SVector<f64, 6>,
    /// Sum of squared pixel residuals, square pixels.
    pub sse: f64,
}

/// `(B, R)` with `d(R(r) p)/dr = -R [p]_x B` for every point `p` (G. Gallego and A. Yezzi,
/// "A compact formula for the derivative of a 3-D rotation in exponential coordinates", JMIV
/// 2015: `B = (r r^T + (R^T - I) [r]_x) / |r|^2`, and `B = I` at `r = 0`). `B` does not
/// depend on the point, so it is formed once per pose.
fn rotation_derivative(rvec: &Vector3<f64>) -> (Matrix3<f64>, Matrix3<f64>) {
    let r = matrix_from_rvec(rvec);
    let theta2 = rvec.norm_squared();
    if theta2 < 1e-20 {
        return (Matrix3::identity(), r);
    }
    let b = (rvec * rvec.transpose() + (r.transpose() - Matrix3::identity()) * skew(rvec)) / theta2;
    (b, r)
}

/// Residuals' normal equations at `(rvec, t)`; `None` when a point is not in front of the
/// camera or a value is not finite.
pub(crate) fn linearise(
    camera: &CameraModel,
    object: &[Point3<f64>],
    image_px: &[[f64; 2]],
    rvec: &Vector3<f64>,
    t: &Vector3<f64>,
) -> Option<Linearisation> {
    if rvec.iter().chain(t.iter()).any(|v| !v.is_finite()) {
        return None;
    }
    let (b, r) = rotation_derivative(rvec);
    let rb = -r;
    let mut jtj = Matrix6::zeros();
    let mut jtr = SVector::<f64, 6>::zeros();
    let mut sse = 0.0;
    for (p, q) in object.iter().zip(image_px) {
        let pc = Point3::from(r * p.coords + t);
        let proj = camera.project_with_jacobians(&pc).ok()?;
        let res = Vector2::new(proj.pixel.x - q[0], proj.pixel.y - q[1]);
        let d_rot = rb * skew(&p.coords) * b;
        let mut j = SMatrix::<f64, 2, 6>::zeros();
        j.fixed_view_mut::<2, 3>(0, 0)
            .copy_from(&(proj.d_pixel_d_point * d_rot));
        j.fixed_view_mut::<2, 3>(0, 3)
            .copy_from(&proj.d_pixel_d_point);
        jtj += j.transpose() * j;
        jtr += j.transpose() * res;
        sse += res.norm_squared();
    }
    if sse.is_finite() && jtj.iter().all(|v| v.is_finite()) {
        Some(Linearisation { jtj, jtr, sse })
    } else {
        None
    }
}

/// A refined pose.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Refined {
    /// Rodrigues vector, `|rvec| <= pi`.
    pub rvec: Vector3<f64>,
    /// Translation, metres.
    pub t: Vector3<f64>,
    /// The normal equations at the result.
    pub lin: Linearisation,
    /// Damped linear solves performed (accepted and rejected steps).
    pub iterations: usize,
}

/// Levenberg-Marquardt from `(rvec, t)` for at most `max_iterations` damped steps. `None` when
/// the start has a point behind the camera.
///
/// Stops when a step no longer changes the parameters (relative `1e-14`) or the error (relative
/// `1e-14`), or when the damping exceeds `1e10` without finding a descent.
pub(crate) fn levenberg_marquardt(
    camera: &CameraModel,
    object: &[Point3<f64>],
    image_px: &[[f64; 2]],
    mut rvec: Vector3<f64>,
    mut t: Vector3<f64>,
    max_iterations: usize,
) -> Option<Refined> {
    let mut lin = linearise(camera, object, image_px, &rvec, &t)?;
    let mut lambda = 1e-3;
    let mut iterations = 0;
    while iterations < max_iterations && lin.sse > 0.0 {
        iterations += 1;
        let mut a = lin.jtj;
        for k in 0..6 {
            a[(k, k)] *= 1.0 + lambda;
            a[(k, k)] += 1e-15;
        }
        let Some(step) = a.cholesky().map(|c| c.solve(&(-lin.jtr))) else {
            break;
        };
        let scale = rvec.norm() + t.norm() + 1e-12;
        let tiny = step.norm() <= 1e-14 * scale;
        let nr = rvec + step.fixed_rows::<3>(0);
        let nt = t + step.fixed_rows::<3>(3);
        match linearise(camera, object, image_px, &nr, &nt) {
            Some(l2) if l2.sse <= lin.sse => {
                let flat = lin.sse - l2.sse <= 1e-10 * lin.sse;
                (rvec, t, lin) = (nr, nt, l2);
                lambda = (lambda * 0.1).max(1e-12);
                if tiny || flat {
                    break;
                }
            }
            _ => {
                if tiny {
                    break;
                }
                lambda *= 10.0;
                if lambda > 1e10 {
                    break;
                }
            }
        }
    }
    // Report the rotation vector with |rvec| <= pi (OpenCV's `Rodrigues` form); the normal
    // equations are re-formed there, since they depend on where the rotation is parametrised.
    if rvec.norm() > std::f64::consts::PI
        && let Ok(r2) = rvec_from_matrix(&matrix_from_rvec(&rvec))
        && let Some(l2) = linearise(camera, object, image_px, &r2, &t)
    {
        (rvec, lin) = (r2, l2);
    }
    Some(Refined {
        rvec,
        t,
        lin,
        iterations,
    })
}
