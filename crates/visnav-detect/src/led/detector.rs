//! The detector: one fused pass for the histogram and the candidate chunks, then work only on
//! the few pixels above the threshold.
//!
//! # Algorithm
//! 1. **Fused pass.** Each row is cut into chunks of [`CHUNK`] pixels. For every chunk a
//!    branch-free reduction that the compiler vectorises (`psubusb` + `por` on SSE2) says
//!    whether any value (`on - off`, saturating, or the IR intensity) reaches the floor
//!    [`Config::min_threshold`]. Only such a chunk is looked at again: its pixels at or above the floor go into the histogram and the chunk into the
//!    candidate list. Pixels below the floor can never be foreground, so the histogram does
//!    not need them, and the common case (a dark difference image) costs one vector pass
//!    over the two frames and no store per pixel (no difference image is written).
//! 2. **Threshold** from the cumulative histogram, counted from the top: the lowest level at
//!    which at most `expected_leds * expected_pixels_per_led` pixels lie at or above it,
//!    never below the floor.
//! 3. **Sparse labelling.** The candidate chunks are scanned in raster order; each pixel at
//!    or above the threshold not yet visited seeds an 8-connected flood fill with an explicit
//!    stack. Visited pixels are marked in a label image of frame stamps, so it never needs
//!    clearing (a new frame is a new stamp).
//! 4. **Tests and centroid.** A region whose box is too small, too big or too elongated is
//!    rejected; otherwise its box is enlarged by the margin (clipped to the image) and the
//!    weighted centroid of the values there is its position.
//!
//! This is the scheme of the Micro-RoSA-2 LED localisation (on/off differencing, threshold
//! from the histogram so that only the marker's expected pixel count lies above it, connected
//! regions with shape tests, intensity-weighted centroids), made sparse.

use super::blob::{
    BoundingBox, Detections, Diagnostics, LedBlob, MergedBlob, RejectReason, RejectedRegion,
};
use super::config::{Config, Weighting};
use super::error::LedError;
use visnav_image::ImageView;

/// Pixels per chunk of the fused pass (480 and 640 are multiples of it).
pub const CHUNK: usize = 32;

/// Differential (on/off) and IR-blob LED detector. Allocates its buffers (label image,
/// stack, candidate list, outputs) on the first frame of a size and reuses them; every call
/// resets its own state.
///
/// ```
/// use visnav_detect::led::{Config, LedDetector};
/// use visnav_image::Image;
///
/// # fn main() -> Result<(), Box<dyn std::error::Error>> {
/// let (w, h) = (64u32, 48u32);
/// let off = Image::from_vec(w, h, 1, vec![40u8; (w * h) as usize])?;
/// let mut on = off.clone();
/// // A 2x2 spot: its centroid is between the four pixels.
/// for (x, y) in [(20, 10), (21, 10), (20, 11), (21, 11)] {
///     on.as_mut_slice()[y * w as usize + x] = 200;
/// }
/// let mut detector = LedDetector::new(Config::new(1, 4)?)?;
/// let found = detector.detect_differential(&on.view(), &off.view())?;
/// assert_eq!(found.blobs.len(), 1);
/// assert_eq!(found.blobs[0].centroid_px, [20.5, 10.5]);
/// # Ok(())
/// # }
/// ```
#[derive(Debug, Clone)]
pub struct LedDetector {
    config: Config,
    /// Region label per pixel: `base + i` for region `i` of this frame (`base + max_regions`
    /// for regions beyond the cap); anything below `base` is from an earlier frame, so the
    /// image never needs clearing.
    labels: Vec<u32>,
    base: u32,
    /// Histogram of values at or above the floor.
    histogram: [u32; 256],
    /// Chunk indices (`y * chunks_per_row + k`) whose maximum reached the floor.
    candidates: Vec<u32>,
    /// Flood-fill stack of pixel indices.
    stack: Vec<u32>,
    regions: Vec<Region>,
    out: Detections,
    size: (usize, usize),
    /// The frame's reported spots with their windows, for deblending.
    spots: Vec<WindowedSpot>,
    /// Deblending's copy of the spots of the pass before.
    previous_spots: Vec<WindowedSpot>,
    /// Deblending's neighbours of one spot (indices into `previous_spots`).
    neighbours: Vec<usize>,
}

#[derive(Debug, Clone, Copy)]
struct Region {
    x0: u32,
    y0: u32,
    x1: u32,
    y1: u32,
    count: u32,
    peak: u8,
}

impl Region {
    fn bbox(&self) -> BoundingBox {
        BoundingBox {
            x: self.x0,
            y: self.y0,
            width: self.x1 - self.x0 + 1,
            height: self.y1 - self.y0 + 1,
        }
    }
}

/// `sqrt(lambda_max / lambda_min)` of a 2x2 covariance, each eigenvalue with the variance of
/// a uniform unit pixel (1/12 px^2) added so a single pixel, or a spot narrower than a pixel,
/// reads as round (1) instead of dividing by zero.
fn moment_elongation(cxx: f64, cyy: f64, cxy: f64) -> f64 {
    let half_trace = 0.5 * (cxx + cyy);
    let r = (0.25 * (cxx - cyy) * (cxx - cyy) + cxy * cxy).sqrt();
    let pixel = 1.0 / 12.0;
    let hi = (half_trace + r).max(0.0) + pixel;
    let lo = (half_trace - r).max(0.0) + pixel;
    let e = (hi / lo).sqrt();
    if e.is_finite() { e } else { 1.0 }
}

