//! The whole calibration on OpenCV's 13 real stereo pairs (../shared/realdata/
//! opencv_stereo_chessboard_9x6, the list of its stereo_calib.xml): boards found by VisNav's
//! chessboard detector, cameras and rig calibrated by VisNav, against OpenCV 5.1's pipeline
//! on the same images (tests/golden/opencv_chessboard_9x6.json, tools/golden/gen_calib.py:
//! findChessboardCorners + cornerSubPix, calibrateCamera, stereoCalibrate).
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    reason = "test"
)]

use serde_json::Value;
use std::path::PathBuf;
use visnav_calib::{
    BoardFinder, BoardSpec, BoardView, MonoOptions, OutlierPolicy, StereoIntrinsics, StereoOptions,
    calibrate_mono, calibrate_stereo,
};
use visnav_detect::chessboard::{ChessboardConfig, Refiner, SubPixConfig};

fn data() -> PathBuf {
    PathBuf::from(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../../shared/realdata/opencv_stereo_chessboard_9x6"
    ))
}

fn golden() -> Value {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/golden/opencv_chessboard_9x6.json"
    );
    serde_json::from_str(&std::fs::read_to_string(path).expect("golden file")).unwrap()
}

/// Boards in the 13 pairs, left then right; every image must be read and its board found.
fn find_all(g: &Value, finder: &mut BoardFinder) -> (Vec<BoardView>, Vec<BoardView>, f64) {
    let mut left = Vec::new();
    let mut right = Vec::new();
    let mut seconds = 0.0;
    for v in g["views"].as_array().unwrap() {
        for (side, out) in [("left", &mut left), ("right", &mut right)] {
            let path = data().join(v[side].as_str().unwrap());
            let img = visnav_image::io::load_gray_u8(&path)
                .unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
            let t0 = std::time::Instant::now();
            let found = finder.find(&img.view()).unwrap();
            seconds += t0.elapsed().as_secs_f64();
            let found = found.unwrap_or_else(|| panic!("no board in {}", path.display()));
            assert_eq!(found.view.len(), 54, "{}", path.display());
            out.push(found.view);
        }
    }
    (left, right, seconds)
}

fn keep_all() -> MonoOptions {
    MonoOptions {
        outliers: OutlierPolicy::KEEP_ALL,
        ..MonoOptions::default()
    }
}

