//! A 2.5-D elevation map: per grid cell, the count, mean, spread, lowest and highest height of
//! the 3-D points that fall in it (Kweon and Kanade's elevation grid, as used by rover
//! navigation software such as GESTALT: Goldberg, Maimone and Matthies, "Stereo vision and
//! rover navigation software for planetary exploration", IEEE Aerospace 2002).
//!
//! Heights are world z (up). A cell with no point is unknown.

use crate::TerrainError;
use crate::grid::{Cell, GridSpec};
use nalgebra::{Point3, Vector2};
use serde::{Deserialize, Serialize};

/// The statistics of the heights of the points in one cell.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CellStats {
    /// Number of points.
    pub count: u32,
    /// Mean height, metres.
    pub mean_m: f64,
    /// Standard deviation of the heights (population), metres.
    pub std_m: f64,
    /// Lowest height, metres.
    pub min_m: f64,
    /// Highest height, metres.
    pub max_m: f64,
}

/// Per-cell running sums (Welford's update keeps the variance stable for large offsets).
#[derive(Debug, Clone, Copy)]
struct Accumulator {
    count: u32,
    mean: f64,
    m2: f64,
    min: f64,
    max: f64,
}

impl Accumulator {
    const EMPTY: Self = Self {
        count: 0,
        mean: 0.0,
        m2: 0.0,
        min: f64::INFINITY,
        max: f64::NEG_INFINITY,
    };

    fn push(&mut self, z: f64) {
        self.count = self.count.saturating_add(1);
        let delta = z - self.mean;
        self.mean += delta / f64::from(self.count);
        self.m2 += delta * (z - self.mean);
        self.min = self.min.min(z);
        self.max = self.max.max(z);
    }
}

/// An elevation grid built from 3-D points in the world frame.
#[derive(Debug, Clone, PartialEq)]
pub struct ElevationMap {
    spec: GridSpec,
    cells: Vec<Option<CellStats>>,
    points_used: usize,
    points_outside: usize,
    points_rejected: usize,
}

impl ElevationMap {
    /// Bins world points (z up) into the grid. Points off the grid are counted and skipped;
    /// points with a NaN or infinite coordinate are counted as rejected and skipped.
    pub fn from_points(
        spec: GridSpec,
        points_in_world: &[Point3<f64>],
    ) -> Result<Self, TerrainError> {
        spec.validate()?;
        let mut acc = vec![Accumulator::EMPTY; spec.len()];
        let (mut used, mut outside, mut rejected) = (0, 0, 0);
        for p in points_in_world {
            if !(p.x.is_finite() && p.y.is_finite() && p.z.is_finite()) {
                rejected += 1;
                continue;
            }
            let slot = spec
                .cell_of(Vector2::new(p.x, p.y))
                .and_then(|c| spec.index_of(c))
                .and_then(|i| acc.get_mut(i));
            match slot {
                Some(a) => {
                    a.push(p.z);
                    used += 1;
                }
                None => outside += 1,
            }
        }
        let cells = acc
            .iter()
            .map(|a| {
                (a.count > 0).then(|| CellStats {
                    count: a.count,
                    mean_m: a.mean,
                    std_m: (a.m2 / f64::from(a.count)).max(0.0).sqrt(),
                    min_m: a.min,
                    max_m: a.max,
                })
            })
            .collect();
        Ok(Self {
            spec,
            cells,
            points_used: used,
            points_outside: outside,
            points_rejected: rejected,
        })
    }

    /// The grid.
    pub fn spec(&self) -> &GridSpec {
        &self.spec
    }

    /// A cell's statistics, or `None` if the cell is unknown or off the grid.
    pub fn cell(&self, cell: Cell) -> Option<&CellStats> {
        self.spec
            .index_of(cell)
            .and_then(|i| self.cells.get(i))
            .and_then(Option::as_ref)
    }

    /// The statistics of the cell under a world point, or `None` (unknown or off the grid).
    pub fn at(&self, point_m: Vector2<f64>) -> Option<&CellStats> {
        self.spec.cell_of(point_m).and_then(|c| self.cell(c))
    }

    /// All cells, row-major (`None`: unknown).
    pub fn cells(&self) -> &[Option<CellStats>] {
        &self.cells
    }

    /// Number of cells with at least one point.
    pub fn known_cells(&self) -> usize {
        self.cells.iter().filter(|c| c.is_some()).count()
    }

    /// Points binned into the grid.
    pub fn points_used(&self) -> usize {
        self.points_used
    }

    /// Points that fell off the grid.
    pub fn points_outside(&self) -> usize {
        self.points_outside
    }

    /// Points skipped for a NaN or infinite coordinate.
    pub fn points_rejected(&self) -> usize {
        self.points_rejected
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bins_points_with_statistics() {
        let spec = GridSpec::new(Vector2::new(0.0, 0.0), 1.0, 3, 2).unwrap();
        let pts = [
            Point3::new(0.5, 0.5, 1.0),
            Point3::new(0.2, 0.9, 3.0),
            Point3::new(2.5, 1.5, -1.0),
            Point3::new(5.0, 0.5, 0.0),
            Point3::new(f64::NAN, 0.5, 0.0),
        ];
        let map = ElevationMap::from_points(spec, &pts).unwrap();
        let c = map.cell(Cell { col: 0, row: 0 }).unwrap();
        assert_eq!(c.count, 2);
        assert!((c.mean_m - 2.0).abs() < 1e-12);
        assert!((c.std_m - 1.0).abs() < 1e-12);
        assert_eq!((c.min_m, c.max_m), (1.0, 3.0));
        assert_eq!(map.at(Vector2::new(2.9, 1.9)).unwrap().mean_m, -1.0);
        assert!(map.cell(Cell { col: 1, row: 0 }).is_none());
        assert!(map.cell(Cell { col: 3, row: 0 }).is_none());
        assert_eq!(map.known_cells(), 2);
        assert_eq!(
            (
                map.points_used(),
                map.points_outside(),
                map.points_rejected()
            ),
            (3, 1, 1)
        );
    }
}
