//! Calibration of OpenCV's 13 stereo chessboard pairs (../shared/realdata/
//! opencv_stereo_chessboard_9x6) from OpenCV's own corners, against OpenCV 5.1's results on the
//! same corners (tools/golden/gen_calib.py wrote both into tests/golden).
#![allow(clippy::unwrap_used, clippy::expect_used, reason = "test")]

use nalgebra::{Point2, Point3};
use serde_json::Value;
use visnav_calib::{BoardView, MonoOptions, OutlierPolicy, calibrate_mono};

fn golden() -> Value {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/golden/opencv_chessboard_9x6.json"
    );
    serde_json::from_str(&std::fs::read_to_string(path).expect("golden file")).unwrap()
}

fn board() -> Vec<Point3<f64>> {
    (0..6)
        .flat_map(|j| (0..9).map(move |i| Point3::new(i as f64 * 0.025, j as f64 * 0.025, 0.0)))
        .collect()
}

fn views(g: &Value, side: &str) -> Vec<BoardView> {
    let views = g["views"].as_array().unwrap();
    assert_eq!(views.len(), 13, "the 13 canonical pairs");
    views
        .iter()
        .map(|v| {
            let px: Vec<Point2<f64>> = v[side]
                .as_array()
                .expect("OpenCV found this board")
                .iter()
                .map(|p| Point2::new(p[0].as_f64().unwrap(), p[1].as_f64().unwrap()))
                .collect();
            BoardView::from_points(&board(), &px).unwrap()
        })
        .collect()
}

fn f(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

#[test]
fn mono_on_opencvs_corners_matches_opencv() {
    let g = golden();
    let opts = MonoOptions {
        outliers: OutlierPolicy::KEEP_ALL,
        ..MonoOptions::default()
    };
    for (side, key) in [
        ("left_corners", "mono_left"),
        ("right_corners", "mono_right"),
    ] {
        let vs = views(&g, side);
        let t0 = std::time::Instant::now();
        let cal = calibrate_mono(&vs, (640, 480), &opts).unwrap();
        let dt = t0.elapsed().as_secs_f64();
        let cv = &g[key];
        let cv_rms = cv["rms_px"].as_f64().unwrap();
        let k = f(&cv["camera_matrix"]);
        let d = f(&cv["distortion_coefficients"]);
        let std_cv = f(&cv["std_dev_intrinsics"]);
        let i = &cal.camera.intrinsics;
        let dist = cal.camera.distortion.to_opencv();
        eprintln!(
            "{key}: rms {:.6} (OpenCV {cv_rms:.6}), fx {:.4} ({:.4}) fy {:.4} ({:.4}) cx {:.4} ({:.4}) cy {:.4} ({:.4}), {} iterations, {:.1} ms (OpenCV {:.1} ms, different machine load)",
            cal.rms_px,
            i.fx,
            k[0],
            i.fy,
            k[4],
            i.cx,
            k[2],
            i.cy,
            k[5],
            cal.iterations,
            dt * 1e3,
            cv["seconds"].as_f64().unwrap() * 1e3
        );
        eprintln!("  dist {dist:?}\n  OpenCV {d:?}");
        eprintln!(
            "  std fx {:.4} ({:.4}) cx {:.4} ({:.4}) k1 {:.5} ({:.5})",
            cal.std_dev[0], std_cv[0], cal.std_dev[2], std_cv[2], cal.std_dev[5], std_cv[4]
        );
        // The same corners and model: our minimum is at least as low as OpenCV's.
        assert!(
            cal.rms_px <= cv_rms + 1e-6,
            "{key}: rms {} vs OpenCV {cv_rms}",
            cal.rms_px
        );
        for (ours, theirs) in [(i.fx, k[0]), (i.fy, k[4]), (i.cx, k[2]), (i.cy, k[5])] {
            assert!(
                (ours - theirs).abs() < 1e-5 * theirs,
                "{key}: {ours} vs {theirs}"
            );
        }
        // Standard deviations as OpenCV computes them.
        for (j, cvj) in [(0, 0), (1, 1), (2, 2), (3, 3), (5, 4), (9, 8)] {
            let rel = (cal.std_dev[j] - std_cv[cvj]).abs() / std_cv[cvj];
            assert!(
                rel < 1e-3,
                "{key}: std dev {j}: {} vs {}",
                cal.std_dev[j],
                std_cv[cvj]
            );
        }
        let per_view_cv = f(&cv["per_view_rms_px"]);
        for (ours, theirs) in cal.per_view_rms_px.iter().zip(&per_view_cv) {
            assert!(
                (ours.unwrap() - theirs).abs() < 1e-5,
                "per-view {ours:?} vs {theirs}"
            );
        }
    }
}
