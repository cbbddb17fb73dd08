//! Fault injection in the dock mission (issue 16): the x-regulation experiment in lockstep,
//! the sensor's camera failing from 8 s to 12 s. For each fault: no wrong fix, the sensor says
//! what it lost, the jets close while the controller has no fresh fix, and the chaser regulates
//! again after the fault.
//!
//! `cargo test -p visnav-missions --test dock_faults -- --nocapture` prints the figures.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "test helpers outside #[test] functions"
)]

use visnav_bus::{Actuation, HealthReason, Message};
use visnav_missions::common::faults::FaultWindow;
use visnav_missions::dock::controller::Design;
use visnav_missions::dock::experiment::{Experiment, RunConfig, run_observed};
use visnav_missions::dock::faults::{DockFault, FaultyDockCamera};
use visnav_missions::dock::sensor::chaser_pose_from_message;
use visnav_missions::dock::topics;

const FROM_S: f64 = 8.0;
const TO_S: f64 = 12.0;
/// The controller's fix timeout, s (`ControllerConfig::fix_timeout_s`).
const FIX_TIMEOUT_S: f64 = 0.5;

#[derive(Debug)]
struct Figures {
    /// Fixes sent while the fault was on.
    fixes_during: usize,
    /// The largest position error of any fix of the run, mm.
    max_fix_error_mm: f64,
    /// From the fault's start to the sensor's `DeviceLost` report, s.
    sensor_lost_after_s: Option<f64>,
    /// Jet commands that fired while the newest fix was older than the timeout plus one
    /// control period.
    fired_while_stale: usize,
    /// From the fault's end to the next fix, s.
    first_fix_after_s: Option<f64>,
    /// Largest regulated error over the last 10 s of the run, mm.
    hold_error_mm: f64,
}

fn run(fault: Option<DockFault>) -> Figures {
    let windows = FaultWindow::seconds(fault, FROM_S, TO_S);
    let mut fixes: Vec<(f64, f64, f64)> = Vec::new(); // (time, x, z)
    let mut jets: Vec<(f64, bool)> = Vec::new(); // (time, firing)
    let mut lost: Option<f64> = None;
    let t_s = |ns: u64| ns as f64 * 1e-9;
    let result = run_observed(
        Experiment::XRegulation,
        Design::Ours,
        // Long enough that the last 10 s measure the regulation regained after the fault.
        &RunConfig {
            duration_s: 40.0,
            ..RunConfig::default()
        },
        |camera| Box::new(FaultyDockCamera::new(camera, windows)),
        |now, topic, message| match (topic, message) {
            (topics::FIX, Message::PoseFix(f)) => {
                let (pose, _) = chaser_pose_from_message(f).unwrap();
                fixes.push((t_s(f.time_of_validity_ns), pose.x_m, pose.z_m));
            }
            (topics::JETS, Message::ActuatorCommand(c)) => {
                let firing = matches!(c.actuation, Actuation::Jets { duty } if duty.iter().any(|d| *d > 0.0));
                jets.push((t_s(c.issued_ns), firing));
            }
            (topics::SENSOR_HEALTH, Message::Health(h))
                if h.reason == HealthReason::DeviceLost && lost.is_none() =>
            {
                lost = Some(t_s(now));
            }
            _ => {}
        },
    )
    .unwrap();
    let truth_at = |t: f64| {
        result
            .trace
            .iter()
            .min_by(|a, b| (a.time_s - t).abs().total_cmp(&(b.time_s - t).abs()))
            .map(|s| (s.state.x_m, s.state.z_m))
            .unwrap()
    };
    let newest_fix = |t: f64| {
        fixes
            .iter()
            .rev()
            .find(|(tf, _, _)| *tf <= t)
            .map_or(f64::NEG_INFINITY, |f| f.0)
    };
    Figures {
        fixes_during: fixes
            .iter()
            .filter(|(t, _, _)| (FROM_S + 0.2..TO_S).contains(t))
            .count(),
        max_fix_error_mm: 1e3
            * fixes
                .iter()
                .map(|(t, x, z)| {
                    let (tx, tz) = truth_at(*t);
                    (x - tx).hypot(z - tz)
                })
                .fold(0.0, f64::max),
        sensor_lost_after_s: lost.map(|t| t - FROM_S),
        fired_while_stale: jets
            .iter()
            .filter(|(t, firing)| *firing && *t - newest_fix(*t) > FIX_TIMEOUT_S + 0.21)
            .count(),
        first_fix_after_s: fixes
            .iter()
            .find(|(t, _, _)| *t >= TO_S)
            .map(|(t, _, _)| t - TO_S),
        hold_error_mm: result.figures.hold_error_mm,
    }
}

#[test]
fn every_dock_camera_fault_is_noticed_the_jets_close_and_the_chaser_regulates_again() {
    let baseline = run(None);
    eprintln!("no fault: {baseline:?}");
    assert!(baseline.fixes_during >= 30, "{baseline:?}");
    assert!(baseline.sensor_lost_after_s.is_none());
    for (name, fault) in [
        ("frozen camera", DockFault::FrozenCamera),
        ("dropped frames", DockFault::DroppedFrames),
        ("the left LED hidden", DockFault::HiddenLed(0)),
    ] {
        let f = run(Some(fault));
        eprintln!("{name}: {f:?}");
        assert_eq!(f.fixes_during, 0, "{name}");
        assert!(
            f.max_fix_error_mm <= baseline.max_fix_error_mm + 0.1,
            "{name}: {f:?}"
        );
        let lost = f.sensor_lost_after_s.expect("the sensor never reported it");
        // Lockstep, so exact: the second failed 10 Hz frame reports it.
        assert!(lost <= 0.11, "{name}: {lost:.2} s");
        assert_eq!(f.fired_while_stale, 0, "{name}: jets fired on a stale fix");
        let first = f.first_fix_after_s.expect("no fix after the fault");
        assert!(first <= 0.11, "{name}: {first:.2} s");
        // Drifting with the jets closed for 4 s: regulated again, to 0.22 mm (0.04 without
        // the fault) over the last 10 s.
        assert!(
            f.hold_error_mm <= 0.3,
            "{name}: held to {:.2} mm",
            f.hold_error_mm
        );
    }
    // An IR reflection away from the LEDs: a fourth blob. The sensor takes exactly three, so
    // it degrades to no fix, never a wrong one, and the chaser holds as above.
    let f = run(Some(DockFault::Glint {
        centre_px: [500.0, 120.0],
        radius_px: 3.0,
    }));
    eprintln!("glint: {f:?}");
    assert!(
        f.max_fix_error_mm <= baseline.max_fix_error_mm + 0.1,
        "{f:?}"
    );
    assert_eq!(f.fired_while_stale, 0);
    assert!(f.hold_error_mm <= 0.3, "{f:?}");
}
