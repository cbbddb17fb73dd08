//! The Micro-RoSA-2 marker board's command bytes.
//!
//! The board listens on RS232 at 2400 baud, 8 data bits, no parity, 1 stop bit (8N1). Every
//! command is one byte; the two most significant bits say what it is:
//!
//! | byte         | meaning                                                        |
//! |--------------|----------------------------------------------------------------|
//! | `00 O1 O2 O3 I1 I2 I3` | set the pattern: which outer (`O`) and inner (`I`) LEDs are lit |
//! | `01xx xxxx`  | not a command (decoding it is [`MarkerBoardError::InvalidCommandByte`]) |
//! | `10bb bbbb`  | inner LED brightness `b` = 0..63                               |
//! | `11bb bbbb`  | outer LED brightness `b` = 0..63                               |
//!
//! Pattern bit order, MSB first of the low six bits: bit 5 = O1, bit 4 = O2, bit 3 = O3,
//! bit 2 = I1, bit 1 = I2, bit 0 = I3, where position 1, 2, 3 is the rover's back, middle and
//! front marker ([`MarkerPosition`]). Each marker position carries an outer and an inner LED
//! ([`Ring`]); the inner and outer LEDs each share one brightness.

use super::MarkerBoardError;

/// The most a brightness command can carry (six bits).
pub const MAX_BRIGHTNESS: u8 = 63;

/// One of the rover's three marker positions, in the order of the pattern bits.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum MarkerPosition {
    /// Position 1: the back marker (the constellation's `B`, see `visnav_sim`'s `LedPlate`).
    Back,
    /// Position 2: the middle marker.
    Middle,
    /// Position 3: the front marker.
    Front,
}

impl MarkerPosition {
    /// The three positions in bit order (1, 2, 3).
    pub const ALL: [MarkerPosition; 3] = [
        MarkerPosition::Back,
        MarkerPosition::Middle,
        MarkerPosition::Front,
    ];

    /// The position's index 0..3 (position number minus one).
    pub fn index(self) -> usize {
        match self {
            MarkerPosition::Back => 0,
            MarkerPosition::Middle => 1,
            MarkerPosition::Front => 2,
        }
    }

    /// The position with index 0..3, or `None`.
    pub fn from_index(index: usize) -> Option<MarkerPosition> {
        MarkerPosition::ALL.get(index).copied()
    }
}

/// Which of a marker position's two LEDs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Ring {
    /// The outer LED (pattern bits 5..3, brightness command `11xxxxxx`).
    Outer,
    /// The inner LED (pattern bits 2..0, brightness command `10xxxxxx`).
    Inner,
}

/// Which of the six LEDs are lit: the low six bits of a `00xxxxxx` command, `O1 O2 O3 I1 I2 I3`
/// MSB first.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct Pattern(u8);

impl Pattern {
    /// All six LEDs off.
    pub const OFF: Pattern = Pattern(0);
    /// All six LEDs lit.
    pub const ALL_ON: Pattern = Pattern(0b11_1111);

    /// A pattern from its six bits (`O1 O2 O3 I1 I2 I3`, MSB first); bits above bit 5 are an
    /// error.
    pub fn from_bits(bits: u8) -> Result<Pattern, MarkerBoardError> {
        if bits > 0b11_1111 {
            return Err(MarkerBoardError::PatternOutOfRange { bits });
        }
        Ok(Pattern(bits))
    }

    /// The six bits, `O1 O2 O3 I1 I2 I3` MSB first.
    pub fn bits(self) -> u8 {
        self.0
    }

    /// The bit mask of one LED.
    fn mask(position: MarkerPosition, ring: Ring) -> u8 {
        let shift = match ring {
            Ring::Outer => 5 - position.index(),
            Ring::Inner => 2 - position.index(),
        };
        1 << shift
    }

    /// Whether the LED at `position` on `ring` is lit.
    pub fn is_lit(self, position: MarkerPosition, ring: Ring) -> bool {
        self.0 & Pattern::mask(position, ring) != 0
    }

    /// This pattern with one LED switched on or off.
    #[must_use]
    pub fn with(self, position: MarkerPosition, ring: Ring, lit: bool) -> Pattern {
        let mask = Pattern::mask(position, ring);
        Pattern(if lit { self.0 | mask } else { self.0 & !mask })
    }

