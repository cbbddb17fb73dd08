//! The lander's localizer: LED detection in both on/off pairs and the stereo line fit.
//!
//! **Centroid noise, learned.** A fix's covariance is only as honest as the centroid noise
//! it assumes, and that noise depends on the camera, the spots' size and brightness and the
//! detector: no constant suits every head. The localizer measures it instead. Each LED that
//! a fix matched between the two images gives its epipolar residual, the signed distance in
//! pixels of its right centroid from the left one's epipolar line: noise of both centroids
//! across that line, variance `2 sigma^2` for an isotropic `sigma` per axis, about a mean
//! that is the calibration's own epipolar error (a rotation error of 0.01 deg moves every
//! residual by 0.12 px alike; that is a bias of the head, not noise of the centroids). The
//! noise depends on the spot: a shot-noise-limited centroid has variance `k m / S` per axis
//! (`m` the spot's second moment, `S` its signal; the camera's gain and the detector's
//! weighting make `k`), so a near spot, wide and bright, and a far one, small and bright
//! under the board's brightness loop, differ. The residual of an LED seen as blobs `l` and
//! `r` has variance `k (m_l / S_l + m_r / S_r)`; `k` is the running scatter of the residuals
//! about their running mean over the running sum of those terms, forgetting old ones slowly
//! and starting from a conservative prior, and every later fix's covariance uses each blob's
//! own `sqrt(k m / S)` ([`LanderLocalizer::centroid_sigma_px`] gives the typical blob's).
//! On the simulator's lander sweep the detector's centroids are off by 0.016 px RMS per axis;
//! the fixed 0.05 px assumed before made every covariance ten times too large (position
//! NEES 0.32 where 3 is honest).

use anyhow::{Context, Result, anyhow, bail};
use nalgebra::{Matrix3, Point2, Point3};
use serde::Serialize;
use visnav_control::brightness::SpotMeasurement;
use visnav_detect::led::Detections;
use visnav_detect::led::{Config as LedConfig, LedDetector};
use visnav_geom::StereoRig;
use visnav_image::ImageView;
use visnav_pose::constellation::{
    LineConstellation, LineFitConfig, LineFix, MergedFitConfig, MergedLineFitter, SpotObservation,
    StereoConfig, StereoLineLocalizer, line::solve_line,
};

/// How a fix was obtained.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum FixMode {
    /// One on/off pair with all three LEDs lit (the paper's method).
    Pair,
    /// One on/off pair in which LEDs merged (or one was unseen) in an image: the line's pose
    /// fitted to the blobs of both images ([`MergedLineFitter`]).
    Merged,
    /// Each LED lit alone (one-hot blink codes), three frames plus the pair's dark frame.
    Sequential,
}

/// Whether a set whose images show fewer separate LEDs than there are is fitted as merged
/// blobs ([`LanderLocalizer::fix_set`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MergedLeds {
    /// Fit the line's pose to the blobs of both images ([`FixMode::Merged`]).
    Fit,
    /// Refuse the set: the caller takes one-hot frames instead (a cross-check of the fit).
    Refuse,
}

/// A fix from one on/off set and how it was obtained.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SetFix {
    /// The LED line fix in the left camera frame.
    pub fix: LineFix,
    /// [`FixMode::Pair`] or [`FixMode::Merged`].
    pub mode: FixMode,
}

/// The lander's localizer: two LED detectors, the stereo line fit and, when an image shows
/// fewer separate LEDs than there are, the model fit to the blobs of both images. Allocates
/// once (the model fit's hypothesis search allocates when it runs).
#[derive(Debug)]
pub struct LanderLocalizer {
    left: LedDetector,
    right: LedDetector,
    localizer: StereoLineLocalizer,
    merged: MergedLineFitter,
    left_px: Vec<Point2<f64>>,
    right_px: Vec<Point2<f64>>,
    /// Each centroid's [`spot_spread`], in the order of `left_px` / `right_px`.
    left_spread: Vec<f64>,
    right_spread: Vec<f64>,
    line: LineConstellation,
    noise: CentroidNoise,
}

/// The centroid noise per axis before any gap is measured, pixels (conservative: about three
/// times the detector's on the simulator).
const PRIOR_SIGMA_PX: f64 = 0.05;
/// The prior's weight, in gaps.
const PRIOR_GAPS: f64 = 6.0;
/// Each new gap scales the weight of the older ones by this (a memory of about 200 gaps,
/// some 70 sets: the noise follows the spots as the rover's range changes).
const FORGET: f64 = 0.995;
/// The centroid noise the fits are configured with; their covariances scale with the square
/// of the learned noise over this.
const CONFIGURED_SIGMA_PX: f64 = PRIOR_SIGMA_PX;

