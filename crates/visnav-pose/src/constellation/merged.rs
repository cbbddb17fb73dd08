//! The line fix when one image shows fewer blobs than LEDs: the constellation's pose fitted to
//! the blobs of both images at once (issue 11).
//!
//! Two LEDs whose images overlap, exactly or in part, make one blob; the pairwise
//! triangulation of [`super::stereo`] then has fewer points than LEDs and fails. Here the
//! model is fitted to the blobs instead:
//!
//! **Model.** The line's pose has five degrees of freedom: the middle LED `P` and the unit
//! heading `O` (two angles), so the LEDs are `X_i = P + s_i O` with `s = (-lbm, 0, lmf)`. A
//! blob holding the LEDs `G` is predicted at the intensity-weighted mean of their spots,
//! `m = sum_{i in G} w_i pi(X_i)` (`pi` the distorted projection of that camera,
//! `w_i = b_i / sum_G b_j` with `b_i` the LED's signal), which is what the detector's
//! centroid of an unsplit merged region measures (`visnav-detect`: within 0.023 px on
//! rendered pairs). One blob of one LED is the case `|G| = 1`.
//!
//! **Brightness.** The signals `b_i` come from the blobs' sums: every explained blob says
//! `S = sum_G b_i`, solved in the least-squares sense over both images with a weak pull
//! toward equal LEDs where the blobs leave a signal undetermined (two LEDs merged in both
//! images).
//!
//! **Covariance.** A blob's centroid has the detector's noise `sigma` per axis; a merged one
//! also moves with the shares: a relative error `e_i` of each `b_i` (standard deviation
//! `brightness_sigma`) moves `m` by `sum_i w_i e_i (u_i - m)`, which adds
//! `brightness_sigma^2 sum_i w_i^2 (u_i - m)(u_i - m)^T` to its covariance. The pose's
//! covariance is `(J^T W J)^-1` at the solution, so it grows where a merge removed
//! information (a blob of two LEDs is two measurements instead of four).
//!
//! **Which LED is in which blob.** Every assignment of the three LEDs to the blobs of each
//! image is a hypothesis: each LED in one blob or unseen in that image, each blob explained
//! by at least one LED or left out as stray (a glint that changed between the on and the off
//! frame, a reflection). Hypotheses are tried by the number of such omissions, fewest first,
//! and the first level with a fit inside the noise gate wins: every blob is explained when
//! it can be, and one that no pose can explain is dropped. For each hypothesis a seed comes
//! from triangulating each LED's blobs (a merged blob's centroid stands in for each of its
//! LEDs) and the line through the points; after a few iterations the seeds with the lowest
//! cost are refined by Levenberg-Marquardt on the whitened residuals through both distorted
//! cameras. A blob must hold only LEDs that project inside it. When the next hypothesis with
//! a different pose fits almost as well (`ambiguity_margin`), the set is refused: a guess is
//! worse than no fix.
//!
//! **Segment lengths.** The fix is the five-parameter fit above, which imposes the
//! constellation's geometry. The LED positions and segment lengths it reports are measured:
//! a second fit frees `lbm` and `lmf` (seven parameters), as the paper's segment-length check
//! compares the measured against the true spacing.

use super::ConstellationError;
use super::line::{LineConstellation, LineFix, solve_line};
use nalgebra::{Matrix2, Matrix3, Point2, Point3, SMatrix, SVector, Vector2, Vector3};
use serde::{Deserialize, Serialize};
use std::ops::AddAssign;
use visnav_geom::{MidpointTriangulation, StereoRig};

/// A blob one camera saw: one LED's spot or several LEDs' spots merged.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SpotObservation {
    /// Intensity-weighted centroid, distorted pixels (OpenCV convention).
    pub centroid_px: [f64; 2],
    /// Total signal of the blob (the detector's sum of weights), grey levels.
    pub signal: f64,
    /// Second central moments `[xx, yy, xy]` of the blob's intensity weights, px^2.
    pub moments_px2: [f64; 3],
    /// Standard deviation of the centroid per axis, pixels (larger for a blob whose window
    /// held a neighbour's tails).
    pub sigma_px: f64,
    /// Distance from the centroid within which the LEDs it holds must project: half the
    /// diagonal of the blob's box plus a pixel.
    pub radius_px: f64,
}

/// Settings of [`MergedLineFitter`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct MergedFitConfig {
    /// Relative standard deviation of an LED's signal estimate (sets the uncertainty of a
    /// merged blob's shares).
    pub brightness_sigma: f64,
    /// Relative spread of the constellation's LED signals about their mean, as one image
    /// sees them (LEDs of one type driven by one current differ by 10-20 %, their distances
    /// by up to 8 % at 2.5 m: 0.3 covers both). Without it a blob of two LEDs may be named
    /// a single LED of twice the signal, which fits the centroids as well when the line
    /// points at a camera. Zero turns the term off (LEDs of unlike brightness).
    pub led_signal_spread: f64,
    /// How much worse (chi^2) the next hypothesis with a different pose must fit than the
    /// best for the fit to be a fix rather than a guess.
    pub ambiguity_margin: f64,
    /// Most omissions (stray blobs plus unseen LEDs, both images) a hypothesis may have.
    pub max_omissions: usize,
    /// Blobs per image considered, brightest first.
    pub max_observations: usize,
    /// Seeds refined by Levenberg-Marquardt, lowest seed cost first.
    pub refine_best: usize,
    /// Largest accepted RMS of the whitened residuals of the explained blobs.
    pub max_normalized_rms: f64,
    /// Fixed part of the standard deviation of a merged blob's second moments about the
    /// model's, px^2 (spots differ in shape from one LED to the next: 0.3 px^2 is what the
    /// lander's LEDs differ by at 3-8 m).
    pub moment_sigma_px2: f64,
    /// Part of that standard deviation proportional to the predicted spread.
    pub moment_sigma_rel: f64,
}