    /// The pattern that lights, on `ring`, exactly the positions in `lit` (indexed by
    /// [`MarkerPosition::index`]) and nothing on the other ring.
    ///
    /// A blink code set's frame `k` on the board is
    /// `Pattern::on_ring(ring, codes.lit(k))` (`visnav_detect::led::blink::BlinkCodeSet::lit`).
    pub fn on_ring(ring: Ring, lit: [bool; 3]) -> Pattern {
        MarkerPosition::ALL
            .iter()
            .zip(lit)
            .fold(Pattern::OFF, |p, (&pos, on)| p.with(pos, ring, on))
    }
}

/// A brightness level 0..63 (the board's six-bit scale; 0 is dark, 63 the brightest).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Default)]
pub struct Brightness(u8);

impl Brightness {
    /// Full brightness, 63.
    pub const MAX: Brightness = Brightness(MAX_BRIGHTNESS);
    /// Dark, 0.
    pub const ZERO: Brightness = Brightness(0);

    /// A brightness 0..63; larger values are an error.
    pub fn new(level: u8) -> Result<Brightness, MarkerBoardError> {
        if level > MAX_BRIGHTNESS {
            return Err(MarkerBoardError::BrightnessOutOfRange { level });
        }
        Ok(Brightness(level))
    }

    /// A brightness clamped to 0..63.
    pub fn saturating(level: u8) -> Brightness {
        Brightness(level.min(MAX_BRIGHTNESS))
    }

    /// The level 0..63.
    pub fn level(self) -> u8 {
        self.0
    }
}

/// One marker board command.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Command {
    /// `00xxxxxx`: light the LEDs of the pattern, switch the others off.
    SetPattern(Pattern),
    /// `10xxxxxx`: the inner LEDs' brightness.
    SetInnerBrightness(Brightness),
    /// `11xxxxxx`: the outer LEDs' brightness.
    SetOuterBrightness(Brightness),
}

impl Command {
    /// The brightness command for `ring`.
    pub fn set_brightness(ring: Ring, brightness: Brightness) -> Command {
        match ring {
            Ring::Inner => Command::SetInnerBrightness(brightness),
            Ring::Outer => Command::SetOuterBrightness(brightness),
        }
    }
}

/// The byte that carries `command`.
pub fn encode(command: Command) -> u8 {
    match command {
        Command::SetPattern(p) => p.bits(),
        Command::SetInnerBrightness(b) => 0b1000_0000 | b.level(),
        Command::SetOuterBrightness(b) => 0b1100_0000 | b.level(),
    }
}

/// The command a byte carries; `01xxxxxx` is not a command.
pub fn decode(byte: u8) -> Result<Command, MarkerBoardError> {
    let payload = byte & 0b0011_1111;
    match byte >> 6 {
        0b00 => Ok(Command::SetPattern(Pattern(payload))),
        0b10 => Ok(Command::SetInnerBrightness(Brightness(payload))),
        0b11 => Ok(Command::SetOuterBrightness(Brightness(payload))),
        _ => Err(MarkerBoardError::InvalidCommandByte { byte }),
    }
}

/// Whether `byte` is a command byte (anything but `01xxxxxx`).
pub fn is_command_byte(byte: u8) -> bool {
    byte >> 6 != 0b01
}

/// The board's LED state: what the last commands set. A board powers up dark (pattern off,
/// both brightnesses 0).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct BoardState {
    /// Which LEDs are lit.
    pub pattern: Pattern,
    /// The inner LEDs' brightness.
    pub inner: Brightness,
    /// The outer LEDs' brightness.
    pub outer: Brightness,
}

impl BoardState {
    /// The state after `command`.
    #[must_use]
    pub fn apply(self, command: Command) -> BoardState {
        match command {
            Command::SetPattern(pattern) => BoardState { pattern, ..self },
            Command::SetInnerBrightness(inner) => BoardState { inner, ..self },
            Command::SetOuterBrightness(outer) => BoardState { outer, ..self },
        }
    }

