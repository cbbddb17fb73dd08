//! Errors of the constellation module.

use visnav_geom::GeomError;

/// What can go wrong between LED centroids and a constellation fix.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ConstellationError {
    /// A configuration or constellation value outside its documented range.
    #[error("invalid {what}: {why}")]
    InvalidConfig {
        /// Which field.
        what: &'static str,
        /// Why it was rejected.
        why: &'static str,
    },
    /// The camera geometry rejected the rig or a computation on it.
    #[error("camera geometry: {0}")]
    Geom(#[from] GeomError),
    /// Fewer stereo points than the constellation has LEDs.
    #[error("{found} stereo point candidates; the constellation needs {needed}")]
    TooFewPoints {
        /// Candidates available.
        found: usize,
        /// LEDs in the constellation.
        needed: usize,
    },
    /// More stereo candidates than the search is allowed to combine.
    #[error("{found} stereo point candidates exceed the limit of {max}")]
    TooManyCandidates {
        /// Candidates available.
        found: usize,
        /// The configured limit.
        max: usize,
    },
    /// No assignment of candidates to LEDs passed the distance gates and the residual bound.
    #[error(
        "no assignment of {candidates} candidates fits the constellation \
         ({tried} tried; best residual {best_residual_m:?} m, limit {max_residual_m} m)"
    )]
    NoConsistentAssignment {
        /// Candidates available.
        candidates: usize,
        /// Assignments that passed the distance gates and were fitted.
        tried: usize,
        /// The smallest residual among them, metres (`None` when none passed the gates).
        best_residual_m: Option<f64>,
        /// The configured residual bound, metres.
        max_residual_m: f64,
    },
    /// The correspondence search exceeded its budget of visited (partial) assignments.
    #[error("correspondence search exceeded {max} visited assignments")]
    SearchTooLarge {
        /// The configured budget.
        max: usize,
    },
    /// The best assignment of LEDs to merged blobs leaves residuals far above the noise.
    #[error(
        "no assignment of the LEDs to the blobs fits: whitened residual RMS {normalized_rms:.2} \
         above {max} ({hypotheses} hypotheses refined)"
    )]
    ModelMisfit {
        /// RMS of the whitened residuals of the best hypothesis.
        normalized_rms: f64,
        /// The configured bound.
        max: f64,
        /// Hypotheses refined.
        hypotheses: usize,
    },
    /// Two assignments of the LEDs to merged blobs with different poses fit almost alike.
    #[error(
        "two assignments of the LEDs to the blobs fit alike (chi^2 {best_chi2:.1} and \
         {runner_up_chi2:.1}): no fix rather than a guess"
    )]
    AmbiguousAssignment {
        /// chi^2 of the best.
        best_chi2: f64,
        /// chi^2 of the runner-up.
        runner_up_chi2: f64,
    },
    /// A fit whose geometry does not determine the answer.
    #[error("degenerate fit: {why}")]
    Degenerate {
        /// What was degenerate.
        why: &'static str,
    },
}
