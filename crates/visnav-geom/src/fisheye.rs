//! The fisheye (equidistant, Kannala-Brandt) camera model of OpenCV's `cv2.fisheye` module.
//!
//! J. Kannala and S. Brandt, "A generic camera model and calibration method for conventional,
//! wide-angle, and fish-eye lenses", IEEE TPAMI 28(8), 2006, with OpenCV's four odd terms:
//! for a point in the camera frame with `a = X/Z`, `b = Y/Z`, `r = sqrt(a^2 + b^2)`,
//!
//! ```text
//! theta   = atan(r)
//! theta_d = theta (1 + k1 theta^2 + k2 theta^4 + k3 theta^6 + k4 theta^8)
//! x' = (theta_d / r) a,   y' = (theta_d / r) b
//! u = fx x' + skew y' + cx,   v = fy y' + cy
//! ```
//!
//! OpenCV writes the skew as `alpha` with `u = fx (x' + alpha y') + cx`; `skew = fx alpha` here,
//! the `K[0][1]` of the camera matrix, as in [`crate::camera`]. Wide lenses (hazard cameras,
//! navcams) are calibrated with this model: the radial polynomial is in the angle, so it stays
//! well-behaved towards 90 degrees off axis where the standard model's `r^6` term explodes.
//! Only points in front of the camera (`Z > 0`) project, as in OpenCV.

use crate::{GeomError, Intrinsics};
use nalgebra::{Matrix2, Matrix2x3, Point2, Point3, SMatrix, Vector3};
use serde::{Deserialize, Serialize};

/// The four coefficients of `cv2.fisheye`'s `D`, in its order.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct FisheyeDistortion {
    /// theta^3 term.
    pub k1: f64,
    /// theta^5 term.
    pub k2: f64,
    /// theta^7 term.
    pub k3: f64,
    /// theta^9 term.
    pub k4: f64,
}

/// A calibrated fisheye camera: image size, intrinsics and the four angle coefficients.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FisheyeModel {
    /// Image width, pixels.
    pub width: u32,
    /// Image height, pixels.
    pub height: u32,
    /// Pinhole intrinsics (`skew = fx alpha`).
    pub intrinsics: Intrinsics,
    /// `k1..k4`.
    pub distortion: FisheyeDistortion,
}

/// Jacobian of a pixel with respect to the 9 fisheye parameters, in the order
/// `fx, fy, cx, cy, skew, k1, k2, k3, k4`.
pub type FisheyeIntrinsicsJacobian = SMatrix<f64, 2, 9>;

/// A projected pixel with its derivatives.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FisheyeProjection {
    /// The pixel.
    pub pixel: Point2<f64>,
    /// `d(u, v) / d(X, Y, Z)` of the point in the camera frame.
    pub d_pixel_d_point: Matrix2x3<f64>,
    /// `d(u, v) / d(fx, fy, cx, cy, skew, k1, k2, k3, k4)`.
    pub d_pixel_d_intrinsics: FisheyeIntrinsicsJacobian,
}

impl FisheyeDistortion {
    /// From `cv2.fisheye`'s `D` (exactly 4 coefficients).
    pub fn from_opencv(d: &[f64]) -> Result<Self, GeomError> {
        if d.len() != 4 {
            return Err(GeomError::DistortionLength { len: d.len() });
        }
        if d.iter().any(|v| !v.is_finite()) {
            return Err(GeomError::NonFinite {
                what: "fisheye coefficient",
            });
        }
        Ok(Self {
            k1: d[0],
            k2: d[1],
            k3: d[2],
            k4: d[3],
        })
    }

    /// `[k1, k2, k3, k4]`, `cv2.fisheye`'s `D`.
    pub fn to_opencv(&self) -> [f64; 4] {
        [self.k1, self.k2, self.k3, self.k4]
    }

    /// `theta_d(theta)` and `d theta_d / d theta`.
    fn theta_d(&self, theta: f64) -> (f64, f64) {
        let t2 = theta * theta;
        let poly = 1.0 + t2 * (self.k1 + t2 * (self.k2 + t2 * (self.k3 + t2 * self.k4)));
        let dpoly = 1.0
            + t2 * (3.0 * self.k1
                + t2 * (5.0 * self.k2 + t2 * (7.0 * self.k3 + t2 * 9.0 * self.k4)));
        (theta * poly, dpoly)
    }

