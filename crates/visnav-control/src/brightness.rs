//! LED brightness: the paper's open-loop law in distance, and a closed loop on the imaged spot.
//!
//! The Micro-RoSA-2 localisation keeps each LED's image about the same size and peak at every
//! range, so the blob detector's threshold and the centroid's accuracy do not change as the rover
//! drives away. The paper sets the brightness from the rover's distance `d` to the camera with
//! the fitted law
//!
//! ```text
//! b(d) = 1.6885e-6 d^2 - 2.7536e-3 d + 2.7744        (d in millimetres)
//! ```
//!
//! `b` is the brightness setting in the board's own units, the 0..63 value of the `10xxxxxx` /
//! `11xxxxxx` commands (the LED's drive and so its radiant intensity grows with it). It grows
//! about as `d^2`, which is what cancels the inverse-square fall of the irradiance at the camera.
//! [`BrightnessLaw::level`] rounds `b` to the nearest level and clamps it to 0..63: the law has
//! its minimum, 1.65, at 815 mm and reaches 63 at 6.84 m, so past that the LEDs are at full
//! brightness and the spot shrinks. A board whose levels are scaled differently sets
//! [`BrightnessLaw::levels_per_unit`].
//!
//! [`BrightnessController`] closes the loop instead: from the last fix's measured spot (its peak
//! grey value and its pixel count above threshold) it scales the brightness so that both come
//! back to their targets. Pure logic, no I/O.
//!
//! Levels are plain `u8` in `0..=`[`MAX_LEVEL`], the marker board's six-bit brightness; this
//! crate knows nothing of the board, so a caller that commands one converts a level with
//! `visnav_io::markerboard::Brightness::new(level)`.
//!
//! ```
//! use visnav_control::brightness::{
//!     BrightnessController, BrightnessControllerConfig, BrightnessLaw, SpotMeasurement,
//! };
//! let law = BrightnessLaw::default();
//! assert_eq!(law.level(5000.0)?, 31);
//! let mut c =
//!     BrightnessController::from_distance(BrightnessControllerConfig::default(), &law, 5000.0)?;
//! // A saturated spot is always dimmed.
//! let next = c.update(Some(SpotMeasurement { peak: 255.0, pixel_count: 40 }));
//! assert!(next < 31);
//! # Ok::<(), visnav_control::ControlError>(())
//! ```

use crate::ControlError;

/// The largest brightness level: the marker board's six-bit brightness (`10xxxxxx` /
/// `11xxxxxx` commands), 0 dark, 63 the brightest.
pub const MAX_LEVEL: u8 = 63;

/// The brightness law `b(d) = c2 d^2 + c1 d + c0` (d in millimetres), mapped to a level by
/// `round(levels_per_unit * b)` clamped to 0..63.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BrightnessLaw {
    /// The quadratic coefficient, per square millimetre.
    pub c2_per_mm2: f64,
    /// The linear coefficient, per millimetre.
    pub c1_per_mm: f64,
    /// The constant term.
    pub c0: f64,
    /// Board levels per unit of `b` (1 for the Micro-RoSA-2 board, whose `b` is the level).
    pub levels_per_unit: f64,
}

impl Default for BrightnessLaw {
    /// The paper's law.
    fn default() -> Self {
        BrightnessLaw {
            c2_per_mm2: 1.6885e-6,
            c1_per_mm: -2.7536e-3,
            c0: 2.7744,
            levels_per_unit: 1.0,
        }
    }
}

impl BrightnessLaw {
    /// `b(d)`, unrounded and unclamped, for a distance in millimetres.
    pub fn value(&self, distance_mm: f64) -> f64 {
        (self.c2_per_mm2 * distance_mm + self.c1_per_mm) * distance_mm + self.c0
    }

    /// The board level for a camera-to-LED distance in millimetres: `b(d)` rounded to the
    /// nearest level and clamped to 0..63. A negative or non-finite distance is an error.
    pub fn level(&self, distance_mm: f64) -> Result<u8, ControlError> {
        if !distance_mm.is_finite() || distance_mm < 0.0 {
            return Err(ControlError::InvalidDistance { distance_mm });
        }
        Ok(level_from_f64(
            self.levels_per_unit * self.value(distance_mm),
        ))
    }
}

/// Rounds and clamps to 0..63 (NaN gives 0).
fn level_from_f64(value: f64) -> u8 {
    let clamped = if value.is_nan() {
        0.0
    } else {
        value.round().clamp(0.0, f64::from(MAX_LEVEL))
    };
    // In 0..=63 after the clamp, so the cast is exact (and the `min` a no-op).
    (clamped as u8).min(MAX_LEVEL)
}