    /// The brightness of one LED as the simulator's LEDs want it, 0..1: the ring's brightness
    /// divided by 63 when the pattern lights it, else 0.
    pub fn led_level(&self, position: MarkerPosition, ring: Ring) -> f64 {
        if !self.pattern.is_lit(position, ring) {
            return 0.0;
        }
        let b = match ring {
            Ring::Inner => self.inner,
            Ring::Outer => self.outer,
        };
        f64::from(b.level()) / f64::from(MAX_BRIGHTNESS)
    }

    /// The commands that bring a dark board to this state (pattern last, so no LED flashes at
    /// a stale brightness).
    pub fn commands(&self) -> [Command; 3] {
        [
            Command::SetInnerBrightness(self.inner),
            Command::SetOuterBrightness(self.outer),
            Command::SetPattern(self.pattern),
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_byte_decodes_or_errors_and_round_trips() {
        let mut commands = 0;
        for byte in 0..=255u8 {
            match decode(byte) {
                Ok(command) => {
                    commands += 1;
                    assert!(is_command_byte(byte));
                    assert_eq!(encode(command), byte, "byte {byte:#010b}");
                }
                Err(e) => {
                    assert_eq!(byte >> 6, 0b01);
                    assert!(!is_command_byte(byte));
                    assert!(
                        matches!(e, MarkerBoardError::InvalidCommandByte { byte: b } if b == byte)
                    );
                }
            }
        }
        assert_eq!(commands, 192);
    }

    #[test]
    fn every_command_encodes_and_decodes() {
        for level in 0..=MAX_BRIGHTNESS {
            let b = Brightness::new(level).unwrap();
            for c in [
                Command::SetPattern(Pattern::from_bits(level).unwrap()),
                Command::SetInnerBrightness(b),
                Command::SetOuterBrightness(b),
            ] {
                assert_eq!(decode(encode(c)).unwrap(), c);
            }
        }
        assert_eq!(encode(Command::SetInnerBrightness(Brightness::MAX)), 0xBF);
        assert_eq!(encode(Command::SetOuterBrightness(Brightness::ZERO)), 0xC0);
    }

    #[test]
    fn out_of_range_values_are_errors() {
        for v in 64..=255u8 {
            assert!(Brightness::new(v).is_err());
            assert!(Pattern::from_bits(v).is_err());
            assert_eq!(Brightness::saturating(v), Brightness::MAX);
        }
    }

    #[test]
    fn pattern_bit_order_is_o1_o2_o3_i1_i2_i3_msb_first() {
        use MarkerPosition::*;
        let p = |pos, ring| Pattern::OFF.with(pos, ring, true).bits();
        assert_eq!(p(Back, Ring::Outer), 0b10_0000);
        assert_eq!(p(Middle, Ring::Outer), 0b01_0000);
        assert_eq!(p(Front, Ring::Outer), 0b00_1000);
        assert_eq!(p(Back, Ring::Inner), 0b00_0100);
        assert_eq!(p(Middle, Ring::Inner), 0b00_0010);
        assert_eq!(p(Front, Ring::Inner), 0b00_0001);
        let q = Pattern::on_ring(Ring::Inner, [true, false, true]);
        assert_eq!(q.bits(), 0b00_0101);
        assert!(q.is_lit(Back, Ring::Inner) && !q.is_lit(Middle, Ring::Inner));
        assert_eq!(q.with(Back, Ring::Inner, false).bits(), 0b00_0001);
    }

    #[test]
    fn state_applies_commands_and_reports_led_levels() {
        let target = BoardState {
            pattern: Pattern::from_bits(0b10_0001).unwrap(),
            inner: Brightness::new(21).unwrap(),
            outer: Brightness::MAX,
        };
        let s = target
            .commands()
            .iter()
            .fold(BoardState::default(), |s, &c| s.apply(c));
        assert_eq!(s, target);
        assert_eq!(s.led_level(MarkerPosition::Back, Ring::Outer), 1.0);
        assert_eq!(s.led_level(MarkerPosition::Back, Ring::Inner), 0.0);
        assert!((s.led_level(MarkerPosition::Front, Ring::Inner) - 21.0 / 63.0).abs() < 1e-12);
    }
}
