//! [`MavlinkRover`]: the connection, its link thread, commands with acknowledgement, driving.

use super::MavlinkError;
use super::config::{DriveInterface, ManualAxes, ManualControlConfig, MavlinkConfig};
use super::frames::ned_yaw_rate_from_visnav;
use super::link::{self, ByteCounter, LinkAddress, Receiver, Sender};
use super::state::{LinkState, LinkStats, Stamped, Telemetry, VehicleStatus};
use mavlink::dialects::common::{
    COMMAND_LONG_DATA, HEARTBEAT_DATA, MANUAL_CONTROL_DATA, MavAutopilot, MavCmd, MavFrame,
    MavMessage, MavModeFlag, MavResult, MavState, PositionTargetTypemask,
    SET_POSITION_TARGET_LOCAL_NED_DATA,
};
use mavlink::error::MessageReadError;
use mavlink::{MAVLinkMessageRaw, MavHeader, MavlinkReader, MavlinkVersion, Message};
use std::net::SocketAddr;
use std::sync::atomic::{AtomicBool, AtomicU8, Ordering};
use std::sync::{Arc, Condvar, Mutex, MutexGuard, PoisonError};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

/// The longest the link thread blocks in a read before it checks its heartbeat timer and
/// whether to stop.
const POLL: Duration = Duration::from_millis(20);

/// ArduPilot Rover's flight modes (`custom_mode` in HEARTBEAT and MAV_CMD_DO_SET_MODE).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ArduRoverMode {
    /// Throttle and steering straight from the pilot (or MANUAL_CONTROL).
    Manual,
    /// Rate-controlled pilot input.
    Acro,
    /// Speed and turn-rate controlled pilot input.
    Steering,
    /// Stop and hold.
    Hold,
    /// Hold position (boats).
    Loiter,
    /// Follow another vehicle.
    Follow,
    /// Simple mode.
    Simple,
    /// Mission.
    Auto,
    /// Return to launch.
    Rtl,
    /// Return along the path driven.
    SmartRtl,
    /// Commands from a GCS or companion computer (velocity, position, heading targets).
    Guided,
}

impl ArduRoverMode {
    /// Its number (`Rover/mode.h`).
    pub fn custom_mode(self) -> u32 {
        match self {
            Self::Manual => 0,
            Self::Acro => 1,
            Self::Steering => 3,
            Self::Hold => 4,
            Self::Loiter => 5,
            Self::Follow => 6,
            Self::Simple => 7,
            Self::Auto => 10,
            Self::Rtl => 11,
            Self::SmartRtl => 12,
            Self::Guided => 15,
        }
    }
}

/// A body-frame drive command in VisNav's convention.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct DriveCommand {
    /// Forward speed, m/s (negative backwards).
    pub forward_m_s: f64,
    /// Yaw rate, rad/s, counter-clockwise seen from above (VisNav's heading direction).
    pub yaw_rate_rad_s: f64,
}

/// MANUAL_CONTROL's four axes, +-1000 full scale.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct ManualAxesValues {
    /// Pitch / forward axis.
    pub x: i16,
    /// Roll / lateral axis.
    pub y: i16,
    /// Thrust axis.
    pub z: i16,
    /// Yaw axis.
    pub r: i16,
}

fn full_scale(fraction: f64) -> i16 {
    (fraction.clamp(-1.0, 1.0) * 1000.0).round() as i16
}

/// The MANUAL_CONTROL axes for a drive command: throttle is the fraction of the full-scale
/// speed, steering the fraction of the full-scale yaw rate with positive to the right
/// (clockwise, NED), both clamped to +-1000.
pub fn manual_axes_from_command(
    command: DriveCommand,
    manual: &ManualControlConfig,
) -> ManualAxesValues {
    let throttle = full_scale(command.forward_m_s / manual.max_speed_m_s);
    let steering =
        full_scale(ned_yaw_rate_from_visnav(command.yaw_rate_rad_s) / manual.max_yaw_rate_rad_s);
    match manual.axes {
        ManualAxes::ArduRover => ManualAxesValues {
            y: steering,
            z: throttle,
            ..ManualAxesValues::default()
        },
        ManualAxes::ThrottleXSteeringR => ManualAxesValues {
            x: throttle,
            r: steering,
            ..ManualAxesValues::default()
        },
    }
}

