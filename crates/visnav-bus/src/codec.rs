//! The wire format: a compact little-endian binary packet around one [`Message`].
//!
//! (A *packet* is one encoded message; *frame* is kept for coordinate frames, [`crate::Frame`],
//! and camera frames.)
//!
//! ```text
//! offset  size  field
//!      0     2  magic, the ASCII bytes "VN" (0x56 0x4E)
//!      2     1  format version, FORMAT_VERSION (2)
//!      3     1  message kind (MessageKind as u8)
//!      4     4  sequence number, u32, the sender's count of packets it sent
//!      8     2  sender's node id, u16
//!     10     4  payload length in bytes, u32, at most MAX_PAYLOAD_LEN
//!     14     n  payload (the message's fields, see each message's `Wire layout`)
//!   14+n     4  CRC-32 (crate::crc32, IEEE 802.3) of bytes 0 .. 14+n
//! ```
//!
//! Inside the payload every integer is little-endian, every real an IEEE 754 binary64
//! (`f64::to_le_bytes`), enums one byte, `Option`s a presence byte (0 or 1) then the value,
//! lists a `u16` count then the elements, strings a `u8` byte count then UTF-8. There is no
//! padding and no field name: the layout is the contract, fixed by the golden vectors in
//! `tests/golden/messages.txt`.
//!
//! Decoding checks, in order: enough bytes for a header ([`DecodeError::Truncated`]), the magic
//! ([`DecodeError::BadMagic`]), the version ([`DecodeError::UnsupportedVersion`]), the payload
//! length against [`MAX_PAYLOAD_LEN`] and the bytes at hand ([`DecodeError::LengthMismatch`],
//! [`DecodeError::Truncated`]), the CRC ([`DecodeError::BadChecksum`]), the kind
//! ([`DecodeError::UnknownKind`]; after the CRC, so a corrupted kind byte reads as corruption),
//! then the payload: its fields must fill it exactly ([`DecodeError::LengthMismatch`]) and pass
//! the message's checks ([`DecodeError::InvalidValue`]). It never panics, and it allocates no
//! more than the bytes at hand: a list's count is checked against its cap and against the
//! remaining payload before anything is reserved.
//!
//! Encoding applies the same checks to the message ([`EncodeError::InvalidValue`]), so a node
//! cannot send what its peers would reject.

use crate::crc32::Crc32;
use crate::messages::Message;

/// The magic bytes every packet starts with, ASCII "VN".
pub const MAGIC: [u8; 2] = *b"VN";
/// The format version this crate writes and the only one it reads.
pub const FORMAT_VERSION: u8 = 2;
/// Bytes before the payload.
pub const HEADER_LEN: usize = 14;
/// Bytes after the payload (the CRC).
pub const TRAILER_LEN: usize = 4;
/// The largest payload a packet may carry, bytes. A [`crate::Path`] of
/// [`crate::MAX_WAYPOINTS`] waypoints takes about half of it.
pub const MAX_PAYLOAD_LEN: usize = 65_536;

/// A node's identity on the bus, carried in every packet's header.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Default)]
pub struct NodeId(pub u16);

/// The kind byte of a packet: which [`Message`] variant the payload holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[repr(u8)]
pub enum MessageKind {
    /// [`crate::GoalDesignation`].
    Goal = 1,
    /// [`crate::Path`].
    Path = 2,
    /// [`crate::PoseFix`].
    PoseFix = 3,
    /// [`crate::Odometry`].
    Odometry = 4,
    /// [`crate::BoardCommand`].
    BoardCommand = 5,
    /// [`crate::TrackerState`].
    TrackerState = 6,
    /// [`crate::ActuatorCommand`].
    ActuatorCommand = 7,
    /// [`crate::Health`].
    Health = 8,
    /// [`crate::Telemetry`].
    Telemetry = 9,
    /// [`crate::RangeReading`].
    RangeReading = 10,
    /// [`crate::RoverStatus`].
    RoverStatus = 11,
}

