//! The message types: one module per idea, one [`Message`] enum over them all.
//!
//! Conventions (DESIGN.md): frames are named in fields (`position_in_reference_m`,
//! `reference_from_body`), units are SI and radians with the unit in the name where it helps,
//! times are nanoseconds of the injected clock (`u64`, `_ns`).

use crate::codec::{DecodeError, InvalidValue, MessageKind, Reader, Wire, Writer};

/// Defines a field-less enum that travels as one byte, with `ALL`, `from_byte` and [`Wire`].
macro_rules! wire_enum {
    (
        $(#[$meta:meta])*
        pub enum $name:ident as $field:literal {
            $( $(#[$vmeta:meta])* $variant:ident = $value:literal ),+ $(,)?
        }
    ) => {
        $(#[$meta])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
        #[repr(u8)]
        pub enum $name {
            $( $(#[$vmeta])* $variant = $value ),+
        }

        impl $name {
            /// Every variant, in wire order.
            pub const ALL: &'static [$name] = &[$($name::$variant),+];

            /// The variant with wire byte `byte`, or `None`.
            pub fn from_byte(byte: u8) -> Option<$name> {
                match byte {
                    $( $value => Some($name::$variant), )+
                    _ => None,
                }
            }
        }

        impl crate::codec::Wire for $name {
            fn write(&self, w: &mut crate::codec::Writer<'_>) {
                w.u8(*self as u8);
            }

            fn read(
                r: &mut crate::codec::Reader<'_>,
            ) -> Result<Self, crate::codec::DecodeError> {
                let byte = r.u8()?;
                $name::from_byte(byte)
                    .ok_or(crate::codec::DecodeError::InvalidValue { field: $field })
            }
        }
    };
}

pub mod actuator;
pub mod board;
pub mod fix;
pub mod frame;
pub mod goal;
pub mod health;
pub mod odometry;
pub mod path;
pub mod range;
pub mod rover_status;
pub mod tracker;

pub use actuator::{Actuation, ActuatorCommand, JET_COUNT};
pub use board::{BoardCommand, MAX_BOARD_COMMANDS};
pub use fix::{FixSource, Orientation, PoseFix};
pub use frame::Frame;
pub use goal::{GoalDesignation, GoalTarget};
pub use health::{
    Health, HealthReason, MAX_DETAIL_BYTES, MAX_TELEMETRY_NAME_BYTES, MAX_TELEMETRY_VALUES,
    NodeState, Telemetry, TelemetryValue,
};
pub use odometry::Odometry;
pub use path::{MAX_WAYPOINTS, Path, Waypoint};
pub use range::RangeReading;
pub use rover_status::RoverStatus;
pub use tracker::{TrackStatus, TrackerState};

/// Any message that travels on the bus.
#[derive(Debug, Clone, PartialEq)]
#[allow(
    clippy::large_enum_variant,
    reason = "a PoseFix (its 6x6 covariance) is ~370 bytes; boxing it would cost an allocation \
              per decoded fix, and messages are decoded in place and rarely moved"
)]
pub enum Message {
    /// Ground control designates where to go.
    Goal(GoalDesignation),
    /// Waypoints to the goal, with the off-track margin.
    Path(Path),
    /// A vision fix of a vehicle's pose.
    PoseFix(PoseFix),
    /// Wheel (or inertial) odometry.
    Odometry(Odometry),
    /// Commands for the rover's marker board.
    BoardCommand(BoardCommand),
    /// The visual target tracker's state.
    TrackerState(TrackerState),
    /// A command for an actuator (drive, jets, mast).
    ActuatorCommand(ActuatorCommand),
    /// A node's state and counters.
    Health(Health),
    /// Named measurements for display and logs.
    Telemetry(Telemetry),
    /// A local hazard sensor's range ahead.
    RangeReading(RangeReading),
    /// The rover controller's estimate and state.
    RoverStatus(RoverStatus),
}

impl Message {
    /// The kind byte the packet carries.
    pub fn kind(&self) -> MessageKind {
        match self {
            Message::Goal(_) => MessageKind::Goal,
            Message::Path(_) => MessageKind::Path,
            Message::PoseFix(_) => MessageKind::PoseFix,
            Message::Odometry(_) => MessageKind::Odometry,
            Message::BoardCommand(_) => MessageKind::BoardCommand,
            Message::TrackerState(_) => MessageKind::TrackerState,
            Message::ActuatorCommand(_) => MessageKind::ActuatorCommand,
            Message::Health(_) => MessageKind::Health,
            Message::Telemetry(_) => MessageKind::Telemetry,
            Message::RangeReading(_) => MessageKind::RangeReading,
            Message::RoverStatus(_) => MessageKind::RoverStatus,
        }
    }

    /// Checks every field: what encoding refuses to send and decoding refuses to accept.
    pub fn validate(&self) -> Result<(), InvalidValue> {
        match self {
            Message::Goal(m) => m.validate(),
            Message::Path(m) => m.validate(),
            Message::PoseFix(m) => m.validate(),
            Message::Odometry(m) => m.validate(),
            Message::BoardCommand(m) => m.validate(),
            Message::TrackerState(m) => m.validate(),
            Message::ActuatorCommand(m) => m.validate(),
            Message::Health(m) => m.validate(),
            Message::Telemetry(m) => m.validate(),
            Message::RangeReading(m) => m.validate(),
            Message::RoverStatus(m) => m.validate(),
        }
    }

    /// Roughly the payload's length, to reserve the output buffer once.
    pub(crate) fn payload_len_hint(&self) -> usize {
        match self {
            Message::Path(p) => 40 + p.waypoints.len() * path::WAYPOINT_LEN,
            Message::PoseFix(_) => 400,
            Message::Telemetry(t) => 16 + t.values.len() * 24,
            _ => 128,
        }
    }

    pub(crate) fn write_payload(&self, w: &mut Writer<'_>) {
        match self {
            Message::Goal(m) => m.write(w),
            Message::Path(m) => m.write(w),
            Message::PoseFix(m) => m.write(w),
            Message::Odometry(m) => m.write(w),
            Message::BoardCommand(m) => m.write(w),
            Message::TrackerState(m) => m.write(w),
            Message::ActuatorCommand(m) => m.write(w),
            Message::Health(m) => m.write(w),
            Message::Telemetry(m) => m.write(w),
            Message::RangeReading(m) => m.write(w),
            Message::RoverStatus(m) => m.write(w),
        }
    }

    pub(crate) fn read_payload(
        kind: MessageKind,
        r: &mut Reader<'_>,
    ) -> Result<Message, DecodeError> {
        Ok(match kind {
            MessageKind::Goal => Message::Goal(Wire::read(r)?),
            MessageKind::Path => Message::Path(Wire::read(r)?),
            MessageKind::PoseFix => Message::PoseFix(Wire::read(r)?),
            MessageKind::Odometry => Message::Odometry(Wire::read(r)?),
            MessageKind::BoardCommand => Message::BoardCommand(Wire::read(r)?),
            MessageKind::TrackerState => Message::TrackerState(Wire::read(r)?),
            MessageKind::ActuatorCommand => Message::ActuatorCommand(Wire::read(r)?),
            MessageKind::Health => Message::Health(Wire::read(r)?),
            MessageKind::Telemetry => Message::Telemetry(Wire::read(r)?),
            MessageKind::RangeReading => Message::RangeReading(Wire::read(r)?),
            MessageKind::RoverStatus => Message::RoverStatus(Wire::read(r)?),
        })
    }
}

macro_rules! impl_from {
    ($($variant:ident($ty:ty)),+ $(,)?) => {
        $(impl From<$ty> for Message {
            fn from(m: $ty) -> Message {
                Message::$variant(m)
            }
        })+
    };
}

impl_from!(
    Goal(GoalDesignation),
    Path(Path),
    PoseFix(PoseFix),
    Odometry(Odometry),
    BoardCommand(BoardCommand),
    TrackerState(TrackerState),
    ActuatorCommand(ActuatorCommand),
    Health(Health),
    Telemetry(Telemetry),
    RangeReading(RangeReading),
    RoverStatus(RoverStatus),
);
