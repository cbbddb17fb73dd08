//! Which camera parameters a calibration estimates, and how they map to the solver's vector.
//!
//! The camera has the 17 parameters of `visnav_geom`'s model, in the order of
//! [`visnav_geom::project::IntrinsicsJacobian`]: `fx fy cx cy skew k1 k2 p1 p2 k3 k4 k5 k6`.
//! [`CameraOptions`] chooses the free ones as `cv2.calibrateCamera`'s flags do; the rest stay
//! at their initial values (0 for distortion terms unless a guess is given).

use crate::CalibError;
use nalgebra::{DMatrix, Matrix2x3, Point2, Point3, SMatrix};
use serde::{Deserialize, Serialize};
use visnav_geom::{
    CameraModel, Distortion, FisheyeDistortion, FisheyeModel, GeomError, Intrinsics,
};

/// Length of the parameter vector: `fx fy cx cy skew`, then the 12 coefficients of the
/// standard model (`k1 k2 p1 p2 k3 k4 k5 k6 s1 s2 s3 s4`) or the fisheye's 4 in slots 5..8.
pub const NP: usize = visnav_geom::project::CAMERA_PARAMETERS;

/// Index of each parameter in the parameter vector.
pub(crate) const FX: usize = 0;
pub(crate) const FY: usize = 1;
pub(crate) const CX: usize = 2;
pub(crate) const CY: usize = 3;
pub(crate) const SKEW: usize = 4;
pub(crate) const K1: usize = 5;
pub(crate) const P1: usize = 7;
pub(crate) const P2: usize = 8;
pub(crate) const K3: usize = 9;
pub(crate) const K4: usize = 10;
pub(crate) const S1: usize = 13;

/// Names of the 19 parameters, for reports.
pub const PARAMETER_NAMES: [&str; NP] = [
    "fx", "fy", "cx", "cy", "skew", "k1", "k2", "p1", "p2", "k3", "k4", "k5", "k6", "s1", "s2",
    "s3", "s4", "tau_x", "tau_y",
];

/// The distortion terms estimated, as OpenCV's coefficient counts.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
pub enum DistortionModel {
    /// No distortion (a pinhole).
    None,
    /// `k1 k2 p1 p2 k3`: `calibrateCamera`'s default, 5 coefficients.
    #[default]
    Standard,
    /// `k1 k2 p1 p2 k3 k4 k5 k6`: `CALIB_RATIONAL_MODEL`, 8 coefficients.
    Rational,
    /// `k1 .. k6 s1 s2 s3 s4`: `CALIB_RATIONAL_MODEL | CALIB_THIN_PRISM_MODEL`, 12
    /// coefficients.
    ThinPrism,
    /// The 12 and the sensor's tilt `tau_x tau_y`: `CALIB_RATIONAL_MODEL |
    /// CALIB_THIN_PRISM_MODEL | CALIB_TILTED_MODEL`, 14 coefficients.
    Tilted,
    /// The fisheye model of `cv2.fisheye` ([`visnav_geom::FisheyeModel`]), `k1..k4` in the
    /// angle. Its coefficients sit in the parameter vector's slots 5..8.
    Fisheye,
}

/// What a calibration estimates, after `cv2.calibrateCamera`'s flags.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CameraOptions {
    /// The distortion terms.
    pub distortion: DistortionModel,
    /// `CALIB_FIX_PRINCIPAL_POINT`: keep `(cx, cy)` at the initial value (the image centre).
    pub fix_principal_point: bool,
    /// `CALIB_FIX_ASPECT_RATIO`: estimate one focal length, `fy = fx * (fy/fx of the guess)`
    /// (1 without a guess).
    pub fix_aspect_ratio: bool,
    /// `CALIB_ZERO_TANGENT_DIST`: `p1 = p2 = 0`.
    pub zero_tangent: bool,
    /// `CALIB_FIX_K1..K6`: hold radial term `k(i+1)` at its initial value.
    pub fix_radial: [bool; 6],
    /// Estimate the skew `K[0][1]` (OpenCV never does; mrcal and Kalibr neither).
    pub estimate_skew: bool,
}