/// What the caller's thread and the link thread share.
#[derive(Debug)]
struct Shared {
    state: Mutex<LinkState>,
    ack_arrived: Condvar,
    stop: AtomicBool,
    sequence: AtomicU8,
    sender: Sender,
    counter: Arc<ByteCounter>,
    config: MavlinkConfig,
    connected_at: Instant,
}

impl Shared {
    fn lock(&self) -> MutexGuard<'_, LinkState> {
        self.state.lock().unwrap_or_else(PoisonError::into_inner)
    }

    fn header(&self) -> MavHeader {
        MavHeader {
            system_id: u32::from(self.config.system_id),
            component_id: self.config.component_id,
            sequence: self.sequence.fetch_add(1, Ordering::Relaxed),
        }
    }

    /// Serialises and sends one MAVLink 2 frame.
    fn send(&self, message: &MavMessage) -> Result<(), MavlinkError> {
        let mut frame = Vec::with_capacity(mavlink::consts::MAX_FRAME_SIZE);
        let sent =
            mavlink::write_versioned_msg(&mut frame, MavlinkVersion::V2, self.header(), message)
                .map_err(|e| match e {
                    mavlink::error::MessageWriteError::Io(e) => e,
                    other => std::io::Error::other(other),
                })
                .and_then(|_| self.sender.send(&frame));
        match sent {
            Ok(_) => Ok(()),
            Err(source) => {
                self.lock().stats.send_errors += 1;
                Err(MavlinkError::Send {
                    message: message.message_name(),
                    source,
                })
            }
        }
    }

    fn heartbeat(&self) -> MavMessage {
        MavMessage::HEARTBEAT(HEARTBEAT_DATA {
            custom_mode: 0,
            mavtype: self.config.role.mav_type(),
            autopilot: MavAutopilot::MAV_AUTOPILOT_INVALID,
            base_mode: MavModeFlag::empty(),
            system_status: MavState::MAV_STATE_ACTIVE,
            mavlink_version: 3,
        })
    }

    /// Decodes one raw frame and applies it.
    fn on_frame(&self, raw: &MAVLinkMessageRaw) {
        let is_ack = self.lock().apply_frame(raw, Instant::now(), &self.config);
        if is_ack {
            self.ack_arrived.notify_all();
        }
    }
}

/// The link thread: reads frames, sends our heartbeat on time, stops when asked.
fn run_link(shared: &Shared, receiver: Receiver) {
    let mut reader = MavlinkReader::new(receiver);
    let period = shared.config.heartbeat_period;
    let mut next_heartbeat = Instant::now();
    while !shared.stop.load(Ordering::Relaxed) {
        let now = Instant::now();
        if now >= next_heartbeat {
            // A failed send is counted in the stats; the next period tries again.
            let _ = shared.send(&shared.heartbeat());
            next_heartbeat += period;
            if next_heartbeat <= now {
                next_heartbeat = now + period;
            }
        }
        match reader.read_any_raw_message::<MavMessage>() {
            Ok(raw) => shared.on_frame(&raw),
            Err(MessageReadError::Io(e))
                if matches!(
                    e.kind(),
                    std::io::ErrorKind::WouldBlock | std::io::ErrorKind::TimedOut
                ) => {}
            // A closed TCP stream, a refused UDP port or another socket error: the link
            // delivers nothing until it recovers, and heartbeat_lost() says so after the
            // timeout. Wait a poll period instead of spinning.
            Err(_) => std::thread::sleep(POLL),
        }
    }
}

/// A MAVLink connection to a ground rover (ArduPilot Rover or PX4).
///
/// `connect` opens the socket and starts one link thread, which sends our HEARTBEAT every
/// `heartbeat_period` and decodes what arrives into shared state; nothing the caller does
/// waits on the link, except [`arm`](Self::arm), [`disarm`](Self::disarm) and
/// [`set_mode`](Self::set_mode), which wait for the COMMAND_ACK (setup calls, outside the
/// control loop). Dropping it sends one stop command (best effort) and ends the thread.
#[derive(Debug)]
pub struct MavlinkRover {
    shared: Arc<Shared>,
    thread: Option<JoinHandle<()>>,
    local_addr: SocketAddr,
}

