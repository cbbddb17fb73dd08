//! Synthetic tests of the stereo LED constellation fix on the Micro-RoSA-2 lander head.
//!
//! The rig is built here from visnav-geom types with the lander's figures (480x640 portrait,
//! 50 deg vertical FOV so `f = 320 / tan(25 deg)`, 0.40 m baseline, 1.20 m high, tilted 32 deg
//! down, the simulator's mild barrel distortion), LED triples are projected with the camera
//! model and seeded Gaussian pixel noise is added.
#![allow(
    clippy::unwrap_used,
    reason = "test helpers outside #[test] fns unwrap on synthetic data they built themselves"
)]

use nalgebra::{
    Isometry3, Matrix3, Point2, Point3, Rotation3, Translation3, UnitQuaternion, Vector3,
};
use visnav_geom::{CameraModel, Distortion, Intrinsics, StereoRig};
use visnav_pose::constellation::{
    ConstellationError, LineConstellation, LineFitConfig, LineFix, RigidConstellation,
    RigidFitConfig, StereoConfig, StereoLineLocalizer, StereoTriangulator, fit_rigid,
};

/// splitmix64 with Box-Muller normals: deterministic, seeded, no dependency.
struct Rng(u64);

impl Rng {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [0, 1).
    fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.uniform()
    }
    fn normal(&mut self) -> f64 {
        let u1 = self.uniform().max(1e-300);
        let u2 = self.uniform();
        (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
    }
}

/// The lander head: both cameras and their poses in the lander frame (x forward, y left, z up).
struct Head {
    rig: StereoRig,
    world_from_left: Isometry3<f64>,
    world_from_right: Isometry3<f64>,
}

fn camera_pose(y: f64, height_m: f64, tilt_down: f64) -> Isometry3<f64> {
    // Camera looking along lander +x: camera x = -lander y, camera y = -lander z.
    let look = Rotation3::from_matrix_unchecked(Matrix3::new(
        0.0, 0.0, 1.0, -1.0, 0.0, 0.0, 0.0, -1.0, 0.0,
    ));
    let tilt = Rotation3::from_axis_angle(&Vector3::y_axis(), tilt_down);
    Isometry3::from_parts(
        Translation3::new(0.0, y, height_m),
        UnitQuaternion::from_rotation_matrix(&(tilt * look)),
    )
}

fn lander_head() -> Head {
    let f = 320.0 / 25f64.to_radians().tan();
    let intrinsics = Intrinsics {
        fx: f,
        fy: f,
        cx: 239.5,
        cy: 319.5,
        skew: 0.0,
    };
    let distortion = Distortion {
        k1: -0.05,
        k2: 0.01,
        ..Default::default()
    };
    let cam = CameraModel::new(480, 640, intrinsics, distortion).unwrap();
    let world_from_left = camera_pose(0.20, 1.20, 32f64.to_radians());
    let world_from_right = camera_pose(-0.20, 1.20, 32f64.to_radians());
    let right_from_left = world_from_right.inverse() * world_from_left;
    let rig = StereoRig::from_r_t(
        cam,
        cam,
        &right_from_left.rotation.to_rotation_matrix().into_inner(),
        &right_from_left.translation.vector,
    )
    .unwrap();
    Head {
        rig,
        world_from_left,
        world_from_right,
    }
}

/// The rover's three LEDs (back, middle, front) in the lander frame: middle at ground distance
/// `distance_m` on bearing `bearing` from the head, heading `heading` (radians about z), LEDs
/// 0.12 m above the ground.
fn rover_leds(
    line: &LineConstellation,
    distance_m: f64,
    bearing: f64,
    heading: f64,
) -> [Point3<f64>; 3] {
    let p = Vector3::new(distance_m * bearing.cos(), distance_m * bearing.sin(), 0.12);
    let h = Vector3::new(heading.cos(), heading.sin(), 0.0);
    line.offsets_m().map(|s| Point3::from(p + h * s))
}

fn project(
    head: &Head,
    points_in_world: &[Point3<f64>],
    sigma_px: f64,
    rng: &mut Rng,
) -> (Vec<Point2<f64>>, Vec<Point2<f64>>) {
    let noisy = |cam: &CameraModel, world_from_cam: &Isometry3<f64>, rng: &mut Rng| {
        points_in_world
            .iter()
            .map(|p| {
                let px = cam.project(&(world_from_cam.inverse() * p)).unwrap();
                // Every synthetic LED must be inside the image, or the scene is unrealistic.
                assert!(
                    (0.0..f64::from(cam.width) - 1.0).contains(&px.x)
                        && (0.0..f64::from(cam.height) - 1.0).contains(&px.y),
                    "{p} projects outside the image at {px}"
                );
                Point2::new(
                    px.x + sigma_px * rng.normal(),
                    px.y + sigma_px * rng.normal(),
                )
            })
            .collect::<Vec<_>>()
    };
    let l = noisy(&head.rig.left, &head.world_from_left, rng);
    let r = noisy(&head.rig.right, &head.world_from_right, rng);
    (l, r)
}

