//! General PnP: typed errors on bad input, no panics on garbage (proptest), exact recovery on
//! random scenes, and the covariance against the scatter of poses under simulated corner noise.
#![allow(
    clippy::unwrap_used,
    clippy::panic,
    reason = "test code: a failure should stop the test loudly"
)]

use nalgebra::{Isometry3, Matrix6, Point3, SVector, Translation3, UnitQuaternion, Vector3};
use proptest::prelude::*;
use visnav_geom::{CameraModel, Distortion, Intrinsics};
use visnav_pose::pnp::{PnpConfig, PnpError, epnp, refine_pnp, solve_pnp};

fn camera() -> CameraModel {
    let k = Intrinsics {
        fx: 612.0,
        fy: 610.0,
        cx: 319.5,
        cy: 239.5,
        skew: 0.0,
    };
    let d = Distortion {
        k1: -0.2,
        k2: 0.07,
        p1: 0.001,
        p2: -0.0007,
        k3: -0.01,
        ..Distortion::default()
    };
    CameraModel::new(640, 480, k, d).unwrap()
}

/// SplitMix64: a small seeded generator for the tests.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.next()
    }
    fn normal(&mut self) -> f64 {
        let (u, v) = (self.next().max(1e-300), self.next());
        (-2.0 * u.ln()).sqrt() * (2.0 * std::f64::consts::PI * v).cos()
    }
}

fn project(cam: &CameraModel, pose: &Isometry3<f64>, obj: &[[f64; 3]]) -> Vec<[f64; 2]> {
    obj.iter()
        .map(|p| {
            let q = cam.project(&(pose * Point3::from(*p))).unwrap();
            [q.x, q.y]
        })
        .collect()
}

fn board() -> Vec<[f64; 3]> {
    (0..24)
        .map(|i| [(i % 6) as f64 * 0.04, (i / 6) as f64 * 0.04, 0.0])
        .collect()
}

fn truth() -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::new(-0.1, 0.05, 0.9),
        UnitQuaternion::from_euler_angles(2.9, 0.35, 0.2),
    )
}

#[test]
fn too_few_mismatched_and_non_finite_inputs_are_typed_errors() {
    let cam = camera();
    let cfg = PnpConfig::default();
    let obj = board();
    let img = project(&cam, &truth(), &obj);
    assert!(matches!(
        solve_pnp(&cam, &obj[..3], &img[..3], &cfg),
        Err(PnpError::TooFewPoints {
            found: 3,
            needed: 4
        })
    ));
    assert!(matches!(
        solve_pnp(&cam, &obj, &img[..10], &cfg),
        Err(PnpError::LengthMismatch {
            object: 24,
            image: 10
        })
    ));
    let mut bad = img.clone();
    bad[3][1] = f64::NAN;
    assert!(matches!(
        solve_pnp(&cam, &obj, &bad, &cfg),
        Err(PnpError::NonFinite { .. })
    ));
    let mut bad = obj.clone();
    bad[5][2] = f64::INFINITY;
    assert!(matches!(
        epnp(&cam, &bad, &img),
        Err(PnpError::NonFinite { .. })
    ));
    assert!(matches!(
        refine_pnp(
            &cam,
            &obj,
            &img,
            &Vector3::new(f64::NAN, 0.0, 0.0),
            &Vector3::new(0.0, 0.0, 1.0),
            &cfg
        ),
        Err(PnpError::NonFinite { .. })
    ));
    assert!(matches!(
        PnpConfig::new(10, 2.0),
        Err(PnpError::InvalidConfig { .. })
    ));
}

