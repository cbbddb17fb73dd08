//! The paper's accuracy experiment on the simulator.
//!
//! [`evaluate`] runs the paper's experiment, 8 placements of the marker plate from 3 to
//! 8 m, 10 measurement cycles each, with the head's calibration off by a realistic amount; the
//! figures of the paper's section 6 (segment-length inaccuracy, position precision, heading
//! precision) plus the true position error the simulator's ground truth allows.

use super::localizer::{FixMode, LanderLocalizer};
use super::simulated::{SensorNoise, SimulatedLander};
use super::source::Measurement;
use anyhow::Result;
use nalgebra::{Rotation3, Vector3};
use serde::Serialize;
use std::time::Duration;
use visnav_geom::{CameraModel, StereoRig};
use visnav_pose::constellation::LineConstellation;
use visnav_sim::rng::SimRng;

/// Where the rover stands for one placement of the experiment.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Placement {
    /// Horizontal distance from the head to the middle LED, metres.
    pub range_m: f64,
    /// Bearing of the middle LED from the head's optical axis, radians (positive left).
    pub bearing: f64,
    /// Rover heading relative to the line of sight, radians.
    pub heading: f64,
    /// Point the LED line straight at the left camera (the rover on a slope facing the lander):
    /// the three LEDs overlap in the left image.
    pub overlap: bool,
}

/// The paper's 8 placements from 3 to 8 m (one of them the overlapping worst case).
pub fn paper_placements() -> Vec<Placement> {
    let d = |range_m: f64, bearing_deg: f64, heading_deg: f64, overlap: bool| Placement {
        range_m,
        bearing: bearing_deg.to_radians(),
        heading: heading_deg.to_radians(),
        overlap,
    };
    vec![
        d(3.0, 8.0, 60.0, false),
        d(3.7, -6.0, 110.0, false),
        d(4.4, 2.0, 0.0, true),
        d(5.1, 10.0, 150.0, false),
        d(5.8, -9.0, 30.0, false),
        d(6.5, 4.0, -70.0, false),
        d(7.5, -3.0, 90.0, false),
        d(8.0, 6.0, 200.0, false),
    ]
}
/// A calibration of `truth` as a careful stereo calibration leaves it: focal lengths off by
/// about 0.1 %, principal points by 0.3 px, k1 by 1 %, the relative rotation by 0.01 deg and
/// the baseline by 0.05 % (one standard deviation each; seeded).
pub fn calibration_with_error(truth: &StereoRig, seed: u64) -> Result<StereoRig> {
    let mut rng = SimRng::new(seed);
    let mut perturb = |c: &CameraModel| {
        let mut c = *c;
        let f = 1.0 + 0.001 * rng.normal();
        c.intrinsics.fx *= f;
        c.intrinsics.fy *= f * (1.0 + 0.0002 * rng.normal());
        c.intrinsics.cx += 0.3 * rng.normal();
        c.intrinsics.cy += 0.3 * rng.normal();
        c.distortion.k1 *= 1.0 + 0.01 * rng.normal();
        c
    };
    let (left, right) = (perturb(&truth.left), perturb(&truth.right));
    let axis = Vector3::new(rng.normal(), rng.normal(), rng.normal());
    let delta = Rotation3::new(axis.normalize() * 0.01f64.to_radians());
    let r = delta.matrix() * truth.r();
    let t = truth.t() * (1.0 + 0.0005 * rng.normal());
    Ok(StereoRig::from_r_t(left, right, &r, &t)?)
}