impl Default for CameraOptions {
    fn default() -> Self {
        Self {
            distortion: DistortionModel::Standard,
            fix_principal_point: false,
            fix_aspect_ratio: false,
            zero_tangent: false,
            fix_radial: [false; 6],
            estimate_skew: false,
        }
    }
}

/// The 19 parameters of a camera as one array.
pub(crate) fn to_array(camera: &CameraModel) -> [f64; NP] {
    let (k, d) = (&camera.intrinsics, &camera.distortion);
    [
        k.fx, k.fy, k.cx, k.cy, k.skew, d.k1, d.k2, d.p1, d.p2, d.k3, d.k4, d.k5, d.k6, d.s1, d.s2,
        d.s3, d.s4, d.tau_x, d.tau_y,
    ]
}

/// A camera of the given size from the 19 parameters (not validated: the solver's trial
/// points may be anything finite, and projection checks what it needs).
pub(crate) fn from_array(width: u32, height: u32, p: &[f64; NP]) -> CameraModel {
    CameraModel {
        width,
        height,
        intrinsics: Intrinsics {
            fx: p[FX],
            fy: p[FY],
            cx: p[CX],
            cy: p[CY],
            skew: p[SKEW],
        },
        distortion: Distortion {
            k1: p[5],
            k2: p[6],
            p1: p[7],
            p2: p[8],
            k3: p[9],
            k4: p[10],
            k5: p[11],
            k6: p[12],
            s1: p[13],
            s2: p[14],
            s3: p[15],
            s4: p[16],
            tau_x: p[17],
            tau_y: p[18],
        },
    }
}

/// A calibrated camera of either lens model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Lens {
    /// OpenCV's standard model (`calibrateCamera`).
    Standard(CameraModel),
    /// OpenCV's fisheye model (`cv2.fisheye.calibrate`).
    Fisheye(FisheyeModel),
}

/// A pixel with `d pixel / d point` and `d pixel / d (17 parameters)`.
pub(crate) struct LensProjection {
    pub pixel: Point2<f64>,
    pub d_pixel_d_point: Matrix2x3<f64>,
    pub d_pixel_d_params: SMatrix<f64, 2, NP>,
}

impl Lens {
    /// The camera of `model` from the parameter vector (not validated, see [`from_array`]).
    pub(crate) fn from_array(
        model: DistortionModel,
        width: u32,
        height: u32,
        p: &[f64; NP],
    ) -> Self {
        let cam = from_array(width, height, p);
        match model {
            DistortionModel::Fisheye => Self::Fisheye(FisheyeModel {
                width,
                height,
                intrinsics: cam.intrinsics,
                distortion: FisheyeDistortion {
                    k1: p[5],
                    k2: p[6],
                    k3: p[7],
                    k4: p[8],
                },
            }),
            _ => Self::Standard(cam),
        }
    }

    /// The parameter vector of this camera.
    pub(crate) fn to_array(self) -> [f64; NP] {
        match self {
            Self::Standard(c) => to_array(&c),
            Self::Fisheye(f) => {
                let k = &f.intrinsics;
                let d = &f.distortion;
                [
                    k.fx, k.fy, k.cx, k.cy, k.skew, d.k1, d.k2, d.k3, d.k4, 0.0, 0.0, 0.0, 0.0,
                    0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
                ]
            }
        }
    }

    /// Image `(width, height)`.
    pub fn size(&self) -> (u32, u32) {
        match self {
            Self::Standard(c) => (c.width, c.height),
            Self::Fisheye(f) => (f.width, f.height),
        }
    }

    /// The pinhole intrinsics.
    pub fn intrinsics(&self) -> &Intrinsics {
        match self {
            Self::Standard(c) => &c.intrinsics,
            Self::Fisheye(f) => &f.intrinsics,
        }
    }

    /// The distortion coefficients in OpenCV's order (5 or 8 for the standard model, 4 for
    /// the fisheye).
    pub fn distortion_opencv(&self) -> Vec<f64> {
        match self {
            Self::Standard(c) => c.distortion.to_opencv(),
            Self::Fisheye(f) => f.distortion.to_opencv().to_vec(),
        }
    }

