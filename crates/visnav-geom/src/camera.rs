//! OpenCV-compatible pinhole camera with Brown-Conrady (and rational) distortion.
//!
//! The model is OpenCV's `projectPoints` model: for a point in the camera frame
//! (x right, y down, z forward) with normalized coordinates `x = X/Z, y = Y/Z` and `r2 = x^2 + y^2`,
//!
//! ```text
//! radial = (1 + k1 r2 + k2 r4 + k3 r6) / (1 + k4 r2 + k5 r4 + k6 r6)
//! x'' = x radial + 2 p1 x y + p2 (r2 + 2 x^2) + s1 r2 + s2 r4
//! y'' = y radial + p1 (r2 + 2 y^2) + 2 p2 x y + s3 r2 + s4 r4
//! [x''' y''' 1] ~ T(tau_x, tau_y) [x'' y'' 1]     (tilted sensor, identity when tau = 0)
//! u = fx x''' + skew y''' + cx,   v = fy y''' + cy
//! ```
//!
//! Pixel coordinates follow OpenCV: the centre of the top-left pixel is (0, 0).

use crate::GeomError;
use serde::{Deserialize, Serialize};

/// Pinhole intrinsics in pixels: `K = [[fx, skew, cx], [0, fy, cy], [0, 0, 1]]`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Intrinsics {
    /// Focal length along x, pixels.
    pub fx: f64,
    /// Focal length along y, pixels.
    pub fy: f64,
    /// Principal point x, pixels.
    pub cx: f64,
    /// Principal point y, pixels.
    pub cy: f64,
    /// Skew, pixels (`K[0][1]`; OpenCV's own calibration keeps it 0).
    pub skew: f64,
}

/// Lens distortion in OpenCV's coefficient order `k1 k2 p1 p2 k3 k4 k5 k6 s1 s2 s3 s4 tau_x
/// tau_y`.
///
/// All zero means no distortion. `k4..k6` are the rational model's denominator terms,
/// `s1..s4` the thin-prism terms (`CALIB_THIN_PRISM_MODEL`), `tau_x, tau_y` the tilt of the
/// sensor (`CALIB_TILTED_MODEL`, radians; Scheimpflug cameras), applied as OpenCV's
/// `computeTiltProjectionMatrix` does (see [`crate::project`]).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Distortion {
    /// Radial, r^2.
    pub k1: f64,
    /// Radial, r^4.
    pub k2: f64,
    /// Tangential.
    pub p1: f64,
    /// Tangential.
    pub p2: f64,
    /// Radial, r^6.
    pub k3: f64,
    /// Rational denominator, r^2.
    pub k4: f64,
    /// Rational denominator, r^4.
    pub k5: f64,
    /// Rational denominator, r^6.
    pub k6: f64,
    /// Thin prism, x, r^2.
    #[serde(default)]
    pub s1: f64,
    /// Thin prism, x, r^4.
    #[serde(default)]
    pub s2: f64,
    /// Thin prism, y, r^2.
    #[serde(default)]
    pub s3: f64,
    /// Thin prism, y, r^4.
    #[serde(default)]
    pub s4: f64,
    /// Sensor tilt about x, radians.
    #[serde(default)]
    pub tau_x: f64,
    /// Sensor tilt about y, radians.
    #[serde(default)]
    pub tau_y: f64,
}

/// A calibrated camera: image size, intrinsics and distortion.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CameraModel {
    /// Image width, pixels.
    pub width: u32,
    /// Image height, pixels.
    pub height: u32,
    /// Pinhole intrinsics.
    pub intrinsics: Intrinsics,
    /// Lens distortion.
    pub distortion: Distortion,
}

impl Intrinsics {
    /// Intrinsics from a row-major 3x3 camera matrix as OpenCV stores it.
    ///
    /// Rejects a matrix whose last row is not `[0, 0, 1]`, whose `K[1][0]` is not 0, or whose
    /// focal lengths are not finite and positive.
    pub fn from_matrix_rows(k: &[f64; 9]) -> Result<Self, GeomError> {
        let bad = |why: &'static str| GeomError::InvalidCameraMatrix { why };
        if k.iter().any(|v| !v.is_finite()) {
            return Err(bad("non-finite entry"));
        }
        if k[3] != 0.0 || k[6] != 0.0 || k[7] != 0.0 || (k[8] - 1.0).abs() > 1e-12 {
            return Err(bad("expected [[fx, s, cx], [0, fy, cy], [0, 0, 1]]"));
        }
        if k[0] <= 0.0 || k[4] <= 0.0 {
            return Err(bad("focal lengths must be positive"));
        }
        Ok(Self {
            fx: k[0],
            fy: k[4],
            cx: k[2],
            cy: k[5],
            skew: k[1],
        })
    }

    /// The row-major 3x3 camera matrix.
    pub fn to_matrix_rows(&self) -> [f64; 9] {
        [
            self.fx, self.skew, self.cx, 0.0, self.fy, self.cy, 0.0, 0.0, 1.0,
        ]
    }
}

impl Distortion {
    /// Distortion from an OpenCV coefficient vector of length 0, 4, 5, 8, 12 or 14.
    ///
    pub fn from_opencv(coeffs: &[f64]) -> Result<Self, GeomError> {
        if !matches!(coeffs.len(), 0 | 4 | 5 | 8 | 12 | 14) {
            return Err(GeomError::DistortionLength { len: coeffs.len() });
        }
        if coeffs.iter().any(|v| !v.is_finite()) {
            return Err(GeomError::NonFinite {
                what: "distortion coefficient",
            });
        }
        let at = |i: usize| coeffs.get(i).copied().unwrap_or(0.0);
        Ok(Self {
            k1: at(0),
            k2: at(1),
            p1: at(2),
            p2: at(3),
            k3: at(4),
            k4: at(5),
            k5: at(6),
            k6: at(7),
            s1: at(8),
            s2: at(9),
            s3: at(10),
            s4: at(11),
            tau_x: at(12),
            tau_y: at(13),
        })
    }

    /// OpenCV coefficient vector: 5 entries, 8 when any rational term is non-zero, 12 when
    /// any thin-prism term is, 14 when the sensor is tilted.
    pub fn to_opencv(&self) -> Vec<f64> {
        let mut v = vec![self.k1, self.k2, self.p1, self.p2, self.k3];
        if self.is_rational() || self.is_thin_prism() || self.is_tilted() {
            v.extend([self.k4, self.k5, self.k6]);
        }
        if self.is_thin_prism() || self.is_tilted() {
            v.extend([self.s1, self.s2, self.s3, self.s4]);
        }
        if self.is_tilted() {
            v.extend([self.tau_x, self.tau_y]);
        }
        v
    }

    /// True when the sensor is tilted (`tau_x` or `tau_y` non-zero).
    pub fn is_tilted(&self) -> bool {
        self.tau_x != 0.0 || self.tau_y != 0.0
    }

    /// True when any thin-prism term `s1..s4` is non-zero.
    pub fn is_thin_prism(&self) -> bool {
        self.s1 != 0.0 || self.s2 != 0.0 || self.s3 != 0.0 || self.s4 != 0.0
    }

    /// True when any of the rational denominator terms `k4..k6` is non-zero.
    pub fn is_rational(&self) -> bool {
        self.k4 != 0.0 || self.k5 != 0.0 || self.k6 != 0.0
    }

    /// True when every coefficient is zero.
    pub fn is_zero(&self) -> bool {
        *self == Self::default()
    }
}
