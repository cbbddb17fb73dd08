//! The simulated 640x480 follow-mission frame that the fiducial bench times and the peer
//! harness (`examples/peer_fiducial.rs`) hands to OpenCV: DICT_6X6_250 id 23, 7 cm at 0.6 m,
//! tilted, defocus 0.5 px, read noise; or the same view with no marker (the flat sky).

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use std::sync::Arc;
use visnav_detect::fiducial::Dictionary;
use visnav_geom::{CameraModel, Distortion, Intrinsics};
use visnav_image::Image;
use visnav_sim::patterns;
use visnav_sim::render::{RenderConfig, Renderer, Scene, TexturedQuad};
use visnav_sim::rng::SimRng;
use visnav_sim::sensor::SensorConfig;

/// The frame, with or without the marker.
#[allow(clippy::unwrap_used, reason = "fixed, valid inputs")]
pub fn sim_frame(with_marker: bool) -> Image<u8> {
    let dict = Dictionary::predefined("DICT_6X6_250").unwrap();
    let (texture, cells) = patterns::marker_texture(&dict.bits(23).unwrap(), 6, 1, 1).unwrap();
    let side = 0.07 * texture.width() as f64 / cells as f64;
    let facing = UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI);
    let quads = if with_marker {
        vec![TexturedQuad {
            name: "m".into(),
            world_from_quad: Isometry3::from_parts(
                Translation3::new(0.05, 0.02, 0.6),
                UnitQuaternion::from_euler_angles(0.2, 0.5, 0.3) * facing,
            ),
            size_m: [side, side],
            texture: Arc::new(texture),
            keypoints_m: vec![],
            marker_id: Some(23),
        }]
    } else {
        vec![]
    };
    let scene = Scene {
        sky: 0.45,
        illumination: 1.0,
        ir_leak: 1.0,
        quads,
        ..Scene::default()
    };
    let k = Intrinsics {
        fx: 612.0,
        fy: 612.0,
        cx: 319.5,
        cy: 239.5,
        skew: 0.0,
    };
    let cam = CameraModel::new(640, 480, k, Distortion::default()).unwrap();
    let sensor = SensorConfig {
        read_noise_e: 200.0,
        defocus_sigma_px: 0.5,
        ..SensorConfig::default()
    };
    let mut r = Renderer::new(
        cam,
        RenderConfig {
            sensor,
            ..RenderConfig::default()
        },
    )
    .unwrap();
    let mut img = Image::new(640, 480, 1).unwrap();
    r.render_u8(
        &scene,
        &Isometry3::identity(),
        &mut SimRng::new(5),
        &mut img,
    )
    .unwrap();
    img
}
