//! The lander mission end to end on the simulator: the paper's experiment against the goals,
//! glints and merged LEDs, and `visnav localize stereo` on rendered image sets.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "test helpers outside #[test] functions"
)]

use nalgebra::{Point3, Vector3};
use std::path::PathBuf;
use std::process::Command;
use visnav_missions::lander::{
    ExperimentConfig, FixMode, LanderLocalizer, MergedLeds, SensorNoise, SimulatedLander, evaluate,
    paper_placements,
};
use visnav_pose::constellation::LineConstellation;

#[test]
fn paper_experiment_meets_the_goals() {
    // 5 cycles per placement (the demo and BENCHMARKS.md run the paper's 10) keep the test
    // short. Bounds just above the figures measured at 5 cycles (precision 2.72 mm at 7.5 m,
    // segment inaccuracy 2.80 mm of the pair fixes and 3.13 mm of the merged-LED fits (4.32
    // before the localizer learned each blob's centroid noise; issue 11 asks for no worse
    // than the 5.34 mm the one-hot frames gave), worst
    // mean fix 48.4 mm off the truth with the calibration error; the paper's goals are 5, 10
    // and 80 mm).
    let config = ExperimentConfig {
        cycles: 5,
        ..Default::default()
    };
    let e = evaluate(&config, |_, _| {}).unwrap();
    assert_eq!(e.failed_fixes, 0, "{e:#?}");
    assert!(
        e.precision_mm_at_7_5m < 2.9,
        "precision at 7.5 m {} mm",
        e.precision_mm_at_7_5m
    );
    assert!(
        e.segment_inaccuracy_mm < 3.0,
        "segment inaccuracy {} mm",
        e.segment_inaccuracy_mm
    );
    assert!(
        e.merged_segment_inaccuracy_mm < 3.4,
        "merged-fit segment inaccuracy {} mm",
        e.merged_segment_inaccuracy_mm
    );
    // Every set gave its fix from the on/off pair alone: the overlapping placement (all three
    // LEDs on one left pixel) and the 8 m one (two LEDs merged in the right image) by the
    // merged-LED fit, none from the one-LED-at-a-time frames.
    let overlap = e.placements.iter().find(|r| r.placement.overlap).unwrap();
    assert_eq!(overlap.merged, 5);
    assert!(e.placements.iter().all(|r| r.sequential == 0), "{e:#?}");
    // With the calibration error (0.01 deg of relative rotation, 0.3 px of principal point)
    // the mean fix is off by a few centimetres at 7.5 m: stereo depth error grows with range^2.
    assert!(
        e.max_accuracy_mm < 50.0,
        "accuracy {} mm",
        e.max_accuracy_mm
    );
}

fn error_mm(fix_m: [f64; 3], truth: &Point3<f64>) -> f64 {
    (Vector3::from(fix_m) - truth.coords).norm() * 1000.0
}

#[test]
fn a_glint_that_changes_between_frames_does_not_move_the_fix() {
    let mut sim = SimulatedLander::new(SensorNoise::On).unwrap();
    let rig = *sim.true_rig();
    let mut loc = LanderLocalizer::new(&rig, LineConstellation::micro_rosa_2()).unwrap();
    let p = paper_placements()[3];
    sim.place(&p);
    sim.set_brightness_for_range(p.range_m).unwrap();
    let truth = sim.truth_leds_in_left();
    let [mut lon, loff, mut ron, roff] = sim.capture_set([true; 3], 7).unwrap();
    let clean = loc
        .fix_pair(&lon.view(), &loff.view(), &ron.view(), &roff.view())
        .unwrap();
    // A sun glint on a rock, present in the on frames only, 30 px below the middle LED in
    // both images (at the LED's disparity, so it passes the epipolar and range tests and makes
    // extra candidates).
    let l = rig.left.project(&truth[1]).unwrap();
    let r = rig
        .right
        .project(&(rig.right_from_left * truth[1]))
        .unwrap();
    for (img, c) in [(&mut lon, l), (&mut ron, r)] {
        let (gx, gy) = (c.x.round() as u32 - 1, c.y.round() as u32 + 30);
        for dy in 0..3 {
            for dx in 0..3 {
                let idx = ((gy + dy) * 480 + gx + dx) as usize;
                img.as_mut_slice()[idx] = 255;
            }
        }
    }
    let fix = loc
        .fix_pair(&lon.view(), &loff.view(), &ron.view(), &roff.view())
        .unwrap();
    assert!(
        loc.last_candidates() > 3,
        "the glint made no extra candidate"
    );
    assert!(
        (Vector3::from(fix.position_in_left_m) - Vector3::from(clean.position_in_left_m)).norm()
            < 1e-9
    );
    assert!(error_mm(fix.position_in_left_m, &truth[1]) < 10.0);
}

