//! V4L2 cameras (Linux): mmap streaming through the `v4l` crate, each buffer converted to grey
//! by [`gray_from_buffer`], the path image files are tested on.

use std::path::{Path, PathBuf};
use std::time::Duration;

use v4l::buffer::{Flags, Type};
use v4l::io::mmap::Stream;
use v4l::io::traits::CaptureStream;
use v4l::video::Capture;
use v4l::{Device, Format, FourCC};
use visnav_image::Image;

use super::{
    Frame, FrameSource, PixelFormat, SourceError, StereoFrame, StereoSource, gray_from_buffer,
};

/// How to open a camera.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct CameraConfig {
    /// Image width, px.
    pub width: u32,
    /// Image height, px.
    pub height: u32,
    /// The pixel format to ask the driver for. A driver that grants another format this crate
    /// converts is accepted; the frames are grey either way.
    pub format: PixelFormat,
    /// Frames per second to ask for.
    pub fps: u32,
    /// mmap buffers to queue (2 to 32; 4 is V4L2's usual).
    pub buffers: u32,
    /// How long to wait for a frame before [`SourceError::Device`] (`TimedOut`), ms.
    pub timeout_ms: u32,
}

impl Default for CameraConfig {
    /// 640x480 YUYV at 30 fps, 4 buffers, 2 s timeout: what a UVC webcam gives out of the box.
    fn default() -> Self {
        Self {
            width: 640,
            height: 480,
            format: PixelFormat::Yuyv,
            fps: 30,
            buffers: 4,
            timeout_ms: 2_000,
        }
    }
}

impl CameraConfig {
    /// Checks every field.
    ///
    /// # Errors
    /// [`SourceError::InvalidConfig`] naming the field.
    pub fn validate(&self) -> Result<(), SourceError> {
        let bad = |field, reason| Err(SourceError::InvalidConfig { field, reason });
        if self.width == 0 || self.height == 0 {
            return bad("width", "width and height must be at least 1");
        }
        if self.fps == 0 {
            return bad("fps", "must be at least 1");
        }
        if !(2..=32).contains(&self.buffers) {
            return bad("buffers", "must be 2 to 32");
        }
        if !(1..=600_000).contains(&self.timeout_ms) {
            return bad("timeout_ms", "must be 1 ms to 10 min");
        }
        Ok(())
    }
}

/// A V4L2 camera streaming into mmap buffers, as a [`FrameSource`].
///
/// Each frame's time is the driver's buffer timestamp (`CLOCK_MONOTONIC` on UVC cameras) in
/// ns. The source never ends: `next_frame` waits for the next buffer, up to
/// [`CameraConfig::timeout_ms`].
pub struct V4l2Camera {
    device: PathBuf,
    // Declared before `_handle` so it stops streaming and unmaps its buffers first.
    stream: Stream<'static>,
    _handle: Device,
    format: PixelFormat,
    width: u32,
    height: u32,
    stride_bytes: usize,
}

impl std::fmt::Debug for V4l2Camera {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("V4l2Camera")
            .field("device", &self.device)
            .field("format", &self.format)
            .field("width", &self.width)
            .field("height", &self.height)
            .field("stride_bytes", &self.stride_bytes)
            .finish()
    }
}

impl V4l2Camera {
    /// Opens `device` (`/dev/video0`), sets its format and frame rate and maps its buffers.
    /// Streaming starts with the first frame.
    ///
    /// # Errors
    /// [`SourceError::InvalidConfig`]; [`SourceError::Device`] naming the device and what was
    /// being done (`opening` for a device that does not exist);
    /// [`SourceError::UnsupportedFormat`] if the driver grants a format with no grey
    /// conversion; [`SourceError::SizeMismatch`] if it grants another size.
    pub fn open(device: impl AsRef<Path>, config: CameraConfig) -> Result<Self, SourceError> {
        config.validate()?;
        let path = device.as_ref().to_path_buf();
        let fail = |action: &'static str| {
            let device = path.clone();
            move |source| SourceError::Device {
                device,
                action,
                source,
            }
        };
        let handle = Device::with_path(&path).map_err(fail("opening"))?;
        let asked = Format::new(
            config.width,
            config.height,
            FourCC::new(&config.format.fourcc()),
        );
        let granted = handle
            .set_format(&asked)
            .map_err(fail("setting the format"))?;
        let format = PixelFormat::from_fourcc(granted.fourcc.repr)?;
        if (granted.width, granted.height) != (config.width, config.height) {
            return Err(SourceError::SizeMismatch {
                image: path.display().to_string(),
                expected: (config.width, config.height),
                found: (granted.width, granted.height),
            });
        }
        let stride_bytes = match (granted.stride, format.bytes_per_pixel()) {
            (0, Some(bpp)) => granted.width as usize * bpp,
            (stride, _) => stride as usize,
        };
        handle
            .set_params(&v4l::video::capture::Parameters::with_fps(config.fps))
            .map_err(fail("setting the frame rate"))?;
        let mut stream = Stream::with_buffers(&handle, Type::VideoCapture, config.buffers)
            .map_err(fail("mapping the capture buffers"))?;
        stream.set_timeout(Duration::from_millis(u64::from(config.timeout_ms)));
        Ok(Self {
            device: path,
            stream,
            _handle: handle,
            format,
            width: granted.width,
            height: granted.height,
            stride_bytes,
        })
    }

    /// The format the driver granted.
    pub fn format(&self) -> PixelFormat {
        self.format
    }
}

