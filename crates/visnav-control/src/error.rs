//! Errors of the control crate.

/// What can go wrong in estimation and guidance.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ControlError {
    /// A NaN or infinity, or a covariance that is not positive definite.
    #[error("invalid {what}: {why}")]
    Invalid {
        /// Which input.
        what: &'static str,
        /// Why.
        why: &'static str,
    },
    /// A fix too far from the prediction to be believed (Mahalanobis gate).
    #[error("fix rejected: Mahalanobis distance^2 {d2:.1} above the gate {gate:.1}")]
    Outlier {
        /// Squared Mahalanobis distance of the innovation.
        d2: f64,
        /// The gate.
        gate: f64,
    },
    /// A configuration field is out of range.
    #[error("invalid config: {field} = {value}: {why}")]
    InvalidConfig {
        /// The field's name.
        field: &'static str,
        /// Its value (as a float for reporting).
        value: f64,
        /// What it must be.
        why: &'static str,
    },
    /// A brightness level above the marker board's largest,
    /// [`crate::brightness::MAX_LEVEL`].
    #[error("brightness level {level} is out of range 0..={max}")]
    LevelOutOfRange {
        /// The level asked for.
        level: u8,
        /// The largest level.
        max: u8,
    },
    /// A distance that is negative or not finite.
    #[error("distance {distance_mm} mm is not a finite, non-negative distance")]
    InvalidDistance {
        /// The distance, millimetres.
        distance_mm: f64,
    },
    /// A thruster mapping whose wrench matrix cannot command every axis independently.
    #[error(
        "thruster mapping has rank {rank} for {axes} axes: it cannot command them independently"
    )]
    RankDeficient {
        /// The numerical rank of the normalised wrench matrix.
        rank: usize,
        /// The number of axes (rows) it should command.
        axes: usize,
    },
    /// Inputs of mismatched sizes (a wrench of the wrong length, bounds per thruster).
    #[error("{what}: expected {expected} values, got {got}")]
    SizeMismatch {
        /// Which input.
        what: &'static str,
        /// The length it must have.
        expected: usize,
        /// The length it has.
        got: usize,
    },
}