fn to_left(head: &Head, p: &Point3<f64>) -> Point3<f64> {
    head.world_from_left.inverse() * p
}

fn localizer(head: &Head, sigma_px: f64) -> StereoLineLocalizer {
    let stereo = StereoConfig {
        pixel_sigma_px: sigma_px,
        ..StereoConfig::default()
    };
    StereoLineLocalizer::new(
        &head.rig,
        stereo,
        LineConstellation::micro_rosa_2(),
        LineFitConfig::default(),
    )
    .unwrap()
}

fn v3(a: [f64; 3]) -> Vector3<f64> {
    Vector3::from(a)
}

/// Statistics of repeated noisy fixes of one rover pose.
struct Stats {
    /// RMS 3-D deviation of `position_m` from its mean, metres.
    precision_m: f64,
    /// RMS deviation along the viewing ray (range), metres; the rest is across it.
    range_precision_m: f64,
    /// Norm of the mean error of `position_m`, metres.
    bias_m: f64,
    /// `sqrt(trace)` of the mean predicted position covariance, metres.
    predicted_m: f64,
    /// RMS heading angle error, radians.
    heading_rms: f64,
    /// Predicted heading angle standard deviation (`sqrt(trace)` of its covariance), radians.
    heading_predicted: f64,
    /// Mean error of the two segment lengths, metres.
    segment_bias_m: [f64; 2],
    /// RMS error of the two segment lengths per fix, metres.
    segment_rms_m: [f64; 2],
    /// Largest residual seen, metres.
    max_residual_m: f64,
    failures: usize,
}

fn repeat_fixes(
    head: &Head,
    distance_m: f64,
    bearing: f64,
    heading: f64,
    sigma_px: f64,
    n: usize,
    seed: u64,
) -> Stats {
    let line = LineConstellation::micro_rosa_2();
    let leds = rover_leds(&line, distance_m, bearing, heading);
    let truth = to_left(head, &leds[1]);
    let truth_heading = (to_left(head, &leds[2]) - to_left(head, &leds[0])).normalize();
    let mut loc = localizer(head, sigma_px);
    let mut rng = Rng(seed);
    let mut fixes: Vec<LineFix> = Vec::new();
    let mut failures = 0;
    for _ in 0..n {
        let (l, r) = project(head, &leds, sigma_px, &mut rng);
        match loc.fix(&l, &r) {
            Ok(f) => fixes.push(f),
            Err(_) => failures += 1,
        }
    }
    let m = fixes.len() as f64;
    let mean = fixes
        .iter()
        .fold(Vector3::zeros(), |s, f| s + v3(f.position_in_left_m))
        / m;
    let precision_m = (fixes
        .iter()
        .map(|f| (v3(f.position_in_left_m) - mean).norm_squared())
        .sum::<f64>()
        / m)
        .sqrt();
    let ray = truth.coords.normalize();
    let range_precision_m = (fixes
        .iter()
        .map(|f| (v3(f.position_in_left_m) - mean).dot(&ray).powi(2))
        .sum::<f64>()
        / m)
        .sqrt();
    let predicted_m = (fixes
        .iter()
        .map(|f| f.position_covariance().trace())
        .sum::<f64>()
        / m)
        .sqrt();
    let heading_rms = (fixes
        .iter()
        .map(|f| v3(f.heading_in_left).angle(&truth_heading).powi(2))
        .sum::<f64>()
        / m)
        .sqrt();
    let heading_predicted = (fixes
        .iter()
        .map(|f| f.heading_covariance().trace())
        .sum::<f64>()
        / m)
        .sqrt();
    let segment_bias_m = [0, 1].map(|k| {
        fixes.iter().map(|f| f.segment_lengths_m[k]).sum::<f64>() / m
            - [line.lbm_m(), line.lmf_m()][k]
    });
    let segment_rms_m = [0, 1].map(|k| {
        let truth = [line.lbm_m(), line.lmf_m()][k];
        (fixes
            .iter()
            .map(|f| (f.segment_lengths_m[k] - truth).powi(2))
            .sum::<f64>()
            / m)
            .sqrt()
    });
    Stats {
        segment_rms_m,
        precision_m,
        range_precision_m,
        bias_m: (mean - truth.coords).norm(),
        predicted_m,
        heading_rms,
        heading_predicted,
        segment_bias_m,
        max_residual_m: fixes.iter().map(|f| f.residual_m).fold(0.0, f64::max),
        failures,
    }
}