/// One placement's figures.
#[derive(Debug, Clone, Serialize)]
pub struct PlacementResult {
    /// The placement.
    pub placement: Placement,
    /// Fixes obtained / cycles run.
    pub fixes: usize,
    /// Cycles without a fix.
    pub failed: usize,
    /// Fixes from the model fit of a single set in which LEDs merged in an image.
    pub merged: usize,
    /// Fixes that needed the sequential frames.
    pub sequential: usize,
    /// Precision (paper eq. 6.3): RMS distance of the fixed positions from their mean, mm.
    pub precision_mm: f64,
    /// Heading precision (eq. 6.4): RMS angle of the headings from their mean, degrees.
    pub heading_precision_deg: f64,
    /// Segment-length inaccuracy (eqs. 6.1/6.2): mean |measured - true| of back-middle and
    /// middle-front over the fixes that triangulated every LED on its own (pair and
    /// sequential fixes), mm; NaN when none did.
    pub segment_error_mm: [f64; 2],
    /// The same over the merged-LED fits that measured the spacing (a seven-parameter fit
    /// of the blobs, where a merged blob gives only its LEDs' mean), mm; NaN when none.
    pub merged_segment_error_mm: [f64; 2],
    /// True position error of the mean fix, mm (the simulator knows the truth; the paper
    /// could not measure this).
    pub accuracy_mm: f64,
    /// Mean heading error against the truth, degrees.
    pub heading_error_deg: f64,
}

/// The whole experiment.
#[derive(Debug, Clone, Serialize)]
pub struct Evaluation {
    /// Per placement, in the order run.
    pub placements: Vec<PlacementResult>,
    /// Cycles per placement.
    pub cycles: usize,
    /// Cycles without a fix, all placements.
    pub failed_fixes: usize,
    /// Precision at the 7.5 m placement, mm.
    pub precision_mm_at_7_5m: f64,
    /// Largest per-placement segment-length inaccuracy over the fixes that triangulated every
    /// LED on its own, mm.
    pub segment_inaccuracy_mm: f64,
    /// Largest per-placement segment-length inaccuracy of the merged-LED fits that measured
    /// the spacing (seven-parameter fit), mm; 0 when there were none.
    pub merged_segment_inaccuracy_mm: f64,
    /// Largest per-placement true position error, mm.
    pub max_accuracy_mm: f64,
    /// Fixes per second of the localizer (detection and fit, both cameras, one core;
    /// rendering excluded), over all fixes.
    pub fixes_per_s: f64,
}

/// Mean of summed errors in millimetres; NaN without samples.
fn mean_mm(sum_m: [f64; 2], n: usize) -> [f64; 2] {
    sum_m.map(|s| {
        if n > 0 {
            s / n as f64 * 1000.0
        } else {
            f64::NAN
        }
    })
}

fn mean3(v: &[Vector3<f64>]) -> Vector3<f64> {
    v.iter().sum::<Vector3<f64>>() / v.len().max(1) as f64
}

/// How the head that localizes is calibrated.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Calibration {
    /// Off by what a careful stereo calibration leaves ([`calibration_with_error`], seeded):
    /// the paper's situation.
    WithError,
    /// The true head (isolates the centroid noise).
    Perfect,
}

/// The experiment's settings.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ExperimentConfig {
    /// Measurement cycles per placement (the paper: 10).
    pub cycles: usize,
    /// Seed of every random number (sensor noise, calibration error).
    pub seed: u64,
    /// The localizing head's calibration.
    pub calibration: Calibration,
    /// The cameras' sensor noise.
    pub noise: SensorNoise,
}

impl Default for ExperimentConfig {
    /// The paper's experiment: 10 cycles, seed 1, calibration error and sensor noise on.
    fn default() -> Self {
        Self {
            cycles: 10,
            seed: 1,
            calibration: Calibration::WithError,
            noise: SensorNoise::On,
        }
    }
}

