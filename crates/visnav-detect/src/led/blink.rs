//! Identifying LEDs by blinking codes.
//!
//! Beyond the paper: instead of telling the rover's LEDs apart by the geometry of the line, the
//! marker board blinks each LED with its own on/off code over a few frames, and the lander
//! identifies every blob by the frames it is lit in.
//!
//! **Codes.** Bit `k` of an LED's code says whether it is lit in frame `k`. A code set uses
//! codes that are never all-off (the LED would never be seen) and never all-on (that is what a
//! glint, a reflection or a lamp in the scene looks like: lit in every frame). The default set
//! for three LEDs, [`BlinkCodeSet::three_leds`], is the three weight-2 codes over three frames:
//!
//! | LED | frame 0 | frame 1 | frame 2 | code |
//! |-----|---------|---------|---------|------|
//! | 0 (back)   | on  | on  | off | `0b011` |
//! | 1 (middle) | on  | off | on  | `0b101` |
//! | 2 (front)  | off | on  | on  | `0b110` |
//!
//! Every LED is seen twice (two centroids to average), every frame lights two LEDs, and any two
//! codes differ in two frames, so one lost detection can never turn one LED's code into
//! another's: it is reported, not misread. No all-off reference frame is needed, because the
//! glint test is "lit in all frames" rather than a difference against a dark image.
//!
//! **Frames needed.** The Nanokhod micro-rover's marker design needed five images to identify
//! its four markers. This scheme needs three images for our three LEDs (and would need four
//! for four markers) ([`BlinkCodeSet::minimal`]: the constant-weight codes
//! of weight `ceil(N/2)` over the fewest frames `N` that have enough of them; 6 codes in 4
//! frames, 10 in 5).
//!
//! **Identification.** [`identify`] links blobs across the frames into tracks (greedily, nearest
//! first, within [`BlinkIdConfig::match_radius_px`] of a track's mean centroid; at most one blob
//! per track per frame), reads each track's code, and sorts the tracks into identified LEDs,
//! glints (lit in every frame and not moving), merged blobs (a track whose code is the union of
//! two or more LEDs' codes: LEDs too close to be resolved), ambiguous LEDs (two tracks with the
//! same code) and unexplained tracks. A track that misses frames is still assigned when exactly
//! one unidentified LED's code explains it; the LED is then marked incomplete. LEDs with no
//! track are listed as missing. Pure logic; no input makes it panic.
//!
//! **Driving the board.** This module knows nothing of the marker board. The board's pattern
//! for frame `k` is `visnav_io::markerboard::Pattern::on_ring(ring, codes.lit(k))`:
//! [`BlinkCodeSet::lit`] gives the lit flags of the first LEDs (LED `i` at the board's marker
//! position `i`; the board has three).
//!
//! ```
//! use visnav_detect::led::blink::{BlinkCodeSet, BlinkIdConfig, identify};
//! let codes = BlinkCodeSet::three_leds();
//! assert_eq!(codes.lit::<3>(0), [true, true, false]);
//! // Three LEDs at their pixels, each seen in the frames its code lights it.
//! let leds = [[100.0, 200.0], [140.0, 205.0], [260.0, 215.0]];
//! let frames: Vec<Vec<[f64; 2]>> = (0..codes.frames())
//!     .map(|k| (0..3).filter(|&l| codes.is_lit(l, k)).map(|l| leds[l]).collect())
//!     .collect();
//! let id = identify(&codes, &frames, &BlinkIdConfig::default())?;
//! assert!(id.all_identified());
//! assert_eq!(id.centroid(2), Some(leds[2]));
//! # Ok::<(), visnav_detect::led::LedError>(())
//! ```

use super::LedError;

/// The most frames a code set may use.
pub const MAX_BLINK_FRAMES: usize = 16;

/// One on/off code per LED over a fixed number of frames (bit `k`: lit in frame `k`).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct BlinkCodeSet {
    frames: usize,
    codes: Vec<u16>,
}

