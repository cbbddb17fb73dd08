//! Errors of the three-LED solvers.

use visnav_geom::GeomError;

/// What can go wrong in a three-LED fix.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ThreeLedError {
    /// A target or configuration field out of range.
    #[error("invalid {field} = {value}: {why}")]
    InvalidConfig {
        /// The field.
        field: &'static str,
        /// Its value.
        value: f64,
        /// What it must be.
        why: &'static str,
    },
    /// Not exactly three LEDs in the image.
    #[error("expected 3 LEDs, found {found}")]
    WrongLedCount {
        /// How many blobs were given.
        found: usize,
    },
    /// A NaN or infinite input.
    #[error("non-finite {what}")]
    NonFinite {
        /// Which input.
        what: &'static str,
    },
    /// The image points do not fit the model (L3 not below L1, the middle LED's offset beyond
    /// what a rotation can give, collinear rays).
    #[error("no pose: {why}")]
    NoSolution {
        /// Why.
        why: &'static str,
    },
    /// Undistortion or projection failed.
    #[error("camera: {0}")]
    Camera(#[from] GeomError),
}