#[test]
fn merged_leds_are_fixed_from_the_single_set_and_the_sequential_frames_agree() {
    let mut sim = SimulatedLander::new(SensorNoise::On).unwrap();
    let rig = *sim.true_rig();
    let mut loc = LanderLocalizer::new(&rig, LineConstellation::micro_rosa_2()).unwrap();
    let p = paper_placements().into_iter().find(|p| p.overlap).unwrap();
    sim.place(&p);
    sim.set_brightness_for_range(p.range_m).unwrap();
    let truth = sim.truth_leds_in_left();
    let [lon, loff, ron, roff] = sim.capture_set([true; 3], 3).unwrap();
    let single = loc
        .fix_set(
            &lon.view(),
            &loff.view(),
            &ron.view(),
            &roff.view(),
            MergedLeds::Fit,
        )
        .unwrap();
    assert_eq!(single.mode, FixMode::Merged);
    // Refused when the merged-LED fit is not wanted (the caller takes one-hot frames).
    assert!(
        loc.fix_set(
            &lon.view(),
            &loff.view(),
            &ron.view(),
            &roff.view(),
            MergedLeds::Refuse,
        )
        .is_err()
    );
    // The lander's measurement with the marker board in the loop takes the same fit and
    // needs no one-hot frames.
    let m = sim.measure(&mut loc, 3).unwrap();
    assert_eq!(m.mode, FixMode::Merged);
    // The one-hot frames, the cross-check, give the same LEDs within millimetres.
    let e = error_mm(single.fix.position_in_left_m, &truth[1]);
    assert!(e < 5.0, "merged fit off by {e} mm");
    let sequential = {
        let mut singles = Vec::new();
        for k in 0..3 {
            let mut lit = [false; 3];
            lit[k] = true;
            singles.push(sim.capture_set(lit, 30 + k as u64).unwrap());
        }
        let l = [0, 1, 2].map(|k| singles[k][0].view());
        let r = [0, 1, 2].map(|k| singles[k][2].view());
        loc.fix_sequential(&l, &loff.view(), &r, &roff.view())
            .unwrap()
    };
    for (k, led) in sequential.leds_in_left_m.iter().enumerate() {
        assert!(
            error_mm(*led, &truth[k]) < 15.0,
            "LED {k}: {} mm",
            error_mm(*led, &truth[k])
        );
    }
    let d = error_mm(
        single.fix.position_in_left_m,
        &Point3::from(sequential.position_in_left_m),
    );
    assert!(d < 5.0, "merged fit and one-hot frames differ by {d} mm");
}

/// Runs `visnav node lander ARGS --jsonl` (alone: with Zenoh, a port of its own and no peers)
/// and returns what it printed, one JSON value per line.
fn lander_node_jsonl(args: &[&std::ffi::OsStr]) -> Vec<serde_json::Value> {
    let out = Command::new(env!("CARGO_BIN_EXE_visnav"))
        .args(["node", "lander", "--jsonl", "--duration", "30"])
        .args(args)
        .args(if cfg!(feature = "zenoh") {
            &["--listen", "0"][..]
        } else {
            &[][..]
        })
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout)
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect()
}