/// The running estimate of the centroid noise from the epipolar residuals of matched LEDs
/// (see the [module docs](self)).
#[derive(Debug, Clone, Copy, PartialEq)]
struct CentroidNoise {
    /// Forgetting count of residuals.
    count: f64,
    /// Their forgetting mean, px.
    mean: f64,
    /// Forgetting sum of squared deviations from the mean, px^2.
    scatter: f64,
    /// Forgetting sum of the residuals' `m_l / S_l + m_r / S_r`, px^2 per grey level.
    spread: f64,
}

impl CentroidNoise {
    const fn new() -> Self {
        Self {
            count: 0.0,
            mean: 0.0,
            scatter: 0.0,
            spread: 0.0,
        }
    }

    /// `k`, px^2 of centroid variance per px^2 of spot moment per grey level of signal;
    /// `None` before the first residual.
    fn k(&self) -> Option<f64> {
        if !(self.count > 0.0 && self.spread > 0.0) {
            return None;
        }
        let mean_spread = self.spread / self.count;
        // The mean took one degree of freedom; the prior is PRIOR_GAPS residuals of two
        // centroids with the prior noise each, on spots like the ones seen.
        let dof = (self.count - 1.0).max(0.0);
        let prior = PRIOR_GAPS * 2.0 * PRIOR_SIGMA_PX * PRIOR_SIGMA_PX;
        Some((prior + self.scatter) / (mean_spread * (PRIOR_GAPS + dof)))
    }

    /// The centroid noise per axis of a blob with `m / S` = `spread`, pixels.
    fn blob_sigma_px(&self, spread: f64) -> f64 {
        match self.k() {
            Some(k) if spread.is_finite() && spread > 0.0 => (k * spread).sqrt(),
            _ => PRIOR_SIGMA_PX,
        }
    }

    /// The noise of the typical blob seen so far, pixels.
    fn sigma_px(&self) -> f64 {
        if self.count > 0.0 {
            self.blob_sigma_px(0.5 * self.spread / self.count)
        } else {
            PRIOR_SIGMA_PX
        }
    }

    /// West's weighted update of the mean and the scatter, older residuals weighted down;
    /// `spread` is the residual's `m_l / S_l + m_r / S_r`.
    fn add(&mut self, residual_px: f64, spread: f64) {
        if !(residual_px.is_finite() && spread.is_finite() && spread > 0.0) {
            return;
        }
        self.count *= FORGET;
        self.scatter *= FORGET;
        self.spread *= FORGET;
        self.count += 1.0;
        self.spread += spread;
        let d = residual_px - self.mean;
        self.mean += d / self.count;
        self.scatter += d * (residual_px - self.mean);
    }
}

/// A blob's `m / S`: the mean of its second moments over its signal, px^2 per grey level.
fn spot_spread(moments_px2: [f64; 3], signal: f64) -> f64 {
    0.5 * (moments_px2[0] + moments_px2[1]) / signal.max(1.0)
}

impl LanderLocalizer {
    /// A localizer for a calibrated head and a line constellation.
    pub fn new(rig: &StereoRig, line: LineConstellation) -> Result<Self> {
        let detector = || LedDetector::new(LedConfig::default()).context("LED detector config");
        let stereo = StereoConfig {
            pixel_sigma_px: CONFIGURED_SIGMA_PX,
            ..StereoConfig::default()
        };
        Ok(Self {
            left: detector()?,
            right: detector()?,
            localizer: StereoLineLocalizer::new(rig, stereo, line, LineFitConfig::default())
                .context("stereo line localizer")?,
            merged: MergedLineFitter::new(rig, line, MergedFitConfig::default())
                .context("merged-LED line fitter")?,
            left_px: Vec::with_capacity(8),
            right_px: Vec::with_capacity(8),
            left_spread: Vec::with_capacity(8),
            right_spread: Vec::with_capacity(8),
            line,
            noise: CentroidNoise::new(),
        })
    }

    /// The centroid noise per axis the next fix's covariance assumes, pixels: learned from
    /// the epipolar gaps of the LEDs earlier fixes matched (see the [module docs](self)).
    pub fn centroid_sigma_px(&self) -> f64 {
        self.noise.sigma_px()
    }

