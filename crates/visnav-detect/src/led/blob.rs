//! What the detectors report.

use serde::Serialize;

/// An axis-aligned box of whole pixels: columns `x..x + width`, rows `y..y + height`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
pub struct BoundingBox {
    /// Left column, pixels.
    pub x: u32,
    /// Top row, pixels.
    pub y: u32,
    /// Width, pixels (at least 1 for a region).
    pub width: u32,
    /// Height, pixels (at least 1 for a region).
    pub height: u32,
}

impl BoundingBox {
    /// Long side over short side (1 for a square box).
    pub fn elongation(&self) -> f64 {
        let (long, short) = if self.width >= self.height {
            (self.width, self.height)
        } else {
            (self.height, self.width)
        };
        f64::from(long) / f64::from(short.max(1))
    }
}

/// One detected LED.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LedBlob {
    /// Weighted centroid `[x, y]`, pixels, OpenCV convention (the centre of the top-left pixel
    /// is `(0, 0)`), taken over the region's box enlarged by
    /// [`Config::centroid_margin_px`](super::Config::centroid_margin_px).
    pub centroid_px: [f64; 2],
    /// Elongation of the intensity weights over the enlarged box (whatever
    /// [`Config::weighting`](super::Config::weighting) is): `sqrt(lambda_max / lambda_min)` of
    /// their second moments, with a pixel's own 1/12 px^2 added to both. About 1 for one LED's spot at any
    /// size (the PSF is round); two merged spots `s` px apart read about
    /// `sqrt(1 + s^2 / (4 sigma^2))`.
    pub elongation: f64,
    /// Largest value in the region (difference, or IR intensity), grey levels.
    pub peak: u8,
    /// Sum of the centroid weights over the enlarged box (for the differential detector with
    /// intensity weighting: the LED's total difference signal, grey levels).
    pub sum: u64,
    /// Pixels of the 8-connected region at or above the threshold.
    pub pixel_count: u32,
    /// Bounding box of the region (before the centroid margin).
    pub bbox: BoundingBox,
    /// Another region's pixels (at or above the threshold) lay inside the enlarged box. They
    /// were left out of the centroid, but that region's tails below the threshold were not:
    /// the centroid may be pulled toward it by a fraction of a pixel. Two LEDs closer than
    /// about `2 * centroid_margin_px + 3` pixels trigger it.
    pub crowded: bool,
    /// Second central moments of the intensity weights over the enlarged box,
    /// `[xx, yy, xy]`, px^2 (one LED: about the spot's sigma^2 plus a pixel's 1/12 on both
    /// axes).
    pub moments_px2: [f64; 3],
    /// Set when the blob is one of the two spots a partly merged region was split into
    /// ([`Detections::merged`]): the index of that region there.
    pub split_from: Option<u32>,
}

/// A region whose second moments say it holds more than one spot
/// ([`RejectReason::NotRound`]), as one observation: what the constellation fit of a
/// merged LED pair needs (the intensity-weighted mean of the spots it holds, their total
/// signal and the spread).
///
/// With two peaks and a saddle between them it was also split into two [`LedBlob`]s
/// (`split`); otherwise it is also in [`Detections::rejected`] as not round.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MergedBlob {
    /// Weighted centroid of the whole region over its enlarged box, pixels.
    pub centroid_px: [f64; 2],
    /// Sum of the intensity weights, grey levels.
    pub sum: u64,
    /// Second central moments `[xx, yy, xy]` of the intensity weights, px^2.
    pub moments_px2: [f64; 3],
    /// Elongation of those moments (see [`LedBlob::elongation`]).
    pub elongation: f64,
    /// Bounding box of the region.
    pub bbox: BoundingBox,
    /// Pixels of the region at or above the threshold.
    pub pixel_count: u32,
    /// Largest value in the region, grey levels.
    pub peak: u8,
    /// Whether it was split into two blobs (two peaks with a saddle between them).
    pub split: bool,
    /// Another region's pixels lay inside its enlarged box (see [`LedBlob::crowded`]).
    pub crowded: bool,
}

/// Why a connected region was not reported as an LED.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[non_exhaustive]
pub enum RejectReason {
    /// Fewer pixels than [`Config::min_pixels`](super::Config::min_pixels), or a box smaller
    /// than [`Config::min_box_side_px`](super::Config::min_box_side_px) both ways.
    TooSmall,
    /// A box side longer than [`Config::max_box_side_px`](super::Config::max_box_side_px).
    TooBig,
    /// Long over short box side above [`Config::max_elongation`](super::Config::max_elongation).
    Elongated,
    /// The intensity weights' second moments are more elongated than
    /// [`Config::max_moment_elongation`](super::Config::max_moment_elongation) (see
    /// [`LedBlob::elongation`]): two spots merged in any direction (a bounding box misses a
    /// diagonal pair), a streak, a moving edge.
    NotRound {
        /// The measured elongation.
        elongation: f64,
    },
}

/// A region that was found and rejected.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RejectedRegion {
    /// Bounding box of the region.
    pub bbox: BoundingBox,
    /// Pixels of the region at or above the threshold.
    pub pixel_count: u32,
    /// Largest value in the region, grey levels.
    pub peak: u8,
    /// Why it was rejected (the first test it failed: size, then elongation).
    pub reason: RejectReason,
}

/// Per-frame numbers that say how the detector decided.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
pub struct Diagnostics {
    /// The threshold used: pixels at or above it are foreground, grey levels.
    pub threshold: u8,
    /// The threshold the histogram alone chose, before the floor
    /// [`Config::min_threshold`](super::Config::min_threshold) was applied; `None` when no
    /// pixel reached the floor (the histogram is kept only at and above the floor).
    pub histogram_threshold: Option<u8>,
    /// Pixels at or above the floor.
    pub pixels_above_floor: u32,
    /// Pixels at or above the threshold.
    pub pixels_above_threshold: u32,
    /// Connected regions found (including any beyond `max_regions`).
    pub regions_found: u32,
    /// Regions rejected as too small.
    pub rejected_too_small: u32,
    /// Regions rejected as too big.
    pub rejected_too_big: u32,
    /// Regions rejected as elongated (bounding box).
    pub rejected_elongated: u32,
    /// Regions rejected as not round (second moments).
    pub rejected_not_round: u32,
    /// Regions beyond [`Config::max_regions`](super::Config::max_regions), neither
    /// classified nor reported.
    pub regions_dropped: u32,
    /// Not-round regions split into two blobs (two peaks with a saddle between them).
    pub split_pairs: u32,
}

/// The result of one frame: the LEDs, the rejected regions and the diagnostics.
///
/// Owned by the detector and overwritten by its next call (so a frame allocates nothing).
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct Detections {
    /// Accepted blobs, largest `sum` first (ties: top to bottom, then left to right).
    pub blobs: Vec<LedBlob>,
    /// Rejected regions, in raster order of their first pixel.
    pub rejected: Vec<RejectedRegion>,
    /// Not-round regions (merged spots), split or not, in raster order of their first pixel;
    /// [`LedBlob::split_from`] indexes this list.
    pub merged: Vec<MergedBlob>,
    /// How the frame was decided.
    pub diagnostics: Diagnostics,
}
