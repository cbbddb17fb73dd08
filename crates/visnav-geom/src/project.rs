//! Projection of 3D points to pixels with OpenCV's `projectPoints` model, and its Jacobians.
//!
//! The model is documented in [`crate::camera`]. Jacobians are analytic; the tests compare them
//! with central differences.
//!
//! Skew: OpenCV's `projectPoints` and `undistortPoints` ignore `K[0][1]`; this crate applies it
//! (`u = fx x'' + skew y'' + cx`). OpenCV's own calibration always returns skew 0, and then the
//! two agree (the parity tests use skew 0).

use crate::so3::matrix_from_rvec;
use crate::{CameraModel, Distortion, GeomError, Intrinsics};
use nalgebra::{Matrix2, Matrix2x3, Point2, Point3, SMatrix, Vector3};

/// Number of camera parameters of the standard model: `fx, fy, cx, cy, skew` and the 14
/// distortion coefficients.
pub const CAMERA_PARAMETERS: usize = 19;

/// Jacobian of a pixel with respect to the 19 camera parameters, in the order
/// `fx, fy, cx, cy, skew, k1, k2, p1, p2, k3, k4, k5, k6, s1, s2, s3, s4, tau_x, tau_y`.
pub type IntrinsicsJacobian = SMatrix<f64, 2, CAMERA_PARAMETERS>;

/// A projected pixel with its derivatives.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Projection {
    /// The pixel `(u, v)`.
    pub pixel: Point2<f64>,
    /// `d(u, v) / d(X, Y, Z)` of the point in the camera frame.
    pub d_pixel_d_point: Matrix2x3<f64>,
    /// `d(u, v) / d(fx, fy, cx, cy, skew, k1, k2, p1, p2, k3, k4, k5, k6, s1, s2, s3, s4)`.
    pub d_pixel_d_intrinsics: IntrinsicsJacobian,
}

/// A projected point and `d(u, v) / d(X, Y, Z)` ([`CameraModel::project_with_point_jacobian`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointProjection {
    /// The pixel `(u, v)`.
    pub pixel: Point2<f64>,
    /// `d(u, v) / d(X, Y, Z)` of the point in the camera frame.
    pub d_pixel_d_point: Matrix2x3<f64>,
}

/// The distorted normalized point and the derivatives needed by projection and undistortion.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Distorted {
    pub xd: f64,
    pub yd: f64,
    /// `d(xd, yd) / d(x, y)`.
    pub jac: Matrix2<f64>,
    /// `d(xd, yd) / d(x'', y'')`: the tilt's share (identity without tilt), through which the
    /// lens coefficients act.
    pub tilt: Matrix2<f64>,
    /// `d(xd, yd) / d(tau_x, tau_y)`.
    pub d_tau: Matrix2<f64>,
}

/// OpenCV's tilt projection `T = P_z(R) R`, `R = R_y(tau_y) R_x(tau_x)`, with `dT/dtau_x` and
/// `dT/dtau_y` (`computeTiltProjectionMatrix` in OpenCV's `distortion_model.hpp`): the image of
/// a sensor tilted by `tau` about x then y, projected back along the optical axis.
fn tilt_matrix(tau_x: f64, tau_y: f64) -> [nalgebra::Matrix3<f64>; 3] {
    use nalgebra::Matrix3;
    let (sx, cx) = tau_x.sin_cos();
    let (sy, cy) = tau_y.sin_cos();
    let rx = Matrix3::new(1.0, 0.0, 0.0, 0.0, cx, sx, 0.0, -sx, cx);
    let ry = Matrix3::new(cy, 0.0, -sy, 0.0, 1.0, 0.0, sy, 0.0, cy);
    let drx = Matrix3::new(0.0, 0.0, 0.0, 0.0, -sx, cx, 0.0, -cx, -sx);
    let dry = Matrix3::new(-sy, 0.0, -cy, 0.0, 0.0, 0.0, cy, 0.0, -sy);
    let r = ry * rx;
    let projz = |m: &Matrix3<f64>, c: f64| {
        Matrix3::new(
            m[(2, 2)],
            0.0,
            -m[(0, 2)],
            0.0,
            m[(2, 2)],
            -m[(1, 2)],
            0.0,
            0.0,
            c,
        )
    };
    let dr_x = ry * drx;
    let dr_y = dry * rx;
    let t = projz(&r, 1.0) * r;
    let dt_x = projz(&dr_x, 0.0) * r + projz(&r, 1.0) * dr_x;
    let dt_y = projz(&dr_y, 0.0) * r + projz(&r, 1.0) * dr_y;
    [t, dt_x, dt_y]
}