/// Where the values come from: a differential pair or a single IR image.
trait Source {
    /// Scans row `y`: histogram and candidate chunks at or above `floor`.
    fn scan_row(&self, y: usize, floor: u8, scan: &mut Scan<'_>);
    /// The value at `(x, y)`; 0 outside the image.
    fn value(&self, x: usize, y: usize) -> u8;
    /// Level subtracted before intensity weighting.
    fn weight_offset(&self) -> u8;
}

struct Scan<'a> {
    histogram: &'a mut [u32; 256],
    candidates: &'a mut Vec<u32>,
    /// Chunk index of the row's first chunk.
    base: u32,
}

impl Scan<'_> {
    #[inline]
    fn push(&mut self, k: u32) {
        // Capacity is one entry per chunk of the image and a chunk is pushed at most once,
        // so this never reallocates; the check keeps that true even if it were not.
        if self.candidates.len() < self.candidates.capacity() {
            self.candidates.push(self.base + k);
        }
    }
}

#[derive(Clone, Copy)]
struct Pair<'a> {
    on: ImageView<'a, u8>,
    off: ImageView<'a, u8>,
    offset: u8,
}

/// Whether any difference `a - b` (saturating) reaches `floor` (>= 1); vectorises like
/// [`any_at_least`].
#[inline]
fn any_diff_at_least(a: &[u8; CHUNK], b: &[u8; CHUNK], floor: u8) -> bool {
    let below = floor.saturating_sub(1);
    let mut acc = 0u8;
    for (&p, &q) in a.iter().zip(b) {
        acc |= p.saturating_sub(q).saturating_sub(below);
    }
    acc != 0
}

/// Whether any value reaches `floor` (>= 1). An OR of `v - (floor - 1)` (saturating)
/// compiles to `psubusb` + `por` on SSE2; a plain running `u8` maximum over the chunk was
/// left scalar by the compiler (measured: 90 us against 18 us per 640x480 frame).
#[inline]
fn any_at_least(a: &[u8; CHUNK], floor: u8) -> bool {
    let below = floor.saturating_sub(1);
    let mut acc = 0u8;
    for &v in a {
        acc |= v.saturating_sub(below);
    }
    acc != 0
}

#[cold]
fn histogram_diff(a: &[u8], b: &[u8], floor: u8, histogram: &mut [u32; 256]) {
    for (&p, &q) in a.iter().zip(b) {
        let d = p.saturating_sub(q);
        if d >= floor {
            histogram[usize::from(d)] += 1;
        }
    }
}

#[cold]
fn histogram_value(a: &[u8], floor: u8, histogram: &mut [u32; 256]) {
    for &v in a {
        if v >= floor {
            histogram[usize::from(v)] += 1;
        }
    }
}

// Not inlined: as a call its slice arguments are `noalias`, which helps it vectorise.
#[inline(never)]
fn scan_diff_row(on: &[u8], off: &[u8], floor: u8, scan: &mut Scan<'_>) {
    let (on_chunks, on_rest) = on.as_chunks::<CHUNK>();
    let (off_chunks, off_rest) = off.as_chunks::<CHUNK>();
    let mut k = 0u32;
    for (a, b) in on_chunks.iter().zip(off_chunks) {
        if any_diff_at_least(a, b, floor) {
            histogram_diff(a, b, floor, scan.histogram);
            scan.push(k);
        }
        k += 1;
    }
    if on_rest
        .iter()
        .zip(off_rest)
        .any(|(&p, &q)| p.saturating_sub(q) >= floor)
    {
        histogram_diff(on_rest, off_rest, floor, scan.histogram);
        scan.push(k);
    }
}

#[inline(never)]
fn scan_value_row(row: &[u8], floor: u8, scan: &mut Scan<'_>) {
    let (chunks, rest) = row.as_chunks::<CHUNK>();
    let mut k = 0u32;
    for a in chunks {
        if any_at_least(a, floor) {
            histogram_value(a, floor, scan.histogram);
            scan.push(k);
        }
        k += 1;
    }
    if rest.iter().any(|&v| v >= floor) {
        histogram_value(rest, floor, scan.histogram);
        scan.push(k);
    }
}

impl Source for Pair<'_> {
    fn scan_row(&self, y: usize, floor: u8, scan: &mut Scan<'_>) {
        if let (Some(a), Some(b)) = (self.on.row(y as u32), self.off.row(y as u32)) {
            scan_diff_row(a, b, floor, scan);
        }
    }
    #[inline]
    fn value(&self, x: usize, y: usize) -> u8 {
        match (self.on.row(y as u32), self.off.row(y as u32)) {
            (Some(a), Some(b)) => match (a.get(x), b.get(x)) {
                (Some(&p), Some(&q)) => p.saturating_sub(q),
                _ => 0,
            },
            _ => 0,
        }
    }
    fn weight_offset(&self) -> u8 {
        self.offset
    }
}

#[derive(Clone, Copy)]
struct Single<'a> {
    image: ImageView<'a, u8>,
    background: u8,
}

impl Source for Single<'_> {
    fn scan_row(&self, y: usize, floor: u8, scan: &mut Scan<'_>) {
        if let Some(a) = self.image.row(y as u32) {
            scan_value_row(a, floor, scan);
        }
    }
    #[inline]
    fn value(&self, x: usize, y: usize) -> u8 {
        self.image
            .row(y as u32)
            .and_then(|r| r.get(x))
            .copied()
            .unwrap_or(0)
    }
    fn weight_offset(&self) -> u8 {
        self.background
    }
}

fn check_grey(image: &ImageView<'_, u8>) -> Result<(), LedError> {
    if image.channels() != 1 {
        return Err(LedError::NotGrey {
            channels: image.channels(),
        });
    }
    let (width, height) = image.size();
    if width == 0 || height == 0 {
        return Err(LedError::EmptyImage { width, height });
    }
    if u64::from(width) * u64::from(height) > 1 << 31 {
        return Err(LedError::TooLarge { width, height });
    }
    Ok(())
}

