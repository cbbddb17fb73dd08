//! Traversability: which cells of an elevation map the rover may drive over, known hazards
//! added by ground control, inflation by the rover's radius, and the clearance to the nearest
//! hazard from a Euclidean distance transform.
//!
//! Cells are classified as in GESTALT (Goldberg, Maimone and Matthies, "Stereo vision and rover
//! navigation software for planetary exploration", IEEE Aerospace 2002): a least-squares plane
//! is fitted to the mean heights of the known cells in a window around each cell; the cell is
//! a step hazard if the height range within the cell, the height change to an 8-neighbour, or
//! the largest departure of a window cell from the plane (roughness) exceeds the step limit,
//! and a slope hazard if the plane is steeper than the slope limit. Cells with too few points
//! are unknown and are not used for their neighbours' tests. The distance transform is the exact one of
//! Felzenszwalb and Huttenlocher, "Distance transforms of sampled functions", Theory of
//! Computing 8 (2012).
//!
//! # Safety margins
//! Hazards are cells. A known hazard disc marks every cell its disc touches, so the hazard
//! cells cover the disc. The distance transform gives, for each cell centre, the distance to
//! the nearest hazard cell centre; [`TraversabilityMap::clearance_m`] turns it into a lower
//! bound on the distance from a point to the hazard cells' area (subtracting half a cell
//! diagonal and the point's offset from its cell centre). A cell is free for the rover when it
//! is not a hazard and every point in it has that lower bound at or above the inflation
//! radius, so a path that only crosses free cells keeps the rover's body clear of every hazard.
//! The price is up to about two cell sizes of extra margin.

use crate::TerrainError;
use crate::elevation::ElevationMap;
use crate::grid::{Cell, GridSpec};
use nalgebra::{Matrix3, Vector2, Vector3};
use serde::{Deserialize, Serialize};

/// What a cell of the map is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum CellClass {
    /// Drivable.
    Free,
    /// Too few points to judge.
    Unknown,
    /// A step above the limit: within the cell, or to a neighbour.
    Step,
    /// The neighbourhood's plane is steeper than the limit.
    Slope,
    /// A known hazard added by [`TraversabilityMap::add_hazard_disc`].
    KnownHazard,
}

/// Limits that make a cell a hazard.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct TraversabilityConfig {
    /// Largest height change the rover drives over, metres: within a cell (max - min),
    /// between the mean heights of 8-neighbouring cells, or from the window's plane.
    pub max_step_m: f64,
    /// Steepest slope the rover drives on, radians.
    pub max_slope_rad: f64,
    /// Half-width of the square window, in cells, over which the plane is fitted (window side
    /// `2 * slope_window_cells + 1`); about the rover's footprint.
    pub slope_window_cells: usize,
    /// Fewest points that make a cell known.
    pub min_points_per_cell: u32,
    /// Whether unknown cells count as traversable (optimistic planning) or as hazards.
    pub unknown_traversable: bool,
    /// Passes of hole filling: an unknown cell with at least 6 of its 8 neighbours free becomes
    /// free (stereo leaves pixel-sized holes where matching was ambiguous inside ground it
    /// otherwise sees well; 0 keeps every unknown cell).
    pub fill_hole_passes: usize,
}

impl Default for TraversabilityConfig {
    /// Limits for a Sojourner-class micro-rover (Micro-RoSA-2): 8 cm steps, 20 deg slopes
    /// fitted over 5 x 5 cells, 3 points per cell, unknown ground treated as a hazard.
    fn default() -> Self {
        Self {
            max_step_m: 0.08,
            max_slope_rad: 20f64.to_radians(),
            slope_window_cells: 2,
            min_points_per_cell: 3,
            unknown_traversable: false,
            fill_hole_passes: 4,
        }
    }
}

