//! Parity with OpenCV 5.1.0 on golden vectors made by `tools/golden/gen_geom.py`.
//!
//! Tolerances: projections 1e-6 px; everything else 1e-9 relative (`|a - b| <= 1e-9 max(1,
//! |b|)`), except where stated next to the check with the reason.
#![allow(
    clippy::unwrap_used,
    reason = "test helpers: malformed fixtures should fail the test loudly"
)]

use nalgebra::{Matrix3, Matrix3x4, Point2, Point3, Vector3};
use serde_json::Value;
use visnav_geom::rectify::{RectifyOptions, init_undistort_rectify_map, stereo_rectify};
use visnav_geom::so3::{matrix_from_rvec, rvec_from_matrix};
use visnav_geom::undistort::undistort_points_opencv;
use visnav_geom::{CameraModel, Distortion, Intrinsics, StereoRig, triangulate_points};

fn load(name: &str) -> Value {
    let path = format!("{}/tests/golden/{name}", env!("CARGO_MANIFEST_DIR"));
    let v: Value = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    assert_eq!(v["opencv_version"], "5.1.0");
    v
}

fn f64s(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

fn m3(v: &Value) -> Matrix3<f64> {
    Matrix3::from_row_slice(&f64s(v))
}

fn m34(v: &Value) -> Matrix3x4<f64> {
    Matrix3x4::from_row_slice(&f64s(v))
}

fn v3(v: &Value) -> Vector3<f64> {
    Vector3::from_row_slice(&f64s(v))
}

fn pts2(v: &Value) -> Vec<Point2<f64>> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|p| {
            let p = f64s(p);
            Point2::new(p[0], p[1])
        })
        .collect()
}

fn camera(width: u64, height: u64, k: &Value, d: &Value) -> CameraModel {
    let k: [f64; 9] = f64s(k).try_into().unwrap();
    CameraModel::new(
        width as u32,
        height as u32,
        Intrinsics::from_matrix_rows(&k).unwrap(),
        Distortion::from_opencv(&f64s(d)).unwrap(),
    )
    .unwrap()
}

fn camera_json(c: &Value) -> CameraModel {
    camera(
        c["width"].as_u64().unwrap(),
        c["height"].as_u64().unwrap(),
        &c["K"],
        &c["D"],
    )
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs().max(1.0)
}

fn assert_slices(what: &str, a: &[f64], b: &[f64], rel: f64) {
    assert_eq!(a.len(), b.len(), "{what}: length");
    for (i, (x, y)) in a.iter().zip(b).enumerate() {
        assert!(
            close(*x, *y, rel),
            "{what}[{i}]: {x} vs OpenCV {y} (rel tol {rel})"
        );
    }
}

#[test]
fn project_points_matches_opencv() {
    let g = load("project.json");
    let mut n = 0;
    for case in g["cases"].as_array().unwrap() {
        let cam = camera_json(&case["camera"]);
        let pw: Vec<Point3<f64>> = case["points_world"]
            .as_array()
            .unwrap()
            .iter()
            .map(|p| Point3::from(v3(p)))
            .collect();
        let ours = cam
            .project_points(&pw, &v3(&case["rvec"]), &v3(&case["tvec"]))
            .unwrap();
        for (a, b) in ours.iter().zip(pts2(&case["pixels"])) {
            assert!(
                (a - b).norm() < 1e-6,
                "{}: {a} vs {b}",
                case["camera"]["name"]
            );
            n += 1;
        }
    }
    assert!(n >= 1000);
}