impl LedDetector {
    /// A detector with `config` (validated). Buffers are sized on the first frame.
    ///
    /// # Errors
    /// [`LedError::InvalidConfig`] from [`Config::validate`].
    pub fn new(config: Config) -> Result<Self, LedError> {
        config.validate()?;
        let cap = config.max_regions as usize;
        Ok(Self {
            config,
            labels: Vec::new(),
            base: 0,
            histogram: [0; 256],
            candidates: Vec::new(),
            stack: Vec::new(),
            regions: Vec::with_capacity(cap),
            out: Detections {
                blobs: Vec::with_capacity(cap),
                rejected: Vec::with_capacity(cap),
                merged: Vec::with_capacity(cap),
                diagnostics: Diagnostics::default(),
            },
            size: (0, 0),
            spots: Vec::with_capacity(cap),
            previous_spots: Vec::with_capacity(cap),
            neighbours: Vec::with_capacity(cap),
        })
    }

    /// The settings.
    pub fn config(&self) -> &Config {
        &self.config
    }

    /// The result of the last call (empty before the first).
    pub fn last(&self) -> &Detections {
        &self.out
    }

    /// Differential detection on an LEDs-on and an LEDs-off grey image of the same size:
    /// the LEDs are what is brighter in `on` than in `off` (`on - off`, saturating, so
    /// anything present in both, such as a glint or the sun on a rock, cancels).
    ///
    /// # Errors
    /// [`LedError::SizeMismatch`] if the sizes differ, [`LedError::NotGrey`] unless both have
    /// one channel, [`LedError::EmptyImage`] for an image without pixels.
    pub fn detect_differential(
        &mut self,
        on: &ImageView<'_, u8>,
        off: &ImageView<'_, u8>,
    ) -> Result<&Detections, LedError> {
        if on.size() != off.size() {
            return Err(LedError::SizeMismatch {
                on: on.size(),
                off: off.size(),
            });
        }
        check_grey(on)?;
        check_grey(off)?;
        let source = Pair {
            on: *on,
            off: *off,
            offset: self.config.diff_offset_dn,
        };
        self.run(&source, on.size())
    }

    /// IR-blob detection on one image from an IR-filtered camera (the dock mission): the LEDs
    /// are the bright spots; threshold from the histogram as for the differential detector,
    /// centroids weighted by the intensity minus [`Config::ir_background_dn`] (or binary, per
    /// [`Config::weighting`]).
    ///
    /// # Errors
    /// [`LedError::NotGrey`] unless the image has one channel, [`LedError::EmptyImage`] for an
    /// image without pixels.
    pub fn detect_ir(&mut self, image: &ImageView<'_, u8>) -> Result<&Detections, LedError> {
        check_grey(image)?;
        let source = Single {
            image: *image,
            background: self.config.ir_background_dn,
        };
        self.run(&source, image.size())
    }

    /// Sizes the buffers for a `width x height` image; allocates only when the size changes.
    fn prepare(&mut self, width: usize, height: usize) {
        let n = width * height;
        let chunks = height * width.div_ceil(CHUNK);
        if self.size != (width, height) {
            self.size = (width, height);
            self.labels.clear();
            self.labels.resize(n, 0);
            self.base = 0;
            self.stack = Vec::with_capacity(n);
            self.candidates = Vec::with_capacity(chunks);
        }
        // Each frame takes `max_regions + 1` labels; when they run out (after 65536 frames at
        // the largest cap) the label image is cleared once and numbering starts again.
        let span = self.config.max_regions + 1;
        match self.base.checked_add(span) {
            Some(next) if next.checked_add(span).is_some() && self.base > 0 => self.base = next,
            _ => {
                self.labels.fill(0);
                self.base = 1;
            }
        }
        self.histogram = [0; 256];
        self.candidates.clear();
        self.stack.clear();
        self.regions.clear();
        self.out.blobs.clear();
        self.out.rejected.clear();
        self.out.merged.clear();
        self.out.diagnostics = Diagnostics::default();
    }

    fn run<S: Source>(&mut self, source: &S, size: (u32, u32)) -> Result<&Detections, LedError> {
        let (width, height) = (size.0 as usize, size.1 as usize);
        self.prepare(width, height);
        let floor = self.config.min_threshold;
        let chunks_per_row = width.div_ceil(CHUNK) as u32;

        // 1. Fused pass.
        {
            let mut scan = Scan {
                histogram: &mut self.histogram,
                candidates: &mut self.candidates,
                base: 0,
            };
            for y in 0..height {
                scan.base = y as u32 * chunks_per_row;
                source.scan_row(y, floor, &mut scan);
            }
        }

        // 2. Threshold from the cumulative histogram, from the top.
        let budget = self.config.pixel_budget();
        let mut above = 0u64;
        let mut above_floor = 0u64;
        let mut chosen: Option<u8> = None;
        for level in (usize::from(floor)..256).rev() {
            let count = u64::from(self.histogram.get(level).copied().unwrap_or(0));
            above_floor += count;
            if chosen.is_none() {
                if above + count > budget {
                    // `level` would let too many pixels in: the threshold is one above it
                    // (or 255 when the top level alone exceeds the budget).
                    chosen = Some((level + 1).min(255) as u8);
                } else {
                    above += count;
                }
            }
        }
        let histogram_threshold = match (chosen, above_floor) {
            (_, 0) => None,
            (Some(t), _) => Some(t),
            (None, _) => Some(floor),
        };
        let threshold = histogram_threshold.unwrap_or(floor).max(floor);
        let pixels_above_threshold: u64 = self
            .histogram
            .iter()
            .skip(usize::from(threshold))
            .map(|&c| u64::from(c))
            .sum();
        let diag = &mut self.out.diagnostics;
        diag.threshold = threshold;
        diag.histogram_threshold = histogram_threshold;
        diag.pixels_above_floor = above_floor.min(u64::from(u32::MAX)) as u32;
        diag.pixels_above_threshold = pixels_above_threshold.min(u64::from(u32::MAX)) as u32;

        // 3. Sparse labelling of the candidate chunks.
        if pixels_above_threshold > 0 {
            self.label(source, width, height, threshold);
        }

        // 4. Tests and centroids.
        self.classify(source, width, height, threshold);
        Ok(&self.out)
    }