impl MessageKind {
    /// Every kind, in wire order.
    pub const ALL: [MessageKind; 11] = [
        MessageKind::Goal,
        MessageKind::Path,
        MessageKind::PoseFix,
        MessageKind::Odometry,
        MessageKind::BoardCommand,
        MessageKind::TrackerState,
        MessageKind::ActuatorCommand,
        MessageKind::Health,
        MessageKind::Telemetry,
        MessageKind::RangeReading,
        MessageKind::RoverStatus,
    ];

    /// The kind with wire byte `byte`, or `None`.
    pub fn from_byte(byte: u8) -> Option<MessageKind> {
        MessageKind::ALL.iter().copied().find(|k| *k as u8 == byte)
    }

    /// A short lower-case name (`"pose_fix"`), used in the golden file and in logs.
    pub fn name(self) -> &'static str {
        match self {
            MessageKind::Goal => "goal",
            MessageKind::Path => "path",
            MessageKind::PoseFix => "pose_fix",
            MessageKind::Odometry => "odometry",
            MessageKind::BoardCommand => "board_command",
            MessageKind::TrackerState => "tracker_state",
            MessageKind::ActuatorCommand => "actuator_command",
            MessageKind::Health => "health",
            MessageKind::Telemetry => "telemetry",
            MessageKind::RangeReading => "range_reading",
            MessageKind::RoverStatus => "rover_status",
        }
    }
}

/// A message with the header fields that travel with it.
#[derive(Debug, Clone, PartialEq)]
pub struct Envelope {
    /// The sender's packet count (wraps at `u32::MAX`); a gap tells a receiver packets were lost.
    pub sequence: u32,
    /// Who sent it.
    pub sender: NodeId,
    /// What was sent.
    pub message: Message,
}

/// A field whose value a message may not carry: NaN or infinite where a real is required, out
/// of its range, an enum byte with no variant, a list over its cap, a non-unit heading.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
#[error("invalid value in field `{field}`")]
pub struct InvalidValue {
    /// The field's name as the message type spells it (`"position_in_reference_m"`).
    pub field: &'static str,
}

/// Why a packet was rejected.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum DecodeError {
    /// The first two bytes are not [`MAGIC`]: not a VisNav packet.
    #[error("bad magic bytes {found:02x?}, not a VisNav packet")]
    BadMagic {
        /// The bytes found (zero-padded when the packet is shorter).
        found: [u8; 2],
    },
    /// A format version this build does not read.
    #[error("unsupported format version {version} (this build reads {FORMAT_VERSION})")]
    UnsupportedVersion {
        /// The version byte found.
        version: u8,
    },
    /// A kind byte with no message type (a newer peer, or a foreign protocol).
    #[error("unknown message kind {kind}")]
    UnknownKind {
        /// The kind byte found.
        kind: u8,
    },
    /// Fewer bytes than the header, or than the header's payload length, says.
    #[error("truncated packet: {have} bytes, need {need}")]
    Truncated {
        /// Bytes at hand.
        have: usize,
        /// Bytes the packet needs.
        need: usize,
    },
    /// The lengths do not agree: a payload length over [`MAX_PAYLOAD_LEN`], bytes after the
    /// CRC, or a payload whose fields do not fill it exactly.
    #[error("length mismatch: {what}")]
    LengthMismatch {
        /// Which length disagreed.
        what: &'static str,
    },
    /// The CRC does not match: the packet was corrupted.
    #[error("bad checksum: computed {computed:#010x}, packet carries {carried:#010x}")]
    BadChecksum {
        /// The CRC of the bytes received.
        computed: u32,
        /// The CRC the packet carries.
        carried: u32,
    },
    /// A field holds a value the message may not carry.
    #[error("invalid value in field `{field}`")]
    InvalidValue {
        /// The field's name.
        field: &'static str,
    },
}

