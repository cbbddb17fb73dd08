//! The dock mission's closed-loop experiments on the simulator (lockstep runtime with the
//! vehicle, sensor and controller nodes, the noisy sensor, the 640x480 dock camera): the
//! paper's x and z regulation, our controller against the paper's in the same simulation.
//!
//! Measured (seed 7, 30 s runs; `cargo test -p visnav-missions --test dock_closed_loop --
//! --nocapture`):
//!
//! | run | time to 1 cm | held over the last 10 s | propellant (valve-open) |
//! |---|---|---|---|
//! | x, ours | 8.9 s | 0.35 mm | 9.77 s |
//! | x, paper's | 8.7 s | 3.74 mm | 10.40 s |
//! | z, ours | 9.2 s | 0.46 mm | 10.04 s |
//! | z, paper's | 8.7 s | 1.72 mm | 11.00 s |
//!
//! The assertions sit just above these; the bounds are 10 s, 2 mm and less
//! propellant than the paper's controller.
#![allow(clippy::unwrap_used, reason = "test")]

use visnav_missions::dock::{Design, Experiment, RunConfig, RunResult, run};

fn both(experiment: Experiment) -> (RunResult, RunResult) {
    let config = RunConfig::default();
    let ours = run(experiment, Design::Ours, &config).unwrap();
    let paper = run(experiment, Design::Paper, &config).unwrap();
    eprintln!("{} ours: {:?}", experiment.name(), ours.figures);
    eprintln!("{} paper: {:?}", experiment.name(), paper.figures);
    (ours, paper)
}

#[test]
fn x_regulation_reaches_1cm_in_10s_holds_2mm_on_less_propellant() {
    let (ours, paper) = both(Experiment::XRegulation);
    let (o, p) = (ours.figures, paper.figures);
    assert_eq!(o.frames, 301);
    assert!(o.time_to_1cm_s.unwrap() <= 9.2, "{o:?}");
    assert!(o.hold_error_mm <= 0.5, "{o:?}");
    assert!(o.cross_error_mm <= 0.1 && o.hold_yaw_deg <= 0.01, "{o:?}");
    assert!(
        o.propellant_valve_s <= 0.95 * p.propellant_valve_s,
        "{o:?} {p:?}"
    );
    // The paper's controller in the same simulation: as fast, but it cannot hold 2 mm
    // (levels under the minimum pulse are dropped, so small errors are left to drift).
    assert!(p.time_to_1cm_s.unwrap() <= 9.0, "{p:?}");
    assert!(p.hold_error_mm > 3.0, "{p:?}");
    // The jets fired, and the trace records them.
    let fired: f64 = ours.trace.iter().flat_map(|t| t.valves_on_s).sum();
    assert!((fired - o.propellant_valve_s).abs() < 0.02, "{fired}");
}

#[test]
fn z_regulation_from_0_855_to_0_6_m_holds_on_less_propellant() {
    let (ours, paper) = both(Experiment::ZRegulation);
    let (o, p) = (ours.figures, paper.figures);
    assert!(o.time_to_1cm_s.unwrap() <= 9.5, "{o:?}");
    assert!(o.hold_error_mm <= 0.6, "{o:?}");
    assert!(o.cross_error_mm <= 0.1 && o.hold_yaw_deg <= 0.01, "{o:?}");
    assert!(
        o.propellant_valve_s <= 0.93 * p.propellant_valve_s,
        "{o:?} {p:?}"
    );
    assert!(p.hold_error_mm > 1.5, "{p:?}");
    let end = ours.trace.last().unwrap().state;
    assert!((end.z_m + 0.6).abs() < 0.001, "{end:?}");
}
