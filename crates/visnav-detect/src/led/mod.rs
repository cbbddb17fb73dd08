//! LED and IR-blob detection (issue 4): where in an image the marker's LEDs are, to a small
//! fraction of a pixel.
//!
//! - [`LedDetector::detect_differential`]: the lander mission (Micro-RoSA-2). The marker board
//!   blinks the rover's three LEDs; the difference of an LEDs-on and an LEDs-off image leaves
//!   only the LEDs, whatever the scene (glints and bright rocks are in both frames and cancel).
//! - [`LedDetector::detect_ir`]: the dock mission (AUDASS). A camera behind an IR-pass filter
//!   sees three IR LEDs as the only bright spots of a single image.
//! - [`blink`]: telling LEDs apart by their on/off codes over a few frames (blob tracks across
//!   the frames, glints, merged and missing LEDs): [`blink::BlinkCodeSet`], [`blink::identify`].
//!
//! Both threshold at a level chosen from the image's histogram so that about the marker's
//! expected pixel count lies above it (never below a floor, so noise alone gives nothing),
//! label 8-connected regions, reject regions whose box is too small, too big or elongated (a
//! streak) and regions whose weighted second moments are not round (two spots merged, in any
//! direction), and report each remaining region's weighted centroid over its box enlarged by a
//! margin, in OpenCV's pixel convention (the centre of the top-left pixel is `(0, 0)`). Pixels
//! of a neighbouring region inside the margin are left out and the blob is flagged
//! [`LedBlob::crowded`]; the neighbours' tails below the threshold, which the margin takes in
//! too, are modelled as Gaussians of their signal and spread and subtracted (deblending). A
//! not-round region with two peaks and a saddle is split into two blobs by a two-spot fit
//! (within 0.13 px at 3 m, 0.30 px at 8 m); every not-round region is also reported whole in
//! [`Detections::merged`] with its intensity-weighted mean (within 0.023 px of its spots'
//! mean), for the lander's merged-LED fit. See [`detector`] for the algorithm and why it is
//! sparse.
//!
//! # Accuracy and speed (measured, `tests/led_sim.rs`, `tools/peer/peer_led.py`)
//! - Lander, rover 3 to 8 m, both cameras: centroid error RMS 0.017 px, max 0.05 px
//!   noise-free; RMS 0.030 px, max 0.064 px with the noisy sensor model.
//! - Dock, IR, noisy: every LED within 0.02 px.
//! - A 480x640 on/off pair: about 15 to 30 us on one core (OpenCV's absdiff + threshold +
//!   connectedComponentsWithStats: about 1.4 ms), because only the chunks that reach the
//!   floor are looked at twice.
//!
//! # Principal types
//! - [`Config`]: the settings, with [`Default`] and a validating [`Config::new`].
//! - [`LedDetector`]: owns every buffer; call it every frame without allocation.
//! - [`Detections`]: the frame's [`LedBlob`]s, its [`RejectedRegion`]s and [`Diagnostics`].
//! - [`LedError`]: every fallible call returns it; nothing here panics on any input.
//!
//! # Example
//! ```
//! use visnav_detect::led::{Config, LedDetector};
//! use visnav_image::Image;
//!
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! let mut detector = LedDetector::new(Config::default())?;
//! let off = Image::from_vec(32, 32, 1, vec![10u8; 32 * 32])?;
//! let mut on = off.clone();
//! for i in [5 * 32 + 7, 5 * 32 + 8, 6 * 32 + 7, 6 * 32 + 8] {
//!     on.as_mut_slice()[i] = 250; // a 2x2 spot
//! }
//! let found = detector.detect_differential(&on.view(), &off.view())?;
//! assert_eq!(found.blobs.len(), 1);
//! assert_eq!(found.blobs[0].centroid_px, [7.5, 5.5]);
//! assert_eq!(found.diagnostics.threshold, 24); // the floor: few pixels are lit
//! // Mismatched sizes are an error, not a panic.
//! let small = Image::from_vec(16, 16, 1, vec![0u8; 256])?;
//! assert!(detector.detect_differential(&on.view(), &small.view()).is_err());
//! # Ok(())
//! # }
//! ```

pub mod blink;
mod blob;
mod config;
pub mod detector;
mod error;

pub use blob::{
    BoundingBox, Detections, Diagnostics, LedBlob, MergedBlob, RejectReason, RejectedRegion,
};
pub use config::{Config, Weighting};
pub use detector::LedDetector;
pub use error::LedError;
