//! The fisheye, 12-coefficient (thin prism) and 14-coefficient (tilted sensor) models
//! calibrated from synthetic corners of
//! known cameras (tools/golden/gen_calib.py: OpenCV's projection plus Gaussian noise), against
//! the truth (3 sigma) and against OpenCV's calibration on the same corners.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    reason = "test"
)]

use nalgebra::{Point2, Point3};
use serde_json::Value;
use visnav_calib::{
    BoardView, CameraOptions, DistortionModel, Lens, MonoOptions, OutlierPolicy, calibrate_mono,
};

fn f(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

fn board() -> Vec<Point3<f64>> {
    (0..6)
        .flat_map(|j| (0..9).map(move |i| Point3::new(i as f64 * 0.025, j as f64 * 0.025, 0.0)))
        .collect()
}

fn golden(name: &str) -> (Value, Vec<BoardView>) {
    let path = format!("{}/tests/golden/{name}", env!("CARGO_MANIFEST_DIR"));
    let g: Value = serde_json::from_str(&std::fs::read_to_string(path).expect("golden")).unwrap();
    let views = g["views"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| {
            let px: Vec<Point2<f64>> = v["pixels"]
                .as_array()
                .unwrap()
                .iter()
                .map(|p| Point2::new(p[0].as_f64().unwrap(), p[1].as_f64().unwrap()))
                .collect();
            BoardView::from_points(&board(), &px).unwrap()
        })
        .collect();
    (g, views)
}

#[test]
fn thin_prism_and_tilted_calibrations_recover_the_camera() {
    for (file, model, n) in [
        ("thin_prism_synthetic.json", DistortionModel::ThinPrism, 12),
        ("tilted_synthetic.json", DistortionModel::Tilted, 14),
    ] {
        let (g, views) = golden(file);
        let opts = MonoOptions {
            camera: CameraOptions {
                distortion: model,
                ..CameraOptions::default()
            },
            outliers: OutlierPolicy::KEEP_ALL,
            ..MonoOptions::default()
        };
        let cal = calibrate_mono(&views, (800, 600), &opts).unwrap();
        let cam = *cal.camera.standard().unwrap();
        let cv_rms = g["opencv"]["rms_px"].as_f64().unwrap();
        let (kt, dt) = (f(&g["truth"]["K"]), f(&g["truth"]["D"]));
        let d = cam.distortion.to_opencv();
        assert_eq!(d.len(), n, "{file}");
        let est = [
            cam.intrinsics.fx,
            cam.intrinsics.fy,
            cam.intrinsics.cx,
            cam.intrinsics.cy,
        ];
        let truth = [kt[0], kt[4], kt[2], kt[5]];
        let mut worst: f64 = 0.0;
        for (i, (e, t)) in est.iter().zip(truth).enumerate() {
            worst = worst.max((e - t).abs() / cal.std_dev[i]);
        }
        // The coefficients sit in the parameter vector's slots 5.. in OpenCV's order.
        for (j, (e, t)) in d.iter().zip(&dt).enumerate() {
            worst = worst.max((e - t).abs() / cal.std_dev[5 + j]);
        }
        eprintln!(
            "{file}: rms {:.6} (OpenCV {cv_rms:.6}), {} iterations, worst {worst:.2} sigma from the truth",
            cal.rms_px, cal.iterations
        );
        assert!(worst < 3.0, "{file}: {worst} sigma");
        assert!(
            cal.rms_px <= cv_rms + 1e-6,
            "{file}: rms {} vs OpenCV {cv_rms}",
            cal.rms_px
        );
    }
}

#[test]
fn fisheye_calibration_recovers_the_camera_as_opencv_does() {
    let (g, views) = golden("fisheye_synthetic.json");
    let opts = MonoOptions {
        camera: CameraOptions {
            distortion: DistortionModel::Fisheye,
            ..CameraOptions::default()
        },
        outliers: OutlierPolicy::KEEP_ALL,
        ..MonoOptions::default()
    };
    let cal = calibrate_mono(&views, (1280, 960), &opts).unwrap();
    let Lens::Fisheye(cam) = cal.camera else {
        panic!("a fisheye camera back")
    };
    let cv = &g["opencv"];
    let (kcv, dcv) = (f(&cv["K"]), f(&cv["D"]));
    let (kt, dt) = (f(&g["truth"]["K"]), f(&g["truth"]["D"]));
    let ours = [
        cam.intrinsics.fx,
        cam.intrinsics.fy,
        cam.intrinsics.cx,
        cam.intrinsics.cy,
        cam.distortion.k1,
        cam.distortion.k2,
        cam.distortion.k3,
        cam.distortion.k4,
    ];
    let truth = [kt[0], kt[4], kt[2], kt[5], dt[0], dt[1], dt[2], dt[3]];
    let opencv = [
        kcv[0], kcv[4], kcv[2], kcv[5], dcv[0], dcv[1], dcv[2], dcv[3],
    ];
    let slots = [0, 1, 2, 3, 5, 6, 7, 8];
    let cv_rms = cv["rms_px"].as_f64().unwrap();
    eprintln!(
        "fisheye: rms {:.6} (OpenCV {cv_rms:.6}), {} iterations",
        cal.rms_px, cal.iterations
    );
    let mut worst_sigma: f64 = 0.0;
    for i in 0..8 {
        let s = cal.std_dev[slots[i]];
        let z = (ours[i] - truth[i]).abs() / s;
        worst_sigma = worst_sigma.max(z);
        eprintln!(
            "  {:>3}: {:+.6} truth {:+.6} OpenCV {:+.6} sigma {s:.6} -> {z:.2} sigma",
            visnav_calib::model::parameter_names(DistortionModel::Fisheye)[slots[i]],
            ours[i],
            truth[i],
            opencv[i]
        );
        assert!(z < 3.0, "parameter {i}: {z:.2} sigma from the truth");
        assert!(
            (ours[i] - opencv[i]).abs() < 1e-3 * s,
            "parameter {i}: {} vs OpenCV {} (sigma {s})",
            ours[i],
            opencv[i]
        );
    }
    eprintln!("worst {worst_sigma:.2} sigma from the truth");
    assert!(
        cal.rms_px <= cv_rms + 1e-9,
        "rms {} vs OpenCV {cv_rms}",
        cal.rms_px
    );
}

/// A fisheye stereo pair (12 cm, the right camera turned 3 degrees) from synthetic corners:
/// the rig and both cameras within 3 sigma of the truth.
#[test]
fn fisheye_stereo_recovers_the_rig() {
    use visnav_calib::{StereoOptions, calibrate_stereo};
    let path = format!(
        "{}/tests/golden/fisheye_stereo_synthetic.json",
        env!("CARGO_MANIFEST_DIR")
    );
    let g: Value = serde_json::from_str(&std::fs::read_to_string(path).expect("golden")).unwrap();
    let side = |key: &str| -> Vec<BoardView> {
        g["views"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| {
                let px: Vec<Point2<f64>> = v[key]
                    .as_array()
                    .unwrap()
                    .iter()
                    .map(|p| Point2::new(p[0].as_f64().unwrap(), p[1].as_f64().unwrap()))
                    .collect();
                BoardView::from_points(&board(), &px).unwrap()
            })
            .collect()
    };
    let fisheye = CameraOptions {
        distortion: DistortionModel::Fisheye,
        ..CameraOptions::default()
    };
    let opts = StereoOptions {
        left: fisheye,
        right: fisheye,
        outliers: OutlierPolicy::KEEP_ALL,
        ..StereoOptions::default()
    };
    let cal = calibrate_stereo(&side("left"), &side("right"), (1280, 960), &opts).unwrap();
    assert!(matches!(cal.left, Lens::Fisheye(_)) && matches!(cal.right, Lens::Fisheye(_)));
    let t_truth = f(&g["truth"]["T"]);
    let mut worst: f64 = 0.0;
    for (j, t) in t_truth.iter().enumerate() {
        worst = worst.max((cal.t[j] - t).abs() / cal.rig_std_dev[3 + j]);
    }
    let rv = visnav_geom::so3::rvec_from_matrix(&cal.r).unwrap();
    let rv_truth = [0.0, 0.0524, 0.0];
    for (j, r) in rv_truth.iter().enumerate() {
        worst = worst.max((rv[j] - r).abs() / cal.rig_std_dev[j]);
    }
    eprintln!(
        "fisheye stereo: rms {:.4} px, T {:?} (truth {t_truth:?}), worst {worst:.2} sigma",
        cal.rms_px,
        cal.t.as_slice()
    );
    assert!(worst < 3.0, "{worst} sigma");
    assert!(cal.rms_px < 0.22, "rms {}", cal.rms_px);
}
