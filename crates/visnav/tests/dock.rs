//! `visnav dock` end to end: fixes from rendered images against the simulator's truth (the
//! DESIGN.md contract), clear per-image errors, and the experiments' JSON and plots.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "test helpers outside #[test] functions"
)]

mod support;
use support::{tmp, visnav};

/// The default dock scenario's camera as an OpenCV FileStorage YAML.
const CAMERA_YML: &str = "%YAML:1.0\n---\nimage_width: 640\nimage_height: 480\ncamera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n   data: [ 800., 0., 319.5, 0., 800., 239.5, 0., 0., 1. ]\ndistortion_coefficients: !!opencv-matrix\n   rows: 1\n   cols: 5\n   dt: d\n   data: [ 0., 0., 0., 0., 0. ]\n";

#[test]
fn dock_fix_matches_the_simulators_truth_and_reports_bad_images() {
    let dir = tmp("fix");
    let out = visnav(&[
        "sim",
        "render",
        "dock",
        "--out",
        dir.to_str().unwrap(),
        "--frames",
        "3",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let cam = dir.join("cam.yml");
    std::fs::write(&cam, CAMERA_YML).unwrap();
    let truth: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("truth.json")).unwrap()).unwrap();
    let images: Vec<String> = (0..3)
        .map(|k| {
            dir.join(format!("frame_{k:05}_camera.png"))
                .display()
                .to_string()
        })
        .collect();
    let missing = dir.join("missing.png").display().to_string();
    let mut args = vec![
        "dock",
        "fix",
        "--camera",
        cam.to_str().unwrap(),
        "--leds",
        "0.15,0.10",
        "--jsonl",
    ];
    args.extend(images.iter().map(String::as_str));
    args.push(&missing);
    let out = visnav(&args);
    // The missing image fails the run (exit 1, as every batch command) after every line.
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains("1 of 4 images failed") && stderr.contains("missing.png"),
        "{stderr}"
    );
    let lines: Vec<serde_json::Value> = String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(lines.len(), 4);
    for (k, line) in lines.iter().take(3).enumerate() {
        // camera_from_target = world_from_camera^-1 (the target frame is the world's).
        let view = &truth["frames"][k]["views"]["camera"];
        let r: Vec<Vec<f64>> = serde_json::from_value(view["world_from_camera_r"].clone()).unwrap();
        let t: Vec<f64> = serde_json::from_value(view["world_from_camera_t_m"].clone()).unwrap();
        let got: Vec<f64> = serde_json::from_value(line["t_m"].clone()).unwrap();
        for i in 0..3 {
            let want = -(0..3).map(|j| r[j][i] * t[j]).sum::<f64>();
            // 2.5 m away on a 640x480 camera: a millimetre is about 0.03 px of LED spacing.
            assert!(
                (got[i] - want).abs() < 2e-3,
                "frame {k} axis {i}: {got:?} vs {want}"
            );
        }
        let yaw_truth = truth["frames"][k]["vehicles"]["chaser"]["yaw"]
            .as_f64()
            .unwrap();
        let yaw = line["yaw_rad"].as_f64().unwrap();
        assert!((yaw + yaw_truth).abs() < 2e-3, "{yaw} vs {yaw_truth}");
        assert_eq!(line["leds_px"].as_array().unwrap().len(), 3);
        assert_eq!(line["file"], images[k]);
    }
    assert_eq!(lines[3]["file"], missing);
    assert!(
        lines[3]["error"]
            .as_str()
            .unwrap()
            .contains("reading image")
    );

    let bad = visnav(&[
        "dock",
        "fix",
        "--camera",
        cam.to_str().unwrap(),
        "--leds",
        "0.15",
        &images[0],
    ]);
    assert!(!bad.status.success());
    assert!(String::from_utf8_lossy(&bad.stderr).contains("--leds takes A,B"));
}

#[test]
fn dock_runs_the_experiments_and_writes_the_plots() {
    let dir = tmp("run");
    let out = visnav(&[
        "dock",
        "--duration",
        "14",
        "--json",
        "--report",
        dir.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let d = &v["dock"];
    // Within 14 s both controllers bring x within 1 cm (about 9 s), on different propellant.
    let ours = d["x_time_to_1cm_s"].as_f64().unwrap();
    let paper = d["x_time_to_1cm_s_paper_controller"].as_f64().unwrap();
    assert!(ours <= 10.0 && paper <= 10.0, "{d}");
    assert!(
        d["x_propellant_valve_s"].as_f64().unwrap()
            < d["x_propellant_valve_s_paper_controller"].as_f64().unwrap(),
        "{d}"
    );
    for name in [
        "dock_x_regulation_position.svg",
        "dock_x_regulation_jets.svg",
        "dock_z_regulation_position.svg",
        "dock_z_regulation_jets.svg",
        "dock.json",
    ] {
        let text = std::fs::read_to_string(dir.join(name)).unwrap();
        assert!(text.len() > 200, "{name}");
    }
    let short = visnav(&["dock", "--duration", "3"]);
    assert!(!short.status.success());
}