impl Default for MergedFitConfig {
    fn default() -> Self {
        Self {
            brightness_sigma: 0.03,
            led_signal_spread: 0.3,
            ambiguity_margin: 6.0,
            max_omissions: 2,
            max_observations: 4,
            refine_best: 3,
            max_normalized_rms: 6.0,
            moment_sigma_px2: 0.3,
            moment_sigma_rel: 0.05,
        }
    }
}

impl MergedFitConfig {
    /// Checks every field (finite, positive where a zero makes no sense, at least one
    /// observation and one refined seed).
    pub fn validate(&self) -> Result<(), ConstellationError> {
        let bad = |what, why| Err(ConstellationError::InvalidConfig { what, why });
        if !(self.brightness_sigma.is_finite() && self.brightness_sigma >= 0.0) {
            return bad("brightness_sigma", "must be finite and non-negative");
        }
        if !(self.led_signal_spread.is_finite() && self.led_signal_spread >= 0.0) {
            return bad("led_signal_spread", "must be finite and non-negative");
        }
        if !(self.ambiguity_margin.is_finite() && self.ambiguity_margin >= 0.0) {
            return bad("ambiguity_margin", "must be finite and non-negative");
        }
        if !(1..=6).contains(&self.max_observations) {
            return bad("max_observations", "must be in 1..=6");
        }
        if self.max_omissions > 4 {
            return bad("max_omissions", "must be at most 4");
        }
        if self.refine_best == 0 {
            return bad("refine_best", "must be at least 1");
        }
        if !(self.max_normalized_rms.is_finite() && self.max_normalized_rms > 0.0) {
            return bad("max_normalized_rms", "must be finite and positive");
        }
        if !(self.moment_sigma_px2.is_finite() && self.moment_sigma_px2 > 0.0) {
            return bad("moment_sigma_px2", "must be finite and positive");
        }
        if !(self.moment_sigma_rel.is_finite() && self.moment_sigma_rel >= 0.0) {
            return bad("moment_sigma_rel", "must be finite and non-negative");
        }
        Ok(())
    }
}

/// A model fit's result: the fix and how the LEDs were assigned.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MergedLineFix {
    /// The fix. `position_m`, `heading` and `covariance` are the five-parameter fit;
    /// `leds_m` and `segment_lengths_m` the seven-parameter one (measured spacing; NaN
    /// lengths and the model's LEDs when the blobs hold too little for it: fewer than four
    /// explained blobs in the two images);
    /// `residual_m` the RMS distance of those LEDs from the fitted line model; `candidates`
    /// is `[0, 1, 2]`; `centroids` gives each LED's blob index in the left and the right list
    /// (`usize::MAX` where the LED was unseen); `triples_fitted` counts the hypotheses refined.
    pub fix: LineFix,
    /// Per LED (back, middle, front): its blob in the left and in the right list.
    pub assignment: [[Option<usize>; 2]; 3],
    /// RMS of the whitened residuals of the explained blobs (about 1 when the noise model
    /// holds).
    pub normalized_rms: f64,
    /// Blobs left out as stray plus LEDs unseen, both images.
    pub omissions: usize,
    /// chi^2 of the best hypothesis.
    pub cost: f64,
    /// chi^2 of the next hypothesis with a different pose at the same omission level, if any.
    pub runner_up_cost: Option<f64>,
}

/// One image's assignment: per LED, its blob or `None`.
type Assignment = [Option<u8>; 3];

/// Per-image hypotheses with their omission counts.
fn image_hypotheses(blobs: usize, max_omissions: usize) -> Vec<(Assignment, usize)> {
    let mut out = Vec::new();
    let choices = blobs + 1; // blob index or unseen
    for code in 0..choices.pow(3) {
        let mut a = [None; 3];
        let mut c = code;
        for slot in &mut a {
            let k = c % choices;
            c /= choices;
            *slot = (k < blobs).then_some(k as u8);
        }
        let unseen = a.iter().filter(|s| s.is_none()).count();
        let stray = (0..blobs).filter(|&o| !a.contains(&Some(o as u8))).count();
        if unseen + stray <= max_omissions {
            out.push((a, unseen + stray));
        }
    }
    out
}

/// Parameters of the pose fit: `P` and `O` (five).
const POSE: usize = 5;
/// Parameters of the spacing fit: `P`, `O`, `lbm` and `lmf` (seven).
const POSE_AND_SPACING: usize = 7;

/// The state of a fit.
#[derive(Debug, Clone, Copy)]
struct LineState {
    p: Vector3<f64>,
    o: Vector3<f64>,
    /// `(-lbm, 0, lmf)`.
    s: [f64; 3],
}

impl LineState {
    fn leds(&self) -> [Vector3<f64>; 3] {
        self.s.map(|s| self.p + self.o * s)
    }

    /// Two unit vectors across `o`.
    fn tangents(&self) -> [Vector3<f64>; 2] {
        let helper = if self.o.x.abs() < 0.9 {
            Vector3::x()
        } else {
            Vector3::y()
        };
        let t1 = self.o.cross(&helper).normalize();
        [t1, self.o.cross(&t1)]
    }

    /// The state moved by `d`: the pose's five parameters and, with seven, the spacing.
    fn step<const N: usize>(&self, d: &SVector<f64, N>) -> Self {
        let [t1, t2] = self.tangents();
        let o = (self.o + t1 * d[3] + t2 * d[4]).normalize();
        let mut s = self.s;
        if N == POSE_AND_SPACING {
            s[0] -= d[5];
            s[2] += d[6];
        }
        Self {
            p: self.p + Vector3::new(d[0], d[1], d[2]),
            o,
            s,
        }
    }
}

