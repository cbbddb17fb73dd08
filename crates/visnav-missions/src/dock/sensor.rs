//! The vision navigation sensor: IR blobs, the three-LED fix, and its message.
//!
//! The camera sits behind an IR-pass filter, so the target's three IR LEDs are the bright
//! spots of the image: the lander's blob detector (`visnav_detect::led`, `detect_ir`) finds
//! their intensity centroids, [`visnav_pose::three_led::order_leds`] names them by image row,
//! and [`visnav_pose::three_led::solve`] undistorts them, starts from the paper's closed form
//! and refines the pose on the pixel error through the distorted camera.
//!
//! Near LEDs image as wide spots (a 3 mm LED at 0.5 m through a 1500 px lens: sigma 4.5 px),
//! so the detector takes its centroid over a 10 px margin around about 60 pixels above the
//! threshold ([`dock_detector_config`]); the lander's defaults (2 px around 12) cut a wide
//! spot's tails unevenly and bias its centroid by up to 0.2 px.

use anyhow::{Context, Result, anyhow};
use nalgebra::{Isometry3, Matrix4};
use visnav_bus::{FixSource, Frame, Orientation, PoseFix};
use visnav_detect::led::{Config as DetectorConfig, LedDetector};
use visnav_geom::CameraModel;
use visnav_image::ImageView;
use visnav_pose::three_led::{ThreeLedConfig, ThreeLedFix, ThreeLedTarget, order_leds, solve};

/// The IR detector's settings for the dock (module docs).
pub fn dock_detector_config() -> DetectorConfig {
    DetectorConfig {
        centroid_margin_px: 10,
        expected_pixels_per_led: 60,
        max_box_side_px: 64,
        ..DetectorConfig::default()
    }
}

/// A fix with the pixels it came from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DockFix {
    /// The pose and its covariance.
    pub fix: ThreeLedFix,
    /// `L1, L2, L3`'s centroids, pixels.
    pub leds_px: [[f64; 2]; 3],
}

/// The chaser's pose on the table in the target frame: what the controller regulates.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct ChaserPose {
    /// Lateral position, metres.
    pub x_m: f64,
    /// Position along the approach axis, metres (negative: in front of the target).
    pub z_m: f64,
    /// Yaw about the vertical (y, down), radians.
    pub yaw: f64,
}

impl ChaserPose {
    /// The chaser's pose from `camera_from_target` (the camera at the chaser's centre, its
    /// axes the chaser's): `target_from_camera = camera_from_target^-1`.
    pub fn from_camera_from_target(camera_from_target: &Isometry3<f64>) -> Self {
        let target_from_camera = camera_from_target.inverse();
        let p = target_from_camera.translation.vector;
        let r = target_from_camera.rotation.to_rotation_matrix();
        Self {
            x_m: p.x,
            z_m: p.z,
            yaw: r[(0, 2)].atan2(r[(2, 2)]),
        }
    }

    /// Variances of `(x, z, yaw)` from a fix's covariance of `(t_x, t_y, t_z, yaw)`.
    pub fn variances(fix: &ThreeLedFix) -> [f64; 3] {
        Self::variances_of(&fix.t_m, fix.yaw_rad, &fix.covariance)
    }

    /// Variances of `(x, z, yaw)` for the target at `t` with yaw `beta` in the camera frame
    /// and the covariance of `(t_x, t_y, t_z, beta)` (first order: `p = -R_y(-beta) t`,
    /// `yaw = -beta`).
    pub fn variances_of(
        t: &nalgebra::Vector3<f64>,
        beta: f64,
        covariance: &Matrix4<f64>,
    ) -> [f64; 3] {
        let (s, c) = beta.sin_cos();
        // x = -(c tx - s tz), z = -(s tx + c tz) with R_y(-beta) = [[c, 0, -s], [0, 1, 0], [s, 0, c]].
        let jx = [-c, 0.0, s, s * t.x + c * t.z];
        let jz = [-s, 0.0, -c, -c * t.x + s * t.z];
        let quad = |j: &[f64; 4], m: &Matrix4<f64>| {
            let mut v = 0.0;
            for a in 0..4 {
                for b in 0..4 {
                    v += j[a] * m[(a, b)] * j[b];
                }
            }
            v
        };
        [
            quad(&jx, covariance),
            quad(&jz, covariance),
            covariance[(3, 3)],
        ]
    }
}

/// The sensor: detector, camera, target and solver settings.
#[derive(Debug)]
pub struct DockSensor {
    camera: CameraModel,
    target: ThreeLedTarget,
    detector: LedDetector,
    solver: ThreeLedConfig,
}

impl DockSensor {
    /// A sensor for `camera` looking at `target`.
    pub fn new(
        camera: CameraModel,
        target: ThreeLedTarget,
        detector: DetectorConfig,
        solver: ThreeLedConfig,
    ) -> Result<Self> {
        Ok(Self {
            camera,
            target,
            detector: LedDetector::new(detector).context("dock IR detector settings")?,
            solver,
        })
    }

    /// The camera.
    pub fn camera(&self) -> &CameraModel {
        &self.camera
    }