/// What the detector measured of one LED's spot in the last fix.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpotMeasurement {
    /// The spot's peak grey value (the same scale as the config's targets, e.g. 0..255).
    pub peak: f64,
    /// The number of pixels above the detection threshold.
    pub pixel_count: u32,
}

/// The closed loop's targets and limits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BrightnessControllerConfig {
    /// The peak grey value to hold, below saturation.
    pub target_peak: f64,
    /// The grey value at which the sensor clips; a peak at or above it only says "too bright".
    pub saturation_peak: f64,
    /// The spot size to hold, pixels above threshold.
    pub target_pixels: f64,
    /// The share 0..=1 of the peak error in the correction; the rest is the size error.
    pub peak_weight: f64,
    /// The fraction 0..=1 of the (log) error corrected per update; 1 corrects a linear sensor in
    /// one step, less is smoother.
    pub gain: f64,
    /// The most the brightness may grow or shrink per update, as a ratio > 1 (also the search
    /// step when the spot was not found).
    pub max_step_ratio: f64,
    /// The lowest level the loop sets, 1..=63 (0 would switch the LED off and lose the spot).
    pub min_level: u8,
    /// The highest level the loop sets, `min_level..=63`.
    pub max_level: u8,
}

impl Default for BrightnessControllerConfig {
    fn default() -> Self {
        BrightnessControllerConfig {
            target_peak: 200.0,
            saturation_peak: 255.0,
            target_pixels: 12.0,
            peak_weight: 0.5,
            gain: 0.7,
            max_step_ratio: 2.0,
            min_level: 1,
            max_level: MAX_LEVEL,
        }
    }
}

impl BrightnessControllerConfig {
    /// A config that [`validate`](Self::validate) accepts, or the first field that is wrong.
    pub fn new(
        config: BrightnessControllerConfig,
    ) -> Result<BrightnessControllerConfig, ControlError> {
        config.validate()?;
        Ok(config)
    }

    /// Checks that the targets and limits can work; the error names the field.
    pub fn validate(&self) -> Result<(), ControlError> {
        let bad = |field: &'static str, value: f64, why: &'static str| {
            Err(ControlError::InvalidConfig { field, value, why })
        };
        if !(self.target_peak.is_finite() && self.target_peak > 0.0) {
            return bad(
                "target_peak",
                self.target_peak,
                "must be finite and positive",
            );
        }
        if !(self.saturation_peak.is_finite() && self.saturation_peak > self.target_peak) {
            return bad(
                "saturation_peak",
                self.saturation_peak,
                "must be finite and above target_peak",
            );
        }
        if !(self.target_pixels.is_finite() && self.target_pixels > 0.0) {
            return bad(
                "target_pixels",
                self.target_pixels,
                "must be finite and positive",
            );
        }
        if !(0.0..=1.0).contains(&self.peak_weight) {
            return bad("peak_weight", self.peak_weight, "must be in 0..=1");
        }
        if !(self.gain > 0.0 && self.gain <= 1.0) {
            return bad("gain", self.gain, "must be in (0, 1]");
        }
        if !(self.max_step_ratio.is_finite() && self.max_step_ratio > 1.0) {
            return bad(
                "max_step_ratio",
                self.max_step_ratio,
                "must be finite and above 1",
            );
        }
        if self.max_level > MAX_LEVEL {
            return bad(
                "max_level",
                f64::from(self.max_level),
                "must be at most 63 (the marker board's largest level)",
            );
        }
        if self.min_level == 0 || self.min_level > self.max_level {
            return bad(
                "min_level",
                f64::from(self.min_level),
                "must be in 1..=max_level",
            );
        }
        Ok(())
    }
}

/// A closed loop that holds the LED spot's peak and size: each update multiplies the brightness
/// by `exp(gain * e)`, where `e` is the weighted log error
/// `w ln(target_peak / peak) + (1 - w) ln(target_pixels / pixels)`.
///
/// The peak term is exact for a linear sensor (peak proportional to brightness); the size term
/// is a heuristic that keeps working when the peak clips. A clipped peak (at or above
/// `saturation_peak`) only bounds the error: `e <= ln(target_peak / saturation_peak)`, so the
/// loop always dims a saturated spot. A spot that was not found makes the loop brighten by
/// `max_step_ratio` per update until it is found again (or the level tops out). The state is
/// continuous, so slow corrections are not lost to the rounding to whole levels.
#[derive(Debug, Clone, PartialEq)]
pub struct BrightnessController {
    config: BrightnessControllerConfig,
    level: f64,
}