#[test]
fn our_corners_calibrate_better_than_opencvs_pipeline() {
    let g = golden();
    let spec = BoardSpec::parse("chessboard:9x6:0.025").unwrap();
    let mut finder = BoardFinder::new(&spec).unwrap();
    let (left, right, t_find) = find_all(&g, &mut finder);
    let t0 = std::time::Instant::now();
    let cal_l = calibrate_mono(&left, (640, 480), &keep_all()).unwrap();
    let cal_r = calibrate_mono(&right, (640, 480), &keep_all()).unwrap();
    let t_cal = t0.elapsed().as_secs_f64();
    let mrcal: Value = serde_json::from_str(
        &std::fs::read_to_string(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/tests/golden/mrcal_left_uncertainty.json"
        ))
        .unwrap(),
    )
    .unwrap();
    for (name, cal, key) in [
        ("left", &cal_l, "mono_left"),
        ("right", &cal_r, "mono_right"),
    ] {
        let cv = &g[key];
        let cv_rms = cv["rms_px"].as_f64().unwrap();
        let f = |v: &Value| -> Vec<f64> {
            v.as_array()
                .unwrap()
                .iter()
                .map(|x| x.as_f64().unwrap())
                .collect()
        };
        let (k, cv_std) = (f(&cv["camera_matrix"]), f(&cv["std_dev_intrinsics"]));
        let i = cal.camera.intrinsics();
        let ours = [i.fx, i.fy, i.cx, i.cy];
        let theirs = [k[0], k[4], k[2], k[5]];
        let pct: Vec<f64> = ours
            .iter()
            .zip(theirs)
            .map(|(a, b)| 100.0 * (a - b).abs() / b)
            .collect();
        // Each in units of the two calibrations' combined standard deviation.
        let sig: Vec<f64> = (0..4)
            .map(|j| {
                (ours[j] - theirs[j]).abs() / (cal.std_dev[j].powi(2) + cv_std[j].powi(2)).sqrt()
            })
            .collect();
        eprintln!(
            "{name}: rms {:.4} px (OpenCV's pipeline {cv_rms:.4}), fx {:.2} fy {:.2} cx {:.2} cy {:.2}: off OpenCV's by {pct:.3?} %, {sig:.2?} combined sigma",
            cal.rms_px, i.fx, i.fy, i.cx, i.cy
        );
        // Lower than OpenCV's corners give (0.408 / 0.458): measured 0.1655 left.
        assert!(
            cal.rms_px < 0.6 * cv_rms,
            "{name}: rms {} vs OpenCV {cv_rms}",
            cal.rms_px
        );
        // Our focal lengths are 0.5-0.9 % below OpenCV's: OpenCV's solution assumes the board
        // flat; mrcal, which fits the board's warp (0.5 mm here), reaches ours from OpenCV's
        // very corners. The principal point agrees with OpenCV's within the uncertainty.
        let warp_key = if name == "left" {
            "with_board_warp"
        } else {
            "right_with_board_warp"
        };
        let m = f(&mrcal[warp_key]["intrinsics"]);
        let dev_f = [
            100.0 * (i.fx - m[0]).abs() / m[0],
            100.0 * (i.fy - m[1]).abs() / m[1],
        ];
        eprintln!(
            "  focal lengths off mrcal's warp-aware solution by {dev_f:.3?} % (fx {:.2}, fy {:.2})",
            m[0], m[1]
        );
        assert!(
            dev_f[0] < 0.3 && dev_f[1] < 0.3,
            "{name}: {dev_f:?} % off mrcal's"
        );
        for j in [2, 3] {
            assert!(
                sig[j] < 3.0,
                "{name}: principal point {j} {:.2} sigma from OpenCV's",
                sig[j]
            );
        }
    }
    eprintln!(
        "finding 26 boards {:.1} ms, both mono calibrations {:.1} ms (OpenCV in gen_calib.py: find {:.0} ms, one calibration {:.0} ms; compare in the bench, not here)",
        t_find * 1e3,
        t_cal * 1e3,
        g["find_seconds"].as_f64().unwrap() * 1e3,
        g["mono_left"]["seconds"].as_f64().unwrap() * 1e3
    );
    // Stereo, intrinsics refined with the rig (as stereoCalibrate with USE_INTRINSIC_GUESS)
    // and fixed (FIX_INTRINSIC): the baseline within 0.5 % of OpenCV's T.
    for (key, intrinsics) in [
        ("stereo_refined", StereoIntrinsics::Refine),
        ("stereo_fix_intrinsic", StereoIntrinsics::Fixed),
    ] {
        let opts = StereoOptions {
            intrinsics,
            outliers: OutlierPolicy::KEEP_ALL,
            ..StereoOptions::default()
        };
        let st = calibrate_stereo(&left, &right, (640, 480), &opts).unwrap();
        let t: Vec<f64> = g[key]["T"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect();
        let base_cv = (t[0] * t[0] + t[1] * t[1] + t[2] * t[2]).sqrt();
        let dev = 100.0 * (st.t.norm() - base_cv) / base_cv;
        let cv_rms = g[key]["rms_px"].as_f64().unwrap();
        eprintln!(
            "{key}: rms {:.4} px (OpenCV {cv_rms:.4}), baseline {:.5} m (OpenCV {base_cv:.5}, {dev:+.3} %)",
            st.rms_px,
            st.t.norm()
        );
        // Measured -0.351 % refined (the 0.5 %), -0.519 % with each pipeline's own
        // intrinsics held fixed (ours and OpenCV's differ by 0.5-0.9 % in focal length).
        let bound = if intrinsics == StereoIntrinsics::Refine {
            0.4
        } else {
            0.55
        };
        assert!(dev.abs() < bound, "{key}: baseline {dev} % off");
        assert!(st.rms_px < cv_rms, "{key}: rms {} vs {cv_rms}", st.rms_px);
    }
}

/// With OpenCV's refinement (our port of cornerSubPix, 11x11 half-window as the sample) our
/// detector's corners calibrate as OpenCV's own: the same RMS within a few thousandths.
#[test]
fn with_opencvs_refiner_the_calibration_is_opencvs() {
    let g = golden();
    let spec = BoardSpec::parse("chessboard:9x6:0.025").unwrap();
    let config = ChessboardConfig {
        refiner: Refiner::CornerSubPix(SubPixConfig::default()),
        ..ChessboardConfig::default()
    };
    let mut finder = BoardFinder::with_chessboard_config(&spec, config).unwrap();
    let (left, right, _) = find_all(&g, &mut finder);
    for (views, key) in [(left, "mono_left"), (right, "mono_right")] {
        let cal = calibrate_mono(&views, (640, 480), &keep_all()).unwrap();
        let cv_rms = g[key]["rms_px"].as_f64().unwrap();
        let k: Vec<f64> = g[key]["camera_matrix"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect();
        let i = cal.camera.intrinsics();
        let worst = [(i.fx, k[0]), (i.fy, k[4]), (i.cx, k[2]), (i.cy, k[5])]
            .iter()
            .map(|(a, b)| 100.0 * (a - b).abs() / b)
            .fold(0.0, f64::max);
        eprintln!(
            "{key} with cornerSubPix: rms {:.5} (OpenCV {cv_rms:.5}), intrinsics within {worst:.4} % of OpenCV's",
            cal.rms_px
        );
        assert!(
            (cal.rms_px - cv_rms).abs() < 0.001,
            "{key}: {} vs {cv_rms}",
            cal.rms_px
        );
        assert!(worst < 0.3, "{key}: {worst} %");
    }
}
