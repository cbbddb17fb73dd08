//! The `visnav` binary end to end: real files in, JSON and files out, clear errors.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "test helpers outside #[test] functions"
)]

mod support;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use support::{realdata, tmp, visnav};

fn json(out: &Output) -> serde_json::Value {
    assert!(
        out.status.success(),
        "stderr: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("stdout is one JSON object")
}

#[test]
fn help_and_version() {
    let out = visnav(&["--help"]);
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    for sub in ["demo", "camera", "stereo", "sim"] {
        assert!(text.contains(sub), "--help lacks {sub}");
    }
    assert!(visnav(&["--version"]).status.success());
}

#[test]
fn camera_show_reads_opencv_files() {
    let file =
        realdata().join("opencv_stereo_chessboard_9x6/opencv_samples_data/left_intrinsics.yml");
    let v = json(&visnav(&["camera", "show", file.to_str().unwrap()]));
    assert_eq!(
        v["camera_matrix"][0][0].as_f64().unwrap(),
        535.915_733_961_632
    );
    assert_eq!(v["width"], 640);
    assert_eq!(v["distortion_coefficients"].as_array().unwrap().len(), 5);
}

#[test]
fn camera_convert_round_trips_through_xml_and_ros() {
    let dir = tmp("convert");
    let src = realdata().join("opencv_contrib_aruco_tutorial/samples/tutorial_camera_charuco.yml");
    let xml = dir.join("c.xml");
    let ros = dir.join("c_ros.yaml");
    let yml = dir.join("c.yml");
    assert!(
        visnav(&[
            "camera",
            "convert",
            src.to_str().unwrap(),
            xml.to_str().unwrap()
        ])
        .status
        .success()
    );
    assert!(
        visnav(&[
            "camera",
            "convert",
            xml.to_str().unwrap(),
            ros.to_str().unwrap(),
            "--to",
            "ros"
        ])
        .status
        .success()
    );
    assert!(
        visnav(&[
            "camera",
            "convert",
            ros.to_str().unwrap(),
            yml.to_str().unwrap()
        ])
        .status
        .success()
    );
    let a = json(&visnav(&["camera", "show", src.to_str().unwrap()]));
    let b = json(&visnav(&["camera", "show", yml.to_str().unwrap()]));
    assert_eq!(a["camera_matrix"], b["camera_matrix"]);
    assert_eq!(a["distortion_coefficients"], b["distortion_coefficients"]);
    assert_eq!(b["format"], "opencv");
}

#[test]
fn bad_files_give_a_clear_error_and_a_failing_status() {
    let dir = tmp("bad");
    let cases = [
        (
            "truncated.yml",
            "%YAML:1.0\n---\ncamera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n   data: [ 1., 0., 2. ]\n",
        ),
        ("garbage.yml", "\u{1}\u{2}\u{3} not a calibration [[["),
        ("empty.yml", ""),
    ];
    for (name, text) in cases {
        let path = dir.join(name);
        std::fs::write(&path, text).unwrap();
        let out = visnav(&["camera", "show", path.to_str().unwrap()]);
        assert!(!out.status.success(), "{name} accepted");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(
            err.contains("error:") && err.contains(name),
            "{name}: {err}"
        );
        assert!(out.stdout.is_empty(), "{name}: wrote to stdout");
    }
    let out = visnav(&["camera", "show", "/nonexistent/cam.yml"]);
    assert!(!out.status.success());
}

#[test]
fn stereo_rectify_writes_p1_p2_q_with_the_baseline() {
    let dir = tmp("rectify");
    let calib =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../visnav-io/tests/data/opencv/stereo.yml");
    let out = dir.join("rect.yml");
    let v = json(&visnav(&[
        "stereo",
        "rectify",
        "--calib",
        calib.to_str().unwrap(),
        "--alpha",
        "0",
        "--out",
        out.to_str().unwrap(),
    ]));
    let fx = v["P1"][0][0].as_f64().unwrap();
    let tx = v["P2"][0][3].as_f64().unwrap();
    let baseline = v["baseline_m"].as_f64().unwrap();
    // P2[0][3] = -fx' * baseline for a horizontal rig.
    assert!(
        (tx + fx * baseline).abs() < 1e-6 * fx,
        "{tx} vs {}",
        -fx * baseline
    );
    let text = std::fs::read_to_string(&out).unwrap();
    for key in ["K1", "D1", "R", "T", "R1", "R2", "P1", "P2", "Q"] {
        assert!(text.contains(&format!("\n{key}:")), "{key} missing");
    }
}

#[test]
fn sim_render_writes_frames_and_truth() {
    let dir = tmp("sim");
    let v = json(&visnav(&[
        "sim",
        "render",
        "dock",
        "--frames",
        "2",
        "--out",
        dir.to_str().unwrap(),
    ]));
    assert_eq!(v["frames"], 2);
    let truth: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("truth.json")).unwrap()).unwrap();
    let frames = truth["frames"].as_array().unwrap();
    assert_eq!(frames.len(), 2);
    let file = frames[1]["views"]["camera"]["file"].as_str().unwrap();
    let img = visnav_image::load_gray_u8(dir.join(file)).unwrap();
    assert_eq!(img.size(), (640, 480));
    assert_eq!(
        frames[0]["views"]["camera"]["leds"]
            .as_array()
            .unwrap()
            .len(),
        3
    );
    let out = visnav(&["sim", "render", "nowhere", "--out", dir.to_str().unwrap()]);
    assert!(!out.status.success());
}