impl Distorted {
    /// This lens-distorted point carried through `d`'s tilt.
    #[inline]
    fn tilted(self, d: &Distortion) -> Self {
        if !d.is_tilted() {
            // T = I at tau = 0, and dT/dtau_x [x y 1]' = (0, 0, -y), dT/dtau_y [x y 1]' =
            // (0, 0, x): what a calibration starting from an untilted sensor needs.
            let (x, y) = (self.xd, self.yd);
            return Self {
                d_tau: Matrix2::new(x * y, -x * x, y * y, -x * y),
                ..self
            };
        }
        let (xd, yd, tilt, d_tau) = d.apply_tilt(self.xd, self.yd);
        Self {
            xd,
            yd,
            jac: tilt * self.jac,
            tilt,
            d_tau,
        }
    }
}

impl Distortion {
    /// `[x''' y'''] = T (x'', y'')` with `d/d(x'', y'')` and `d/d(tau_x, tau_y)`.
    #[inline]
    fn apply_tilt(&self, x: f64, y: f64) -> (f64, f64, Matrix2<f64>, Matrix2<f64>) {
        if !self.is_tilted() {
            return (x, y, Matrix2::identity(), Matrix2::zeros());
        }
        let [t, dtx, dty] = tilt_matrix(self.tau_x, self.tau_y);
        let v = nalgebra::Vector3::new(x, y, 1.0);
        let h = t * v;
        let iw = 1.0 / h.z;
        let (xo, yo) = (h.x * iw, h.y * iw);
        // d(h.x / h.z) = (dh.x - xo dh.z) / h.z
        let quot = |dh: nalgebra::Vector3<f64>| ((dh.x - xo * dh.z) * iw, (dh.y - yo * dh.z) * iw);
        let (a, b) = (
            quot(t.column(0).into_owned()),
            quot(t.column(1).into_owned()),
        );
        let (tx, ty) = (quot(dtx * v), quot(dty * v));
        (
            xo,
            yo,
            Matrix2::new(a.0, b.0, a.1, b.1),
            Matrix2::new(tx.0, ty.0, tx.1, ty.1),
        )
    }

    /// The inverse of the tilt: `(x'', y'')` of a tilted point (identity without tilt).
    pub(crate) fn remove_tilt(&self, xo: f64, yo: f64) -> Option<(f64, f64)> {
        if !self.is_tilted() {
            return Some((xo, yo));
        }
        let [t, _, _] = tilt_matrix(self.tau_x, self.tau_y);
        let h = t.try_inverse()? * nalgebra::Vector3::new(xo, yo, 1.0);
        (h.z.abs() > 1e-300).then(|| (h.x / h.z, h.y / h.z))
    }
}

impl Distortion {
    /// Applies the distortion to an undistorted normalized point `(x, y) = (X/Z, Y/Z)`.
    #[inline]
    pub fn distort(&self, x: f64, y: f64) -> (f64, f64) {
        let r2 = x * x + y * y;
        let num = 1.0 + r2 * (self.k1 + r2 * (self.k2 + r2 * self.k3));
        let den = 1.0 + r2 * (self.k4 + r2 * (self.k5 + r2 * self.k6));
        let radial = num / den;
        let a1 = 2.0 * x * y;
        let r4 = r2 * r2;
        let xd =
            x * radial + self.p1 * a1 + self.p2 * (r2 + 2.0 * x * x) + self.s1 * r2 + self.s2 * r4;
        let yd =
            y * radial + self.p1 * (r2 + 2.0 * y * y) + self.p2 * a1 + self.s3 * r2 + self.s4 * r4;
        let (xo, yo, _, _) = self.apply_tilt(xd, yd);
        (xo, yo)
    }