    /// The distorted point `(x', y')` of `(a, b) = (X/Z, Y/Z)`, with `d(x', y')/d(a, b)` and
    /// `d(x', y')/d(k1..k4)`.
    fn distort_with_jacobian(
        &self,
        a: f64,
        b: f64,
    ) -> (f64, f64, Matrix2<f64>, SMatrix<f64, 2, 4>) {
        let r2 = a * a + b * b;
        let r = r2.sqrt();
        if r < 1e-10 {
            // theta_d / r -> 1 and its derivative -> 0 on the axis.
            return (a, b, Matrix2::identity(), SMatrix::zeros());
        }
        let theta = r.atan();
        let (td, dtd) = self.theta_d(theta);
        let s = td / r;
        // ds/dr = (dtd/dtheta * dtheta/dr * r - td) / r^2
        let ds_dr = (dtd / (1.0 + r2) * r - td) / r2;
        let (ca, cb) = (a / r, b / r);
        let jac = Matrix2::new(
            s + a * ds_dr * ca,
            a * ds_dr * cb,
            b * ds_dr * ca,
            s + b * ds_dr * cb,
        );
        let t2 = theta * theta;
        let powers = [
            theta * t2,
            theta * t2 * t2,
            theta * t2 * t2 * t2,
            theta * t2 * t2 * t2 * t2,
        ];
        let mut dk = SMatrix::<f64, 2, 4>::zeros();
        for (i, p) in powers.iter().enumerate() {
            dk[(0, i)] = ca * p;
            dk[(1, i)] = cb * p;
        }
        (s * a, s * b, jac, dk)
    }
}

impl FisheyeModel {
    /// A checked model.
    pub fn new(
        width: u32,
        height: u32,
        intrinsics: Intrinsics,
        distortion: FisheyeDistortion,
    ) -> Result<Self, GeomError> {
        let m = Self {
            width,
            height,
            intrinsics,
            distortion,
        };
        m.validate()?;
        Ok(m)
    }

    /// Checks finite, positive focal lengths and finite coefficients.
    pub fn validate(&self) -> Result<(), GeomError> {
        self.intrinsics.validate()?;
        if self.distortion.to_opencv().iter().any(|v| !v.is_finite()) {
            return Err(GeomError::NonFinite {
                what: "fisheye coefficient",
            });
        }
        Ok(())
    }

    /// The pixel of a point in the camera frame (`Z > 0`), as `cv2.fisheye.projectPoints`.
    pub fn project(&self, point_in_camera: &Point3<f64>) -> Result<Point2<f64>, GeomError> {
        Ok(self.project_with_jacobians(point_in_camera)?.pixel)
    }

    /// The pixel with its analytic Jacobians.
    pub fn project_with_jacobians(
        &self,
        point_in_camera: &Point3<f64>,
    ) -> Result<FisheyeProjection, GeomError> {
        let p = point_in_camera;
        if !(p.x.is_finite() && p.y.is_finite() && p.z.is_finite()) {
            return Err(GeomError::NonFinite { what: "point" });
        }
        if p.z <= 0.0 {
            return Err(GeomError::PointBehindCamera { z_m: p.z });
        }
        let k = &self.intrinsics;
        let iz = 1.0 / p.z;
        let (a, b) = (p.x * iz, p.y * iz);
        let (xd, yd, jac, dk) = self.distortion.distort_with_jacobian(a, b);
        let pixel = Point2::new(k.fx * xd + k.skew * yd + k.cx, k.fy * yd + k.cy);
        let d_pix_d_dist = Matrix2::new(k.fx, k.skew, 0.0, k.fy);
        let d_norm_d_point = Matrix2x3::new(iz, 0.0, -a * iz, 0.0, iz, -b * iz);
        let mut j = FisheyeIntrinsicsJacobian::zeros();
        j[(0, 0)] = xd;
        j[(1, 1)] = yd;
        j[(0, 2)] = 1.0;
        j[(1, 3)] = 1.0;
        j[(0, 4)] = yd;
        let d_pix_dk = d_pix_d_dist * dk;
        j.fixed_view_mut::<2, 4>(0, 5).copy_from(&d_pix_dk);
        Ok(FisheyeProjection {
            pixel,
            d_pixel_d_point: d_pix_d_dist * jac * d_norm_d_point,
            d_pixel_d_intrinsics: j,
        })
    }

    /// Pixels of world points seen from `camera_from_world = (rvec, tvec)`, like
    /// `cv2.fisheye.projectPoints(points, rvec, tvec, K, D)`.
    pub fn project_points(
        &self,
        points_in_world: &[Point3<f64>],
        rvec: &Vector3<f64>,
        tvec: &Vector3<f64>,
    ) -> Result<Vec<Point2<f64>>, GeomError> {
        crate::project::project_posed(points_in_world, rvec, tvec, |p| self.project(p))
    }