impl MavlinkRover {
    /// Opens `address` (`udpin:`, `udpout:`, `tcpin:` or `tcpout:HOST:PORT`) and starts the
    /// link thread. `tcpin` waits up to `connect_timeout` for the vehicle to connect.
    pub fn connect(address: &str, config: MavlinkConfig) -> Result<Self, MavlinkError> {
        config.validate()?;
        let link = link::open(LinkAddress::parse(address)?, POLL, config.connect_timeout)?;
        let shared = Arc::new(Shared {
            state: Mutex::new(LinkState::new()),
            ack_arrived: Condvar::new(),
            stop: AtomicBool::new(false),
            sequence: AtomicU8::new(0),
            sender: link.sender,
            counter: link.counter,
            config,
            connected_at: Instant::now(),
        });
        let for_thread = Arc::clone(&shared);
        let receiver = link.receiver;
        let thread = std::thread::Builder::new()
            .name("mavlink-link".into())
            .spawn(move || run_link(&for_thread, receiver))
            .map_err(|source| MavlinkError::Socket {
                operation: "spawn link thread",
                source,
            })?;
        Ok(Self {
            shared,
            thread: Some(thread),
            local_addr: link.local_addr,
        })
    }

    /// The local socket address (for `udpout`, the ephemeral port the vehicle answers to).
    pub fn local_addr(&self) -> SocketAddr {
        self.local_addr
    }

    /// The settings in use.
    pub fn config(&self) -> &MavlinkConfig {
        &self.shared.config
    }

    /// Waits up to `timeout` for the vehicle's first (or next fresh) heartbeat.
    pub fn wait_for_vehicle(&self, timeout: Duration) -> Result<VehicleStatus, MavlinkError> {
        let start = Instant::now();
        loop {
            if let Some(vehicle) = self.vehicle()
                && !self.heartbeat_lost()
            {
                return Ok(vehicle.value);
            }
            if start.elapsed() >= timeout {
                return Err(MavlinkError::NoHeartbeat {
                    waited: start.elapsed(),
                });
            }
            std::thread::sleep(POLL);
        }
    }

    /// The vehicle's last heartbeat, if any.
    pub fn vehicle(&self) -> Option<Stamped<VehicleStatus>> {
        self.shared.lock().telemetry.vehicle
    }

    /// True when no vehicle heartbeat arrived in the last `heartbeat_timeout`, including before
    /// the first one: the caller stops driving then.
    pub fn heartbeat_lost(&self) -> bool {
        let timeout = self.shared.config.heartbeat_timeout;
        match self.vehicle() {
            Some(vehicle) => vehicle.age() > timeout,
            None => true,
        }
    }

    /// The latest telemetry (a copy).
    pub fn telemetry(&self) -> Telemetry {
        self.shared.lock().telemetry
    }

    /// What arrived on the link so far.
    pub fn link_stats(&self) -> LinkStats {
        let mut stats = self.shared.lock().stats;
        stats.bytes_received = self.shared.counter.get();
        stats
    }

