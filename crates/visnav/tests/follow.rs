//! `visnav follow` on files: frames the simulator rendered for the follow scenario, with the
//! scenario's calibration written as OpenCV's `calibration.yml`, give the marker's pose at the
//! truth; a missing calibration and an empty folder are clear errors.
#![allow(clippy::unwrap_used, clippy::expect_used, reason = "test")]

mod support;
use support::{tmp, visnav};

/// The follow scenario's camera as OpenCV's calibration sample writes it.
const CALIBRATION: &str = "%YAML:1.0
---
image_width: 640
image_height: 480
camera_matrix: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 612., 0., 319.5, 0., 612., 239.5, 0., 0., 1. ]
distortion_coefficients: !!opencv-matrix
   rows: 1
   cols: 5
   dt: d
   data: [ 0.12, -0.25, 0., 0., 0. ]
";

#[test]
fn follow_on_rendered_frames_finds_the_leader_at_the_truth() {
    let dir = tmp("frames");
    let frames = dir.join("frames");
    let out = visnav(&[
        "sim",
        "render",
        "follow",
        "--frames",
        "6",
        "--out",
        frames.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let calib = dir.join("calibration.yml");
    std::fs::write(&calib, CALIBRATION).unwrap();
    let truth: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(frames.join("truth.json")).unwrap()).unwrap();
    let out = visnav(&[
        "follow",
        "--frames",
        frames.to_str().unwrap(),
        "--calib",
        calib.to_str().unwrap(),
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let lines: Vec<serde_json::Value> = String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(lines.len(), 6);
    let mut worst: f64 = 0.0;
    for (k, line) in lines.iter().enumerate() {
        let t = &truth["frames"][k]["views"]["camera"]["quads"][0]["camera_from_quad_t_m"];
        let leader = &line["leader"];
        assert_eq!(leader["id"], 0, "{line}");
        for i in 0..3 {
            let e = (leader["t_m"][i].as_f64().unwrap() - t[i].as_f64().unwrap()).abs();
            worst = worst.max(e);
        }
        let d = leader["distance_m"].as_f64().unwrap();
        assert!((0.6..0.8).contains(&d), "{line}");
        assert!(line["command"]["forward_m_s"].as_f64().unwrap().is_finite());
    }
    eprintln!("worst position error {worst} m");
    // Measured 0.77 mm at 0.7 m (the marker 60 px wide, sensor noise).
    assert!(worst < 0.001, "worst position error {worst} m");
    // Bad input: no calibration, an empty folder.
    let out = visnav(&["follow", "--frames", frames.to_str().unwrap()]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("--calib"));
    let empty = dir.join("empty");
    std::fs::create_dir_all(&empty).unwrap();
    let out = visnav(&[
        "follow",
        "--frames",
        empty.to_str().unwrap(),
        "--calib",
        calib.to_str().unwrap(),
    ]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("no images"));
    let _ = std::fs::remove_dir_all(&dir);
}