#[test]
fn noise_free_fixes_are_exact_from_3_to_8_m() {
    let head = lander_head();
    let line = LineConstellation::micro_rosa_2();
    let mut loc = localizer(&head, 0.05);
    let mut rng = Rng(1);
    for d in [3.0, 4.0, 5.0, 6.0, 7.0, 7.5, 8.0] {
        for heading in [0.0, 0.7, 1.6, 2.5, -2.2] {
            let bearing = rng.range(-0.2, 0.2);
            let leds = rover_leds(&line, d, bearing, heading);
            let (l, r) = project(&head, &leds, 0.0, &mut rng);
            let fix = loc.fix(&l, &r).unwrap();
            let truth = to_left(&head, &leds[1]);
            let truth_h = (to_left(&head, &leds[2]) - to_left(&head, &leds[0])).normalize();
            // Undistortion converges to 1e-12 normalized units; at 8 m that is ~1e-11 m.
            assert!(
                (v3(fix.position_in_left_m) - truth.coords).norm() < 1e-8,
                "d {d} h {heading}"
            );
            assert!(v3(fix.heading_in_left).angle(&truth_h) < 1e-8);
            assert!(fix.residual_m < 1e-8);
            assert!((fix.segment_lengths_m[0] - 0.10).abs() < 1e-8);
            assert!((fix.segment_lengths_m[1] - 0.30).abs() < 1e-8);
            for (k, led) in leds.iter().enumerate() {
                assert!((v3(fix.leds_in_left_m[k]) - to_left(&head, led).coords).norm() < 1e-8);
            }
        }
    }
}

#[test]
fn precision_at_7_5_m_with_0_05_px_noise_matches_the_propagated_covariance() {
    let head = lander_head();
    let s = repeat_fixes(&head, 7.5, 0.1, 0.6, 0.05, 400, 7);
    eprintln!(
        "7.5 m, 0.05 px: precision {:.2} mm (along the ray {:.2} mm, across {:.2} mm; predicted {:.2} mm), bias {:.2} mm, heading {:.3} deg \
         (predicted {:.3} deg), segment bias {:.2} / {:.2} mm, max residual {:.2} mm",
        s.precision_m * 1e3,
        s.range_precision_m * 1e3,
        (s.precision_m.powi(2) - s.range_precision_m.powi(2))
            .max(0.0)
            .sqrt()
            * 1e3,
        s.predicted_m * 1e3,
        s.bias_m * 1e3,
        s.heading_rms.to_degrees(),
        s.heading_predicted.to_degrees(),
        s.segment_bias_m[0] * 1e3,
        s.segment_bias_m[1] * 1e3,
        s.max_residual_m * 1e3
    );
    assert_eq!(s.failures, 0);
    // 400 repeats estimate an RMS to about 1/sqrt(2 * 400) = 3.5 %; 15 % allows for the
    // first-order propagation at 7.5 m (disparity 37 px, so the 1/d nonlinearity is < 1 %).
    let ratio = s.precision_m / s.predicted_m;
    assert!(
        (0.85..1.15).contains(&ratio),
        "precision / predicted = {ratio}"
    );
    let hratio = s.heading_rms / s.heading_predicted;
    assert!(
        (0.85..1.15).contains(&hratio),
        "heading rms / predicted = {hratio}"
    );
    // The figure itself: depth noise per LED is Z^2 / (b f) * sqrt(2) * 0.05 px = 15 mm at
    // 7.6 m range, and the middle LED's least-squares estimate keeps 0.62 of it (9 mm).
    assert!(s.precision_m < 0.011, "precision {} m", s.precision_m);
    // Bias: the 1/d estimator is biased by ~(sigma_d / d)^2 Z: a few tenths of a millimetre;
    // the mean of 400 fixes is known to precision / 20 = 0.5 mm.
    assert!(s.bias_m < 0.002, "bias {} m", s.bias_m);
    assert!(s.heading_rms < 4f64.to_radians());
    // The 5 mm goal: precision is linear in the centroid noise and the estimator is already at
    // its first-order bound (ratio above), so 5 mm at 7.5 m needs ~0.03 px centroids with this
    // 0.40 m baseline. Check that 0.025 px meets it.
    let fine = repeat_fixes(&head, 7.5, 0.1, 0.6, 0.025, 400, 8);
    eprintln!(
        "7.5 m, 0.025 px: precision {:.2} mm",
        fine.precision_m * 1e3
    );
    assert!(fine.precision_m < 0.005, "precision {} m", fine.precision_m);
}

