//! Where the corners fell on the sensor, and whether the views can calibrate the whole image.
//!
//! A calibration is only trustworthy where corners were observed: distortion is extrapolated
//! elsewhere, and a model fitted to the centre of the image can be wrong by pixels at its
//! edges. The views must also tilt the board: fronto-parallel views leave the focal length and
//! the board's distance confounded (Zhang 2000, section 5). [`Coverage`] counts corners over a
//! grid of cells and gives the warnings a user needs to take better views.

use crate::views::{BoardPose, BoardView};
use serde::Serialize;
use visnav_geom::so3::matrix_from_rvec;

/// Columns of the coverage grid (rows follow the image's aspect ratio).
pub const GRID_COLUMNS: usize = 16;
/// Fraction of the image's width and height that counts as one of its corners.
pub const CORNER_REGION: f64 = 0.15;
/// Fewest degrees of board tilt (the largest over the views) before a warning.
pub const MIN_TILT_DEG: f64 = 20.0;

/// Corner counts over the image and what they say.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Coverage {
    /// Grid columns.
    pub columns: usize,
    /// Grid rows.
    pub rows: usize,
    /// Corners per cell, row-major.
    pub counts: Vec<u32>,
    /// Fraction of the cells with at least one corner.
    pub covered_fraction: f64,
    /// For the image's four corner regions (top-left, top-right, bottom-left, bottom-right):
    /// whether a corner was seen there.
    pub image_corners_reached: [bool; 4],
    /// The largest tilt of the board over the views, degrees (angle between the board's
    /// normal and the optical axis).
    pub max_tilt_deg: f64,
    /// Advice, one sentence each; empty when the views cover the image.
    pub warnings: Vec<String>,
}

impl Coverage {
    /// Counts the corners of `views` on an image of `size = (width, height)`; `poses` (the
    /// calibration's, `None` for views it did not use) give the tilts.
    pub fn new(views: &[BoardView], poses: &[Option<BoardPose>], size: (u32, u32)) -> Self {
        let (w, h) = (f64::from(size.0.max(1)), f64::from(size.1.max(1)));
        let columns = GRID_COLUMNS;
        let rows = ((GRID_COLUMNS as f64 * h / w).round() as usize).max(1);
        let mut counts = vec![0u32; columns * rows];
        let mut reached = [false; 4];
        for (v, pose) in views.iter().zip(poses) {
            if pose.is_none() {
                continue;
            }
            for o in &v.observations {
                let (x, y) = (o.pixel.x / w, o.pixel.y / h);
                if !(0.0..1.0).contains(&x) || !(0.0..1.0).contains(&y) {
                    continue;
                }
                let (c, r) = ((x * columns as f64) as usize, (y * rows as f64) as usize);
                if let Some(n) = counts.get_mut(r.min(rows - 1) * columns + c.min(columns - 1)) {
                    *n += 1;
                }
                let left = x < CORNER_REGION;
                let right = x > 1.0 - CORNER_REGION;
                let top = y < CORNER_REGION;
                let bottom = y > 1.0 - CORNER_REGION;
                reached[0] |= top && left;
                reached[1] |= top && right;
                reached[2] |= bottom && left;
                reached[3] |= bottom && right;
            }
        }
        let max_tilt_deg = poses
            .iter()
            .flatten()
            .map(|p| {
                let n = matrix_from_rvec(&p.rvec).column(2).into_owned();
                n.z.abs().clamp(0.0, 1.0).acos().to_degrees()
            })
            .fold(0.0, f64::max);
        let covered_fraction =
            counts.iter().filter(|&&n| n > 0).count() as f64 / counts.len() as f64;
        let mut warnings = Vec::new();
        const NAMES: [&str; 4] = ["top-left", "top-right", "bottom-left", "bottom-right"];
        let missing: Vec<&str> = NAMES
            .iter()
            .zip(reached)
            .filter(|(_, r)| !r)
            .map(|(n, _)| *n)
            .collect();
        if !missing.is_empty() {
            warnings.push(format!(
                "no corner within {:.0} % of the image's {} corner{}: the distortion there is extrapolated; take views with the board in {}",
                CORNER_REGION * 100.0,
                missing.join(", "),
                if missing.len() > 1 { "s" } else { "" },
                if missing.len() > 1 { "those corners" } else { "that corner" },
            ));
        }
        if covered_fraction < 0.5 {
            warnings.push(format!(
                "corners cover {:.0} % of the image (cells of 1/{GRID_COLUMNS} of its width): move the board over the whole image",
                covered_fraction * 100.0
            ));
        }
        if max_tilt_deg < MIN_TILT_DEG {
            warnings.push(format!(
                "the board is never tilted more than {max_tilt_deg:.0} degrees: focal length and distance are poorly separated; take views tilted by 30-45 degrees"
            ));
        }
        Self {
            columns,
            rows,
            counts,
            covered_fraction,
            image_corners_reached: reached,
            max_tilt_deg,
            warnings,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::views::Observation;
    use nalgebra::{Point2, Point3, Vector3};

    #[test]
    fn a_centred_frontal_board_gets_the_three_warnings() {
        let obs: Vec<Observation> = (0..20)
            .map(|i| Observation {
                id: i,
                board: Point3::origin(),
                pixel: Point2::new(300.0 + f64::from(i), 240.0),
            })
            .collect();
        let views = vec![BoardView { observations: obs }];
        let poses = vec![Some(BoardPose {
            rvec: Vector3::new(0.1, 0.0, 0.0),
            tvec: Vector3::new(0.0, 0.0, 0.5),
        })];
        let c = Coverage::new(&views, &poses, (640, 480));
        assert_eq!(c.rows, 12);
        assert_eq!(c.counts.iter().sum::<u32>(), 20);
        assert_eq!(c.image_corners_reached, [false; 4]);
        assert!((c.max_tilt_deg - 0.1f64.to_degrees()).abs() < 1e-9);
        assert_eq!(c.warnings.len(), 3, "{:?}", c.warnings);
        // A view the calibration did not use counts for nothing.
        let c = Coverage::new(&views, &[None], (640, 480));
        assert_eq!(c.counts.iter().sum::<u32>(), 0);
    }
}