/// A V4L2 timestamp in ns (negative ones, which drivers do not give, as 0).
fn timestamp_ns(sec: i64, usec: i64) -> u64 {
    let ns = i128::from(sec) * 1_000_000_000 + i128::from(usec) * 1_000;
    u64::try_from(ns.max(0)).unwrap_or(u64::MAX)
}

impl FrameSource for V4l2Camera {
    fn next_frame(&mut self) -> Result<Option<Frame>, SourceError> {
        let (buffer, meta) =
            CaptureStream::next(&mut self.stream).map_err(|source| SourceError::Device {
                device: self.device.clone(),
                action: "capturing",
                source,
            })?;
        if meta.flags.contains(Flags::ERROR) {
            return Err(SourceError::CorruptFrame {
                device: self.device.clone(),
                sequence: meta.sequence,
            });
        }
        // `bytesused` is what the driver filled (the JPEG's length for MJPEG); some drivers
        // leave it 0 for raw formats, where the whole buffer is the frame.
        let used = meta.bytesused as usize;
        let bytes = if used == 0 {
            buffer
        } else {
            buffer.get(..used).unwrap_or(buffer)
        };
        let mut image = Image::default();
        gray_from_buffer(
            self.format,
            self.width,
            self.height,
            self.stride_bytes,
            bytes,
            &mut image,
        )?;
        Ok(Some(Frame {
            image,
            time_ns: timestamp_ns(meta.timestamp.sec, meta.timestamp.usec),
        }))
    }

    fn describe(&self) -> String {
        format!(
            "V4L2 {} {}x{} {}",
            self.device.display(),
            self.width,
            self.height,
            self.format
        )
    }
}

/// How a [`V4l2StereoPair`] pairs the two cameras' frames.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct StereoPairConfig {
    /// The largest time between a left and a right frame that makes a pair, ns.
    pub max_skew_ns: u64,
    /// Frames captured (both cameras together) before giving up on a pair.
    pub max_attempts: usize,
}

impl Default for StereoPairConfig {
    /// Half a frame at 30 fps (16.7 ms), 8 frames.
    fn default() -> Self {
        Self {
            max_skew_ns: 16_666_666,
            max_attempts: 8,
        }
    }
}

/// Two V4L2 cameras as a [`StereoSource`] (free-running, not hardware-triggered).
///
/// Each capture takes one frame from each camera; while they are more than
/// [`StereoPairConfig::max_skew_ns`] apart, the earlier one is replaced by that camera's next
/// frame, up to [`StereoPairConfig::max_attempts`] frames in all
/// ([`SourceError::Unsynchronised`] then).
#[derive(Debug)]
pub struct V4l2StereoPair {
    left: V4l2Camera,
    right: V4l2Camera,
    config: StereoPairConfig,
}

impl V4l2StereoPair {
    /// Pairs two opened cameras.
    ///
    /// # Errors
    /// [`SourceError::InvalidConfig`] for fewer than 2 attempts;
    /// [`SourceError::SizeMismatch`] if the cameras' sizes differ.
    pub fn new(
        left: V4l2Camera,
        right: V4l2Camera,
        config: StereoPairConfig,
    ) -> Result<Self, SourceError> {
        if config.max_attempts < 2 {
            return Err(SourceError::InvalidConfig {
                field: "max_attempts",
                reason: "must be at least 2 (one frame from each camera)",
            });
        }
        if (left.width, left.height) != (right.width, right.height) {
            return Err(SourceError::SizeMismatch {
                image: right.device.display().to_string(),
                expected: (left.width, left.height),
                found: (right.width, right.height),
            });
        }
        Ok(Self {
            left,
            right,
            config,
        })
    }

    /// Opens both devices with the same camera settings.
    ///
    /// # Errors
    /// As [`V4l2Camera::open`] and [`V4l2StereoPair::new`].
    pub fn open(
        left: impl AsRef<Path>,
        right: impl AsRef<Path>,
        camera: CameraConfig,
        pairing: StereoPairConfig,
    ) -> Result<Self, SourceError> {
        let left = V4l2Camera::open(left, camera)?;
        let right = V4l2Camera::open(right, camera)?;
        Self::new(left, right, pairing)
    }
}

impl StereoSource for V4l2StereoPair {
    fn capture(&mut self) -> Result<Option<StereoFrame>, SourceError> {
        let (Some(mut left), Some(mut right)) = (self.left.next_frame()?, self.right.next_frame()?)
        else {
            return Ok(None);
        };
        let mut attempts = 2;
        loop {
            let skew_ns = left.time_ns.abs_diff(right.time_ns);
            if skew_ns <= self.config.max_skew_ns {
                return Ok(Some(StereoFrame { left, right }));
            }
            if attempts >= self.config.max_attempts {
                return Err(SourceError::Unsynchronised {
                    left: self.left.describe(),
                    right: self.right.describe(),
                    skew_ns,
                    max_skew_ns: self.config.max_skew_ns,
                    attempts,
                });
            }
            attempts += 1;
            let newer = if left.time_ns < right.time_ns {
                self.left.next_frame()?
            } else {
                self.right.next_frame()?
            };
            let Some(newer) = newer else {
                return Ok(None);
            };
            if left.time_ns < right.time_ns {
                left = newer;
            } else {
                right = newer;
            }
        }
    }

    fn describe(&self) -> String {
        format!(
            "stereo pair {} + {}",
            self.left.describe(),
            self.right.describe()
        )
    }
}
