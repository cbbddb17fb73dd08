//! Errors of the terrain crate.

/// What can go wrong building maps, planning paths and matching stereo images.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum TerrainError {
    /// A configuration or argument out of its valid range (NaN, negative, zero size...).
    #[error("invalid {what}: {why}")]
    Invalid {
        /// Which input.
        what: &'static str,
        /// Why it is rejected.
        why: &'static str,
    },
    /// The start lies outside the map.
    #[error("start ({x_m:.3}, {y_m:.3}) m is outside the map")]
    StartOutside {
        /// World x, metres.
        x_m: f64,
        /// World y, metres.
        y_m: f64,
    },
    /// The goal lies outside the map.
    #[error("goal ({x_m:.3}, {y_m:.3}) m is outside the map")]
    GoalOutside {
        /// World x, metres.
        x_m: f64,
        /// World y, metres.
        y_m: f64,
    },
    /// The start lies in a hazard (or within the rover radius of one).
    #[error("start ({x_m:.3}, {y_m:.3}) m is in a hazard (clearance {clearance_m:.3} m)")]
    StartInHazard {
        /// World x, metres.
        x_m: f64,
        /// World y, metres.
        y_m: f64,
        /// Clearance to the nearest hazard cell there, metres.
        clearance_m: f64,
    },
    /// The goal lies in a hazard (or within the rover radius of one).
    #[error("goal ({x_m:.3}, {y_m:.3}) m is in a hazard (clearance {clearance_m:.3} m)")]
    GoalInHazard {
        /// World x, metres.
        x_m: f64,
        /// World y, metres.
        y_m: f64,
        /// Clearance to the nearest hazard cell there, metres.
        clearance_m: f64,
    },
    /// No hazard-free path joins the start to the goal.
    #[error("no path: the goal is not reachable ({expanded} cells explored)")]
    NoPath {
        /// Cells the search expanded before it gave up.
        expanded: usize,
    },
    /// Two images or buffers that must have the same size do not.
    #[error("size mismatch for {what}: expected {expected_w}x{expected_h}, got {got_w}x{got_h}")]
    SizeMismatch {
        /// Which input.
        what: &'static str,
        /// Expected width, pixels.
        expected_w: usize,
        /// Expected height, pixels.
        expected_h: usize,
        /// Actual width, pixels.
        got_w: usize,
        /// Actual height, pixels.
        got_h: usize,
    },
    /// A geometry computation failed (rectification, projection).
    #[error("geometry: {0}")]
    Geometry(#[from] visnav_geom::GeomError),
    /// An image operation failed (its message; `visnav_image::ImageError` is not `Clone`).
    #[error("image: {0}")]
    Image(String),
}
