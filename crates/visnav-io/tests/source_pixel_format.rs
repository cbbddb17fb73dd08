//! The capture path: camera buffer layouts made from real image files convert to the same grey
//! image the file source gives, bit for bit; bad buffers are errors, never panics.
#![allow(clippy::unwrap_used, reason = "test helpers outside #[test] functions")]

use std::path::PathBuf;

use proptest::prelude::*;
use visnav_image::{Image, load_u8};
use visnav_io::source::{FrameSource, ImageFiles, PixelFormat, SourceError, gray_from_buffer};

fn realdata(rel: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../../shared/realdata")
        .join(rel)
}

/// Tsukuba's left image: 384x288 RGB PNG.
const TSUKUBA: &str = "stereo_tsukuba/left.png";
/// A grey baseline JPEG, 640x480 (OpenCV's stereo chessboard sample).
const GREY_JPEG: &str = "opencv_stereo_chessboard_9x6/left01.jpg";
/// A colour baseline JPEG, 360x240 (OTB-2013 Crossing).
const COLOUR_JPEG: &str = "otb2013_crossing/img/0034.jpg";

/// What the file source gives for `path`.
fn from_file_source(path: PathBuf) -> Image<u8> {
    let mut source = ImageFiles::new(vec![path], 0);
    source.next_frame().unwrap().unwrap().image
}

/// Rows of `pixels` (`row_bytes` each) laid out `stride` apart, the padding filled with 0xEE.
fn with_stride(pixels: &[u8], row_bytes: usize, stride: usize) -> Vec<u8> {
    let mut out = Vec::new();
    for row in pixels.chunks_exact(row_bytes) {
        out.extend_from_slice(row);
        out.resize(out.len() + stride - row_bytes, 0xEE);
    }
    out
}

fn convert(format: PixelFormat, w: u32, h: u32, stride: usize, bytes: &[u8]) -> Image<u8> {
    let mut dst = Image::default();
    gray_from_buffer(format, w, h, stride, bytes, &mut dst).unwrap();
    dst
}

#[test]
fn raw_layouts_of_a_real_png_match_the_file_source_bit_for_bit() {
    let path = realdata(TSUKUBA);
    let rgb = load_u8(&path).unwrap();
    assert_eq!((rgb.channels(), rgb.size()), (3, (384, 288)));
    let expected = from_file_source(path);
    let (w, h) = expected.size();
    let n = (w * h) as usize;

    // RGB24 and BGR24, each with a padded stride as V4L2 drivers give.
    let rgb_bytes = rgb.as_slice();
    let bgr_bytes: Vec<u8> = rgb_bytes
        .chunks_exact(3)
        .flat_map(|p| [p[2], p[1], p[0]])
        .collect();
    let row3 = 3 * w as usize;
    let got = convert(
        PixelFormat::Rgb24,
        w,
        h,
        row3 + 64,
        &with_stride(rgb_bytes, row3, row3 + 64),
    );
    assert_eq!(got, expected, "RGB24");
    let got = convert(PixelFormat::Bgr24, w, h, row3, &bgr_bytes);
    assert_eq!(got, expected, "BGR24");

    // GREY.
    let row1 = w as usize;
    let got = convert(
        PixelFormat::Grey,
        w,
        h,
        row1 + 3,
        &with_stride(expected.as_slice(), row1, row1 + 3),
    );
    assert_eq!(got, expected, "GREY");

    // YUYV whose luma is the grey image and whose chroma is the image's own colour
    // difference (any values: the conversion must ignore them).
    let mut yuyv = Vec::with_capacity(2 * n);
    for (k, (&y, p)) in expected
        .as_slice()
        .iter()
        .zip(rgb_bytes.chunks_exact(3))
        .enumerate()
    {
        let chroma = if k % 2 == 0 { p[2] } else { p[0] };
        yuyv.extend_from_slice(&[y, chroma]);
    }
    let row2 = 2 * w as usize;
    let got = convert(
        PixelFormat::Yuyv,
        w,
        h,
        row2 + 32,
        &with_stride(&yuyv, row2, row2 + 32),
    );
    assert_eq!(got, expected, "YUYV");
}

#[test]
fn mjpeg_buffers_decode_as_the_same_jpeg_files_do() {
    for rel in [GREY_JPEG, COLOUR_JPEG] {
        let path = realdata(rel);
        let bytes = std::fs::read(&path).unwrap();
        let expected = from_file_source(path);
        let (w, h) = expected.size();
        // The stride is ignored for MJPEG.
        let got = convert(PixelFormat::Mjpeg, w, h, 0, &bytes);
        assert_eq!(got, expected, "{rel}");
    }
}

#[test]
fn a_jpeg_encoded_here_decodes_as_its_file() {
    // Tsukuba re-encoded as a colour JPEG, as a camera's MJPEG stream would carry it.
    let rgb = load_u8(realdata(TSUKUBA)).unwrap();
    let (w, h) = rgb.size();
    let mut jpeg = Vec::new();
    image::codecs::jpeg::JpegEncoder::new_with_quality(&mut jpeg, 85)
        .encode(rgb.as_slice(), w, h, image::ExtendedColorType::Rgb8)
        .unwrap();
    let path = std::env::temp_dir().join(format!("visnav-src-mjpeg-{}.jpg", std::process::id()));
    std::fs::write(&path, &jpeg).unwrap();
    let expected = from_file_source(path.clone());
    std::fs::remove_file(&path).ok();
    assert_eq!(convert(PixelFormat::Mjpeg, w, h, 0, &jpeg), expected);
}

