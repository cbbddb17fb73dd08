//! How far apart two calibrations of one camera project the same rays, over the image.
//!
//! After mrcal's `mrcal-show-projection-diff` (D. Kogan, mrcal's documentation, "Differencing
//! projection models"): every pixel `q` of a grid is unprojected with model A to a ray `v_A`,
//! that ray is taken into B's camera frame and projected with B, and the distance to `q` is the
//! difference. Two calibrations of one camera need not agree on where the camera frame points
//! (each solve puts it where its board poses fit best), so by default the rotation `R` that best
//! aligns A's rays to B's over the centre of the image (a third of the shorter side around the
//! centre, where both are well determined) is fitted first (Kabsch's solution of Wahba's
//! problem) and applied: `q' = project_B(R v_A(q))`. The differences are then what the two
//! models disagree on, not a rotation of the camera frame.
//!
//! Compared with the projection uncertainty ([`crate::UncertaintyBasis`]), this is the
//! cross-validation mrcal recommends: differences well above the uncertainty mean the model or
//! the data is wrong.

use crate::CalibError;
use crate::model::Lens;
use nalgebra::{Matrix3, Point2, Point3, Vector3};
use serde::Serialize;

/// Whether the camera frames are aligned before differencing.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum DiffAlignment {
    /// Fit the rotation between the two camera frames over the image's centre (mrcal's
    /// default).
    #[default]
    FitRotation,
    /// Take both camera frames as the same.
    None,
}

/// The difference of two models over a grid of pixels.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ProjectionDifference {
    /// Grid columns.
    pub columns: usize,
    /// Grid rows.
    pub rows: usize,
    /// Difference at each cell centre, row-major, pixels.
    pub values_px: Vec<f64>,
    /// The rotation taking A's camera frame to B's that was applied (identity when not fitted),
    /// row-major.
    pub rotation_b_from_a: [f64; 9],
    /// The fitted rotation's angle, degrees.
    pub rotation_deg: f64,
    /// Difference at the image centre, pixels.
    pub centre_px: f64,
    /// Median over the grid, pixels.
    pub median_px: f64,
    /// Largest over the grid, pixels.
    pub max_px: f64,
}

fn cell_centre(c: usize, r: usize, columns: usize, rows: usize, size: (u32, u32)) -> Point2<f64> {
    Point2::new(
        (c as f64 + 0.5) * f64::from(size.0) / columns as f64 - 0.5,
        (r as f64 + 0.5) * f64::from(size.1) / rows as f64 - 0.5,
    )
}

fn ray(lens: &Lens, q: &Point2<f64>) -> Result<Vector3<f64>, CalibError> {
    let n = lens.undistort_pixel(q)?;
    Ok(Vector3::new(n.x, n.y, 1.0))
}

/// The rotation `R` minimising `sum |R a_i - b_i|^2` over unit vectors (Kabsch).
fn kabsch(pairs: &[(Vector3<f64>, Vector3<f64>)]) -> Option<Matrix3<f64>> {
    let h: Matrix3<f64> = pairs.iter().map(|(a, b)| a * b.transpose()).sum();
    let svd = h.svd(true, true);
    let (u, vt) = (svd.u?, svd.v_t?);
    let d = (vt.transpose() * u.transpose()).determinant().signum();
    let fix = Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, d));
    Some(vt.transpose() * fix * u.transpose())
}

/// The difference of `b` from `a` (one camera, one image size) over a `columns x rows` grid.
pub fn projection_difference(
    a: &Lens,
    b: &Lens,
    columns: usize,
    rows: usize,
    alignment: DiffAlignment,
) -> Result<ProjectionDifference, CalibError> {
    let size = a.size();
    if size != b.size() {
        return Err(CalibError::InvalidOption {
            field: "models",
            why: "calibrations of different image sizes",
        });
    }
    if columns == 0 || rows == 0 {
        return Err(CalibError::InvalidOption {
            field: "grid",
            why: "needs at least one column and row",
        });
    }
    let rotation = match alignment {
        DiffAlignment::None => Matrix3::identity(),
        DiffAlignment::FitRotation => {
            let (w, h) = (f64::from(size.0), f64::from(size.1));
            let radius = w.min(h) / 3.0;
            let centre = Point2::new((w - 1.0) / 2.0, (h - 1.0) / 2.0);
            let mut pairs = Vec::new();
            for r in 0..rows.max(24) {
                for c in 0..columns.max(32) {
                    let q = cell_centre(c, r, columns.max(32), rows.max(24), size);
                    if (q - centre).norm() <= radius {
                        pairs.push((ray(a, &q)?.normalize(), ray(b, &q)?.normalize()));
                    }
                }
            }
            kabsch(&pairs).ok_or(CalibError::Solver {
                why: "no rotation aligns the two models' rays",
            })?
        }
    };
    let mut values_px = Vec::with_capacity(columns * rows);
    for r in 0..rows {
        for c in 0..columns {
            let q = cell_centre(c, r, columns, rows, size);
            let p = rotation * ray(a, &q)?;
            let q2 = b.project(&Point3::from(p))?;
            values_px.push((q2 - q).norm());
        }
    }
    let centre_px = values_px[(rows / 2) * columns + columns / 2];
    let max_px = values_px.iter().copied().fold(0.0, f64::max);
    let mut sorted = values_px.clone();
    sorted.sort_by(f64::total_cmp);
    let median_px = sorted[sorted.len() / 2];
    let angle = ((rotation.trace() - 1.0) / 2.0)
        .clamp(-1.0, 1.0)
        .acos()
        .to_degrees();
    Ok(ProjectionDifference {
        columns,
        rows,
        values_px,
        rotation_b_from_a: std::array::from_fn(|i| rotation[(i / 3, i % 3)]),
        rotation_deg: angle,
        centre_px,
        median_px,
        max_px,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use visnav_geom::{CameraModel, Distortion, Intrinsics};

    fn cam(cx: f64) -> Lens {
        Lens::Standard(CameraModel {
            width: 640,
            height: 480,
            intrinsics: Intrinsics {
                fx: 500.0,
                fy: 500.0,
                cx,
                cy: 240.0,
                skew: 0.0,
            },
            distortion: Distortion {
                k1: -0.2,
                ..Default::default()
            },
        })
    }

    #[test]
    fn a_shifted_principal_point_is_mostly_a_rotation() {
        let (a, b) = (cam(320.0), cam(322.0));
        let none = projection_difference(&a, &b, 32, 24, DiffAlignment::None).unwrap();
        let fit = projection_difference(&a, &b, 32, 24, DiffAlignment::FitRotation).unwrap();
        // Without alignment the 2 px shift shows everywhere; fitted, the centre agrees and
        // only the distortion's response to the shift is left.
        assert!((none.centre_px - 2.0).abs() < 0.05, "{}", none.centre_px);
        assert!(fit.centre_px < 0.05, "{}", fit.centre_px);
        assert!(fit.median_px < none.median_px / 4.0);
        assert!((fit.rotation_deg - (2.0f64 / 500.0).atan().to_degrees()).abs() < 0.02);
        let same = projection_difference(&a, &a, 8, 6, DiffAlignment::FitRotation).unwrap();
        assert!(same.max_px < 1e-9);
    }
}
