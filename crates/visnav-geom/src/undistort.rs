//! Undistortion: inverting the distortion map by Newton's method with its analytic Jacobian.
//!
//! OpenCV's `undistortPoints` runs five fixed-point iterations `x <- (x_d - delta(x)) / radial(x)`
//! by default, which leaves errors of 1e-3 px and more near the corners of wide lenses. Here the
//! equation `distort(x) = x_d` is solved by Newton's method with backtracking, which converges
//! quadratically; the result is accepted when the residual is below 1e-12 (normalized units,
//! about 1e-9 px for a 600 px focal length) and the Jacobian there has a positive determinant
//! (the solution lies on the sheet of the map that the image comes from). Otherwise the typed
//! error [`GeomError::UndistortDidNotConverge`] says where and why.
//!
//! [`undistort_points_opencv`] reproduces OpenCV's fixed-point iteration exactly, for parity
//! with code (such as `stereoRectify`) whose results depend on it.

use crate::{CameraModel, Distortion, GeomError};
use nalgebra::{Matrix3, Point2, Vector3};

/// Most Newton iterations before giving up.
pub const MAX_NEWTON_ITERATIONS: usize = 50;
/// Residual (normalized units, relative to `1 + max(|xd|, |yd|)`) below which a solution is
/// accepted.
pub const ACCEPT_RESIDUAL: f64 = 1e-12;

impl Distortion {
    /// The undistorted normalized point whose distortion is `(xd, yd)`.
    pub fn undistort_normalized(&self, xd: f64, yd: f64) -> Result<(f64, f64), GeomError> {
        if !(xd.is_finite() && yd.is_finite()) {
            return Err(GeomError::NonFinite {
                what: "distorted point",
            });
        }
        if self.is_zero() {
            return Ok((xd, yd));
        }
        let fail = |iterations: usize, residual: f64| GeomError::UndistortDidNotConverge {
            x: xd,
            y: yd,
            iterations,
            residual,
        };
        // Start from one step of OpenCV's fixed-point iteration, which removes most of the
        // radial term; fall back to the distorted point where that step is unusable.
        let (mut x, mut y) = self.fixed_point_step(xd, yd).unwrap_or((xd, yd));
        let mut d = self.distort_with_jacobian(x, y);
        let mut res = (d.xd - xd).hypot(d.yd - yd);
        let mut it = 0;
        while it < MAX_NEWTON_ITERATIONS {
            if res <= 1e-15 * (1.0 + xd.abs().max(yd.abs())) {
                break;
            }
            it += 1;
            let Some(inv) = d.jac.try_inverse() else {
                return Err(fail(it, res));
            };
            let step = inv * nalgebra::Vector2::new(d.xd - xd, d.yd - yd);
            if step.amax() <= 1e-15 * (1.0 + x.abs().max(y.abs())) {
                // At rounding level: take the step and stop (no line search needed).
                x -= step.x;
                y -= step.y;
                d = self.distort_with_jacobian(x, y);
                res = (d.xd - xd).hypot(d.yd - yd);
                break;
            }
            // Backtracking: halve the step until the residual decreases.
            let mut lambda = 1.0;
            let mut improved = false;
            for _ in 0..30 {
                let (nx, ny) = (x - lambda * step.x, y - lambda * step.y);
                let nd = self.distort_with_jacobian(nx, ny);
                let nres = (nd.xd - xd).hypot(nd.yd - yd);
                if nres.is_finite() && nres < res {
                    x = nx;
                    y = ny;
                    d = nd;
                    res = nres;
                    improved = true;
                    break;
                }
                lambda *= 0.5;
            }
            if !improved {
                // No descent possible: converged to rounding, or stuck.
                break;
            }
        }
        let accepted = res <= ACCEPT_RESIDUAL * (1.0 + xd.abs().max(yd.abs()));
        if !accepted || d.jac.determinant() <= 0.0 {
            return Err(fail(it, res));
        }
        Ok((x, y))
    }
}

impl Distortion {
    /// One step `x <- (x_d - delta(x_d)) / radial(x_d)` from the distorted point.
    #[inline]
    fn fixed_point_step(&self, xo: f64, yo: f64) -> Option<(f64, f64)> {
        let (xd, yd) = self.remove_tilt(xo, yo)?;
        let r2 = xd * xd + yd * yd;
        let num = 1.0 + r2 * (self.k1 + r2 * (self.k2 + r2 * self.k3));
        let den = 1.0 + r2 * (self.k4 + r2 * (self.k5 + r2 * self.k6));
        let radial = num / den;
        if !(radial.is_finite() && radial > 0.1) {
            return None;
        }
        let r4 = r2 * r2;
        let dx =
            2.0 * self.p1 * xd * yd + self.p2 * (r2 + 2.0 * xd * xd) + self.s1 * r2 + self.s2 * r4;
        let dy =
            self.p1 * (r2 + 2.0 * yd * yd) + 2.0 * self.p2 * xd * yd + self.s3 * r2 + self.s4 * r4;
        Some(((xd - dx) / radial, (yd - dy) / radial))
    }
}