impl From<InvalidValue> for DecodeError {
    fn from(e: InvalidValue) -> DecodeError {
        DecodeError::InvalidValue { field: e.field }
    }
}

/// Why a message could not be encoded.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum EncodeError {
    /// A field holds a value the message may not carry (the check decoding would apply).
    #[error("invalid value in field `{field}`")]
    InvalidValue {
        /// The field's name.
        field: &'static str,
    },
    /// The payload would exceed [`MAX_PAYLOAD_LEN`].
    #[error("payload of {len} bytes exceeds {MAX_PAYLOAD_LEN}")]
    TooLarge {
        /// The payload's length.
        len: usize,
    },
}

impl From<InvalidValue> for EncodeError {
    fn from(e: InvalidValue) -> EncodeError {
        EncodeError::InvalidValue { field: e.field }
    }
}

/// Appends the packet of `message` to `out`. On error `out` is left as it was.
pub fn encode(
    message: &Message,
    sequence: u32,
    sender: NodeId,
    out: &mut Vec<u8>,
) -> Result<(), EncodeError> {
    message.validate()?;
    let start = out.len();
    out.reserve(HEADER_LEN + message.payload_len_hint() + TRAILER_LEN);
    out.extend_from_slice(&MAGIC);
    out.push(FORMAT_VERSION);
    out.push(message.kind() as u8);
    out.extend_from_slice(&sequence.to_le_bytes());
    out.extend_from_slice(&sender.0.to_le_bytes());
    out.extend_from_slice(&[0; 4]); // payload length, patched below
    let payload_start = out.len();
    message.write_payload(&mut Writer { out });
    let payload_len = out.len() - payload_start;
    if payload_len > MAX_PAYLOAD_LEN {
        out.truncate(start);
        return Err(EncodeError::TooLarge { len: payload_len });
    }
    let len_bytes = (payload_len as u32).to_le_bytes();
    if let Some(slot) = out.get_mut(payload_start - 4..payload_start) {
        slot.copy_from_slice(&len_bytes);
    }
    let mut crc = Crc32::new();
    crc.update(out.get(start..).unwrap_or_default());
    out.extend_from_slice(&crc.finish().to_le_bytes());
    Ok(())
}

/// The packet of `message` in a new buffer.
pub fn encode_to_vec(
    message: &Message,
    sequence: u32,
    sender: NodeId,
) -> Result<Vec<u8>, EncodeError> {
    let mut out = Vec::new();
    encode(message, sequence, sender, &mut out)?;
    Ok(out)
}

/// Decodes the packet at the start of `bytes` and says how many bytes it took, for packets
/// laid end to end (a recording, a byte stream). After an error the caller cannot know where
/// the next packet starts; resynchronising on [`MAGIC`] is the transport's business.
pub fn decode_prefix(bytes: &[u8]) -> Result<(Envelope, usize), DecodeError> {
    let len_field = bytes
        .get(HEADER_LEN - 4..HEADER_LEN)
        .and_then(|b| <[u8; 4]>::try_from(b).ok());
    let packet_len = match len_field {
        Some(b) => {
            HEADER_LEN + (u32::from_le_bytes(b) as usize).min(MAX_PAYLOAD_LEN + 1) + TRAILER_LEN
        }
        // Too short for a header: let `decode` say why.
        None => bytes.len(),
    };
    let packet = bytes.get(..packet_len).unwrap_or(bytes);
    decode(packet).map(|e| (e, packet.len()))
}

