//! A MAVLink client for a ground rover, as ArduPilot Rover or PX4 takes it (feature `mavlink`).
//!
//! [`MavlinkRover::connect`] opens a UDP or TCP link (`udpin:`, `udpout:`, `tcpin:`,
//! `tcpout:HOST:PORT`) and starts one link thread, so the caller's control loop never waits on
//! the network:
//!
//! - **Heartbeats both ways.** Ours every `heartbeat_period` (1 Hz) as a GCS (system 255,
//!   component 190 by default: ArduPilot's `SYSID_MYGCS`, whose heartbeat feeds its GCS failsafe
//!   and the only sender it takes MANUAL_CONTROL from) or as an onboard computer. The vehicle's
//!   ids come from its first autopilot heartbeat (or [`MavlinkConfig::vehicle_system_id`]);
//!   [`MavlinkRover::heartbeat_lost`] turns true after `heartbeat_timeout` (3 s) of silence, and
//!   the caller stops.
//! - **Mode and arming** by COMMAND_LONG (MAV_CMD_DO_SET_MODE with a custom mode, e.g.
//!   [`ArduRoverMode::Guided`] = 15; MAV_CMD_COMPONENT_ARM_DISARM), each COMMAND_ACK checked
//!   with a timeout and retries; a refusal is [`MavlinkError::CommandRefused`] naming the command
//!   and the MAV_RESULT.
//! - **Driving** ([`MavlinkRover::drive`], [`MavlinkRover::stop`]): a [`DriveCommand`] (forward
//!   m/s, counter-clockwise rad/s) as SET_POSITION_TARGET_LOCAL_NED in MAV_FRAME_BODY_NED (type
//!   mask 1511, ArduPilot Rover's "Vel+Yaw Rate" in GUIDED) or as MANUAL_CONTROL scaled by the
//!   configured maxima ([`DriveInterface`]).
//! - **Telemetry** ([`MavlinkRover::telemetry`]): yaw rate from ATTITUDE.yawspeed and from
//!   SCALED_IMU.zgyro, the range from DISTANCE_SENSOR (one orientation; nothing seen is `None`),
//!   and the pose from LOCAL_POSITION_NED with ATTITUDE's yaw, all in VisNav's frame ([`frames`])
//!   and each [`Stamped`] with its local receive time (`std::time::Instant`).
//! - **Robust reading.** Bytes that do not frame (garbage, corrupted or unknown messages) are
//!   skipped and counted ([`LinkStats::discarded_bytes`]), messages from other systems or of
//!   other types counted and ignored; nothing on the link can panic the client.
//!
//! The `mavlink` crate (0.21, common dialect) does the framing, CRC and message types; the
//! sockets are ours, because the crate's connections drop unframed bytes without counting them
//! and block in `recv` without a timeout, while the link thread must count what it drops and
//! wake every 20 ms to send its heartbeat and to stop.
//!
//! ```no_run
//! use visnav_io::mavlink::{ArduRoverMode, DriveCommand, MavlinkConfig, MavlinkRover};
//! use std::time::Duration;
//!
//! let rover = MavlinkRover::connect("udpout:127.0.0.1:14550", MavlinkConfig::default())?;
//! rover.wait_for_vehicle(Duration::from_secs(5))?;
//! rover.set_mode(ArduRoverMode::Guided)?;
//! rover.arm()?;
//! while !rover.heartbeat_lost() {
//!     let gyro = rover.telemetry().imu_yaw_rate; // rad/s CCW, with its receive time
//!     # let _ = gyro;
//!     rover.drive(DriveCommand { forward_m_s: 0.2, yaw_rate_rad_s: 0.0 })?;
//!     std::thread::sleep(Duration::from_millis(50));
//!     # break;
//! }
//! rover.stop()?;
//! # Ok::<(), visnav_io::mavlink::MavlinkError>(())
//! ```

mod client;
mod config;
mod error;
pub mod frames;
mod link;
mod state;

pub use client::{
    ArduRoverMode, DriveCommand, ManualAxesValues, MavlinkRover, manual_axes_from_command,
};
pub use config::{DriveInterface, ManualAxes, ManualControlConfig, MavlinkConfig, OwnRole};
pub use error::{AddressProblem, MavlinkError};
pub use frames::{NedPose, VehiclePose};
/// The dialect's types in this API (MAV_CMD, MAV_RESULT, MAV_TYPE...).
pub use mavlink::dialects::common::{
    MavAutopilot, MavCmd, MavResult, MavSensorOrientation, MavState, MavType,
};
pub use state::{LinkStats, RangeReading, Stamped, Telemetry, TelemetryDecoder, VehicleStatus};