#[test]
fn collinear_coincident_and_edge_on_configurations_are_degenerate() {
    let cam = camera();
    let cfg = PnpConfig::default();
    let line: Vec<[f64; 3]> = (0..8)
        .map(|i| [i as f64 * 0.1, i as f64 * 0.05, -(i as f64) * 0.02])
        .collect();
    let img = project(&cam, &truth(), &line);
    assert!(matches!(
        solve_pnp(&cam, &line, &img, &cfg),
        Err(PnpError::Degenerate { .. })
    ));
    let same = vec![[0.1, 0.2, 0.3]; 6];
    let img = vec![[300.0, 200.0]; 6];
    assert!(matches!(
        solve_pnp(&cam, &same, &img, &cfg),
        Err(PnpError::Degenerate { .. })
    ));
    // A good board whose rays all lie in one plane through the camera centre (the board seen
    // edge-on): pixels of points on one line, through the distortion.
    let obj = board();
    let img: Vec<[f64; 2]> = (0..obj.len())
        .map(|i| {
            let x = -0.3 + i as f64 * 0.025;
            let q = cam.project(&Point3::new(x, 0.5 * x + 0.05, 1.0)).unwrap();
            [q.x, q.y]
        })
        .collect();
    assert!(matches!(
        solve_pnp(&cam, &obj, &img, &cfg),
        Err(PnpError::Degenerate { .. })
    ));
    assert!(matches!(
        epnp(&cam, &obj, &img),
        Err(PnpError::Degenerate { .. })
    ));
}

#[test]
fn random_scenes_are_recovered_exactly() {
    let cam = camera();
    let mut rng = Rng(11);
    let mut worst = (0.0f64, 0.0f64);
    let mut scenes = 0;
    while scenes < 200 {
        let n = 4 + (rng.next() * 30.0) as usize;
        let planar = rng.next() < 0.4;
        let size = rng.range(0.05, 0.5);
        let obj: Vec<[f64; 3]> = (0..n)
            .map(|_| {
                [
                    rng.range(-size, size) + 0.3,
                    rng.range(-size, size) - 0.2,
                    if planar { 0.0 } else { rng.range(-size, size) },
                ]
            })
            .collect();
        let axis = Vector3::new(rng.normal(), rng.normal(), rng.normal()).normalize();
        let rot = UnitQuaternion::from_scaled_axis(axis * rng.range(0.0, 3.1));
        let z = size * rng.range(4.0, 10.0);
        let centre = Vector3::new(0.3, -0.2, 0.0);
        let t = Vector3::new(rng.range(-0.1, 0.1) * z, rng.range(-0.1, 0.1) * z, z) - rot * centre;
        let pose = Isometry3::from_parts(Translation3::from(t), rot);
        // Non-planar sets of 4 or 5 points have up to 4 (P4P) solutions; the tests of those
        // sizes use planar sets only, where IPPE starts make the answer unique.
        if !planar && n < 6 {
            continue;
        }
        let in_front = obj.iter().all(|p| (pose * Point3::from(*p)).z > 0.1 * z);
        if !in_front {
            continue;
        }
        let img = project(&cam, &pose, &obj);
        if img
            .iter()
            .any(|p| !(0.0..640.0).contains(&p[0]) || !(0.0..480.0).contains(&p[1]))
        {
            continue;
        }
        let s = solve_pnp(&cam, &obj, &img, &PnpConfig::default()).unwrap();
        let da = s.camera_from_object.rotation.angle_to(&pose.rotation);
        let dt = (s.tvec - t).norm() / t.norm();
        worst = (worst.0.max(da), worst.1.max(dt));
        assert!(
            da < 1e-9 && dt < 1e-9,
            "n {n} planar {planar}: angle {da:e} t {dt:e} ({:?})",
            s.start
        );
        scenes += 1;
    }
    println!(
        "worst of 200 scenes: angle {:.2e} rad, t {:.2e}",
        worst.0, worst.1
    );
}

