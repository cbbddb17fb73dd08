//! A path of waypoints on the ground with an off-track margin.

use crate::ControlError;
use nalgebra::Vector2;

/// A polyline path and how far from it the rover may stray.
#[derive(Debug, Clone, PartialEq)]
pub struct GroundPath {
    waypoints: Vec<Vector2<f64>>,
    /// Largest allowed distance from the path, metres.
    pub off_track_margin_m: f64,
}

/// Where the rover is relative to the path.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PathPosition {
    /// Distance from the nearest point of the path, metres.
    pub cross_track_m: f64,
    /// Index of the segment the nearest point lies on.
    pub segment: usize,
    /// Distance along the path to that point, metres.
    pub along_m: f64,
    /// Distance left to the last waypoint along the path, metres.
    pub remaining_m: f64,
}

impl GroundPath {
    /// A path of at least two finite waypoints and a positive margin.
    pub fn new(
        waypoints: Vec<Vector2<f64>>,
        off_track_margin_m: f64,
    ) -> Result<Self, ControlError> {
        if waypoints.len() < 2 || !waypoints.iter().all(|w| w.x.is_finite() && w.y.is_finite()) {
            return Err(ControlError::Invalid {
                what: "path",
                why: "needs two or more finite waypoints",
            });
        }
        if !(off_track_margin_m.is_finite() && off_track_margin_m > 0.0) {
            return Err(ControlError::Invalid {
                what: "off-track margin",
                why: "must be finite and positive",
            });
        }
        Ok(Self {
            waypoints,
            off_track_margin_m,
        })
    }

    /// The waypoints.
    pub fn waypoints(&self) -> &[Vector2<f64>] {
        &self.waypoints
    }

    /// The point `along_m` metres along the path from its first waypoint, clamped to its ends
    /// (zero-length segments are skipped).
    pub fn point_along(&self, along_m: f64) -> Vector2<f64> {
        let w = &self.waypoints;
        let mut left = along_m.max(0.0);
        for s in w.windows(2) {
            let len = (s[1] - s[0]).norm();
            if left <= len && len > 0.0 {
                return s[0] + (s[1] - s[0]) * (left / len);
            }
            left -= len;
        }
        // A path has two or more waypoints, so `last` is never `None`.
        w.last().copied().unwrap_or_else(Vector2::zeros)
    }

    /// The nearest point of the path to `p`.
    pub fn locate(&self, p: Vector2<f64>) -> PathPosition {
        let total: f64 = self
            .waypoints
            .windows(2)
            .map(|w| (w[1] - w[0]).norm())
            .sum();
        let mut best = PathPosition {
            cross_track_m: f64::INFINITY,
            segment: 0,
            along_m: 0.0,
            remaining_m: total,
        };
        let mut along = 0.0;
        for (i, w) in self.waypoints.windows(2).enumerate() {
            let d = w[1] - w[0];
            let len2 = d.norm_squared();
            let t = if len2 > 0.0 {
                ((p - w[0]).dot(&d) / len2).clamp(0.0, 1.0)
            } else {
                0.0
            };
            let q = w[0] + d * t;
            let dist = (p - q).norm();
            if dist < best.cross_track_m {
                let at = along + t * len2.sqrt();
                best = PathPosition {
                    cross_track_m: dist,
                    segment: i,
                    along_m: at,
                    remaining_m: total - at,
                };
            }
            along += len2.sqrt();
        }
        best
    }
}