#[test]
fn demo_measures_every_landed_mission_and_writes_the_report() {
    let dir = std::env::temp_dir().join(format!("visnav-demo-report-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let v = json(&visnav(&[
        "demo",
        "--json",
        "--report",
        dir.to_str().unwrap(),
    ]));
    let lander = &v["missions"]["lander"];
    // The paper's experiment (README table; lander evaluate measures the same with seed 1).
    assert!(
        lander["precision_mm_at_7_5m"].as_f64().unwrap() < 5.0,
        "{v}"
    );
    assert!(
        lander["segment_inaccuracy_mm"].as_f64().unwrap() < 10.0,
        "{v}"
    );
    assert_eq!(lander["failed_fixes"], 0);
    // The traverse as nodes got to the site.
    let traverse = &v["missions"]["lander_traverse"];
    assert_eq!(traverse["arrived"], true, "{v}");
    assert!(
        traverse["min_hazard_clearance_m"].as_f64().unwrap() > 0.2,
        "{v}"
    );
    // The follower: the moving leader followed on its trail (measured 2.97 cm RMS), no
    // collision, the paper's tables (initial estimates to 0.05 cm and 0.16 deg).
    let follow = &v["missions"]["follow"];
    assert!(
        follow["following_error_rms_cm"].as_f64().unwrap() < 3.3,
        "{v}"
    );
    assert_eq!(follow["collisions"], 0, "{v}");
    assert!(
        follow["initial_angle_error_max_deg"].as_f64().unwrap() < 0.2,
        "{v}"
    );
    // The approach: the closed loop stops at 2.2 m from the rock (measured 2.20 m, last
    // tracked pixel 3.43 px from the truth).
    let approach = &v["missions"]["approach"];
    assert_eq!(approach["arrived"], true, "{v}");
    assert!(
        (approach["final_distance_m"].as_f64().unwrap() - 2.2).abs() < 0.05,
        "{v}"
    );
    assert!(
        approach["final_pixel_error_px"].as_f64().unwrap() < 6.0,
        "{v}"
    );
    // The report: one self-contained page with the table, the plots and a frame.
    let html = std::fs::read_to_string(dir.join("index.html")).unwrap();
    for m in ["lander", "dock", "follow", "approach"] {
        assert!(html.contains(m));
    }
    assert!(
        html.matches("<svg").count() >= 6,
        "plots, the lander's frame and the approach's two"
    );
    assert!(
        html.contains("data:image/png;base64,iVBORw0KGgo"),
        "an inline PNG"
    );
    assert!(
        !html.contains("src=\"http"),
        "nothing fetched from elsewhere"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn detect_finds_the_tutorial_markers_with_pose_per_the_contract() {
    let dir = realdata().join("opencv_contrib_aruco_tutorial");
    let truth: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(dir.join("ground_truth_marker_corners.json")).unwrap(),
    )
    .unwrap();
    let image = dir.join("images/singlemarkersoriginal.jpg");
    let camera = dir.join("samples/tutorial_camera_charuco.yml");
    let v = json(&visnav(&[
        "detect",
        "--dict",
        "DICT_6X6_250",
        "--camera",
        camera.to_str().unwrap(),
        "--marker-length",
        "0.05",
        "--json",
        image.to_str().unwrap(),
    ]));
    let markers = v["markers"].as_array().unwrap();
    let expected = truth["singlemarkersoriginal.jpg"]["markers"]
        .as_array()
        .unwrap();
    assert_eq!(markers.len(), expected.len());
    for e in expected {
        let m = markers
            .iter()
            .find(|m| m["id"] == e["id"])
            .expect("every asserted id found");
        for (c, t) in m["corners"]
            .as_array()
            .unwrap()
            .iter()
            .zip(e["corners_xy"].as_array().unwrap())
        {
            let d = (c[0].as_f64().unwrap() - t[0].as_f64().unwrap())
                .hypot(c[1].as_f64().unwrap() - t[1].as_f64().unwrap());
            // OpenCV's test corners are unrefined integers inside the edge (issue 5's notes).
            assert!(d < 1.5, "marker {} corner off by {d} px", e["id"]);
        }
        let pose = &m["pose"];
        assert!(pose["t_m"][2].as_f64().unwrap() > 0.0);
        assert!(pose["reprojection_error_px"].as_f64().unwrap() < 1.0);
        assert!(pose["alternative"].is_object() && pose["ambiguous"].is_boolean());
    }
}