impl BlinkCodeSet {
    /// A code set over `frames` frames (2..=16). The codes must be distinct, use only the
    /// `frames` low bits, and be neither all-off nor all-on.
    pub fn new(frames: usize, codes: Vec<u16>) -> Result<BlinkCodeSet, LedError> {
        if !(2..=MAX_BLINK_FRAMES).contains(&frames) {
            return Err(LedError::BlinkFrameCount {
                frames,
                max: MAX_BLINK_FRAMES,
            });
        }
        if codes.is_empty() {
            return Err(LedError::NoBlinkCodes);
        }
        let all = all_frames(frames);
        for (i, &c) in codes.iter().enumerate() {
            if c == 0 || c & !all != 0 || c == all {
                return Err(LedError::InvalidBlinkCode { code: c, frames });
            }
            if codes.iter().take(i).any(|&d| d == c) {
                return Err(LedError::DuplicateBlinkCode { code: c });
            }
        }
        Ok(BlinkCodeSet { frames, codes })
    }

    /// The default for the rover's three LEDs: `0b011`, `0b101`, `0b110` over three frames
    /// (the same as `minimal(3)`).
    pub fn three_leds() -> BlinkCodeSet {
        BlinkCodeSet {
            frames: 3,
            codes: vec![0b011, 0b101, 0b110],
        }
    }

    /// The shortest constant-weight code set for `leds` LEDs: the fewest frames `N` (at least
    /// 2) with `C(N, ceil(N/2)) >= leds` codes of weight `ceil(N/2)`, taken in increasing order.
    /// Any two differ in at least two frames and none is all-on or all-off.
    pub fn minimal(leds: usize) -> Result<BlinkCodeSet, LedError> {
        for frames in 2..=MAX_BLINK_FRAMES {
            let weight = frames.div_ceil(2) as u32;
            let codes: Vec<u16> = (1..all_frames(frames))
                .filter(|c| c.count_ones() == weight)
                .take(leds)
                .collect();
            if codes.len() == leds {
                return BlinkCodeSet::new(frames, codes);
            }
        }
        Err(LedError::TooManyBlinkLeds {
            leds,
            max_frames: MAX_BLINK_FRAMES,
        })
    }

    /// The number of frames in one identification cycle.
    pub fn frames(&self) -> usize {
        self.frames
    }

    /// The codes, one per LED (bit `k`: lit in frame `k`).
    pub fn codes(&self) -> &[u16] {
        &self.codes
    }

    /// The number of LEDs.
    pub fn leds(&self) -> usize {
        self.codes.len()
    }

    /// Whether LED `led` is lit in frame `frame` (false for an index out of range).
    pub fn is_lit(&self, led: usize, frame: usize) -> bool {
        frame < self.frames && self.codes.get(led).is_some_and(|c| c & (1 << frame) != 0)
    }

    /// The smallest number of frames in which two codes differ (how many lost detections it
    /// takes to turn one LED into another: this minus one are always detected).
    pub fn min_distance(&self) -> u32 {
        let mut best = u32::MAX;
        for (i, a) in self.codes.iter().enumerate() {
            for b in self.codes.iter().skip(i + 1) {
                best = best.min((a ^ b).count_ones());
            }
        }
        best
    }

    /// Whether each of LEDs `0..N` is lit in frame `frame` (false for LEDs past the code set
    /// and for a frame out of range; LEDs past `N` are left out). With `N = 3` this is what the
    /// marker board takes: `visnav_io::markerboard::Pattern::on_ring(ring, codes.lit(frame))`.
    pub fn lit<const N: usize>(&self, frame: usize) -> [bool; N] {
        std::array::from_fn(|led| self.is_lit(led, frame))
    }
}

fn all_frames(frames: usize) -> u16 {
    ((1u32 << frames) - 1) as u16
}

/// Tolerances of [`identify`], with [`Default`] and a validating [`BlinkIdConfig::new`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BlinkIdConfig {
    /// How far, pixels, a blob may be from a track's mean centroid to join it (the image motion
    /// over one cycle plus centroid noise; less than half the LEDs' smallest image separation).
    pub match_radius_px: f64,
    /// How far, pixels, a track lit in every frame may wander and still be a static glint
    /// rather than merged LEDs.
    pub glint_tolerance_px: f64,
}

