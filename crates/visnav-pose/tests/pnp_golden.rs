//! Parity of general PnP with OpenCV 5.1.0's `solvePnP` on the golden vectors that
//! `tools/golden/gen_pnp.py` writes (`tests/golden/pnp.json`: 4 distorted cameras x 6 point
//! sets, non-planar and planar, noise-free and with 0.5 px Gaussian pixel noise).
//!
//! Tolerances and why:
//! - Noise-free: the pose equals the truth to `1e-9` (rotation angle, radians; translation
//!   relative to its norm). Undistortion (Newton to `1e-12` normalised) and the refinement
//!   converge to rounding; 1e-9 leaves three orders of margin.
//! - Noisy, against `SOLVEPNP_ITERATIVE` (the same maximum-likelihood criterion): our RMS is no
//!   worse than OpenCV's + `1e-6` px. Where both reach the same minimum (RMS within `1e-6` px)
//!   the poses agree to `SAME_MINIMUM_SD` = 0.01 standard deviations of the pose (the norm of
//!   `Sigma^-1/2 (p - p_cv)` with `Sigma` from `J^T J` and 0.5 px): OpenCV stops after at most
//!   20 steps with a looser test, so its pose sits a little off the exact minimum (measured
//!   worst 2.1e-3 standard deviations; 1.5e-4 rad on a 4-point marker whose minimum is flat).
//!   Where OpenCV's ITERATIVE stops in a worse local minimum (one case here, 1.40 px against
//!   our 0.76 px) only the RMS is compared. Ours is also no worse than `SOLVEPNP_SQPNP` + 1e-6.
//! - EPnP alone against `SOLVEPNP_EPNP`, non-planar sets: noise-free, `1e-6` (rotation angle
//!   and relative translation; OpenCV undistorts with five fixed-point iterations, which leaves
//!   up to 1e-5 px on these lenses, its non-zero noise-free RMS, and 1e-7 in the pose). Noisy,
//!   `2e-2`: both start from the same control points and null space, but the Gauss-Newton on
//!   the betas has several minima under noise; OpenCV runs 5 steps from each of three starts,
//!   ours runs to convergence from four, and the two pick different candidates in about half
//!   the cases (measured worst 8.7e-3 rad, 7.6e-3 relative, where each is about 1e-2 rad from
//!   the truth). So the test also asks that ours be no further from the truth than OpenCV's
//!   plus `5e-3` rad.
//! - EPnP on planar sets: OpenCV keeps four control points, the fourth degenerate (19 px RMS on
//!   a square marker); ours switches to the paper's three-control-point planar case, so planar
//!   sets are checked against the truth (noise-free, `1e-9`) and to reproject no worse than
//!   OpenCV's EPnP + `1e-6` px.
#![allow(
    clippy::unwrap_used,
    reason = "test helpers: malformed fixtures should fail the test loudly"
)]

use nalgebra::{SVector, UnitQuaternion, Vector3};
use serde_json::Value;
use visnav_geom::so3::rotation_from_rvec;
use visnav_geom::{CameraModel, Distortion, Intrinsics};
use visnav_pose::pnp::{PnpConfig, epnp, solve_pnp};

const NOISE_FREE_TOL: f64 = 1e-9;
const SAME_MINIMUM_SD: f64 = 1e-2;
const EPNP_NOISE_FREE_TOL: f64 = 1e-6;
const EPNP_NOISY_TOL: f64 = 2e-2;
const EPNP_TRUTH_MARGIN: f64 = 5e-3;

