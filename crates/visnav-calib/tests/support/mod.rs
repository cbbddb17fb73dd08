//! Simulator renders of calibration boards seen by a known camera, for the calibration tests.
#![allow(clippy::unwrap_used, dead_code, reason = "test support")]

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use std::sync::Arc;
use visnav_geom::{CameraModel, Distortion, Intrinsics};
use visnav_image::Image;
use visnav_sim::render::{RenderConfig, Renderer, Scene, TexturedQuad};
use visnav_sim::rng::SimRng;
use visnav_sim::sensor::SensorConfig;
use visnav_sim::texture::AreaTexture;

/// A 640x480 camera with a real lens's distortion (barrel, as the OpenCV sample's).
pub fn camera() -> CameraModel {
    CameraModel::new(
        640,
        480,
        Intrinsics {
            fx: 612.0,
            fy: 608.5,
            cx: 324.3,
            cy: 236.8,
            skew: 0.0,
        },
        Distortion {
            k1: -0.23,
            k2: 0.11,
            p1: 0.0012,
            p2: -0.0007,
            k3: -0.02,
            ..Default::default()
        },
    )
    .unwrap()
}

/// `n` board poses (camera_from_board as world_from_quad with the camera at the origin):
/// the board's centre moved over a grid of image positions, 0.35-0.6 m away, tilted by up to
/// about 40 degrees about both axes, turned about its normal. Deterministic in `seed`.
pub fn poses(n: usize, seed: u64) -> Vec<Isometry3<f64>> {
    let mut rng = SimRng::new(seed);
    (0..n)
        .map(|i| {
            let gx = [-1.0, 0.0, 1.0][i % 3];
            let gy = [-1.0, 0.0, 1.0][(i / 3) % 3];
            let z = 0.35 + 0.25 * rng.uniform();
            let t = Vector3::new(gx * 0.16 * z / 0.45, gy * 0.11 * z / 0.45, z);
            let tilt_x = (rng.uniform() - 0.5) * 1.4;
            let tilt_y = (rng.uniform() - 0.5) * 1.4;
            let spin = (rng.uniform() - 0.5) * 0.6;
            Isometry3::from_parts(
                Translation3::from(t),
                UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI + tilt_x)
                    * UnitQuaternion::from_axis_angle(&Vector3::y_axis(), tilt_y)
                    * UnitQuaternion::from_axis_angle(&Vector3::z_axis(), spin),
            )
        })
        .collect()
}

/// Renders a textured board of `size_m` (its texture's top-left at the board frame's origin,
/// x right, y down, as OpenCV's board frame) at `pose`; returns the image and the projected
/// truth of `keypoints` (board-frame metres, top-left origin), `None` where not visible.
pub fn render(
    camera: &CameraModel,
    texture: &Arc<AreaTexture>,
    size_m: [f64; 2],
    keypoints: &[[f64; 2]],
    pose: &Isometry3<f64>,
    seed: u64,
) -> (Image<u8>, Vec<Option<[f64; 2]>>) {
    let (w, h) = (size_m[0], size_m[1]);
    let scene = Scene {
        sky: 0.3,
        illumination: 1.0,
        ir_leak: 1.0,
        quads: vec![TexturedQuad {
            name: "board".into(),
            world_from_quad: *pose,
            size_m,
            texture: texture.clone(),
            keypoints_m: keypoints
                .iter()
                .map(|p| [p[0] - w / 2.0, h / 2.0 - p[1]])
                .collect(),
            marker_id: None,
        }],
        ..Scene::default()
    };
    let mut renderer = Renderer::new(
        *camera,
        RenderConfig {
            sensor: SensorConfig::noisy(),
            ..Default::default()
        },
    )
    .unwrap();
    let mut img = Image::default();
    let truth = renderer
        .render_u8(
            &scene,
            &Isometry3::identity(),
            &mut SimRng::new(seed),
            &mut img,
        )
        .unwrap();
    let kp = truth.quads[0].keypoints_px.clone();
    (img, kp)
}