impl Default for BlinkIdConfig {
    fn default() -> Self {
        BlinkIdConfig {
            match_radius_px: 6.0,
            glint_tolerance_px: 1.0,
        }
    }
}

impl BlinkIdConfig {
    /// A config that [`validate`](Self::validate) accepts, or the first field that is wrong.
    pub fn new(config: BlinkIdConfig) -> Result<BlinkIdConfig, LedError> {
        config.validate()?;
        Ok(config)
    }

    /// Checks that both radii are non-negative (not NaN); the error names the field.
    pub fn validate(&self) -> Result<(), LedError> {
        for (field, value) in [
            ("match_radius_px", self.match_radius_px),
            ("glint_tolerance_px", self.glint_tolerance_px),
        ] {
            if value.is_nan() || value < 0.0 {
                return Err(LedError::InvalidConfig {
                    field,
                    value,
                    why: "must be non-negative",
                });
            }
        }
        Ok(())
    }
}

/// Blobs linked across the frames of one cycle.
#[derive(Debug, Clone, PartialEq)]
pub struct BlinkTrack {
    /// Bit `k`: a blob was seen in frame `k`.
    pub code: u16,
    /// The blob's centroid in each frame (pixels, OpenCV convention), `None` where unseen.
    pub per_frame: Vec<Option<[f64; 2]>>,
    /// The mean of the seen centroids.
    pub centroid: [f64; 2],
    /// The largest distance of a seen centroid from the mean, pixels.
    pub spread_px: f64,
}

/// An LED and the track that identifies it.
#[derive(Debug, Clone, PartialEq)]
pub struct IdentifiedLed {
    /// The LED's index in the code set.
    pub led: usize,
    /// Its blobs.
    pub track: BlinkTrack,
    /// False when the track missed frames in which the LED was lit (assigned because no other
    /// LED explains it).
    pub complete: bool,
}

/// A track explained as several LEDs imaged as one blob. `leds` lists every LED not found
/// elsewhere whose code fits inside the track's (with three weight-2 codes any two make up
/// all frames, so a third LED that is also missing is listed too).
#[derive(Debug, Clone, PartialEq)]
pub struct MergedBlob {
    /// The LEDs whose codes make up the track's code.
    pub leds: Vec<usize>,
    /// The track.
    pub track: BlinkTrack,
}

/// An LED whose code more than one track shows.
#[derive(Debug, Clone, PartialEq)]
pub struct AmbiguousLed {
    /// The LED.
    pub led: usize,
    /// The tracks that all show its code.
    pub tracks: Vec<BlinkTrack>,
}

/// What [`identify`] made of one cycle.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct BlinkIdentification {
    /// Per LED (indexed as the code set), its track, or `None`.
    pub leds: Vec<Option<IdentifiedLed>>,
    /// Tracks lit in every frame that do not move: reflections, lamps.
    pub glints: Vec<BlinkTrack>,
    /// Tracks that are several LEDs in one blob.
    pub merged: Vec<MergedBlob>,
    /// LEDs that several tracks claim (not assigned).
    pub ambiguous: Vec<AmbiguousLed>,
    /// Tracks that no LED, merge or glint explains.
    pub unexplained: Vec<BlinkTrack>,
    /// LEDs that are neither identified, merged nor ambiguous.
    pub missing: Vec<usize>,
}

impl BlinkIdentification {
    /// Whether every LED was identified with a complete track.
    pub fn all_identified(&self) -> bool {
        self.leds
            .iter()
            .all(|l| l.as_ref().is_some_and(|l| l.complete))
    }

    /// LED `led`'s mean centroid, if identified.
    pub fn centroid(&self, led: usize) -> Option<[f64; 2]> {
        self.leds.get(led)?.as_ref().map(|l| l.track.centroid)
    }
}

struct Building {
    per_frame: Vec<Option<[f64; 2]>>,
    sum: [f64; 2],
    count: usize,
}

impl Building {
    fn mean(&self) -> [f64; 2] {
        let n = self.count.max(1) as f64;
        [self.sum[0] / n, self.sum[1] / n]
    }