impl BrightnessController {
    /// A controller starting at `initial` (clamped to the config's levels). A level above
    /// [`MAX_LEVEL`] is an error.
    pub fn new(
        config: BrightnessControllerConfig,
        initial: u8,
    ) -> Result<BrightnessController, ControlError> {
        config.validate()?;
        if initial > MAX_LEVEL {
            return Err(ControlError::LevelOutOfRange {
                level: initial,
                max: MAX_LEVEL,
            });
        }
        let mut c = BrightnessController { config, level: 0.0 };
        c.reset(initial);
        Ok(c)
    }

    /// A controller starting where the open-loop law puts a LED at `distance_mm`.
    pub fn from_distance(
        config: BrightnessControllerConfig,
        law: &BrightnessLaw,
        distance_mm: f64,
    ) -> Result<BrightnessController, ControlError> {
        BrightnessController::new(config, law.level(distance_mm)?)
    }

    /// Restarts the loop at `level` (clamped to the config's levels, so any `u8` will do).
    pub fn reset(&mut self, level: u8) {
        self.level = f64::from(level).clamp(
            f64::from(self.config.min_level),
            f64::from(self.config.max_level),
        );
    }

    /// The config.
    pub fn config(&self) -> &BrightnessControllerConfig {
        &self.config
    }

    /// The level to command now.
    pub fn level(&self) -> u8 {
        level_from_f64(self.level)
    }