    fn label<S: Source>(&mut self, source: &S, width: usize, height: usize, threshold: u8) {
        let chunks_per_row = width.div_ceil(CHUNK);
        let base = self.base;
        let max_regions = self.config.max_regions as usize;
        for ci in 0..self.candidates.len() {
            let Some(&c) = self.candidates.get(ci) else {
                break;
            };
            let c = c as usize;
            let y = c / chunks_per_row;
            let x0 = (c % chunks_per_row) * CHUNK;
            let x1 = (x0 + CHUNK).min(width);
            for x in x0..x1 {
                let idx = y * width + x;
                if self.labels.get(idx).is_some_and(|&l| l >= base)
                    || source.value(x, y) < threshold
                {
                    continue;
                }
                let index = self.regions.len().min(max_regions);
                let region = self.flood(source, width, height, threshold, x, y, index as u32);
                self.out.diagnostics.regions_found += 1;
                if index < max_regions {
                    self.regions.push(region);
                } else {
                    self.out.diagnostics.regions_dropped += 1;
                }
            }
        }
    }

    /// 8-connected flood fill from the unvisited foreground pixel `(x, y)`, labelling the
    /// region's pixels `base + index`.
    fn flood<S: Source>(
        &mut self,
        source: &S,
        width: usize,
        height: usize,
        threshold: u8,
        x: usize,
        y: usize,
        index: u32,
    ) -> Region {
        let base = self.base;
        let stamp = base + index;
        let mut region = Region {
            x0: x as u32,
            y0: y as u32,
            x1: x as u32,
            y1: y as u32,
            count: 0,
            peak: 0,
        };
        self.stack.clear();
        if let Some(l) = self.labels.get_mut(y * width + x) {
            *l = stamp;
        }
        self.stack.push((y * width + x) as u32);
        while let Some(idx) = self.stack.pop() {
            let idx = idx as usize;
            let (px, py) = (idx % width, idx / width);
            let value = source.value(px, py);
            region.count += 1;
            region.peak = region.peak.max(value);
            region.x0 = region.x0.min(px as u32);
            region.x1 = region.x1.max(px as u32);
            region.y0 = region.y0.min(py as u32);
            region.y1 = region.y1.max(py as u32);
            let ny0 = py.saturating_sub(1);
            let ny1 = (py + 1).min(height - 1);
            let nx0 = px.saturating_sub(1);
            let nx1 = (px + 1).min(width - 1);
            for ny in ny0..=ny1 {
                for nx in nx0..=nx1 {
                    let n = ny * width + nx;
                    let Some(l) = self.labels.get_mut(n) else {
                        continue;
                    };
                    if *l >= base || source.value(nx, ny) < threshold {
                        continue;
                    }
                    *l = stamp;
                    // Each pixel is pushed at most once per frame and the capacity is the
                    // pixel count, so this never reallocates.
                    if self.stack.len() < self.stack.capacity() {
                        self.stack.push(n as u32);
                    }
                }
            }
        }
        region
    }

    /// Removes the tails of neighbouring spots from each spot's centroid. A neighbour's pixels
    /// above the threshold are left out of a window already, but its tails below it are not:
    /// they pull the centroid toward it by up to a third of a pixel on the lander at 4 px
    /// spacing. Each neighbour that reaches a spot's window is modelled as a Gaussian of its
    /// signal and spread and subtracted from the weights there; two passes, each with the
    /// other spots' centroids of the pass before.
    fn deblend<S: Source>(&mut self, source: &S, width: usize, spots: &mut [WindowedSpot]) {
        let base = self.base;
        let offset = source.weight_offset();
        let mut previous = std::mem::take(&mut self.previous_spots);
        let mut neighbours = std::mem::take(&mut self.neighbours);
        for _ in 0..2 {
            previous.clear();
            previous.extend_from_slice(spots);
            for spot in spots.iter_mut() {
                neighbours.clear();
                neighbours.extend(
                    previous
                        .iter()
                        .enumerate()
                        .filter(|(_, n)| n.own != spot.own && n.reaches(&spot.window))
                        .map(|(k, _)| k),
                );
                if neighbours.is_empty() {
                    continue;
                }
                let w = &spot.window;
                let (mut s, mut sx, mut sy) = (0.0f64, 0.0f64, 0.0f64);
                for y in w.y0..=w.y1 {
                    for x in w.x0..=w.x1 {
                        if self
                            .labels
                            .get(y * width + x)
                            .is_some_and(|&l| l >= base && l != spot.own)
                        {
                            continue;
                        }
                        let (xf, yf) = (x as f64, y as f64);
                        let tails: f64 = neighbours
                            .iter()
                            .filter_map(|&k| previous.get(k))
                            .map(|n| n.model(xf, yf))
                            .sum();
                        let v = f64::from(source.value(x, y).saturating_sub(offset));
                        let weight = (v - tails).max(0.0);
                        s += weight;
                        sx += weight * xf;
                        sy += weight * yf;
                    }
                }
                if s > 0.0 {
                    spot.centroid = [sx / s, sy / s];
                }
            }
        }
        self.previous_spots = previous;
        self.neighbours = neighbours;
        for spot in spots.iter() {
            match spot.out {
                SpotRef::Blob(i) => {
                    if let Some(b) = self.out.blobs.get_mut(i) {
                        b.centroid_px = spot.centroid;
                    }
                }
                SpotRef::Merged(i) => {
                    if let Some(m) = self.out.merged.get_mut(i) {
                        m.centroid_px = spot.centroid;
                    }
                }
            }
        }
    }