#[test]
fn eighty_fixes_from_3_to_8_m_never_fail_and_segments_are_accurate() {
    let head = lander_head();
    let line = LineConstellation::micro_rosa_2();
    let mut loc = localizer(&head, 0.05);
    let mut rng = Rng(42);
    let mut seg_err = [0.0f64; 2];
    let mut pos_err2 = 0.0;
    for _ in 0..80 {
        let d = rng.range(3.0, 8.0);
        let leds = rover_leds(
            &line,
            d,
            rng.range(-0.2, 0.2),
            rng.range(-std::f64::consts::PI, std::f64::consts::PI),
        );
        let (l, r) = project(&head, &leds, 0.05, &mut rng);
        let fix = loc.fix(&l, &r).unwrap();
        seg_err[0] += fix.segment_lengths_m[0] - 0.10;
        seg_err[1] += fix.segment_lengths_m[1] - 0.30;
        pos_err2 += (v3(fix.position_in_left_m) - to_left(&head, &leds[1]).coords).norm_squared();
    }
    let seg_bias = seg_err.map(|e| e / 80.0);
    eprintln!(
        "80 fixes 3..8 m at 0.05 px: RMS position error {:.2} mm, segment inaccuracy {:.2} / {:.2} mm",
        (pos_err2 / 80.0).sqrt() * 1e3,
        seg_bias[0] * 1e3,
        seg_bias[1] * 1e3
    );
    // Goal: segment-length inaccuracy <= 10 mm.
    assert!(seg_bias.iter().all(|e| e.abs() < 0.010), "{seg_bias:?}");
}

#[test]
fn accuracy_and_precision_versus_distance() {
    let head = lander_head();
    let mut last_precision = 0.0;
    for (k, d) in [3.0, 4.0, 5.0, 6.0, 7.0, 7.5, 8.0].into_iter().enumerate() {
        let s = repeat_fixes(&head, d, -0.15, 2.0, 0.05, 200, 100 + k as u64);
        eprintln!(
            "{d:.1} m: precision {:.2} mm (pred {:.2}), accuracy (bias) {:.2} mm, heading {:.3} deg, \
             segment bias {:+.2} / {:+.2} mm (per fix RMS {:.1} / {:.1} mm)",
            s.precision_m * 1e3,
            s.predicted_m * 1e3,
            s.bias_m * 1e3,
            s.heading_rms.to_degrees(),
            s.segment_bias_m[0] * 1e3,
            s.segment_bias_m[1] * 1e3,
            s.segment_rms_m[0] * 1e3,
            s.segment_rms_m[1] * 1e3
        );
        assert_eq!(s.failures, 0);
        // Depth noise grows as Z^2: precision must grow with distance.
        assert!(s.precision_m > last_precision);
        last_precision = s.precision_m;
        let ratio = s.precision_m / s.predicted_m;
        // 200 repeats: 5 % sampling error; 20 % band.
        assert!((0.8..1.2).contains(&ratio), "{d} m ratio {ratio}");
        assert!(s.segment_bias_m.iter().all(|e| e.abs() < 0.010));
    }
}

#[test]
fn a_glint_does_not_change_the_fix() {
    let head = lander_head();
    let line = LineConstellation::micro_rosa_2();
    let mut loc = localizer(&head, 0.05);
    let mut rng = Rng(3);
    for trial in 0..20 {
        let leds = rover_leds(
            &line,
            rng.range(3.0, 8.0),
            rng.range(-0.2, 0.2),
            rng.range(-3.0, 3.0),
        );
        let (l, r) = project(&head, &leds, 0.05, &mut rng);
        let clean = loc.fix(&l, &r).unwrap();
        // A glint off a rock near the rover, seen by both cameras, inserted at the front.
        let glint = Point3::new(
            leds[1].x + rng.range(-0.5, 0.5),
            leds[1].y + rng.range(-0.5, 0.5),
            0.02,
        );
        let (gl, gr) = project(&head, &[glint], 0.05, &mut rng);
        let l2: Vec<_> = gl.iter().chain(&l).copied().collect();
        let r2: Vec<_> = r.iter().chain(&gr).copied().collect();
        let fix = loc.fix(&l2, &r2).unwrap();
        assert!(fix.triples_fitted >= 1);
        assert_eq!(
            fix.position_in_left_m, clean.position_in_left_m,
            "trial {trial}"
        );
        assert_eq!(fix.heading_in_left, clean.heading_in_left);
        // Left indices shifted by the glint in front; right ones unchanged.
        for k in 0..3 {
            assert_eq!(fix.centroids[k][0], clean.centroids[k][0] + 1);
            assert_eq!(fix.centroids[k][1], clean.centroids[k][1]);
        }
        // Only in the left image: same.
        let fix = loc.fix(&l2, &r).unwrap();
        assert_eq!(fix.position_in_left_m, clean.position_in_left_m);
    }
}