/// Maps an undistorted normalized point through an optional rectifying rotation `r` and new
/// camera matrix `p` (the left 3x3 of a projection matrix), as OpenCV's `undistortPoints` does.
#[inline]
fn apply_r_p(x: f64, y: f64, rp: &Option<Matrix3<f64>>) -> Point2<f64> {
    match rp {
        None => Point2::new(x, y),
        Some(m) => {
            let v = m * Vector3::new(x, y, 1.0);
            let w = 1.0 / v.z;
            Point2::new(v.x * w, v.y * w)
        }
    }
}

fn combine_r_p(r: Option<&Matrix3<f64>>, p: Option<&Matrix3<f64>>) -> Option<Matrix3<f64>> {
    match (r, p) {
        (None, None) => None,
        (Some(r), None) => Some(*r),
        (None, Some(p)) => Some(*p),
        (Some(r), Some(p)) => Some(p * r),
    }
}

impl CameraModel {
    /// Undistorted normalized coordinates `(X/Z, Y/Z)` of a pixel.
    pub fn undistort_pixel(&self, pixel: &Point2<f64>) -> Result<Point2<f64>, GeomError> {
        if !(pixel.x.is_finite() && pixel.y.is_finite()) {
            return Err(GeomError::NonFinite { what: "pixel" });
        }
        let (xd, yd) = self.intrinsics.normalized_from_pixel(pixel);
        let (x, y) = self.distortion.undistort_normalized(xd, yd)?;
        Ok(Point2::new(x, y))
    }

    /// The unit-depth ray `(x, y, 1)` in the camera frame through a pixel.
    pub fn ray_from_pixel(&self, pixel: &Point2<f64>) -> Result<Vector3<f64>, GeomError> {
        let n = self.undistort_pixel(pixel)?;
        Ok(Vector3::new(n.x, n.y, 1.0))
    }

    /// Equivalent of `cv2.undistortPoints(pixels, K, dist, R=r, P=p)` with a converged solver.
    ///
    /// Without `r` and `p` the output is normalized coordinates; with `p` (the left 3x3 of a
    /// projection matrix such as `stereoRectify`'s `P1`) it is pixels of that camera; `r`
    /// rotates the ray first (a rectifying rotation `R1`).
    pub fn undistort_points(
        &self,
        pixels: &[Point2<f64>],
        r: Option<&Matrix3<f64>>,
        p: Option<&Matrix3<f64>>,
    ) -> Result<Vec<Point2<f64>>, GeomError> {
        self.intrinsics.validate()?;
        self.distortion.validate()?;
        if r.into_iter()
            .chain(p)
            .flat_map(|m| m.iter())
            .any(|v| !v.is_finite())
        {
            return Err(GeomError::NonFinite { what: "R or P" });
        }
        let rp = combine_r_p(r, p);
        pixels
            .iter()
            .map(|px| {
                let n = self.undistort_pixel(px)?;
                Ok(apply_r_p(n.x, n.y, &rp))
            })
            .collect()
    }
}

/// OpenCV's `undistortPoints` fixed-point iteration, step for step (`iterations` = 5 is
/// OpenCV's default), with optional `r` and `p` as in [`CameraModel::undistort_points`].
///
/// Like OpenCV it ignores the skew term of `K` and never fails: it stops early (returning the
/// distorted point) when the radial factor turns negative.
pub fn undistort_points_opencv(
    camera: &CameraModel,
    pixels: &[Point2<f64>],
    r: Option<&Matrix3<f64>>,
    p: Option<&Matrix3<f64>>,
    iterations: usize,
) -> Vec<Point2<f64>> {
    let rp = combine_r_p(r, p);
    pixels
        .iter()
        .map(|px| undistort_one_opencv(camera, px, &rp, iterations))
        .collect()
}

#[inline]
pub(crate) fn undistort_one_opencv(
    camera: &CameraModel,
    px: &Point2<f64>,
    rp: &Option<Matrix3<f64>>,
    iterations: usize,
) -> Point2<f64> {
    let k = &camera.intrinsics;
    let d = &camera.distortion;
    let (ifx, ify) = (1.0 / k.fx, 1.0 / k.fy);
    let x0 = (px.x - k.cx) * ifx;
    let y0 = (px.y - k.cy) * ify;
    let (mut x, mut y) = (x0, y0);
    if !d.is_zero() {
        for _ in 0..iterations {
            let r2 = x * x + y * y;
            let icdist = (1.0 + ((d.k6 * r2 + d.k5) * r2 + d.k4) * r2)
                / (1.0 + ((d.k3 * r2 + d.k2) * r2 + d.k1) * r2);
            if icdist < 0.0 {
                x = x0;
                y = y0;
                break;
            }
            let delta_x = 2.0 * d.p1 * x * y + d.p2 * (r2 + 2.0 * x * x);
            let delta_y = d.p1 * (r2 + 2.0 * y * y) + 2.0 * d.p2 * x * y;
            x = (x0 - delta_x) * icdist;
            y = (y0 - delta_y) * icdist;
        }
    }
    match rp {
        None => Point2::new(x, y),
        Some(m) => {
            let xx = m[(0, 0)] * x + m[(0, 1)] * y + m[(0, 2)];
            let yy = m[(1, 0)] * x + m[(1, 1)] * y + m[(1, 2)];
            let ww = 1.0 / (m[(2, 0)] * x + m[(2, 1)] * y + m[(2, 2)]);
            Point2::new(xx * ww, yy * ww)
        }
    }
}