impl TraversabilityConfig {
    /// A validated configuration: positive finite step, slope in (0, pi/2), window of at least
    /// one cell, at least one point per cell.
    pub fn new(
        max_step_m: f64,
        max_slope_rad: f64,
        slope_window_cells: usize,
        min_points_per_cell: u32,
        unknown_traversable: bool,
    ) -> Result<Self, TerrainError> {
        let config = Self {
            max_step_m,
            max_slope_rad,
            slope_window_cells,
            min_points_per_cell,
            unknown_traversable,
            fill_hole_passes: Self::default().fill_hole_passes,
        };
        config.validate()?;
        Ok(config)
    }

    /// Checks the invariants that [`TraversabilityConfig::new`] enforces.
    pub fn validate(&self) -> Result<(), TerrainError> {
        if !(self.max_step_m.is_finite() && self.max_step_m > 0.0) {
            return Err(invalid("max_step_m", "must be finite and positive"));
        }
        if !(self.max_slope_rad > 0.0 && self.max_slope_rad < std::f64::consts::FRAC_PI_2) {
            return Err(invalid("max_slope_rad", "must be in (0, pi/2)"));
        }
        if self.slope_window_cells == 0 || self.slope_window_cells > 64 {
            return Err(invalid("slope_window_cells", "must be in 1..=64"));
        }
        if self.min_points_per_cell == 0 {
            return Err(invalid("min_points_per_cell", "must be at least 1"));
        }
        Ok(())
    }
}

/// Squared distance (cells^2) that stands for "no hazard anywhere"; finite so that the
/// parabola intersections of the distance transform stay finite.
const FAR: f64 = 1e30;

/// The traversability grid with its distance field.
#[derive(Debug, Clone, PartialEq)]
pub struct TraversabilityMap {
    spec: GridSpec,
    class: Vec<CellClass>,
    unknown_traversable: bool,
    /// Per cell, metres from its centre to the nearest hazard cell's centre (infinite if none).
    centre_distance_m: Vec<f64>,
    inflation_m: f64,
    /// Scratch for the distance transform, kept to avoid reallocating per hazard.
    scratch: DistanceScratch,
}

#[derive(Debug, Clone, PartialEq, Default)]
struct DistanceScratch {
    squared: Vec<f64>,
    line_in: Vec<f64>,
    line_out: Vec<f64>,
    vertices: Vec<usize>,
    bounds: Vec<f64>,
}

impl TraversabilityMap {
    /// A map with every cell free (no terrain data): for planning around known hazards only.
    pub fn all_free(spec: GridSpec) -> Result<Self, TerrainError> {
        spec.validate()?;
        Ok(Self::from_classes(
            spec,
            vec![CellClass::Free; spec.len()],
            false,
        ))
    }

