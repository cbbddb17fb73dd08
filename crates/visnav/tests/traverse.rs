//! The lander mission as nodes in one process: the traverse reaches the site around the rocks,
//! the same scenario twice gives byte-identical recordings, and `visnav replay` feeds each
//! node's recording back through the node and gets the same outputs.
#![allow(clippy::unwrap_used, clippy::expect_used, reason = "test helpers")]

use std::process::Command;
use visnav_missions::lander::traverse::{RecordTo, TraverseScenario, run_in_process};

fn scratch(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("visnav-traverse-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

#[test]
fn traverse_reaches_the_site_recordings_are_deterministic_and_replay_identically() {
    let scenario = TraverseScenario {
        duration_s: 40.0,
        ..Default::default()
    };
    let (a, b) = (scratch("a"), scratch("b"));
    let (r, plan) = run_in_process(
        &scenario,
        &RecordTo {
            dir: Some(a.clone()),
        },
        |_| {},
    )
    .unwrap();
    // The figures that matter: it got there, never touched a rock, stayed on the path, and the
    // lander's fixes were as good as its calibration allows (lander evaluate: up to 48 mm).
    // Bounds just above the measured figures (arrived 0.015 m from the site, clearance
    // 0.404 m, cross-track 0.070 m, 81 fixes in the 40 s at 26.2 mm RMS, most of them
    // merged-LED fits while the rover drives toward the lander; the calibration's error, not
    // noise, sets that figure).
    assert!(r.arrived, "{r:?}");
    assert!(
        r.final_distance_to_goal_m < 0.02,
        "{}",
        r.final_distance_to_goal_m
    );
    assert!(
        r.min_hazard_clearance_m > 0.39,
        "came within {} m of a rock",
        r.min_hazard_clearance_m
    );
    assert!(r.max_cross_track_m < 0.08, "{}", r.max_cross_track_m);
    eprintln!(
        "{} fixes, {} mm RMS, {} m from the site, clearance {} m, cross-track {} m",
        r.fixes,
        r.fix_error_rms_mm,
        r.final_distance_to_goal_m,
        r.min_hazard_clearance_m,
        r.max_cross_track_m
    );
    assert!(r.fixes >= 78, "{} fixes", r.fixes);
    assert!(r.fix_error_rms_mm < 27.0, "{} mm", r.fix_error_rms_mm);
    assert_eq!(r.safe_mode_entries, 0);
    assert!(plan.plan.waypoints.len() >= 3);

    // Determinism: the same scenario again writes the same bytes.
    run_in_process(
        &scenario,
        &RecordTo {
            dir: Some(b.clone()),
        },
        |_| {},
    )
    .unwrap();
    for node in ["ground", "vehicle", "lander", "rover"] {
        let (fa, fb) = (
            a.join(format!("{node}.mcap")),
            b.join(format!("{node}.mcap")),
        );
        let (x, y) = (std::fs::read(&fa).unwrap(), std::fs::read(&fb).unwrap());
        assert!(x.len() > 1000, "{node}: {} bytes", x.len());
        assert!(x == y, "{node}: the two runs' recordings differ");
    }

    // Replay through the CLI: each node sends exactly what it recorded.
    for node in ["ground", "vehicle", "lander", "rover"] {
        let out = Command::new(env!("CARGO_BIN_EXE_visnav"))
            .arg("replay")
            .arg(a.join(format!("{node}.mcap")))
            .output()
            .unwrap();
        let stdout = String::from_utf8_lossy(&out.stdout);
        assert!(
            out.status.success(),
            "{node}: {stdout} {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let v: serde_json::Value = serde_json::from_str(stdout.trim()).unwrap();
        assert_eq!(v["identical"], true, "{node}: {v}");
        assert!(v["recorded_outputs"].as_u64().unwrap() > 10, "{node}: {v}");
        assert_eq!(v["recorded_outputs"], v["replayed_outputs"]);
    }
    let _ = std::fs::remove_dir_all(&a);
    let _ = std::fs::remove_dir_all(&b);
}

#[test]
fn a_rock_ground_control_does_not_know_of_stops_the_rover_which_gets_a_new_path_around_it() {
    use visnav_missions::lander::traverse::Hazard;
    let mut scenario = TraverseScenario {
        duration_s: 80.0,
        ..Default::default()
    };
    // On the first leg of the plan (start -> north of the first rock), unknown to the ground.
    let (_, plan) = run_in_process(
        &TraverseScenario {
            duration_s: 0.0,
            ..scenario.clone()
        },
        &RecordTo::default(),
        |_| {},
    )
    .unwrap();
    let (a, b) = (plan.plan.waypoints[0], plan.plan.waypoints[1]);
    let on_path = a + (b - a) * 0.5;
    scenario.unknown_hazards = vec![Hazard {
        centre_m: [on_path.x, on_path.y],
        radius_m: 0.15,
    }];
    let (r, _) = run_in_process(&scenario, &RecordTo::default(), |_| {}).unwrap();
    // The rover's rangefinder stopped it (limit 0.25 m from its nose, 0.1 m ahead of its
    // centre); ground control marked the obstacle, planned around it, and the rover turned
    // onto the new path and got to the site.
    assert!(r.hazard_stop, "no hazard stop");
    assert!(r.safe_mode_entries >= 1);
    assert!(
        r.min_hazard_clearance_m > 0.25,
        "came within {} m of a rock",
        r.min_hazard_clearance_m
    );
    assert!(
        r.arrived,
        "ended {} m from the site; driven {} m; safe entries {}; last truth {:?}, estimate {:?}, fix {:?}, waypoints {:?}",
        r.final_distance_to_goal_m,
        r.driven_m,
        r.safe_mode_entries,
        r.truth.last(),
        r.estimate.last(),
        r.fix_track.last(),
        r.waypoints
    );
    eprintln!(
        "unknown rock: closest {:.3} m from a rock's edge, arrived {:.3} m from the site after {:.1} s",
        r.min_hazard_clearance_m,
        r.final_distance_to_goal_m,
        r.time_to_goal_s.unwrap_or(f64::NAN)
    );
}

#[test]
fn replay_of_a_corrupt_recording_is_a_clear_error() {
    let d = scratch("corrupt");
    std::fs::create_dir_all(&d).unwrap();
    let f = d.join("rover.mcap");
    std::fs::write(&f, b"not an mcap file at all").unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_visnav"))
        .arg("replay")
        .arg(&f)
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("not an MCAP file"), "{err}");
    let _ = std::fs::remove_dir_all(&d);
}