/// A hypothesis' blobs: per image, per blob, the LEDs it holds with their shares.
#[derive(Debug, Clone)]
struct Model<'a> {
    blobs: [&'a [SpotObservation]; 2],
    assignment: [Assignment; 2],
    shares: [[f64; 3]; 2],
    /// chi^2 of the LED signals the assignment implies about their common level (see
    /// [`MergedFitConfig::led_signal_spread`]); it does not depend on the pose.
    signal_chi2: f64,
    /// Per image, the second moments of one LED's spot (the mean over the blobs that hold one
    /// LED, in this image or else the other), if any blob holds one.
    spot: [Option<[f64; 3]>; 2],
}

impl Model<'_> {
    /// The LEDs of blob `o` of image `c`.
    fn members(&self, c: usize, o: usize) -> impl Iterator<Item = usize> + '_ {
        (0..3).filter(move |&i| self.assignment[c][i] == Some(o as u8))
    }

    /// The mean moments of the blobs of image `c` that hold exactly one LED.
    fn single_spot(&self, c: usize) -> Option<[f64; 3]> {
        let mut sum = [0.0; 3];
        let mut n = 0.0;
        for (o, blob) in self.blobs[c].iter().enumerate() {
            if self.members(c, o).count() == 1 {
                for (acc, m) in sum.iter_mut().zip(blob.moments_px2) {
                    *acc += m;
                }
                n += 1.0;
            }
        }
        (n > 0.0).then(|| sum.map(|v| v / n))
    }

    fn explained(&self, c: usize) -> usize {
        (0..self.blobs[c].len())
            .filter(|&o| self.members(c, o).next().is_some())
            .count()
    }
}

/// The best fit of one omission level.
struct LevelFit<'a> {
    model: Model<'a>,
    state: LineState,
    normal: Normal<POSE>,
    normalized_rms: f64,
    runner_up_chi2: Option<f64>,
    level: usize,
}

/// Seeds pre-refined per omission level, lowest seed cost first.
const PRE_REFINED: usize = 5;

/// Largest ray gap (pixels) between two single-LED blobs paired by a hypothesis seed.
const MAX_SINGLE_GAP_PX: f64 = 3.0;

/// A fit whose whitened residual RMS is at most this explains its blobs as well as the noise
/// and a calibration's error allow (measured: 0.2-2.0 on the paper's experiment): the search
/// stops there. A glint explained as an LED leaves 7 or more.
const CLEAN_RMS: f64 = 2.5;

/// The midpoint triangulation of every left/right blob pair (`None` where the rays are
/// parallel or a pixel does not undistort).
struct PairTable {
    right_count: usize,
    table: Vec<Option<MidpointTriangulation>>,
}

impl PairTable {
    fn new(rig: &StereoRig, blobs: [&[SpotObservation]; 2]) -> Self {
        let right_count = blobs[1].len();
        let table = blobs[0]
            .iter()
            .flat_map(|l| {
                blobs[1].iter().map(move |r| {
                    rig.triangulate_midpoint(
                        &Point2::from(l.centroid_px),
                        &Point2::from(r.centroid_px),
                    )
                    .ok()
                })
            })
            .collect();
        Self { right_count, table }
    }

    fn get(&self, left: usize, right: usize) -> Option<MidpointTriangulation> {
        if right >= self.right_count {
            return None;
        }
        self.table
            .get(left * self.right_count + right)
            .copied()
            .flatten()
    }
}

/// Fits the line constellation to the blobs of both cameras; see the [module docs](self).
#[derive(Debug, Clone)]
pub struct MergedLineFitter {
    rig: StereoRig,
    constellation: LineConstellation,
    config: MergedFitConfig,
    /// Per-image hypotheses by blob count (0..=max_observations).
    hypotheses: Vec<Vec<(Assignment, usize)>>,
}

/// Projection of LED `x` (left frame) into camera `c` and its Jacobian with respect to `x`.
fn project(
    rig: &StereoRig,
    c: usize,
    x: &Vector3<f64>,
) -> Option<(Vector2<f64>, SMatrix<f64, 2, 3>)> {
    let p = Point3::from(*x);
    if c == 0 {
        let j = rig.left.project_with_point_jacobian(&p).ok()?;
        Some((j.pixel.coords, j.d_pixel_d_point))
    } else {
        let pr = rig.right_from_left * p;
        let j = rig.right.project_with_point_jacobian(&pr).ok()?;
        let r = rig.right_from_left.rotation.to_rotation_matrix();
        Some((j.pixel.coords, j.d_pixel_d_point * r.matrix()))
    }
}

/// Whitened residuals and Jacobian rows of a state: normal equations, chi^2 and the number of
/// scalar residuals.
struct Normal<const N: usize> {
    h: SMatrix<f64, N, N>,
    g: SVector<f64, N>,
    chi2: f64,
    residuals: usize,
    /// LEDs predicted outside the blob that holds them.
    outside: usize,
}

impl<const N: usize> Normal<N> {
    /// The fall in chi^2 a full Gauss-Newton step predicts, `g^T H^-1 g` (0 where `H` is
    /// singular).
    fn gauss_newton_gain(&self) -> f64 {
        self.h
            .cholesky()
            .map_or(0.0, |c| self.g.dot(&c.solve(&self.g)).max(0.0))
    }
}

/// A refinement whose predicted gain is below this part of its chi^2 has converged (the
/// same test the realised gain of a step passes).
const CONVERGED_GAIN: f64 = 1e-6;

impl MergedLineFitter {
    /// A fitter for `rig` and `constellation` with a validated `config`.
    pub fn new(
        rig: &StereoRig,
        constellation: LineConstellation,
        config: MergedFitConfig,
    ) -> Result<Self, ConstellationError> {
        config.validate()?;
        rig.left.validate()?;
        rig.right.validate()?;
        let hypotheses = (0..=config.max_observations)
            .map(|n| image_hypotheses(n, config.max_omissions))
            .collect();
        Ok(Self {
            rig: *rig,
            constellation,
            config,
            hypotheses,
        })
    }

    /// The settings.
    pub fn config(&self) -> &MergedFitConfig {
        &self.config
    }