    /// Classifies every cell of an elevation map (see the module docs).
    pub fn from_elevation(
        elevation: &ElevationMap,
        config: &TraversabilityConfig,
    ) -> Result<Self, TerrainError> {
        config.validate()?;
        let spec = *elevation.spec();
        let known = |col: usize, row: usize| {
            elevation
                .cell(Cell { col, row })
                .filter(|s| s.count >= config.min_points_per_cell)
        };
        let k = config.slope_window_cells as isize;
        let max_gradient = config.max_slope_rad.tan();
        let mut class = Vec::with_capacity(spec.len());
        for row in 0..spec.rows {
            for col in 0..spec.cols {
                let here = Cell { col, row };
                let Some(stats) = known(col, row) else {
                    class.push(CellClass::Unknown);
                    continue;
                };
                // A step within the cell: its height range exceeds the limit and is not just a
                // stray point (a rock edge of height h over half the cell spreads the points by
                // h / 2; one mismatched point at height e among n spreads them by e / sqrt(n)).
                let mut step = stats.max_m - stats.min_m > config.max_step_m
                    && stats.std_m > config.max_step_m / 3.0;
                for dr in -1..=1 {
                    for dc in -1..=1 {
                        if let Some(n) = spec.offset(here, dc, dr)
                            && let Some(ns) = known(n.col, n.row)
                            && (ns.mean_m - stats.mean_m).abs() > config.max_step_m
                        {
                            step = true;
                        }
                    }
                }
                if step {
                    class.push(CellClass::Step);
                    continue;
                }
                // Least-squares plane z = a + b x + c y over the window (cell units).
                let mut normal = Matrix3::zeros();
                let mut rhs = Vector3::zeros();
                let mut n = 0usize;
                for dr in -k..=k {
                    for dc in -k..=k {
                        if let Some(c) = spec.offset(here, dc, dr)
                            && let Some(s) = known(c.col, c.row)
                        {
                            let v = Vector3::new(1.0, dc as f64, dr as f64);
                            normal += v * v.transpose();
                            rhs += v * s.mean_m;
                            n += 1;
                        }
                    }
                }
                let plane = if n >= 3 {
                    normal.cholesky().map(|ch| ch.solve(&rhs))
                } else {
                    None
                };
                // Too few known neighbours (or all in a line) to fit a plane: the step test
                // above is the only evidence, and it passed.
                let Some(plane) = plane else {
                    class.push(CellClass::Free);
                    continue;
                };
                // Roughness: the largest departure of a cell of the window from the plane.
                let mut roughness = 0.0f64;
                for dr in -k..=k {
                    for dc in -k..=k {
                        if let Some(c) = spec.offset(here, dc, dr)
                            && let Some(s) = known(c.col, c.row)
                        {
                            let fit = plane.x + plane.y * dc as f64 + plane.z * dr as f64;
                            roughness = roughness.max((s.mean_m - fit).abs());
                        }
                    }
                }
                let gradient = Vector2::new(plane.y, plane.z).norm() / spec.cell_m;
                class.push(if roughness > config.max_step_m {
                    CellClass::Step
                } else if gradient > max_gradient {
                    CellClass::Slope
                } else {
                    CellClass::Free
                });
            }
        }
        for _ in 0..config.fill_hole_passes {
            let before = class.clone();
            for (i, c) in class.iter_mut().enumerate() {
                if *c != CellClass::Unknown {
                    continue;
                }
                let Some(here) = spec.cell_at(i) else {
                    continue;
                };
                let mut free = 0;
                for dr in -1..=1 {
                    for dc in -1..=1 {
                        if (dc, dr) != (0, 0)
                            && let Some(n) = spec.offset(here, dc, dr)
                            && let Some(j) = spec.index_of(n)
                            && before.get(j) == Some(&CellClass::Free)
                        {
                            free += 1;
                        }
                    }
                }
                if free >= 6 {
                    *c = CellClass::Free;
                }
            }
        }
        Ok(Self::from_classes(spec, class, config.unknown_traversable))
    }

    fn from_classes(spec: GridSpec, class: Vec<CellClass>, unknown_traversable: bool) -> Self {
        let mut map = Self {
            spec,
            class,
            unknown_traversable,
            centre_distance_m: vec![f64::INFINITY; spec.len()],
            inflation_m: 0.0,
            scratch: DistanceScratch::default(),
        };
        map.update_distance();
        map
    }

    /// Marks every cell that the disc touches as a known hazard (a rock, a crater, the
    /// lander's footprint), and updates the distance field.
    pub fn add_hazard_disc(
        &mut self,
        centre_m: Vector2<f64>,
        radius_m: f64,
    ) -> Result<(), TerrainError> {
        self.mark_disc(centre_m, radius_m)?;
        self.update_distance();
        Ok(())
    }

    /// [`TraversabilityMap::add_hazard_disc`] for many discs, `(centre_m, radius_m)`, with one
    /// distance-field update. Nothing is marked if any disc is invalid.
    pub fn add_hazard_discs(&mut self, discs: &[(Vector2<f64>, f64)]) -> Result<(), TerrainError> {
        for &(c, r) in discs {
            validate_disc(c, r)?;
        }
        for &(c, r) in discs {
            self.mark_disc(c, r)?;
        }
        self.update_distance();
        Ok(())
    }