#[test]
fn undistort_points_matches_converged_opencv() {
    let g = load("undistort.json");
    for case in g["cases"].as_array().unwrap() {
        let cam = camera_json(&case["camera"]);
        let r = (!case["R"].is_null()).then(|| m3(&case["R"]));
        let p = (!case["P"].is_null()).then(|| m3(&case["P"]));
        let px = pts2(&case["pixels"]);
        let ours = cam.undistort_points(&px, r.as_ref(), p.as_ref()).unwrap();
        let name = case["camera"]["name"].as_str().unwrap();
        // With P the outputs are pixels (hundreds), without it normalized coordinates (~1):
        // 1e-9 relative to max(1, |value|) covers both.
        for (a, b) in ours.iter().zip(pts2(&case["undistorted"])) {
            assert!(
                close(a.x, b.x, 1e-9) && close(a.y, b.y, 1e-9),
                "{name}: {a} vs {b}"
            );
        }
        // OpenCV's default five fixed-point iterations, reproduced exactly.
        let five = undistort_points_opencv(&cam, &px, r.as_ref(), p.as_ref(), 5);
        for (a, b) in five.iter().zip(pts2(&case["opencv_default_5_iterations"])) {
            assert!(
                close(a.x, b.x, 1e-12) && close(a.y, b.y, 1e-12),
                "{name} 5 iters: {a} vs {b}"
            );
        }
    }
}

#[test]
fn stereo_rectify_matches_opencv() {
    let g = load("rectify.json");
    let cases = g["cases"].as_array().unwrap();
    assert!(cases.len() >= 80);
    for (i, c) in cases.iter().enumerate() {
        let (w, h) = (c["width"].as_u64().unwrap(), c["height"].as_u64().unwrap());
        let left = camera(w, h, &c["K1"], &c["D1"]);
        let right = camera(w, h, &c["K2"], &c["D2"]);
        let rig = StereoRig::from_r_t(left, right, &m3(&c["R"]), &v3(&c["T"])).unwrap();
        let alpha = c["alpha"].as_f64().unwrap();
        let ns = f64s(&c["new_size"]);
        let opts = RectifyOptions {
            zero_disparity: c["zero_disparity"].as_bool().unwrap(),
            alpha: (alpha >= 0.0).then_some(alpha),
            new_size: (ns[0] > 0.0).then_some((ns[0] as u32, ns[1] as u32)),
        };
        let r = stereo_rectify(&rig, &opts).unwrap();
        let tag = format!("case {i} ({opts:?})");
        let rows = |m: &[f64], cols: usize| -> Vec<f64> {
            // nalgebra is column-major; golden is row-major.
            let n = m.len() / cols;
            (0..n)
                .flat_map(|row| (0..cols).map(move |col| m[col * n + row]))
                .collect()
        };
        assert_slices(
            &format!("{tag} R1"),
            &rows(r.r1.as_slice(), 3),
            &f64s(&c["R1"]),
            1e-9,
        );
        assert_slices(
            &format!("{tag} R2"),
            &rows(r.r2.as_slice(), 3),
            &f64s(&c["R2"]),
            1e-9,
        );
        assert_slices(
            &format!("{tag} P1"),
            &rows(r.p1.as_slice(), 4),
            &f64s(&c["P1"]),
            1e-9,
        );
        assert_slices(
            &format!("{tag} P2"),
            &rows(r.p2.as_slice(), 4),
            &f64s(&c["P2"]),
            1e-9,
        );
        assert_slices(
            &format!("{tag} Q"),
            &rows(r.q.as_slice(), 4),
            &f64s(&c["Q"]),
            1e-9,
        );
        let roi = |p: visnav_geom::PixelRect| {
            vec![p.x as f64, p.y as f64, p.width as f64, p.height as f64]
        };
        assert_eq!(roi(r.roi1), f64s(&c["roi1"]), "{tag} roi1");
        assert_eq!(roi(r.roi2), f64s(&c["roi2"]), "{tag} roi2");
    }
}

