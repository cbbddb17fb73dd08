//! Criterion benchmark of a dock fix: IR blob detection on a rendered 1280x1024 frame (the
//! paper's 1.3 Mpixel camera) and the three-LED solve, planar and general
//! (`cargo bench -p visnav-pose --bench three_led`). The budget: 1 ms on one core.
#![allow(clippy::unwrap_used, reason = "benchmark setup on fixed, valid inputs")]

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use visnav_detect::led::{Config, LedDetector};
use visnav_pose::three_led::{Model, ThreeLedConfig, ThreeLedTarget, order_leds, solve};
use visnav_sim::scenario::{CameraSpec, Mission, Scenario, Simulation};
use visnav_sim::sensor::SensorConfig;
use visnav_sim::vehicles::chaser::ChaserState;

fn bench(c: &mut Criterion) {
    let mut s = Scenario::default_for("dock").unwrap();
    s.frames = 1;
    s.sensor = SensorConfig::noisy();
    let Mission::Dock(m) = &mut s.mission else {
        unreachable!()
    };
    m.camera = CameraSpec::dock_1280x1024();
    m.start = ChaserState {
        x_m: 0.1,
        z_m: -1.2,
        yaw: 0.1,
        ..ChaserState::default()
    };
    let camera = m.camera.model().unwrap();
    let mut sim = Simulation::new(&s).unwrap();
    let frame = sim.step().unwrap().unwrap();
    let image = &frame.views[0].image;
    let target = ThreeLedTarget::new(0.15, 0.10).unwrap();
    let mut detector = LedDetector::new(Config::default()).unwrap();
    for (name, model) in [
        ("dock_fix_1280x1024_planar", Model::Planar),
        ("dock_fix_1280x1024_general", Model::General),
    ] {
        let cfg = ThreeLedConfig {
            model,
            ..ThreeLedConfig::default()
        };
        c.bench_function(name, |b| {
            b.iter(|| {
                let found = detector.detect_ir(&black_box(image).view()).unwrap();
                let mut px = [[0.0; 2]; 3];
                for (p, blob) in px.iter_mut().zip(&found.blobs) {
                    *p = blob.centroid_px;
                }
                let px = order_leds(&px).unwrap();
                black_box(solve(&camera, &target, &px, &cfg).unwrap())
            })
        });
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