    fn mark_disc(&mut self, centre_m: Vector2<f64>, radius_m: f64) -> Result<(), TerrainError> {
        validate_disc(centre_m, radius_m)?;
        let s = self.spec;
        let lo = s.cell_coords(centre_m - Vector2::repeat(radius_m));
        let hi = s.cell_coords(centre_m + Vector2::repeat(radius_m));
        let clamp = |v: f64, n: usize| v.floor().clamp(0.0, n as f64 - 1.0) as usize;
        if hi.x < 0.0 || hi.y < 0.0 || lo.x >= s.cols as f64 || lo.y >= s.rows as f64 {
            return Ok(());
        }
        for row in clamp(lo.y, s.rows)..=clamp(hi.y, s.rows) {
            for col in clamp(lo.x, s.cols)..=clamp(hi.x, s.cols) {
                let cell = Cell { col, row };
                // Distance from the disc's centre to the cell's square.
                let half = 0.5 * s.cell_m;
                let d = (centre_m - s.centre_of(cell)).abs() - Vector2::repeat(half);
                let outside = Vector2::new(d.x.max(0.0), d.y.max(0.0)).norm();
                if outside <= radius_m
                    && let Some(slot) = s.index_of(cell).and_then(|i| self.class.get_mut(i))
                {
                    *slot = CellClass::KnownHazard;
                }
            }
        }
        Ok(())
    }

    /// Sets the rover's radius: from now on a cell is free only if the whole cell is at least
    /// this far from every hazard cell (see the module docs).
    pub fn inflate(&mut self, rover_radius_m: f64) -> Result<(), TerrainError> {
        if !(rover_radius_m.is_finite() && rover_radius_m >= 0.0) {
            return Err(invalid("rover_radius_m", "must be finite and non-negative"));
        }
        self.inflation_m = rover_radius_m;
        Ok(())
    }

    /// The inflation radius, metres (0 until [`TraversabilityMap::inflate`]).
    pub fn inflation_m(&self) -> f64 {
        self.inflation_m
    }

    /// The grid.
    pub fn spec(&self) -> &GridSpec {
        &self.spec
    }

    /// A cell's class, or `None` off the grid.
    pub fn class(&self, cell: Cell) -> Option<CellClass> {
        self.spec
            .index_of(cell)
            .and_then(|i| self.class.get(i))
            .copied()
    }

    /// All classes, row-major.
    pub fn classes(&self) -> &[CellClass] {
        &self.class
    }

    /// Whether a cell is a hazard: anything but free, except unknown cells when the
    /// configuration made them traversable. Cells off the grid are not hazards.
    pub fn is_hazard_cell(&self, cell: Cell) -> bool {
        self.class(cell).is_some_and(|c| self.hazardous(c))
    }

    fn hazardous(&self, class: CellClass) -> bool {
        match class {
            CellClass::Free => false,
            CellClass::Unknown => !self.unknown_traversable,
            CellClass::Step | CellClass::Slope | CellClass::KnownHazard => true,
        }
    }

    /// A lower bound on the distance from any point of the cell to the hazard cells, metres
    /// (infinite when there is no hazard; `None` off the grid).
    pub fn cell_clearance_m(&self, cell: Cell) -> Option<f64> {
        let i = self.spec.index_of(cell)?;
        let d = *self.centre_distance_m.get(i)?;
        Some((d - std::f64::consts::SQRT_2 * self.spec.cell_m).max(0.0))
    }

    /// Whether the rover (of the inflation radius) may occupy any point of this cell.
    pub fn is_free_cell(&self, cell: Cell) -> bool {
        !self.is_hazard_cell(cell)
            && self
                .cell_clearance_m(cell)
                .is_some_and(|c| c >= self.inflation_m)
    }

    /// Whether the rover may stand at a world point: its cell is on the grid and free.
    pub fn is_free(&self, point_m: Vector2<f64>) -> bool {
        self.spec
            .cell_of(point_m)
            .is_some_and(|c| self.is_free_cell(c))
    }