    /// Distortion with its 2x2 Jacobian `d(xd, yd)/d(x, y)`.
    #[inline]
    pub(crate) fn distort_with_jacobian(&self, x: f64, y: f64) -> Distorted {
        let r2 = x * x + y * y;
        let num = 1.0 + r2 * (self.k1 + r2 * (self.k2 + r2 * self.k3));
        let den = 1.0 + r2 * (self.k4 + r2 * (self.k5 + r2 * self.k6));
        let dnum = self.k1 + r2 * (2.0 * self.k2 + 3.0 * self.k3 * r2);
        let dden = self.k4 + r2 * (2.0 * self.k5 + 3.0 * self.k6 * r2);
        let radial = num / den;
        // d radial / d r2
        let drad = (dnum * den - num * dden) / (den * den);
        let a1 = 2.0 * x * y;
        let r4 = r2 * r2;
        let xd =
            x * radial + self.p1 * a1 + self.p2 * (r2 + 2.0 * x * x) + self.s1 * r2 + self.s2 * r4;
        let yd =
            y * radial + self.p1 * (r2 + 2.0 * y * y) + self.p2 * a1 + self.s3 * r2 + self.s4 * r4;
        // d(s1 r2 + s2 r4)/d r2 and d(s3 r2 + s4 r4)/d r2; d r2 / d x = 2x.
        let prism_x = self.s1 + 2.0 * self.s2 * r2;
        let prism_y = self.s3 + 2.0 * self.s4 * r2;
        let dxdx =
            radial + 2.0 * x * x * drad + 2.0 * self.p1 * y + 6.0 * self.p2 * x + 2.0 * x * prism_x;
        let dxdy = 2.0 * x * y * drad + 2.0 * self.p1 * x + 2.0 * self.p2 * y + 2.0 * y * prism_x;
        let dydx = 2.0 * x * y * drad + 2.0 * self.p1 * x + 2.0 * self.p2 * y + 2.0 * x * prism_y;
        let dydy =
            radial + 2.0 * y * y * drad + 6.0 * self.p1 * y + 2.0 * self.p2 * x + 2.0 * y * prism_y;
        Distorted {
            xd,
            yd,
            jac: Matrix2::new(dxdx, dxdy, dydx, dydy),
            tilt: Matrix2::identity(),
            d_tau: Matrix2::zeros(),
        }
        .tilted(self)
    }
}

impl Distortion {
    /// Checks that every coefficient is finite.
    pub fn validate(&self) -> Result<(), GeomError> {
        let d = self;
        if ![
            d.k1, d.k2, d.p1, d.p2, d.k3, d.k4, d.k5, d.k6, d.s1, d.s2, d.s3, d.s4, d.tau_x,
            d.tau_y,
        ]
        .iter()
        .all(|v| v.is_finite())
        {
            return Err(GeomError::NonFinite {
                what: "distortion coefficient",
            });
        }
        Ok(())
    }
}

impl Intrinsics {
    /// Pixel of a distorted normalized point: `u = fx x + skew y + cx`, `v = fy y + cy`.
    #[inline]
    pub fn pixel_from_normalized(&self, x: f64, y: f64) -> Point2<f64> {
        Point2::new(self.fx * x + self.skew * y + self.cx, self.fy * y + self.cy)
    }

    /// Distorted normalized point of a pixel (the inverse of [`Self::pixel_from_normalized`]).
    #[inline]
    pub fn normalized_from_pixel(&self, pixel: &Point2<f64>) -> (f64, f64) {
        let y = (pixel.y - self.cy) / self.fy;
        let x = (pixel.x - self.cx - self.skew * y) / self.fx;
        (x, y)
    }

    /// Checks finiteness and positive focal lengths.
    pub fn validate(&self) -> Result<(), GeomError> {
        if ![self.fx, self.fy, self.cx, self.cy, self.skew]
            .iter()
            .all(|v| v.is_finite())
        {
            return Err(GeomError::InvalidCameraMatrix {
                why: "non-finite entry",
            });
        }
        if self.fx <= 0.0 || self.fy <= 0.0 {
            return Err(GeomError::InvalidCameraMatrix {
                why: "focal lengths must be positive",
            });
        }
        Ok(())
    }
}