/// Runs the paper's experiment: `config.cycles` measurements at each of the
/// [`paper_placements`]. `progress` is called after each placement.
pub fn evaluate(
    config: &ExperimentConfig,
    mut progress: impl FnMut(usize, usize),
) -> Result<Evaluation> {
    let ExperimentConfig {
        cycles,
        seed,
        calibration,
        noise,
    } = *config;
    let mut sim = SimulatedLander::new(noise)?;
    let rig = match calibration {
        Calibration::Perfect => *sim.true_rig(),
        Calibration::WithError => calibration_with_error(sim.true_rig(), seed ^ 0xCA1)?,
    };
    let line = LineConstellation::micro_rosa_2();
    let mut localizer = LanderLocalizer::new(&rig, line)?;
    let placements = paper_placements();
    let mut results = Vec::with_capacity(placements.len());
    let mut time = Duration::ZERO;
    let mut total_fixes = 0usize;
    for (pi, placement) in placements.iter().enumerate() {
        sim.place(placement);
        let truth = sim.truth_leds_in_left();
        let true_heading = (truth[2] - truth[0]).normalize();
        // Open-loop brightness from the paper's law; the first fix's range is used after.
        sim.set_brightness_for_range(placement.range_m)?;
        let (mut positions, mut headings) = (Vec::new(), Vec::new());
        let (mut seg_err, mut seg_n) = ([[0.0f64; 2]; 2], [0usize; 2]);
        let (mut failed, mut merged, mut sequential) = (0, 0, 0);
        for cycle in 0..cycles {
            let cycle_seed = seed.wrapping_mul(1_000_003) ^ ((pi as u64) << 32) ^ cycle as u64;
            match sim.measure(&mut localizer, cycle_seed) {
                Ok(Measurement {
                    fix,
                    mode,
                    localizer_time,
                }) => {
                    time += localizer_time;
                    positions.push(Vector3::from(fix.position_in_left_m));
                    headings.push(Vector3::from(fix.heading_in_left));
                    let err = [
                        (fix.segment_lengths_m[0] - line.lbm_m()).abs(),
                        (fix.segment_lengths_m[1] - line.lmf_m()).abs(),
                    ];
                    let slot = usize::from(mode == FixMode::Merged);
                    if err.iter().all(|e| e.is_finite()) {
                        seg_err[slot][0] += err[0];
                        seg_err[slot][1] += err[1];
                        seg_n[slot] += 1;
                    }
                    merged += usize::from(mode == FixMode::Merged);
                    sequential += usize::from(mode == FixMode::Sequential);
                }
                Err(e) => {
                    tracing::warn!("placement {pi} cycle {cycle}: no fix: {e:#}");
                    failed += 1;
                }
            }
        }
        let n = positions.len();
        total_fixes += n;
        let mean_p = mean3(&positions);
        let mean_o = mean3(&headings).normalize();
        let precision_mm = if n > 0 {
            (positions
                .iter()
                .map(|p| (p - mean_p).norm_squared())
                .sum::<f64>()
                / n as f64)
                .sqrt()
                * 1000.0
        } else {
            f64::NAN
        };
        let angle =
            |a: &Vector3<f64>, b: &Vector3<f64>| a.dot(b).clamp(-1.0, 1.0).acos().to_degrees();
        let heading_precision_deg = if n > 0 {
            (headings
                .iter()
                .map(|o| angle(o, &mean_o).powi(2))
                .sum::<f64>()
                / n as f64)
                .sqrt()
        } else {
            f64::NAN
        };
        results.push(PlacementResult {
            placement: *placement,
            fixes: n,
            failed,
            merged,
            sequential,
            precision_mm,
            heading_precision_deg,
            segment_error_mm: mean_mm(seg_err[0], seg_n[0]),
            merged_segment_error_mm: mean_mm(seg_err[1], seg_n[1]),
            accuracy_mm: (mean_p - truth[1].coords).norm() * 1000.0,
            heading_error_deg: angle(&mean_o, &true_heading),
        });
        progress(pi + 1, placements.len());
    }
    let at_7_5 = results
        .iter()
        .find(|r| (r.placement.range_m - 7.5).abs() < 1e-9)
        .map(|r| r.precision_mm)
        .unwrap_or(f64::NAN);
    Ok(Evaluation {
        cycles,
        failed_fixes: results.iter().map(|r| r.failed).sum(),
        precision_mm_at_7_5m: at_7_5,
        segment_inaccuracy_mm: results
            .iter()
            .flat_map(|r| r.segment_error_mm)
            .filter(|e| e.is_finite())
            .fold(0.0, f64::max),
        merged_segment_inaccuracy_mm: results
            .iter()
            .flat_map(|r| r.merged_segment_error_mm)
            .filter(|e| e.is_finite())
            .fold(0.0, f64::max),
        max_accuracy_mm: results.iter().map(|r| r.accuracy_mm).fold(0.0, f64::max),
        fixes_per_s: total_fixes as f64 / time.as_secs_f64().max(1e-9),
        placements: results,
    })
}
