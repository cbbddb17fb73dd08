//! Camera frames in MCAP recordings: [`FrameRecorder`] writes them, [`RecordedFrames`] and
//! [`RecordedStereo`] replay them as sources.
//!
//! Each camera is one channel, topic `/camera/NAME/image` ([`camera_topic`]), schema
//! [`GRAY_IMAGE_SCHEMA`] (`visnav.GrayImage`), message encoding [`GRAY_IMAGE_ENCODING`]
//! (`visnav-gray`): a little-endian header `width: u32, height: u32`, then the rows of grey
//! bytes without padding ([`encode_gray_image`]). A message's log and publish times are the
//! frame's `time_ns`.
//!
//! Files are written and read with [`crate::recording`]: a recording cut short by a crash
//! replays every frame of its complete chunks, then reports [`SourceError::Truncated`].

use std::path::{Path, PathBuf};

use visnav_image::Image;

use super::{Frame, FrameSource, SourceError, StereoFrame, StereoSource};
use crate::recording::{
    ChannelId, RecordedMessage, Recorder, RecorderOptions, RecordingSummary, read_recording,
};

/// The schema name of a grey image channel.
pub const GRAY_IMAGE_SCHEMA: &str = "visnav.GrayImage";
/// The message encoding of a grey image channel.
pub const GRAY_IMAGE_ENCODING: &str = "visnav-gray";
/// Bytes of the header (`width: u32, height: u32`, little-endian).
const HEADER_BYTES: usize = 8;

/// The topic of camera `name`'s images: `/camera/NAME/image`.
pub fn camera_topic(name: &str) -> String {
    format!("/camera/{name}/image")
}

/// A grey image as a `visnav-gray` message: width and height as little-endian `u32`, then the
/// rows.
///
/// # Errors
/// [`SourceError::NotGrey`] for an image with more than one channel.
pub fn encode_gray_image(image: &Image<u8>) -> Result<Vec<u8>, SourceError> {
    let mut out = Vec::new();
    encode_into(image, &mut out)?;
    Ok(out)
}

fn encode_into(image: &Image<u8>, out: &mut Vec<u8>) -> Result<(), SourceError> {
    if image.channels() != 1 {
        return Err(SourceError::NotGrey {
            channels: image.channels(),
        });
    }
    out.clear();
    out.reserve(HEADER_BYTES + image.as_slice().len());
    out.extend_from_slice(&image.width().to_le_bytes());
    out.extend_from_slice(&image.height().to_le_bytes());
    // An owned image is tightly packed: its slice is the rows without padding.
    out.extend_from_slice(image.as_slice());
    Ok(())
}

/// What is wrong with a `visnav-gray` message: the length its header needs, and its length.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct BadLength {
    expected: u64,
    found: u64,
}

fn decode(data: &[u8]) -> Result<Image<u8>, BadLength> {
    let found = data.len() as u64;
    let header = |i: usize| -> Option<u32> {
        let b: [u8; 4] = data.get(i..i + 4)?.try_into().ok()?;
        Some(u32::from_le_bytes(b))
    };
    let (Some(width), Some(height)) = (header(0), header(4)) else {
        return Err(BadLength {
            expected: HEADER_BYTES as u64,
            found,
        });
    };
    // u32 * u32 fits u64, and 8 more does too.
    let expected = HEADER_BYTES as u64 + u64::from(width) * u64::from(height);
    if expected != found {
        return Err(BadLength { expected, found });
    }
    let pixels = data.get(HEADER_BYTES..).unwrap_or_default().to_vec();
    Image::from_vec(width, height, 1, pixels).map_err(|_| BadLength { expected, found })
}

/// A `visnav-gray` message back as a grey image.
///
/// # Errors
/// [`SourceError::BufferTooShort`] for a message shorter than its header, or whose length is
/// not `8 + width * height` (`expected` is that length, saturated to `usize`).
pub fn decode_gray_image(data: &[u8]) -> Result<Image<u8>, SourceError> {
    decode(data).map_err(|e| SourceError::BufferTooShort {
        expected: usize::try_from(e.expected).unwrap_or(usize::MAX),
        found: data.len(),
    })
}

/// A camera's channel in a [`FrameRecorder`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct FrameChannel(ChannelId);

/// Writes camera frames into an MCAP recording, one channel per camera.
#[derive(Debug)]
pub struct FrameRecorder {
    recorder: Recorder,
    scratch: Vec<u8>,
}

impl FrameRecorder {
    /// Creates (or truncates) the recording at `path`.
    ///
    /// # Errors
    /// [`SourceError::Recording`] if it cannot be created.
    pub fn create(path: impl AsRef<Path>, options: RecorderOptions) -> Result<Self, SourceError> {
        Ok(Self::from_recorder(Recorder::create(path, options)?))
    }

