//! Calibration sessions: a board waved in front of a camera, rendered with exact truth, to
//! test calibration against known intrinsics.

use crate::SimError;
use crate::render::{RenderConfig, Renderer, Scene, TexturedQuad};
use crate::rng::SimRng;
use crate::sensor::SensorConfig;
use crate::texture::AreaTexture;
use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use std::sync::Arc;
use visnav_geom::CameraModel;
use visnav_image::Image;

/// `n` board poses `camera_from_board` (the board frame at the board's centre, as
/// [`TexturedQuad`]'s): the centre moved over a 3 x 3 grid of image positions, 0.35-0.6 m
/// away, tilted by up to 40 degrees about both axes and turned about its normal, as a person
/// calibrating a camera of about 60 degrees field of view would hold it. Deterministic in
/// `seed`.
pub fn board_poses(n: usize, seed: u64) -> Vec<Isometry3<f64>> {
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

/// A rendered view of a board and the truth of its keypoints.
#[derive(Debug, Clone)]
pub struct BoardFrame {
    /// The grey image (the sensor's noise included).
    pub image: Image<u8>,
    /// Each keypoint's exact pixel, `None` where it is not visible.
    pub keypoints_px: Vec<Option<[f64; 2]>>,
}

/// Renders a board of `size_m` whose texture's top-left corner is the origin of OpenCV's board
/// frame (x right, y down), at `camera_from_board`, with a noisy sensor; `keypoints` are
/// board-frame points (metres, that origin) whose pixels come back as truth.
pub fn render_board(
    camera: &CameraModel,
    texture: &Arc<AreaTexture>,
    size_m: [f64; 2],
    keypoints: &[[f64; 2]],
    camera_from_board: &Isometry3<f64>,
    seed: u64,
) -> Result<BoardFrame, SimError> {
    let (w, h) = (size_m[0], size_m[1]);
    let scene = Scene {
        sky: 0.3,
        illumination: 1.0,
        ir_leak: 1.0,
        quads: vec![TexturedQuad {
            name: "board".into(),
            world_from_quad: *camera_from_board,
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
    )?;
    let mut image = Image::default();
    let truth = renderer.render_u8(
        &scene,
        &Isometry3::identity(),
        &mut SimRng::new(seed),
        &mut image,
    )?;
    let keypoints_px = truth
        .quads
        .first()
        .map(|q| q.keypoints_px.clone())
        .unwrap_or_default();
    Ok(BoardFrame {
        image,
        keypoints_px,
    })
}

/// A 640x480 webcam-like camera of about 55 degrees horizontal field of view with a real
/// lens's barrel distortion, tangential terms and a principal point off the centre: the
/// camera the calibration tests recover.
pub fn webcam() -> CameraModel {
    CameraModel {
        width: 640,
        height: 480,
        intrinsics: visnav_geom::Intrinsics {
            fx: 612.0,
            fy: 608.5,
            cx: 324.3,
            cy: 236.8,
            skew: 0.0,
        },
        distortion: visnav_geom::Distortion {
            k1: -0.23,
            k2: 0.11,
            p1: 0.0012,
            p2: -0.0007,
            k3: -0.02,
            ..Default::default()
        },
    }
}
