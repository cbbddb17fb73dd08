//! The contract between VisNav nodes: the message types and their versioned wire encoding.
//!
//! Ground control, lander, rover, chaser and follower nodes exchange goals, paths, pose fixes,
//! odometry, marker-board commands, tracker state, actuator commands, health and telemetry.
//! This crate defines those messages ([`Message`] and one type per kind under [`messages`]) and
//! a compact little-endian binary packet for them ([`codec`]): magic bytes, format version,
//! kind, sequence number, sender, payload length, payload, CRC-32 ([`crc32`]). A malformed or
//! foreign packet is rejected with a typed [`DecodeError`], counted in a [`DecodeStats`], and
//! never panics the receiver or makes it allocate more than the packet's own size.
//!
//! [`node`] is the node lifecycle (start, handle, stop, on an injected clock), the runtime that
//! drives nodes and routes their messages, node recordings (MCAP, through
//! `visnav_io::recording`) and their replay. With the `zenoh` feature, [`transport`] carries the
//! packets over Eclipse Zenoh between processes and machines.
//!
//! Principal types:
//! - [`Message`], over [`GoalDesignation`], [`Path`], [`PoseFix`], [`Odometry`], [`RangeReading`],
//!   [`RoverStatus`],
//!   [`BoardCommand`], [`TrackerState`], [`ActuatorCommand`], [`Health`], [`Telemetry`];
//! - [`encode`] / [`decode`] (and [`decode_prefix`] for packets laid end to end) and the
//!   [`Envelope`] (sequence, sender, message) a packet carries;
//! - [`DecodeError`], [`EncodeError`], [`DecodeStats`].
//!
//! Conventions: frames in field names (`position_in_reference_m`, `reference_from_body`), SI
//! units and radians, times as `u64` nanoseconds of the node's injected clock (`_ns`).
//!
//! ```
//! use visnav_bus::{DecodeStats, Envelope, Message, NodeId, PoseFix, canonical, decode, encode};
//!
//! // The lander publishes a fix of the rover.
//! let fix: PoseFix = canonical::pose_fix();
//! let mut packet = Vec::new();
//! encode(&Message::PoseFix(fix), 42, NodeId(2), &mut packet)?;
//! assert_eq!(packet.len(), 14 + 356 + 4);
//!
//! // The rover decodes it, counting what it accepts and rejects.
//! let mut stats = DecodeStats::new();
//! let envelope: Envelope = stats.decode(&packet)?;
//! assert_eq!(envelope.sequence, 42);
//! assert_eq!(envelope.sender, NodeId(2));
//! assert_eq!(envelope.message, Message::PoseFix(fix));
//!
//! // A corrupted packet is rejected and counted, not a panic.
//! packet[20] ^= 0x01;
//! assert!(stats.decode(&packet).is_err());
//! assert_eq!((stats.accepted, stats.bad_checksum), (1, 1));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! ## Changing the wire format
//!
//! `tests/golden.rs` encodes [`canonical::all`] and compares each packet with the hex in
//! `tests/golden/messages.txt`, so any change to the bytes on the wire shows as a diff of that
//! file. Decoders are strict (a payload must hold exactly its fields), so any layout change
//! makes old peers reject the new packets: bump [`FORMAT_VERSION`] with it, so they reject them
//! as [`DecodeError::UnsupportedVersion`] rather than as corruption. Then bless the new vectors
//! and commit them with the change (the test rewrites the file and passes):
//!
//! ```text
//! VISNAV_BLESS=1 cargo test -p visnav-bus --test golden
//! ```
#![deny(missing_docs)]

pub mod canonical;
mod check;
pub mod codec;
pub mod crc32;
pub mod messages;
pub mod node;
#[cfg(feature = "zenoh")]
pub mod security;
mod stats;
#[cfg(feature = "zenoh")]
pub mod transport;

pub use check::UNIT_NORM_TOLERANCE;
pub use codec::{
    DecodeError, EncodeError, Envelope, FORMAT_VERSION, HEADER_LEN, InvalidValue, MAGIC,
    MAX_PAYLOAD_LEN, MessageKind, NodeId, TRAILER_LEN, decode, decode_prefix, encode,
    encode_to_vec,
};
pub use messages::{
    Actuation, ActuatorCommand, BoardCommand, FixSource, Frame, GoalDesignation, GoalTarget,
    Health, HealthReason, JET_COUNT, MAX_BOARD_COMMANDS, MAX_DETAIL_BYTES,
    MAX_TELEMETRY_NAME_BYTES, MAX_TELEMETRY_VALUES, MAX_WAYPOINTS, Message, NodeState, Odometry,
    Orientation, Path, PoseFix, RangeReading, RoverStatus, Telemetry, TelemetryValue, TrackStatus,
    TrackerState, Waypoint,
};
pub use stats::DecodeStats;
