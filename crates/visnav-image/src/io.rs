//! Loading and saving image files (PNG 8/16-bit, JPEG, PGM/PPM) through the `image` crate.
//!
//! The format is taken from the file's contents when loading and from the extension when
//! saving. Every error names the file. Alpha channels are dropped on load (grey+alpha becomes
//! grey, RGBA becomes RGB); colour images are RGB-ordered (unlike `cv2.imread`, which gives BGR).

use std::path::Path;

use image::DynamicImage;

use crate::color::gray_from_rgb;
use crate::error::{ImageError, Result};
use crate::image::{Image, ImageView};

fn map_image_error(path: &Path, err: image::ImageError, encoding: bool) -> ImageError {
    match err {
        // A decoder that runs out of bytes reports an I/O error; to the caller that is a
        // truncated (or empty) file, not a failing disk.
        image::ImageError::IoError(source)
            if !encoding && source.kind() == std::io::ErrorKind::UnexpectedEof =>
        {
            ImageError::Decode {
                path: path.to_path_buf(),
                reason: format!("file is truncated or empty ({source})"),
            }
        }
        image::ImageError::IoError(source) => ImageError::Io {
            path: path.to_path_buf(),
            source,
        },
        other if encoding => ImageError::Encode {
            path: path.to_path_buf(),
            reason: other.to_string(),
        },
        other => ImageError::Decode {
            path: path.to_path_buf(),
            reason: other.to_string(),
        },
    }
}

