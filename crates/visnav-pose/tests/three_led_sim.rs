//! Three-LED fixes on rendered dock frames: the simulator's noisy sensor, a 1280x1024 camera
//! (the paper's 1.3 Mpixel) with lens distortion, the target 0.5 to 2 m away at random lateral
//! offsets and yaws; the IR blob detector of visnav-detect, then [`solve`].
//!
//! Measured (100 frames, `cargo test -p visnav-pose --test three_led_sim -- --nocapture`), the
//! planar model: position error median 0.027 mm, 95th percentile 0.11 mm; yaw 0.0027 deg and
//! 0.011 deg; no failures (the targets: 0.1 mm / 0.01 deg and 0.5 mm / 0.05 deg; the
//! paper's: 2 mm, 0.2 deg). The assertions sit just above these.

#![allow(clippy::unwrap_used, reason = "test helpers on fixed, valid scenarios")]

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use visnav_detect::led::{Config, LedDetector};
use visnav_pose::three_led::{Model, ThreeLedConfig, ThreeLedTarget, order_leds, solve};
use visnav_sim::scenario::{CameraSpec, Mission, Scenario, Simulation};
use visnav_sim::sensor::SensorConfig;
use visnav_sim::vehicles::chaser::ChaserState;

const FRAMES: usize = 100;

/// The dock mission's detector settings (`visnav-missions`' `dock::sensor`): near LEDs image
/// as spots of sigma up to 4.5 px (a 3 mm LED at 0.5 m through a 1500 px lens), so the
/// centroid takes a 10 px margin around about 60 pixels above the threshold; the default
/// 2 px around 12 cuts the spot's tails unevenly and biases the centroid by up to 0.2 px.
fn dock_detector() -> Config {
    Config {
        centroid_margin_px: 10,
        expected_pixels_per_led: 60,
        max_box_side_px: 64,
        ..Config::default()
    }
}

struct Errors {
    position_mm: Vec<f64>,
    yaw_deg: Vec<f64>,
    failures: usize,
}

fn percentile(v: &mut [f64], p: f64) -> f64 {
    v.sort_by(f64::total_cmp);
    v[((v.len() - 1) as f64 * p).round() as usize]
}

fn scenario(state: ChaserState, seed: u64) -> Scenario {
    let mut s = Scenario::default_for("dock").unwrap();
    s.frames = 1;
    s.seed = seed;
    s.sensor = SensorConfig::noisy();
    let Mission::Dock(m) = &mut s.mission else {
        unreachable!()
    };
    m.camera = CameraSpec::dock_1280x1024();
    m.start = state;
    s
}

/// Runs `FRAMES` random placements through detection and the solver in both models (the same
/// frames: rendering is the test's cost).
fn run() -> [Errors; 2] {
    let mut rng = 0x5DEE_CE66_D1CE_5EEDu64;
    let mut uniform = move || {
        rng ^= rng << 13;
        rng ^= rng >> 7;
        rng ^= rng << 17;
        (rng >> 11) as f64 / (1u64 << 53) as f64
    };
    let target = ThreeLedTarget::new(0.15, 0.10).unwrap();
    let mut detector = LedDetector::new(dock_detector()).unwrap();
    let models = [Model::Planar, Model::General];
    let mut errors = models.map(|_| Errors {
        position_mm: vec![],
        yaw_deg: vec![],
        failures: 0,
    });
    for k in 0..FRAMES {
        let range = 0.5 + 1.5 * uniform();
        let state = ChaserState {
            // Bearing within +-0.15 rad and yaw within +-0.2 rad: the LEDs stay at least 90 px
            // inside the 0.40 rad half field of view.
            x_m: (uniform() - 0.5) * 0.3 * range,
            z_m: -range,
            yaw: (uniform() - 0.5) * 0.4,
            ..ChaserState::default()
        };
        let s = scenario(state, k as u64 + 1);
        let Mission::Dock(m) = &s.mission else {
            unreachable!()
        };
        let camera = m.camera.model().unwrap();
        let mut sim = Simulation::new(&s).unwrap();
        let frame = sim.step().unwrap().unwrap();
        let world_from_camera = Isometry3::from_parts(
            Translation3::new(state.x_m, 0.0, state.z_m),
            UnitQuaternion::from_axis_angle(&Vector3::y_axis(), state.yaw),
        );
        let truth = world_from_camera.inverse();
        let found = detector
            .detect_ir(&frame.views[0].image.view())
            .unwrap()
            .clone();
        let centroids: Vec<[f64; 2]> = found.blobs.iter().map(|b| b.centroid_px).collect();
        for (model, e) in models.iter().zip(errors.iter_mut()) {
            let cfg = ThreeLedConfig {
                model: *model,
                ..ThreeLedConfig::default()
            };
            match order_leds(&centroids).and_then(|px| solve(&camera, &target, &px, &cfg)) {
                Ok(f) => {
                    e.position_mm
                        .push((f.t_m - truth.translation.vector).norm() * 1e3);
                    e.yaw_deg.push((f.yaw_rad + state.yaw).abs().to_degrees());
                }
                Err(err) => {
                    eprintln!("frame {k} at {state:?}: {err}; {:?}", found.diagnostics);
                    e.failures += 1;
                }
            }
        }
    }
    errors
}

fn report(name: &str, e: &mut Errors) -> [f64; 4] {
    let f = [
        percentile(&mut e.position_mm, 0.5),
        percentile(&mut e.position_mm, 0.95),
        percentile(&mut e.yaw_deg, 0.5),
        percentile(&mut e.yaw_deg, 0.95),
    ];
    eprintln!(
        "{name}: position median {:.4} mm p95 {:.4} mm max {:.4} mm; yaw median {:.5} deg p95 {:.5} deg max {:.5}; failures {}",
        f[0],
        f[1],
        e.position_mm.last().unwrap(),
        f[2],
        f[3],
        e.yaw_deg.last().unwrap(),
        e.failures
    );
    f
}

#[test]
fn fixes_on_rendered_frames_meet_the_accuracy_targets() {
    let [mut planar, mut general] = run();
    let [pos50, pos95, yaw50, yaw95] = report("planar", &mut planar);
    assert_eq!(planar.failures, 0);
    // The targets are 0.1 mm / 0.01 deg median, 0.5 mm / 0.05 deg 95th percentile;
    // measured 0.027 mm / 0.0027 deg and 0.11 mm / 0.011 deg.
    assert!(pos50 <= 0.035 && pos95 <= 0.15, "{pos50} {pos95}");
    assert!(yaw50 <= 0.0035 && yaw95 <= 0.014, "{yaw50} {yaw95}");
    // Six unknowns from six coordinates: an exact fit, whose roll and pitch take up what the
    // planar model averages; the translation and the yaw come out about the same.
    let [pos50, pos95, yaw50, yaw95] = report("general", &mut general);
    assert_eq!(general.failures, 0);
    assert!(pos50 <= 0.035 && pos95 <= 0.15, "{pos50} {pos95}");
    assert!(yaw50 <= 0.0035 && yaw95 <= 0.014, "{yaw50} {yaw95}");
}
