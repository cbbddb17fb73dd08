//! What the link thread learns from the vehicle, and how each message updates it.
//!
//! Every value carries the local time it was received ([`Stamped::received_at`], a
//! `std::time::Instant`: MAVLink is a real-time link, so the receive thread's monotonic clock is
//! the one to age readings against; the vehicle's `time_boot_ms` is not used).

use super::config::MavlinkConfig;
use super::frames::{NedPose, VehiclePose, visnav_pose_from_ned, yaw_rate_from_ned};
use mavlink::dialects::common::{
    MavAutopilot, MavCmd, MavMessage, MavModeFlag, MavResult, MavState, MavType,
};
use mavlink::error::MessageReadError;
use mavlink::{MAVLinkMessageRaw, MavHeader, MavlinkReader, Message};
use std::collections::VecDeque;
use std::time::{Duration, Instant};

/// A value with the local time it arrived.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stamped<T> {
    /// The value.
    pub value: T,
    /// When the receive thread decoded it (monotonic local clock).
    pub received_at: Instant,
}

impl<T> Stamped<T> {
    /// `value` received at `received_at`.
    pub fn at(value: T, received_at: Instant) -> Self {
        Self { value, received_at }
    }

    /// Its age now.
    pub fn age(&self) -> Duration {
        self.received_at.elapsed()
    }
}

/// The vehicle as its last HEARTBEAT describes it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VehicleStatus {
    /// Its system id (the target of our commands).
    pub system_id: u8,
    /// The component id its heartbeat came from (1 for an autopilot).
    pub component_id: u8,
    /// MAV_TYPE (MAV_TYPE_GROUND_ROVER for a rover).
    pub mav_type: MavType,
    /// MAV_AUTOPILOT (ARDUPILOTMEGA or PX4).
    pub autopilot: MavAutopilot,
    /// `base_mode` has MAV_MODE_FLAG_SAFETY_ARMED.
    pub armed: bool,
    /// The autopilot's custom mode (ArduPilot Rover: GUIDED = 15, see `ArduRoverMode`).
    pub custom_mode: u32,
    /// MAV_STATE.
    pub system_status: MavState,
}

/// One DISTANCE_SENSOR reading, converted to metres.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RangeReading {
    /// The range, metres; `None` when the sensor sees nothing in `[min_m, max_m)`: ArduPilot
    /// reports an out-of-range-high reading as `max_distance`, other senders as
    /// `max_distance + 1` or `0`.
    pub range_m: Option<f64>,
    /// The sensor's shortest range, metres.
    pub min_m: f64,
    /// The sensor's longest range, metres.
    pub max_m: f64,
    /// The sensor's id on the vehicle.
    pub sensor_id: u8,
}

impl RangeReading {
    /// From DISTANCE_SENSOR's centimetre fields.
    pub fn from_centimetres(min_cm: u16, max_cm: u16, current_cm: u16, sensor_id: u8) -> Self {
        let in_range = current_cm >= min_cm && current_cm < max_cm && current_cm > 0;
        Self {
            range_m: in_range.then(|| f64::from(current_cm) / 100.0),
            min_m: f64::from(min_cm) / 100.0,
            max_m: f64::from(max_cm) / 100.0,
            sensor_id,
        }
    }
}

/// The latest telemetry, in VisNav's frame (counter-clockwise yaw rates and headings, y left).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Telemetry {
    /// The vehicle's last heartbeat.
    pub vehicle: Option<Stamped<VehicleStatus>>,
    /// Yaw rate from ATTITUDE.yawspeed (the autopilot's bias-corrected gyro), rad/s.
    pub attitude_yaw_rate: Option<Stamped<f64>>,
    /// Yaw rate from SCALED_IMU.zgyro (the raw gyro, mrad/s on the link), rad/s.
    pub imu_yaw_rate: Option<Stamped<f64>>,
    /// The range sensor of the configured orientation.
    pub range: Option<Stamped<RangeReading>>,
    /// Position from LOCAL_POSITION_NED with the heading from ATTITUDE.yaw, stamped with the
    /// older of the two; `None` until both have arrived.
    pub pose: Option<Stamped<VehiclePose>>,
}