#[test]
fn rectify_maps_match_opencv() {
    let g = load("maps.json");
    for c in g["cases"].as_array().unwrap() {
        let (w, h) = (c["width"].as_u64().unwrap(), c["height"].as_u64().unwrap());
        let cam = camera(w, h, &c["K"], &c["D"]);
        let p = m34(&c["P"]).fixed_view::<3, 3>(0, 0).into_owned();
        let map =
            init_undistort_rectify_map(&cam, Some(&m3(&c["R"])), &p, (w as u32, h as u32)).unwrap();
        let idx: Vec<usize> = c["indices"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_u64().unwrap() as usize)
            .collect();
        let (mx, my) = (f64s(&c["map_x"]), f64s(&c["map_y"]));
        for (k, &i) in idx.iter().enumerate() {
            // The maps are single precision (CV_32FC1): the double-precision values behind
            // them agree to ~1e-13, so they round to the same float or (rarely, at a rounding
            // boundary) to an adjacent one: allow 2 float ulps (2.4e-7 relative).
            let tol = |v: f64| 2.0 * f64::from(f32::EPSILON) * v.abs().max(1.0);
            assert!(
                (f64::from(map.map_x[i]) - mx[k]).abs() <= tol(mx[k]),
                "map_x[{i}]"
            );
            assert!(
                (f64::from(map.map_y[i]) - my[k]).abs() <= tol(my[k]),
                "map_y[{i}]"
            );
        }
    }
}

#[test]
fn triangulate_points_matches_opencv() {
    let g = load("triangulate.json");
    for c in g["cases"].as_array().unwrap() {
        let (p1, p2) = (m34(&c["P1"]), m34(&c["P2"]));
        let ours = triangulate_points(&p1, &p2, &pts2(&c["x1"]), &pts2(&c["x2"])).unwrap();
        for (a, b) in ours.iter().zip(c["points"].as_array().unwrap()) {
            let b = v3(b);
            // The null vector of a 4x4 system: conditioning (points up to 15 m with a 0.1 m
            // baseline) costs a few digits, so 1e-9 relative to the point's norm.
            let err = (a.point.coords - b).norm();
            assert!(err <= 1e-9 * b.norm().max(1.0), "{} vs {b}: {err}", a.point);
        }
    }
}

#[test]
fn rodrigues_matches_opencv() {
    let g = load("rodrigues.json");
    for c in g["vec_to_mat"].as_array().unwrap() {
        let m = matrix_from_rvec(&v3(&c["rvec"]));
        let want = m3(&c["R"]);
        assert!((m - want).amax() <= 1e-12, "{m} vs {want}");
    }
    for c in g["mat_to_vec"].as_array().unwrap() {
        let r = rvec_from_matrix(&m3(&c["R"])).unwrap();
        let want = v3(&c["rvec"]);
        // Near pi the problem itself is ill-conditioned: the angle comes from acos of a trace
        // near -1 and the axis from square roots of diagonal terms near 0, which turn the
        // last-bit differences between OpenCV's and our arithmetic (1e-16) into ~1e-8
        // (d acos(c)/dc = -1/sin(theta)). So 1e-7 within 1e-3 of pi, 1e-9 elsewhere.
        let theta = want.norm();
        let tol = if std::f64::consts::PI - theta < 1e-3 {
            1e-7
        } else {
            1e-9
        };
        let err = (r - want).norm();
        if err <= tol {
            continue;
        }
        // Within 1e-7 of pi the axis sign is decided by off-diagonal entries that are zero up
        // to rounding, so r and -r (the same rotation at pi) are both right: compare rotations.
        assert!(
            std::f64::consts::PI - theta < 1e-7,
            "{r} vs {want} (theta {theta})"
        );
        let dr = (matrix_from_rvec(&r) - matrix_from_rvec(&want)).amax();
        assert!(
            dr <= 1e-7,
            "{r} vs {want} (theta {theta}): rotations differ by {dr}"
        );
    }
}