#[test]
fn a_left_right_ambiguity_gives_candidates_and_the_fit_picks_right() {
    let head = lander_head();
    let line = LineConstellation::micro_rosa_2();
    let mut loc = localizer(&head, 0.05);
    let mut rng = Rng(5);
    // Heading across the view (along lander y): all three LEDs have the same camera y and z, so
    // they lie on one image row in both cameras and every left LED fits every right LED.
    let leds = rover_leds(&line, 5.0, 0.0, std::f64::consts::FRAC_PI_2);
    let (l, mut r) = project(&head, &leds, 0.05, &mut rng);
    r.reverse();
    let fix = loc.fix(&l, &r).unwrap();
    let matches = loc.last_matches();
    assert!(
        matches.points.len() > 3,
        "{} candidates",
        matches.points.len()
    );
    assert!(matches.points.iter().all(|p| p.ambiguous));
    // Candidates come in left-x order (left LEDs were listed by x already here: heading along
    // +y runs right to left in the image, so check the order of left x itself).
    let xs: Vec<f64> = matches.points.iter().map(|p| l[p.left_index].x).collect();
    assert!(xs.windows(2).all(|w| w[0] <= w[1]) || xs.windows(2).all(|w| w[0] >= w[1]));
    // The wrong pairings triangulate to points whose distances fail the side gates; any
    // triple that passes must fit far worse than the right one.
    assert!(fix.triples_fitted >= 1);
    // Right list reversed: LED k is right index 2 - k.
    assert_eq!(fix.centroids, [[0, 2], [1, 1], [2, 0]]);
    assert!((v3(fix.position_in_left_m) - to_left(&head, &leds[1]).coords).norm() < 0.02);
    if let Some(runner_up) = fix.runner_up_residual_m {
        assert!(runner_up > 3.0 * fix.residual_m);
    }
    // With the gates opened wide every pairing of the candidates (those of the 3! whose three
    // pairs passed the epipolar and disparity gates) is fitted, and the right one wins.
    let open = LineFitConfig::new(100.0, 0.0, 100.0).unwrap();
    let fix = visnav_pose::constellation::fit_line(&line, &matches.points, &open).unwrap();
    assert!(
        fix.triples_fitted >= 3,
        "{} fitted of {} candidates",
        fix.triples_fitted,
        matches.points.len()
    );
    assert_eq!(fix.centroids, [[0, 2], [1, 1], [2, 0]]);
    assert!(fix.runner_up_residual_m.unwrap() > 3.0 * fix.residual_m);
}

fn tetra() -> RigidConstellation {
    RigidConstellation::new(&[
        Point3::new(0.0, 0.0, 0.0),
        Point3::new(0.35, 0.0, 0.0),
        Point3::new(0.05, 0.25, 0.0),
        Point3::new(0.12, 0.08, 0.20),
    ])
    .unwrap()
}

/// A random `left_from_body` that puts the constellation 3..5 m in front of the left camera.
fn random_pose(rng: &mut Rng) -> Isometry3<f64> {
    let axis = Vector3::new(rng.normal(), rng.normal(), rng.normal()).normalize();
    let r =
        UnitQuaternion::from_axis_angle(&nalgebra::Unit::new_normalize(axis), rng.range(-3.0, 3.0));
    Isometry3::from_parts(
        Translation3::new(
            rng.range(-0.4, 0.4),
            rng.range(-0.3, 0.5),
            rng.range(3.0, 5.0),
        ),
        r,
    )
}

fn rigid_pixels(
    head: &Head,
    c: &RigidConstellation,
    left_from_body: &Isometry3<f64>,
    sigma: f64,
    rng: &mut Rng,
) -> (Vec<Point2<f64>>, Vec<Point2<f64>>) {
    let world: Vec<_> = c
        .leds_in_body()
        .iter()
        .map(|p| head.world_from_left * (left_from_body * p))
        .collect();
    project(head, &world, sigma, rng)
}