    /// Writes frames into a recorder that may also carry other channels.
    pub fn from_recorder(recorder: Recorder) -> Self {
        Self {
            recorder,
            scratch: Vec::new(),
        }
    }

    /// The recorder underneath, for channels of the caller's own beside the cameras'.
    pub fn recorder_mut(&mut self) -> &mut Recorder {
        &mut self.recorder
    }

    /// Adds camera `name`'s channel (topic [`camera_topic`]`(name)`).
    ///
    /// # Errors
    /// [`SourceError::Recording`] if the MCAP writer refuses it.
    pub fn camera(&mut self, name: &str) -> Result<FrameChannel, SourceError> {
        let id =
            self.recorder
                .channel(&camera_topic(name), GRAY_IMAGE_SCHEMA, GRAY_IMAGE_ENCODING)?;
        Ok(FrameChannel(id))
    }

    /// Writes one frame on `channel`, logged and published at `frame.time_ns`.
    ///
    /// # Errors
    /// [`SourceError::NotGrey`], or [`SourceError::Recording`] if the write fails.
    pub fn write(&mut self, channel: FrameChannel, frame: &Frame) -> Result<(), SourceError> {
        encode_into(&frame.image, &mut self.scratch)?;
        self.recorder
            .write(channel.0, frame.time_ns, frame.time_ns, &self.scratch)?;
        Ok(())
    }

    /// Writes a stereo pair: the left frame on `left`, then the right on `right`.
    ///
    /// # Errors
    /// As [`FrameRecorder::write`].
    pub fn write_stereo(
        &mut self,
        left: FrameChannel,
        right: FrameChannel,
        frame: &StereoFrame,
    ) -> Result<(), SourceError> {
        self.write(left, &frame.left)?;
        self.write(right, &frame.right)
    }

    /// Writes the summary and footer and closes the file.
    ///
    /// # Errors
    /// [`SourceError::Recording`].
    pub fn finish(self) -> Result<RecordingSummary, SourceError> {
        Ok(self.recorder.finish()?)
    }
}

/// How a recording ended, reported once after its last frame.
#[derive(Debug, Clone)]
enum Ending {
    /// Complete: nothing to report.
    Clean,
    /// Cut short or damaged.
    Early(String),
    /// A stereo recording's topics with different frame counts.
    Unpaired { left: usize, right: usize },
    /// Reported; the source has ended.
    Reported,
}

/// The messages of one topic, decoded one at a time.
#[derive(Debug)]
struct TopicFrames {
    path: PathBuf,
    topic: String,
    messages: std::vec::IntoIter<RecordedMessage>,
    index: usize,
}

impl TopicFrames {
    fn next(&mut self) -> Option<Result<Frame, SourceError>> {
        let message = self.messages.next()?;
        let index = self.index;
        self.index += 1;
        if message.schema_name != GRAY_IMAGE_SCHEMA {
            return Some(Err(SourceError::WrongSchema {
                path: self.path.clone(),
                topic: self.topic.clone(),
                expected: GRAY_IMAGE_SCHEMA,
                found: message.schema_name,
            }));
        }
        Some(
            decode(&message.data)
                .map(|image| Frame {
                    image,
                    time_ns: message.log_time_ns,
                })
                .map_err(|e| SourceError::MessageSize {
                    path: self.path.clone(),
                    topic: self.topic.clone(),
                    index,
                    expected: e.expected,
                    found: e.found,
                }),
        )
    }
}

/// Reads `path` and returns each topic's messages, in order, and how the file ended.
fn read_topics(path: &Path, topics: &[&str]) -> Result<(Vec<TopicFrames>, Ending), SourceError> {
    let recording = read_recording(path)?;
    let mut per_topic: Vec<Vec<RecordedMessage>> = topics.iter().map(|_| Vec::new()).collect();
    let mut available: Vec<String> = Vec::new();
    for message in recording.messages {
        if !available.contains(&message.topic) {
            available.push(message.topic.clone());
        }
        if let Some(k) = topics.iter().position(|t| *t == message.topic)
            && let Some(list) = per_topic.get_mut(k)
        {
            list.push(message);
        }
    }
    let ending = if recording.complete {
        Ending::Clean
    } else {
        Ending::Early(
            recording
                .stopped_because
                .unwrap_or_else(|| "no footer: the file was cut short".into()),
        )
    };
    // In a complete file a topic without messages is a wrong name; in a cut one it may
    // simply have been lost, which the ending reports.
    if recording.complete
        && let Some(k) = per_topic.iter().position(Vec::is_empty)
    {
        return Err(SourceError::NoSuchTopic {
            path: path.to_path_buf(),
            topic: topics.get(k).map(|t| t.to_string()).unwrap_or_default(),
            available,
        });
    }
    let frames = topics
        .iter()
        .zip(per_topic)
        .map(|(topic, messages)| TopicFrames {
            path: path.to_path_buf(),
            topic: topic.to_string(),
            messages: messages.into_iter(),
            index: 0,
        })
        .collect();
    Ok((frames, ending))
}

