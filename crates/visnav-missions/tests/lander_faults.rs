//! Fault injection in the lander mission (issue 16): the traverse in one process, on simulated
//! time, with the lander's images failing for 4 s while the rover drives. For each fault: the
//! lander sends no wrong fix and says what it lost in its health, the rover holds while its
//! fixes are stale, and both recover when the fault clears.
//!
//! `cargo test -p visnav-missions --test lander_faults -- --nocapture` prints the figures.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "test helpers outside #[test] functions"
)]

use visnav_bus::{HealthReason, Message};
use visnav_missions::lander::nodes::lander::LanderNode;
use visnav_missions::lander::source::{FaultWindow, FaultySource, LanderFault};
use visnav_missions::lander::topics;
use visnav_missions::lander::traverse::{
    RecordTo, TraverseScenario, run_with_lander, world_from_left,
};

/// The fault's window, seconds of the traverse (the rover drives from about 2 s on).
const FROM_S: f64 = 12.0;
const TO_S: f64 = 16.0;

/// What one run showed.
#[derive(Debug)]
struct Figures {
    /// Fixes sent while the fault was on (after its first cycle).
    fixes_during: usize,
    /// The largest ground error of any fix of the run, mm.
    max_fix_error_mm: f64,
    /// From the fault's start to the lander's first `DeviceLost` health report, s.
    lander_lost_after_s: Option<f64>,
    /// From the last fix before the fault to the rover's first status in safe mode, s.
    rover_held_after_s: Option<f64>,
    /// Largest commanded speed while the rover's newest fix was older than 1 s, m/s.
    speed_while_stale: f64,
    /// From the fault's end to the next fix, s.
    first_fix_after_s: Option<f64>,
    /// From the fault's end to the rover driving out of safe mode again, s.
    resumed_after_s: Option<f64>,
    /// The rover reached the site.
    arrived: bool,
}

fn run(fault: Option<LanderFault>) -> Figures {
    let scenario = TraverseScenario {
        duration_s: 40.0,
        ..TraverseScenario::default()
    };
    let (source, localizer) = LanderNode::simulated_parts(scenario.seed).unwrap();
    let windows = FaultWindow::seconds(fault, FROM_S, TO_S);
    let lander = LanderNode::new(
        Box::new(FaultySource::new(Box::new(source), windows)),
        localizer,
    );
    let world_from_left = world_from_left().unwrap();
    let mut truth: Vec<(f64, [f64; 2])> = Vec::new();
    let mut fixes: Vec<(f64, f64)> = Vec::new(); // (time, ground error m)
    let mut lander_lost: Option<f64> = None;
    let mut status: Vec<(f64, bool, f64)> = Vec::new(); // (time, safe, commanded speed)
    let t_s = |ns: u64| ns as f64 * 1e-9;
    let (result, _) = run_with_lander(
        &scenario,
        lander,
        &RecordTo::default(),
        |now, topic, message| match (topic, message) {
            (topics::TRUTH, Message::PoseFix(f)) => {
                let p = f.position_in_reference_m;
                truth.push((t_s(f.time_of_validity_ns), [p[0], p[1]]));
            }
            (topics::FIX, Message::PoseFix(f)) => {
                let t = t_s(f.time_of_validity_ns);
                let p = world_from_left * f.position_in_reference();
                let seen = truth.iter().rev().find(|(tt, _)| *tt <= t + 1e-9);
                let e = seen.map_or(f64::INFINITY, |(_, q)| (p.x - q[0]).hypot(p.y - q[1]));
                fixes.push((t, e));
            }
            (topics::LANDER_HEALTH, Message::Health(h))
                if h.reason == HealthReason::DeviceLost && lander_lost.is_none() =>
            {
                lander_lost = Some(t_s(now));
            }
            (topics::STATUS, Message::RoverStatus(s)) => {
                status.push((t_s(s.time_ns), s.safe_mode, s.command_forward_m_per_s));
            }
            _ => {}
        },
        |_| {},
    )
    .unwrap();
    let last_before = fixes
        .iter()
        .rev()
        .find(|(t, _)| *t < FROM_S)
        .map(|(t, _)| *t)
        .unwrap();
    let first_after = fixes.iter().find(|(t, _)| *t >= TO_S).map(|(t, _)| *t);
    let newest_fix_at = |t: f64| {
        fixes
            .iter()
            .rev()
            .find(|(tf, _)| *tf <= t)
            .map_or(f64::NEG_INFINITY, |(tf, _)| *tf)
    };
    Figures {
        fixes_during: fixes
            .iter()
            .filter(|(t, _)| *t >= FROM_S + 0.5 && *t < TO_S)
            .count(),
        max_fix_error_mm: 1e3 * fixes.iter().map(|(_, e)| *e).fold(0.0, f64::max),
        lander_lost_after_s: lander_lost.map(|t| t - FROM_S),
        rover_held_after_s: status
            .iter()
            .find(|(t, safe, _)| *t > last_before && *safe)
            .map(|(t, _, _)| t - last_before),
        speed_while_stale: status
            .iter()
            .filter(|(t, _, _)| *t - newest_fix_at(*t) > 1.0)
            .map(|(_, _, v)| *v)
            .fold(0.0, f64::max),
        first_fix_after_s: first_after.map(|t| t - TO_S),
        resumed_after_s: status
            .iter()
            .find(|(t, safe, v)| *t >= TO_S && !*safe && *v > 0.0)
            .map(|(t, _, _)| t - TO_S),
        arrived: result.arrived,
    }
}