    fn classify<S: Source>(&mut self, source: &S, width: usize, height: usize, threshold: u8) {
        let c = self.config;
        let margin = c.centroid_margin_px as usize;
        let base = self.base;
        let mut spots = std::mem::take(&mut self.spots);
        spots.clear();
        for (index, region) in self.regions.iter().enumerate() {
            let own = base + index as u32;
            let bbox = region.bbox();
            let rejected = |reason| RejectedRegion {
                bbox,
                pixel_count: region.count,
                peak: region.peak,
                reason,
            };
            let reason = if region.count < c.min_pixels
                || (bbox.width < c.min_box_side_px && bbox.height < c.min_box_side_px)
            {
                Some(RejectReason::TooSmall)
            } else if bbox.width > c.max_box_side_px || bbox.height > c.max_box_side_px {
                Some(RejectReason::TooBig)
            } else if bbox.elongation() > c.max_elongation {
                Some(RejectReason::Elongated)
            } else {
                None
            };
            if let Some(reason) = reason {
                let d = &mut self.out.diagnostics;
                match reason {
                    RejectReason::TooSmall => d.rejected_too_small += 1,
                    RejectReason::TooBig => d.rejected_too_big += 1,
                    RejectReason::Elongated => d.rejected_elongated += 1,
                    RejectReason::NotRound { .. } => d.rejected_not_round += 1,
                }
                self.out.rejected.push(rejected(reason));
                continue;
            }
            // Enlarged box, clipped to the image.
            let window = Window {
                x0: (region.x0 as usize).saturating_sub(margin),
                y0: (region.y0 as usize).saturating_sub(margin),
                x1: (region.x1 as usize + margin).min(width - 1),
                y1: (region.y1 as usize + margin).min(height - 1),
            };
            let m = moments(source, &self.labels, width, base, own, &window, threshold);
            let elongation = m.elongation();
            let moments_px2 = m.central_px2();
            let centroid_px = m.centroid_px(&window, c.weighting);
            if elongation > c.max_moment_elongation {
                let split = if c.weighting == Weighting::Intensity {
                    split_two_peaks(
                        source,
                        &self.labels,
                        width,
                        base,
                        own,
                        &window,
                        &m,
                        c.split_min_dip,
                    )
                } else {
                    None
                };
                let merged_index = self.out.merged.len() as u32;
                spots.push(WindowedSpot::new(
                    SpotRef::Merged(merged_index as usize),
                    window,
                    own,
                    m.centroid_px(&window, Weighting::Intensity),
                    m.s,
                    moments_px2,
                ));
                self.out.merged.push(MergedBlob {
                    centroid_px: m.centroid_px(&window, Weighting::Intensity),
                    sum: m.s,
                    moments_px2,
                    elongation,
                    bbox,
                    pixel_count: region.count,
                    peak: region.peak,
                    split: split.is_some(),
                    crowded: m.crowded,
                });
                let Some(spots) = split else {
                    self.out.diagnostics.rejected_not_round += 1;
                    self.out
                        .rejected
                        .push(rejected(RejectReason::NotRound { elongation }));
                    continue;
                };
                self.out.diagnostics.split_pairs += 1;
                for spot in spots {
                    self.out.blobs.push(LedBlob {
                        centroid_px: spot.centroid_px,
                        elongation,
                        peak: spot.peak,
                        sum: (m.s as f64 * spot.weight).round() as u64,
                        pixel_count: region.count,
                        bbox,
                        crowded: m.crowded,
                        moments_px2: [spot.sigma2_px2, spot.sigma2_px2, 0.0],
                        split_from: Some(merged_index),
                    });
                }
                continue;
            }
            spots.push(WindowedSpot::new(
                SpotRef::Blob(self.out.blobs.len()),
                window,
                own,
                centroid_px,
                m.s,
                moments_px2,
            ));
            self.out.blobs.push(LedBlob {
                centroid_px,
                elongation,
                peak: region.peak,
                sum: m.weight_sum(c.weighting),
                pixel_count: region.count,
                bbox,
                crowded: m.crowded,
                moments_px2,
                split_from: None,
            });
        }
        if c.weighting == Weighting::Intensity && spots.len() > 1 {
            self.deblend(source, width, &mut spots);
        }
        self.spots = spots;
        self.out.blobs.sort_unstable_by(|a, b| {
            b.sum
                .cmp(&a.sum)
                .then(a.bbox.y.cmp(&b.bbox.y))
                .then(a.bbox.x.cmp(&b.bbox.x))
                .then(a.centroid_px[0].total_cmp(&b.centroid_px[0]))
        });
    }
}

/// Which output a [`WindowedSpot`] is.
#[derive(Debug, Clone, Copy)]
enum SpotRef {
    Blob(usize),
    Merged(usize),
}

/// A reported spot with what deblending needs: its window, label, centroid, signal and size.
#[derive(Debug, Clone, Copy)]
struct WindowedSpot {
    out: SpotRef,
    window: Window,
    own: u32,
    centroid: [f64; 2],
    sum: f64,
    /// Inverse covariance `[xx, yy, xy]` of a Gaussian with the spot's spread (its second
    /// moments less a pixel's 1/12 on each axis), px^-2: elliptical, because a spot of two
    /// merged LEDs is elongated along them, and its tails reach a neighbour on that line
    /// farther than a round model says.
    inv: [f64; 3],
    /// `1 / (2 pi sqrt(det C))` of that covariance.
    norm: f64,
    /// Square root of its largest eigenvalue, px.
    sigma_max: f64,
}