/// The frames of one camera's channel of a recording, as a [`FrameSource`].
///
/// The whole channel is read when the source is opened (a recording of 1000 VGA frames is
/// about 300 MB). Each frame's time is its log time. A message that does not decode is an
/// error for that frame ([`SourceError::MessageSize`], [`SourceError::WrongSchema`]); a
/// recording that ends early gives [`SourceError::Truncated`] once, after its last frame.
#[derive(Debug)]
pub struct RecordedFrames {
    frames: TopicFrames,
    ending: Ending,
}

impl RecordedFrames {
    /// Opens `topic` of the recording at `path` (`camera_topic("left")` for what a
    /// [`FrameRecorder`] wrote for camera `left`).
    ///
    /// # Errors
    /// [`SourceError::Recording`] for a file that is not MCAP or cannot be read,
    /// [`SourceError::NoSuchTopic`] for a complete recording without that topic.
    pub fn open(path: impl AsRef<Path>, topic: &str) -> Result<Self, SourceError> {
        let (mut frames, ending) = read_topics(path.as_ref(), &[topic])?;
        let frames = frames.pop().ok_or_else(|| SourceError::NoSuchTopic {
            path: path.as_ref().to_path_buf(),
            topic: topic.to_string(),
            available: Vec::new(),
        })?;
        Ok(Self { frames, ending })
    }
}

impl FrameSource for RecordedFrames {
    fn next_frame(&mut self) -> Result<Option<Frame>, SourceError> {
        if let Some(frame) = self.frames.next() {
            return frame.map(Some);
        }
        let ending = std::mem::replace(&mut self.ending, Ending::Reported);
        match ending {
            Ending::Early(reason) => Err(SourceError::Truncated {
                path: self.frames.path.clone(),
                frames: self.frames.index,
                reason,
            }),
            Ending::Clean | Ending::Unpaired { .. } | Ending::Reported => Ok(None),
        }
    }

    fn describe(&self) -> String {
        format!(
            "recording {} topic {}",
            self.frames.path.display(),
            self.frames.topic
        )
    }
}

/// Two camera channels of a recording as a [`StereoSource`]: pair `k` is the `k`-th frame of
/// each topic, each with its own log time.
///
/// Opened, decoded and ended as [`RecordedFrames`]; if the topics hold different numbers of
/// frames, the pairs are delivered and then [`SourceError::Unpaired`] once.
#[derive(Debug)]
pub struct RecordedStereo {
    left: TopicFrames,
    right: TopicFrames,
    ending: Ending,
}

impl RecordedStereo {
    /// Opens `left_topic` and `right_topic` of the recording at `path`.
    ///
    /// # Errors
    /// As [`RecordedFrames::open`].
    pub fn open(
        path: impl AsRef<Path>,
        left_topic: &str,
        right_topic: &str,
    ) -> Result<Self, SourceError> {
        let path = path.as_ref();
        let (frames, mut ending) = read_topics(path, &[left_topic, right_topic])?;
        let mut frames = frames.into_iter();
        let (Some(left), Some(right)) = (frames.next(), frames.next()) else {
            return Err(SourceError::NoSuchTopic {
                path: path.to_path_buf(),
                topic: left_topic.to_string(),
                available: Vec::new(),
            });
        };
        let (l, r) = (left.messages.len(), right.messages.len());
        if matches!(ending, Ending::Clean) && l != r {
            ending = Ending::Unpaired { left: l, right: r };
        }
        Ok(Self {
            left,
            right,
            ending,
        })
    }
}

impl StereoSource for RecordedStereo {
    fn capture(&mut self) -> Result<Option<StereoFrame>, SourceError> {
        // Both sides advance together, so an error on one leaves the pairing intact.
        if let (Some(left), Some(right)) = (self.left.next(), self.right.next()) {
            return Ok(Some(StereoFrame {
                left: left?,
                right: right?,
            }));
        }
        let path = self.left.path.clone();
        let paired = self.left.index.min(self.right.index);
        match std::mem::replace(&mut self.ending, Ending::Reported) {
            Ending::Early(reason) => Err(SourceError::Truncated {
                path,
                frames: paired,
                reason,
            }),
            Ending::Unpaired { left, right } => Err(SourceError::Unpaired {
                path,
                left_topic: self.left.topic.clone(),
                left_frames: left,
                right_topic: self.right.topic.clone(),
                right_frames: right,
            }),
            Ending::Clean | Ending::Reported => Ok(None),
        }
    }

    fn describe(&self) -> String {
        format!(
            "recording {} topics {} and {}",
            self.left.path.display(),
            self.left.topic,
            self.right.topic
        )
    }
}
