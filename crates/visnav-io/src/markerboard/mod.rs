//! The Micro-RoSA-2 marker board: the rover's LEDs, switched and dimmed over RS232.
//!
//! The lander's stereo head localises the rover by its three LED markers (back, middle, front;
//! each with an outer and an inner LED). The marker board on the rover switches them, one byte
//! per command at 2400 baud 8N1.
//!
//! - [`protocol`]: the command bytes ([`Command`], [`Pattern`], [`Brightness`], [`encode`],
//!   [`decode`]) and the LED state [`BoardState`], with the command table and bit order.
//! - [`Pattern::on_ring`]: the pattern that lights given LEDs on one ring, what a blink code
//!   set's frame is on the board (`Pattern::on_ring(ring, codes.lit(frame))` with
//!   `visnav_detect::led::blink::BlinkCodeSet`).
//! - With the `serial` feature (on by default): the driver `MarkerBoard` on the `serialport`
//!   crate, and `MarkerBoardEmulator`, the board's firmware on a pseudo-terminal for tests and
//!   for the simulator (unix only).
//!
//! Everything but the driver and the emulator is pure logic and builds without the feature. What
//! to do with the LEDs lives with the algorithms: the brightness law and loop in
//! `visnav_control::brightness` (levels as `u8`; [`Brightness::new`] makes a command's level),
//! identifying LEDs by their blink codes in `visnav_detect::led::blink`.
//!
//! ```
//! use visnav_io::markerboard::{Command, Brightness, decode, encode};
//! let byte = encode(Command::SetOuterBrightness(Brightness::new(40)?));
//! assert_eq!(byte, 0b1110_1000);
//! assert_eq!(decode(byte)?, Command::SetOuterBrightness(Brightness::new(40)?));
//! assert!(decode(0b0100_0000).is_err());
//! # Ok::<(), visnav_io::markerboard::MarkerBoardError>(())
//! ```

#[cfg(feature = "serial")]
mod driver;
#[cfg(all(feature = "serial", unix))]
mod emulator;
mod error;
pub mod protocol;

#[cfg(feature = "serial")]
pub use driver::{BAUD_RATE, LineSettings, MarkerBoard, MarkerBoardConfig, NAK};
#[cfg(all(feature = "serial", unix))]
pub use emulator::{BoardStateReader, EmulatorStats, MarkerBoardEmulator};
pub use error::MarkerBoardError;
pub use protocol::{
    BoardState, Brightness, Command, MAX_BRIGHTNESS, MarkerPosition, Pattern, Ring, decode, encode,
    is_command_byte,
};