/// Decodes one packet; `bytes` must hold exactly one packet (a transport sample or a datagram).
pub fn decode(bytes: &[u8]) -> Result<Envelope, DecodeError> {
    let mut header = Reader::new(bytes);
    let truncated_header = DecodeError::Truncated {
        have: bytes.len(),
        need: HEADER_LEN,
    };
    if bytes.len() < HEADER_LEN {
        // Say BadMagic rather than Truncated when even the first byte or two are foreign.
        let start = bytes.get(..bytes.len().min(2)).unwrap_or_default();
        if !MAGIC.starts_with(start) {
            let mut found = [0; 2];
            found.iter_mut().zip(start).for_each(|(f, &b)| *f = b);
            return Err(DecodeError::BadMagic { found });
        }
        return Err(truncated_header);
    }
    let magic: [u8; 2] = header.array().map_err(|_| truncated_header)?;
    if magic != MAGIC {
        return Err(DecodeError::BadMagic { found: magic });
    }
    let version = header.u8().map_err(|_| truncated_header)?;
    if version != FORMAT_VERSION {
        return Err(DecodeError::UnsupportedVersion { version });
    }
    let kind = header.u8().map_err(|_| truncated_header)?;
    let sequence = header.u32().map_err(|_| truncated_header)?;
    let sender = NodeId(header.u16().map_err(|_| truncated_header)?);
    let payload_len = header.u32().map_err(|_| truncated_header)? as usize;
    if payload_len > MAX_PAYLOAD_LEN {
        return Err(DecodeError::LengthMismatch {
            what: "payload length exceeds MAX_PAYLOAD_LEN",
        });
    }
    let packet_len = HEADER_LEN + payload_len + TRAILER_LEN;
    if bytes.len() < packet_len {
        return Err(DecodeError::Truncated {
            have: bytes.len(),
            need: packet_len,
        });
    }
    if bytes.len() > packet_len {
        return Err(DecodeError::LengthMismatch {
            what: "bytes after the checksum",
        });
    }
    let (covered, trailer) = bytes.split_at(HEADER_LEN + payload_len);
    let carried = u32::from_le_bytes(trailer.try_into().map_err(|_| truncated_header)?);
    let mut crc = Crc32::new();
    crc.update(covered);
    let computed = crc.finish();
    if computed != carried {
        return Err(DecodeError::BadChecksum { computed, carried });
    }
    let kind = MessageKind::from_byte(kind).ok_or(DecodeError::UnknownKind { kind })?;
    let payload = covered.get(HEADER_LEN..).unwrap_or_default();
    let mut reader = Reader::new(payload);
    let message = Message::read_payload(kind, &mut reader)?;
    if !reader.is_empty() {
        return Err(DecodeError::LengthMismatch {
            what: "payload longer than its fields",
        });
    }
    message.validate()?;
    Ok(Envelope {
        sequence,
        sender,
        message,
    })
}

/// The error of a payload that ends before its fields do.
const SHORT_PAYLOAD: DecodeError = DecodeError::LengthMismatch {
    what: "payload shorter than its fields",
};

/// Reads a payload's fields front to back; every read checks the bytes left.
#[derive(Debug)]
pub(crate) struct Reader<'a> {
    bytes: &'a [u8],
}

impl<'a> Reader<'a> {
    pub(crate) fn new(bytes: &'a [u8]) -> Reader<'a> {
        Reader { bytes }
    }

    pub(crate) fn is_empty(&self) -> bool {
        self.bytes.is_empty()
    }

    pub(crate) fn remaining(&self) -> usize {
        self.bytes.len()
    }

    pub(crate) fn take(&mut self, n: usize) -> Result<&'a [u8], DecodeError> {
        if n > self.bytes.len() {
            return Err(SHORT_PAYLOAD);
        }
        let (head, tail) = self.bytes.split_at(n);
        self.bytes = tail;
        Ok(head)
    }

    pub(crate) fn array<const N: usize>(&mut self) -> Result<[u8; N], DecodeError> {
        self.take(N)?.try_into().map_err(|_| SHORT_PAYLOAD)
    }

    pub(crate) fn u8(&mut self) -> Result<u8, DecodeError> {
        Ok(u8::from_le_bytes(self.array()?))
    }

    pub(crate) fn u16(&mut self) -> Result<u16, DecodeError> {
        Ok(u16::from_le_bytes(self.array()?))
    }

    pub(crate) fn u32(&mut self) -> Result<u32, DecodeError> {
        Ok(u32::from_le_bytes(self.array()?))
    }

