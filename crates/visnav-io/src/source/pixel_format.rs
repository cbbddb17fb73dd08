//! Camera pixel formats and the one conversion to grey that cameras and files share.
//!
//! A V4L2 buffer is rows of `stride_bytes` bytes (V4L2's `bytesperline`), each starting with
//! `width` pixels in the format's layout, or one compressed JPEG image for MJPEG:
//!
//! | format | V4L2 fourcc | layout | grey |
//! |---|---|---|---|
//! | [`PixelFormat::Grey`] | `GREY` | 1 byte a pixel | copied |
//! | [`PixelFormat::Yuyv`] | `YUYV` | `Y0 U Y1 V` for two pixels | the Y bytes (BT.601 luma, as the sensor gave it) |
//! | [`PixelFormat::Rgb24`] | `RGB3` | `R G B` | OpenCV's `COLOR_RGB2GRAY`, bit-exact ([`visnav_image::gray_from_rgb`]) |
//! | [`PixelFormat::Bgr24`] | `BGR3` | `B G R` | OpenCV's `COLOR_BGR2GRAY`, bit-exact ([`visnav_image::gray_from_bgr`]) |
//! | [`PixelFormat::Mjpeg`] | `MJPG` | a JPEG file (stride ignored) | decoded with the `image` crate, then as [`visnav_image::load_gray_u8`] does for a file |
//!
//! So a camera frame and the same image read from a file give the same grey image, bit for bit.
//! One difference on purpose: an MJPEG buffer without its end-of-image marker (a frame cut
//! short) is an error, where the decoder would fill the missing rows with grey.

use image::DynamicImage;
use visnav_image::{Image, ImageView, gray_from_bgr, gray_from_rgb};

use super::SourceError;

/// A camera pixel format, as V4L2 names it by a fourcc.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum PixelFormat {
    /// 8-bit grey (`GREY`).
    Grey,
    /// YUV 4:2:2 interleaved `Y0 U Y1 V` (`YUYV`).
    Yuyv,
    /// 8-bit RGB (`RGB3`).
    Rgb24,
    /// 8-bit BGR (`BGR3`).
    Bgr24,
    /// Motion JPEG: each buffer one JPEG image (`MJPG`).
    Mjpeg,
}

impl PixelFormat {
    /// Every format this crate converts.
    pub const ALL: [PixelFormat; 5] = [
        PixelFormat::Grey,
        PixelFormat::Yuyv,
        PixelFormat::Rgb24,
        PixelFormat::Bgr24,
        PixelFormat::Mjpeg,
    ];

    /// The V4L2 fourcc (`*b"YUYV"`).
    pub fn fourcc(self) -> [u8; 4] {
        match self {
            PixelFormat::Grey => *b"GREY",
            PixelFormat::Yuyv => *b"YUYV",
            PixelFormat::Rgb24 => *b"RGB3",
            PixelFormat::Bgr24 => *b"BGR3",
            PixelFormat::Mjpeg => *b"MJPG",
        }
    }

    /// The format of a V4L2 fourcc.
    ///
    /// # Errors
    /// [`SourceError::UnsupportedFormat`] for any other fourcc.
    pub fn from_fourcc(fourcc: [u8; 4]) -> Result<Self, SourceError> {
        Self::ALL
            .into_iter()
            .find(|f| f.fourcc() == fourcc)
            .ok_or(SourceError::UnsupportedFormat { fourcc })
    }

    /// Bytes per pixel of an uncompressed format; `None` for MJPEG.
    pub fn bytes_per_pixel(self) -> Option<usize> {
        match self {
            PixelFormat::Grey => Some(1),
            PixelFormat::Yuyv => Some(2),
            PixelFormat::Rgb24 | PixelFormat::Bgr24 => Some(3),
            PixelFormat::Mjpeg => None,
        }
    }
}

impl TryFrom<[u8; 4]> for PixelFormat {
    type Error = SourceError;

    fn try_from(fourcc: [u8; 4]) -> Result<Self, SourceError> {
        Self::from_fourcc(fourcc)
    }
}

impl From<PixelFormat> for [u8; 4] {
    fn from(format: PixelFormat) -> Self {
        format.fourcc()
    }
}

impl std::fmt::Display for PixelFormat {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&super::error::fourcc_text(&self.fourcc()))
    }
}