/// Counts of what arrived on the link.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct LinkStats {
    /// Every byte received.
    pub bytes_received: u64,
    /// Frames with a valid CRC for a message of the common dialect.
    pub frames: u64,
    /// The bytes of those frames.
    pub frame_bytes: u64,
    /// Valid frames whose payload did not parse (an enum value out of range...).
    pub undecodable_frames: u64,
    /// Parsed messages not used: other systems, other components, types the client does not
    /// read, our own echo.
    pub ignored_messages: u64,
    /// Frames we could not send (socket errors; none are retried).
    pub send_errors: u64,
}

impl LinkStats {
    /// Bytes that were not part of a valid frame: garbage, corrupted frames and messages
    /// outside the common dialect. Exact once the decoder has caught up; while a frame is half
    /// read, its bytes count here until it completes.
    pub fn discarded_bytes(&self) -> u64 {
        self.bytes_received.saturating_sub(self.frame_bytes)
    }
}

/// One COMMAND_ACK, numbered in arrival order.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct AckRecord {
    pub(crate) number: u64,
    pub(crate) command: MavCmd,
    pub(crate) result: MavResult,
}

/// Everything the link thread writes and the caller reads, behind one mutex.
#[derive(Debug)]
pub(crate) struct LinkState {
    pub(crate) telemetry: Telemetry,
    pub(crate) stats: LinkStats,
    local_position: Option<Stamped<NedPose>>,
    attitude_yaw: Option<Stamped<f64>>,
    acks: VecDeque<AckRecord>,
    acks_seen: u64,
}

const ACKS_KEPT: usize = 32;

impl LinkState {
    pub(crate) fn new() -> Self {
        Self {
            telemetry: Telemetry::default(),
            stats: LinkStats::default(),
            local_position: None,
            attitude_yaw: None,
            acks: VecDeque::with_capacity(ACKS_KEPT),
            acks_seen: 0,
        }
    }

    /// How many acks have arrived so far (a waiter looks only at later ones).
    pub(crate) fn acks_seen(&self) -> u64 {
        self.acks_seen
    }

    /// The first ack for `command` numbered after `after`.
    pub(crate) fn ack_after(&self, after: u64, command: MavCmd) -> Option<AckRecord> {
        self.acks
            .iter()
            .find(|a| a.number > after && a.command == command)
            .copied()
    }

    /// The vehicle's ids once a heartbeat has been heard.
    pub(crate) fn vehicle_ids(&self) -> Option<(u8, u8)> {
        self.telemetry
            .vehicle
            .map(|v| (v.value.system_id, v.value.component_id))
    }

    /// Decodes one raw frame (its CRC already checked by the reader) and applies it; returns
    /// whether it was a COMMAND_ACK.
    pub(crate) fn apply_frame(
        &mut self,
        raw: &MAVLinkMessageRaw,
        now: Instant,
        config: &MavlinkConfig,
    ) -> bool {
        let frame_len = match raw {
            MAVLinkMessageRaw::V1(m) => m.raw_bytes().len(),
            MAVLinkMessageRaw::V2(m) => m.raw_bytes().len(),
        };
        let parsed = MavMessage::parse(raw.version(), raw.message_id(), raw.payload());
        self.stats.frames += 1;
        self.stats.frame_bytes += frame_len as u64;
        match &parsed {
            Ok(message) => {
                let header = MavHeader {
                    system_id: raw.system_id(),
                    component_id: raw.component_id(),
                    sequence: raw.sequence(),
                };
                self.apply(header, message, now, config);
            }
            Err(_) => self.stats.undecodable_frames += 1,
        }
        matches!(parsed, Ok(MavMessage::COMMAND_ACK(_)))
    }

    /// Applies one parsed message.
    pub(crate) fn apply(
        &mut self,
        header: MavHeader,
        message: &MavMessage,
        now: Instant,
        config: &MavlinkConfig,
    ) {
        let used = self.apply_inner(header, message, now, config);
        if !used {
            self.stats.ignored_messages += 1;
        }
    }

