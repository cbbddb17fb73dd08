//! The error of every image source.

use std::path::PathBuf;

/// What can go wrong getting images from a source (files, a manifest, a recording, a camera).
///
/// Every variant names what it was reading: the file, the manifest, the recording's topic or
/// the device.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum SourceError {
    /// The operating system could not read (or write) a file.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// The operating system's error.
        source: std::io::Error,
    },
    /// An image file could not be loaded. The message is `reading FILE`, with the image
    /// crate's reason (which names the file again) as the error's source: printed through
    /// `anyhow` with `{:#}` it reads exactly as `visnav localize stereo` has always reported a
    /// set it could not read.
    #[error("reading {}", path.display())]
    Image {
        /// The image file.
        path: PathBuf,
        /// Why `visnav-image` could not load it.
        source: visnav_image::ImageError,
    },
    /// A JSON manifest (`sets.json`, `sequence.json`) is not valid JSON or lacks a field.
    #[error("{}:{line}:{column}: {message}", path.display())]
    Manifest {
        /// The manifest.
        path: PathBuf,
        /// 1-based line of the problem (0 when the problem has no place, such as an early end).
        line: usize,
        /// 1-based column of the problem.
        column: usize,
        /// What `serde_json` said, without its position.
        message: String,
    },
    /// A value in a manifest that parses but cannot be used.
    #[error("{}: `{field}`: {reason}", path.display())]
    InvalidManifest {
        /// The manifest.
        path: PathBuf,
        /// The field (a JSON path such as `frames[3].t_s`).
        field: String,
        /// Why it was rejected.
        reason: &'static str,
    },
    /// Two images that must have the same size do not (the two images of a stereo pair, or a
    /// frame and the size its manifest, recording or camera format announced).
    #[error("{image}: size {found:?} (width, height), expected {expected:?}")]
    SizeMismatch {
        /// The image that has the wrong size (a file, a device or a recording's topic).
        image: String,
        /// The size it should have.
        expected: (u32, u32),
        /// The size it has.
        found: (u32, u32),
    },
    /// Left and right lists of files of different lengths.
    #[error("{left} left images and {right} right images: a stereo source needs one of each")]
    UnequalLists {
        /// Left files.
        left: usize,
        /// Right files.
        right: usize,
    },
    /// A capture buffer (or a recorded message) holds fewer bytes than its layout needs.
    #[error("buffer of {found} bytes is too short: {expected} needed")]
    BufferTooShort {
        /// Bytes the layout needs.
        expected: usize,
        /// Bytes the buffer has.
        found: usize,
    },
    /// A row stride smaller than one row of pixels.
    #[error("row stride of {stride_bytes} bytes is less than a row of {row_bytes} bytes")]
    StrideTooSmall {
        /// The stride given.
        stride_bytes: usize,
        /// The bytes one row of pixels needs.
        row_bytes: usize,
    },
    /// A frame size that cannot be held (zero, or more bytes than memory can address).
    #[error("invalid frame size {width}x{height}")]
    InvalidSize {
        /// Width in pixels.
        width: u32,
        /// Height in pixels.
        height: u32,
    },
    /// An image that should be grey has several channels.
    #[error("image has {channels} channels; a frame is grey (1 channel)")]
    NotGrey {
        /// Its channels.
        channels: u32,
    },
    /// A pixel format (V4L2 fourcc) that has no conversion to grey here.
    #[error("unsupported pixel format {}", fourcc_text(fourcc))]
    UnsupportedFormat {
        /// The V4L2 fourcc.
        fourcc: [u8; 4],
    },
    /// A compressed (MJPEG) buffer that does not decode.
    #[error("cannot decode the MJPEG buffer: {reason}")]
    Mjpeg {
        /// What the JPEG decoder said.
        reason: String,
    },
    /// A camera device refused an operation (open, format, streaming, capture).
    #[error("{}: {action}: {source}", device.display())]
    Device {
        /// The device (`/dev/video0`).
        device: PathBuf,
        /// What was being done (`opening`, `setting the format`, `capturing`, ...).
        action: &'static str,
        /// The operating system's error.
        source: std::io::Error,
    },
    /// A camera delivered a buffer its driver marked as corrupted (`V4L2_BUF_FLAG_ERROR`).
    #[error("{}: frame {sequence} is marked corrupted by the driver", device.display())]
    CorruptFrame {
        /// The device.
        device: PathBuf,
        /// The driver's frame sequence number.
        sequence: u32,
    },
    /// A camera or stereo setting that cannot work.
    #[error("invalid camera setting `{field}`: {reason}")]
    InvalidConfig {
        /// The setting.
        field: &'static str,
        /// Why.
        reason: &'static str,
    },
    /// A stereo pair whose two cameras do not deliver frames close enough in time.
    #[error(
        "{left} and {right}: frames {skew_ns} ns apart after {attempts} tries (at most {max_skew_ns} ns allowed)"
    )]
    Unsynchronised {
        /// The left camera.
        left: String,
        /// The right camera.
        right: String,
        /// The time between the last two frames tried, ns.
        skew_ns: u64,
        /// The largest skew accepted, ns.
        max_skew_ns: u64,
        /// Frames captured trying to pair them.
        attempts: usize,
    },
    /// The recording could not be read at all (not MCAP, unreadable).
    #[cfg(feature = "recording")]
    #[error(transparent)]
    Recording(#[from] crate::recording::RecordingError),
    /// The recording has no channel with this topic.
    #[error("{}: no topic `{topic}` (topics: {})", path.display(), available.join(", "))]
    NoSuchTopic {
        /// The recording.
        path: PathBuf,
        /// The topic asked for.
        topic: String,
        /// The topics it has.
        available: Vec<String>,
    },
    /// A channel whose schema is not a grey image.
    #[error("{}: topic `{topic}` has schema `{found}`, expected `{expected}`", path.display())]
    WrongSchema {
        /// The recording.
        path: PathBuf,
        /// The topic.
        topic: String,
        /// The schema needed.
        expected: &'static str,
        /// The schema found.
        found: String,
    },
    /// A recorded image message whose length does not match its header.
    #[error(
        "{}: topic `{topic}` message {index}: {found} bytes, its header needs {expected}",
        path.display()
    )]
    MessageSize {
        /// The recording.
        path: PathBuf,
        /// The topic.
        topic: String,
        /// 0-based index of the message on its topic.
        index: usize,
        /// Bytes the header says (8 + width * height).
        expected: u64,
        /// Bytes the message has.
        found: u64,
    },
    /// A recording that ends early (cut short by a crash, or damaged): every frame before the
    /// cut has been delivered.
    #[error(
        "{}: the recording ends early after {frames} frames ({reason}); the frames before were delivered",
        path.display()
    )]
    Truncated {
        /// The recording.
        path: PathBuf,
        /// Frames (or pairs) delivered.
        frames: usize,
        /// Why reading stopped.
        reason: String,
    },
    /// The two topics of a recorded stereo pair have different numbers of frames.
    #[error(
        "{}: {left_topic} has {left_frames} frames and {right_topic} {right_frames}; the unpaired ones are not delivered",
        path.display()
    )]
    Unpaired {
        /// The recording.
        path: PathBuf,
        /// The left topic.
        left_topic: String,
        /// Its frames.
        left_frames: usize,
        /// The right topic.
        right_topic: String,
        /// Its frames.
        right_frames: usize,
    },
}

/// A fourcc as text (`YUYV`), or its bytes where they are not printable.
pub(crate) fn fourcc_text(fourcc: &[u8; 4]) -> String {
    if fourcc.iter().all(|b| b.is_ascii_graphic() || *b == b' ') {
        fourcc.iter().map(|&b| char::from(b)).collect()
    } else {
        format!("{fourcc:?}")
    }
}

/// A `serde_json` error as [`SourceError::Manifest`].
pub(crate) fn manifest_error(path: &std::path::Path, e: &serde_json::Error) -> SourceError {
    let (line, column) = (e.line(), e.column());
    let text = e.to_string();
    let suffix = format!(" at line {line} column {column}");
    let message = text.strip_suffix(&suffix).unwrap_or(&text).to_string();
    SourceError::Manifest {
        path: path.to_path_buf(),
        line,
        column,
        message,
    }
}

/// Reads a whole text file as [`SourceError::Io`] on failure.
pub(crate) fn read_text(path: &std::path::Path) -> Result<String, SourceError> {
    std::fs::read_to_string(path).map_err(|source| SourceError::Io {
        path: path.to_path_buf(),
        source,
    })
}