    /// The fix from the blobs of the left and the right image (any order; brightest
    /// [`MergedFitConfig::max_observations`] of each are used).
    pub fn fit(
        &self,
        left: &[SpotObservation],
        right: &[SpotObservation],
    ) -> Result<MergedLineFix, ConstellationError> {
        let cfg = &self.config;
        let sorted = |v: &[SpotObservation]| {
            let mut v: Vec<SpotObservation> = v
                .iter()
                .filter(|o| {
                    o.centroid_px.iter().all(|c| c.is_finite())
                        && o.signal.is_finite()
                        && o.sigma_px.is_finite()
                        && o.sigma_px > 0.0
                        && o.radius_px.is_finite()
                })
                .copied()
                .collect();
            v.sort_by(|a, b| b.signal.total_cmp(&a.signal));
            v.truncate(cfg.max_observations);
            v
        };
        let (left, right) = (sorted(left), sorted(right));
        let blobs: [&[SpotObservation]; 2] = [&left, &right];
        // Every left/right blob pair triangulated once: the hypotheses' seeds pair the same
        // few blobs over and over (36 hypotheses, 6 pairs for three blobs and two).
        let pairs = PairTable::new(&self.rig, blobs);
        let (Some(hl), Some(hr)) = (
            self.hypotheses.get(left.len()),
            self.hypotheses.get(right.len()),
        ) else {
            return Err(ConstellationError::Degenerate {
                why: "more blobs than the hypothesis tables hold",
            });
        };
        // Hypotheses by omission level, fewest first. The first level with a fit inside the
        // noise gate wins, unless that fit is mediocre and leaving one more blob out halves
        // its residual (a glint that a wrong assignment explained). Comparing raw costs
        // across levels would let a hypothesis that drops an awkward blob beat the true one
        // whenever the calibration's own error leaves a few tenths of a pixel on every blob.
        let mut refined = 0usize;
        let mut misfit: Option<f64> = None;
        let mut chosen: Option<LevelFit<'_>> = None;
        for level in 0..=cfg.max_omissions {
            let Some(fit) = self.best_at_level(blobs, &pairs, hl, hr, level, &mut refined) else {
                continue;
            };
            if fit.normalized_rms > cfg.max_normalized_rms {
                misfit =
                    Some(misfit.map_or(fit.normalized_rms, |m: f64| m.min(fit.normalized_rms)));
                continue;
            }
            match &chosen {
                None => {
                    let clean = fit.normalized_rms <= CLEAN_RMS;
                    chosen = Some(fit);
                    if clean {
                        break;
                    }
                }
                Some(previous) => {
                    if fit.normalized_rms < 0.5 * previous.normalized_rms {
                        chosen = Some(fit);
                    }
                    break;
                }
            }
        }
        let Some(fit) = chosen else {
            return Err(match misfit {
                Some(normalized_rms) => ConstellationError::ModelMisfit {
                    normalized_rms,
                    max: cfg.max_normalized_rms,
                    hypotheses: refined,
                },
                None => ConstellationError::TooFewPoints {
                    found: left.len().min(right.len()),
                    needed: 3,
                },
            });
        };
        if let Some(r) = fit.runner_up_chi2
            && r - fit.normal.chi2 < cfg.ambiguity_margin
        {
            return Err(ConstellationError::AmbiguousAssignment {
                best_chi2: fit.normal.chi2,
                runner_up_chi2: r,
            });
        }
        self.finish(
            &fit.model,
            fit.state,
            &fit.normal,
            refined,
            fit.normalized_rms,
            fit.level,
            fit.normal.chi2,
            fit.runner_up_chi2,
        )
    }

