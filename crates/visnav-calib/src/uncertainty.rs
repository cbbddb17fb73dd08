//! Projection uncertainty over the image, as mrcal computes it.
//!
//! D. Kogan, mrcal's documentation, "Projection uncertainty" (mrcal 2.x): the corner noise
//! (the residuals' standard deviation `sigma`) carried through the solve gives the covariance
//! of every parameter, `sigma^2 (J'J)^-1`. How far the projection of a fixed point in space
//! may then be off is not the intrinsics' covariance alone: the camera frame itself is only
//! known through the board poses, which moved with the intrinsics in the solve. mrcal's
//! "mean-frames" method takes the point `p` in the camera frame, maps it into each view's board
//! frame (`p_i = T_i^-1 p` with the solved poses `T_i = camera_from_board_i`), and under a
//! perturbation of the parameters maps it back through the perturbed poses and averages:
//! `p' = mean_i T_i' p_i`, projected with the perturbed intrinsics. Linearised,
//!
//! ```text
//! dq = J_g dg + sum_i J_i dl_i,   J_i = dq/dp' (1/n) d(T_i p_i)/d l_i
//! Var q = sigma^2 [J_g J_1 .. J_n] (J'J)^-1 [J_g J_1 .. J_n]'
//!       = sigma^2 (W' S^-1 W + sum_i J_i D_i^-1 J_i'),   W = J_g' - sum_i E_i J_i'
//! ```
//!
//! with the Schur pieces of [`crate::solver`] (`E_i = B_i D_i^-1`), so a pixel costs O(views).
//! At infinity (`range_m = None`) only the rotations act. The figure reported is mrcal's:
//! the standard deviation along the worst direction, `sqrt` of the largest eigenvalue of
//! `Var q`, in pixels.

use crate::CalibError;
use crate::model::NP;
use crate::model::{self, Layout};
use nalgebra::{DMatrix, Matrix2, Matrix6, Point2, Point3, SMatrix, Vector3};
use visnav_geom::project::d_rotated_point_d_rvec;
use visnav_geom::so3::matrix_from_rvec;

/// What the uncertainty of a mono calibration is computed from (kept by
/// [`crate::MonoCalibration`]).
#[derive(Debug, Clone, PartialEq)]
pub struct UncertaintyBasis {
    pub(crate) model: crate::DistortionModel,
    pub(crate) width: u32,
    pub(crate) height: u32,
    pub(crate) base: [f64; NP],
    pub(crate) layout: Layout,
    pub(crate) global: Vec<f64>,
    pub(crate) variance: f64,
    pub(crate) s_inv: DMatrix<f64>,
    /// Per used view, what its pose contributes.
    pub(crate) views: Vec<ViewBasis>,
}

/// One view's pose and its Schur pieces at the solution.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct ViewBasis {
    /// `camera_from_board` rotation vector.
    pub rvec: Vector3<f64>,
    /// `camera_from_board` translation.
    pub tvec: Vector3<f64>,
    /// `E_i = B_i D_i^-1`.
    pub e: DMatrix<f64>,
    /// `D_i^-1`.
    pub d_inv: Matrix6<f64>,
}

impl UncertaintyBasis {
    /// Standard deviation (pixels, worst direction) of the projection of the point seen at
    /// `pixel`, at `range_m` metres along its ray, or at infinity for `None`.
    pub fn projection_stdev_px(
        &self,
        pixel: &Point2<f64>,
        range_m: Option<f64>,
    ) -> Result<f64, CalibError> {
        let cov = self.projection_covariance(pixel, range_m)?;
        let eig = cov.symmetric_eigen();
        Ok(eig.eigenvalues.max().max(0.0).sqrt())
    }

    /// The 2x2 covariance (pixels^2) of the projection of the point seen at `pixel`.
    pub fn projection_covariance(
        &self,
        pixel: &Point2<f64>,
        range_m: Option<f64>,
    ) -> Result<Matrix2<f64>, CalibError> {
        let cam = model::Lens::from_array(
            self.model,
            self.width,
            self.height,
            &self.layout.unpack(&self.base, &self.global),
        );
        let ray = cam.undistort_pixel(pixel)?;
        let dir = Vector3::new(ray.x, ray.y, 1.0);
        let (p, at_infinity) = match range_m {
            Some(r) if r.is_finite() && r > 0.0 => (dir.normalize() * r, false),
            Some(_) => {
                return Err(CalibError::InvalidOption {
                    field: "range_m",
                    why: "must be positive and finite (None for infinity)",
                });
            }
            None => (dir, true),
        };
        let proj = cam.project_with_jacobians(&Point3::from(p))?;
        let ng = self.layout.len();
        let mut jg = DMatrix::zeros(2, ng);
        self.layout
            .scatter_jacobian(&proj.d_pixel_d_params, &mut jg, 0, 0);
        let n = self.views.len().max(1) as f64;
        let mut w = jg.transpose();
        let mut local_part = Matrix2::zeros();
        for ViewBasis {
            rvec,
            tvec,
            e,
            d_inv,
        } in &self.views
        {
            let r = matrix_from_rvec(rvec);
            let p_board = if at_infinity {
                r.transpose() * p
            } else {
                r.transpose() * (p - tvec)
            };
            let d_rot = proj.d_pixel_d_point * d_rotated_point_d_rvec(rvec, &p_board) / n;
            let mut ji = SMatrix::<f64, 2, 6>::zeros();
            ji.fixed_view_mut::<2, 3>(0, 0).copy_from(&d_rot);
            if !at_infinity {
                ji.fixed_view_mut::<2, 3>(0, 3)
                    .copy_from(&(proj.d_pixel_d_point / n));
            }
            // W -= E_i J_i'
            let ji_dyn = DMatrix::from_fn(2, 6, |a, b| ji[(a, b)]);
            w -= e * ji_dyn.transpose();
            local_part += ji * d_inv * ji.transpose();
        }
        let g = w.transpose() * &self.s_inv * &w;
        let cov =
            (Matrix2::new(g[(0, 0)], g[(0, 1)], g[(1, 0)], g[(1, 1)]) + local_part) * self.variance;
        Ok(cov)
    }

    /// The worst-direction standard deviation over a grid of `columns x rows` cell centres
    /// covering the image, row-major, pixels.
    pub fn stdev_grid(
        &self,
        columns: usize,
        rows: usize,
        range_m: Option<f64>,
    ) -> Result<Vec<f64>, CalibError> {
        let (w, h) = (f64::from(self.width), f64::from(self.height));
        let mut out = Vec::with_capacity(columns * rows);
        for r in 0..rows {
            for c in 0..columns {
                let px = Point2::new(
                    (c as f64 + 0.5) * w / columns as f64 - 0.5,
                    (r as f64 + 0.5) * h / rows as f64 - 0.5,
                );
                out.push(self.projection_stdev_px(&px, range_m)?);
            }
        }
        Ok(out)
    }
}