    /// The normalized coordinates `(X/Z, Y/Z)` of the ray through a pixel, as
    /// `cv2.fisheye.undistortPoints` (solved to convergence by Newton's method on theta).
    ///
    /// An error where the pixel lies beyond the model's largest angle (the polynomial has no
    /// root in [0, pi/2) there).
    pub fn undistort_pixel(&self, pixel: &Point2<f64>) -> Result<Point2<f64>, GeomError> {
        if !(pixel.x.is_finite() && pixel.y.is_finite()) {
            return Err(GeomError::NonFinite { what: "pixel" });
        }
        let (xd, yd) = self.intrinsics.normalized_from_pixel(pixel);
        let td = xd.hypot(yd);
        if td < 1e-12 {
            return Ok(Point2::new(xd, yd));
        }
        let mut theta = td.min(1.5);
        let mut iterations = 0;
        for _ in 0..50 {
            iterations += 1;
            let (f, df) = self.distortion.theta_d(theta);
            if !(df.is_finite() && df.abs() > 1e-12) {
                break;
            }
            let step = (f - td) / df;
            theta = (theta - step).clamp(0.0, std::f64::consts::FRAC_PI_2 - 1e-9);
            if step.abs() < 1e-15 {
                break;
            }
        }
        let (f, _) = self.distortion.theta_d(theta);
        let residual = (f - td).abs();
        if residual.is_nan() || residual >= 1e-9 * td.max(1.0) {
            return Err(GeomError::UndistortDidNotConverge {
                x: xd,
                y: yd,
                iterations,
                residual,
            });
        }
        let scale = theta.tan() / td;
        Ok(Point2::new(xd * scale, yd * scale))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn model() -> FisheyeModel {
        FisheyeModel::new(
            1280,
            960,
            Intrinsics {
                fx: 380.0,
                fy: 381.5,
                cx: 641.0,
                cy: 478.0,
                skew: 0.4,
            },
            FisheyeDistortion {
                k1: -0.02,
                k2: 0.004,
                k3: -0.0011,
                k4: 0.0002,
            },
        )
        .unwrap()
    }

    #[test]
    fn jacobians_match_central_differences() {
        let m = model();
        for p in [
            Point3::new(0.3, -0.2, 1.0),
            Point3::new(-2.0, 1.5, 0.4),
            Point3::new(1e-12, 0.0, 2.0),
        ] {
            let j = m.project_with_jacobians(&p).unwrap();
            let h = 1e-6;
            for c in 0..3 {
                let mut a = p;
                let mut b = p;
                a[c] += h;
                b[c] -= h;
                let d = (m.project(&a).unwrap() - m.project(&b).unwrap()) / (2.0 * h);
                assert!(
                    (d - j.d_pixel_d_point.column(c)).norm() < 1e-4,
                    "point {c} at {p}"
                );
            }
            let params = |m: &FisheyeModel| {
                let (k, d) = (m.intrinsics, m.distortion);
                [k.fx, k.fy, k.cx, k.cy, k.skew, d.k1, d.k2, d.k3, d.k4]
            };
            let with = |v: [f64; 9]| FisheyeModel {
                intrinsics: Intrinsics {
                    fx: v[0],
                    fy: v[1],
                    cx: v[2],
                    cy: v[3],
                    skew: v[4],
                },
                distortion: FisheyeDistortion {
                    k1: v[5],
                    k2: v[6],
                    k3: v[7],
                    k4: v[8],
                },
                ..m
            };
            for i in 0..9 {
                let (mut a, mut b) = (params(&m), params(&m));
                a[i] += h;
                b[i] -= h;
                let d = (with(a).project(&p).unwrap() - with(b).project(&p).unwrap()) / (2.0 * h);
                assert!(
                    (d - j.d_pixel_d_intrinsics.column(i)).norm() < 1e-4,
                    "param {i} at {p}"
                );
            }
        }
    }

    #[test]
    fn undistort_inverts_project_out_to_85_degrees() {
        let m = model();
        for deg in [0.0f64, 10.0, 45.0, 70.0, 85.0] {
            let t = deg.to_radians().tan();
            let p = Point3::new(t * 0.6, t * 0.8, 1.0);
            let px = m.project(&p).unwrap();
            let n = m.undistort_pixel(&px).unwrap();
            assert!(
                (n.x - p.x).abs() < 1e-9 * t.max(1.0) && (n.y - p.y).abs() < 1e-9 * t.max(1.0),
                "{deg} deg"
            );
        }
        assert!(m.project(&Point3::new(0.0, 0.0, -1.0)).is_err());
        assert!(m.undistort_pixel(&Point2::new(f64::NAN, 0.0)).is_err());
    }
}