    fn apply_inner(
        &mut self,
        header: MavHeader,
        message: &MavMessage,
        now: Instant,
        config: &MavlinkConfig,
    ) -> bool {
        let Ok(system_id) = u8::try_from(header.system_id) else {
            return false;
        };
        if system_id == config.system_id && header.component_id == config.component_id {
            return false; // our own frames echoed back
        }
        if let MavMessage::HEARTBEAT(hb) = message {
            return self.apply_heartbeat(system_id, header.component_id, hb, now, config);
        }
        if self.vehicle_ids() != Some((system_id, header.component_id)) {
            return false;
        }
        match message {
            MavMessage::ATTITUDE(a) => {
                self.telemetry.attitude_yaw_rate =
                    Some(Stamped::at(yaw_rate_from_ned(f64::from(a.yawspeed)), now));
                self.attitude_yaw = Some(Stamped::at(f64::from(a.yaw), now));
                self.update_pose();
            }
            MavMessage::SCALED_IMU(imu) => {
                // Body FRD: z is down, so zgyro is the NED (clockwise) yaw rate when level.
                let ned = f64::from(imu.zgyro) / 1000.0;
                self.telemetry.imu_yaw_rate = Some(Stamped::at(yaw_rate_from_ned(ned), now));
            }
            MavMessage::DISTANCE_SENSOR(d) => {
                if d.orientation != config.range_orientation {
                    return false;
                }
                let reading = RangeReading::from_centimetres(
                    d.min_distance,
                    d.max_distance,
                    d.current_distance,
                    d.id,
                );
                self.telemetry.range = Some(Stamped::at(reading, now));
            }
            MavMessage::LOCAL_POSITION_NED(p) => {
                self.local_position = Some(Stamped::at(
                    NedPose {
                        north_m: f64::from(p.x),
                        east_m: f64::from(p.y),
                        yaw: 0.0,
                    },
                    now,
                ));
                self.update_pose();
            }
            MavMessage::COMMAND_ACK(ack) => {
                self.acks_seen += 1;
                if self.acks.len() == ACKS_KEPT {
                    self.acks.pop_front();
                }
                self.acks.push_back(AckRecord {
                    number: self.acks_seen,
                    command: ack.command,
                    result: ack.result,
                });
            }
            _ => return false,
        }
        true
    }

    fn apply_heartbeat(
        &mut self,
        system_id: u8,
        component_id: u8,
        hb: &mavlink::dialects::common::HEARTBEAT_DATA,
        now: Instant,
        config: &MavlinkConfig,
    ) -> bool {
        let is_vehicle = hb.mavtype != MavType::MAV_TYPE_GCS
            && hb.mavtype != MavType::MAV_TYPE_ONBOARD_CONTROLLER
            && hb.autopilot != MavAutopilot::MAV_AUTOPILOT_INVALID;
        let wanted = match self.vehicle_ids() {
            Some(ids) => ids == (system_id, component_id),
            None => is_vehicle && config.vehicle_system_id.is_none_or(|id| id == system_id),
        };
        if !wanted {
            return false;
        }
        self.telemetry.vehicle = Some(Stamped {
            value: VehicleStatus {
                system_id,
                component_id,
                mav_type: hb.mavtype,
                autopilot: hb.autopilot,
                armed: hb
                    .base_mode
                    .contains(MavModeFlag::MAV_MODE_FLAG_SAFETY_ARMED),
                custom_mode: hb.custom_mode,
                system_status: hb.system_status,
            },
            received_at: now,
        });
        true
    }

    fn update_pose(&mut self) {
        if let (Some(position), Some(yaw)) = (self.local_position, self.attitude_yaw) {
            let ned = NedPose {
                yaw: yaw.value,
                ..position.value
            };
            self.telemetry.pose = Some(Stamped {
                value: visnav_pose_from_ned(ned),
                received_at: position.received_at.min(yaw.received_at),
            });
        }
    }
}

/// The link thread's decoding without a socket: the bytes a vehicle sent (a capture, a test
/// vector, a fuzzer's input) decoded into the same [`Telemetry`] and [`LinkStats`] that
/// [`super::MavlinkRover`] keeps, every reading stamped `received_at`.
///
/// ```
/// use std::time::Instant;
/// use visnav_io::mavlink::{MavlinkConfig, TelemetryDecoder};
///
/// let mut decoder = TelemetryDecoder::new(MavlinkConfig::default());
/// decoder.feed(b"not a MAVLink frame", Instant::now());
/// assert_eq!(decoder.stats().frames, 0);
/// assert_eq!(decoder.stats().discarded_bytes(), 19);
/// ```
#[derive(Debug)]
pub struct TelemetryDecoder {
    state: LinkState,
    config: MavlinkConfig,
}