#[test]
fn localize_stereo_cli_on_rendered_sets() {
    let dir = std::env::temp_dir().join(format!("visnav-localize-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let mut sim = SimulatedLander::new(SensorNoise::On).unwrap();
    let rig = *sim.true_rig();
    // The calibration file as stereoCalibrate users save it (no image size: taken from images).
    let calib = visnav_io::StereoCalibration {
        image_size: None,
        k1: rig.left.intrinsics,
        d1: rig.left.distortion,
        k2: rig.right.intrinsics,
        d2: rig.right.distortion,
        r: rig.r(),
        t: rig.t(),
        rectification: None,
    };
    visnav_io::write_stereo(dir.join("stereo.yml"), &calib).unwrap();
    let mut frames = Vec::new();
    let mut truths = Vec::new();
    for (k, p) in paper_placements()
        .iter()
        .filter(|p| !p.overlap)
        .take(3)
        .enumerate()
    {
        sim.place(p);
        sim.set_brightness_for_range(p.range_m).unwrap();
        truths.push(sim.truth_leds_in_left()[1]);
        let set = sim.capture_set([true; 3], 11 + k as u64).unwrap();
        let names =
            ["left_on", "left_off", "right_on", "right_off"].map(|n| format!("{n}_{k}.png"));
        for (img, name) in set.iter().zip(&names) {
            visnav_image::save_u8(dir.join(name), &img.view()).unwrap();
        }
        frames.push(serde_json::json!({"left_on": names[0], "left_off": names[1], "right_on": names[2], "right_off": names[3]}));
    }
    frames.push(serde_json::json!({"left_on": "missing.png", "left_off": "x", "right_on": "y", "right_off": "z"}));
    let sets = serde_json::json!({"frames": frames, "constellation": {"kind": "line", "lbm_m": 0.10, "lmf_m": 0.30}});
    let sets_path: PathBuf = dir.join("sets.json");
    std::fs::write(&sets_path, sets.to_string()).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_visnav"))
        .args([
            "localize",
            "stereo",
            "--calib",
            dir.join("stereo.yml").to_str().unwrap(),
            "--sets",
            sets_path.to_str().unwrap(),
            "--jsonl",
        ])
        .output()
        .unwrap();
    // The missing set fails the run (exit 1, as every batch command) after every line is out.
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains("1 of 4 sets failed") && stderr.contains("missing.png"),
        "{stderr}"
    );
    let lines: Vec<serde_json::Value> = String::from_utf8_lossy(&out.stdout)
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(lines.len(), 4);
    for (line, truth) in lines.iter().zip(&truths) {
        let p: Vec<f64> = line["position_m"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_f64().unwrap())
            .collect();
        let err = error_mm([p[0], p[1], p[2]], truth);
        // One noisy fix with the exact calibration: within a few precision sigmas.
        assert!(err < 15.0, "CLI fix off by {err} mm");
        let h: Vec<f64> = line["heading"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_f64().unwrap())
            .collect();
        assert!((h[0] * h[0] + h[1] * h[1] + h[2] * h[2] - 1.0).abs() < 1e-9);
    }
    assert!(lines[3]["error"].as_str().unwrap().contains("missing.png"));

    // The lander node on the same sets (no simulator, no marker board): one fix per set it
    // can solve, equal to `visnav localize stereo`'s to the last bit, and the node stops by
    // itself when the sets run out (the duration is only a bound).
    let record = dir.join("record");
    let sent = lander_node_jsonl(&[
        "--calib".as_ref(),
        dir.join("stereo.yml").as_os_str(),
        "--sets".as_ref(),
        sets_path.as_os_str(),
        "--record".as_ref(),
        record.as_os_str(),
        "--record-frames".as_ref(),
        dir.join("frames.mcap").as_os_str(),
    ]);
    let fixes: Vec<&serde_json::Value> = sent
        .iter()
        .filter(|m| m["kind"] == "pose_fix")
        .map(|m| &m["message"]["position_m"])
        .collect();
    let expected: Vec<&serde_json::Value> =
        lines.iter().take(3).map(|l| &l["position_m"]).collect();
    assert_eq!(
        fixes, expected,
        "the node's fixes differ from localize stereo's"
    );
    let last_health = sent.iter().rev().find(|m| m["kind"] == "health").unwrap();
    assert_eq!(last_health["message"]["state"], "Stopping", "{last_health}");
    let counters = sent.last().unwrap();
    assert_eq!(counters["node_errors"], 1, "{counters}"); // the set with a missing image
    // Its recording replays identically from the same sets.
    let replay = Command::new(env!("CARGO_BIN_EXE_visnav"))
        .arg("replay")
        .arg(record.join("lander.mcap"))
        .arg("--calib")
        .arg(dir.join("stereo.yml"))
        .arg("--sets")
        .arg(&sets_path)
        .output()
        .unwrap();
    let report: serde_json::Value =
        serde_json::from_str(String::from_utf8_lossy(&replay.stdout).trim()).unwrap();
    assert!(replay.status.success(), "{report}");
    assert_eq!(report["identical"], true, "{report}");
    assert_eq!(report["recorded_outputs"], report["replayed_outputs"]);
    // The frames its source took, recorded to MCAP, localize again to the same fixes.
    let again = lander_node_jsonl(&[
        "--calib".as_ref(),
        dir.join("stereo.yml").as_os_str(),
        "--frames".as_ref(),
        dir.join("frames.mcap").as_os_str(),
    ]);
    let refixed: Vec<serde_json::Value> = again
        .iter()
        .filter(|m| m["kind"] == "pose_fix")
        .map(|m| m["message"]["position_m"].clone())
        .collect();
    let refixed: Vec<&serde_json::Value> = refixed.iter().collect();
    assert_eq!(
        refixed, expected,
        "the recorded frames localize differently"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn continuous_tracking_fixes_every_cycle_as_the_rover_drives() {
    let mut records = Vec::new();
    let fixes = visnav_missions::lander::track(6, 2, false, |r| records.push(r.clone())).unwrap();
    assert_eq!(fixes, 6);
    // Ranges grow (the rover drives away) and the brightness follows the paper's law upward.
    assert!(
        records
            .windows(2)
            .all(|w| w[1].true_range_m > w[0].true_range_m)
    );
    assert!(records.last().unwrap().brightness > records[0].brightness);
    for r in &records {
        // 3 to 4.5 m with a random calibration error: a 3-sigma error of the relative rotation
        // (0.03 deg) and principal points (0.9 px) shifts the disparity by up to ~0.8 px, which
        // is ~5 cm of depth at 4.5 m (z^2 / (f b) per pixel); noise adds millimetres.
        let e = r.error_m.unwrap();
        assert!(e < 0.08, "cycle {}: {e} m", r.cycle);
    }
}

#[test]
fn closed_loop_brightness_holds_the_spot_peak_as_the_range_grows() {
    let mut open = Vec::new();
    visnav_missions::lander::track(8, 3, false, |r| open.push(r.clone())).unwrap();
    let mut closed = Vec::new();
    let fixes = visnav_missions::lander::track(8, 3, true, |r| closed.push(r.clone())).unwrap();
    assert_eq!(fixes, 8);
    // After two cycles to settle, the loop keeps the mean peak near its 200 target (below the
    // 255 clip), and raises the level as the rover drives away.
    for r in closed.iter().skip(2) {
        let peak = r.spot_peak.unwrap();
        assert!(
            (150.0..=250.0).contains(&peak),
            "cycle {}: peak {peak}",
            r.cycle
        );
    }
    assert!(closed.last().unwrap().brightness > closed[2].brightness);
    let spread = |v: &[visnav_missions::lander::TrackRecord]| {
        let p: Vec<f64> = v.iter().skip(2).map(|r| r.spot_peak.unwrap()).collect();
        p.iter().cloned().fold(f64::MIN, f64::max) - p.iter().cloned().fold(f64::MAX, f64::min)
    };
    eprintln!(
        "peak spread open {} closed {}",
        spread(&open),
        spread(&closed)
    );
}
