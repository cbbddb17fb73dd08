//! Detector settings.

use super::error::LedError;
use serde::{Deserialize, Serialize};

/// How an accepted blob's pixels are weighted for its centroid.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[non_exhaustive]
pub enum Weighting {
    /// Weight each pixel of the enlarged box by its value (difference, or IR intensity minus
    /// [`Config::ir_background_dn`]). Sub-pixel accurate on blurred spots.
    Intensity,
    /// Quantize the enlarged box to 0/1 at the blob's threshold: the centroid of the
    /// thresholded region (the classic binary blob centroid, what OpenCV's
    /// `connectedComponentsWithStats` gives). Much less precise on small spots: on the lander
    /// sweep of `tests/led_sim.rs` it measures 0.20 px RMS, 0.44 px max, against 0.017 and
    /// 0.05 px with [`Weighting::Intensity`].
    Binary,
}

/// Settings shared by the differential and the IR detector ([`super::LedDetector`]).
///
/// The defaults are sized for the lander mission (three LEDs on the rover 3 to 8 m from a
/// 480x640 camera with a 50 deg vertical field of view, where each LED images as a spot of
/// a few pixels) and work unchanged for the dock mission's three IR LEDs.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Config {
    /// Number of LEDs the marker carries (3 on the rover and on the dock target).
    pub expected_leds: u32,
    /// Pixels each LED is expected to light above the threshold. The threshold is the lowest
    /// grey level at which at most `expected_leds * expected_pixels_per_led` pixels lie at or
    /// above it (from the cumulative histogram). Default 12: a spot of sigma about 0.8 px.
    pub expected_pixels_per_led: u32,
    /// The threshold never goes below this (grey levels, 1..=255), so an image of noise alone
    /// gives no detections. Default 24: the difference of two frames of the noisy sensor model
    /// (shot noise on a bright ground, about 2.3 DN RMS) stays below about 12 DN over a
    /// 640x480 image; 24 leaves a factor of two.
    pub min_threshold: u8,
    /// A region whose bounding box is narrower and shorter than this is rejected as too small
    /// (pixels). Default 1 (nothing rejected by size alone).
    pub min_box_side_px: u32,
    /// A region with fewer pixels above the threshold is rejected as too small. Default 2:
    /// a lone pixel is a hot pixel or a noise spike, an LED spot lights at least two.
    pub min_pixels: u32,
    /// A region whose bounding box is wider or taller than this is rejected as too big
    /// (pixels). Default 24: a saturated, blooming LED at 3 m spans under 10 px.
    pub max_box_side_px: u32,
    /// A region whose bounding box's long side is more than this many times its short side is
    /// rejected as elongated (a streak, an edge that moved). Default 3.0 (a far LED can light a
    /// 2x1 region; merged spots are the job of `max_moment_elongation`).
    pub max_elongation: f64,
    /// A region whose intensity weights have second moments more elongated than this
    /// (`sqrt(lambda_max / lambda_min)`, see [`LedBlob::elongation`](super::LedBlob::elongation))
    /// is rejected as not round. Default 1.3: one LED's spot measures 1.0 to 1.2 (noise
    /// included) on the lander at 3 to 8 m; two spots of sigma 0.76 px merged 2 px apart
    /// measure 1.39 (`tests/led_sim.rs`). Spots closer than about 2 px cannot be told from
    /// one larger spot and are reported as one LED at their midpoint.
    pub max_moment_elongation: f64,
    /// A not-round region with two peaks is split into two blobs when the lowest value on the
    /// segment between the peaks lies at least this fraction of the lower peak below it (and
    /// at least 4 grey levels, above the noise of a difference). Default 0.08: two spots of
    /// equal flux show a saddle from a separation of about 2.2 sigma on. 1 or more never
    /// splits (every not-round region is rejected, as before splitting existed).
    pub split_min_dip: f64,
    /// Margin added on every side of the region's bounding box before the centroid is taken,
    /// so the spot's tails below the threshold count too (pixels). Default 2.
    pub centroid_margin_px: u32,
    /// Regions kept per frame (accepted and rejected together); more are counted in the
    /// diagnostics but not reported. Bounds the work on a pathological frame. Default 64.
    pub max_regions: u32,
    /// Centroid weighting. Default [`Weighting::Intensity`].
    pub weighting: Weighting,
    /// Differential detection only: the level subtracted from the difference before it is
    /// used as a centroid weight, grey levels. The difference of two noisy frames is
    /// positive noise of a couple of grey levels wherever the LEDs are not (negative noise
    /// saturates to 0); over the enlarged box that noise pulls the centroid toward the box
    /// centre and makes the spot look rounder. Subtracting a level a little above it removes
    /// both; the spot's own tails lose the same amount all round, so its centroid does not
    /// move. Default 4 (noisy lander sweep: RMS 0.056 px with 0, 0.030 px with 4).
    pub diff_offset_dn: u8,
    /// IR detection only: the level subtracted from the intensity before it is used as a
    /// centroid weight (the background that leaks through the IR filter), grey levels.
    /// Default 8.
    pub ir_background_dn: u8,
}

