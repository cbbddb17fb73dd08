//! The rover's safety supervisor: safe mode (stop and report) when the lander's fixes are
//! stale beyond a limit, the rover leaves the path's off-track margin, or its local hazard
//! sensor sees an obstacle closer than a limit; back to driving when all three clear.

use serde::{Deserialize, Serialize};

/// Why the rover is in safe mode.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SafeReason {
    /// No fix yet.
    NoFix,
    /// The last fix is older than the limit (nanoseconds of age).
    StaleFix {
        /// Age of the last fix, ns.
        age_ns: u64,
    },
    /// The rover is off the path by more than the margin (metres).
    OffTrack {
        /// Cross-track distance, metres.
        cross_track_m: f64,
    },
    /// The local hazard sensor sees an obstacle ahead closer than the limit.
    Hazard {
        /// Its range, metres.
        range_m: f64,
    },
    /// The newest fix is from further ahead of this clock than the age limit: the clock
    /// jumped back (or the fix's did forward), so its age cannot be told.
    ClockJump {
        /// How far ahead of the clock the fix is, ns.
        ahead_ns: u64,
    },
}

/// A fix older than the newest by more than this is not a late one: the clock it was stamped
/// with jumped back, and it becomes the newest (ns).
pub const CLOCK_JUMP_NS: u64 = 2_000_000_000;

/// What the rover may do.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Mode {
    /// Drive on.
    Drive,
    /// Stop and report.
    Safe(SafeReason),
}

/// Supervisor settings.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SupervisorConfig {
    /// A fix older than this stops the rover, ns (issue 6: stop within 1 s of the last fix).
    pub max_fix_age_ns: u64,
    /// An obstacle ahead nearer than this stops the rover, metres.
    pub min_hazard_range_m: f64,
}

impl Default for SupervisorConfig {
    /// 0.8 s of fix age; 0.25 m to an obstacle (at 0.15 m/s, 1.7 s of driving, and more than a
    /// 10 Hz control period of braking distance).
    fn default() -> Self {
        Self {
            max_fix_age_ns: 800_000_000,
            min_hazard_range_m: 0.25,
        }
    }
}

/// The supervisor's state.
#[derive(Debug, Clone, PartialEq)]
pub struct Supervisor {
    config: SupervisorConfig,
    last_fix_ns: Option<u64>,
    /// A jump back was seen and no fix has arrived since.
    clock_jumped: bool,
    hazard_range_m: Option<f64>,
    mode: Mode,
    /// Times the rover entered safe mode.
    pub safe_entries: u64,
}

impl Supervisor {
    /// A supervisor in safe mode until the first fix.
    pub fn new(config: SupervisorConfig) -> Self {
        Self {
            config,
            last_fix_ns: None,
            clock_jumped: false,
            hazard_range_m: None,
            mode: Mode::Safe(SafeReason::NoFix),
            safe_entries: 0,
        }
    }

    /// A fix arrived with this time of validity. A fix a little older than the newest
    /// (reordered on the way) does not make the newest older; one older by more than
    /// [`CLOCK_JUMP_NS`] comes from a clock that jumped back, and is the newest from now on.
    pub fn fix_received(&mut self, time_of_validity_ns: u64) {
        self.clock_jumped = false;
        self.last_fix_ns = Some(match self.last_fix_ns {
            Some(t) if t.saturating_sub(time_of_validity_ns) <= CLOCK_JUMP_NS => {
                t.max(time_of_validity_ns)
            }
            _ => time_of_validity_ns,
        });
    }

    /// The local hazard sensor's newest range to the nearest obstacle ahead, metres (`None`:
    /// nothing in range). NaN counts as an obstacle at zero range (a sensor that cannot tell).
    pub fn hazard_range(&mut self, range_m: Option<f64>) {
        self.hazard_range_m = range_m.map(|r| if r.is_nan() { 0.0 } else { r });
    }

    /// The hazard sensor's newest range, metres.
    pub fn last_hazard_range(&self) -> Option<f64> {
        self.hazard_range_m
    }

    /// The mode at `now_ns` for the rover `cross_track_m` from a path with `margin_m`.
    ///
    /// A fix further ahead of `now_ns` than the age limit means this clock went back: its
    /// age would read 0 until the clock caught up, so a rover whose fixes stopped would drive
    /// on. It holds instead, latched, until the next fix arrives. (A jump back smaller than
    /// the limit cannot be told from a fix source whose clock runs ahead; it lengthens the
    /// time to a stop by at most its size.)
    pub fn evaluate(&mut self, now_ns: u64, cross_track_m: f64, margin_m: f64) -> Mode {
        if self
            .last_fix_ns
            .is_some_and(|t| t.saturating_sub(now_ns) > self.config.max_fix_age_ns)
        {
            self.clock_jumped = true;
        }
        let mode = match self.last_fix_ns {
            None => Mode::Safe(SafeReason::NoFix),
            Some(t) if self.clock_jumped => Mode::Safe(SafeReason::ClockJump {
                ahead_ns: t.saturating_sub(now_ns),
            }),
            Some(t) if now_ns.saturating_sub(t) > self.config.max_fix_age_ns => {
                Mode::Safe(SafeReason::StaleFix {
                    age_ns: now_ns.saturating_sub(t),
                })
            }
            Some(_)
                if self
                    .hazard_range_m
                    .is_some_and(|r| r < self.config.min_hazard_range_m) =>
            {
                Mode::Safe(SafeReason::Hazard {
                    range_m: self.hazard_range_m.unwrap_or(0.0),
                })
            }
            // NaN cross-track (no path position) counts as off track.
            Some(_) if cross_track_m.is_nan() || cross_track_m > margin_m => {
                Mode::Safe(SafeReason::OffTrack { cross_track_m })
            }
            Some(_) => Mode::Drive,
        };
        if matches!(mode, Mode::Safe(_)) && self.mode == Mode::Drive {
            self.safe_entries += 1;
        }
        self.mode = mode;
        mode
    }

    /// The last mode evaluated.
    pub fn mode(&self) -> Mode {
        self.mode
    }
}