#[test]
fn fourccs_round_trip_and_unknown_ones_are_errors() {
    for format in PixelFormat::ALL {
        assert_eq!(PixelFormat::from_fourcc(format.fourcc()).unwrap(), format);
        let raw: [u8; 4] = format.into();
        assert_eq!(PixelFormat::try_from(raw).unwrap(), format);
    }
    assert_eq!(PixelFormat::Yuyv.to_string(), "YUYV");
    let err = PixelFormat::from_fourcc(*b"NV12").unwrap_err();
    assert!(matches!(err, SourceError::UnsupportedFormat { fourcc } if &fourcc == b"NV12"));
    assert_eq!(err.to_string(), "unsupported pixel format NV12");
}

#[test]
fn short_and_odd_buffers_are_errors_that_say_what_was_needed() {
    let mut dst = Image::default();
    // 4x3 YUYV needs 2 * 4 * 2 + 8 = 24 bytes at stride 8.
    let err = gray_from_buffer(PixelFormat::Yuyv, 4, 3, 8, &[0; 23], &mut dst).unwrap_err();
    assert!(
        matches!(
            err,
            SourceError::BufferTooShort {
                expected: 24,
                found: 23
            }
        ),
        "{err}"
    );
    // The last row needs no padding after it.
    let err = gray_from_buffer(PixelFormat::Rgb24, 4, 3, 20, &[0; 51], &mut dst).unwrap_err();
    assert!(
        matches!(
            err,
            SourceError::BufferTooShort {
                expected: 52,
                found: 51
            }
        ),
        "{err}"
    );
    gray_from_buffer(PixelFormat::Rgb24, 4, 3, 20, &[0; 52], &mut dst).unwrap();
    let err = gray_from_buffer(PixelFormat::Bgr24, 4, 3, 11, &[0; 99], &mut dst).unwrap_err();
    assert!(matches!(
        err,
        SourceError::StrideTooSmall {
            stride_bytes: 11,
            row_bytes: 12
        }
    ));
    let err = gray_from_buffer(PixelFormat::Grey, 0, 3, 0, &[], &mut dst).unwrap_err();
    assert!(matches!(
        err,
        SourceError::InvalidSize {
            width: 0,
            height: 3
        }
    ));
    let err = gray_from_buffer(
        PixelFormat::Grey,
        u32::MAX,
        u32::MAX,
        usize::MAX,
        &[],
        &mut dst,
    )
    .unwrap_err();
    assert!(matches!(err, SourceError::InvalidSize { .. }), "{err}");

    let jpeg = std::fs::read(realdata(GREY_JPEG)).unwrap();
    let err = gray_from_buffer(
        PixelFormat::Mjpeg,
        640,
        480,
        0,
        &jpeg[..jpeg.len() / 3],
        &mut dst,
    )
    .unwrap_err();
    assert!(matches!(err, SourceError::Mjpeg { .. }), "{err}");
    let err = gray_from_buffer(PixelFormat::Mjpeg, 320, 240, 0, &jpeg, &mut dst).unwrap_err();
    assert!(
        matches!(
            err,
            SourceError::SizeMismatch {
                expected: (320, 240),
                found: (640, 480),
                ..
            }
        ),
        "{err}"
    );
    let err =
        gray_from_buffer(PixelFormat::Mjpeg, 640, 480, 0, b"not a jpeg", &mut dst).unwrap_err();
    assert!(matches!(err, SourceError::Mjpeg { .. }), "{err}");
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 512, ..ProptestConfig::default() })]

    /// Any bytes, any size, any stride, any format: an error or a grey image of the asked
    /// size, never a panic.
    #[test]
    fn random_buffers_never_panic(
        format in prop::sample::select(PixelFormat::ALL.to_vec()),
        width in 0u32..40,
        height in 0u32..40,
        stride in 0usize..160,
        bytes in prop::collection::vec(any::<u8>(), 0..4000),
    ) {
        let mut dst = Image::default();
        if gray_from_buffer(format, width, height, stride, &bytes, &mut dst).is_ok() {
            prop_assert_eq!(dst.size(), (width, height));
            prop_assert_eq!(dst.channels(), 1);
        }
    }

    /// Random bytes behind a real JPEG header (a corrupt MJPEG frame) never panic either.
    #[test]
    fn corrupt_jpegs_never_panic(cut in 0usize..2000, noise in prop::collection::vec(any::<u8>(), 0..3000)) {
        let jpeg = std::fs::read(realdata(COLOUR_JPEG)).unwrap();
        let mut bytes = jpeg[..cut.min(jpeg.len())].to_vec();
        bytes.extend_from_slice(&noise);
        // End with the end-of-image marker so the decoder itself meets the damage.
        bytes.extend_from_slice(&[0xFF, 0xD9]);
        let mut dst = Image::default();
        let _ = gray_from_buffer(PixelFormat::Mjpeg, 360, 240, 0, &bytes, &mut dst);
    }
}