    /// A fix from the pair fit with its covariance from each blob's learned noise, the
    /// noise then learning from the epipolar residuals of the fix's own LEDs (after, so a
    /// fix's covariance does not depend on its own residuals).
    fn learned(&mut self, mut fix: LineFix) -> LineFix {
        let points = &self.localizer.last_matches().points;
        // Each LED's point covariance was propagated with the configured noise in both
        // images: scaled to its two blobs' (depth, the dominant term, follows their sum),
        // then the line's covariance again from them. Each LED's residual and spread are kept
        // for the update after (NaN, which the update ignores, where one is missing).
        let mut covs = [Matrix3::zeros(); 3];
        let mut leds = [Point3::origin(); 3];
        let mut updates = [(f64::NAN, f64::NAN); 3];
        let mut all = true;
        for (i, &k) in fix.candidates.iter().enumerate() {
            let Some(p) = points.get(k) else {
                all = false;
                continue;
            };
            let l = self
                .left_spread
                .get(p.left_index)
                .copied()
                .unwrap_or(f64::NAN);
            let r = self
                .right_spread
                .get(p.right_index)
                .copied()
                .unwrap_or(f64::NAN);
            let (sl, sr) = (self.noise.blob_sigma_px(l), self.noise.blob_sigma_px(r));
            let scale = (sl * sl + sr * sr) / (2.0 * CONFIGURED_SIGMA_PX * CONFIGURED_SIGMA_PX);
            covs[i] = p.covariance() * scale;
            leds[i] = Point3::from(fix.leds_in_left_m[i]);
            updates[i] = (p.epipolar_residual_px, l + r);
        }
        if all && let Ok(sol) = solve_line(&self.line, &leds, &covs) {
            fix.covariance =
                std::array::from_fn(|i| std::array::from_fn(|j| sol.covariance[(i, j)]));
        }
        for (residual, spread) in updates {
            self.noise.add(residual, spread);
        }
        fix
    }

    /// The left camera's LED spots of the last detection (mean peak and pixel count of its
    /// blobs), what the marker board's closed brightness loop holds constant.
    pub fn last_spot(&self) -> Option<SpotMeasurement> {
        let blobs = &self.left.last().blobs;
        let n = blobs.len().min(3);
        if n == 0 {
            return None;
        }
        let peak = blobs.iter().take(n).map(|b| f64::from(b.peak)).sum::<f64>() / n as f64;
        let pixels = blobs.iter().take(n).map(|b| b.pixel_count).sum::<u32>() / n as u32;
        Some(SpotMeasurement {
            peak,
            pixel_count: pixels,
        })
    }

    /// The blobs of the last set as the merged-LED fit sees them: `[left, right]`.
    pub fn last_observations(&self) -> [Vec<SpotObservation>; 2] {
        [
            observations(self.left.last(), &self.noise),
            observations(self.right.last(), &self.noise),
        ]
    }

    /// Stereo candidates (triangulated left/right pairings) of the last fix.
    pub fn last_candidates(&self) -> usize {
        self.localizer.last_matches().points.len()
    }

    /// The fix from one on/off pair per camera (all LEDs lit in the on frames); see
    /// [`Self::fix_set`].
    pub fn fix_pair(
        &mut self,
        left_on: &ImageView<'_, u8>,
        left_off: &ImageView<'_, u8>,
        right_on: &ImageView<'_, u8>,
        right_off: &ImageView<'_, u8>,
    ) -> Result<LineFix> {
        Ok(self
            .fix_set(left_on, left_off, right_on, right_off, MergedLeds::Fit)?
            .fix)
    }

