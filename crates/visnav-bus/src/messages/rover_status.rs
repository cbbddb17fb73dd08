//! The rover controller's status: its estimate, what it is doing, how the path goes.

use super::range::{read_optional_f64, write_optional_f64};
use crate::check;
use crate::codec::{DecodeError, InvalidValue, Reader, Wire, Writer};

/// What the rover's controller reports each cycle (to ground control and monitors).
///
/// Wire layout: `time_ns u64, estimate_in_world 3 x f64 (x m, y m, heading rad), safe_mode u8,
/// path present u8 + path_id u32, cross_track_m optional f64, remaining_m optional f64,
/// command_forward_m_per_s f64, command_yaw_rate_rad_per_s f64, hazard_range_m optional f64,
/// fixes_used u64, fixes_refused u64`; an optional f64 is a presence byte and the value (0 when
/// absent).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RoverStatus {
    /// When, ns.
    pub time_ns: u64,
    /// The rover's estimated ground pose in the world frame: x and y in metres, heading in
    /// radians (counter-clockwise from the world's x axis).
    pub estimate_in_world: [f64; 3],
    /// The supervisor holds the rover stopped (stale fixes, off the path, an obstacle).
    pub safe_mode: bool,
    /// The path it follows (ground control's number), or `None` while it has none.
    pub path_id: Option<u32>,
    /// Distance of the estimate from the path, metres (signed, left positive), with a path.
    pub cross_track_m: Option<f64>,
    /// Path length left to the goal, metres, with a path.
    pub remaining_m: Option<f64>,
    /// The drive command it sent: forward speed, m/s.
    pub command_forward_m_per_s: f64,
    /// The drive command it sent: yaw rate, rad/s.
    pub command_yaw_rate_rad_per_s: f64,
    /// The last hazard-sensor range it acted on, metres, or `None` (no reading, or nothing in
    /// reach).
    pub hazard_range_m: Option<f64>,
    /// Lander fixes it fused.
    pub fixes_used: u64,
    /// Lander fixes it refused (outside the gate, invalid).
    pub fixes_refused: u64,
}

impl RoverStatus {
    /// Checks every field.
    pub fn validate(&self) -> Result<(), InvalidValue> {
        check::all_finite("estimate_in_world", &self.estimate_in_world)?;
        if let Some(x) = self.cross_track_m {
            check::finite("cross_track_m", x)?;
        }
        if let Some(x) = self.remaining_m {
            check::non_negative("remaining_m", x)?;
        }
        check::finite("command_forward_m_per_s", self.command_forward_m_per_s)?;
        check::finite(
            "command_yaw_rate_rad_per_s",
            self.command_yaw_rate_rad_per_s,
        )?;
        if let Some(x) = self.hazard_range_m {
            check::non_negative("hazard_range_m", x)?;
        }
        Ok(())
    }
}

impl Wire for RoverStatus {
    fn write(&self, w: &mut Writer<'_>) {
        w.u64(self.time_ns);
        w.f64s(&self.estimate_in_world);
        w.flag(self.safe_mode);
        w.flag(self.path_id.is_some());
        w.u32(self.path_id.unwrap_or(0));
        write_optional_f64(w, self.cross_track_m);
        write_optional_f64(w, self.remaining_m);
        w.f64(self.command_forward_m_per_s);
        w.f64(self.command_yaw_rate_rad_per_s);
        write_optional_f64(w, self.hazard_range_m);
        w.u64(self.fixes_used);
        w.u64(self.fixes_refused);
    }

    fn read(r: &mut Reader<'_>) -> Result<Self, DecodeError> {
        let time_ns = r.u64()?;
        let estimate_in_world = r.f64s()?;
        let safe_mode = r.flag("safe_mode")?;
        let has_path = r.flag("path_id")?;
        let path_id = r.u32()?;
        if !has_path && path_id != 0 {
            return Err(DecodeError::InvalidValue { field: "path_id" });
        }
        Ok(RoverStatus {
            time_ns,
            estimate_in_world,
            safe_mode,
            path_id: has_path.then_some(path_id),
            cross_track_m: read_optional_f64(r, "cross_track_m")?,
            remaining_m: read_optional_f64(r, "remaining_m")?,
            command_forward_m_per_s: r.f64()?,
            command_yaw_rate_rad_per_s: r.f64()?,
            hazard_range_m: read_optional_f64(r, "hazard_range_m")?,
            fixes_used: r.u64()?,
            fixes_refused: r.u64()?,
        })
    }
}