/// `project` of each world point moved into the camera by `rvec`, `tvec` (OpenCV's
/// `projectPoints` for any camera model); an error for a non-finite pose or the first point
/// that does not project.
pub(crate) fn project_posed(
    points_in_world: &[Point3<f64>],
    rvec: &Vector3<f64>,
    tvec: &Vector3<f64>,
    project: impl Fn(&Point3<f64>) -> Result<Point2<f64>, GeomError>,
) -> Result<Vec<Point2<f64>>, GeomError> {
    if rvec.iter().chain(tvec.iter()).any(|v| !v.is_finite()) {
        return Err(GeomError::NonFinite { what: "rvec/tvec" });
    }
    // camera_from_world as a matrix straight from Rodrigues, as OpenCV does.
    let r = matrix_from_rvec(rvec);
    points_in_world
        .iter()
        .map(|p| project(&Point3::from(r * p.coords + tvec)))
        .collect()
}

fn check_point(p: &Point3<f64>) -> Result<(), GeomError> {
    if !(p.x.is_finite() && p.y.is_finite() && p.z.is_finite()) {
        return Err(GeomError::NonFinite { what: "point" });
    }
    if p.z <= 0.0 {
        return Err(GeomError::PointBehindCamera { z_m: p.z });
    }
    Ok(())
}

impl CameraModel {
    /// A camera from its parts, validating intrinsics and distortion.
    pub fn new(
        width: u32,
        height: u32,
        intrinsics: Intrinsics,
        distortion: Distortion,
    ) -> Result<Self, GeomError> {
        let cam = Self {
            width,
            height,
            intrinsics,
            distortion,
        };
        cam.validate()?;
        Ok(cam)
    }

    /// A camera from OpenCV's row-major camera matrix and distortion vector (length 0, 4, 5,
    /// 8, 12 or 14; see [`Distortion::from_opencv`]).
    pub fn from_opencv(
        width: u32,
        height: u32,
        camera_matrix_rows: &[f64; 9],
        distortion_coefficients: &[f64],
    ) -> Result<Self, GeomError> {
        Self::new(
            width,
            height,
            Intrinsics::from_matrix_rows(camera_matrix_rows)?,
            Distortion::from_opencv(distortion_coefficients)?,
        )
    }

    /// Checks the intrinsics, the distortion coefficients (finite) and the image size (non-zero).
    pub fn validate(&self) -> Result<(), GeomError> {
        self.intrinsics.validate()?;
        self.distortion.validate()?;
        if self.width == 0 || self.height == 0 {
            return Err(GeomError::InvalidImageSize {
                width: self.width,
                height: self.height,
            });
        }
        Ok(())
    }

    /// Pixel of a point in the camera frame (metres), with OpenCV's `projectPoints` model.
    ///
    /// Errors with [`GeomError::PointBehindCamera`] for `z <= 0` and [`GeomError::NonFinite`]
    /// for NaN or infinite coordinates.
    #[inline]
    pub fn project(&self, point_in_camera: &Point3<f64>) -> Result<Point2<f64>, GeomError> {
        check_point(point_in_camera)?;
        let iz = 1.0 / point_in_camera.z;
        let (xd, yd) = self
            .distortion
            .distort(point_in_camera.x * iz, point_in_camera.y * iz);
        Ok(self.intrinsics.pixel_from_normalized(xd, yd))
    }

    /// Pixel of a point in front of the camera, `None` when `z <= 0` or non-finite.
    pub fn project_checked(&self, point_in_camera: &Point3<f64>) -> Option<Point2<f64>> {
        self.project(point_in_camera).ok()
    }