    /// A lower bound on the distance from a world point to the nearest hazard cell, metres:
    /// the distance transform at the point's cell centre, less the point's offset from that
    /// centre and half a cell diagonal. Infinite with no hazard, `None` off the grid.
    pub fn clearance_m(&self, point_m: Vector2<f64>) -> Option<f64> {
        let cell = self.spec.cell_of(point_m)?;
        let d = *self.centre_distance_m.get(self.spec.index_of(cell)?)?;
        let offset = (point_m - self.spec.centre_of(cell)).norm();
        Some((d - offset - std::f64::consts::FRAC_1_SQRT_2 * self.spec.cell_m).max(0.0))
    }

    /// Recomputes the distance field (Felzenszwalb and Huttenlocher's separable exact squared
    /// Euclidean distance transform, columns then rows).
    fn update_distance(&mut self) {
        let (cols, rows) = (self.spec.cols, self.spec.rows);
        let n = cols.max(rows);
        let mut sc = std::mem::take(&mut self.scratch);
        sc.squared.clear();
        sc.squared.extend(
            self.class
                .iter()
                .map(|&c| if self.hazardous(c) { 0.0 } else { FAR }),
        );
        sc.line_in.resize(n, 0.0);
        sc.line_out.resize(n, 0.0);
        sc.vertices.resize(n, 0);
        sc.bounds.resize(n + 1, 0.0);
        for col in 0..cols {
            for row in 0..rows {
                sc.line_in[row] = sc.squared[row * cols + col];
            }
            distance_1d(
                &sc.line_in[..rows],
                &mut sc.line_out[..rows],
                &mut sc.vertices,
                &mut sc.bounds,
            );
            for row in 0..rows {
                sc.squared[row * cols + col] = sc.line_out[row];
            }
        }
        for row in 0..rows {
            let line = &mut sc.squared[row * cols..(row + 1) * cols];
            sc.line_in[..cols].copy_from_slice(line);
            distance_1d(&sc.line_in[..cols], line, &mut sc.vertices, &mut sc.bounds);
        }
        let cell_m = self.spec.cell_m;
        self.centre_distance_m.clear();
        self.centre_distance_m.extend(sc.squared.iter().map(|&d2| {
            if d2 >= 0.5 * FAR {
                f64::INFINITY
            } else {
                d2.sqrt() * cell_m
            }
        }));
        self.scratch = sc;
    }
}

/// The lower envelope of parabolas `(q - p)^2 + f(p)` (Felzenszwalb and Huttenlocher,
/// Algorithm 1). `vertices` holds at least `f.len()` and `bounds` at least `f.len() + 1`.
fn distance_1d(f: &[f64], d: &mut [f64], vertices: &mut [usize], bounds: &mut [f64]) {
    let n = f.len();
    if n == 0 {
        return;
    }
    let mut k = 0usize;
    vertices[0] = 0;
    bounds[0] = f64::NEG_INFINITY;
    bounds[1] = f64::INFINITY;
    for q in 1..n {
        let fq = f[q] + (q * q) as f64;
        loop {
            let v = vertices[k];
            let s = (fq - (f[v] + (v * v) as f64)) / (2.0 * (q - v) as f64);
            // bounds[0] is -inf, so k never goes below 0; the guard only keeps that explicit.
            if k > 0 && s <= bounds[k] {
                k -= 1;
                continue;
            }
            k += 1;
            vertices[k] = q;
            bounds[k] = s;
            bounds[k + 1] = f64::INFINITY;
            break;
        }
    }
    k = 0;
    for (q, out) in d.iter_mut().enumerate() {
        while bounds[k + 1] < q as f64 {
            k += 1;
        }
        let v = vertices[k];
        let dq = q.abs_diff(v) as f64;
        *out = dq * dq + f[v];
    }
}

fn validate_disc(centre_m: Vector2<f64>, radius_m: f64) -> Result<(), TerrainError> {
    if !(centre_m.x.is_finite() && centre_m.y.is_finite()) {
        return Err(invalid("hazard centre_m", "must be finite"));
    }
    if !(radius_m.is_finite() && radius_m >= 0.0) {
        return Err(invalid(
            "hazard radius_m",
            "must be finite and non-negative",
        ));
    }
    Ok(())
}