/// `cv2.fisheye.projectPoints` (pixels and the f, c, k, alpha columns of its Jacobian) and
/// `cv2.fisheye.undistortPoints`, up to 80 degrees off axis.
#[test]
fn fisheye_matches_opencv() {
    use visnav_geom::{FisheyeDistortion, FisheyeModel, Intrinsics};
    let g = load("fisheye.json");
    let mut worst_px: f64 = 0.0;
    let mut worst_jac: f64 = 0.0;
    let mut worst_und: f64 = 0.0;
    let mut worst_truth: f64 = 0.0;
    let (mut compared, mut opencv_off) = (0, 0);
    let mut n = 0;
    for case in g["cases"].as_array().unwrap() {
        let c = &case["camera"];
        let k = f64s(&c["K"]);
        let m = FisheyeModel::new(
            c["width"].as_u64().unwrap() as u32,
            c["height"].as_u64().unwrap() as u32,
            Intrinsics {
                fx: k[0],
                fy: k[4],
                cx: k[2],
                cy: k[5],
                skew: k[1],
            },
            FisheyeDistortion::from_opencv(&f64s(&c["D"])).unwrap(),
        )
        .unwrap();
        let alpha = c["alpha"].as_f64().unwrap();
        let pw: Vec<Point3<f64>> = case["points_world"]
            .as_array()
            .unwrap()
            .iter()
            .map(|p| Point3::from(v3(p)))
            .collect();
        let pc: Vec<Point3<f64>> = case["points_camera"]
            .as_array()
            .unwrap()
            .iter()
            .map(|p| Point3::from(v3(p)))
            .collect();
        let ours = m
            .project_points(&pw, &v3(&case["rvec"]), &v3(&case["tvec"]))
            .unwrap();
        let jac = case["jacobian"].as_array().unwrap();
        for (i, ((a, b), q)) in ours.iter().zip(pts2(&case["pixels"])).zip(&pc).enumerate() {
            worst_px = worst_px.max((a - b).norm());
            let j = m.project_with_jacobians(q).unwrap().d_pixel_d_intrinsics;
            for r in 0..2 {
                let row = f64s(&jac[2 * i + r]);
                // OpenCV's columns: fx fy cx cy k1..k4 (om, T) alpha; ours fx fy cx cy skew k1..k4.
                // With skew = alpha fx: d/dfx (OpenCV, alpha fixed) = ours d/dfx + alpha d/dskew,
                // and d/dalpha = fx d/dskew.
                let theirs = [
                    row[0], row[1], row[2], row[3], row[4], row[5], row[6], row[7], row[14],
                ];
                let mine = [
                    j[(r, 0)] + alpha * j[(r, 4)],
                    j[(r, 1)],
                    j[(r, 2)],
                    j[(r, 3)],
                    j[(r, 5)],
                    j[(r, 6)],
                    j[(r, 7)],
                    j[(r, 8)],
                    k[0] * j[(r, 4)],
                ];
                for (x, y) in mine.iter().zip(theirs) {
                    worst_jac = worst_jac.max((x - y).abs() / y.abs().max(1.0));
                }
            }
            n += 1;
        }
        // Against OpenCV where its answer reprojects to the pixel (it converged), and against
        // the truth everywhere.
        for ((px, und), q) in pts2(&case["pixels"])
            .iter()
            .zip(pts2(&case["undistorted"]))
            .zip(&pc)
        {
            let u = m.undistort_pixel(px).unwrap();
            let truth = Point2::new(q.x / q.z, q.y / q.z);
            worst_truth = worst_truth.max((u - truth).norm() / truth.coords.norm().max(1.0));
            let back = m.project(&Point3::new(und.x, und.y, 1.0)).unwrap();
            if (back - px).norm() < 1e-6 {
                worst_und = worst_und.max((u - und).norm() / und.coords.norm().max(1.0));
                compared += 1;
            } else {
                // OpenCV's fisheye.undistortPoints ignores K[0][1] (the skew): with skew 0 ours
                // gives its answer.
                let no_skew = FisheyeModel {
                    intrinsics: Intrinsics {
                        skew: 0.0,
                        ..m.intrinsics
                    },
                    ..m
                };
                let u0 = no_skew.undistort_pixel(px).unwrap();
                assert!(
                    (u0 - und).norm() < 1e-9 * und.coords.norm().max(1.0),
                    "{u0} vs {und}"
                );
                opencv_off += 1;
            }
        }
    }
    eprintln!(
        "fisheye: {n} points, pixel {worst_px:.2e}, Jacobian {worst_jac:.2e} (relative), undistort vs OpenCV {worst_und:.2e} ({compared} points; {opencv_off} where OpenCV's answer does not reproject), vs truth {worst_truth:.2e}"
    );
    assert!(n >= 200);
    assert!(worst_px < 1e-8, "pixels {worst_px}");
    assert!(worst_jac < 1e-7, "Jacobian {worst_jac}");
    assert!(worst_und < 1e-9, "undistort {worst_und}");
    assert!(worst_truth < 1e-9, "undistort vs truth {worst_truth}");
    assert_eq!(
        (compared, opencv_off),
        (100, 100),
        "the skewed camera's points are the off ones"
    );
}

