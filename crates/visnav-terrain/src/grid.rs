//! A regular 2-D grid over the ground plane (world x, y; z up) and world <-> cell conversion.
//!
//! Cell `(col, row)` covers `x in [origin.x + col * cell, origin.x + (col + 1) * cell)` and
//! `y in [origin.y + row * cell, origin.y + (row + 1) * cell)`: columns run along world x, rows
//! along world y. Cells are stored row-major (`index = row * cols + col`).

use crate::TerrainError;
use nalgebra::Vector2;
use serde::{Deserialize, Serialize};

/// One cell of a grid: column (along world x) and row (along world y).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub struct Cell {
    /// Column, along world x.
    pub col: usize,
    /// Row, along world y.
    pub row: usize,
}

/// The geometry of a grid: where it sits, how big its cells are and how many there are.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GridSpec {
    /// World (x, y) of the outer corner of cell (0, 0), metres.
    pub origin_m: Vector2<f64>,
    /// Side of a square cell, metres.
    pub cell_m: f64,
    /// Number of columns (along world x).
    pub cols: usize,
    /// Number of rows (along world y).
    pub rows: usize,
}

/// The most cells a grid may have (64 Mi): a guard against sizes that would exhaust memory.
pub const MAX_CELLS: usize = 1 << 26;

impl GridSpec {
    /// A validated grid: finite origin, positive finite cell size, at least one cell, at most
    /// [`MAX_CELLS`] cells.
    pub fn new(
        origin_m: Vector2<f64>,
        cell_m: f64,
        cols: usize,
        rows: usize,
    ) -> Result<Self, TerrainError> {
        let spec = Self {
            origin_m,
            cell_m,
            cols,
            rows,
        };
        spec.validate()?;
        Ok(spec)
    }

    /// The smallest grid of `cell_m` cells whose area covers the rectangle `min_m`..`max_m`,
    /// with its origin at `min_m`.
    pub fn covering(
        min_m: Vector2<f64>,
        max_m: Vector2<f64>,
        cell_m: f64,
    ) -> Result<Self, TerrainError> {
        if !(cell_m.is_finite() && cell_m > 0.0) {
            return Err(invalid("cell_m", "must be finite and positive"));
        }
        let span = max_m - min_m;
        if !(span.x.is_finite() && span.y.is_finite() && span.x > 0.0 && span.y > 0.0) {
            return Err(invalid("extent", "max_m must be finite and above min_m"));
        }
        let cols = (span.x / cell_m).ceil();
        let rows = (span.y / cell_m).ceil();
        if cols * rows > MAX_CELLS as f64 {
            return Err(invalid("extent", "more cells than MAX_CELLS"));
        }
        Self::new(min_m, cell_m, cols as usize, rows as usize)
    }

    /// Checks the invariants that [`GridSpec::new`] enforces (the fields are public).
    pub fn validate(&self) -> Result<(), TerrainError> {
        if !(self.origin_m.x.is_finite() && self.origin_m.y.is_finite()) {
            return Err(invalid("origin_m", "must be finite"));
        }
        if !(self.cell_m.is_finite() && self.cell_m > 0.0) {
            return Err(invalid("cell_m", "must be finite and positive"));
        }
        if self.cols == 0 || self.rows == 0 {
            return Err(invalid(
                "grid size",
                "needs at least one column and one row",
            ));
        }
        match self.cols.checked_mul(self.rows) {
            Some(n) if n <= MAX_CELLS => Ok(()),
            _ => Err(invalid("grid size", "more cells than MAX_CELLS")),
        }
    }

    /// Number of cells.
    pub fn len(&self) -> usize {
        self.cols * self.rows
    }

    /// Whether the grid has no cells (never, for a validated spec).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// World (x, y) of the far corner of the last cell, metres.
    pub fn max_m(&self) -> Vector2<f64> {
        self.origin_m + Vector2::new(self.cols as f64, self.rows as f64) * self.cell_m
    }