/// A fault that takes the lander's fixes away: no wrong fix, the lander says so, the rover
/// holds, and both recover.
fn assert_holds_and_recovers(name: &str, fault: LanderFault, baseline: &Figures) {
    let f = run(Some(fault));
    eprintln!("{name}: {f:?}");
    assert_eq!(f.fixes_during, 0, "{name}: fixes during the fault");
    assert!(
        f.max_fix_error_mm <= baseline.max_fix_error_mm + 1.0,
        "{name}: a fix {:.1} mm off (without the fault {:.1})",
        f.max_fix_error_mm,
        baseline.max_fix_error_mm
    );
    // Simulated time, in lockstep: these are exact. The second failed 2 Hz cycle (the first
    // is at the fault's start) reports it.
    let lost = f.lander_lost_after_s.expect("the lander never reported it");
    assert!(lost <= 0.51, "{name}: reported {lost:.2} s after the start");
    // The rover's staleness limit is 0.8 s; it ticks at 10 Hz.
    let held = f.rover_held_after_s.expect("the rover never held");
    assert!(held <= 0.91, "{name}: held {held:.2} s after the last fix");
    assert_eq!(f.speed_while_stale, 0.0, "{name}: drove on a stale fix");
    // The first cycle after the fault fixes, and the rover drives on the same tick.
    let fix = f.first_fix_after_s.expect("no fix after the fault");
    assert!(fix <= 0.01, "{name}: first fix {fix:.2} s after the fault");
    let resumed = f.resumed_after_s.expect("the rover never resumed");
    assert!(
        resumed <= 0.11,
        "{name}: resumed {resumed:.2} s after the fault"
    );
    assert!(f.arrived, "{name}: did not arrive");
}

/// The fault-free run, made once for the tests of this file (they run on parallel threads).
fn baseline() -> &'static Figures {
    static BASELINE: std::sync::OnceLock<Figures> = std::sync::OnceLock::new();
    BASELINE.get_or_init(|| {
        let baseline = run(None);
        eprintln!("no fault: {baseline:?}");
        baseline
    })
}

#[test]
fn the_fault_free_traverse_fixes_throughout_and_arrives() {
    let baseline = baseline();
    assert!(baseline.arrived && baseline.fixes_during >= 7);
    assert!(baseline.lander_lost_after_s.is_none());
}

#[test]
fn a_camera_that_freezes_drops_or_duplicates_frames_is_noticed_held_and_recovered_from() {
    for (name, fault) in [
        ("frozen camera", LanderFault::FrozenCamera),
        ("dropped frames", LanderFault::DroppedFrames),
        ("duplicated frames", LanderFault::DuplicatedFrames),
    ] {
        assert_holds_and_recovers(name, fault, baseline());
    }
}

#[test]
fn a_stuck_board_or_an_occluded_led_is_noticed_held_and_recovered_from() {
    for (name, fault) in [
        ("stuck marker board", LanderFault::StuckBoard),
        ("occluded middle LED", LanderFault::OccludedLed(1)),
    ] {
        assert_holds_and_recovers(name, fault, baseline());
    }
}

/// Sun glints that look like LEDs.
#[test]
fn sun_glints_that_look_like_leds_make_no_wrong_fix() {
    let baseline = baseline();
    let glint = |flashing| LanderFault::Glint {
        camera: 0,
        centre_px: [300.0, 250.0],
        radius_px: 2.5,
        flashing,
    };
    // A static glint cancels in the on/off difference: nothing changes.
    let f = run(Some(glint(false)));
    eprintln!("static glint: {f:?}");
    assert_eq!(f.fixes_during, baseline.fixes_during);
    assert!(f.lander_lost_after_s.is_none() && f.rover_held_after_s.is_none());
    assert!(f.max_fix_error_mm <= baseline.max_fix_error_mm + 1.0);
    // One that flashes with the LEDs is an extra blob in one camera: never a wrong fix.
    let f = run(Some(glint(true)));
    eprintln!("flashing glint: {f:?}");
    assert!(
        f.max_fix_error_mm <= baseline.max_fix_error_mm + 1.0,
        "a fix {:.1} mm off (without the glint {:.1})",
        f.max_fix_error_mm,
        baseline.max_fix_error_mm
    );
    assert!(f.arrived);
}
