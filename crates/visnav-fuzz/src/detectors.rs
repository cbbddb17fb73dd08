//! The bodies for the detectors: arbitrary pixels in arbitrary sizes.
//!
//! The first bytes choose the width (0 to 255: zero is an input too) and the detector's
//! options; the rest are the pixels, as many rows as they fill (at most [`MAX_PIXELS`], so
//! one execution stays in the milliseconds).

use visnav_detect::chessboard::{ChessboardConfig, ChessboardDetector, PatternSize};
use visnav_detect::fiducial::{Detector, DetectorConfig, Dictionary};
use visnav_detect::led::{Config, LedDetector};
use visnav_image::Image;

use crate::Input;

/// The most pixels a fuzzed frame has (a 256x256 frame).
pub const MAX_PIXELS: usize = 1 << 16;

/// A grey frame of `width` columns from `pixels`: as many whole rows as there are bytes, at
/// most [`MAX_PIXELS`]; `None` for no row or a zero width.
fn frame(width: u8, pixels: &[u8]) -> Option<Image<u8>> {
    let width = usize::from(width);
    if width == 0 {
        return None;
    }
    let rows = pixels.len().min(MAX_PIXELS) / width;
    let data = pixels.get(..rows * width)?.to_vec();
    Image::from_vec(width as u32, rows as u32, 1, data).ok()
}

/// Every predefined dictionary, chosen by the first byte; the fiducial detector on the frame.
///
/// Invariants: the same frame twice gives the same markers (the detector resets its own
/// state); ids are in the dictionary, corners finite.
pub fn fiducial(data: &[u8]) {
    let mut input = Input::new(data);
    let names = Dictionary::predefined_names();
    let Some(name) = names.get(usize::from(input.u8()) % names.len().max(1)) else {
        return;
    };
    let Ok(dictionary) = Dictionary::predefined(name) else {
        return;
    };
    let markers = dictionary.len();
    let Ok(mut detector) = Detector::new(dictionary.clone(), DetectorConfig::default()) else {
        return;
    };
    let width = input.u8();
    let Some(image) = frame(width, input.rest()) else {
        return;
    };
    let first = detector.detect(&image.view()).ok();
    let second = detector.detect(&image.view()).ok();
    assert_eq!(first, second, "the detector kept state between frames");
    for d in first.iter().flatten() {
        assert!(
            (d.id as usize) < markers,
            "{name}: id {} of {markers}",
            d.id
        );
        assert!(d.corners.iter().flatten().all(|v| v.is_finite()), "{d:?}");
    }
}

/// The LED detector: the frame's two halves as an on/off pair (differential), then the first
/// half as an IR frame.
///
/// Invariants: the same input twice gives the same detections; centroids are finite and in
/// the frame.
pub fn led(data: &[u8]) {
    let mut input = Input::new(data);
    let leds = u32::from(input.u8() % 8);
    let pixels_per_led = u32::from(input.u8());
    let config = Config {
        expected_leds: leds.max(1),
        expected_pixels_per_led: pixels_per_led.max(1),
        ..Config::default()
    };
    let Ok(mut detector) = LedDetector::new(config) else {
        return;
    };
    let width = input.u8();
    let pixels = input.rest();
    let half = pixels.get(..pixels.len() / 2).unwrap_or_default();
    let other = pixels.get(pixels.len() / 2..).unwrap_or_default();
    let (Some(on), Some(off)) = (frame(width, half), frame(width, other)) else {
        return;
    };
    let (w, h) = on.size();
    let in_frame = |c: &[f64; 2]| {
        c.iter().all(|v| v.is_finite())
            && (-0.5..=f64::from(w) - 0.5).contains(&c[0])
            && (-0.5..=f64::from(h) - 0.5).contains(&c[1])
    };
    let first = detector
        .detect_differential(&on.view(), &off.view())
        .ok()
        .cloned();
    let second = detector
        .detect_differential(&on.view(), &off.view())
        .ok()
        .cloned();
    assert_eq!(first, second, "differential: the detector kept state");
    for blob in first.iter().flat_map(|d| &d.blobs) {
        assert!(
            in_frame(&blob.centroid_px),
            "differential: {blob:?} in {w}x{h}"
        );
    }
    let first = detector.detect_ir(&on.view()).ok().cloned();
    let second = detector.detect_ir(&on.view()).ok().cloned();
    assert_eq!(first, second, "IR: the detector kept state");
    for blob in first.iter().flat_map(|d| &d.blobs) {
        assert!(in_frame(&blob.centroid_px), "IR: {blob:?} in {w}x{h}");
    }
}

/// The chessboard detector through its public API, for a pattern of 3x3 to 10x10 inner
/// corners.
///
/// Invariants: the same frame twice gives the same corners; a board found has every corner,
/// each finite.
pub fn chessboard(data: &[u8]) {
    let mut input = Input::new(data);
    let pattern = PatternSize {
        cols: 3 + u32::from(input.u8() % 8),
        rows: 3 + u32::from(input.u8() % 8),
    };
    let Ok(mut detector) = ChessboardDetector::new(ChessboardConfig::default()) else {
        return;
    };
    let width = input.u8();
    let Some(image) = frame(width, input.rest()) else {
        return;
    };
    let first = detector.find(&image.view(), pattern).ok();
    let second = detector.find(&image.view(), pattern).ok();
    assert_eq!(first, second, "the detector kept state between frames");
    if let Some(Some(corners)) = first {
        assert_eq!(corners.len(), pattern.count(), "{pattern:?}");
        assert!(
            corners.iter().all(|c| c.x.is_finite() && c.y.is_finite()),
            "{corners:?}"
        );
    }
}