    /// Continuous cell coordinates of a world point: cell (c, r) spans `[c, c + 1) x [r, r + 1)`.
    pub fn cell_coords(&self, point_m: Vector2<f64>) -> Vector2<f64> {
        (point_m - self.origin_m) / self.cell_m
    }

    /// The cell that holds a world point, or `None` outside the grid (or for NaN).
    pub fn cell_of(&self, point_m: Vector2<f64>) -> Option<Cell> {
        let c = self.cell_coords(point_m);
        if !(c.x >= 0.0 && c.y >= 0.0) {
            return None;
        }
        let (col, row) = (c.x.floor(), c.y.floor());
        if col < self.cols as f64 && row < self.rows as f64 {
            Some(Cell {
                col: col as usize,
                row: row as usize,
            })
        } else {
            None
        }
    }

    /// Whether a world point lies on the grid.
    pub fn contains(&self, point_m: Vector2<f64>) -> bool {
        self.cell_of(point_m).is_some()
    }

    /// World (x, y) of a cell's centre, metres (also for cells off the grid).
    pub fn centre_of(&self, cell: Cell) -> Vector2<f64> {
        self.origin_m + Vector2::new(cell.col as f64 + 0.5, cell.row as f64 + 0.5) * self.cell_m
    }

    /// Row-major index of a cell, or `None` off the grid.
    pub fn index_of(&self, cell: Cell) -> Option<usize> {
        (cell.col < self.cols && cell.row < self.rows).then(|| cell.row * self.cols + cell.col)
    }

    /// The cell at a row-major index, or `None` past the end.
    pub fn cell_at(&self, index: usize) -> Option<Cell> {
        (index < self.len()).then(|| Cell {
            col: index % self.cols,
            row: index / self.cols,
        })
    }

    /// The cell offset by (`dc`, `dr`), or `None` if it falls off the grid.
    pub fn offset(&self, cell: Cell, dc: isize, dr: isize) -> Option<Cell> {
        let col = cell.col.checked_add_signed(dc)?;
        let row = cell.row.checked_add_signed(dr)?;
        (col < self.cols && row < self.rows).then_some(Cell { col, row })
    }
}

fn invalid(what: &'static str, why: &'static str) -> TerrainError {
    TerrainError::Invalid { what, why }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn world_cell_round_trip() {
        let spec = GridSpec::new(Vector2::new(-2.0, 1.0), 0.25, 16, 8).unwrap();
        for index in 0..spec.len() {
            let cell = spec.cell_at(index).unwrap();
            let centre = spec.centre_of(cell);
            assert_eq!(spec.cell_of(centre), Some(cell));
            assert_eq!(spec.index_of(cell), Some(index));
        }
        // Corners belong to the cell above and to the right; the far edge is outside.
        assert_eq!(
            spec.cell_of(Vector2::new(-2.0, 1.0)),
            Some(Cell { col: 0, row: 0 })
        );
        assert_eq!(spec.cell_of(spec.max_m()), None);
        assert_eq!(spec.cell_of(Vector2::new(-2.0001, 1.5)), None);
        assert_eq!(spec.cell_of(Vector2::new(f64::NAN, 1.5)), None);
        assert_eq!(spec.max_m(), Vector2::new(2.0, 3.0));
    }

    #[test]
    fn rejects_bad_specs() {
        assert!(GridSpec::new(Vector2::zeros(), 0.0, 4, 4).is_err());
        assert!(GridSpec::new(Vector2::zeros(), f64::NAN, 4, 4).is_err());
        assert!(GridSpec::new(Vector2::new(f64::INFINITY, 0.0), 1.0, 4, 4).is_err());
        assert!(GridSpec::new(Vector2::zeros(), 1.0, 0, 4).is_err());
        assert!(GridSpec::new(Vector2::zeros(), 1.0, usize::MAX, 4).is_err());
        let spec =
            GridSpec::covering(Vector2::new(0.0, 0.0), Vector2::new(1.01, 0.5), 0.1).unwrap();
        assert_eq!((spec.cols, spec.rows), (11, 5));
        assert!(GridSpec::covering(Vector2::zeros(), Vector2::zeros(), 0.1).is_err());
    }
}