#[test]
fn kabsch_recovers_a_random_6dof_pose_exactly_without_noise() {
    let head = lander_head();
    let c = tetra();
    let mut tri = StereoTriangulator::new(&head.rig, StereoConfig::default()).unwrap();
    let mut rng = Rng(11);
    for _ in 0..50 {
        let pose = random_pose(&mut rng);
        let (mut l, r) = rigid_pixels(&head, &c, &pose, 0.0, &mut rng);
        l.rotate_left(1); // order must not matter
        let m = tri.triangulate(&l, &r).unwrap();
        let fix = fit_rigid(&c, &m.points, &RigidFitConfig::default()).unwrap();
        assert!(fix.full_pose);
        let est = fix.left_from_body();
        assert!(est.rotation.angle_to(&pose.rotation) < 1e-9);
        assert!((est.translation.vector - pose.translation.vector).norm() < 1e-9);
        assert!(fix.residual_m < 1e-9);
    }
}

#[test]
fn kabsch_covariance_matches_the_scatter_over_500_trials() {
    let head = lander_head();
    let c = tetra();
    let sigma = 0.1;
    let stereo = StereoConfig {
        pixel_sigma_px: sigma,
        ..StereoConfig::default()
    };
    let mut tri = StereoTriangulator::new(&head.rig, stereo).unwrap();
    let mut rng = Rng(13);
    let pose = random_pose(&mut rng);
    let n = 500;
    let mut scatter = nalgebra::Matrix6::<f64>::zeros();
    let mut predicted = nalgebra::Matrix6::<f64>::zeros();
    let mut nees = 0.0;
    for _ in 0..n {
        let (l, r) = rigid_pixels(&head, &c, &pose, sigma, &mut rng);
        let m = tri.triangulate(&l, &r).unwrap();
        let fix = fit_rigid(&c, &m.points, &RigidFitConfig::default()).unwrap();
        let est = fix.left_from_body();
        // Left perturbation: R_est = exp(dtheta) R_true.
        let dtheta = (est.rotation * pose.rotation.inverse()).scaled_axis();
        let dt = est.translation.vector - pose.translation.vector;
        let e = nalgebra::Vector6::new(dtheta.x, dtheta.y, dtheta.z, dt.x, dt.y, dt.z);
        let cov = fix.covariance_matrix();
        scatter += e * e.transpose();
        predicted += cov;
        nees += (e.transpose() * cov.try_inverse().unwrap() * e)[(0, 0)];
    }
    scatter /= n as f64;
    predicted /= n as f64;
    nees /= n as f64;
    let rot = scatter.fixed_view::<3, 3>(0, 0).trace() / predicted.fixed_view::<3, 3>(0, 0).trace();
    let tra = scatter.fixed_view::<3, 3>(3, 3).trace() / predicted.fixed_view::<3, 3>(3, 3).trace();
    eprintln!(
        "rigid 4-LED, 0.1 px: scatter/predicted rotation {rot:.3}, translation {tra:.3}, mean NEES {nees:.2} (6 expected)"
    );
    assert!((1.0 / 1.5..1.5).contains(&rot), "rotation ratio {rot}");
    assert!((1.0 / 1.5..1.5).contains(&tra), "translation ratio {tra}");
    assert!((6.0 / 1.5..6.0 * 1.5).contains(&nees), "NEES {nees}");
}

#[test]
fn rigid_fit_finds_the_assignment_among_glints() {
    let head = lander_head();
    let c = tetra();
    let mut tri = StereoTriangulator::new(&head.rig, StereoConfig::default()).unwrap();
    let mut rng = Rng(17);
    for _ in 0..20 {
        let pose = random_pose(&mut rng);
        let (mut l, mut r) = rigid_pixels(&head, &c, &pose, 0.05, &mut rng);
        let glint = head.world_from_left * (pose * Point3::new(0.2, -0.1, 0.1));
        let (gl, gr) = project(&head, &[glint], 0.05, &mut rng);
        l.insert(2, gl[0]);
        r.push(gr[0]);
        let m = tri.triangulate(&l, &r).unwrap();
        let fix = fit_rigid(&c, &m.points, &RigidFitConfig::default()).unwrap();
        assert_eq!(fix.centroids, vec![[0, 0], [1, 1], [3, 2], [4, 3]]);
        assert!(fix.left_from_body().rotation.angle_to(&pose.rotation) < 0.05);
        // A search budget too small for the candidates is an error, not a guess.
        let tiny = RigidFitConfig {
            max_search_nodes: 3,
            ..RigidFitConfig::default()
        };
        assert!(matches!(
            fit_rigid(&c, &m.points, &tiny),
            Err(ConstellationError::SearchTooLarge { max: 3 })
        ));
    }
}

