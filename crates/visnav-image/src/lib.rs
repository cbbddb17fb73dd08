//! Image buffers, file I/O and the low-level image operations of VisNav, each matching its
//! OpenCV counterpart so data and results move between the two without surprises.
//!
//! # Principal types
//! - [`Image<T>`]: an owned, tightly packed image of `u8`, `u16` or `f32` ([`Pixel`]) with 1
//!   (grey) or 3 (interleaved colour) channels.
//! - [`ImageView`] / [`ImageViewMut`]: borrowed images with a row stride; [`ImageView::roi`]
//!   and [`ImageViewMut::roi_mut`] give regions of interest without copying.
//! - [`GaussianBlur`], [`Pyramid`], [`IntegralImage`]: stateful operators that own their scratch
//!   buffers, so calling them every frame does not allocate.
//! - [`ImageError`]: every fallible call returns it; nothing in this crate panics on bad input.
//!
//! # Operations and their OpenCV parity (OpenCV 5.1, see `tests/parity.rs`)
//! | here | OpenCV | agreement |
//! |---|---|---|
//! | [`gray_from_rgb`], [`gray_from_bgr`] | `cvtColor(RGB2GRAY / BGR2GRAY)` | bit-identical |
//! | [`GaussianBlur::apply_u8`] | `GaussianBlur`, `BORDER_REFLECT_101` | within 1 grey level (bit-identical on every golden case) |
//! | [`GaussianBlur::apply_f32`] | `GaussianBlur` on `CV_32F` | 1e-5 (about 2e-7 measured) |
//! | [`pyr_down_u8`] / [`pyr_up_u8`] | `pyrDown` / `pyrUp` | bit-identical |
//! | [`IntegralImage`] | `integral`, `integral2` | exact |
//! | [`abs_diff`] | `absdiff` | exact |
//! | [`remap()`] | `remap`, `CV_32FC1` maps, `BORDER_CONSTANT` | nearest exact; bilinear within 1 grey level (bit-identical on the golden maps) |
//!
//! Pixel coordinates follow OpenCV: the centre of the top-left pixel is `(0, 0)`
//! ([`sample_bilinear`]).
//!
//! # Performance
//! Hot loops run over row slices, allocate nothing per pixel or per frame, and are written so
//! the compiler vectorises them with the baseline x86-64 instruction set (SSE2); building with
//! `RUSTFLAGS="-C target-cpu=native"` lets it use AVX2 as well. `tools/peer/peer_image.py`
//! times each operation against single-threaded OpenCV.
//!
//! # Example
//! ```
//! use visnav_image::{GaussianBlur, GaussianConfig, Image, Pyramid};
//!
//! # fn main() -> Result<(), visnav_image::ImageError> {
//! // A 64x48 grey test pattern.
//! let data: Vec<u8> = (0..64 * 48).map(|i| (i % 64 * 4) as u8).collect();
//! let frame = Image::from_vec(64, 48, 1, data)?;
//!
//! // Blur into a reusable output; the blur keeps its scratch buffers between frames.
//! let mut blur = GaussianBlur::new(GaussianConfig::new(5, 1.0)?)?;
//! let mut smooth = Image::new(64, 48, 1)?;
//! blur.apply_u8(&frame.view(), &mut smooth.view_mut())?;
//!
//! // A three-level pyramid: 64x48, 32x24, 16x12.
//! let mut pyramid = Pyramid::new();
//! pyramid.build(&smooth.view(), 3)?;
//! assert_eq!(pyramid.level(2).map(|l| l.size()), Some((16, 12)));
//!
//! // Mismatched sizes are an error, not a panic.
//! let mut wrong = Image::new(10, 10, 1)?;
//! assert!(blur.apply_u8(&frame.view(), &mut wrong.view_mut()).is_err());
//! # Ok(())
//! # }
//! ```
#![deny(missing_docs)]

pub mod absdiff;
pub mod border;
pub mod color;
pub mod error;
pub mod gaussian;
pub mod image;
pub mod integral;
pub mod io;
pub mod pixel;
pub mod pyramid;
pub mod remap;
pub mod sample;

pub use crate::absdiff::abs_diff;
pub use crate::border::Border;
pub use crate::color::{gray_from_bgr, gray_from_rgb};
pub use crate::error::{ImageError, Result};
pub use crate::gaussian::{
    GaussianBlur, GaussianConfig, gaussian_blur_f32, gaussian_blur_u8, gaussian_kernel,
};
pub use crate::image::{Image, ImageView, ImageViewMut};
pub use crate::integral::IntegralImage;
pub use crate::io::{
    decode_gray_u8, decode_u8, decode_u16, encode_png_u8, load_gray_u8, load_u8, load_u16, save_u8,
    save_u16,
};
pub use crate::pixel::Pixel;
pub use crate::pyramid::{Pyramid, PyramidScratch, pyr_down_size, pyr_down_u8, pyr_up_u8};
pub use crate::remap::{Interpolation, remap};
pub use crate::sample::sample_bilinear;