/// Converts one capture buffer to grey into `dst` (reshaped to `width x height`, 1 channel;
/// its allocation is reused from frame to frame).
///
/// `stride_bytes` is the distance between rows (V4L2's `bytesperline`; at least a row of
/// pixels); `bytes` may be longer than the layout needs (V4L2 buffers often are). For
/// [`PixelFormat::Mjpeg`] `bytes` is the JPEG image, `stride_bytes` is ignored, and the decoded
/// image must be `width x height`.
///
/// # Errors
/// [`SourceError::InvalidSize`] for a zero or unaddressable size,
/// [`SourceError::StrideTooSmall`], [`SourceError::BufferTooShort`] for a buffer that does not
/// hold the rows, [`SourceError::Mjpeg`] for a JPEG that does not decode and
/// [`SourceError::SizeMismatch`] for one of another size. Never panics, whatever the bytes.
pub fn gray_from_buffer(
    format: PixelFormat,
    width: u32,
    height: u32,
    stride_bytes: usize,
    bytes: &[u8],
    dst: &mut Image<u8>,
) -> Result<(), SourceError> {
    let invalid = || SourceError::InvalidSize { width, height };
    if width == 0 || height == 0 {
        return Err(invalid());
    }
    let Some(bytes_per_pixel) = format.bytes_per_pixel() else {
        return gray_from_jpeg(width, height, bytes, dst);
    };
    let row_bytes = (width as usize)
        .checked_mul(bytes_per_pixel)
        .ok_or_else(invalid)?;
    if stride_bytes < row_bytes {
        return Err(SourceError::StrideTooSmall {
            stride_bytes,
            row_bytes,
        });
    }
    let expected = (height as usize - 1)
        .checked_mul(stride_bytes)
        .and_then(|n| n.checked_add(row_bytes))
        .ok_or_else(invalid)?;
    if bytes.len() < expected {
        return Err(SourceError::BufferTooShort {
            expected,
            found: bytes.len(),
        });
    }
    dst.reshape(width, height, 1).map_err(|_| invalid())?;
    let src_rows = bytes.chunks(stride_bytes);
    let dst_rows = dst.as_mut_slice().chunks_exact_mut(width as usize);
    match format {
        PixelFormat::Grey => {
            for (src, out) in src_rows.zip(dst_rows) {
                // Every row holds `row_bytes` (checked above), so the zip copies whole rows.
                for (o, &s) in out.iter_mut().zip(src) {
                    *o = s;
                }
            }
        }
        PixelFormat::Yuyv => {
            for (src, out) in src_rows.zip(dst_rows) {
                for (o, pair) in out.iter_mut().zip(src.chunks_exact(2)) {
                    *o = pair[0];
                }
            }
        }
        PixelFormat::Rgb24 | PixelFormat::Bgr24 => {
            let view =
                ImageView::with_stride(bytes, width, height, 3, stride_bytes).map_err(|_| {
                    SourceError::BufferTooShort {
                        expected,
                        found: bytes.len(),
                    }
                })?;
            let result = if format == PixelFormat::Rgb24 {
                gray_from_rgb(&view, &mut dst.view_mut())
            } else {
                gray_from_bgr(&view, &mut dst.view_mut())
            };
            // Sizes and channels agree by construction; an error here is this code's bug,
            // reported rather than hidden.
            result.map_err(|_| invalid())?;
        }
        PixelFormat::Mjpeg => {}
    }
    Ok(())
}

fn gray_from_jpeg(
    width: u32,
    height: u32,
    bytes: &[u8],
    dst: &mut Image<u8>,
) -> Result<(), SourceError> {
    // The JPEG decoder fills a cut-short image with grey rather than failing; a camera frame
    // cut short (a USB transfer lost) must be an error, so the end-of-image marker must be
    // there. In entropy-coded data 0xFF is always followed by 0x00 or a restart marker, so
    // `FF D9` is the marker itself (drivers may pad after it).
    if !bytes.windows(2).rev().any(|w| w == [0xFF, 0xD9]) {
        return Err(SourceError::Mjpeg {
            reason: "no end-of-image marker (FF D9): the frame is cut short".into(),
        });
    }
    let decoded =
        image::load_from_memory_with_format(bytes, image::ImageFormat::Jpeg).map_err(|e| {
            SourceError::Mjpeg {
                reason: e.to_string(),
            }
        })?;
    let found = (decoded.width(), decoded.height());
    if found != (width, height) {
        return Err(SourceError::SizeMismatch {
            image: "MJPEG buffer".into(),
            expected: (width, height),
            found,
        });
    }
    let invalid = || SourceError::InvalidSize { width, height };
    // The same conversions as `visnav_image::load_gray_u8` for a JPEG file.
    match decoded {
        DynamicImage::ImageLuma8(grey) => {
            *dst = Image::from_vec(width, height, 1, grey.into_raw()).map_err(|_| invalid())?;
        }
        DynamicImage::ImageRgb8(rgb) => {
            let raw = rgb.into_raw();
            let view = ImageView::new(&raw, width, height, 3).map_err(|_| invalid())?;
            dst.reshape(width, height, 1).map_err(|_| invalid())?;
            gray_from_rgb(&view, &mut dst.view_mut()).map_err(|_| invalid())?;
        }
        other => {
            return Err(SourceError::Mjpeg {
                reason: format!("decoded to {:?}; expected 8-bit grey or RGB", other.color()),
            });
        }
    }
    Ok(())
}