impl TelemetryDecoder {
    /// A decoder that has seen nothing, filtering messages as `config` says (vehicle ids).
    pub fn new(config: MavlinkConfig) -> Self {
        Self {
            state: LinkState::new(),
            config,
        }
    }

    /// Decodes every complete frame in `bytes` (garbage between frames is skipped, as on the
    /// link); a frame cut at the end of `bytes` is dropped, not kept for the next call.
    pub fn feed(&mut self, bytes: &[u8], received_at: Instant) {
        self.state.stats.bytes_received += bytes.len() as u64;
        let mut reader = MavlinkReader::new(bytes);
        // Every frame takes at least a header's bytes, so a reader that still answers after
        // this many reads is not reading (a bound rather than trust in the reader).
        for _ in 0..=bytes.len() {
            match reader.read_any_raw_message::<MavMessage>() {
                Ok(raw) => {
                    self.state.apply_frame(&raw, received_at, &self.config);
                }
                Err(MessageReadError::Io(_)) => break,
                // Anything else the reader reports is skipped, as the link thread does.
                Err(_) => {}
            }
        }
    }

    /// What has been learnt so far.
    pub fn telemetry(&self) -> &Telemetry {
        &self.state.telemetry
    }

    /// Counts of what arrived.
    pub fn stats(&self) -> LinkStats {
        self.state.stats
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use mavlink::dialects::common::{
        ATTITUDE_DATA, COMMAND_ACK_DATA, DISTANCE_SENSOR_DATA, HEARTBEAT_DATA,
        LOCAL_POSITION_NED_DATA, MavDistanceSensor, MavSensorOrientation, SCALED_IMU_DATA,
    };

    fn header(system_id: u32, component_id: u8) -> MavHeader {
        MavHeader {
            system_id,
            component_id,
            sequence: 0,
        }
    }

    fn heartbeat(mavtype: MavType, autopilot: MavAutopilot, base_mode: MavModeFlag) -> MavMessage {
        MavMessage::HEARTBEAT(HEARTBEAT_DATA {
            custom_mode: 15,
            mavtype,
            autopilot,
            base_mode,
            system_status: MavState::MAV_STATE_ACTIVE,
            mavlink_version: 3,
        })
    }

    #[test]
    fn learns_the_vehicle_from_its_heartbeat_and_ignores_others() {
        let config = MavlinkConfig::default();
        let now = Instant::now();
        let mut state = LinkState::new();
        let attitude = MavMessage::ATTITUDE(ATTITUDE_DATA {
            yaw: 0.5,
            yawspeed: 0.25,
            ..ATTITUDE_DATA::default()
        });
        // Telemetry before any heartbeat has no vehicle to belong to.
        state.apply(header(1, 1), &attitude, now, &config);
        assert_eq!(state.telemetry.attitude_yaw_rate, None);
        // Another GCS's heartbeat is not a vehicle.
        let gcs = heartbeat(
            MavType::MAV_TYPE_GCS,
            MavAutopilot::MAV_AUTOPILOT_INVALID,
            MavModeFlag::empty(),
        );
        state.apply(header(254, 190), &gcs, now, &config);
        assert_eq!(state.vehicle_ids(), None);
        let rover = heartbeat(
            MavType::MAV_TYPE_GROUND_ROVER,
            MavAutopilot::MAV_AUTOPILOT_ARDUPILOTMEGA,
            MavModeFlag::MAV_MODE_FLAG_SAFETY_ARMED
                | MavModeFlag::MAV_MODE_FLAG_CUSTOM_MODE_ENABLED,
        );
        state.apply(header(1, 1), &rover, now, &config);
        let vehicle = state.telemetry.vehicle.unwrap().value;
        assert_eq!((vehicle.system_id, vehicle.component_id), (1, 1));
        assert!(vehicle.armed);
        assert_eq!(vehicle.custom_mode, 15);
        // A second vehicle on the link does not replace the first.
        state.apply(header(2, 1), &rover, now, &config);
        assert_eq!(state.vehicle_ids(), Some((1, 1)));
        // Telemetry from the vehicle: NED clockwise 0.25 rad/s is VisNav -0.25 rad/s.
        state.apply(header(1, 1), &attitude, now, &config);
        assert_eq!(state.telemetry.attitude_yaw_rate.unwrap().value, -0.25);
        // ...but not from its other components or other systems.
        let imu = MavMessage::SCALED_IMU(SCALED_IMU_DATA {
            zgyro: -120,
            ..SCALED_IMU_DATA::default()
        });
        state.apply(header(2, 1), &imu, now, &config);
        state.apply(header(1, 154), &imu, now, &config);
        assert_eq!(state.telemetry.imu_yaw_rate, None);
        state.apply(header(1, 1), &imu, now, &config);
        // -120 mrad/s about z-down is 0.12 rad/s counter-clockwise.
        assert_eq!(state.telemetry.imu_yaw_rate.unwrap().value, 0.12);
        // The pose needs a position too.
        assert_eq!(state.telemetry.pose, None);
        let position = MavMessage::LOCAL_POSITION_NED(LOCAL_POSITION_NED_DATA {
            x: 1.5,
            y: 0.25,
            ..LOCAL_POSITION_NED_DATA::default()
        });
        state.apply(header(1, 1), &position, now, &config);
        let pose = state.telemetry.pose.unwrap().value;
        assert_eq!((pose.x_m, pose.y_m), (1.5, -0.25));
        assert!((pose.heading + 0.5).abs() < 1e-7);
        // gcs, second rover, attitude before heartbeat, two stray IMUs.
        assert_eq!(state.stats.ignored_messages, 5);
    }

    #[test]
    fn a_pinned_vehicle_id_and_acks() {
        let config = MavlinkConfig {
            vehicle_system_id: Some(7),
            ..MavlinkConfig::default()
        };
        let now = Instant::now();
        let mut state = LinkState::new();
        let rover = heartbeat(
            MavType::MAV_TYPE_GROUND_ROVER,
            MavAutopilot::MAV_AUTOPILOT_PX4,
            MavModeFlag::empty(),
        );
        state.apply(header(1, 1), &rover, now, &config);
        assert_eq!(state.vehicle_ids(), None);
        state.apply(header(7, 1), &rover, now, &config);
        assert_eq!(state.vehicle_ids(), Some((7, 1)));
        assert!(!state.telemetry.vehicle.unwrap().value.armed);
        let before = state.acks_seen();
        let ack = MavMessage::COMMAND_ACK(COMMAND_ACK_DATA {
            command: MavCmd::MAV_CMD_COMPONENT_ARM_DISARM,
            result: MavResult::MAV_RESULT_FAILED,
        });
        state.apply(header(7, 1), &ack, now, &config);
        assert_eq!(
            state.ack_after(before, MavCmd::MAV_CMD_DO_SET_MODE),
            None,
            "an ack for another command"
        );
        let got = state
            .ack_after(before, MavCmd::MAV_CMD_COMPONENT_ARM_DISARM)
            .unwrap();
        assert_eq!(got.result, MavResult::MAV_RESULT_FAILED);
        assert_eq!(
            state.ack_after(got.number, MavCmd::MAV_CMD_COMPONENT_ARM_DISARM),
            None
        );
    }

    #[test]
    fn range_readings_respect_min_max_and_orientation() {
        let r = RangeReading::from_centimetres(2, 40, 25, 0);
        assert_eq!(r.range_m, Some(0.25));
        assert_eq!((r.min_m, r.max_m), (0.02, 0.4));
        // ArduPilot's nothing-seen (max), max + 1, zero and below-minimum are all no range.
        for current in [40, 41, 0, 1] {
            assert_eq!(
                RangeReading::from_centimetres(2, 40, current, 0).range_m,
                None
            );
        }
        let config = MavlinkConfig::default();
        let now = Instant::now();
        let mut state = LinkState::new();
        let rover = heartbeat(
            MavType::MAV_TYPE_GROUND_ROVER,
            MavAutopilot::MAV_AUTOPILOT_ARDUPILOTMEGA,
            MavModeFlag::empty(),
        );
        state.apply(header(1, 1), &rover, now, &config);
        let downward = MavMessage::DISTANCE_SENSOR(DISTANCE_SENSOR_DATA {
            min_distance: 2,
            max_distance: 40,
            current_distance: 12,
            mavtype: MavDistanceSensor::MAV_DISTANCE_SENSOR_ULTRASOUND,
            id: 1,
            orientation: MavSensorOrientation::MAV_SENSOR_ROTATION_PITCH_270,
            covariance: 0,
            ..DISTANCE_SENSOR_DATA::default()
        });
        state.apply(header(1, 1), &downward, now, &config);
        assert_eq!(state.telemetry.range, None);
    }
}
