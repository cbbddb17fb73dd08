//! Calibration of OpenCV's 13 stereo chessboard pairs (../shared/realdata/
//! opencv_stereo_chessboard_9x6) from OpenCV's own corners, against OpenCV 5.1's results on the
//! same corners (tools/golden/gen_calib.py wrote both into tests/golden).
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    reason = "test"
)]

use nalgebra::{Point2, Point3};
use serde_json::Value;
use visnav_calib::{
    BoardView, MonoOptions, OutlierPolicy, StereoIntrinsics, StereoOptions, calibrate_mono,
    calibrate_stereo,
};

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
        let i = &cal.camera.intrinsics();
        let dist = cal.camera.distortion_opencv();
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

fn matrix_close(ours: &[f64], theirs: &[f64], tol: f64) -> f64 {
    let worst = ours
        .iter()
        .zip(theirs)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(worst < tol, "{ours:?} vs {theirs:?}");
    worst
}

#[test]
fn stereo_on_opencvs_corners_matches_opencv() {
    let g = golden();
    let (lv, rv) = (views(&g, "left_corners"), views(&g, "right_corners"));
    for (key, intrinsics) in [
        ("stereo_fix_intrinsic", StereoIntrinsics::Fixed),
        ("stereo_refined", StereoIntrinsics::Refine),
    ] {
        let opts = StereoOptions {
            intrinsics,
            outliers: OutlierPolicy::KEEP_ALL,
            ..StereoOptions::default()
        };
        let t0 = std::time::Instant::now();
        let cal = calibrate_stereo(&lv, &rv, (640, 480), &opts).unwrap();
        let dt = t0.elapsed().as_secs_f64();
        let cv = &g[key];
        let cv_rms = cv["rms_px"].as_f64().unwrap();
        let t_cv = f(&cv["T"]);
        let base_cv = (t_cv[0].powi(2) + t_cv[1].powi(2) + t_cv[2].powi(2)).sqrt();
        let base = cal.t.norm();
        eprintln!(
            "{key}: rms {:.6} (OpenCV {cv_rms:.6}), T {:?} (OpenCV {t_cv:?}), baseline {:.6} m ({:+.4} %), {} iterations, {:.1} ms with both mono solves (OpenCV, stereo alone: {:.1} ms)",
            cal.rms_px,
            cal.t.as_slice(),
            base,
            100.0 * (base - base_cv) / base_cv,
            cal.iterations,
            dt * 1e3,
            cv["seconds"].as_f64().unwrap() * 1e3
        );
        assert!(
            cal.rms_px <= cv_rms + 1e-6,
            "{key}: {} vs {cv_rms}",
            cal.rms_px
        );
        assert!(
            ((base - base_cv) / base_cv).abs() < 1e-5,
            "{key}: baseline {base} vs {base_cv}"
        );
        let r: Vec<f64> = cal.r.transpose().as_slice().to_vec();
        let wr = matrix_close(&r, &f(&cv["R"]), 1e-6);
        let wt = matrix_close(cal.t.as_slice(), &t_cv, 1e-7);
        let k2: Vec<f64> = cal.right.intrinsics().to_matrix_rows().to_vec();
        let wk = matrix_close(&k2, &f(&cv["K2"]), 1e-3);
        // F is defined up to scale; both are scaled to F[2][2] = 1.
        let fr: Vec<f64> = cal.f.transpose().as_slice().to_vec();
        let fc = f(&cv["F"]);
        let wf = fr
            .iter()
            .zip(&fc)
            .map(|(a, b)| (a - b).abs() / b.abs().max(1e-9))
            .fold(0.0, f64::max);
        eprintln!("  worst |dR| {wr:.2e}, |dT| {wt:.2e} m, |dK2| {wk:.2e} px, F relative {wf:.2e}");
        assert!(wf < 1e-3, "F {fr:?} vs {fc:?}");
    }
}

/// mrcal 2.2's projection uncertainty (tools/golden/gen_calib_mrcal.py: the same corners, the
/// same model, mean-frames at infinity) against ours over a 5 x 5 grid of pixels.
#[test]
fn projection_uncertainty_agrees_with_mrcal() {
    let g = golden();
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/golden/mrcal_left_uncertainty.json"
    );
    let m: Value =
        serde_json::from_str(&std::fs::read_to_string(path).expect("mrcal golden")).unwrap();
    let opts = MonoOptions {
        outliers: OutlierPolicy::KEEP_ALL,
        ..MonoOptions::default()
    };
    let cal = calibrate_mono(&views(&g, "left_corners"), (640, 480), &opts).unwrap();
    let mrcal_fx = m["intrinsics"][0].as_f64().unwrap();
    assert!(
        (cal.camera.intrinsics().fx - mrcal_fx).abs() < 1e-4,
        "the same solution as mrcal's"
    );
    // mrcal scales by the residuals' RMS; we by the unbiased sigma, |r|^2 / (2N - parameters).
    let n = 2.0 * cal.corners_used as f64;
    let params = 9.0 + 6.0 * 13.0;
    let dof = ((n - params) / n).sqrt();
    let mut worst: f64 = 0.0;
    let grid = m["uncertainty_at_infinity"].as_array().unwrap();
    assert_eq!(grid.len(), 25);
    for p in grid {
        let px = f(&p["pixel"]);
        let theirs = p["stdev_px"].as_f64().unwrap();
        let ours = cal
            .uncertainty
            .projection_stdev_px(&Point2::new(px[0], px[1]), None)
            .unwrap();
        let ratio = ours * dof / theirs;
        eprintln!(
            "  ({:>3}, {:>3}): ours {ours:.4} px, mrcal {theirs:.4} px, ratio at mrcal's sigma {ratio:.5}",
            px[0], px[1]
        );
        worst = worst.max((ratio - 1.0).abs());
    }
    eprintln!(
        "worst relative difference from mrcal {:.4} % (sigma factor {dof:.4})",
        worst * 100.0
    );
    assert!(
        worst < 1e-5,
        "uncertainty differs from mrcal's by {:.3} %",
        worst * 100.0
    );
}

/// The 8-coefficient model (CALIB_RATIONAL_MODEL) on the left camera: our minimum is at
/// least as low as OpenCV's on the same corners. The model is barely determined by these 13
/// views (OpenCV's own k2 is 147, its numerator and denominator nearly cancel): the solver
/// crawls along that valley and needs far more than the default 100 iterations to pass
/// OpenCV's point (measured: 0.3979 px after 3000 iterations, OpenCV 0.3992 after its 30).
#[test]
fn rational_model_reaches_opencvs_minimum() {
    use visnav_calib::{CameraOptions, DistortionModel};
    let g = golden();
    let opts = MonoOptions {
        camera: CameraOptions {
            distortion: DistortionModel::Rational,
            ..CameraOptions::default()
        },
        outliers: OutlierPolicy::KEEP_ALL,
        max_iterations: 3000,
        ..MonoOptions::default()
    };
    let cal = calibrate_mono(&views(&g, "left_corners"), (640, 480), &opts).unwrap();
    let cv_rms = g["mono_left_rational"]["rms_px"].as_f64().unwrap();
    eprintln!(
        "rational: rms {:.6} (OpenCV {cv_rms:.6}), {} iterations",
        cal.rms_px, cal.iterations
    );
    assert_eq!(cal.camera.distortion_opencv().len(), 8);
    assert!(cal.rms_px <= cv_rms + 1e-6, "{} vs {cv_rms}", cal.rms_px);
}