    /// Pixel and its analytic Jacobian with respect to the point only: what a pose or
    /// structure fit needs, without the 17 camera-parameter columns of
    /// [`Self::project_with_jacobians`] (about a third of its cost).
    pub fn project_with_point_jacobian(
        &self,
        point_in_camera: &Point3<f64>,
    ) -> Result<PointProjection, GeomError> {
        check_point(point_in_camera)?;
        let k = &self.intrinsics;
        let iz = 1.0 / point_in_camera.z;
        let x = point_in_camera.x * iz;
        let y = point_in_camera.y * iz;
        let dist = self.distortion.distort_with_jacobian(x, y);
        let pixel = k.pixel_from_normalized(dist.xd, dist.yd);
        let d_pix_d_dist = Matrix2::new(k.fx, k.skew, 0.0, k.fy);
        let d_norm_d_point = Matrix2x3::new(iz, 0.0, -x * iz, 0.0, iz, -y * iz);
        Ok(PointProjection {
            pixel,
            d_pixel_d_point: d_pix_d_dist * dist.jac * d_norm_d_point,
        })
    }

    /// Pixel and analytic Jacobians with respect to the point and the 17 camera parameters.
    pub fn project_with_jacobians(
        &self,
        point_in_camera: &Point3<f64>,
    ) -> Result<Projection, GeomError> {
        check_point(point_in_camera)?;
        let k = &self.intrinsics;
        let d = &self.distortion;
        let iz = 1.0 / point_in_camera.z;
        let x = point_in_camera.x * iz;
        let y = point_in_camera.y * iz;
        let dist = d.distort_with_jacobian(x, y);
        let (xd, yd) = (dist.xd, dist.yd);
        let pixel = k.pixel_from_normalized(xd, yd);

        // d(u,v)/d(xd,yd)
        let d_pix_d_dist = Matrix2::new(k.fx, k.skew, 0.0, k.fy);
        // d(x,y)/d(X,Y,Z)
        let d_norm_d_point = Matrix2x3::new(iz, 0.0, -x * iz, 0.0, iz, -y * iz);
        let d_pixel_d_point = d_pix_d_dist * dist.jac * d_norm_d_point;

        let r2 = x * x + y * y;
        let r4 = r2 * r2;
        let r6 = r4 * r2;
        let num = 1.0 + r2 * (d.k1 + r2 * (d.k2 + r2 * d.k3));
        let den = 1.0 + r2 * (d.k4 + r2 * (d.k5 + r2 * d.k6));
        let iden = 1.0 / den;
        let rad_num = num * iden * iden;
        // d(xd, yd) / d(k1, k2, p1, p2, k3, k4, k5, k6, s1, s2, s3, s4)
        let dxd = [
            x * r2 * iden,
            x * r4 * iden,
            2.0 * x * y,
            r2 + 2.0 * x * x,
            x * r6 * iden,
            -x * r2 * rad_num,
            -x * r4 * rad_num,
            -x * r6 * rad_num,
            r2,
            r4,
            0.0,
            0.0,
        ];
        let dyd = [
            y * r2 * iden,
            y * r4 * iden,
            r2 + 2.0 * y * y,
            2.0 * x * y,
            y * r6 * iden,
            -y * r2 * rad_num,
            -y * r4 * rad_num,
            -y * r6 * rad_num,
            0.0,
            0.0,
            r2,
            r4,
        ];
        let mut j = IntrinsicsJacobian::zeros();
        j[(0, 0)] = xd;
        j[(1, 1)] = yd;
        j[(0, 2)] = 1.0;
        j[(1, 3)] = 1.0;
        j[(0, 4)] = yd;
        // The lens terms act on (x'', y''), then through the tilt.
        let t = &dist.tilt;
        for i in 0..12 {
            let (ex, ey) = (
                t[(0, 0)] * dxd[i] + t[(0, 1)] * dyd[i],
                t[(1, 0)] * dxd[i] + t[(1, 1)] * dyd[i],
            );
            j[(0, 5 + i)] = k.fx * ex + k.skew * ey;
            j[(1, 5 + i)] = k.fy * ey;
        }
        for c in 0..2 {
            let (ex, ey) = (dist.d_tau[(0, c)], dist.d_tau[(1, c)]);
            j[(0, 17 + c)] = k.fx * ex + k.skew * ey;
            j[(1, 17 + c)] = k.fy * ey;
        }
        Ok(Projection {
            pixel,
            d_pixel_d_point,
            d_pixel_d_intrinsics: j,
        })
    }