impl Default for Config {
    fn default() -> Self {
        Self {
            expected_leds: 3,
            expected_pixels_per_led: 12,
            min_threshold: 24,
            min_box_side_px: 1,
            min_pixels: 2,
            max_box_side_px: 24,
            max_elongation: 3.0,
            max_moment_elongation: 1.3,
            split_min_dip: 0.08,
            centroid_margin_px: 2,
            max_regions: 64,
            weighting: Weighting::Intensity,
            diff_offset_dn: 4,
            ir_background_dn: 8,
        }
    }
}

fn invalid(field: &'static str, value: f64, why: &'static str) -> LedError {
    LedError::InvalidConfig { field, value, why }
}

impl Config {
    /// The defaults with the marker's LED count and expected pixels per LED, validated.
    ///
    /// # Errors
    /// [`LedError::InvalidConfig`] as [`Config::validate`].
    pub fn new(expected_leds: u32, expected_pixels_per_led: u32) -> Result<Self, LedError> {
        let config = Self {
            expected_leds,
            expected_pixels_per_led,
            ..Self::default()
        };
        config.validate()?;
        Ok(config)
    }

    /// Checks every field.
    ///
    /// # Errors
    /// [`LedError::InvalidConfig`] naming the first field out of range.
    pub fn validate(&self) -> Result<(), LedError> {
        if !(1..=4096).contains(&self.expected_leds) {
            return Err(invalid(
                "expected_leds",
                f64::from(self.expected_leds),
                "must be in 1..=4096",
            ));
        }
        if !(1..=65536).contains(&self.expected_pixels_per_led) {
            return Err(invalid(
                "expected_pixels_per_led",
                f64::from(self.expected_pixels_per_led),
                "must be in 1..=65536",
            ));
        }
        if self.min_threshold == 0 {
            return Err(invalid(
                "min_threshold",
                0.0,
                "must be >= 1 (0 would make every pixel foreground)",
            ));
        }
        if self.min_box_side_px > self.max_box_side_px {
            return Err(invalid(
                "min_box_side_px",
                f64::from(self.min_box_side_px),
                "must be <= max_box_side_px",
            ));
        }
        if !(1..=4096).contains(&self.max_box_side_px) {
            return Err(invalid(
                "max_box_side_px",
                f64::from(self.max_box_side_px),
                "must be in 1..=4096",
            ));
        }
        if !(self.max_elongation.is_finite() && self.max_elongation >= 1.0) {
            return Err(invalid(
                "max_elongation",
                self.max_elongation,
                "must be finite and >= 1",
            ));
        }
        if !(self.max_moment_elongation.is_finite() && self.max_moment_elongation >= 1.0) {
            return Err(invalid(
                "max_moment_elongation",
                self.max_moment_elongation,
                "must be finite and >= 1",
            ));
        }
        if !(self.split_min_dip.is_finite() && self.split_min_dip > 0.0) {
            return Err(invalid(
                "split_min_dip",
                self.split_min_dip,
                "must be finite and > 0 (1 or more disables splitting)",
            ));
        }
        if self.centroid_margin_px > 64 {
            return Err(invalid(
                "centroid_margin_px",
                f64::from(self.centroid_margin_px),
                "must be <= 64",
            ));
        }
        if !(1..=65536).contains(&self.max_regions) {
            return Err(invalid(
                "max_regions",
                f64::from(self.max_regions),
                "must be in 1..=65536",
            ));
        }
        Ok(())
    }

    /// Pixels allowed above the threshold: `expected_leds * expected_pixels_per_led`.
    pub fn pixel_budget(&self) -> u64 {
        u64::from(self.expected_leds) * u64::from(self.expected_pixels_per_led)
    }
}