    /// The standard-model camera, `None` for a fisheye.
    pub fn standard(&self) -> Option<&CameraModel> {
        match self {
            Self::Standard(c) => Some(c),
            Self::Fisheye(_) => None,
        }
    }

    /// The pixel of a point in the camera frame.
    pub fn project(&self, p: &Point3<f64>) -> Result<Point2<f64>, GeomError> {
        match self {
            Self::Standard(c) => c.project(p),
            Self::Fisheye(f) => f.project(p),
        }
    }

    /// The normalized coordinates `(X/Z, Y/Z)` of the ray through a pixel.
    pub fn undistort_pixel(&self, px: &Point2<f64>) -> Result<Point2<f64>, GeomError> {
        match self {
            Self::Standard(c) => c.undistort_pixel(px),
            Self::Fisheye(f) => f.undistort_pixel(px),
        }
    }

    pub(crate) fn project_with_jacobians(
        &self,
        p: &Point3<f64>,
    ) -> Result<LensProjection, GeomError> {
        match self {
            Self::Standard(c) => {
                let j = c.project_with_jacobians(p)?;
                Ok(LensProjection {
                    pixel: j.pixel,
                    d_pixel_d_point: j.d_pixel_d_point,
                    d_pixel_d_params: j.d_pixel_d_intrinsics,
                })
            }
            Self::Fisheye(f) => {
                let j = f.project_with_jacobians(p)?;
                let mut d = SMatrix::<f64, 2, NP>::zeros();
                d.fixed_view_mut::<2, 9>(0, 0)
                    .copy_from(&j.d_pixel_d_intrinsics);
                Ok(LensProjection {
                    pixel: j.pixel,
                    d_pixel_d_point: j.d_pixel_d_point,
                    d_pixel_d_params: d,
                })
            }
        }
    }
}

/// Names of the parameters in the parameter vector for `model`, for reports.
pub fn parameter_names(model: DistortionModel) -> &'static [&'static str] {
    match model {
        DistortionModel::Fisheye => &["fx", "fy", "cx", "cy", "skew", "k1", "k2", "k3", "k4"],
        DistortionModel::Tilted => &PARAMETER_NAMES,
        DistortionModel::ThinPrism => &PARAMETER_NAMES[..17],
        DistortionModel::Rational => &PARAMETER_NAMES[..13],
        DistortionModel::Standard | DistortionModel::None => &PARAMETER_NAMES[..10],
    }
}

/// The free parameters of one camera and how they enter its parameter vector.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Layout {
    /// Indices into the parameter vector of the free parameters, in solver order.
    free: Vec<usize>,
    /// `fy / fx` when the aspect ratio is fixed (then `fy` is not free and follows `fx`).
    aspect: Option<f64>,
}

impl Layout {
    /// The layout for `options`, with the aspect ratio taken from `initial`.
    pub fn new(options: &CameraOptions, initial: &[f64; NP]) -> Result<Self, CalibError> {
        let aspect = if options.fix_aspect_ratio {
            let a = initial[FY] / initial[FX];
            if !(a.is_finite() && a > 0.0) {
                return Err(CalibError::InvalidOption {
                    field: "fix_aspect_ratio",
                    why: "the initial focal lengths give no positive aspect ratio",
                });
            }
            Some(a)
        } else {
            None
        };
        let mut free = vec![FX];
        if aspect.is_none() {
            free.push(FY);
        }
        if !options.fix_principal_point {
            free.extend([CX, CY]);
        }
        if options.estimate_skew {
            free.push(SKEW);
        }
        let radial_terms: &[usize] = match options.distortion {
            DistortionModel::None => &[],
            DistortionModel::Standard => &[0, 1, 2],
            DistortionModel::Rational | DistortionModel::ThinPrism | DistortionModel::Tilted => {
                &[0, 1, 2, 3, 4, 5]
            }
            // k1..k4 in slots 5..8 (fix_radial[0..4] fixes them).
            DistortionModel::Fisheye => &[0, 1, 2, 3],
        };
        // k1, k2 then p1, p2 then k3..k6, in the parameter vector's order; fisheye k1..k4 in 5..8.
        let radial_index = if options.distortion == DistortionModel::Fisheye {
            [K1, K1 + 1, K1 + 2, K1 + 3, 0, 0]
        } else {
            [K1, K1 + 1, K3, K4, K4 + 1, K4 + 2]
        };
        let mut distortion: Vec<usize> = radial_terms
            .iter()
            .filter(|&&i| !options.fix_radial[i])
            .map(|&i| radial_index[i])
            .collect();
        if matches!(
            options.distortion,
            DistortionModel::Standard
                | DistortionModel::Rational
                | DistortionModel::ThinPrism
                | DistortionModel::Tilted
        ) && !options.zero_tangent
        {
            distortion.extend([P1, P2]);
        }
        if matches!(
            options.distortion,
            DistortionModel::ThinPrism | DistortionModel::Tilted
        ) {
            distortion.extend([S1, S1 + 1, S1 + 2, S1 + 3]);
        }
        if options.distortion == DistortionModel::Tilted {
            distortion.extend([S1 + 4, S1 + 5]);
        }
        distortion.sort_unstable();
        free.extend(distortion);
        Ok(Self { free, aspect })
    }