    /// Takes the last fix's spot (`None`: not found) and returns the level to command next.
    /// Non-finite or non-positive measurements count as "not found".
    pub fn update(&mut self, spot: Option<SpotMeasurement>) -> u8 {
        let c = &self.config;
        let max_log_step = c.max_step_ratio.ln();
        let error = match spot {
            Some(s) if s.peak.is_finite() && s.peak > 0.0 => {
                let size =
                    (s.pixel_count > 0).then(|| (c.target_pixels / f64::from(s.pixel_count)).ln());
                if s.peak >= c.saturation_peak {
                    let bound = (c.target_peak / c.saturation_peak).ln();
                    size.map_or(bound, |e| e.min(bound))
                } else {
                    let peak = (c.target_peak / s.peak).ln();
                    match size {
                        Some(e) => c.peak_weight * peak + (1.0 - c.peak_weight) * e,
                        None => peak,
                    }
                }
            }
            _ => max_log_step / c.gain,
        };
        let step = (c.gain * error).clamp(-max_log_step, max_log_step);
        self.level =
            (self.level * step.exp()).clamp(f64::from(c.min_level), f64::from(c.max_level));
        self.level()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paper_law_values_and_clamping() {
        let law = BrightnessLaw::default();
        assert!((law.value(0.0) - 2.7744).abs() < 1e-12);
        // The minimum at -c1 / (2 c2) = 815.4 mm.
        let d_min: f64 = 2.7536e-3 / (2.0 * 1.6885e-6);
        assert!((d_min - 815.4).abs() < 0.1);
        assert!(law.value(d_min) < law.value(d_min - 10.0));
        assert!(law.value(d_min) < law.value(d_min + 10.0));
        assert_eq!(law.level(0.0).unwrap(), 3);
        assert_eq!(law.level(d_min).unwrap(), 2);
        // 1.6885e-6 * 25e6 - 2.7536e-3 * 5000 + 2.7744 = 31.22
        assert_eq!(law.level(5000.0).unwrap(), 31);
        assert_eq!(law.level(6800.0).unwrap(), 62);
        assert_eq!(law.level(7500.0).unwrap(), 63);
        assert_eq!(law.level(1e9).unwrap(), 63);
        for bad in [-1.0, f64::NAN, f64::INFINITY] {
            assert!(matches!(
                law.level(bad),
                Err(ControlError::InvalidDistance { .. })
            ));
        }
        let half = BrightnessLaw {
            levels_per_unit: 0.5,
            ..law
        };
        assert_eq!(half.level(5000.0).unwrap(), 16);
    }

    /// A linear sensor: the peak is proportional to level / range^2 and clips at 255; the spot
    /// area grows with the peak.
    fn plant(level: u8, range_m: f64) -> SpotMeasurement {
        let irradiance = 100.0 * f64::from(level) / (range_m * range_m);
        SpotMeasurement {
            peak: irradiance.min(255.0),
            pixel_count: (irradiance * 0.06).round() as u32,
        }
    }

    #[test]
    fn closed_loop_holds_the_peak_at_every_range() {
        let config = BrightnessControllerConfig {
            peak_weight: 1.0,
            ..Default::default()
        };
        for range_m in [2.0, 3.0, 4.0, 5.0] {
            let mut c = BrightnessController::new(config, MAX_LEVEL).unwrap();
            for _ in 0..20 {
                let spot = plant(c.level(), range_m);
                c.update(Some(spot));
            }
            let peak = plant(c.level(), range_m).peak;
            // One level is 1/L of the peak at level L; allow that quantisation.
            let tol = 200.0 / f64::from(c.level()) + 1.0;
            assert!((peak - 200.0).abs() <= tol, "range {range_m}: peak {peak}");
        }
    }

    #[test]
    fn default_loop_holds_peak_and_size_from_the_open_loop_start() {
        let law = BrightnessLaw::default();
        for range_m in [2.0, 3.0, 4.0, 5.0] {
            let mut c = BrightnessController::from_distance(
                BrightnessControllerConfig::default(),
                &law,
                range_m * 1000.0,
            )
            .unwrap();
            for _ in 0..30 {
                c.update(Some(plant(c.level(), range_m)));
            }
            let spot = plant(c.level(), range_m);
            let tol = 200.0 / f64::from(c.level()) + 1.0;
            assert!(
                (spot.peak - 200.0).abs() <= tol,
                "range {range_m}: {spot:?}"
            );
            assert!((f64::from(spot.pixel_count) - 12.0).abs() <= 0.06 * tol + 1.0);
        }
    }

    #[test]
    fn saturated_spot_is_always_dimmed_and_lost_spot_brightened() {
        let mut c =
            BrightnessController::new(BrightnessControllerConfig::default(), MAX_LEVEL).unwrap();
        let before = c.level();
        let after = c.update(Some(SpotMeasurement {
            peak: 255.0,
            pixel_count: 1,
        }));
        assert!(after < before);
        let dim = c.update(None);
        assert!(dim > after);
        // Search tops out at max_level and never goes past it.
        for _ in 0..10 {
            c.update(None);
        }
        assert_eq!(c.level(), MAX_LEVEL);
        // Garbage measurements count as not found, never panic.
        for peak in [f64::NAN, -1.0, 0.0, f64::INFINITY] {
            let l = c.update(Some(SpotMeasurement {
                peak,
                pixel_count: 0,
            }));
            assert!((1..=63).contains(&l));
        }
    }

    #[test]
    fn steps_are_bounded_and_levels_clamped() {
        let config = BrightnessControllerConfig {
            min_level: 4,
            max_level: 40,
            ..Default::default()
        };
        let mut c = BrightnessController::new(config, 20).unwrap();
        let l = c.update(Some(SpotMeasurement {
            peak: 1.0,
            pixel_count: 1,
        }));
        assert_eq!(l, 40);
        for _ in 0..10 {
            c.update(Some(SpotMeasurement {
                peak: 250.0,
                pixel_count: 500,
            }));
        }
        assert_eq!(c.level(), 4);
        c.reset(MAX_LEVEL);
        assert_eq!(c.level(), 40);
        let from_law =
            BrightnessController::from_distance(config, &BrightnessLaw::default(), 5000.0).unwrap();
        assert_eq!(from_law.level(), 31);
    }

    #[test]
    fn invalid_configs_are_rejected() {
        let d = BrightnessControllerConfig::default();
        for bad in [
            BrightnessControllerConfig { gain: 0.0, ..d },
            BrightnessControllerConfig { min_level: 0, ..d },
            BrightnessControllerConfig { max_level: 64, ..d },
            BrightnessControllerConfig {
                target_peak: 300.0,
                ..d
            },
            BrightnessControllerConfig {
                max_step_ratio: 1.0,
                ..d
            },
            BrightnessControllerConfig {
                peak_weight: f64::NAN,
                ..d
            },
        ] {
            assert!(matches!(
                BrightnessController::new(bad, MAX_LEVEL),
                Err(ControlError::InvalidConfig { .. })
            ));
        }
        // The error names the field.
        assert!(matches!(
            BrightnessControllerConfig::new(BrightnessControllerConfig { gain: 0.0, ..d }),
            Err(ControlError::InvalidConfig { field: "gain", .. })
        ));
        assert!(matches!(
            BrightnessControllerConfig::new(BrightnessControllerConfig { max_level: 64, ..d }),
            Err(ControlError::InvalidConfig {
                field: "max_level",
                ..
            })
        ));
        assert_eq!(BrightnessControllerConfig::new(d), Ok(d));
        // A level the board does not have is an error, not a silent clamp.
        assert_eq!(
            BrightnessController::new(d, 64),
            Err(ControlError::LevelOutOfRange { level: 64, max: 63 })
        );
    }
}
