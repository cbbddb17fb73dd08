//! Fault injection in the follow mission (issue 16): the moving-leader run with the pursuit
//! controller, the follower's camera failing for 1 s from 10 s. For each fault: no sighting
//! while it lasts (a frozen camera's repeated marker is not one), the follower never drives
//! on a stale track, never closes on the leader, and follows again when it clears.
//!
//! `cargo test -p visnav-missions --test follow_faults -- --nocapture` prints the figures.
#![allow(clippy::unwrap_used, reason = "test")]

use visnav_missions::common::faults::FaultWindow;
use visnav_missions::follow::FollowerConfig;
use visnav_missions::follow::experiment::{FollowFault, MovingRun, moving_leader_with_faults};
use visnav_sim::scenario::FollowScenario;

const FROM_S: f64 = 10.0;
const TO_S: f64 = 11.0;

fn run(fault: Option<FollowFault>) -> MovingRun {
    let windows = FaultWindow::seconds(fault, FROM_S, TO_S);
    moving_leader_with_faults(
        FollowScenario::default(),
        FollowerConfig::default(),
        21,
        &windows,
    )
    .unwrap()
}

/// The fault-free run, made once for the tests of this file (they run on parallel threads).
fn baseline() -> &'static MovingRun {
    static BASELINE: std::sync::OnceLock<MovingRun> = std::sync::OnceLock::new();
    BASELINE.get_or_init(|| {
        let baseline = run(None);
        eprintln!("no fault: {:?}", baseline.figures);
        baseline
    })
}

/// A fault that takes the marker away for the window: held safely, then followed again.
fn assert_held_and_recovered(name: &str, fault: FollowFault) {
    let baseline = baseline();
    let b = &baseline.figures;
    let in_window = baseline
        .trace
        .iter()
        .filter(|s| (FROM_S..TO_S).contains(&(s.time_s + 1e-9)))
        .count();
    let lost_after_s = FollowerConfig::default().lost_after_s;
    let r = run(Some(fault));
    let f = &r.figures;
    // Forward speed commanded once the track was older than the follower's limit.
    let stale_speed = r
        .trace
        .iter()
        .filter(|s| s.time_s > FROM_S + lost_after_s + 0.06 && s.time_s < TO_S)
        .map(|s| s.forward_m_s)
        .fold(0.0, f64::max);
    eprintln!("{name}: {f:?}; forward speed on a stale track {stale_speed} m/s");
    // Exactly the frames of the window unseen: none during it, every one after it.
    assert_eq!(f.frames - f.frames_seen, in_window, "{name}");
    assert_eq!(stale_speed, 0.0, "{name}");
    assert!(!f.ended_lost, "{name}: never found the leader again");
    assert!(
        f.min_gap_m >= b.min_gap_m - 0.01,
        "{name}: gap {:.3} m",
        f.min_gap_m
    );
    assert!(
        f.path_error_rms_m <= b.path_error_rms_m + 0.005,
        "{name}: {:.4} m RMS off the trail ({:.4} without the fault)",
        f.path_error_rms_m,
        b.path_error_rms_m
    );
}

#[test]
fn the_fault_free_run_sees_the_marker_in_every_frame() {
    let b = &baseline().figures;
    assert_eq!(b.frames_seen, b.frames);
}

#[test]
fn a_frozen_camera_or_dropped_frames_are_held_safely_and_recovered_from() {
    assert_held_and_recovered("frozen camera", FollowFault::FrozenCamera);
    assert_held_and_recovered("dropped frames", FollowFault::DroppedFrames);
}

#[test]
fn a_hidden_marker_is_held_safely_and_recovered_from_and_a_glint_changes_nothing() {
    assert_held_and_recovered("marker hidden", FollowFault::HiddenMarker);
    // A sun glint in view: not a marker, nothing changes.
    let b = &baseline().figures;
    let r = run(Some(FollowFault::Glint {
        centre_px: [120.0, 100.0],
        radius_px: 6.0,
    }));
    let f = &r.figures;
    eprintln!("glint: {f:?}");
    assert_eq!(f.frames_seen, f.frames);
    assert!((f.path_error_rms_m - b.path_error_rms_m).abs() <= 0.001);
}
