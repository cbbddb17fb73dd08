//! The marker board's error type.

/// What went wrong talking to the marker board or using its protocol.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum MarkerBoardError {
    /// A `01xxxxxx` byte: not a command.
    #[error("byte {byte:#04x} ({byte:#010b}) is not a marker board command (01xxxxxx)")]
    InvalidCommandByte {
        /// The byte.
        byte: u8,
    },
    /// A brightness above 63.
    #[error("brightness {level} is out of range 0..=63")]
    BrightnessOutOfRange {
        /// The level asked for.
        level: u8,
    },
    /// A pattern with bits above bit 5.
    #[error("pattern {bits:#010b} has bits above the six LED bits")]
    PatternOutOfRange {
        /// The bits asked for.
        bits: u8,
    },
    /// A configuration value that cannot work.
    #[error("invalid marker board configuration: {reason}")]
    InvalidConfig {
        /// What is wrong.
        reason: String,
    },
    /// The serial port could not be opened (missing device, no permission, in use).
    #[error("cannot open marker board port {path}: {reason}")]
    Open {
        /// The port's path.
        path: String,
        /// The operating system's or the serial library's reason.
        reason: String,
    },
    /// The port opened but would not take 2400 baud 8N1 or the timeouts.
    #[error("cannot configure marker board port {path} for 2400 8N1: {reason}")]
    Configure {
        /// The port's path.
        path: String,
        /// Why.
        reason: String,
    },
    /// Writing a command failed.
    #[error("writing command byte {byte:#04x} to {path} failed: {source}")]
    Write {
        /// The port's path.
        path: String,
        /// The command byte.
        byte: u8,
        /// The I/O error.
        source: std::io::Error,
    },
    /// Reading an acknowledgement failed (other than by timing out).
    #[error("reading the acknowledgement of {sent:#04x} from {path} failed: {source}")]
    Read {
        /// The port's path.
        path: String,
        /// The command byte that was being acknowledged.
        sent: u8,
        /// The I/O error.
        source: std::io::Error,
    },
    /// Discarding or draining unread input failed.
    #[error("discarding unread input from {path} failed: {source}")]
    Drain {
        /// The port's path.
        path: String,
        /// The I/O error.
        source: std::io::Error,
    },
    /// No acknowledgement came within the timeout: the board is silent, missing, write-only, or
    /// the byte was lost.
    #[error(
        "no acknowledgement of command byte {sent:#04x} from {path} within {timeout_ms} ms (board missing, silent or byte lost)"
    )]
    AckTimeout {
        /// The port's path.
        path: String,
        /// The command byte sent.
        sent: u8,
        /// The acknowledgement timeout, milliseconds.
        timeout_ms: u64,
    },
    /// The board answered a command with its NAK byte: it received something that is not a
    /// command (the byte was corrupted on the line).
    #[error(
        "the board rejected command byte {sent:#04x} (NAK): the byte was corrupted on the line"
    )]
    Rejected {
        /// The command byte sent.
        sent: u8,
    },
    /// The board answered with a byte that is neither the echo nor the NAK.
    #[error(
        "unexpected byte {received:#04x} in reply to command byte {sent:#04x} (line noise or a different device)"
    )]
    UnexpectedByte {
        /// The command byte sent.
        sent: u8,
        /// The byte received.
        received: u8,
    },
    /// The emulator's pseudo-terminal or thread could not be set up.
    #[error("cannot start the marker board emulator: {reason}")]
    Emulator {
        /// Why.
        reason: String,
    },
}