#[test]
fn marker_png_is_opencvs_generate_image_marker() {
    let dir = tmp("marker");
    let out = dir.join("m23.png");
    assert!(
        visnav(&[
            "marker",
            "--dict",
            "DICT_6X6_250",
            "--id",
            "23",
            "--size-px",
            "200",
            out.to_str().unwrap()
        ])
        .status
        .success()
    );
    let ours = visnav_image::load_gray_u8(&out).unwrap();
    let opencv = visnav_image::load_gray_u8(
        realdata().join("opencv_contrib_aruco_tutorial/images/marker23.png"),
    )
    .unwrap();
    assert_eq!(ours.as_slice(), opencv.as_slice());
    let bad = visnav(&[
        "marker",
        "--dict",
        "DICT_6X6_250",
        "--id",
        "250",
        "--size-px",
        "200",
        out.to_str().unwrap(),
    ]);
    assert!(!bad.status.success(), "id 250 is outside DICT_6X6_250");
}

#[test]
fn track_follows_the_designated_targets_of_a_rendered_approach_per_the_contract() {
    let dir = tmp("track");
    let out = visnav(&[
        "sim",
        "approach",
        "--out",
        dir.to_str().unwrap(),
        "--steps",
        "8",
        "--seed",
        "5",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(json(&out)["targets"], 20);
    let out = visnav(&[
        "track",
        "--sequence",
        dir.to_str().unwrap(),
        "--skip",
        "3",
        "--score",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v = json(&out);
    // DESIGN's contract: the frames used and, per target, a pixel or null per frame used.
    assert_eq!(v["frames_used"], serde_json::json!([0, 4, 8]));
    let targets = v["targets"].as_array().unwrap();
    assert_eq!(targets.len(), 20);
    assert!(
        targets
            .iter()
            .all(|t| t["track"].as_array().unwrap().len() == 3)
    );
    // Two 20 % steps from 10 m on flat ground, with the poses: every target kept.
    assert_eq!(v["score"]["tracked"], 20, "{v}");
    let out = visnav(&[
        "eval",
        "track",
        dir.to_str().unwrap(),
        "--methods",
        "ncc,approach",
        "--skips",
        "0",
        "--jsonl",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let rows: Vec<serde_json::Value> = String::from_utf8_lossy(&out.stdout)
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert!(rows.iter().any(|r| r["method"] == "ncc"));
    assert!(rows.iter().any(|r| r["method"] == "ncc-ground-keyframes"));
    // A sequence that is not there: one clear line, a failing status.
    let out = visnav(&["track", "--sequence", "/nonexistent/seq"]);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("sequence.json") || err.contains("/nonexistent/seq"),
        "{err}"
    );
    assert!(!err.contains("panicked"), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// Renders `n` views of the 8 x 6 ChArUco board (30 mm squares, 20 mm DICT_6X6_250 markers)
/// seen by `visnav_sim::calibration::webcam()` into `dir` as PNG; with `rig`, also a right
/// camera `right_from_left` away. Returns the left and right paths.
fn render_charuco_views(
    dir: &Path,
    n: usize,
    rig: Option<nalgebra::Isometry3<f64>>,
) -> (Vec<PathBuf>, Vec<PathBuf>) {
    use visnav_sim::calibration::{board_poses, render_board, webcam};
    let dict = visnav_detect::fiducial::Dictionary::predefined("DICT_6X6_250").unwrap();
    let bits: Vec<Vec<bool>> = (0..24).map(|id| dict.bits(id).unwrap()).collect();
    let texture = std::sync::Arc::new(
        visnav_sim::patterns::charuco_texture(8, 6, 12, 6, &bits, false).unwrap(),
    );
    let (mut left, mut right) = (Vec::new(), Vec::new());
    for (i, pose) in board_poses(n, 7).iter().enumerate() {
        let f = render_board(&webcam(), &texture, [0.24, 0.18], &[], pose, 100 + i as u64).unwrap();
        let p = dir.join(format!("left{i:02}.png"));
        visnav_image::io::save_u8(&p, &f.image.view()).unwrap();
        left.push(p);
        if let Some(r) = rig {
            let f = render_board(
                &webcam(),
                &texture,
                [0.24, 0.18],
                &[],
                &(r * pose),
                300 + i as u64,
            )
            .unwrap();
            let p = dir.join(format!("right{i:02}.png"));
            visnav_image::io::save_u8(&p, &f.image.view()).unwrap();
            right.push(p);
        }
    }
    (left, right)
}

const CHARUCO_8X6: &str = "charuco:8x6:0.03:0.02:DICT_6X6_250";

#[test]
fn calibrate_mono_from_charuco_renders() {
    let dir = tmp("calib-mono");
    let (mut images, _) = render_charuco_views(&dir, 14, None);
    // A corrupt image among them: a warning, and the others still calibrate.
    let bad = dir.join("corrupt.png");
    std::fs::write(&bad, b"\x89PNG\r\n\x1a\nnot really").unwrap();
    images.push(bad.clone());
    let out = dir.join("cam.yml");
    let mut args = vec![
        "calibrate",
        "mono",
        "--board",
        CHARUCO_8X6,
        "--out",
        out.to_str().unwrap(),
        "--json",
    ];
    args.extend(images.iter().map(|p| p.to_str().unwrap()));
    let res = visnav(&args);
    let stderr = String::from_utf8_lossy(&res.stderr).to_string();
    let v = json(&res);
    assert!(
        stderr.contains("corrupt.png"),
        "the bad image is named: {stderr}"
    );
    let truth = visnav_sim::calibration::webcam();
    let k = &v["camera_matrix"];
    let std = &v["std_dev"];
    for (est, t, s) in [
        (
            k[0][0].as_f64().unwrap(),
            truth.intrinsics.fx,
            std["fx"].as_f64().unwrap(),
        ),
        (
            k[1][1].as_f64().unwrap(),
            truth.intrinsics.fy,
            std["fy"].as_f64().unwrap(),
        ),
        (
            k[0][2].as_f64().unwrap(),
            truth.intrinsics.cx,
            std["cx"].as_f64().unwrap(),
        ),
        (
            k[1][2].as_f64().unwrap(),
            truth.intrinsics.cy,
            std["cy"].as_f64().unwrap(),
        ),
    ] {
        assert!((est - t).abs() < 3.0 * s, "{est} vs truth {t} (sigma {s})");
    }
    assert_eq!(v["board"], CHARUCO_8X6);
    assert_eq!(v["square_m"], 0.03);
    let rms = v["rms_px"].as_f64().unwrap();
    assert!(rms < 0.08, "rms {rms}");
    assert_eq!(v["images"].as_array().unwrap().len(), 15);
    assert!(v["images"][14]["error"].is_string());
    // The file reads back as the report's camera, and the maps are written next to it.
    let cam = visnav_io::read_camera(&out).unwrap();
    assert_eq!(cam.intrinsics.fx, k[0][0].as_f64().unwrap());
    for key in ["coverage_map", "uncertainty_map"] {
        let p = PathBuf::from(v["files"]["maps"][key].as_str().unwrap());
        let img = visnav_image::io::load_u8(&p).unwrap();
        assert_eq!((img.width(), img.height()), (640, 480), "{key}");
    }
    let centre = v["files"]["maps"]["uncertainty_px"]["centre"]
        .as_f64()
        .unwrap();
    // Measured 0.151 px (mean-frames, at infinity); the calibrated camera is 0.118 px (median)
    // from the truth in the stereo test below: the uncertainty is honest.
    assert!(
        centre > 0.05 && centre < 0.17,
        "uncertainty at the centre {centre} px"
    );
    // OpenCV reads the file (cv2.FileStorage), the same numbers.
    let py = Command::new("python3")
        .args([
            "-c",
            "import sys, cv2; fs = cv2.FileStorage(sys.argv[1], cv2.FILE_STORAGE_READ); k = fs.getNode('camera_matrix').mat(); d = fs.getNode('distortion_coefficients').mat(); print(repr(float(k[0,0])), repr(float(d[0,0])), int(fs.getNode('image_width').real()))",
            out.to_str().unwrap(),
        ])
        .output()
        .expect("python3 runs");
    assert!(
        py.status.success(),
        "cv2 could not read it: {}",
        String::from_utf8_lossy(&py.stderr)
    );
    let text = String::from_utf8_lossy(&py.stdout);
    let f: Vec<&str> = text.split_whitespace().collect();
    assert_eq!(f[0].parse::<f64>().unwrap(), cam.intrinsics.fx);
    assert_eq!(f[1].parse::<f64>().unwrap(), cam.distortion.k1);
    assert_eq!(f[2], "640");
    // A board that does not parse: one clear line, exit code 1.
    let res = visnav(&[
        "calibrate",
        "mono",
        "--board",
        "chessboard:9x6",
        "--out",
        out.to_str().unwrap(),
        images[0].to_str().unwrap(),
    ]);
    assert_eq!(res.status.code(), Some(1));
    let err = String::from_utf8_lossy(&res.stderr);
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.contains("chessboard:COLSxROWS:SQUARE_M"), "{err}");
}

#[test]
fn calibrate_stereo_from_charuco_renders_and_diff() {
    let dir = tmp("calib-stereo");
    // Right camera 6 cm to the right, turned 2 degrees about y.
    let rig = nalgebra::Isometry3::from_parts(
        nalgebra::Translation3::new(-0.06, 0.0, 0.0),
        nalgebra::UnitQuaternion::from_axis_angle(&nalgebra::Vector3::y_axis(), 0.035),
    );
    let (left, right) = render_charuco_views(&dir, 12, Some(rig));
    let out = dir.join("stereo.yml");
    let mut args = vec![
        "calibrate",
        "stereo",
        "--board",
        CHARUCO_8X6,
        "--out",
        out.to_str().unwrap(),
        "--json",
        "--left",
    ];
    args.extend(left.iter().map(|p| p.to_str().unwrap()));
    args.push("--right");
    args.extend(right.iter().map(|p| p.to_str().unwrap()));
    let v = json(&visnav(&args));
    let t: Vec<f64> = v["T"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    let t_truth = rig.translation.vector;
    let std_t: Vec<f64> = v["std_dev"]["T_m"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    eprintln!(
        "T {t:?} (truth {:?}), sigma {std_t:?}, rms {}",
        t_truth.as_slice(),
        v["rms_px"]
    );
    let base = v["baseline_m"].as_f64().unwrap();
    assert!((base - 0.06).abs() < 0.0005, "baseline {base}");
    for j in 0..3 {
        assert!(
            (t[j] - t_truth[j]).abs() < 3.0 * std_t[j] + 1e-5,
            "T[{j}] {} vs {}",
            t[j],
            t_truth[j]
        );
    }
    let s = visnav_io::read_stereo(&out).unwrap();
    assert!((s.t - nalgebra::Vector3::new(t[0], t[1], t[2])).norm() < 1e-12);
    // cv2.FileStorage reads the stereo file: K1 and T as written.
    let py = Command::new("python3")
        .args([
            "-c",
            "import sys, cv2; fs = cv2.FileStorage(sys.argv[1], cv2.FILE_STORAGE_READ); print(repr(float(fs.getNode('K1').mat()[0, 0])), repr(float(fs.getNode('T').mat()[0, 0])))",
            out.to_str().unwrap(),
        ])
        .output()
        .expect("python3 runs");
    assert!(
        py.status.success(),
        "cv2 could not read it: {}",
        String::from_utf8_lossy(&py.stderr)
    );
    let text = String::from_utf8_lossy(&py.stdout);
    let f: Vec<f64> = text
        .split_whitespace()
        .map(|x| x.parse().unwrap())
        .collect();
    assert_eq!(f, vec![s.k1.fx, s.t.x]);
    // diff: a calibration against itself is 0; against the truth, a fraction of a pixel.
    let left_yml = dir.join("left.yml");
    visnav_io::write_camera(&left_yml, &s.left().unwrap()).unwrap();
    let truth_yml = dir.join("truth.yml");
    visnav_io::write_camera(&truth_yml, &visnav_sim::calibration::webcam()).unwrap();
    let d = json(&visnav(&[
        "calibrate",
        "diff",
        left_yml.to_str().unwrap(),
        left_yml.to_str().unwrap(),
        "--json",
    ]));
    assert!(d["difference_px"]["max"].as_f64().unwrap() < 1e-6);
    let d = json(&visnav(&[
        "calibrate",
        "diff",
        left_yml.to_str().unwrap(),
        truth_yml.to_str().unwrap(),
        "--json",
    ]));
    let median = d["difference_px"]["median"].as_f64().unwrap();
    eprintln!("calibrated vs true left camera: {}", d["difference_px"]);
    // Measured 0.0098 px once the rotation between the two camera frames is fitted (mrcal's
    // way), 0.118 px without it (the --no-rotation run below): the calibration's error is
    // mostly where it puts the camera frame, which the uncertainty (0.151 px at the centre,
    // mean-frames) covers.
    assert!(
        median < 0.012,
        "median difference from the truth {median} px"
    );
    let d = json(&visnav(&[
        "calibrate",
        "diff",
        left_yml.to_str().unwrap(),
        truth_yml.to_str().unwrap(),
        "--json",
        "--no-rotation",
    ]));
    let median = d["difference_px"]["median"].as_f64().unwrap();
    assert!(
        (0.05..0.14).contains(&median),
        "without the rotation: {median} px"
    );
}

/// `visnav calibrate stereo` on OpenCV's 13 real stereo pairs: the whole pipeline from JPEGs,
/// the report's figures, and the coverage warnings the views deserve.
#[test]
fn calibrate_stereo_on_the_real_chessboard_pairs() {
    let data = realdata().join("opencv_stereo_chessboard_9x6");
    let pairs = [
        "01", "02", "03", "04", "05", "06", "07", "08", "09", "11", "12", "13", "14",
    ];
    let dir = tmp("calib-real");
    let out = dir.join("stereo.yml");
    let left: Vec<String> = pairs
        .iter()
        .map(|p| {
            data.join(format!("left{p}.jpg"))
                .to_string_lossy()
                .into_owned()
        })
        .collect();
    let right: Vec<String> = pairs
        .iter()
        .map(|p| {
            data.join(format!("right{p}.jpg"))
                .to_string_lossy()
                .into_owned()
        })
        .collect();
    let mut args = vec![
        "calibrate",
        "stereo",
        "--board",
        "chessboard:9x6:0.025",
        "--out",
        out.to_str().unwrap(),
        "--json",
        "--keep-outliers",
        "--left",
    ];
    args.extend(left.iter().map(String::as_str));
    args.push("--right");
    args.extend(right.iter().map(String::as_str));
    let res = visnav(&args);
    let v = json(&res);
    let rms = v["rms_px"].as_f64().unwrap();
    let base = v["baseline_m"].as_f64().unwrap();
    eprintln!(
        "real pairs: stereo rms {rms:.4} px, baseline {base:.5} m, left rms {}",
        v["left"]["rms_px"]
    );
    // Measured 0.1804 px (OpenCV's pipeline 0.4439) and 0.08316 m (OpenCV 0.08345).
    assert!(rms < 0.19, "stereo rms {rms}");
    assert!((base - 0.08345).abs() / 0.08345 < 0.004, "baseline {base}");
    assert_eq!(v["pairs_used"].as_array().unwrap().len(), 13);
    let s = visnav_io::read_stereo(&out).unwrap();
    assert!((s.baseline_m() - base).abs() < 1e-12);
    // The boards never reached the images' corners in these views: the report says so.
    let warnings = v["left"]["warnings"].as_array().unwrap();
    assert!(
        warnings
            .iter()
            .any(|w| w.as_str().unwrap().contains("corner")),
        "{warnings:?}"
    );
}