    fn finish(self) -> BlinkTrack {
        let centroid = self.mean();
        let mut code = 0u16;
        let mut spread_px = 0.0f64;
        for (k, p) in self.per_frame.iter().enumerate() {
            if let Some(p) = p {
                code |= 1 << k;
                spread_px = spread_px.max(distance(*p, centroid));
            }
        }
        BlinkTrack {
            code,
            per_frame: self.per_frame,
            centroid,
            spread_px,
        }
    }
}

fn distance(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

/// Links the blobs of one blink cycle (`frames[k]`: the blob centroids found in frame `k`,
/// pixels) into tracks and identifies the LEDs of `codes` among them; see the module docs.
pub fn identify<F: AsRef<[[f64; 2]]>>(
    codes: &BlinkCodeSet,
    frames: &[F],
    config: &BlinkIdConfig,
) -> Result<BlinkIdentification, LedError> {
    if frames.len() != codes.frames() {
        return Err(LedError::BlinkFrameMismatch {
            expected: codes.frames(),
            got: frames.len(),
        });
    }
    for (frame, blobs) in frames.iter().enumerate() {
        if let Some(index) = blobs
            .as_ref()
            .iter()
            .position(|p| !(p[0].is_finite() && p[1].is_finite()))
        {
            return Err(LedError::NonFiniteCentroid { frame, index });
        }
    }
    config.validate()?;

    // Link blobs into tracks, frame by frame, nearest pair first (ties by index: deterministic).
    let n_frames = codes.frames();
    let mut tracks: Vec<Building> = Vec::new();
    for (k, blobs) in frames.iter().enumerate() {
        let blobs = blobs.as_ref();
        let mut pairs: Vec<(f64, usize, usize)> = Vec::new();
        for (b, &p) in blobs.iter().enumerate() {
            for (t, track) in tracks.iter().enumerate() {
                let d = distance(p, track.mean());
                if d <= config.match_radius_px {
                    pairs.push((d, b, t));
                }
            }
        }
        pairs.sort_by(|x, y| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)).then(x.2.cmp(&y.2)));
        let mut blob_used = vec![false; blobs.len()];
        for (_, b, t) in pairs {
            let (Some(used), Some(track)) = (blob_used.get_mut(b), tracks.get_mut(t)) else {
                continue;
            };
            let Some(slot) = track.per_frame.get_mut(k) else {
                continue;
            };
            if *used || slot.is_some() {
                continue;
            }
            let Some(&p) = blobs.get(b) else { continue };
            *slot = Some(p);
            *used = true;
            track.sum[0] += p[0];
            track.sum[1] += p[1];
            track.count += 1;
        }
        for (&p, used) in blobs.iter().zip(blob_used) {
            if !used {
                let mut per_frame = vec![None; n_frames];
                if let Some(slot) = per_frame.get_mut(k) {
                    *slot = Some(p);
                }
                tracks.push(Building {
                    per_frame,
                    sum: p,
                    count: 1,
                });
            }
        }
    }
    let tracks: Vec<BlinkTrack> = tracks.into_iter().map(Building::finish).collect();
    Ok(classify(codes, tracks, config))
}

