//! The lander's camera frames in an MCAP recording: [`FrameRecordingSource`] records what
//! another source takes (both cameras and which LEDs were lit), [`RecordedLedFrames`] replays
//! such a recording as a source, so a session on hardware can be localized again off-line.
//!
//! Channels: the cameras as `visnav_io::source` writes them (`/camera/left/image`,
//! `/camera/right/image`, grey images) and [`LIT_TOPIC`], one byte per frame: bit k set when
//! LED k (back, middle, front) was lit. The k-th message of each channel belongs to frame k;
//! log times are the frame index.

use super::{LedStereoSource, StereoImages};
use anyhow::{Context, Result, anyhow, bail};
use std::path::{Path, PathBuf};
use visnav_io::recording::{RecorderOptions, read_recording};
use visnav_io::source::{
    Frame, FrameChannel, FrameRecorder, RecordedStereo, StereoFrame, StereoSource, camera_topic,
    decode_gray_image,
};

/// The channel of which LEDs each recorded frame had lit.
pub const LIT_TOPIC: &str = "/lander/leds_lit";

fn lit_byte(lit: [bool; 3]) -> u8 {
    lit.iter()
        .enumerate()
        .map(|(k, on)| u8::from(*on) << k)
        .sum()
}

fn lit_from_byte(byte: u8) -> [bool; 3] {
    [0, 1, 2].map(|k| byte & (1 << k) != 0)
}

/// Records every frame `inner` takes; the file is finished when the source is dropped.
pub struct FrameRecordingSource {
    inner: Box<dyn LedStereoSource>,
    recorder: Option<FrameRecorder>,
    channels: [FrameChannel; 2],
    lit_channel: visnav_io::recording::ChannelId,
    path: PathBuf,
    frames: u64,
}

impl std::fmt::Debug for FrameRecordingSource {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("FrameRecordingSource")
            .field("inner", &self.inner.describe())
            .field("path", &self.path)
            .field("frames", &self.frames)
            .finish()
    }
}

impl FrameRecordingSource {
    /// Records what `inner` takes to `path` (created or truncated). Every frame is written
    /// through at once: a crash loses nothing already taken.
    pub fn new(inner: Box<dyn LedStereoSource>, path: impl AsRef<Path>) -> Result<Self> {
        let path = path.as_ref().to_path_buf();
        let options = RecorderOptions {
            flush_every: 3,
            ..RecorderOptions::default()
        };
        let mut raw = visnav_io::recording::Recorder::create(&path, options)
            .with_context(|| format!("creating {}", path.display()))?;
        let lit_channel = raw.channel(LIT_TOPIC, "visnav.LedsLit", "u8-bitmask")?;
        let mut recorder = FrameRecorder::from_recorder(raw);
        let channels = [recorder.camera("left")?, recorder.camera("right")?];
        Ok(Self {
            inner,
            recorder: Some(recorder),
            channels,
            lit_channel,
            path,
            frames: 0,
        })
    }

    fn write(&mut self, lit: [bool; 3], images: &StereoImages) -> Result<()> {
        let Some(recorder) = self.recorder.as_mut() else {
            bail!("{}: the recording is closed", self.path.display());
        };
        let t = self.frames;
        let frame = StereoFrame {
            left: Frame {
                image: images[0].clone(),
                time_ns: t,
            },
            right: Frame {
                image: images[1].clone(),
                time_ns: t,
            },
        };
        recorder.write_stereo(self.channels[0], self.channels[1], &frame)?;
        recorder
            .recorder_mut()
            .write(self.lit_channel, t, t, &[lit_byte(lit)])?;
        self.frames += 1;
        Ok(())
    }
}

impl Drop for FrameRecordingSource {
    fn drop(&mut self) {
        if let Some(r) = self.recorder.take()
            && let Err(e) = r.finish()
        {
            tracing::warn!("finishing {}: {e}", self.path.display());
        }
    }
}

impl LedStereoSource for FrameRecordingSource {
    fn describe(&self) -> String {
        format!(
            "{}, recorded to {}",
            self.inner.describe(),
            self.path.display()
        )
    }

    fn capture(&mut self, lit: [bool; 3]) -> Result<Option<StereoImages>> {
        let images = self.inner.capture(lit)?;
        if let Some(images) = &images {
            self.write(lit, images)
                .with_context(|| format!("recording to {}", self.path.display()))?;
        }
        Ok(images)
    }

    fn at(&mut self, now_ns: u64) {
        self.inner.at(now_ns);
    }

    delegate_to_inner!();
}

/// Replays a recording made by [`FrameRecordingSource`]: each request must ask for the LEDs
/// the recorded frame had lit (the same measurement schedule), else it is an error.
#[derive(Debug)]
pub struct RecordedLedFrames {
    cameras: RecordedStereo,
    lit: std::vec::IntoIter<[bool; 3]>,
    path: PathBuf,
    image_size: Option<(u32, u32)>,
    exhausted: bool,
}

impl RecordedLedFrames {
    /// Opens the recording at `path`.
    pub fn open(path: impl AsRef<Path>) -> Result<Self> {
        let path = path.as_ref().to_path_buf();
        let cameras = RecordedStereo::open(&path, &camera_topic("left"), &camera_topic("right"))
            .with_context(|| format!("reading the camera frames of {}", path.display()))?;
        let recording =
            read_recording(&path).with_context(|| format!("reading {}", path.display()))?;
        let lit: Vec<[bool; 3]> = recording
            .messages
            .iter()
            .filter(|m| m.topic == LIT_TOPIC)
            .map(|m| match m.data.as_slice() {
                [b] => Ok(lit_from_byte(*b)),
                other => Err(anyhow!(
                    "{}: a {LIT_TOPIC} message of {} bytes (1 expected)",
                    path.display(),
                    other.len()
                )),
            })
            .collect::<Result<_>>()?;
        let left = camera_topic("left");
        let image_size = recording
            .messages
            .iter()
            .find(|m| m.topic == left)
            .and_then(|m| decode_gray_image(&m.data).ok())
            .map(|image| image.size());
        Ok(Self {
            cameras,
            lit: lit.into_iter(),
            path,
            image_size,
            exhausted: false,
        })
    }

    /// The size of the recorded images, `(width, height)` (for a calibration file without
    /// one), or `None` for a recording without frames.
    pub fn image_size(&self) -> Option<(u32, u32)> {
        self.image_size
    }
}

impl LedStereoSource for RecordedLedFrames {
    fn describe(&self) -> String {
        format!("recorded frames {}", self.path.display())
    }

    fn capture(&mut self, lit: [bool; 3]) -> Result<Option<StereoImages>> {
        let Some(recorded) = self.lit.next() else {
            self.exhausted = true;
            return Ok(None);
        };
        if recorded != lit {
            bail!(
                "{}: LEDs {lit:?} asked for, the recorded frame had {recorded:?}",
                self.path.display()
            );
        }
        let Some(frame) = self.cameras.capture()? else {
            self.exhausted = true;
            return Ok(None);
        };
        Ok(Some([frame.left.image, frame.right.image]))
    }

    fn lights_leds_singly(&self) -> bool {
        // The recording holds whatever the live source took, sequential frames included.
        true
    }

    fn set_brightness_for_range(&mut self, _range_m: f64) -> Result<()> {
        Ok(())
    }

    fn exhausted(&self) -> bool {
        self.exhausted
    }
}