fn invalid(what: &'static str, why: &'static str) -> TerrainError {
    TerrainError::Invalid { what, why }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Point3;

    fn spec(n: usize, cell_m: f64) -> GridSpec {
        GridSpec::new(Vector2::zeros(), cell_m, n, n).unwrap()
    }

    #[test]
    fn distance_transform_matches_brute_force() {
        let s = GridSpec::new(Vector2::zeros(), 0.1, 23, 17).unwrap();
        let mut map = TraversabilityMap::all_free(s).unwrap();
        map.add_hazard_discs(&[
            (Vector2::new(0.4, 0.3), 0.05),
            (Vector2::new(1.7, 1.2), 0.2),
            (Vector2::new(2.25, 0.05), 0.0),
        ])
        .unwrap();
        let hazards: Vec<Vector2<f64>> = (0..s.len())
            .map(|i| s.cell_at(i).unwrap())
            .filter(|&c| map.is_hazard_cell(c))
            .map(|c| s.centre_of(c))
            .collect();
        assert!(hazards.len() > 10);
        for i in 0..s.len() {
            let c = s.cell_at(i).unwrap();
            let brute = hazards
                .iter()
                .map(|h| (h - s.centre_of(c)).norm())
                .fold(f64::INFINITY, f64::min);
            assert!((map.centre_distance_m[i] - brute).abs() < 1e-9, "{c:?}");
        }
    }

    #[test]
    fn no_hazard_means_infinite_clearance() {
        let map = TraversabilityMap::all_free(spec(10, 0.1)).unwrap();
        assert_eq!(map.clearance_m(Vector2::new(0.5, 0.5)), Some(f64::INFINITY));
        assert_eq!(map.clearance_m(Vector2::new(1.5, 0.5)), None);
        assert!(map.is_free(Vector2::new(0.5, 0.5)));
        assert!(!map.is_free(Vector2::new(-0.5, 0.5)));
    }

    #[test]
    fn inflated_free_points_clear_the_disc() {
        let mut map = TraversabilityMap::all_free(spec(100, 0.05)).unwrap();
        let (centre, radius, rover) = (Vector2::new(2.5, 2.5), 0.6, 0.3);
        map.add_hazard_disc(centre, radius).unwrap();
        map.inflate(rover).unwrap();
        let mut free = 0;
        let mut freest_blocked = 0.0f64;
        for i in 0..500 {
            for j in 0..500 {
                let p = Vector2::new(i as f64 + 0.5, j as f64 + 0.5) * 0.01;
                let true_clearance = (p - centre).norm() - radius;
                let lower = map.clearance_m(p).unwrap();
                assert!(lower <= true_clearance.max(0.0) + 1e-9, "{p:?}");
                if map.is_free(p) {
                    free += 1;
                    assert!(true_clearance >= rover, "{p:?} {true_clearance}");
                } else {
                    freest_blocked = freest_blocked.max(true_clearance);
                }
            }
        }
        assert!(free > 150_000);
        // The conservative margin is at most a little over two cells.
        assert!(freest_blocked < rover + 2.2 * 0.05, "{freest_blocked}");
    }

    fn flat_points(
        spec: &GridSpec,
        per_cell: usize,
        z: impl Fn(f64, f64) -> f64,
    ) -> Vec<Point3<f64>> {
        let mut pts = Vec::new();
        let m = (per_cell as f64).sqrt().ceil() as usize;
        for i in 0..spec.cols * m {
            for j in 0..spec.rows * m {
                let x = spec.origin_m.x + (i as f64 + 0.5) * spec.cell_m / m as f64;
                let y = spec.origin_m.y + (j as f64 + 0.5) * spec.cell_m / m as f64;
                pts.push(Point3::new(x, y, z(x, y)));
            }
        }
        pts
    }

    #[test]
    fn classifies_steps_slopes_and_unknown() {
        let s = spec(40, 0.1);
        // A 10 deg ramp along x with a 0.2 m box on it at x in [1, 1.3], y in [1, 1.3], and
        // a 30 deg ramp for y > 3.
        let mut pts = flat_points(&s, 4, |x, y| {
            let base = if y > 3.0 {
                x * 30f64.to_radians().tan()
            } else {
                x * 10f64.to_radians().tan()
            };
            let rock = (1.0..1.3).contains(&x) && (1.0..1.3).contains(&y);
            base + if rock { 0.2 } else { 0.0 }
        });
        // Empty the cells of column 35, rows 10..12 (no data there).
        pts.retain(|p| !((3.5..3.6).contains(&p.x) && (1.0..1.2).contains(&p.y)));
        let elev = ElevationMap::from_points(s, &pts).unwrap();
        // By default the two-cell hole inside seen ground is filled.
        let filled =
            TraversabilityMap::from_elevation(&elev, &TraversabilityConfig::default()).unwrap();
        assert!(filled.is_free(Vector2::new(3.55, 1.05)));
        let no_fill = TraversabilityConfig {
            fill_hole_passes: 0,
            ..Default::default()
        };
        let map = TraversabilityMap::from_elevation(&elev, &no_fill).unwrap();
        let at = |x: f64, y: f64| map.class(s.cell_of(Vector2::new(x, y)).unwrap()).unwrap();
        assert_eq!(at(2.0, 2.0), CellClass::Free);
        assert_eq!(at(1.15, 1.15), CellClass::Step);
        assert_eq!(at(0.95, 1.15), CellClass::Step);
        assert_eq!(at(2.0, 3.5), CellClass::Slope);
        assert_eq!(at(3.55, 1.05), CellClass::Unknown);
        assert!(!map.is_free(Vector2::new(3.55, 1.05)));
        let optimistic = TraversabilityConfig {
            unknown_traversable: true,
            ..no_fill
        };
        let map = TraversabilityMap::from_elevation(&elev, &optimistic).unwrap();
        assert!(map.is_free(Vector2::new(3.55, 1.05)));
    }

    #[test]
    fn a_stray_point_is_not_a_step_but_a_rock_edge_is() {
        let s = spec(20, 0.1);
        let mut pts = flat_points(&s, 64, |_, _| 0.0);
        // One mismatched stereo point 0.2 m up among the 64 of the cell at (1.05, 1.05)...
        pts.push(Point3::new(1.05, 1.05, 0.2));
        // ...and a 10 cm rock covering half of the cell at (0.55, 0.55).
        for p in pts.iter_mut() {
            if (0.5..0.55).contains(&p.x) && (0.5..0.6).contains(&p.y) {
                p.z = 0.1;
            }
        }
        let elev = ElevationMap::from_points(s, &pts).unwrap();
        let map =
            TraversabilityMap::from_elevation(&elev, &TraversabilityConfig::default()).unwrap();
        let at = |x: f64, y: f64| map.class(s.cell_of(Vector2::new(x, y)).unwrap()).unwrap();
        assert_eq!(at(1.05, 1.05), CellClass::Free);
        assert_eq!(at(0.55, 0.55), CellClass::Step);
    }

    #[test]
    fn rejects_bad_configs() {
        assert!(TraversabilityConfig::new(0.0, 0.3, 2, 3, false).is_err());
        assert!(TraversabilityConfig::new(0.1, 1.6, 2, 3, false).is_err());
        assert!(TraversabilityConfig::new(0.1, 0.3, 0, 3, false).is_err());
        assert!(TraversabilityConfig::new(0.1, 0.3, 2, 0, false).is_err());
        assert!(TraversabilityConfig::new(0.1, 0.3, 2, 3, false).is_ok());
        let mut map = TraversabilityMap::all_free(spec(4, 1.0)).unwrap();
        assert!(
            map.add_hazard_disc(Vector2::new(f64::NAN, 0.0), 1.0)
                .is_err()
        );
        assert!(map.add_hazard_disc(Vector2::zeros(), -1.0).is_err());
        assert!(map.inflate(f64::NAN).is_err());
        // A disc entirely off the grid marks nothing.
        map.add_hazard_disc(Vector2::new(-10.0, -10.0), 1.0)
            .unwrap();
        assert!(map.classes().iter().all(|&c| c == CellClass::Free));
    }
}
