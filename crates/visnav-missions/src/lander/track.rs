//! Continuous tracking of the rover as it drives away.

use super::experiment::calibration_with_error;
use super::localizer::{FixMode, LanderLocalizer};
use super::simulated::{SensorNoise, SimulatedLander};
use super::source::Measurement;
use anyhow::{Context, Result};
use nalgebra::Vector3;
use serde::Serialize;
use visnav_control::brightness::{BrightnessController, BrightnessControllerConfig, BrightnessLaw};
use visnav_io::markerboard::{Brightness, Ring};
use visnav_pose::constellation::{LineConstellation, LineFix};
use visnav_sim::rng::SimRng;

/// One cycle of continuous tracking.
#[derive(Debug, Clone, Serialize)]
pub struct TrackRecord {
    /// Cycle index.
    pub cycle: usize,
    /// The fix, or why there is none.
    pub fix: Option<LineFix>,
    /// The error message when there is no fix.
    pub error: Option<String>,
    /// How it was obtained.
    pub mode: Option<FixMode>,
    /// Distance of the fixed middle LED from the true one, metres.
    pub error_m: Option<f64>,
    /// The true range of the middle LED from the left camera, metres.
    pub true_range_m: f64,
    /// The board brightness level used (0..63).
    pub brightness: u8,
    /// Mean peak of the left image's LED spots (difference image, grey levels).
    pub spot_peak: Option<f64>,
}
/// Continuous tracking in the `lander` scenario: the rover drives away from the lander on a
/// gentle arc; each cycle the lander sets the board's brightness, acquires an on/off set, fixes
/// and hands the record to `send` (stdout as JSON lines from the CLI; the bus in the runtime).
/// Brightness: open loop, the paper's law at the last fix's range (the true range before the
/// first fix); or with `closed_loop`, the controller that holds the spots' peak and size from
/// the last detection, started from the law.
pub fn track(
    cycles: usize,
    seed: u64,
    closed_loop: bool,
    mut send: impl FnMut(&TrackRecord),
) -> Result<usize> {
    let mut sim = SimulatedLander::new(SensorNoise::On)?;
    let rig = calibration_with_error(sim.true_rig(), seed ^ 0xCA1)?;
    let mut localizer = LanderLocalizer::new(&rig, LineConstellation::micro_rosa_2())?;
    let mut rover = visnav_sim::vehicles::rover::Rover::new(
        visnav_sim::vehicles::rover::RoverParams::default(),
        visnav_sim::vehicles::rover::GroundPose {
            x_m: 3.0,
            y_m: -0.4,
            heading: 0.15,
        },
    )?;
    let mut rng = SimRng::fork(seed, 0x7EAC);
    let mut last_range_m: Option<f64> = None;
    let start = rover.pose();
    sim.place_pose(start.x_m, start.y_m, start.heading);
    let start_range_mm = sim.truth_leds_in_left()[1].coords.norm() * 1000.0;
    let mut controller = BrightnessController::from_distance(
        BrightnessControllerConfig::default(),
        &BrightnessLaw::default(),
        start_range_mm,
    )?;
    let mut fixes = 0;
    for cycle in 0..cycles {
        let pose = rover.pose();
        sim.place_pose(pose.x_m, pose.y_m, pose.heading);
        let truth = sim.truth_leds_in_left();
        let true_range_m = truth[1].coords.norm();
        let range = last_range_m.unwrap_or(true_range_m);
        let level = if closed_loop {
            controller.level()
        } else {
            BrightnessLaw::default().level(range * 1000.0)?
        };
        sim.board()
            .set_brightness(Ring::Outer, Brightness::new(level)?)
            .context("marker board: brightness")?;
        let measured = sim.measure(&mut localizer, seed.wrapping_add(cycle as u64 * 7919));
        let spot = localizer.last_spot();
        controller.update(if measured.is_ok() { spot } else { None });
        let spot_peak = spot.map(|s| s.peak);
        let record = match measured {
            Ok(Measurement { fix, mode, .. }) => {
                fixes += 1;
                last_range_m = Some(Vector3::from(fix.position_in_left_m).norm());
                TrackRecord {
                    cycle,
                    error_m: Some((Vector3::from(fix.position_in_left_m) - truth[1].coords).norm()),
                    fix: Some(fix),
                    error: None,
                    mode: Some(mode),
                    true_range_m,
                    brightness: level,
                    spot_peak,
                }
            }
            Err(e) => TrackRecord {
                cycle,
                fix: None,
                error: Some(format!("{e:#}")),
                mode: None,
                error_m: None,
                true_range_m,
                brightness: level,
                spot_peak,
            },
        };
        send(&record);
        // 2 s between cycles at 0.1 m/s: 0.2 m per cycle, a gentle left arc.
        for _ in 0..20 {
            rover.step(0.098, 0.102, 0.1, &mut rng);
        }
    }
    Ok(fixes)
}