impl WindowedSpot {
    fn new(
        out: SpotRef,
        window: Window,
        own: u32,
        centroid: [f64; 2],
        sum: u64,
        moments: [f64; 3],
    ) -> Self {
        // The covariance's eigenvalues, each kept at 0.09 px^2 or more (a spot is never
        // sharper than that after the optics), then the matrix rebuilt from them.
        let (a, b, c) = (moments[0] - 1.0 / 12.0, moments[1] - 1.0 / 12.0, moments[2]);
        let half_trace = 0.5 * (a + b);
        let disc = (0.25 * (a - b) * (a - b) + c * c).sqrt();
        let (l1, l2) = ((half_trace + disc).max(0.09), (half_trace - disc).max(0.09));
        // Eigenvector of l1: (c, l1 - a), or an axis when the matrix is diagonal.
        let (ex, ey) = if c.abs() > 1e-12 {
            let (x, y) = (c, half_trace + disc - a);
            let n = x.hypot(y);
            (x / n, y / n)
        } else if a >= b {
            (1.0, 0.0)
        } else {
            (0.0, 1.0)
        };
        // C^-1 = e e^T / l1 + e' e'^T / l2 with e' = (-ey, ex).
        let inv = [
            ex * ex / l1 + ey * ey / l2,
            ey * ey / l1 + ex * ex / l2,
            ex * ey / l1 - ex * ey / l2,
        ];
        Self {
            out,
            window,
            own,
            centroid,
            sum: sum as f64,
            inv,
            norm: 1.0 / (std::f64::consts::TAU * (l1 * l2).sqrt()),
            sigma_max: l1.sqrt(),
        }
    }

    /// The spot's modelled weight at pixel `(x, y)`: a Gaussian of its signal and spread.
    fn model(&self, x: f64, y: f64) -> f64 {
        let (dx, dy) = (x - self.centroid[0], y - self.centroid[1]);
        let [ixx, iyy, ixy] = self.inv;
        let q = ixx * dx * dx + iyy * dy * dy + 2.0 * ixy * dx * dy;
        self.sum * self.norm * (-0.5 * q).exp()
    }

    /// Whether its 4-sigma disc reaches `window`.
    fn reaches(&self, window: &Window) -> bool {
        let r = 4.0 * self.sigma_max;
        self.centroid[0] + r >= window.x0 as f64
            && self.centroid[0] - r <= window.x1 as f64
            && self.centroid[1] + r >= window.y0 as f64
            && self.centroid[1] - r <= window.y1 as f64
    }
}

/// A region's box enlarged by the centroid margin, clipped to the image (inclusive).
#[derive(Debug, Clone, Copy)]
struct Window {
    x0: usize,
    y0: usize,
    x1: usize,
    y1: usize,
}

/// Integer moments of a window about its corner: exact, independent of the summation order,
/// and small enough for u64 (box sides <= 4096 + 2 * 64 px, weights <= 255).
#[derive(Debug, Clone, Copy, Default)]
struct Moments {
    /// Intensity weights: sum, first and second moments.
    s: u64,
    sx: u64,
    sy: u64,
    sxx: u64,
    syy: u64,
    sxy: u64,
    /// Binary weights (at or above the threshold): count and first moments.
    nb: u64,
    bx: u64,
    by: u64,
    /// Another region's pixels lay in the window.
    crowded: bool,
}

impl Moments {
    /// Central second moments `[xx, yy, xy]` of the intensity weights, px^2 (0 without weight).
    fn central_px2(&self) -> [f64; 3] {
        if self.s == 0 {
            return [0.0; 3];
        }
        let sf = self.s as f64;
        let (mx, my) = (self.sx as f64 / sf, self.sy as f64 / sf);
        [
            self.sxx as f64 / sf - mx * mx,
            self.syy as f64 / sf - my * my,
            self.sxy as f64 / sf - mx * my,
        ]
    }

    /// The shape always uses the intensity weights, which see the spot's round blur; binary
    /// weights only change the centroid.
    fn elongation(&self) -> f64 {
        if self.s == 0 {
            return 1.0;
        }
        let [cxx, cyy, cxy] = self.central_px2();
        moment_elongation(cxx, cyy, cxy)
    }

    fn weight_sum(&self, weighting: Weighting) -> u64 {
        match weighting {
            Weighting::Binary => self.nb,
            _ => self.s,
        }
    }

    fn centroid_px(&self, window: &Window, weighting: Weighting) -> [f64; 2] {
        let (sum, mx, my) = match weighting {
            Weighting::Binary => (self.nb, self.bx, self.by),
            _ => (self.s, self.sx, self.sy),
        };
        let (mx, my) = if sum == 0 {
            // Only possible when the weight offset is above every pixel of the region;
            // fall back to the box centre rather than divide by zero.
            (
                0.5 * (window.x1 - window.x0) as f64,
                0.5 * (window.y1 - window.y0) as f64,
            )
        } else {
            (mx as f64 / sum as f64, my as f64 / sum as f64)
        };
        [window.x0 as f64 + mx, window.y0 as f64 + my]
    }
}

/// The moments of region `own`'s window; pixels of another region of this frame (label at or
/// above `base`, not `own`) are left out.
fn moments<S: Source>(
    source: &S,
    labels: &[u32],
    width: usize,
    base: u32,
    own: u32,
    window: &Window,
    threshold: u8,
) -> Moments {
    let offset = source.weight_offset();
    let mut m = Moments::default();
    for y in window.y0..=window.y1 {
        for x in window.x0..=window.x1 {
            if labels
                .get(y * width + x)
                .is_some_and(|&l| l >= base && l != own)
            {
                m.crowded = true;
                continue;
            }
            let v = source.value(x, y);
            let w = u64::from(v.saturating_sub(offset));
            let b = u64::from(v >= threshold);
            let (dx, dy) = ((x - window.x0) as u64, (y - window.y0) as u64);
            m.s += w;
            m.sx += w * dx;
            m.sy += w * dy;
            m.sxx += w * dx * dx;
            m.syy += w * dy * dy;
            m.sxy += w * dx * dy;
            m.nb += b;
            m.bx += b * dx;
            m.by += b * dy;
        }
    }
    m
}