fn load() -> Value {
    let path = format!("{}/tests/golden/pnp.json", env!("CARGO_MANIFEST_DIR"));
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

fn v3(v: &Value) -> Vector3<f64> {
    Vector3::from_column_slice(&f64s(v))
}

fn camera(c: &Value) -> CameraModel {
    let k: [f64; 9] = f64s(&c["K"]).try_into().unwrap();
    CameraModel::new(
        c["width"].as_u64().unwrap() as u32,
        c["height"].as_u64().unwrap() as u32,
        Intrinsics::from_matrix_rows(&k).unwrap(),
        Distortion::from_opencv(&f64s(&c["D"])).unwrap(),
    )
    .unwrap()
}

struct Case {
    name: String,
    camera: CameraModel,
    planar: bool,
    noisy: bool,
    object: Vec<[f64; 3]>,
    image: Vec<[f64; 2]>,
    truth: (Vector3<f64>, Vector3<f64>),
    opencv: Value,
}

fn cases() -> Vec<Case> {
    load()["cases"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| Case {
            name: c["name"].as_str().unwrap().to_string(),
            camera: camera(&c["camera"]),
            planar: c["planar"].as_bool().unwrap(),
            noisy: c["noise_px"].as_f64().unwrap() > 0.0,
            object: c["object"]
                .as_array()
                .unwrap()
                .iter()
                .map(|p| f64s(p).try_into().unwrap())
                .collect(),
            image: c["image_px"]
                .as_array()
                .unwrap()
                .iter()
                .map(|p| f64s(p).try_into().unwrap())
                .collect(),
            truth: (v3(&c["truth"]["rvec"]), v3(&c["truth"]["tvec"])),
            opencv: c["opencv"].clone(),
        })
        .collect()
}

/// Rotation angle between two rvecs (radians) and the translation difference relative to the
/// second's norm.
fn pose_error(
    (r1, t1): (&Vector3<f64>, &Vector3<f64>),
    (r2, t2): (&Vector3<f64>, &Vector3<f64>),
) -> (f64, f64) {
    let q1 = UnitQuaternion::from_rotation_matrix(&rotation_from_rvec(r1));
    let q2 = UnitQuaternion::from_rotation_matrix(&rotation_from_rvec(r2));
    (q1.angle_to(&q2), (t1 - t2).norm() / t2.norm())
}

#[test]
fn solve_pnp_matches_the_truth_and_opencv_iterative() {
    let mut worst_same = (0.0f64, 0.0f64, 0.0f64);
    let mut better_minima = Vec::new();
    for c in cases() {
        let s = solve_pnp(&c.camera, &c.object, &c.image, &PnpConfig::default())
            .unwrap_or_else(|e| panic!("{}: {e}", c.name));
        let it = &c.opencv["iterative"];
        let cv_rms = it["rms_px"].as_f64().unwrap();
        let cv = (v3(&it["rvec"]), v3(&it["tvec"]));
        let sq_rms = c.opencv["sqpnp"]["rms_px"].as_f64().unwrap();
        println!(
            "{:42} ours {:.3e} px ({:?}, {} it) | ITERATIVE {:.3e} | SQPNP {:.3e}",
            c.name, s.rms_px, s.start, s.iterations, cv_rms, sq_rms
        );
        if !c.noisy {
            let (da, dt) = pose_error((&s.rvec, &s.tvec), (&c.truth.0, &c.truth.1));
            assert!(
                da < NOISE_FREE_TOL && dt < NOISE_FREE_TOL,
                "{}: angle {da:e}, translation {dt:e}",
                c.name
            );
            continue;
        }
        assert!(
            s.rms_px <= cv_rms + 1e-6,
            "{}: ours {} px, OpenCV ITERATIVE {} px",
            c.name,
            s.rms_px,
            cv_rms
        );
        assert!(s.rms_px <= sq_rms + 1e-6, "{}: worse than SQPNP", c.name);
        if (s.rms_px - cv_rms).abs() <= 1e-6 {
            let (da, dt) = pose_error((&s.rvec, &s.tvec), (&cv.0, &cv.1));
            // The difference in standard deviations of the pose (0.5 px noise), the norm of
            // `Sigma^-1/2 d` with `Sigma = sigma^2 (J^T J)^-1`.
            // Near |rvec| = pi, r and r (1 - 2 pi / |r|) are the same rotation: compare with the
            // representative nearest to ours.
            let alt = cv.0 * (1.0 - 2.0 * std::f64::consts::PI / cv.0.norm());
            let cv_r = if (alt - s.rvec).norm() < (cv.0 - s.rvec).norm() {
                alt
            } else {
                cv.0
            };
            let d = SVector::<f64, 6>::from_iterator(
                (s.rvec - cv_r)
                    .iter()
                    .chain((s.tvec - cv.1).iter())
                    .copied(),
            );
            let sd = (d.transpose() * s.normal_matrix * d)[(0, 0)].sqrt() / 0.5;
            worst_same = (
                worst_same.0.max(da),
                worst_same.1.max(dt),
                worst_same.2.max(sd),
            );
            assert!(
                sd < SAME_MINIMUM_SD,
                "{}: {sd:e} standard deviations (angle {da:e}, translation {dt:e}) from OpenCV's",
                c.name
            );
        } else {
            better_minima.push((c.name.clone(), s.rms_px, cv_rms));
        }
    }
    println!(
        "same minimum: worst angle {:.2e} rad, translation {:.2e}, {:.2e} standard deviations",
        worst_same.0, worst_same.1, worst_same.2
    );
    println!("OpenCV ITERATIVE stopped in a worse minimum: {better_minima:?}");
}

#[test]
fn epnp_matches_opencv_epnp() {
    // Worst (angle, translation) difference from OpenCV's EPnP on non-planar sets, noise-free
    // and noisy.
    let mut worst = [(0.0f64, 0.0f64); 2];
    for c in cases() {
        let s = epnp(&c.camera, &c.object, &c.image).unwrap_or_else(|e| panic!("{}: {e}", c.name));
        let e = &c.opencv["epnp"];
        let cv_rms = e["rms_px"].as_f64().unwrap();
        let cv = (v3(&e["rvec"]), v3(&e["tvec"]));
        let (da, dt) = pose_error((&s.rvec, &s.tvec), (&cv.0, &cv.1));
        let (oa, _) = pose_error((&s.rvec, &s.tvec), (&c.truth.0, &c.truth.1));
        let (ca, _) = pose_error((&cv.0, &cv.1), (&c.truth.0, &c.truth.1));
        println!(
            "{:42} ours {:.3e} px ({:?}) | EPNP {:.3e} px | apart {da:.2e} rad, t {dt:.2e} | \
             from the truth: ours {oa:.2e} rad, OpenCV {ca:.2e} rad",
            c.name, s.rms_px, s.start, cv_rms
        );
        if !c.noisy {
            let (ta, tt) = pose_error((&s.rvec, &s.tvec), (&c.truth.0, &c.truth.1));
            assert!(
                ta < NOISE_FREE_TOL && tt < NOISE_FREE_TOL,
                "{}: EPnP angle {ta:e}, translation {tt:e} from the truth",
                c.name
            );
        }
        if c.planar {
            assert!(
                s.rms_px <= cv_rms + 1e-6,
                "{}: planar EPnP reprojects worse than OpenCV's",
                c.name
            );
            continue;
        }
        let w = &mut worst[usize::from(c.noisy)];
        *w = (w.0.max(da), w.1.max(dt));
        let (tol_angle, tol_t) = if c.noisy {
            (EPNP_NOISY_TOL, EPNP_NOISY_TOL)
        } else {
            (EPNP_NOISE_FREE_TOL, EPNP_NOISE_FREE_TOL)
        };
        assert!(
            da < tol_angle && dt < tol_t,
            "{}: angle {da:e}, translation {dt:e} from OpenCV's EPnP",
            c.name
        );
        assert!(
            oa <= ca + EPNP_TRUTH_MARGIN,
            "{}: EPnP {oa:e} rad from the truth, OpenCV's {ca:e}",
            c.name
        );
    }
    println!(
        "non-planar EPnP vs OpenCV's: noise-free worst {:.2e} rad, t {:.2e}; noisy worst {:.2e} rad, t {:.2e}",
        worst[0].0, worst[0].1, worst[1].0, worst[1].1
    );
}