/// `cv2.projectPoints` with a 12-coefficient (rational + thin prism) model, its Jacobian's f, c
/// and coefficient columns, and `cv2.undistortPoints` solved to convergence.
#[test]
fn thin_prism_matches_opencv() {
    for (file, n) in [("thin_prism.json", 12), ("tilted.json", 14)] {
        lens_model_matches_opencv(file, n);
    }
}

fn lens_model_matches_opencv(file: &str, coefficients: usize) {
    let g = load(file);
    let cam = camera_json(&g["camera"]);
    assert!(cam.distortion.is_thin_prism());
    assert_eq!(cam.distortion.to_opencv().len(), coefficients);
    let pw: Vec<Point3<f64>> = g["points_world"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| Point3::from(v3(p)))
        .collect();
    let pc: Vec<Point3<f64>> = g["points_camera"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| Point3::from(v3(p)))
        .collect();
    let ours = cam
        .project_points(&pw, &v3(&g["rvec"]), &v3(&g["tvec"]))
        .unwrap();
    let jac = g["jacobian"].as_array().unwrap();
    let (mut worst_px, mut worst_jac, mut worst_und): (f64, f64, f64) = (0.0, 0.0, 0.0);
    for (i, ((a, b), q)) in ours.iter().zip(pts2(&g["pixels"])).zip(&pc).enumerate() {
        worst_px = worst_px.max((a - b).norm());
        let j = cam.project_with_jacobians(q).unwrap().d_pixel_d_intrinsics;
        for r in 0..2 {
            let row = f64s(&jac[2 * i + r]);
            // OpenCV: rvec tvec fx fy cx cy k1 k2 p1 p2 k3 k4 k5 k6 s1 s2 s3 s4 (tau_x tau_y).
            let mine: Vec<f64> = [0, 1, 2, 3]
                .iter()
                .chain(&[5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18][..coefficients])
                .map(|&c| j[(r, c)])
                .collect();
            for (x, y) in mine.iter().zip(&row[6..]) {
                worst_jac = worst_jac.max((x - y).abs() / y.abs().max(1.0));
            }
        }
    }
    for (px, und) in pts2(&g["pixels"]).iter().zip(pts2(&g["undistorted"])) {
        let u = cam.undistort_pixel(px).unwrap();
        worst_und = worst_und.max((u - und).norm());
    }
    eprintln!(
        "thin prism: pixel {worst_px:.2e}, Jacobian {worst_jac:.2e}, undistort {worst_und:.2e}"
    );
    assert!(worst_px < 1e-8, "pixel {worst_px}");
    assert!(worst_jac < 1e-8, "Jacobian {worst_jac}");
    assert!(worst_und < 1e-10, "undistort {worst_und}");
}
