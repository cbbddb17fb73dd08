//! Round trips, analytic-vs-numeric Jacobians and geometric properties (proptest).
#![allow(
    clippy::unwrap_used,
    reason = "test helpers: malformed fixtures should fail the test loudly"
)]

use nalgebra::{Matrix3, Point2, Point3, Vector3};
use proptest::prelude::*;
use std::f64::consts::{FRAC_PI_2, PI};
use visnav_geom::rectify::{RectifyOptions, parallel_configuration, stereo_rectify};
use visnav_geom::so3::{matrix_from_rvec, rvec_from_matrix};
use visnav_geom::{
    CameraModel, Distortion, EulerZyx, Intrinsics, StereoRig, euler_zyx_from_matrix,
    point_from_disparity, triangulate_dlt,
};

/// The four camera configurations of the golden vectors: two real calibrations (OpenCV's
/// stereo sample, the ArUco ChArUco tutorial), an 8-coefficient rational lens, the lander.
fn cameras() -> Vec<CameraModel> {
    let cam = |w, h, k: [f64; 4], d: &[f64]| {
        CameraModel::new(
            w,
            h,
            Intrinsics {
                fx: k[0],
                fy: k[1],
                cx: k[2],
                cy: k[3],
                skew: 0.0,
            },
            Distortion::from_opencv(d).unwrap(),
        )
        .unwrap()
    };
    vec![
        cam(
            640,
            480,
            [
                535.915_733_961_632,
                535.915_733_961_632,
                342.283_154_733_083_7,
                235.570_829_097_881_7,
            ],
            &[
                -0.266_372_609_096_606_8,
                -0.038_588_898_922_304_65,
                0.001_783_194_704_285_296,
                -0.000_281_221_004_411_154_7,
                0.238_391_530_808_784_9,
            ],
        ),
        cam(
            640,
            480,
            [
                452.510_722_196_376_7,
                456.767_079_351_468_9,
                317.702_973_173_532_8,
                277.751_559_191_36,
            ],
            &[
                0.121_369_256_187_078_7,
                -1.085_466_472_256_068,
                0.000_117_868_437_966_684_6,
                -0.000_462_406_860_464_855,
                2.954_258_940_681_008,
            ],
        ),
        cam(
            800,
            600,
            [520.0, 518.0, 401.5, 298.25],
            &[1.8, 0.9, 0.0012, -0.0009, 0.05, 2.1, 1.4, 0.25],
        ),
        // A tilted-sensor (14-coefficient) model.
        cam(
            800,
            600,
            [610.0, 612.0, 398.0, 301.0],
            &[
                -0.21, 0.08, 0.0011, -0.0006, -0.01, 0.02, -0.01, 0.004, 0.0031, -0.0012, -0.0024,
                0.0009, 0.035, -0.02,
            ],
        ),
        // A thin-prism (12-coefficient) model.
        cam(
            800,
            600,
            [610.0, 612.0, 398.0, 301.0],
            &[
                -0.21, 0.08, 0.0011, -0.0006, -0.01, 0.02, -0.01, 0.004, 0.0031, -0.0012, -0.0024,
                0.0009,
            ],
        ),
        cam(
            480,
            640,
            [686.2, 686.2, 239.5, 319.5],
            &[-0.12, 0.05, 0.0004, -0.0003, 0.0],
        ),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    /// Pixel -> ray -> point at depth 0.1..15 m -> pixel. Tolerance 1e-6 px: the undistortion
    /// residual is accepted at 1e-12 normalized (~1e-9 px), so 1e-6 px leaves a wide margin.
    #[test]
    fn unproject_then_project(ci in 0usize..4, fu in 0.0f64..1.0, fv in 0.0f64..1.0, depth in 0.1f64..15.0) {
        let cam = cameras()[ci];
        let px = Point2::new(fu * f64::from(cam.width - 1), fv * f64::from(cam.height - 1));
        let ray = cam.ray_from_pixel(&px).unwrap();
        let p = Point3::from(ray * depth);
        let back = cam.project(&p).unwrap();
        prop_assert!((back - px).norm() < 1e-6, "{} vs {}", back, px);
    }

    /// Point -> pixel -> normalized ray equals (X/Z, Y/Z) to 1e-10 (the required convergence).
    #[test]
    fn project_then_unproject(ci in 0usize..4, fu in 0.02f64..0.98, fv in 0.02f64..0.98, depth in 0.1f64..15.0) {
        let cam = cameras()[ci];
        // A point whose pixel is inside the image: start from a pixel, take its exact ray.
        let px = Point2::new(fu * f64::from(cam.width - 1), fv * f64::from(cam.height - 1));
        let n = cam.undistort_pixel(&px).unwrap();
        let p = Point3::new(n.x * depth, n.y * depth, depth);
        let pix = cam.project(&p).unwrap();
        let m = cam.undistort_pixel(&pix).unwrap();
        prop_assert!((m.x - p.x / p.z).abs() < 1e-10 && (m.y - p.y / p.z).abs() < 1e-10);
    }

    /// Rodrigues round trip away from pi (where the inverse is ill-conditioned): 1e-9.
    #[test]
    fn rodrigues_round_trip(ax in -1.0f64..1.0, ay in -1.0f64..1.0, az in -1.0f64..1.0, theta in 0.0f64..(PI - 1e-3)) {
        let a = Vector3::new(ax, ay, az);
        prop_assume!(a.norm() > 1e-3);
        let r = a.normalize() * theta;
        let m = matrix_from_rvec(&r);
        prop_assert!((m.transpose() * m - Matrix3::identity()).amax() < 1e-14);
        let back = rvec_from_matrix(&m).unwrap();
        prop_assert!((back - r).norm() < 1e-9, "{} vs {}", back, r);
    }

    /// Euler -> matrix -> Euler gives the primary solution back (pitch in (-pi/2, pi/2)), and
    /// the alternative solution gives the same matrix. 1e-9 rad: atan2/asin are well
    /// conditioned this far (1e-3 rad) from gimbal lock.
    #[test]
    fn euler_round_trip(roll in -(PI - 1e-3)..(PI - 1e-3), pitch in -(FRAC_PI_2 - 1e-3)..(FRAC_PI_2 - 1e-3), yaw in -(PI - 1e-3)..(PI - 1e-3)) {
        let e = EulerZyx { roll, pitch, yaw };
        let m = e.matrix();
        let d = euler_zyx_from_matrix(&m).unwrap();
        prop_assert!(!d.gimbal_lock);
        prop_assert!((d.primary.roll - roll).abs() < 1e-9);
        prop_assert!((d.primary.pitch - pitch).abs() < 1e-9);
        prop_assert!((d.primary.yaw - yaw).abs() < 1e-9);
        prop_assert!((d.alternative.matrix() - m).amax() < 1e-12);
    }

    /// Analytic Jacobians against central differences. Step h = 1e-6 max(1, |param|): the
    /// truncation error is O(h^2 |f'''|) < 1e-9 and the rounding error eps |u| / h ~ 2e-7 px
    /// per unit; tolerance 1e-5 max(1, |J|) is above both.
    #[test]
    fn jacobians_match_central_differences(ci in 0usize..4, fu in 0.05f64..0.95, fv in 0.05f64..0.95, depth in 0.1f64..15.0, skew in -2.0f64..2.0) {
        let mut cam = cameras()[ci];
        cam.intrinsics.skew = skew;
        let px = Point2::new(fu * f64::from(cam.width - 1), fv * f64::from(cam.height - 1));
        let n = cam.undistort_pixel(&px).unwrap();
        let p = Point3::new(n.x * depth, n.y * depth, depth);
        let j = cam.project_with_jacobians(&p).unwrap();
        prop_assert!((j.pixel - cam.project(&p).unwrap()).norm() == 0.0);
        for k in 0..3 {
            let h = 1e-6 * p[k].abs().max(1.0);
            let (mut a, mut b) = (p, p);
            a[k] += h;
            b[k] -= h;
            let d = (cam.project(&a).unwrap() - cam.project(&b).unwrap()) / (2.0 * h);
            for r in 0..2 {
                let an = j.d_pixel_d_point[(r, k)];
                prop_assert!((an - d[r]).abs() <= 1e-5 * an.abs().max(1.0), "point {} {}: {} vs {}", r, k, an, d[r]);
            }
        }
        for k in 0..19 {
            fn param(c: &mut CameraModel, k: usize) -> &mut f64 {
                let (i, d) = (&mut c.intrinsics, &mut c.distortion);
                match k {
                    0 => &mut i.fx, 1 => &mut i.fy, 2 => &mut i.cx, 3 => &mut i.cy, 4 => &mut i.skew,
                    5 => &mut d.k1, 6 => &mut d.k2, 7 => &mut d.p1, 8 => &mut d.p2, 9 => &mut d.k3,
                    10 => &mut d.k4, 11 => &mut d.k5, 12 => &mut d.k6, 13 => &mut d.s1,
                    14 => &mut d.s2, 15 => &mut d.s3, 16 => &mut d.s4, 17 => &mut d.tau_x,
                    _ => &mut d.tau_y,
                }
            }
            let get = |c: &mut CameraModel| -> f64 { *param(c, k) };
            let mut a = cam;
            let mut b = cam;
            let h = 1e-6 * get(&mut a).abs().max(1.0);
            *param(&mut a, k) += h;
            *param(&mut b, k) -= h;
            let d = (a.project(&p).unwrap() - b.project(&p).unwrap()) / (2.0 * h);
            for r in 0..2 {
                let an = j.d_pixel_d_intrinsics[(r, k)];
                prop_assert!((an - d[r]).abs() <= 1e-5 * an.abs().max(1.0), "param {} row {}: {} vs {}", k, r, an, d[r]);
            }
        }
    }

    /// Midpoint triangulation of exact rays recovers the point with a ~0 gap; with the DLT on
    /// ideal (undistorted) projection matrices it agrees.
    #[test]
    fn triangulation_recovers_points(x in -2.0f64..2.0, y in -1.5f64..1.5, z in 0.5f64..15.0, rx in -0.05f64..0.05, ry in -0.05f64..0.05) {
        let cam = cameras()[0];
        let r = matrix_from_rvec(&Vector3::new(rx, ry, 0.01));
        let t = Vector3::new(-0.4, 0.01, 0.005);
        let rig = StereoRig::from_r_t(cam, cam, &r, &t).unwrap();
        let p = Point3::new(x, y, z);
        let q = rig.right_from_left * p;
        prop_assume!(q.z > 0.1);
        let (Ok(pl), Ok(pr)) = (cam.project(&p), cam.project(&q)) else { return Ok(()) };
        let inside = |u: &Point2<f64>| u.x >= 0.0 && u.y >= 0.0 && u.x <= 639.0 && u.y <= 479.0;
        prop_assume!(inside(&pl) && inside(&pr));
        let m = rig.triangulate_midpoint(&pl, &pr).unwrap();
        // 1e-9 px-equivalent ray errors grow with depth^2 / baseline: 1e-6 m at 15 m.
        prop_assert!((m.point - p).norm() < 1e-6, "{} vs {}", m.point, p);
        prop_assert!(m.ray_gap_m < 1e-6);
        let k = cam.k();
        let p1 = k * nalgebra::Matrix3x4::identity();
        let mut rt = nalgebra::Matrix3x4::zeros();
        rt.fixed_view_mut::<3, 3>(0, 0).copy_from(&r);
        rt.set_column(3, &t);
        let p2 = k * rt;
        let ideal = |pp: &Point3<f64>| Point2::new(k[(0,0)] * pp.x / pp.z + k[(0,2)], k[(1,1)] * pp.y / pp.z + k[(1,2)]);
        let dl = triangulate_dlt(&p1, &p2, &ideal(&p), &ideal(&q)).unwrap();
        prop_assert!((dl.point - p).norm() < 1e-6);
        prop_assert!(dl.reprojection_error_px[0] < 1e-6 && dl.reprojection_error_px[1] < 1e-6);
    }
}

fn test_rig(t: Vector3<f64>) -> StereoRig {
    let cam = cameras()[0];
    let r = matrix_from_rvec(&Vector3::new(0.02, -0.03, 0.01));
    StereoRig::from_r_t(cam, cam, &r, &t).unwrap()
}

#[test]
fn rectified_rows_align_and_disparity_gives_depth() {
    for t in [
        Vector3::new(-0.4, 0.01, 0.02),
        Vector3::new(0.01, -0.3, 0.02),
    ] {
        let rig = test_rig(t);
        let rect = stereo_rectify(&rig, &RectifyOptions::default()).unwrap();
        let p_left = Point3::new(0.3, -0.2, 4.0);
        let p_rect = rect.r1 * p_left.coords;
        let h = p_rect.push(1.0);
        let a = rect.p1 * h;
        let b = rect.p2 * h;
        let (ua, va) = (a.x / a.z, a.y / a.z);
        let (ub, vb) = (b.x / b.z, b.y / b.z);
        if rect.horizontal {
            assert!((va - vb).abs() < 1e-9, "rows {va} {vb}");
            let back = point_from_disparity(&rect.q, &Point2::new(ua, va), ua - ub).unwrap();
            assert!((back.coords - p_rect).norm() < 1e-9, "{back} vs {p_rect}");
        } else {
            assert!((ua - ub).abs() < 1e-9, "cols {ua} {ub}");
        }
    }
}

#[test]
fn parallel_configuration_axes() {
    let rig = test_rig(Vector3::new(-0.4, 0.01, 0.02));
    let pc = parallel_configuration(&rig).unwrap();
    let m = pc.rectified_from_left.matrix();
    let x = m.row(0).transpose();
    let baseline = rig.right_centre_in_left();
    assert!((x - baseline.normalize()).norm() < 1e-12);
    let y_mean = (Vector3::y() + rig.right_from_left.rotation.inverse() * Vector3::y()) * 0.5;
    let z = m.row(2).transpose();
    assert!(z.dot(&y_mean).abs() < 1e-12 && z.dot(&baseline).abs() < 1e-12);
    assert!((m.determinant() - 1.0).abs() < 1e-12);
    // Both cameras' optical axes end up parallel: the same rotation maps right into common.
    let right_axes = pc.rectified_from_right.matrix() * rig.r();
    assert!((right_axes - m).amax() < 1e-12);
    assert!((pc.baseline_m - baseline.norm()).abs() < 1e-15);
}

#[test]
fn euler_gimbal_lock_branch() {
    for pitch in [std::f64::consts::FRAC_PI_2, -std::f64::consts::FRAC_PI_2] {
        let m = EulerZyx {
            roll: 0.3,
            pitch,
            yaw: -0.5,
        }
        .matrix();
        let d = euler_zyx_from_matrix(&m).unwrap();
        assert!(d.gimbal_lock);
        assert_eq!(d.primary.yaw, 0.0);
        assert!((d.primary.matrix() - m).amax() < 1e-12, "{:?}", d.primary);
    }
}

#[test]
fn euler_near_gimbal_lock_reconstructs_the_matrix() {
    // Error budget from the threshold choice in euler.rs: about 1e-8 either side of it.
    for off in [0.0, 1e-12, 1e-9, 1e-8, 1e-7, 1e-5, 1e-3] {
        for sign in [1.0, -1.0] {
            let m = EulerZyx {
                roll: 0.7,
                pitch: sign * (FRAC_PI_2 - off),
                yaw: -1.1,
            }
            .matrix();
            let d = euler_zyx_from_matrix(&m).unwrap();
            let err = (d.primary.matrix() - m).amax();
            assert!(err < 3e-8, "offset {off} sign {sign}: {err} {:?}", d);
        }
    }
}

/// Every other pixel of the whole image, for both real calibrations and the rational lens:
/// undistortion converges, and distorting the answer gives the pixel's normalized coordinates
/// back to 1e-10 (the required convergence; the solver accepts at 1e-12).
#[test]
fn undistort_converges_over_the_whole_image() {
    for cam in cameras() {
        let mut worst: f64 = 0.0;
        for v in (0..cam.height).step_by(2) {
            for u in (0..cam.width).step_by(2) {
                let px = Point2::new(f64::from(u), f64::from(v));
                let n = cam.undistort_pixel(&px).unwrap();
                let (xd, yd) = cam.distortion.distort(n.x, n.y);
                let (wx, wy) = cam.intrinsics.normalized_from_pixel(&px);
                worst = worst.max((xd - wx).abs()).max((yd - wy).abs());
            }
        }
        assert!(worst < 1e-10, "{cam:?}: worst residual {worst}");
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    /// Pose Jacobians against central differences (same step and tolerance argument as for
    /// the point Jacobian; rvec steps of 1e-6 rad), including rotations near 0.
    #[test]
    fn pose_jacobians_match_central_differences(
        ci in 0usize..4, fu in 0.1f64..0.9, fv in 0.1f64..0.9, depth in 0.3f64..15.0,
        ax in -1.0f64..1.0, ay in -1.0f64..1.0, az in -1.0f64..1.0, theta in prop_oneof![Just(0.0), 1e-9f64..1e-6, 0.0f64..3.0],
    ) {
        let cam = cameras()[ci];
        let a = Vector3::new(ax, ay, az);
        prop_assume!(a.norm() > 1e-3);
        let rvec = a.normalize() * theta;
        let tvec = Vector3::new(0.1, -0.05, 0.2);
        let px = Point2::new(fu * f64::from(cam.width - 1), fv * f64::from(cam.height - 1));
        let n = cam.undistort_pixel(&px).unwrap();
        let p_cam = Vector3::new(n.x * depth, n.y * depth, depth);
        let r = matrix_from_rvec(&rvec);
        let p_world = Point3::from(r.transpose() * (p_cam - tvec));
        let j = cam.project_with_pose_jacobians(&p_world, &rvec, &tvec).unwrap();
        let f = |rv: &Vector3<f64>, tv: &Vector3<f64>, pw: &Point3<f64>| cam.project_points(&[*pw], rv, tv).unwrap()[0];
        for k in 0..3 {
            let h = 1e-6;
            let mut e = Vector3::zeros();
            e[k] = h;
            let dr = (f(&(rvec + e), &tvec, &p_world) - f(&(rvec - e), &tvec, &p_world)) / (2.0 * h);
            let dt = (f(&rvec, &(tvec + e), &p_world) - f(&rvec, &(tvec - e), &p_world)) / (2.0 * h);
            let dp = (f(&rvec, &tvec, &(p_world + e)) - f(&rvec, &tvec, &(p_world - e))) / (2.0 * h);
            for row in 0..2 {
                for (an, nu) in [(j.d_pixel_d_rvec[(row, k)], dr[row]), (j.d_pixel_d_tvec[(row, k)], dt[row]), (j.d_pixel_d_point[(row, k)], dp[row])] {
                    prop_assert!((an - nu).abs() <= 1e-5 * an.abs().max(1.0), "{} vs {}", an, nu);
                }
            }
        }
    }
}
