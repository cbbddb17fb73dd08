//! Fault injection in the approach mission (issue 16): the closed loop from 10 m with the
//! navcam pair failing on captures 10-12 (three captures in a row). For each fault: the rover
//! holds still instead of stepping on a pair it cannot trust (a frozen pair is the same image
//! as the capture before; a target the tracker refuses is not followed), takes the pair again,
//! and reaches the rock as without the fault.
//!
//! `cargo test -p visnav-missions --test approach_faults -- --nocapture` prints the figures.
#![allow(clippy::unwrap_used, reason = "test")]

use visnav_missions::approach::closed_loop::{
    ApproachFault, ApproachFaultWindow, ApproachRun, run_approach_with_faults,
};
use visnav_missions::approach::{ApproachLoopConfig, run_approach};

fn run(fault: ApproachFault) -> ApproachRun {
    let window = ApproachFaultWindow {
        fault,
        frames: 10..13,
    };
    run_approach_with_faults(&ApproachLoopConfig::default(), &[window]).unwrap()
}

#[test]
fn the_rover_holds_on_a_pair_it_cannot_use_and_still_reaches_the_rock() {
    let config = ApproachLoopConfig::default();
    let baseline = run_approach(&config).unwrap();
    let summary = |r: &ApproachRun| {
        format!(
            "{} steps, {} holds, arrived {}, final distance {:.3} m, max pixel error {:.2} px, \
             max goal error {:.3} m",
            r.steps.len(),
            r.holds,
            r.arrived,
            r.final_distance_m,
            r.max_pixel_error_px,
            r.max_goal_error_m
        )
    };
    eprintln!("no fault: {}", summary(&baseline));
    assert_eq!(baseline.holds, 0);
    // The largest tracked-minus-true pixel distance measured: 3.35 px after a frozen or
    // dropped pair (3.62 without a fault: a retake's noise differs); 8.39 px once after the
    // occluded rock was taken up again.
    for (name, fault, max_px) in [
        ("frozen camera", ApproachFault::FrozenCamera, 3.7),
        ("dropped frames", ApproachFault::DroppedFrames, 3.7),
        ("target occluded", ApproachFault::OccludedTarget(40.0), 8.5),
    ] {
        let r = run(fault);
        eprintln!("{name}: {}", summary(&r));
        // Each spoiled capture is a hold: no step was taken on it.
        assert_eq!(r.holds, 3, "{name}");
        // A retake has its own sensor noise, so the steps may differ by one.
        assert!(r.steps.len().abs_diff(baseline.steps.len()) <= 1, "{name}");
        assert!(r.arrived, "{name}");
        assert!(
            r.max_pixel_error_px < max_px,
            "{name}: {:.2} px",
            r.max_pixel_error_px
        );
        assert!(
            (r.final_distance_m - config.stop_range_m).abs() < 0.01,
            "{name}: {:.3} m",
            r.final_distance_m
        );
        assert!(
            r.max_goal_error_m <= baseline.max_goal_error_m + 0.01,
            "{name}: goal {:.3} m off",
            r.max_goal_error_m
        );
    }
}
