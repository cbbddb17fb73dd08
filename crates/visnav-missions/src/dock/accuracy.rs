//! The vision sensor's accuracy and speed on the simulator: the target at 0.5 to 2 m, random
//! lateral offsets (bearing within +-0.15 rad) and yaws (+-0.2 rad), rendered with the noisy
//! sensor by a 1280x1024 camera with lens distortion (the paper's 1.3 Mpixel camera), each
//! frame fixed by [`DockSensor`] and compared with the truth.

use super::sensor::{DockSensor, dock_detector_config};
use anyhow::{Context, Result, anyhow};
use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use serde::Serialize;
use std::time::Instant;
use visnav_pose::three_led::{ThreeLedConfig, ThreeLedTarget};
use visnav_sim::rng::SimRng;
use visnav_sim::scenario::{CameraSpec, Mission, Scenario, Simulation};
use visnav_sim::sensor::SensorConfig;
use visnav_sim::vehicles::chaser::ChaserState;

/// The figures.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Accuracy {
    /// Frames evaluated.
    pub frames: usize,
    /// Frames without a fix.
    pub failures: usize,
    /// Median position error, millimetres.
    pub position_median_mm: f64,
    /// 95th percentile of the position error, millimetres.
    pub position_p95_mm: f64,
    /// Median yaw error, degrees.
    pub yaw_median_deg: f64,
    /// 95th percentile of the yaw error, degrees.
    pub yaw_p95_deg: f64,
    /// Median wall time of a fix (detection and solve), milliseconds.
    pub fix_median_ms: f64,
}

fn percentile(v: &mut [f64], p: f64) -> f64 {
    v.sort_by(f64::total_cmp);
    if v.is_empty() {
        return f64::NAN;
    }
    v[((v.len() - 1) as f64 * p).round() as usize]
}

/// Evaluates `frames` random placements (seeded by `seed`).
pub fn evaluate(frames: usize, seed: u64) -> Result<Accuracy> {
    let mut rng = SimRng::new(seed);
    let mut scenario = Scenario::default_for("dock").context("the dock scenario")?;
    scenario.frames = 1;
    scenario.sensor = SensorConfig::noisy();
    let Mission::Dock(m) = &mut scenario.mission else {
        return Err(anyhow!("the default dock scenario is not a dock mission"));
    };
    m.camera = CameraSpec::dock_1280x1024();
    let camera = m.camera.model()?;
    let target = ThreeLedTarget::new(m.a_m, m.b_m)?;
    let mut sensor = DockSensor::new(
        camera,
        target,
        dock_detector_config(),
        ThreeLedConfig::default(),
    )?;
    let (mut pos, mut yaw, mut ms) = (Vec::new(), Vec::new(), Vec::new());
    let mut failures = 0;
    for k in 0..frames {
        let range = 0.5 + 1.5 * rng.uniform();
        let state = ChaserState {
            x_m: (rng.uniform() - 0.5) * 0.3 * range,
            z_m: -range,
            yaw: (rng.uniform() - 0.5) * 0.4,
            ..ChaserState::default()
        };
        let mut s = scenario.clone();
        s.seed = seed.wrapping_add(k as u64 + 1);
        if let Mission::Dock(m) = &mut s.mission {
            m.start = state;
        }
        let frame = Simulation::new(&s)?
            .step()?
            .ok_or_else(|| anyhow!("no frame"))?;
        let view = frame.views.first().ok_or_else(|| anyhow!("no camera"))?;
        let truth = Isometry3::from_parts(
            Translation3::new(state.x_m, 0.0, state.z_m),
            UnitQuaternion::from_axis_angle(&Vector3::y_axis(), state.yaw),
        )
        .inverse();
        let t0 = Instant::now();
        let fix = sensor.fix(&view.image.view());
        ms.push(t0.elapsed().as_secs_f64() * 1e3);
        match fix {
            Ok(f) => {
                pos.push((f.fix.t_m - truth.translation.vector).norm() * 1e3);
                yaw.push((f.fix.yaw_rad + state.yaw).abs().to_degrees());
            }
            Err(_) => failures += 1,
        }
    }
    Ok(Accuracy {
        frames,
        failures,
        position_median_mm: percentile(&mut pos, 0.5),
        position_p95_mm: percentile(&mut pos, 0.95),
        yaw_median_deg: percentile(&mut yaw, 0.5),
        yaw_p95_deg: percentile(&mut yaw, 0.95),
        fix_median_ms: percentile(&mut ms, 0.5),
    })
}