    /// MAV_CMD_DO_SET_MODE with `MAV_MODE_FLAG_CUSTOM_MODE_ENABLED` and `custom_mode`.
    pub fn set_custom_mode(&self, custom_mode: u32) -> Result<(), MavlinkError> {
        let flag = f32::from(MavModeFlag::MAV_MODE_FLAG_CUSTOM_MODE_ENABLED.bits());
        // Mode numbers are small integers; f32 carries them exactly up to 2^24.
        #[allow(
            clippy::cast_precision_loss,
            reason = "custom modes are far below 2^24"
        )]
        let mode = custom_mode as f32;
        self.command_long(
            MavCmd::MAV_CMD_DO_SET_MODE,
            [flag, mode, 0.0, 0.0, 0.0, 0.0, 0.0],
        )
    }

    /// Sets an ArduPilot Rover mode.
    pub fn set_mode(&self, mode: ArduRoverMode) -> Result<(), MavlinkError> {
        self.set_custom_mode(mode.custom_mode())
    }

    /// MAV_CMD_COMPONENT_ARM_DISARM with param1 = 1 (no force: the vehicle's checks apply).
    pub fn arm(&self) -> Result<(), MavlinkError> {
        self.command_long(
            MavCmd::MAV_CMD_COMPONENT_ARM_DISARM,
            [1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        )
    }

    /// MAV_CMD_COMPONENT_ARM_DISARM with param1 = 0.
    pub fn disarm(&self) -> Result<(), MavlinkError> {
        self.command_long(
            MavCmd::MAV_CMD_COMPONENT_ARM_DISARM,
            [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        )
    }

    /// Sends a COMMAND_LONG and waits for its COMMAND_ACK: `ack_timeout` per attempt,
    /// `command_attempts` attempts (the confirmation field numbers them), waiting on without
    /// re-sending while the vehicle answers MAV_RESULT_IN_PROGRESS.
    pub fn command_long(&self, command: MavCmd, params: [f32; 7]) -> Result<(), MavlinkError> {
        let (target_system, target_component) = self
            .shared
            .lock()
            .vehicle_ids()
            .ok_or(MavlinkError::NoVehicle)?;
        let config = &self.shared.config;
        let [param1, param2, param3, param4, param5, param6, param7] = params;
        for attempt in 0..config.command_attempts {
            let mut seen = self.shared.lock().acks_seen();
            let message = MavMessage::COMMAND_LONG(COMMAND_LONG_DATA {
                param1,
                param2,
                param3,
                param4,
                param5,
                param6,
                param7,
                command,
                target_system,
                target_component,
                confirmation: u8::try_from(attempt).unwrap_or(u8::MAX),
            });
            self.shared.send(&message)?;
            let mut deadline = Instant::now() + config.ack_timeout;
            let mut state = self.shared.lock();
            loop {
                if let Some(ack) = state.ack_after(seen, command) {
                    match ack.result {
                        MavResult::MAV_RESULT_ACCEPTED => return Ok(()),
                        MavResult::MAV_RESULT_IN_PROGRESS => {
                            seen = ack.number;
                            deadline = Instant::now() + config.ack_timeout;
                            continue;
                        }
                        result => return Err(MavlinkError::CommandRefused { command, result }),
                    }
                }
                let now = Instant::now();
                if now >= deadline {
                    break;
                }
                state = self
                    .shared
                    .ack_arrived
                    .wait_timeout(state, deadline - now)
                    .map(|(guard, _)| guard)
                    .unwrap_or_else(|poisoned| poisoned.into_inner().0);
            }
        }
        Err(MavlinkError::CommandTimeout {
            command,
            attempts: config.command_attempts,
            ack_timeout: config.ack_timeout,
        })
    }

    /// Sends one drive command through the configured interface. The caller re-sends it every
    /// control cycle: the vehicle stops on its own when commands stop (ArduPilot's
    /// `GUID_TIMEOUT`, RC override timeout).
    pub fn drive(&self, command: DriveCommand) -> Result<(), MavlinkError> {
        for (field, value) in [
            ("forward_m_s", command.forward_m_s),
            ("yaw_rate_rad_s", command.yaw_rate_rad_s),
        ] {
            if !value.is_finite() {
                return Err(MavlinkError::InvalidCommand { field, value });
            }
        }
        let (target_system, target_component) = self
            .shared
            .lock()
            .vehicle_ids()
            .ok_or(MavlinkError::NoVehicle)?;
        let message = match self.shared.config.drive {
            DriveInterface::VelocityTarget => {
                MavMessage::SET_POSITION_TARGET_LOCAL_NED(velocity_target(
                    command,
                    target_system,
                    target_component,
                    self.shared.connected_at.elapsed(),
                ))
            }
            DriveInterface::ManualControl(manual) => {
                let axes = manual_axes_from_command(command, &manual);
                MavMessage::MANUAL_CONTROL(MANUAL_CONTROL_DATA {
                    x: axes.x,
                    y: axes.y,
                    z: axes.z,
                    r: axes.r,
                    buttons: 0,
                    target: target_system,
                })
            }
        };
        self.shared.send(&message)
    }

    /// Commands zero speed and zero yaw rate.
    pub fn stop(&self) -> Result<(), MavlinkError> {
        self.drive(DriveCommand::default())
    }
}

/// SET_POSITION_TARGET_LOCAL_NED for a body-frame speed and yaw rate: MAV_FRAME_BODY_NED,
/// vx forward, vy = 0, yaw_rate clockwise (NED), the rest ignored (type mask 1511, `0x05E7`).
fn velocity_target(
    command: DriveCommand,
    target_system: u8,
    target_component: u8,
    since_start: Duration,
) -> SET_POSITION_TARGET_LOCAL_NED_DATA {
    let ignore = PositionTargetTypemask::POSITION_TARGET_TYPEMASK_X_IGNORE
        | PositionTargetTypemask::POSITION_TARGET_TYPEMASK_Y_IGNORE
        | PositionTargetTypemask::POSITION_TARGET_TYPEMASK_Z_IGNORE
        | PositionTargetTypemask::POSITION_TARGET_TYPEMASK_VZ_IGNORE
        | PositionTargetTypemask::POSITION_TARGET_TYPEMASK_AX_IGNORE
        | PositionTargetTypemask::POSITION_TARGET_TYPEMASK_AY_IGNORE
        | PositionTargetTypemask::POSITION_TARGET_TYPEMASK_AZ_IGNORE
        | PositionTargetTypemask::POSITION_TARGET_TYPEMASK_YAW_IGNORE;
    #[allow(
        deprecated,
        reason = "ArduPilot Rover takes frames 1, 7, 8 and 9 only; BODY_FRD (12) is dropped"
    )]
    let body_frame = MavFrame::MAV_FRAME_BODY_NED;
    SET_POSITION_TARGET_LOCAL_NED_DATA {
        time_boot_ms: u32::try_from(since_start.as_millis()).unwrap_or(u32::MAX),
        vx: command.forward_m_s as f32,
        yaw_rate: ned_yaw_rate_from_visnav(command.yaw_rate_rad_s) as f32,
        type_mask: ignore,
        target_system,
        target_component,
        coordinate_frame: body_frame,
        ..SET_POSITION_TARGET_LOCAL_NED_DATA::default()
    }
}