#[test]
fn the_line_as_a_rigid_constellation_agrees_with_the_line_fit() {
    let head = lander_head();
    let line = LineConstellation::micro_rosa_2();
    let rigid = RigidConstellation::new(&line.leds_in_body()).unwrap();
    assert!(rigid.is_collinear());
    let mut loc = localizer(&head, 0.05);
    let mut rng = Rng(19);
    let leds = rover_leds(&line, 6.0, 0.2, -1.0);
    let (l, r) = project(&head, &leds, 0.0, &mut rng);
    let fix = loc.fix(&l, &r).unwrap();
    let rfix = fit_rigid(
        &rigid,
        &loc.last_matches().points,
        &RigidFitConfig::default(),
    )
    .unwrap();
    assert!(!rfix.full_pose);
    let t = v3(rfix.translation_left_from_body_m);
    assert!((t - v3(fix.position_in_left_m)).norm() < 1e-8);
    let x_axis = rfix.left_from_body().rotation * Vector3::x();
    assert!(x_axis.angle(&v3(fix.heading_in_left)) < 1e-8);
    // The roll about the line is unobservable: the covariance is zero along it.
    let cov = rfix.covariance_matrix();
    let roll = cov.fixed_view::<3, 3>(0, 0);
    let along = v3(fix.heading_in_left);
    assert!((along.transpose() * roll * along)[(0, 0)].abs() < 1e-12);
}

#[test]
fn bad_input_gives_errors_not_panics() {
    let head = lander_head();
    let mut loc = localizer(&head, 0.05);
    let nan = Point2::new(f64::NAN, 1.0);
    let far = Point2::new(1e300, -1e300);
    let ok = Point2::new(240.0, 320.0);
    assert!(matches!(
        loc.fix(&[], &[]),
        Err(ConstellationError::TooFewPoints { .. })
    ));
    assert!(loc.fix(&[nan, far, ok], &[ok, nan, far]).is_err());
    assert_eq!(loc.last_matches().unusable_left.len(), 2);
    assert!(loc.fix(&[ok; 3], &[ok; 3]).is_err());
    // Many detections: bounded by max_candidates.
    let many: Vec<_> = (0..40)
        .map(|i| Point2::new(100.0 + f64::from(i), 300.0))
        .collect();
    assert!(matches!(
        loc.fix(&many, &many),
        Err(ConstellationError::TooManyCandidates { .. })
    ));
    assert!(StereoConfig::new(0.0, 0.5, 30.0, 0.1, Default::default(), 64).is_err());
    assert!(StereoConfig::new(2.0, 5.0, 3.0, 0.1, Default::default(), 64).is_err());
    assert!(StereoConfig::new(2.0, 0.5, 30.0, f64::NAN, Default::default(), 64).is_err());
    assert!(StereoConfig::new(2.0, 0.5, 30.0, 0.1, Default::default(), 64).is_ok());
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(64))]
    #[test]
    fn arbitrary_centroids_never_panic(
        l in proptest::collection::vec((-1e4f64..1e4, -1e4f64..1e4), 0..8),
        r in proptest::collection::vec((-1e4f64..1e4, -1e4f64..1e4), 0..8),
    ) {
        let head = lander_head();
        let mut loc = localizer(&head, 0.05);
        let l: Vec<_> = l.into_iter().map(|(x, y)| Point2::new(x, y)).collect();
        let r: Vec<_> = r.into_iter().map(|(x, y)| Point2::new(x, y)).collect();
        let _ = loc.fix(&l, &r);
        let m = loc.last_matches().points.clone();
        let _ = fit_rigid(&tetra(), &m, &RigidFitConfig::default());
    }
}