    /// The fix from one on/off pair per camera, and how it was obtained. When both images
    /// show three or more separate LEDs, none of them split from a merged region, the
    /// paper's pairwise triangulation and line fit ([`FixMode::Pair`]); otherwise, or when
    /// that fails, the line's pose fitted to the blobs of both images, merged regions as
    /// the mean of the LEDs they hold ([`FixMode::Merged`]).
    pub fn fix_set(
        &mut self,
        left_on: &ImageView<'_, u8>,
        left_off: &ImageView<'_, u8>,
        right_on: &ImageView<'_, u8>,
        right_off: &ImageView<'_, u8>,
        merged: MergedLeds,
    ) -> Result<SetFix> {
        let l = self
            .left
            .detect_differential(left_on, left_off)
            .context("left LEDs")?;
        let left_split = l.blobs.iter().any(|b| b.split_from.is_some());
        self.left_px.clear();
        self.left_px.extend(l.blobs.iter().map(blob_px));
        self.left_spread.clear();
        self.left_spread.extend(l.blobs.iter().map(blob_spread));
        let r = self
            .right
            .detect_differential(right_on, right_off)
            .context("right LEDs")?;
        let right_split = r.blobs.iter().any(|b| b.split_from.is_some());
        self.right_px.clear();
        self.right_px.extend(r.blobs.iter().map(blob_px));
        self.right_spread.clear();
        self.right_spread.extend(r.blobs.iter().map(blob_spread));
        let resolved = self.left_px.len() >= 3 && self.right_px.len() >= 3;
        let pair_error = if resolved && !left_split && !right_split {
            match self.localizer.fix(&self.left_px, &self.right_px) {
                Ok(fix) => {
                    return Ok(SetFix {
                        fix: self.learned(fix),
                        mode: FixMode::Pair,
                    });
                }
                Err(e) => Some(e),
            }
        } else {
            None
        };
        if merged == MergedLeds::Refuse {
            return match pair_error {
                Some(e) => Err(e.into()),
                None => bail!(
                    "found {} LEDs in the left image and {} in the right; need 3 separate ones",
                    self.left_px.len(),
                    self.right_px.len()
                ),
            };
        }
        let left = observations(self.left.last(), &self.noise);
        let right = observations(self.right.last(), &self.noise);
        match self.merged.fit(&left, &right) {
            Ok(m) => Ok(SetFix {
                fix: m.fix,
                mode: FixMode::Merged,
            }),
            Err(e) => match pair_error {
                Some(pair) => Err(anyhow!(pair)).context(format!("and the merged-LED fit: {e}")),
                None => bail!(
                    "found {} separate LEDs in the left image and {} in the right, and no \
                     assignment of the 3 LEDs to the {} + {} blobs fits: {e}",
                    self.left_px.len(),
                    self.right_px.len(),
                    left.len(),
                    right.len()
                ),
            },
        }
    }