    /// Number of free parameters.
    pub fn len(&self) -> usize {
        self.free.len()
    }

    /// The free parameters' values in `full`.
    pub fn pack(&self, full: &[f64; NP]) -> Vec<f64> {
        self.free.iter().map(|&i| full[i]).collect()
    }

    /// `base` with the free parameters set from `values`.
    pub fn unpack(&self, base: &[f64; NP], values: &[f64]) -> [f64; NP] {
        let mut out = *base;
        for (&i, &v) in self.free.iter().zip(values) {
            out[i] = v;
        }
        if let Some(a) = self.aspect {
            out[FY] = a * out[FX];
        }
        out
    }

    /// Writes `d residual / d free` into columns `col0..` of `dst` from the 17-column
    /// `d residual / d parameters` block `src` (rows `row0..row0 + src rows`).
    pub fn scatter_jacobian(
        &self,
        src: &nalgebra::SMatrix<f64, 2, NP>,
        dst: &mut DMatrix<f64>,
        row0: usize,
        col0: usize,
    ) {
        for (c, &i) in self.free.iter().enumerate() {
            for r in 0..2 {
                let mut v = src[(r, i)];
                if i == FX
                    && let Some(a) = self.aspect
                {
                    v += a * src[(r, FY)];
                }
                dst[(row0 + r, col0 + c)] = v;
            }
        }
    }

    /// Standard deviations of the 17 parameters from the free parameters' covariance block
    /// (0 for fixed ones; `fy` follows `fx` when the aspect is fixed).
    pub fn std_devs(&self, covariance: &DMatrix<f64>, offset: usize) -> [f64; NP] {
        let mut out = [0.0; NP];
        for (c, &i) in self.free.iter().enumerate() {
            out[i] = covariance[(offset + c, offset + c)].max(0.0).sqrt();
        }
        if let Some(a) = self.aspect {
            out[FY] = a * out[FX];
        }
        out
    }

    /// The parameter vector index of each free parameter.
    pub fn free(&self) -> &[usize] {
        &self.free
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn opencv_default_frees_nine_parameters() {
        let mut init = [0.0; NP];
        init[..4].copy_from_slice(&[500.0, 500.0, 320.0, 240.0]);
        let l = Layout::new(&CameraOptions::default(), &init).unwrap();
        assert_eq!(l.free(), &[FX, FY, CX, CY, K1, K1 + 1, P1, P2, K3]);
        let o = CameraOptions {
            fix_aspect_ratio: true,
            zero_tangent: true,
            distortion: DistortionModel::Rational,
            fix_radial: [false, false, true, false, false, true],
            ..CameraOptions::default()
        };
        let l = Layout::new(&o, &init).unwrap();
        assert_eq!(l.free(), &[FX, CX, CY, K1, K1 + 1, K4, K4 + 1]);
        let full = l.unpack(&init, &[600.0, 300.0, 200.0, 0.1, 0.2, 0.3, 0.4]);
        assert_eq!(full[FY], 600.0);
        assert_eq!(l.pack(&full), vec![600.0, 300.0, 200.0, 0.1, 0.2, 0.3, 0.4]);
    }
}