fn classify(
    codes: &BlinkCodeSet,
    tracks: Vec<BlinkTrack>,
    config: &BlinkIdConfig,
) -> BlinkIdentification {
    let all = all_frames(codes.frames());
    let n_leds = codes.leds();
    let mut out = BlinkIdentification {
        leds: vec![None; n_leds],
        ..Default::default()
    };
    let mut claimed = vec![false; n_leds];

    // Exact codes first.
    let mut rest = Vec::new();
    let mut exact: Vec<Vec<BlinkTrack>> = vec![Vec::new(); n_leds];
    for track in tracks {
        match codes.codes().iter().position(|&c| c == track.code) {
            Some(led) => {
                if let Some(list) = exact.get_mut(led) {
                    list.push(track);
                }
            }
            None => rest.push(track),
        }
    }
    for (led, mut list) in exact.into_iter().enumerate() {
        if list.is_empty() {
            continue;
        }
        if let Some(c) = claimed.get_mut(led) {
            *c = true;
        }
        if list.len() == 1 {
            if let (Some(track), Some(slot)) = (list.pop(), out.leds.get_mut(led)) {
                *slot = Some(IdentifiedLed {
                    led,
                    track,
                    complete: true,
                });
            }
        } else {
            out.ambiguous.push(AmbiguousLed { led, tracks: list });
        }
    }

    // Glints, then tracks with frames missing, then merges.
    let mut partial: Vec<Vec<BlinkTrack>> = vec![Vec::new(); n_leds];
    let mut leftover = Vec::new();
    for track in rest {
        if track.code == all && track.spread_px <= config.glint_tolerance_px {
            out.glints.push(track);
            continue;
        }
        let explains: Vec<usize> = (0..n_leds)
            .filter(|&l| {
                !claimed.get(l).copied().unwrap_or(true)
                    && codes.codes().get(l).is_some_and(|&c| track.code & !c == 0)
            })
            .collect();
        match explains.as_slice() {
            [led] => {
                if let Some(list) = partial.get_mut(*led) {
                    list.push(track);
                }
            }
            _ => leftover.push(track),
        }
    }
    for (led, mut list) in partial.into_iter().enumerate() {
        if list.len() == 1 {
            if let (Some(track), Some(slot)) = (list.pop(), out.leds.get_mut(led)) {
                *slot = Some(IdentifiedLed {
                    led,
                    track,
                    complete: false,
                });
                if let Some(c) = claimed.get_mut(led) {
                    *c = true;
                }
            }
        } else {
            leftover.append(&mut list);
        }
    }
    for track in leftover {
        let inside: Vec<usize> = (0..n_leds)
            .filter(|&l| {
                !claimed.get(l).copied().unwrap_or(true)
                    && codes.codes().get(l).is_some_and(|&c| c & !track.code == 0)
            })
            .collect();
        let union = inside
            .iter()
            .filter_map(|&l| codes.codes().get(l))
            .fold(0u16, |u, &c| u | c);
        if inside.len() >= 2 && union == track.code {
            for &l in &inside {
                if let Some(c) = claimed.get_mut(l) {
                    *c = true;
                }
            }
            out.merged.push(MergedBlob {
                leds: inside,
                track,
            });
        } else {
            // Includes a track lit in every frame that moves but that no unclaimed LEDs explain.
            out.unexplained.push(track);
        }
    }
    out.missing = (0..n_leds)
        .filter(|&l| !claimed.get(l).copied().unwrap_or(true))
        .collect();
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    const A: [f64; 2] = [100.0, 200.0];
    const B: [f64; 2] = [140.0, 205.0];
    const C: [f64; 2] = [260.0, 215.0];
    const GLINT: [f64; 2] = [400.0, 50.0];

    /// The blobs the default code set shows for LEDs at `leds` (None: not visible).
    fn frames(leds: [Option<[f64; 2]>; 3]) -> Vec<Vec<[f64; 2]>> {
        let codes = BlinkCodeSet::three_leds();
        (0..3)
            .map(|k| {
                (0..3)
                    .filter(|&l| codes.is_lit(l, k))
                    .filter_map(|l| leds[l])
                    .collect()
            })
            .collect()
    }

    #[test]
    fn code_sets_are_valid_and_minimal() {
        let three = BlinkCodeSet::three_leds();
        assert_eq!(BlinkCodeSet::minimal(3).unwrap(), three);
        assert_eq!(three.min_distance(), 2);
        // The lit flags the marker board's patterns are made of (LED i at position i).
        assert_eq!(three.lit::<3>(0), [true, true, false]);
        assert_eq!(three.lit::<3>(1), [true, false, true]);
        assert_eq!(three.lit::<3>(2), [false, true, true]);
        assert_eq!(three.lit::<4>(0), [true, true, false, false]);
        assert_eq!(three.lit::<2>(3), [false, false]);
        // Nanokhod needed five images for four markers; this scheme needs four.
        let four = BlinkCodeSet::minimal(4).unwrap();
        assert_eq!(four.frames(), 4);
        assert_eq!(four.min_distance(), 2);
        assert_eq!(BlinkCodeSet::minimal(1).unwrap().frames(), 2);
        assert_eq!(BlinkCodeSet::minimal(10).unwrap().frames(), 5);
        assert_eq!(
            BlinkCodeSet::minimal(20_000),
            Err(LedError::TooManyBlinkLeds {
                leds: 20_000,
                max_frames: 16
            })
        );
        for (code, frames) in [(0b111, 3), (0, 3), (0b1000, 3)] {
            assert_eq!(
                BlinkCodeSet::new(frames, vec![code]),
                Err(LedError::InvalidBlinkCode { code, frames })
            );
        }
        assert_eq!(
            BlinkCodeSet::new(3, vec![1, 1]),
            Err(LedError::DuplicateBlinkCode { code: 1 })
        );
        for frames in [1, 17] {
            assert_eq!(
                BlinkCodeSet::new(frames, vec![1]),
                Err(LedError::BlinkFrameCount { frames, max: 16 })
            );
        }
        assert_eq!(BlinkCodeSet::new(3, vec![]), Err(LedError::NoBlinkCodes));
    }

    #[test]
    fn identifies_three_leds_and_rejects_a_glint() {
        let mut f = frames([Some(A), Some(B), Some(C)]);
        for (k, blobs) in f.iter_mut().enumerate() {
            // A glint in every frame, with a little centroid noise; blobs in scrambled order.
            blobs.insert(0, [GLINT[0] + 0.1 * k as f64, GLINT[1]]);
            blobs.reverse();
        }
        let id = identify(&BlinkCodeSet::three_leds(), &f, &BlinkIdConfig::default()).unwrap();
        assert!(id.all_identified(), "{id:?}");
        assert_eq!(id.centroid(0), Some(A));
        assert_eq!(id.centroid(1), Some(B));
        assert_eq!(id.centroid(2), Some(C));
        assert_eq!(id.glints.len(), 1);
        assert!(id.missing.is_empty() && id.merged.is_empty() && id.unexplained.is_empty());
    }

    #[test]
    fn tolerates_motion_between_frames() {
        let codes = BlinkCodeSet::three_leds();
        let leds = [A, B, C];
        let f: Vec<Vec<[f64; 2]>> = (0..3)
            .map(|k| {
                (0..3)
                    .filter(|&l| codes.is_lit(l, k))
                    .map(|l| [leds[l][0] + 2.0 * k as f64, leds[l][1] - 1.5 * k as f64])
                    .collect()
            })
            .collect();
        let id = identify(&codes, &f, &BlinkIdConfig::default()).unwrap();
        assert!(id.all_identified(), "{id:?}");
        let c = id.centroid(1).unwrap();
        // LED 1 is seen in frames 0 and 2: mean offset (2, -1.5).
        assert!((c[0] - (B[0] + 2.0)).abs() < 1e-9 && (c[1] - (B[1] - 1.5)).abs() < 1e-9);
    }

    #[test]
    fn a_missing_blob_is_reported_and_still_assigned_when_unique() {
        let mut f = frames([Some(A), Some(B), Some(C)]);
        // LED 2 lost in frame 1 (frames 1 and 2 lit): its track reads 0b100.
        f[1].retain(|p| *p != C);
        let id = identify(&BlinkCodeSet::three_leds(), &f, &BlinkIdConfig::default()).unwrap();
        assert!(!id.all_identified());
        let led2 = id.leds[2].as_ref().unwrap();
        assert!(!led2.complete);
        assert_eq!(led2.track.code, 0b100);
        assert_eq!(led2.track.centroid, C);
        assert!(id.leds[0].as_ref().unwrap().complete);
    }

    #[test]
    fn a_missing_led_is_listed() {
        let f = frames([Some(A), None, Some(C)]);
        let id = identify(&BlinkCodeSet::three_leds(), &f, &BlinkIdConfig::default()).unwrap();
        assert_eq!(id.missing, vec![1]);
        assert!(id.leds[1].is_none());
        assert_eq!(id.centroid(0), Some(A));
    }

    #[test]
    fn merged_leds_are_reported() {
        // LEDs 0 and 1 are 4 px apart: one blob at their midpoint in frame 0 (both lit), LED 0
        // alone in frame 1, LED 1 alone in frame 2: one moving track lit in every frame.
        let a = [100.0, 200.0];
        let b = [104.0, 200.0];
        let f = vec![vec![[102.0, 200.0]], vec![a, C], vec![b, C]];
        let id = identify(&BlinkCodeSet::three_leds(), &f, &BlinkIdConfig::default()).unwrap();
        assert_eq!(id.merged.len(), 1, "{id:?}");
        assert_eq!(id.merged[0].leds, vec![0, 1]);
        assert!(id.glints.is_empty());
        assert!(id.missing.is_empty());
        assert_eq!(id.centroid(2), Some(C));
    }

    #[test]
    fn duplicate_codes_are_ambiguous_and_junk_is_unexplained() {
        let mut f = frames([Some(A), Some(B), Some(C)]);
        // A second blob with LED 0's code (frames 0 and 1), far from everything.
        f[0].push([10.0, 10.0]);
        f[1].push([10.0, 10.0]);
        let id = identify(&BlinkCodeSet::three_leds(), &f, &BlinkIdConfig::default()).unwrap();
        assert_eq!(id.ambiguous.len(), 1);
        assert_eq!(id.ambiguous[0].led, 0);
        assert!(id.leds[0].is_none());
        assert!(id.missing.is_empty());

        // A blob in frame 0 only, when every LED is already found, explains nothing.
        let mut g = frames([Some(A), Some(B), Some(C)]);
        g[0].push([600.0, 400.0]);
        let id = identify(&BlinkCodeSet::three_leds(), &g, &BlinkIdConfig::default()).unwrap();
        assert!(id.all_identified());
        assert_eq!(id.unexplained.len(), 1);
    }

    #[test]
    fn bad_input_is_an_error_not_a_panic() {
        let codes = BlinkCodeSet::three_leds();
        let cfg = BlinkIdConfig::default();
        let two: Vec<Vec<[f64; 2]>> = vec![vec![], vec![]];
        assert!(matches!(
            identify(&codes, &two, &cfg),
            Err(LedError::BlinkFrameMismatch {
                expected: 3,
                got: 2
            })
        ));
        let nan = vec![vec![], vec![[1.0, f64::NAN]], vec![]];
        assert!(matches!(
            identify(&codes, &nan, &cfg),
            Err(LedError::NonFiniteCentroid { frame: 1, index: 0 })
        ));
        let empty: Vec<Vec<[f64; 2]>> = vec![vec![]; 3];
        let id = identify(&codes, &empty, &cfg).unwrap();
        assert_eq!(id.missing, vec![0, 1, 2]);
        let bad_cfg = BlinkIdConfig {
            match_radius_px: f64::NAN,
            ..cfg
        };
        assert!(matches!(
            identify(&codes, &empty, &bad_cfg),
            Err(LedError::InvalidConfig {
                field: "match_radius_px",
                ..
            })
        ));
        let bad_glint = BlinkIdConfig {
            glint_tolerance_px: -1.0,
            ..cfg
        };
        assert!(matches!(
            BlinkIdConfig::new(bad_glint),
            Err(LedError::InvalidConfig {
                field: "glint_tolerance_px",
                ..
            })
        ));
        assert_eq!(BlinkIdConfig::new(cfg), Ok(cfg));
    }

    #[test]
    fn crowded_random_scenes_never_panic() {
        // A deterministic LCG, no dependency: many blobs close together.
        let mut s: u64 = 12345;
        let mut next = || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((s >> 33) as f64) / f64::from(1u32 << 31) * 50.0
        };
        let codes = BlinkCodeSet::three_leds();
        for _ in 0..200 {
            let f: Vec<Vec<[f64; 2]>> = (0..3)
                .map(|_| (0..6).map(|_| [next(), next()]).collect())
                .collect();
            let id = identify(&codes, &f, &BlinkIdConfig::default()).unwrap();
            let n = id.leds.iter().flatten().count()
                + id.missing.len()
                + id.ambiguous.len()
                + id.merged.iter().map(|m| m.leds.len()).sum::<usize>();
            assert_eq!(n, 3, "every LED is accounted for exactly once: {id:?}");
        }
    }
}