    /// Pixels of world points seen from `camera_from_world = (rvec, tvec)`, like
    /// `cv2.projectPoints(points, rvec, tvec, K, dist)`.
    ///
    /// Unlike OpenCV, a point at or behind the camera is an error rather than a meaningless pixel.
    pub fn project_points(
        &self,
        points_in_world: &[Point3<f64>],
        rvec: &Vector3<f64>,
        tvec: &Vector3<f64>,
    ) -> Result<Vec<Point2<f64>>, GeomError> {
        project_posed(points_in_world, rvec, tvec, |p| self.project(p))
    }

    /// The camera matrix `K`.
    pub fn k(&self) -> nalgebra::Matrix3<f64> {
        let i = &self.intrinsics;
        nalgebra::Matrix3::new(i.fx, i.skew, i.cx, 0.0, i.fy, i.cy, 0.0, 0.0, 1.0)
    }
}

/// A world point's pixel with its derivatives with respect to the pose and the point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PoseProjection {
    /// The pixel `(u, v)`.
    pub pixel: Point2<f64>,
    /// `d(u, v) / d(rvec)` of `camera_from_world`'s rotation vector.
    pub d_pixel_d_rvec: Matrix2x3<f64>,
    /// `d(u, v) / d(tvec)`.
    pub d_pixel_d_tvec: Matrix2x3<f64>,
    /// `d(u, v) / d(point_in_world)`.
    pub d_pixel_d_point: Matrix2x3<f64>,
    /// `d(u, v) / d(fx, fy, cx, cy, skew, k1, k2, p1, p2, k3, k4, k5, k6, s1, s2, s3, s4)`.
    pub d_pixel_d_intrinsics: IntrinsicsJacobian,
}

/// `d(R(r) p) / d r` for the Rodrigues rotation `R(r)`, after G. Gallego and A. Yezzi, "A
/// compact formula for the derivative of a 3-D rotation in exponential coordinates" (JMIV
/// 2015): `-R [p]_x (r r^T + (R^T - I) [r]_x) / |r|^2`, and `-[p]_x` at `r = 0`.
pub fn d_rotated_point_d_rvec(rvec: &Vector3<f64>, point: &Vector3<f64>) -> nalgebra::Matrix3<f64> {
    use crate::so3::skew;
    let theta2 = rvec.norm_squared();
    if theta2 < 1e-20 {
        return -skew(point);
    }
    let r = matrix_from_rvec(rvec);
    let i = nalgebra::Matrix3::identity();
    -r * skew(point) * (rvec * rvec.transpose() + (r.transpose() - i) * skew(rvec)) / theta2
}

impl CameraModel {
    /// Pixel of a world point seen from `camera_from_world = (rvec, tvec)` with analytic
    /// Jacobians with respect to `rvec`, `tvec`, the point and the camera parameters (the
    /// derivatives OpenCV's `projectPoints` returns in its `jacobian` output, plus the point's).
    pub fn project_with_pose_jacobians(
        &self,
        point_in_world: &Point3<f64>,
        rvec: &Vector3<f64>,
        tvec: &Vector3<f64>,
    ) -> Result<PoseProjection, GeomError> {
        if rvec.iter().chain(tvec.iter()).any(|v| !v.is_finite()) {
            return Err(GeomError::NonFinite { what: "rvec/tvec" });
        }
        let r = matrix_from_rvec(rvec);
        let p_cam = Point3::from(r * point_in_world.coords + tvec);
        let j = self.project_with_jacobians(&p_cam)?;
        Ok(PoseProjection {
            pixel: j.pixel,
            d_pixel_d_rvec: j.d_pixel_d_point
                * d_rotated_point_d_rvec(rvec, &point_in_world.coords),
            d_pixel_d_tvec: j.d_pixel_d_point,
            d_pixel_d_point: j.d_pixel_d_point * r,
            d_pixel_d_intrinsics: j.d_pixel_d_intrinsics,
        })
    }
}