    pub(crate) fn u64(&mut self) -> Result<u64, DecodeError> {
        Ok(u64::from_le_bytes(self.array()?))
    }

    /// A real; its range is checked by the message's `validate`.
    pub(crate) fn f64(&mut self) -> Result<f64, DecodeError> {
        Ok(f64::from_le_bytes(self.array()?))
    }

    pub(crate) fn f64s<const N: usize>(&mut self) -> Result<[f64; N], DecodeError> {
        let mut xs = [0.0; N];
        for x in &mut xs {
            *x = self.f64()?;
        }
        Ok(xs)
    }

    /// A presence byte: 0 is `false`, 1 is `true`, anything else invalid.
    pub(crate) fn flag(&mut self, field: &'static str) -> Result<bool, DecodeError> {
        match self.u8()? {
            0 => Ok(false),
            1 => Ok(true),
            _ => Err(DecodeError::InvalidValue { field }),
        }
    }

    /// A list's `u16` count, checked against `max` and against the bytes left for elements of
    /// at least `min_element_len` bytes, so the caller may reserve it.
    pub(crate) fn count(
        &mut self,
        field: &'static str,
        max: usize,
        min_element_len: usize,
    ) -> Result<usize, DecodeError> {
        let n = usize::from(self.u16()?);
        if n > max {
            return Err(DecodeError::InvalidValue { field });
        }
        if n.saturating_mul(min_element_len) > self.remaining() {
            return Err(SHORT_PAYLOAD);
        }
        Ok(n)
    }

    /// A string: `u8` byte count then UTF-8 (at most 255 bytes by construction).
    pub(crate) fn text(&mut self, field: &'static str) -> Result<String, DecodeError> {
        let n = usize::from(self.u8()?);
        let bytes = self.take(n)?;
        std::str::from_utf8(bytes)
            .map(str::to_owned)
            .map_err(|_| DecodeError::InvalidValue { field })
    }
}

/// Appends a payload's fields.
#[derive(Debug)]
pub(crate) struct Writer<'a> {
    out: &'a mut Vec<u8>,
}

impl Writer<'_> {
    pub(crate) fn u8(&mut self, x: u8) {
        self.out.push(x);
    }

    pub(crate) fn u16(&mut self, x: u16) {
        self.out.extend_from_slice(&x.to_le_bytes());
    }

    pub(crate) fn u32(&mut self, x: u32) {
        self.out.extend_from_slice(&x.to_le_bytes());
    }

    pub(crate) fn u64(&mut self, x: u64) {
        self.out.extend_from_slice(&x.to_le_bytes());
    }

    pub(crate) fn f64(&mut self, x: f64) {
        self.out.extend_from_slice(&x.to_le_bytes());
    }

    pub(crate) fn f64s(&mut self, xs: &[f64]) {
        for &x in xs {
            self.f64(x);
        }
    }

    pub(crate) fn flag(&mut self, b: bool) {
        self.u8(u8::from(b));
    }

    /// A list's count; the caller has validated it against the list's cap (< 65536).
    pub(crate) fn count(&mut self, n: usize) {
        self.u16(n.min(usize::from(u16::MAX)) as u16);
    }

    /// A string; the caller has validated its length (< 256 bytes).
    pub(crate) fn text(&mut self, s: &str) {
        let bytes = s.as_bytes();
        let n = bytes.len().min(255);
        self.u8(n as u8);
        self.out
            .extend_from_slice(bytes.get(..n).unwrap_or_default());
    }
}

/// How a message type goes on the wire. Implemented by every message and by the structs and
/// enums inside them.
pub(crate) trait Wire: Sized {
    /// Appends the fields.
    fn write(&self, w: &mut Writer<'_>);
    /// Reads the fields (ranges are checked afterwards by `validate`; enum bytes here).
    fn read(r: &mut Reader<'_>) -> Result<Self, DecodeError>;
}