impl Drop for MavlinkRover {
    fn drop(&mut self) {
        // Best effort: a vehicle that is still there stops now rather than at its timeout.
        if self.shared.lock().vehicle_ids().is_some() {
            let _ = self.stop();
        }
        self.shared.stop.store(true, Ordering::Relaxed);
        if let Some(thread) = self.thread.take() {
            // The thread only returns; a panic in it has nothing left to clean up.
            let _ = thread.join();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_velocity_target_is_ardupilots_vel_and_yaw_rate_in_the_body_frame() {
        let target = velocity_target(
            DriveCommand {
                forward_m_s: 0.2,
                yaw_rate_rad_s: 0.5,
            },
            1,
            1,
            Duration::from_millis(1234),
        );
        // ArduPilot's "Use Vel+Yaw Rate": 0b010111100111.
        assert_eq!(target.type_mask.bits(), 1511);
        assert_eq!(target.coordinate_frame as u8, 8, "MAV_FRAME_BODY_NED");
        assert_eq!((target.vx, target.vy), (0.2, 0.0));
        // Counter-clockwise in VisNav is a negative (anticlockwise) NED yaw rate.
        assert_eq!(target.yaw_rate, -0.5);
        assert_eq!(target.time_boot_ms, 1234);
    }

    #[test]
    fn manual_control_scales_clamps_and_maps_axes() {
        let ardu = ManualControlConfig::default(); // 0.5 m/s, 2 rad/s
        let left_turn = DriveCommand {
            forward_m_s: 0.25,
            yaw_rate_rad_s: 0.5,
        };
        // Half throttle; a quarter of full steering, to the left (negative).
        assert_eq!(
            manual_axes_from_command(left_turn, &ardu),
            ManualAxesValues {
                x: 0,
                y: -250,
                z: 500,
                r: 0
            }
        );
        let px4 = ManualControlConfig {
            axes: ManualAxes::ThrottleXSteeringR,
            ..ardu
        };
        let too_fast = DriveCommand {
            forward_m_s: -3.0,
            yaw_rate_rad_s: -10.0,
        };
        assert_eq!(
            manual_axes_from_command(too_fast, &px4),
            ManualAxesValues {
                x: -1000,
                y: 0,
                z: 0,
                r: 1000
            }
        );
    }

    #[test]
    fn rover_mode_numbers_are_ardupilots() {
        assert_eq!(ArduRoverMode::Guided.custom_mode(), 15);
        assert_eq!(ArduRoverMode::Hold.custom_mode(), 4);
        assert_eq!(ArduRoverMode::Manual.custom_mode(), 0);
    }
}