/// One of the two spots of a split region.
#[derive(Debug, Clone, Copy)]
struct Spot {
    centroid_px: [f64; 2],
    /// Its share of the region's intensity weights.
    weight: f64,
    /// Its peak value.
    peak: u8,
    /// The spot's own variance per axis (the region's smaller principal moment), px^2.
    sigma2_px2: f64,
}

/// Splits a not-round region into two spots when it has two peaks with a saddle between
/// them at least `min_dip` of the lower peak (and 4 grey levels) below it.
///
/// The positions come from the moments, not from cutting the pixels: for two spots of the
/// same round shape (variance `s2` per axis) with shares `w1 + w2 = 1` and centres `d`
/// apart along `e`, the mixture's covariance is `s2 I + w1 w2 d^2 e e^T`. So `e` is the
/// principal axis, `s2` the smaller principal moment, `d = sqrt((l_max - l_min) / (w1 w2))`,
/// and the centres are `m + w2 d e` and `m - w1 d e` about the region's centroid `m`: exact
/// for overlapping Gaussian spots, where a cut between the peaks would pull both centres
/// toward each other by the other spot's tail. The shares are the weights on either side of
/// the line through the saddle, across `e`.
fn split_two_peaks<S: Source>(
    source: &S,
    labels: &[u32],
    width: usize,
    base: u32,
    own: u32,
    window: &Window,
    m: &Moments,
    min_dip: f64,
) -> Option<[Spot; 2]> {
    if min_dip >= 1.0 || m.s == 0 {
        return None;
    }
    let is_own = |x: usize, y: usize| labels.get(y * width + x) == Some(&own);
    // The two highest local maxima of the region (plateaus counted once: a pixel must exceed
    // its neighbours before it in raster order and equal or exceed those after).
    let mut peaks: [Option<(u8, usize, usize)>; 2] = [None, None];
    for y in window.y0..=window.y1 {
        for x in window.x0..=window.x1 {
            if !is_own(x, y) {
                continue;
            }
            let v = source.value(x, y);
            let mut is_max = true;
            for (dx, dy) in [
                (-1i64, -1i64),
                (0, -1),
                (1, -1),
                (-1, 0),
                (1, 0),
                (-1, 1),
                (0, 1),
                (1, 1),
            ] {
                let (nx, ny) = (x as i64 + dx, y as i64 + dy);
                if nx < 0 || ny < 0 {
                    continue;
                }
                let n = source.value(nx as usize, ny as usize);
                let before = dy < 0 || (dy == 0 && dx < 0);
                if n > v || (before && n == v) {
                    is_max = false;
                    break;
                }
            }
            if !is_max {
                continue;
            }
            let cand = (v, x, y);
            match peaks {
                [None, _] => peaks[0] = Some(cand),
                [Some(a), None] => {
                    peaks = if v > a.0 {
                        [Some(cand), Some(a)]
                    } else {
                        [Some(a), Some(cand)]
                    }
                }
                [Some(a), Some(b)] => {
                    if v > a.0 {
                        peaks = [Some(cand), Some(a)];
                    } else if v > b.0 {
                        peaks[1] = Some(cand);
                    }
                }
            }
        }
    }
    let [Some(p1), Some(p2)] = peaks else {
        return None;
    };
    let (dxp, dyp) = (p1.1 as f64 - p2.1 as f64, p1.2 as f64 - p2.2 as f64);
    let gap = dxp.hypot(dyp);
    if gap < 1.9 {
        return None; // neighbouring pixels: one spot's plateau, not two spots
    }
    // The saddle: the lowest value on the segment between the peaks.
    let steps = (2.0 * gap).ceil() as usize;
    let mut saddle = (u8::MAX, p1.1 as f64, p1.2 as f64);
    for k in 1..steps {
        let t = k as f64 / steps as f64;
        let (x, y) = (p2.1 as f64 + t * dxp, p2.2 as f64 + t * dyp);
        let v = source.value(x.round() as usize, y.round() as usize);
        if v < saddle.0 {
            saddle = (v, x, y);
        }
    }
    let low = f64::from(p1.0.min(p2.0));
    let dip = low - f64::from(saddle.0);
    if dip < 4.0 || dip < min_dip * low {
        return None;
    }
    // Principal axis of the moments, oriented from peak 2 to peak 1.
    let [cxx, cyy, cxy] = m.central_px2();
    let half_trace = 0.5 * (cxx + cyy);
    let r = (0.25 * (cxx - cyy) * (cxx - cyy) + cxy * cxy).sqrt();
    let (l_max, l_min) = (half_trace + r, (half_trace - r).max(0.0));
    let angle = 0.5 * (2.0 * cxy).atan2(cxx - cyy);
    let (mut ex, mut ey) = (angle.cos(), angle.sin());
    if ex * dxp + ey * dyp < 0.0 {
        (ex, ey) = (-ex, -ey);
    }
    // Shares: the weights on peak 1's side of the line through the saddle across e.
    let offset = source.weight_offset();
    let (mut w1, mut total) = (0.0f64, 0.0f64);
    for y in window.y0..=window.y1 {
        for x in window.x0..=window.x1 {
            if labels
                .get(y * width + x)
                .is_some_and(|&l| l >= base && l != own)
            {
                continue; // another region's pixels, as in `moments`
            }
            let w = f64::from(source.value(x, y).saturating_sub(offset));
            total += w;
            if (x as f64 - saddle.1) * ex + (y as f64 - saddle.2) * ey > 0.0 {
                w1 += w;
            }
        }
    }
    if total <= 0.0 {
        return None;
    }
    let w1 = (w1 / total).clamp(0.05, 0.95);
    let w2 = 1.0 - w1;
    let d = ((l_max - l_min).max(0.0) / (w1 * w2)).sqrt();
    // A separation far from the peaks' own gap is not two round spots.
    if !(d > 0.5 * gap && d < 2.0 * gap + 1.0) {
        return None;
    }
    let c = m.centroid_px(window, Weighting::Intensity);
    let start = [
        [c[0] + w2 * d * ex, c[1] + w2 * d * ey],
        [c[0] - w1 * d * ex, c[1] - w1 * d * ey],
    ];
    let sigma2 = (l_min - 1.0 / 12.0).max(0.09);
    let fit = fit_two_spots(
        source,
        labels,
        width,
        base,
        own,
        window,
        start,
        [w1, w2],
        sigma2,
    )?;
    let spot = |k: usize, peak: u8| Spot {
        centroid_px: fit.centres[k],
        weight: fit.shares[k],
        peak,
        sigma2_px2: l_min,
    };
    Some([spot(0, p1.0), spot(1, p2.0)])
}