/// The covariance predicts the scatter: over 400 noisy trials on a chessboard, the mean of
/// `d^T Sigma^-1 d` (chi-square with 6 degrees of freedom) is 6 within 10%, and each
/// coordinate's sample variance is within 20% of the predicted one (400 samples: the sample
/// variance's relative standard error is sqrt(2/400) = 7%).
#[test]
fn covariance_predicts_the_pose_scatter() {
    let cam = camera();
    let obj = board();
    let pose = truth();
    let clean = project(&cam, &pose, &obj);
    let sigma = 0.3;
    let s0 = solve_pnp(&cam, &obj, &clean, &PnpConfig::default()).unwrap();
    let cov = s0.covariance(sigma).unwrap();
    let info = cov.try_inverse().unwrap();
    let p0 = SVector::<f64, 6>::from_iterator(s0.rvec.iter().chain(s0.tvec.iter()).copied());
    let mut rng = Rng(5);
    let trials = 400;
    let mut chi2 = 0.0;
    let mut second = Matrix6::zeros();
    for _ in 0..trials {
        let img: Vec<[f64; 2]> = clean
            .iter()
            .map(|p| [p[0] + sigma * rng.normal(), p[1] + sigma * rng.normal()])
            .collect();
        let s = solve_pnp(&cam, &obj, &img, &PnpConfig::default()).unwrap();
        let p = SVector::<f64, 6>::from_iterator(s.rvec.iter().chain(s.tvec.iter()).copied());
        let d = p - p0;
        chi2 += (d.transpose() * info * d)[(0, 0)];
        second += d * d.transpose();
        // The residual-based estimate sees the noise that was added.
        let est = s.covariance_from_residuals().unwrap();
        assert!(est[(5, 5)] > 0.0);
    }
    let mean_chi2 = chi2 / trials as f64;
    println!("mean chi2 {mean_chi2:.3} (6 expected)");
    assert!((mean_chi2 - 6.0).abs() < 0.6, "mean chi2 {mean_chi2}");
    for k in 0..6 {
        let ratio = second[(k, k)] / trials as f64 / cov[(k, k)];
        assert!((0.8..1.2).contains(&ratio), "coordinate {k}: ratio {ratio}");
    }
}

#[test]
fn refine_pnp_converges_from_a_nearby_pose() {
    let cam = camera();
    let obj = board();
    let pose = truth();
    let img = project(&cam, &pose, &obj);
    let s0 = solve_pnp(&cam, &obj, &img, &PnpConfig::default()).unwrap();
    let s = refine_pnp(
        &cam,
        &obj,
        &img,
        &(s0.rvec + Vector3::new(0.02, -0.01, 0.015)),
        &(s0.tvec + Vector3::new(0.01, 0.01, -0.03)),
        &PnpConfig::default(),
    )
    .unwrap();
    assert!(s.rms_px < 1e-9, "rms {}", s.rms_px);
    assert!(s.camera_from_object.rotation.angle_to(&pose.rotation) < 1e-9);
}

fn coord() -> impl Strategy<Value = f64> {
    prop_oneof![
        8 => -1000.0f64..1000.0,
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(0.0),
        1 => Just(1e300),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    #[test]
    fn garbage_never_panics(
        obj in proptest::collection::vec(proptest::array::uniform3(coord()), 0..12),
        img in proptest::collection::vec(proptest::array::uniform2(coord()), 0..12),
    ) {
        let cam = camera();
        if let Ok(s) = solve_pnp(&cam, &obj, &img, &PnpConfig::default()) {
            prop_assert!(s.rms_px.is_finite());
            let _ = s.covariance(0.5);
            let _ = s.covariance_from_residuals();
        }
        let _ = epnp(&cam, &obj, &img);
        let _ = refine_pnp(&cam, &obj, &img, &Vector3::new(0.1, 0.2, 0.3), &Vector3::new(0.0, 0.0, 1.0), &PnpConfig::default());
    }

    #[test]
    fn near_degenerate_scenes_never_panic(n in 4usize..12, seed in any::<u64>(), squash in 0.0f64..1e-6) {
        // Points nearly on a line or a plane, pixels from a random pose plus noise.
        let cam = camera();
        let mut rng = Rng(seed);
        let obj: Vec<[f64; 3]> = (0..n)
            .map(|_| { let a = rng.range(-0.3, 0.3); [a, a * 0.5 + squash * rng.normal(), squash * rng.normal()] })
            .collect();
        let img: Vec<[f64; 2]> = (0..n).map(|_| [rng.range(0.0, 640.0), rng.range(0.0, 480.0)]).collect();
        let _ = solve_pnp(&cam, &obj, &img, &PnpConfig::default());
        let _ = epnp(&cam, &obj, &img);
    }
}