fn decode(path: &Path) -> Result<DynamicImage> {
    let bytes = std::fs::read(path).map_err(|source| ImageError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    decode_memory(&bytes, path)
}

fn decode_memory(bytes: &[u8], path: &Path) -> Result<DynamicImage> {
    if bytes.is_empty() {
        return Err(ImageError::Decode {
            path: path.to_path_buf(),
            reason: "file is empty".to_string(),
        });
    }
    let reader = image::ImageReader::new(std::io::Cursor::new(bytes))
        .with_guessed_format()
        .map_err(|source| ImageError::Io {
            path: path.to_path_buf(),
            source,
        })?;
    if reader.format().is_none() {
        return Err(ImageError::Decode {
            path: path.to_path_buf(),
            reason: "unrecognised or empty file (not PNG, JPEG or PNM)".to_string(),
        });
    }
    reader.decode().map_err(|e| map_image_error(path, e, false))
}

fn unsupported(path: &Path, img: &DynamicImage, wanted: &str) -> ImageError {
    ImageError::UnsupportedFormat {
        path: path.to_path_buf(),
        format: format!("{:?} (this call needs {wanted})", img.color()),
    }
}

/// Load an 8-bit grey or colour file: 1 channel for grey, 3 (RGB) for colour.
///
/// # Errors
/// [`ImageError::Io`] if the file cannot be read, [`ImageError::Decode`] if it is corrupt,
/// truncated or not an image, [`ImageError::UnsupportedFormat`] for 16-bit or float files.
pub fn load_u8(path: impl AsRef<Path>) -> Result<Image<u8>> {
    let path = path.as_ref();
    u8_from_dynamic(path, decode(path)?)
}

/// [`load_u8`] on the bytes of a file already in memory (a camera's MJPEG buffer, a network
/// message); `path` only names the bytes in errors.
///
/// # Errors
/// As [`load_u8`], but for [`ImageError::Io`].
pub fn decode_u8(bytes: &[u8], path: &Path) -> Result<Image<u8>> {
    u8_from_dynamic(path, decode_memory(bytes, path)?)
}

fn u8_from_dynamic(path: &Path, img: DynamicImage) -> Result<Image<u8>> {
    let (w, h) = (img.width(), img.height());
    match img {
        DynamicImage::ImageLuma8(b) => Image::from_vec(w, h, 1, b.into_raw()),
        DynamicImage::ImageLumaA8(_) => Image::from_vec(w, h, 1, img.into_luma8().into_raw()),
        DynamicImage::ImageRgb8(b) => Image::from_vec(w, h, 3, b.into_raw()),
        DynamicImage::ImageRgba8(_) => Image::from_vec(w, h, 3, img.into_rgb8().into_raw()),
        other => Err(unsupported(path, &other, "8-bit grey or RGB")),
    }
}

/// Load a 16-bit grey or colour file (PNG or PNM with maxval > 255).
///
/// # Errors
/// As [`load_u8`]; [`ImageError::UnsupportedFormat`] for 8-bit or float files.
pub fn load_u16(path: impl AsRef<Path>) -> Result<Image<u16>> {
    let path = path.as_ref();
    u16_from_dynamic(path, decode(path)?)
}

/// [`load_u16`] on the bytes of a file already in memory; `path` only names them in errors.
///
/// # Errors
/// As [`load_u16`], but for [`ImageError::Io`].
pub fn decode_u16(bytes: &[u8], path: &Path) -> Result<Image<u16>> {
    u16_from_dynamic(path, decode_memory(bytes, path)?)
}

fn u16_from_dynamic(path: &Path, img: DynamicImage) -> Result<Image<u16>> {
    let (w, h) = (img.width(), img.height());
    match img {
        DynamicImage::ImageLuma16(b) => Image::from_vec(w, h, 1, b.into_raw()),
        DynamicImage::ImageLumaA16(_) => Image::from_vec(w, h, 1, img.into_luma16().into_raw()),
        DynamicImage::ImageRgb16(b) => Image::from_vec(w, h, 3, b.into_raw()),
        DynamicImage::ImageRgba16(_) => Image::from_vec(w, h, 3, img.into_rgb16().into_raw()),
        other => Err(unsupported(path, &other, "16-bit grey or RGB")),
    }
}

/// Load an 8-bit file as grey. Colour files are converted with [`gray_from_rgb`]
/// (OpenCV's `COLOR_RGB2GRAY` weights, bit-exact).
///
/// # Errors
/// As [`load_u8`].
pub fn load_gray_u8(path: impl AsRef<Path>) -> Result<Image<u8>> {
    gray_of(load_u8(path)?)
}

/// [`load_gray_u8`] on the bytes of a file already in memory; `path` only names them in
/// errors.
///
/// # Errors
/// As [`load_u8`], but for [`ImageError::Io`].
pub fn decode_gray_u8(bytes: &[u8], path: &Path) -> Result<Image<u8>> {
    gray_of(decode_u8(bytes, path)?)
}

fn gray_of(img: Image<u8>) -> Result<Image<u8>> {
    if img.channels() == 1 {
        return Ok(img);
    }
    let mut gray = Image::new(img.width(), img.height(), 1)?;
    gray_from_rgb(&img.view(), &mut gray.view_mut())?;
    Ok(gray)
}

fn packed<T: crate::Pixel>(view: &ImageView<'_, T>) -> Vec<T> {
    let mut data = Vec::with_capacity(view.row_len() * view.height() as usize);
    for row in view.rows() {
        data.extend_from_slice(row);
    }
    data
}

fn buffer_error(path: &Path) -> ImageError {
    ImageError::Encode {
        path: path.to_path_buf(),
        reason: "buffer does not match its size".to_string(),
    }
}

/// Save an 8-bit grey or RGB image; the format comes from the extension
/// (`.png`, `.jpg`/`.jpeg`, `.pgm`/`.ppm`/`.pnm`).
///
/// # Errors
/// [`ImageError::Encode`] for an unknown extension or an encoder failure, [`ImageError::Io`]
/// if the file cannot be written.
pub fn save_u8(path: impl AsRef<Path>, image: &ImageView<'_, u8>) -> Result<()> {
    let path = path.as_ref();
    let (w, h) = image.size();
    let data = packed(image);
    let dynamic = if image.channels() == 1 {
        image::GrayImage::from_raw(w, h, data).map(DynamicImage::ImageLuma8)
    } else {
        image::RgbImage::from_raw(w, h, data).map(DynamicImage::ImageRgb8)
    }
    .ok_or_else(|| buffer_error(path))?;
    dynamic
        .save(path)
        .map_err(|e| map_image_error(path, e, true))
}

/// The PNG file of an 8-bit grey or RGB image, in memory (what [`save_u8`] writes to a `.png`).
///
/// # Errors
/// [`ImageError::Encode`] for an image of another channel count or an encoder failure.
pub fn encode_png_u8(image: &ImageView<'_, u8>) -> Result<Vec<u8>> {
    let name = Path::new("memory.png");
    let (w, h) = image.size();
    let data = packed(image);
    let dynamic = match image.channels() {
        1 => image::GrayImage::from_raw(w, h, data).map(DynamicImage::ImageLuma8),
        3 => image::RgbImage::from_raw(w, h, data).map(DynamicImage::ImageRgb8),
        _ => None,
    }
    .ok_or_else(|| buffer_error(name))?;
    let mut out = std::io::Cursor::new(Vec::new());
    dynamic
        .write_to(&mut out, image::ImageFormat::Png)
        .map_err(|e| map_image_error(name, e, true))?;
    Ok(out.into_inner())
}

/// Save a 16-bit grey or RGB image (`.png` or `.pgm`/`.ppm`; JPEG cannot hold 16 bits).
///
/// # Errors
/// As [`save_u8`].
pub fn save_u16(path: impl AsRef<Path>, image: &ImageView<'_, u16>) -> Result<()> {
    let path = path.as_ref();
    // The `image` crate would silently drop to 8 bits for JPEG; refuse instead.
    let is_jpeg = path
        .extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("jpg") || e.eq_ignore_ascii_case("jpeg"));
    if is_jpeg {
        return Err(ImageError::Encode {
            path: path.to_path_buf(),
            reason: "JPEG cannot hold 16-bit samples; use PNG or PGM/PPM".to_string(),
        });
    }
    let (w, h) = image.size();
    let data = packed(image);
    let dynamic = if image.channels() == 1 {
        image::ImageBuffer::<image::Luma<u16>, Vec<u16>>::from_raw(w, h, data)
            .map(DynamicImage::ImageLuma16)
    } else {
        image::ImageBuffer::<image::Rgb<u16>, Vec<u16>>::from_raw(w, h, data)
            .map(DynamicImage::ImageRgb16)
    }
    .ok_or_else(|| buffer_error(path))?;
    dynamic
        .save(path)
        .map_err(|e| map_image_error(path, e, true))
}
