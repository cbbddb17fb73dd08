//! The AUDASS paper's closed-form planar solution.
//!
//! # Model and sign conventions
//! The target frame carries the LEDs `L1 = (0, -a, 0)`, `L2 = (0, 0, -b)`, `L3 = (0, a, 0)`
//! (metres); its y axis is parallel to the camera's (both point down, OpenCV's camera frame:
//! x right, y down, z forward) because chaser and target float on the same table. So
//! `camera_from_target = (R_y(beta), t)` with
//!
//! ```text
//!            [ cos b  0  sin b ]
//! R_y(b) =   [   0    1    0   ]      point_in_camera = R_y(beta) point_in_target + t
//!            [-sin b  0  cos b ]
//! ```
//!
//! `beta` is the yaw: the rotation about the camera's y axis that takes target axes to camera
//! axes (positive turns target +z toward camera +x). `t` is the target origin in the camera
//! frame. `p_i = (x_i, y_i)` are the undistorted normalised image coordinates of `L_i`
//! (`X/Z`, `Y/Z`).
//!
//! # Derivation
//! `R_y` leaves the y axis alone, so `L1` and `L3` land at `(t_x, t_y -+ a, t_z)`:
//! `p1 = (t_x, t_y - a) / t_z` and `p3 = (t_x, t_y + a) / t_z`. Hence
//!
//! ```text
//! t_z = 2a / (p3y - p1y),   t_x = t_z p1x,   t_y = t_z (p1y + p3y) / 2.
//! ```
//!
//! `L2` lands at `(t_x - b sin beta, t_y, t_z - b cos beta)`. With `alpha = atan(p2x)` its
//! bearing in the camera's x-z plane, `tan alpha = (t_x - b sin beta) / (t_z - b cos beta)`,
//! i.e. `(t_x - b sin beta) cos alpha = (t_z - b cos beta) sin alpha`, which rearranges to
//! `t_x cos alpha - t_z sin alpha = b sin(beta - alpha)`:
//!
//! ```text
//! beta = alpha + asin((t_x cos alpha - t_z sin alpha) / b).
//! ```
//!
//! (The paper prints this garbled.) The `asin` branch is the one with `|beta - alpha| < 90
//! deg`: `L2` then lies on the camera's side of the `L1`-`L3` line, as on a target that faces
//! the chaser. `p1x`, `p3x` and `p2y` are not used; on an exact image `p3x = p1x` and
//! `p2y = t_y / (t_z - b cos beta)`, and the least-squares refinement
//! ([`super::refine`]) uses all six coordinates.

use super::{ThreeLedError, ThreeLedTarget};
use nalgebra::{Point2, Vector3};

/// The closed-form planar pose.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlanarPose {
    /// Yaw `beta` of `camera_from_target = R_y(beta)`, radians.
    pub yaw: f64,
    /// The target origin in the camera frame, metres.
    pub t: Vector3<f64>,
}

/// The closed form of the module docs from the undistorted normalised points of `L1`, `L2`,
/// `L3` (in that order).
///
/// # Errors
/// [`ThreeLedError::NonFinite`]; [`ThreeLedError::NoSolution`] when `L3` is not below `L1`
/// in the image or the `asin` argument leaves `[-1, 1]` (by more than rounding).
pub fn planar_closed_form(
    target: &ThreeLedTarget,
    normalised: &[Point2<f64>; 3],
) -> Result<PlanarPose, ThreeLedError> {
    if normalised
        .iter()
        .any(|p| !(p.x.is_finite() && p.y.is_finite()))
    {
        return Err(ThreeLedError::NonFinite {
            what: "normalised point",
        });
    }
    let [p1, p2, p3] = normalised;
    let dy = p3.y - p1.y;
    if dy <= 1e-12 {
        return Err(ThreeLedError::NoSolution {
            why: "L3 is not below L1 in the image",
        });
    }
    let tz = 2.0 * target.a_m() / dy;
    let tx = tz * p1.x;
    let ty = tz * 0.5 * (p1.y + p3.y);
    let alpha = p2.x.atan();
    let s = (tx * alpha.cos() - tz * alpha.sin()) / target.b_m();
    if s.abs() > 1.0 + 1e-9 {
        return Err(ThreeLedError::NoSolution {
            why: "the middle LED is further off than any yaw can put it",
        });
    }
    Ok(PlanarPose {
        yaw: alpha + s.clamp(-1.0, 1.0).asin(),
        t: Vector3::new(tx, ty, tz),
    })
}