    /// The fix from frames in which the LEDs were lit one at a time (`left_on[k]`: LED k alone).
    pub fn fix_sequential(
        &mut self,
        left_on: &[ImageView<'_, u8>; 3],
        left_off: &ImageView<'_, u8>,
        right_on: &[ImageView<'_, u8>; 3],
        right_off: &ImageView<'_, u8>,
    ) -> Result<LineFix> {
        self.left_px.clear();
        self.right_px.clear();
        self.left_spread.clear();
        self.right_spread.clear();
        for k in 0..3 {
            // Each frame shows one LED; glints cancel in the difference. If noise or a glint
            // leaves more than one blob, the strongest is the LED.
            let strongest = |d: &visnav_detect::led::Detections| {
                d.blobs
                    .iter()
                    .max_by_key(|b| b.sum)
                    .map(|b| (blob_px(b), blob_spread(b)))
            };
            let l = self.left.detect_differential(&left_on[k], left_off)?;
            let (lp, ls) =
                strongest(l).ok_or_else(|| anyhow!("LED {k} not found in the left image"))?;
            let r = self.right.detect_differential(&right_on[k], right_off)?;
            let (rp, rs) =
                strongest(r).ok_or_else(|| anyhow!("LED {k} not found in the right image"))?;
            self.left_px.push(lp);
            self.right_px.push(rp);
            self.left_spread.push(ls);
            self.right_spread.push(rs);
        }
        let fix = self.localizer.fix(&self.left_px, &self.right_px)?;
        Ok(self.learned(fix))
    }
}

/// The blobs of one image as observations for the merged-LED fit: every blob that was not
/// split from a merged region, and every merged region (split or not) as one blob, each
/// with its learned centroid noise (more for a crowded one).
fn observations(d: &Detections, noise: &CentroidNoise) -> Vec<SpotObservation> {
    let radius = |b: &visnav_detect::led::BoundingBox| {
        0.5 * f64::from(b.width).hypot(f64::from(b.height)) + 1.0
    };
    let mut out: Vec<SpotObservation> = d
        .blobs
        .iter()
        .filter(|b| b.split_from.is_none())
        .map(|b| SpotObservation {
            centroid_px: b.centroid_px,
            signal: b.sum as f64,
            moments_px2: b.moments_px2,
            sigma_px: 0.0,
            radius_px: radius(&b.bbox),
        })
        .chain(d.merged.iter().map(|m| SpotObservation {
            centroid_px: m.centroid_px,
            signal: m.sum as f64,
            moments_px2: m.moments_px2,
            sigma_px: 0.0,
            radius_px: radius(&m.bbox),
        }))
        .collect();
    // A blob with another within NEAR_PX shares its window with that one's tails, which the
    // detector models and removes, but not perfectly (CROWDED_NOISE times the noise: the
    // merged sweep's NEES then matches the pair fit's).
    let centres: Vec<[f64; 2]> = out.iter().map(|o| o.centroid_px).collect();
    for (i, o) in out.iter_mut().enumerate() {
        let nearest = centres
            .iter()
            .enumerate()
            .filter(|&(j, _)| j != i)
            .map(|(_, c)| (c[0] - o.centroid_px[0]).hypot(c[1] - o.centroid_px[1]))
            .fold(f64::INFINITY, f64::min);
        let sigma_px = noise.blob_sigma_px(spot_spread(o.moments_px2, o.signal));
        o.sigma_px = if nearest < NEAR_PX {
            CROWDED_NOISE * sigma_px
        } else {
            sigma_px
        };
    }
    out
}

/// Centroids closer than this (pixels) disturb each other's windows (margin 2 px each side
/// plus the spots' tails).
const NEAR_PX: f64 = 9.0;

/// A crowded blob's centroid noise over a lone one's.
const CROWDED_NOISE: f64 = 1.6;

/// A detected LED's [`spot_spread`].
fn blob_spread(b: &visnav_detect::led::LedBlob) -> f64 {
    spot_spread(b.moments_px2, b.sum as f64)
}

/// A detected LED's centroid as a point.
fn blob_px(b: &visnav_detect::led::LedBlob) -> Point2<f64> {
    Point2::new(b.centroid_px[0], b.centroid_px[1])
}

/// The stereo rig of a calibration file (`K1 D1 K2 D2 R T`, as `cv2.stereoCalibrate` users
/// save it). stereoCalibrate's files often carry no image size: `image_size` (say, the first
/// image's) is used then.
pub fn rig_from_calibration(
    calibration: &visnav_io::StereoCalibration,
    image_size: Option<(u32, u32)>,
) -> Result<StereoRig> {
    let mut calibration = *calibration;
    if calibration.image_size.is_none() {
        calibration.image_size = image_size;
    }
    let (left, right) = calibration
        .left()
        .zip(calibration.right())
        .ok_or_else(|| anyhow!("no image size in the calibration or the images"))?;
    StereoRig::from_r_t(left, right, &calibration.r, &calibration.t)
        .context("building the stereo rig")
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Normal deviates from a fixed xorshift (Box-Muller).
    fn normals(n: usize) -> Vec<f64> {
        let mut s = 0x9e37_79b9_7f4a_7c15u64;
        let mut uniform = || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            ((s >> 11) as f64 + 0.5) / (1u64 << 53) as f64
        };
        (0..n)
            .map(|_| (-2.0 * uniform().ln()).sqrt() * (std::f64::consts::TAU * uniform()).cos())
            .collect()
    }

    #[test]
    fn the_noise_model_learns_k_and_ignores_the_calibrations_offset() {
        // Spots of two kinds (m / S of 1e-3 and 4e-3 px^2 per grey level), k = 0.2: centroid
        // noise 0.014 and 0.028 px per axis; every residual offset by 0.12 px (a rotation
        // error of the head).
        let k: f64 = 0.2;
        let mut noise = CentroidNoise::new();
        assert_eq!(noise.blob_sigma_px(1e-3), PRIOR_SIGMA_PX);
        for (i, z) in normals(2000).into_iter().enumerate() {
            let spread: f64 = if i % 2 == 0 { 1e-3 } else { 4e-3 };
            noise.add(0.12 + z * (k * 2.0 * spread).sqrt(), 2.0 * spread);
        }
        let small = noise.blob_sigma_px(1e-3);
        let large = noise.blob_sigma_px(4e-3);
        eprintln!("learned {small:.4} and {large:.4} px");
        // Measured: 0.0147 and 0.0294 px against the true 0.0141 and 0.0283 (a memory of
        // about 200 residuals: a few percent).
        assert!((small / (k * 1e-3f64).sqrt() - 1.0).abs() < 0.06, "{small}");
        assert!((large / small - 2.0).abs() < 1e-9);
        // Garbage does not move it.
        noise.add(f64::NAN, 1e-3);
        noise.add(0.1, -1.0);
        assert_eq!(noise.blob_sigma_px(1e-3), small);
    }
}
