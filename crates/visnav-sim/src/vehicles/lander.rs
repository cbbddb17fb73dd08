//! The Micro-RoSA-2 lander stereo head and the rover's LED marker plate.
//!
//! Two 480 x 640 portrait cameras (50 deg vertical field of view), 0.40 m apart, 1.20 m above
//! the ground and tilted 32 deg down, looking along the lander's x axis. The rover carries three
//! LEDs in an asymmetric line along its heading: back to middle 0.10 m, middle to front 0.30 m.

use super::{body_from_camera, centred_camera};
use nalgebra::{Isometry3, Point3, Vector3};
use serde::{Deserialize, Serialize};
use visnav_geom::{CameraModel, Distortion, GeomError, StereoRig};

/// The stereo head's geometry.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct StereoHeadParams {
    /// Image width, pixels (portrait: narrower than tall).
    pub width_px: u32,
    /// Image height, pixels.
    pub height_px: u32,
    /// Vertical field of view, radians.
    pub vertical_fov: f64,
    /// Distance between the optical centres, metres.
    pub baseline_m: f64,
    /// Height of the optical centres above the ground, metres.
    pub height_m: f64,
    /// Downward tilt, radians.
    pub tilt_down: f64,
    /// Lens distortion of both cameras.
    pub distortion: Distortion,
}

impl Default for StereoHeadParams {
    fn default() -> Self {
        Self {
            width_px: 480,
            height_px: 640,
            vertical_fov: 50f64.to_radians(),
            baseline_m: 0.40,
            height_m: 1.20,
            tilt_down: 32f64.to_radians(),
            distortion: Distortion {
                k1: -0.05,
                k2: 0.01,
                ..Default::default()
            },
        }
    }
}

/// The head: both cameras and their poses in the lander (world) frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StereoHead {
    /// Left camera.
    pub left: CameraModel,
    /// Right camera.
    pub right: CameraModel,
    /// Left camera pose in the world.
    pub world_from_left: Isometry3<f64>,
    /// Right camera pose in the world.
    pub world_from_right: Isometry3<f64>,
}

impl StereoHead {
    /// The head as a stereo rig (its true calibration).
    pub fn rig(&self) -> StereoRig {
        StereoRig {
            left: self.left,
            right: self.right,
            right_from_left: self.world_from_right.inverse() * self.world_from_left,
        }
    }
}

impl StereoHeadParams {
    /// Builds the head with the lander at the world origin looking along +x.
    pub fn build(&self) -> Result<StereoHead, GeomError> {
        let f = 0.5 * f64::from(self.height_px) / (0.5 * self.vertical_fov).tan();
        let cam = centred_camera(self.width_px, self.height_px, f, self.distortion)?;
        let half = 0.5 * self.baseline_m;
        // Left camera on the lander's +y side (left when looking along +x).
        let world_from_left =
            body_from_camera(Vector3::new(0.0, half, self.height_m), 0.0, self.tilt_down);
        let world_from_right =
            body_from_camera(Vector3::new(0.0, -half, self.height_m), 0.0, self.tilt_down);
        Ok(StereoHead {
            left: cam,
            right: cam,
            world_from_left,
            world_from_right,
        })
    }
}

/// The rover's LED line in the rover body frame.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct LedPlate {
    /// Back to middle LED, metres.
    pub back_to_middle_m: f64,
    /// Middle to front LED, metres.
    pub middle_to_front_m: f64,
    /// Height of the LEDs above the ground, metres.
    pub height_m: f64,
    /// LED disc radius, metres.
    pub radius_m: f64,
    /// Flux at 1 m at full brightness (see [`crate::render::Led`]).
    pub flux_at_1m: f64,
}

impl Default for LedPlate {
    fn default() -> Self {
        Self {
            back_to_middle_m: 0.10,
            middle_to_front_m: 0.30,
            height_m: 0.12,
            radius_m: 0.0025,
            flux_at_1m: 60.0,
        }
    }
}

impl LedPlate {
    /// Back, middle and front LED positions in the rover body frame (middle at x = 0).
    pub fn leds_in_body(&self) -> [Point3<f64>; 3] {
        [
            Point3::new(-self.back_to_middle_m, 0.0, self.height_m),
            Point3::new(0.0, 0.0, self.height_m),
            Point3::new(self.middle_to_front_m, 0.0, self.height_m),
        ]
    }
}
