//! Visual target tracking for the `approach` mission: a rover follows a rock that ground
//! operators designated 10 m away until it stands 2 m from it, as the MER visual target
//! tracker does (Kim, Ansar, Steele, Steinke, "Performance analysis and validation of a stereo
//! vision system", IEEE SMC 2005; Nesnas et al., the CLARAty VTT): normalized
//! cross-correlation with template magnification, plus pyramidal affine Lucas-Kanade.
//!
//! # Principal types
//! - [`NccMatcher`] ([`ncc`]): zero-mean normalized cross-correlation of a template over a
//!   search window (OpenCV's `TM_CCOEFF_NORMED`), window statistics from integral images, a
//!   vectorised kernel, no allocation per call; [`NccPeak`] is the sub-pixel maximum with the
//!   second-best peak and the curvature that say how much to trust it.
//! - [`magnify`]: the template resampled about its centre by the range ratio
//!   ([`magnify_into`], size kept) or resized ([`resize_into`]), anti-aliased when it shrinks.
//! - [`LkTracker`] ([`lk`]): pyramidal inverse-compositional Lucas-Kanade (Baker and Matthews
//!   2004) for [`WarpKind::Translation`], [`WarpKind::TranslationScale`] and
//!   [`WarpKind::Affine`] warps; [`ncc_then_lk`] ([`combined`]) is the paper's combined
//!   configuration, NCC for the translation and then an affine Lucas-Kanade correction.
//! - [`TargetTracker`] ([`tracker`]): several designated targets followed through a sequence
//!   with any of the paper's configurations ([`Method`]), template updates, re-anchoring to the
//!   designation, and a [`TrackStatus::Lost`] verdict instead of following something else;
//!   [`TargetPrediction`] passes what a rover knows besides the image (range, the ground-plane
//!   homography's warp and motion from its pose, what the target is).
//! - [`keyframe`]: [`Method::NccGroundKeyframes`] ([`Method::APPROACH`]), ground targets
//!   followed from 10 m to 2 m with keyframes warped as the ground's image warps and each
//!   match re-anchored to the oldest keyframe that still matches; [`warp_about`] is its
//!   anisotropic resampler.
//! - [`eval`]: OTB-style evaluation (centre error, precision at 20 px, IoU, success plot and
//!   its area).
//! - [`TrackError`]: every fallible call returns it; nothing here panics on bad input.
//!
//! Pixel coordinates are OpenCV's (the centre of the top-left pixel is `(0, 0)`).
//!
//! # Accuracy and cost, measured
//! - NCC scores equal OpenCV 5.1's `matchTemplate(TM_CCOEFF_NORMED)` within 4.7e-6
//!   (`tests/parity.rs`); the sub-pixel peak is within 0.04 px on synthetic shifts.
//! - Lucas-Kanade recovers known translation, scale and affine warps within 0.01 to 0.03 px
//!   at the template's corners (`tests/synthetic.rs`).
//! - The simulated approach from 10 m to 2 m (5x growth) with stereo range: 0.10 px RMS, never
//!   lost; OTB Crossing and VOT bag (no range): precision at 20 px 0.817 and 0.954 for
//!   [`Method::BEST`], 0.808 and 0.724 for pure NCC (`tests/realdata.rs`). On these two
//!   sequences the pure Lucas-Kanade methods do as well or better (`LkTranslation` on
//!   Crossing 1.000, `LkAffine` on bag 1.000; `cargo run --release -p visnav-track --example
//!   eval_sequences`), and they follow the simulated approach without a range at 0.02 px RMS
//!   where [`Method::BEST`], whose Lucas-Kanade scale is damped, lags (3.3 px RMS). They are
//!   local searches, though: they cannot take a target up again once lost, and their only
//!   lost-target test is a ZNCC floor; `LkAffine` on Crossing and `LkTranslation` on bag
//!   show the other side (0.208 and 0.842).
//! - Time: see [`ncc`] and [`tracker`]; `BENCHMARKS.md` has the tables.
//!
//! # Example
//! ```
//! use visnav_image::{GaussianConfig, Image, gaussian_blur_u8};
//! use visnav_track::{Method, TargetSpec, TargetTracker, TrackStatus, TrackerConfig};
//!
//! # fn main() -> Result<(), Box<dyn std::error::Error>> {
//! // Blurred noise (it looks like rock texture), and the same scene moved by (3, 2) px.
//! let mut state = 12345u32;
//! let noise: Vec<u8> = (0..200 * 150)
//!     .map(|_| {
//!         state ^= state << 13;
//!         state ^= state >> 17;
//!         state ^= state << 5;
//!         (state >> 24) as u8
//!     })
//!     .collect();
//! let noise = Image::from_vec(200, 150, 1, noise)?;
//! let mut scene = Image::new(200, 150, 1)?;
//! gaussian_blur_u8(&noise.view(), &mut scene.view_mut(), GaussianConfig::new(7, 1.5)?)?;
//! let first = scene.view().roi(10, 10, 160, 120)?.to_image();
//! let second = scene.view().roi(7, 8, 160, 120)?.to_image();
//!
//! let mut tracker = TargetTracker::new(TrackerConfig::with_method(Method::BEST))?;
//! let target = TargetSpec { id: 7, xy: (80.0, 60.0), bbox: None };
//! tracker.designate(&first.view(), &[target], Some(10.0))?;
//! let states = tracker.track(&second.view(), Some(10.0))?;
//! assert_eq!(states[0].status, TrackStatus::Tracking);
//! let (x, y) = states[0].centre;
//! assert!((x - 83.0).abs() < 0.2 && (y - 62.0).abs() < 0.2);
//! # Ok(())
//! # }
//! ```
#![deny(missing_docs)]

pub mod combined;
pub mod error;
pub mod eval;
mod fft_corr;
pub mod keyframe;
pub mod lk;
pub mod magnify;
pub mod ncc;
pub mod tracker;

pub use crate::combined::{CombinedResult, ncc_then_lk};
pub use crate::error::{Result, TrackError};
pub use crate::eval::{
    BoxXywh, SequenceScore, SuccessPoint, iou, score_sequence, success_auc, success_plot,
};
pub use crate::lk::{LkConfig, LkResult, LkTracker, Warp, WarpKind};
pub use crate::magnify::{magnify_into, resample_about, resize_into, resized_size, warp_about};
pub use crate::ncc::{NccMatcher, NccPeak, find_peak, match_template_plain};
pub use crate::tracker::{
    Method, Search, Surface, TargetPrediction, TargetSpec, TargetState, TargetTracker, TrackStatus,
    TrackerConfig, UpdatePolicy,
};