#[test]
fn point_covariance_matches_the_scatter_and_optimal_beats_midpoint() {
    let head = lander_head();
    let sigma = 0.1;
    let stereo = StereoConfig {
        pixel_sigma_px: sigma,
        ..StereoConfig::default()
    };
    let mut tri = StereoTriangulator::new(&head.rig, stereo).unwrap();
    let mut rng = Rng(23);
    // Off-centre (distortion and the 32 deg tilt both matter) at 7.5 m.
    let p = Point3::new(7.3, 1.2, 0.12);
    let truth = to_left(&head, &p).coords;
    let n = 2000;
    let mut scatter = Matrix3::zeros();
    let mut predicted = Matrix3::zeros();
    let (mut e_opt, mut e_mid) = (0.0, 0.0);
    for _ in 0..n {
        let (l, r) = project(&head, &[p], sigma, &mut rng);
        let m = tri.triangulate(&l, &r).unwrap();
        assert_eq!(m.points.len(), 1);
        let sp = m.points[0];
        assert!(!sp.ambiguous);
        let e = v3(sp.optimal_in_left) - truth;
        scatter += e * e.transpose();
        predicted += sp.covariance();
        e_opt += e.norm_squared();
        e_mid += (v3(sp.midpoint_in_left) - truth).norm_squared();
        assert_eq!(sp.point_in_left, sp.optimal_in_left);
    }
    scatter /= f64::from(n);
    predicted /= f64::from(n);
    // 2000 samples: the trace is known to ~3 %; 10 % band. The direction of largest spread
    // (the viewing ray) must agree too.
    let ratio = scatter.trace() / predicted.trace();
    eprintln!(
        "point at 7.5 m, 0.1 px: scatter/predicted trace {ratio:.3}; RMS error optimal {:.2} mm, \
         midpoint {:.2} mm",
        (e_opt / f64::from(n)).sqrt() * 1e3,
        (e_mid / f64::from(n)).sqrt() * 1e3
    );
    assert!((0.9..1.1).contains(&ratio), "{ratio}");
    let major = |m: &Matrix3<f64>| {
        let eig = m.symmetric_eigen();
        eig.eigenvectors.column(eig.eigenvalues.imax()).into_owned()
    };
    assert!(
        major(&scatter)
            .angle(&major(&predicted))
            .min(std::f64::consts::PI - major(&scatter).angle(&major(&predicted)))
            < 0.02
    );
    assert!(
        major(&predicted)
            .angle(&truth)
            .min(std::f64::consts::PI - major(&predicted).angle(&truth))
            < 0.05
    );
    // The optimal correction is the maximum-likelihood point; the midpoint is not, but with
    // a parallel configuration and equal noise both are within a few per cent.
    assert!(e_opt <= e_mid * 1.01, "optimal {e_opt} midpoint {e_mid}");
}

#[test]
fn line_fix_serializes_with_the_cli_keys() {
    let head = lander_head();
    let line = LineConstellation::micro_rosa_2();
    let mut loc = localizer(&head, 0.05);
    let mut rng = Rng(29);
    let (l, r) = project(&head, &rover_leds(&line, 5.0, 0.1, 1.0), 0.05, &mut rng);
    let fix = loc.fix(&l, &r).unwrap();
    // `visnav localize stereo --jsonl` prints position_m, heading, leds_m, residual_m.
    let v = serde_json::to_value(fix).unwrap();
    assert_eq!(v["position_m"].as_array().unwrap().len(), 3);
    assert_eq!(v["heading"].as_array().unwrap().len(), 3);
    assert_eq!(v["leds_m"].as_array().unwrap().len(), 3);
    assert!(v["residual_m"].as_f64().unwrap() >= 0.0);
    let back: LineFix = serde_json::from_value(v).unwrap();
    assert_eq!(back, fix);
}

#[test]
fn the_midpoint_method_is_selectable() {
    let head = lander_head();
    let stereo = StereoConfig {
        method: visnav_pose::constellation::TriangulationMethod::Midpoint,
        ..StereoConfig::default()
    };
    let mut tri = StereoTriangulator::new(&head.rig, stereo).unwrap();
    let mut rng = Rng(31);
    let p = Point3::new(5.0, -0.4, 0.12);
    let (l, r) = project(&head, &[p], 0.1, &mut rng);
    let sp = tri.triangulate(&l, &r).unwrap().points[0];
    assert_eq!(sp.point_in_left, sp.midpoint_in_left);
    // With noise the two differ by a fraction of the depth uncertainty, and the ray gap is the
    // epipolar residual seen at that depth.
    let sigma_depth = sp.covariance().trace().sqrt();
    assert!((v3(sp.midpoint_in_left) - v3(sp.optimal_in_left)).norm() < 0.2 * sigma_depth);
    assert!(sp.ray_gap_m > 0.0);
    let (l0, r0) = project(&head, &[p], 0.0, &mut rng);
    let sp0 = tri.triangulate(&l0, &r0).unwrap().points[0];
    assert!((v3(sp0.midpoint_in_left) - to_left(&head, &p).coords).norm() < 1e-9);
    assert!(sp0.ray_gap_m < 1e-9 && sp0.epipolar_residual_px.abs() < 1e-6);
}