/// Two round Gaussian spots fitted to a window's values.
#[derive(Debug, Clone, Copy)]
struct TwoSpots {
    centres: [[f64; 2]; 2],
    shares: [f64; 2],
}

/// Gauss-Newton fit of two round Gaussian spots of variance `sigma2` (px^2, the split
/// region's spot size) plus a constant level to the window's values (other regions' pixels
/// left out), from the moment split `start`: the moments of overlapping spots are bent by
/// the weight offset and the window's edge by up to half a pixel, the fitted model is not.
/// `None` when the fit does not converge to two spots inside the window.
fn fit_two_spots<S: Source>(
    source: &S,
    labels: &[u32],
    width: usize,
    base: u32,
    own: u32,
    window: &Window,
    start: [[f64; 2]; 2],
    shares: [f64; 2],
    sigma2: f64,
) -> Option<TwoSpots> {
    use nalgebra::{SMatrix, SVector};
    let (w, h) = (window.x1 - window.x0 + 1, window.y1 - window.y0 + 1);
    // Pixels as (column, row) offsets in the window and value.
    let mut pixels = Vec::with_capacity(w * h);
    for y in window.y0..=window.y1 {
        for x in window.x0..=window.x1 {
            if labels
                .get(y * width + x)
                .is_some_and(|&l| l >= base && l != own)
            {
                continue;
            }
            pixels.push((x - window.x0, y - window.y0, f64::from(source.value(x, y))));
        }
    }
    let peak = pixels.iter().map(|p| p.2).fold(0.0, f64::max);
    // A round Gaussian is separable: per spot, one exponential per column and one per row
    // of the window instead of one per pixel.
    let mut gx = vec![[0.0; 2]; w];
    let mut gy = vec![[0.0; 2]; h];
    // Parameters: amplitude, x, y of each spot, then the level.
    let mut p = SVector::<f64, 7>::from_column_slice(&[
        peak * shares[0] * 1.5,
        start[0][0],
        start[0][1],
        peak * shares[1] * 1.5,
        start[1][0],
        start[1][1],
        0.0,
    ]);
    let inv = 1.0 / (2.0 * sigma2);
    for _ in 0..12 {
        for k in 0..2 {
            for (i, g) in gx.iter_mut().enumerate() {
                let d = (window.x0 + i) as f64 - p[3 * k + 1];
                g[k] = (-d * d * inv).exp();
            }
            for (i, g) in gy.iter_mut().enumerate() {
                let d = (window.y0 + i) as f64 - p[3 * k + 2];
                g[k] = (-d * d * inv).exp();
            }
        }
        let mut jtj = SMatrix::<f64, 7, 7>::zeros();
        let mut jtr = SVector::<f64, 7>::zeros();
        for &(xi, yi, v) in &pixels {
            let (x, y) = ((window.x0 + xi) as f64, (window.y0 + yi) as f64);
            let mut j = SVector::<f64, 7>::zeros();
            let mut model = p[6];
            for k in 0..2 {
                let (a, cx, cy) = (p[3 * k], p[3 * k + 1], p[3 * k + 2]);
                let (dx, dy) = (x - cx, y - cy);
                let g = gx[xi][k] * gy[yi][k];
                model += a * g;
                j[3 * k] = g;
                j[3 * k + 1] = a * g * dx * 2.0 * inv;
                j[3 * k + 2] = a * g * dy * 2.0 * inv;
            }
            j[6] = 1.0;
            let r = v - model;
            // The upper triangle only; the lower is filled once per iteration.
            for a in 0..7 {
                for b in a..7 {
                    jtj[(a, b)] += j[a] * j[b];
                }
            }
            jtr += j * r;
        }
        jtj.fill_lower_triangle_with_upper_triangle();
        let step = jtj.cholesky()?.solve(&jtr);
        p += step;
        if !p.iter().all(|v| v.is_finite()) {
            return None;
        }
        if step.fixed_rows::<2>(1).norm() < 1e-4 && step.fixed_rows::<2>(4).norm() < 1e-4 {
            break;
        }
    }
    let inside = |x: f64, y: f64| {
        x >= window.x0 as f64
            && x <= window.x1 as f64
            && y >= window.y0 as f64
            && y <= window.y1 as f64
    };
    let (a1, a2) = (p[0], p[3]);
    if !(a1 > 0.0 && a2 > 0.0 && inside(p[1], p[2]) && inside(p[4], p[5])) {
        return None;
    }
    Some(TwoSpots {
        centres: [[p[1], p[2]], [p[4], p[5]]],
        shares: [a1 / (a1 + a2), a2 / (a1 + a2)],
    })
}
