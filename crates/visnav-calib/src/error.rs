//! Errors of the calibration crate.

use thiserror::Error;

/// Why a calibration could not be made.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum CalibError {
    /// A board specification that does not parse or describes no board.
    #[error("invalid board {spec:?}: {why}")]
    InvalidBoard {
        /// The specification as given.
        spec: String,
        /// What is wrong with it.
        why: &'static str,
    },
    /// An option out of its range; names the field.
    #[error("invalid option {field}: {why}")]
    InvalidOption {
        /// The option's field name.
        field: &'static str,
        /// What is wrong with it.
        why: &'static str,
    },
    /// Too few usable views for the requested model.
    #[error("not enough views: {found} usable, {needed} needed")]
    NotEnoughViews {
        /// Views with enough corners.
        found: usize,
        /// Views the model needs.
        needed: usize,
    },
    /// A view with too few corners, or corners and board points that do not pair up.
    #[error("view {view}: {found} corners, {needed} needed")]
    NotEnoughCorners {
        /// Index of the view as given.
        view: usize,
        /// Corners found in it.
        found: usize,
        /// Corners needed.
        needed: usize,
    },
    /// The left and right view lists of a stereo calibration differ in length.
    #[error("stereo views: {left} left and {right} right views; they must pair up")]
    UnpairedViews {
        /// Left views given.
        left: usize,
        /// Right views given.
        right: usize,
    },
    /// The closed-form initialisation found no camera consistent with the views.
    #[error("initialisation failed: {why}")]
    Initialisation {
        /// Why.
        why: &'static str,
    },
    /// The solver met a singular system or a non-finite value.
    #[error("solver failed: {why}")]
    Solver {
        /// Why.
        why: &'static str,
    },
    /// A geometry error from `visnav-geom` (a point behind the camera, an invalid model).
    #[error(transparent)]
    Geom(#[from] visnav_geom::GeomError),
}