    /// The fix from one IR image.
    pub fn fix(&mut self, image: &ImageView<'_, u8>) -> Result<DockFix> {
        let found = self
            .detector
            .detect_ir(image)
            .context("detecting the IR LEDs")?;
        let [a, b, c] = found.blobs.as_slice() else {
            let n = found.blobs.len();
            return Err(anyhow!("expected the target's 3 IR LEDs, found {n} blobs"));
        };
        let leds_px = order_leds(&[a.centroid_px, b.centroid_px, c.centroid_px])?;
        let fix = solve(&self.camera, &self.target, &leds_px, &self.solver)
            .context("solving the three-LED pose")?;
        Ok(DockFix { fix, leds_px })
    }
}

/// The bus message of a fix valid at `time_of_validity_ns`: the target's pose in the camera
/// frame with the covariance of `(position, rotation vector)`; the planar fix knows only the
/// yaw (rotation about y), so the roll and pitch rows are zero.
pub fn pose_fix_message(time_of_validity_ns: u64, fix: &DockFix) -> PoseFix {
    let f = &fix.fix;
    let q = f.camera_from_target.rotation.into_inner();
    let mut covariance = [[0.0; 6]; 6];
    // (t_x, t_y, t_z, yaw) -> (p_x, p_y, p_z, r_x, r_y, r_z): yaw is r_y.
    let map = [0usize, 1, 2, 4];
    for (a, &i) in map.iter().enumerate() {
        for (b, &j) in map.iter().enumerate() {
            covariance[i][j] = f.covariance[(a, b)];
        }
    }
    PoseFix {
        source: FixSource::DockLeds,
        time_of_validity_ns,
        reference: Frame::Camera,
        body: Frame::Target,
        position_in_reference_m: [f.t_m.x, f.t_m.y, f.t_m.z],
        orientation: Orientation::Rotation {
            reference_from_body: [q.w, q.i, q.j, q.k],
        },
        covariance,
        residual_m: 0.0,
    }
}

/// The fix's `camera_from_target` and the variances of the chaser's `(x, z, yaw)`, back from
/// a message (the controller's side).
pub fn chaser_pose_from_message(fix: &PoseFix) -> Result<(ChaserPose, [f64; 3])> {
    if fix.source != FixSource::DockLeds || fix.reference != Frame::Camera {
        return Err(anyhow!(
            "not a dock fix: source {:?}, reference {:?}",
            fix.source,
            fix.reference
        ));
    }
    let Orientation::Rotation {
        reference_from_body: [w, x, y, z],
    } = fix.orientation
    else {
        return Err(anyhow!("a dock fix carries a rotation, not a heading"));
    };
    let rotation = nalgebra::UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(w, x, y, z));
    let [tx, ty, tz] = fix.position_in_reference_m;
    let camera_from_target =
        Isometry3::from_parts(nalgebra::Translation3::new(tx, ty, tz), rotation);
    let pose = ChaserPose::from_camera_from_target(&camera_from_target);
    let c = &fix.covariance;
    let mut m = Matrix4::zeros();
    let map = [0usize, 1, 2, 4];
    for (a, &i) in map.iter().enumerate() {
        for (b, &j) in map.iter().enumerate() {
            m[(a, b)] = c[i][j];
        }
    }
    let variances = ChaserPose::variances_of(&camera_from_target.translation.vector, -pose.yaw, &m);
    Ok((pose, variances))
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Translation3, UnitQuaternion, Vector3};
    use visnav_pose::three_led::{Model, Start};

    #[test]
    fn the_fix_message_round_trips_to_the_chasers_pose_and_variances() {
        let camera_from_target = Isometry3::from_parts(
            Translation3::new(-0.1, 0.0, 0.9),
            UnitQuaternion::from_axis_angle(&Vector3::y_axis(), -0.05),
        );
        let mut covariance =
            Matrix4::from_diagonal(&nalgebra::Vector4::new(1e-8, 1e-8, 4e-8, 1e-8));
        covariance[(0, 3)] = 5e-9;
        covariance[(3, 0)] = 5e-9;
        let fix = DockFix {
            fix: ThreeLedFix {
                camera_from_target,
                t_m: camera_from_target.translation.vector,
                yaw_rad: -0.05,
                rms_px: 0.01,
                covariance,
                model: Model::Planar,
                start: Start::ClosedForm,
                iterations: 3,
            },
            leds_px: [[0.0; 2]; 3],
        };
        let msg = pose_fix_message(42, &fix);
        assert!(msg.validate().is_ok());
        let (pose, var) = chaser_pose_from_message(&msg).unwrap();
        let direct = ChaserPose::from_camera_from_target(&camera_from_target);
        assert!((pose.x_m - direct.x_m).abs() < 1e-12 && (pose.z_m - direct.z_m).abs() < 1e-12);
        assert!((pose.yaw - 0.05).abs() < 1e-12);
        let want = ChaserPose::variances(&fix.fix);
        for (a, b) in var.iter().zip(want) {
            assert!((a - b).abs() < 1e-20 && *a > 0.0);
        }
        // The chaser at (x, z): the target origin is in front of the camera.
        assert!(direct.z_m < -0.8);
    }
}
