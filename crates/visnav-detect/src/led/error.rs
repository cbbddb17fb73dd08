//! The LED module's error type.

/// Everything that can go wrong in [`crate::led`].
///
/// Sizes are `(width, height)` in pixels.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum LedError {
    /// The on and off images of a differential pair differ in size.
    #[error("on image is {on:?} (width, height) but off image is {off:?}")]
    SizeMismatch {
        /// Size of the LEDs-on image.
        on: (u32, u32),
        /// Size of the LEDs-off image.
        off: (u32, u32),
    },
    /// An image has no pixels.
    #[error("image is empty ({width}x{height})")]
    EmptyImage {
        /// Width, pixels.
        width: u32,
        /// Height, pixels.
        height: u32,
    },
    /// The detector works on grey (single-channel) images only.
    #[error("expected a grey image (1 channel), got {channels} channels")]
    NotGrey {
        /// The image's channel count.
        channels: u32,
    },
    /// The image has more pixels than the detector's 32-bit pixel indices can address.
    #[error("image {width}x{height} is too large (at most 2^31 pixels)")]
    TooLarge {
        /// Width, pixels.
        width: u32,
        /// Height, pixels.
        height: u32,
    },
    /// A configuration field is out of range.
    #[error("invalid config: {field} = {value}: {why}")]
    InvalidConfig {
        /// The field's name.
        field: &'static str,
        /// Its value (as a float for reporting).
        value: f64,
        /// What it must be.
        why: &'static str,
    },
    /// A blink code set over fewer than 2 or more than `max` frames.
    #[error("a blink code set needs 2..={max} frames, not {frames}")]
    BlinkFrameCount {
        /// The frames asked for.
        frames: usize,
        /// The most frames a code set may use.
        max: usize,
    },
    /// A blink code set with no code.
    #[error("a blink code set needs at least one code")]
    NoBlinkCodes,
    /// A blink code that is all-off, all-on, or has bits beyond the code set's frames.
    #[error("blink code {code:#b} must be non-zero, not all-on and fit {frames} frames")]
    InvalidBlinkCode {
        /// The code.
        code: u16,
        /// The code set's frame count.
        frames: usize,
    },
    /// A blink code given for two LEDs.
    #[error("blink code {code:#b} is used twice")]
    DuplicateBlinkCode {
        /// The code.
        code: u16,
    },
    /// More LEDs than any code set of at most `max_frames` frames has codes for.
    #[error("no blink code set of at most {max_frames} frames has {leds} codes")]
    TooManyBlinkLeds {
        /// The LEDs asked for.
        leds: usize,
        /// The most frames a code set may use.
        max_frames: usize,
    },
    /// Blink identification was given a different number of frames than its code set uses.
    #[error("blink identification needs {expected} frames, got {got}")]
    BlinkFrameMismatch {
        /// The code set's frame count.
        expected: usize,
        /// The frames given.
        got: usize,
    },
    /// A blob centroid with a NaN or infinite coordinate.
    #[error("blob {index} of frame {frame} has a non-finite centroid")]
    NonFiniteCentroid {
        /// The frame.
        frame: usize,
        /// The blob's index in the frame.
        index: usize,
    },
}