    /// The best refined hypothesis with `level` omissions, and the chi^2 of the next one with
    /// a different pose (two that differ only in how a merged blob's LEDs are named give the
    /// same line).
    fn best_at_level<'a>(
        &self,
        blobs: [&'a [SpotObservation]; 2],
        pairs: &PairTable,
        hl: &[(Assignment, usize)],
        hr: &[(Assignment, usize)],
        level: usize,
        refined: &mut usize,
    ) -> Option<LevelFit<'a>> {
        let cfg = &self.config;
        let mut scored: Vec<(f64, Model<'a>, LineState)> = Vec::new();
        for (al, ol) in hl {
            for (ar, or) in hr {
                if ol + or != level {
                    continue;
                }
                // Every LED seen at least once; enough measurements for five parameters with
                // one to spare.
                if (0..3).any(|i| al[i].is_none() && ar[i].is_none()) {
                    continue;
                }
                let mut model = Model {
                    blobs,
                    assignment: [*al, *ar],
                    shares: [[1.0; 3]; 2],
                    signal_chi2: 0.0,
                    spot: [None; 2],
                };
                if 2 * (model.explained(0) + model.explained(1)) < 6 {
                    continue;
                }
                (model.shares, model.signal_chi2) = self.shares(&model, None);
                let (sl, sr) = (model.single_spot(0), model.single_spot(1));
                model.spot = [sl.or(sr), sr.or(sl)];
                let Some(seed) = self.seed(&model, pairs) else {
                    continue;
                };
                (model.shares, model.signal_chi2) = self.shares(&model, Some(&seed));
                let Some(n) = self.normal::<POSE>(&model, &seed) else {
                    continue;
                };
                scored.push((n.chi2, model, seed));
            }
        }
        // A few iterations from the best seeds: a merged blob's centroid stands in for each of
        // its LEDs there, which is pixels off, so seeds are compared again after the fit has
        // pulled them together.
        scored.sort_by(|a, b| a.0.total_cmp(&b.0));
        scored.truncate(PRE_REFINED);
        let mut pre: Vec<(Model<'a>, LineState, Normal<POSE>)> = scored
            .into_iter()
            .filter_map(|(_, model, seed)| {
                let (state, n) = self.refine::<POSE>(&model, seed, 3)?;
                Some((model, state, n))
            })
            .collect();
        pre.sort_by(|a, b| a.2.chi2.total_cmp(&b.2.chi2));
        // The best's chi^2 only falls from here. Another hypothesis matters if refining it
        // could bring it within the ambiguity margin of that (or below it): its quadratic
        // model's minimum, with the predicted gain doubled for safety, says whether it can.
        // One that cannot keeps its pre-refined fit, as it stands almost converged.
        let best_pre = pre.first().map_or(f64::INFINITY, |f| f.2.chi2);
        let mut fits: Vec<(Model<'a>, LineState, Normal<POSE>)> = Vec::new();
        for (k, (mut model, start, n)) in pre.into_iter().take(cfg.refine_best).enumerate() {
            let reach = n.chi2 - 2.0 * n.gauss_newton_gain();
            if k > 0 && reach > best_pre + cfg.ambiguity_margin {
                if n.outside == 0 {
                    fits.push((model, start, n));
                }
                continue;
            }
            (model.shares, model.signal_chi2) = self.shares(&model, Some(&start));
            let Some((state, n)) = self.refine::<POSE>(&model, start, 30) else {
                continue;
            };
            *refined += 1;
            // A blob holds only LEDs that project inside it.
            if n.outside == 0 {
                fits.push((model, state, n));
            }
        }
        fits.sort_by(|a, b| a.2.chi2.total_cmp(&b.2.chi2));
        let mut fits = fits.into_iter();
        let (model, state, normal) = fits.next()?;
        let runner_up_chi2 = fits
            .find(|(_, other, _)| {
                (other.p - state.p).norm() > 1e-3 || other.o.dot(&state.o) < 0.9999
            })
            .map(|(_, _, other)| other.chi2);
        let normalized_rms = (normal.chi2 / normal.residuals.max(1) as f64).sqrt();
        Some(LevelFit {
            model,
            state,
            normal,
            normalized_rms,
            runner_up_chi2,
            level,
        })
    }

    /// The fix of the chosen hypothesis: covariance from the five-parameter fit, LEDs and
    /// spacing from a seven-parameter one.
    fn finish(
        &self,
        model: &Model<'_>,
        state: LineState,
        n: &Normal<POSE>,
        refined: usize,
        normalized_rms: f64,
        omissions: usize,
        cost: f64,
        runner_up_cost: Option<f64>,
    ) -> Result<MergedLineFix, ConstellationError> {
        let cov5 = n.h.try_inverse().ok_or(ConstellationError::Degenerate {
            why: "the blobs do not determine the line's pose",
        })?;
        let [t1, t2] = state.tangents();
        let mut a = SMatrix::<f64, 6, 5>::zeros();
        a.fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&Matrix3::identity());
        a.fixed_view_mut::<3, 1>(3, 3).copy_from(&t1);
        a.fixed_view_mut::<3, 1>(3, 4).copy_from(&t2);
        let cov = a * cov5 * a.transpose();
        // The spacing is measured when the blobs hold enough for seven parameters with one
        // to spare; otherwise it is not (NaN), rather than the constellation's own values.
        let measured = if 2 * (model.explained(0) + model.explained(1)) >= 8 {
            self.refine::<POSE_AND_SPACING>(model, state, 10)
                .map(|(s, _)| s)
        } else {
            None
        };
        let leds = measured.unwrap_or(state).leds();
        let model_leds = state.leds();
        let residual_m = ((0..3)
            .map(|i| (leds[i] - model_leds[i]).norm_squared())
            .sum::<f64>()
            / 3.0)
            .sqrt();
        let assignment: [[Option<usize>; 2]; 3] =
            std::array::from_fn(|i| [0, 1].map(|c| model.assignment[c][i].map(usize::from)));
        let fix = LineFix {
            position_in_left_m: state.p.into(),
            heading_in_left: state.o.into(),
            leds_in_left_m: leds.map(|p| p.into()),
            residual_m,
            segment_lengths_m: if measured.is_some() {
                [(leds[1] - leds[0]).norm(), (leds[2] - leds[1]).norm()]
            } else {
                [f64::NAN; 2]
            },
            covariance: std::array::from_fn(|i| std::array::from_fn(|j| cov[(i, j)])),
            candidates: [0, 1, 2],
            centroids: assignment.map(|a| a.map(|o| o.unwrap_or(usize::MAX))),
            triples_fitted: refined,
            runner_up_residual_m: None,
        };
        Ok(MergedLineFix {
            fix,
            assignment,
            normalized_rms,
            omissions,
            cost,
            runner_up_cost,
        })
    }

    /// Each LED's share of the blob it is in, per image, from the blobs' signals, and the
    /// chi^2 of the LED signals this takes about their mean.
    fn shares(&self, model: &Model<'_>, state: Option<&LineState>) -> ([[f64; 3]; 2], f64) {
        // Each LED's signal in camera c is its intensity b_i times u_ci, the inverse square
        // of its range relative to the mean range (LEDs of one line differ by up to 8 % in
        // range at 2.5 m, which moves a merged blob's mean by a tenth of a pixel); 1 before
        // the pose is known.
        let centres = [
            Vector3::zeros(),
            self.rig.right_from_left.inverse().translation.vector,
        ];
        let u: [[f64; 3]; 2] = match state {
            Some(state) => {
                let leds = state.leds();
                std::array::from_fn(|c| {
                    let r2 = leds.map(|p| (p - centres[c]).norm_squared());
                    let mean = r2.iter().sum::<f64>() / 3.0;
                    r2.map(|v| if v > 0.0 { mean / v } else { 1.0 })
                })
            }
            None => [[1.0; 3]; 2],
        };
        // Least squares for the LED intensities b: each explained blob says
        // S = sum_G u_ci b_i; a weak pull toward the mean fills what the blobs leave open.
        let mut ata = Matrix3::<f64>::zeros();
        let mut atb = Vector3::<f64>::zeros();
        let (mut total, mut leds_seen) = (0.0, 0.0);
        for (c, uc) in u.iter().enumerate() {
            for (o, blob) in model.blobs[c].iter().enumerate() {
                let mut row = Vector3::zeros();
                let mut members = 0.0;
                for i in model.members(c, o) {
                    row[i] = uc[i];
                    members += 1.0;
                }
                if members == 0.0 {
                    continue;
                }
                ata += row * row.transpose();
                atb += row * blob.signal;
                total += blob.signal;
                // The common intensity that explains the signals best, sum S / sum u.
                leds_seen += row.sum();
            }
        }
        let mean = if leds_seen > 0.0 {
            total / leds_seen
        } else {
            1.0
        };
        let prior = 0.01;
        ata += Matrix3::identity() * prior;
        atb += Vector3::repeat(mean * prior);
        let b = ata
            .try_inverse()
            .map(|inv| inv * atb)
            .unwrap_or_else(|| Vector3::repeat(mean))
            .map(|v| v.max(0.05 * mean.max(1e-9)));
        // LEDs driven alike give signals alike: an assignment that needs one LED several
        // times brighter than the others (a blob of two LEDs named as one) pays for it.
        let level = b.mean();
        let spread = self.config.led_signal_spread * level;
        let signal_chi2 = if spread > 0.0 {
            b.iter().map(|v| ((v - level) / spread).powi(2)).sum()
        } else {
            0.0
        };
        let shares = std::array::from_fn(|c| {
            std::array::from_fn(|i| match model.assignment[c][i] {
                Some(o) => {
                    let sum: f64 = model
                        .members(c, usize::from(o))
                        .map(|j| b[j] * u[c][j])
                        .sum();
                    if sum > 0.0 { b[i] * u[c][i] / sum } else { 1.0 }
                }
                None => 0.0,
            })
        });
        (shares, signal_chi2)
    }

    /// A seed: each LED seen in both images triangulated from its blobs, the line through
    /// them (three points: the least-squares line; two: through both).
    fn seed(&self, model: &Model<'_>, pairs: &PairTable) -> Option<LineState> {
        let s = self.constellation.offsets_m();
        let mut points: [Option<Point3<f64>>; 3] = [None; 3];
        for (i, point) in points.iter_mut().enumerate() {
            let (Some(l), Some(r)) = (model.assignment[0][i], model.assignment[1][i]) else {
                continue;
            };
            let t = pairs.get(usize::from(l), usize::from(r))?;
            if !(t.range_a > 0.0 && t.point.z > 0.0) {
                continue;
            }
            // Two blobs of one LED each must meet on an epipolar line: a ray gap of more than
            // a few pixels rules the pairing out before any fitting (most wrong labellings
            // end here). Merged blobs stand for a mean and may miss by their radius.
            let gap_px = t.ray_gap_m * self.rig.left.intrinsics.fx / t.point.z;
            let single = |c: usize, o: u8| model.members(c, usize::from(o)).count() == 1;
            let limit = if single(0, l) && single(1, r) {
                MAX_SINGLE_GAP_PX
            } else {
                MAX_SINGLE_GAP_PX
                    + model.blobs[0].get(usize::from(l))?.radius_px
                    + model.blobs[1].get(usize::from(r))?.radius_px
            };
            if gap_px > limit {
                return None;
            }
            *point = Some(t.point);
        }
        match points {
            [Some(a), Some(b), Some(c)] => {
                let sol =
                    solve_line(&self.constellation, &[a, b, c], &[Matrix3::identity(); 3]).ok()?;
                Some(LineState {
                    p: sol.position.coords,
                    o: sol.heading,
                    s,
                })
            }
            _ => {
                let seen: Vec<(usize, Point3<f64>)> = points
                    .iter()
                    .enumerate()
                    .filter_map(|(i, p)| p.map(|p| (i, p)))
                    .collect();
                let [(i, a), (_, b)] = seen.as_slice() else {
                    return None;
                };
                let o = (b - a).try_normalize(1e-9)?;
                let p = a.coords - o * s[*i];
                Some(LineState { p, o, s })
            }
        }
    }

    /// Normal equations of the whitened blob residuals at `state`: each explained blob's
    /// centroid and, for a blob of several LEDs, its spread (second moments beyond one spot's).
    fn normal<const N: usize>(&self, model: &Model<'_>, state: &LineState) -> Option<Normal<N>> {
        let cfg = &self.config;
        let leds = state.leds();
        let [t1, t2] = state.tangents();
        let bs2 = cfg.brightness_sigma * cfg.brightness_sigma;
        let mut out = Normal {
            h: SMatrix::zeros(),
            g: SVector::zeros(),
            chi2: 0.0,
            residuals: 0,
            outside: 0,
        };
        // Constant in the pose: it ranks hypotheses, not steps.
        out.chi2 += model.signal_chi2;
        out.residuals += 2;
        for c in 0..2 {
            // Each LED's pixel and d pixel / d (P, two angles, lbm, lmf).
            let mut proj: [Option<(Vector2<f64>, SMatrix<f64, 2, N>)>; 3] = [None; 3];
            for i in 0..3 {
                if model.assignment[c][i].is_none() {
                    continue;
                }
                let (u, du) = project(&self.rig, c, &leds[i])?;
                let mut j = SMatrix::<f64, 2, N>::zeros();
                j.fixed_view_mut::<2, 3>(0, 0).copy_from(&du);
                j.set_column(3, &(du * (t1 * state.s[i])));
                j.set_column(4, &(du * (t2 * state.s[i])));
                if N == POSE_AND_SPACING {
                    if i == 0 {
                        j.set_column(5, &(du * (-state.o)));
                    } else if i == 2 {
                        j.set_column(6, &(du * state.o));
                    }
                }
                proj[i] = Some((u, j));
            }
            for (o, blob) in model.blobs[c].iter().enumerate() {
                let mut mean = Vector2::zeros();
                let mut jm = SMatrix::<f64, 2, N>::zeros();
                let mut members = 0;
                for i in model.members(c, o) {
                    let (u, j) = proj[i]?;
                    let w = model.shares[c][i];
                    members += 1;
                    mean += u * w;
                    jm += j * w;
                }
                if members == 0 {
                    continue;
                }
                let mut cov = Matrix2::identity() * (blob.sigma_px * blob.sigma_px);
                // The spread about the mean and its Jacobian (the mean's own motion drops
                // out: sum_i w_i d_i = 0).
                let mut spread = [0.0; 3];
                let mut js = SMatrix::<f64, 3, N>::zeros();
                for i in model.members(c, o) {
                    let (u, j) = proj[i]?;
                    let w = model.shares[c][i];
                    let d = u - mean;
                    if (u - Vector2::from(blob.centroid_px)).norm() > blob.radius_px {
                        out.outside += 1;
                    }
                    cov += d * d.transpose() * (bs2 * w * w);
                    spread[0] += w * d.x * d.x;
                    spread[1] += w * d.y * d.y;
                    spread[2] += w * d.x * d.y;
                    let (jx, jy) = (j.row(0), j.row(1));
                    js.row_mut(0).add_assign(&(jx * (2.0 * w * d.x)));
                    js.row_mut(1).add_assign(&(jy * (2.0 * w * d.y)));
                    js.row_mut(2).add_assign(&((jx * d.y + jy * d.x) * w));
                }
                let info = cov.try_inverse()?;
                let r = Vector2::from(blob.centroid_px) - mean;
                out.chi2 += (r.transpose() * info * r)[(0, 0)];
                out.h += jm.transpose() * info * jm;
                out.g += jm.transpose() * info * r;
                out.residuals += 2;
                if members < 2 {
                    continue;
                }
                let Some(spot) = model.spot[c] else {
                    continue;
                };
                let size = spread[0] + spread[1];
                let sm = cfg.moment_sigma_px2 + cfg.moment_sigma_rel * size;
                let wm = 1.0 / (sm * sm);
                for k in 0..3 {
                    let rk = blob.moments_px2[k] - spot[k] - spread[k];
                    let jk = js.row(k);
                    out.chi2 += rk * rk * wm;
                    out.h += jk.transpose() * jk * wm;
                    out.g += jk.transpose() * (rk * wm);
                }
                out.residuals += 3;
            }
        }
        out.chi2.is_finite().then_some(out)
    }

    /// Levenberg-Marquardt from `state`.
    fn refine<const N: usize>(
        &self,
        model: &Model<'_>,
        mut state: LineState,
        iterations: usize,
    ) -> Option<(LineState, Normal<N>)> {
        let mut n = self.normal::<N>(model, &state)?;
        let mut lambda = 1e-3;
        for _ in 0..iterations {
            if n.gauss_newton_gain() < CONVERGED_GAIN * n.chi2 {
                break;
            }
            let mut h = n.h;
            for k in 0..N {
                h[(k, k)] = h[(k, k)] * (1.0 + lambda) + 1e-12;
            }
            let Some(chol) = h.cholesky() else {
                lambda *= 10.0;
                continue;
            };
            let d = chol.solve(&n.g);
            let next = state.step(&d);
            match self.normal::<N>(model, &next) {
                Some(m) if m.chi2 <= n.chi2 => {
                    let gain = n.chi2 - m.chi2;
                    state = next;
                    n = m;
                    lambda = (lambda * 0.3).max(1e-9);
                    if gain < CONVERGED_GAIN * n.chi2.max(1e-6) || d.norm() < 1e-9 {
                        break;
                    }
                }
                _ => {
                    lambda *= 10.0;
                    if lambda > 1e8 {
                        break;
                    }
                }
            }
        }
        Some((state, n))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Matrix3 as M3;
    use visnav_geom::{CameraModel, Distortion, Intrinsics};

    fn rig() -> StereoRig {
        let k = Intrinsics {
            fx: 686.0,
            fy: 686.0,
            cx: 239.5,
            cy: 319.5,
            skew: 0.0,
        };
        let d = Distortion {
            k1: -0.05,
            ..Distortion::default()
        };
        let cam = CameraModel::new(480, 640, k, d).unwrap();
        StereoRig::from_r_t(cam, cam, &M3::identity(), &Vector3::new(-0.4, 0.0, 0.0)).unwrap()
    }

    /// The blobs of LED groups in camera `c` as a detector sees them: each LED's signal
    /// falls with the square of its range (1000 at the LEDs' mean squared range), a merged
    /// blob's centroid is the signal-weighted mean of its LEDs, its moments one spot's plus
    /// their weighted spread.
    fn blobs(
        rig: &StereoRig,
        c: usize,
        leds: &[Vector3<f64>; 3],
        groups: &[&[usize]],
    ) -> Vec<SpotObservation> {
        let centre = if c == 0 {
            Vector3::zeros()
        } else {
            rig.right_from_left.inverse().translation.vector
        };
        let r2 = leds.map(|p| (p - centre).norm_squared());
        let mean_r2 = r2.iter().sum::<f64>() / 3.0;
        let signal = r2.map(|v| 1000.0 * mean_r2 / v);
        groups
            .iter()
            .map(|g| {
                let total: f64 = g.iter().map(|&i| signal[i]).sum();
                let mut m = Vector2::zeros();
                for &i in *g {
                    m += project(rig, c, &leds[i]).unwrap().0 * (signal[i] / total);
                }
                let mut spread = [0.0; 3];
                for &i in *g {
                    let d = project(rig, c, &leds[i]).unwrap().0 - m;
                    let w = signal[i] / total;
                    spread[0] += w * d.x * d.x;
                    spread[1] += w * d.y * d.y;
                    spread[2] += w * d.x * d.y;
                }
                SpotObservation {
                    centroid_px: [m.x, m.y],
                    signal: total,
                    moments_px2: [0.6 + spread[0], 0.6 + spread[1], spread[2]],
                    sigma_px: 0.05,
                    radius_px: 3.0 + (spread[0] + spread[1]).sqrt() * 2.0,
                }
            })
            .collect()
    }

    #[test]
    fn hypothesis_tables_count_surjections_and_omissions() {
        let three: Vec<_> = image_hypotheses(3, 0);
        assert_eq!(three.len(), 6);
        assert_eq!(image_hypotheses(2, 0).len(), 6);
        assert_eq!(image_hypotheses(1, 0).len(), 1);
        // One omission on two blobs: one LED unseen and a bijection (3 x 2), or one blob
        // stray and all three LEDs in the other (2).
        assert_eq!(
            image_hypotheses(2, 1).iter().filter(|h| h.1 == 1).count(),
            8
        );
    }

    /// A heading along the ray from camera centre `centre` (left frame) through `p`, turned
    /// by `angle` about the vertical.
    fn toward(centre: Vector3<f64>, p: Vector3<f64>, angle: f64) -> Vector3<f64> {
        let d = (p - centre).normalize();
        nalgebra::Rotation3::from_axis_angle(&Vector3::y_axis(), angle) * d
    }

    #[test]
    fn exact_merges_give_the_exact_pose() {
        let rig = rig();
        let line = LineConstellation::micro_rosa_2();
        let fitter = MergedLineFitter::new(&rig, line, MergedFitConfig::default()).unwrap();
        let p = Vector3::new(0.3, 0.8, 6.0);
        let right_centre = rig.right_from_left.inverse().translation.vector;
        let one = |i: usize| vec![i];
        // (heading, left groups, right groups): back and middle 2-4 px apart in one image
        // or in both, all three on one pixel of the left image.
        type Groups = Vec<Vec<usize>>;
        let cases: [(Vector3<f64>, Groups, Groups); 4] = [
            (
                toward(Vector3::zeros(), p, 0.26),
                vec![vec![0, 1], one(2)],
                vec![one(0), one(1), one(2)],
            ),
            (
                toward(right_centre, p, -0.26),
                vec![one(0), one(1), one(2)],
                vec![vec![0, 1], one(2)],
            ),
            (
                toward(Vector3::zeros(), p, 0.0),
                vec![vec![0, 1, 2]],
                vec![one(0), one(1), one(2)],
            ),
            (
                toward(Vector3::zeros(), p, 0.3),
                vec![vec![0, 1], one(2)],
                vec![vec![0, 1], one(2)],
            ),
        ];
        for (o, gl, gr) in &cases {
            let leds = line.offsets_m().map(|s| p + o * s);
            let gl: Vec<&[usize]> = gl.iter().map(Vec::as_slice).collect();
            let gr: Vec<&[usize]> = gr.iter().map(Vec::as_slice).collect();
            let l = blobs(&rig, 0, &leds, &gl);
            let r = blobs(&rig, 1, &leds, &gr);
            let fix = fitter.fit(&l, &r).unwrap();
            let e = (Vector3::from(fix.fix.position_in_left_m) - p).norm();
            assert!(e < 1e-7, "{gl:?} {gr:?}: {e} m, {fix:?}");
            assert!((Vector3::from(fix.fix.heading_in_left) - o).norm() < 1e-7);
            assert_eq!(fix.omissions, 0);
            for (k, len) in fix.fix.segment_lengths_m.iter().enumerate() {
                let truth = [line.lbm_m(), line.lmf_m()][k];
                // Three blobs in all (all LEDs on one left pixel) do not measure the spacing.
                assert!(
                    len.is_nan() || (len - truth).abs() < 1e-6,
                    "segment {k}: {len}"
                );
            }
        }
    }

    #[test]
    fn a_stray_blob_is_left_out() {
        let rig = rig();
        let line = LineConstellation::micro_rosa_2();
        let fitter = MergedLineFitter::new(&rig, line, MergedFitConfig::default()).unwrap();
        let p = Vector3::new(-0.2, 0.5, 5.0);
        let o = Vector3::new(0.9, 0.0, 0.4).normalize();
        let leds = line.offsets_m().map(|s| p + o * s);
        let mut l = blobs(&rig, 0, &leds, &[&[0, 1], &[2]]);
        l.push(SpotObservation {
            centroid_px: [100.0, 200.0],
            signal: 1500.0,
            moments_px2: [0.6, 0.6, 0.0],
            sigma_px: 0.05,
            radius_px: 3.0,
        });
        let r = blobs(&rig, 1, &leds, &[&[0], &[1], &[2]]);
        let fix = fitter.fit(&l, &r).unwrap();
        assert_eq!(fix.omissions, 1);
        let e = (Vector3::from(fix.fix.position_in_left_m) - p).norm();
        assert!(e < 1e-7, "{e} m, {fix:?}");
    }

    #[test]
    fn bad_config_is_an_error() {
        let rig = rig();
        let line = LineConstellation::micro_rosa_2();
        for bad in [
            MergedFitConfig {
                moment_sigma_px2: 0.0,
                ..Default::default()
            },
            MergedFitConfig {
                max_observations: 0,
                ..Default::default()
            },
            MergedFitConfig {
                refine_best: 0,
                ..Default::default()
            },
            MergedFitConfig {
                max_normalized_rms: f64::NAN,
                ..Default::default()
            },
        ] {
            assert!(MergedLineFitter::new(&rig, line, bad).is_err());
        }
        let fitter = MergedLineFitter::new(&rig, line, MergedFitConfig::default()).unwrap();
        assert!(fitter.fit(&[], &[]).is_err());
        let nan = [SpotObservation {
            centroid_px: [f64::NAN, 1.0],
            signal: 1.0,
            moments_px2: [0.6, 0.6, 0.0],
            sigma_px: 0.05,
            radius_px: 3.0,
        }; 3];
        assert!(fitter.fit(&nan, &nan).is_err());
    }
}
