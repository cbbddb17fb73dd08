//! What a source delivers: a grey image and the time it was taken.

use visnav_image::Image;

/// One grey image and its time.
#[derive(Debug, Clone, PartialEq)]
pub struct Frame {
    /// The image: 8-bit grey, one channel.
    pub image: Image<u8>,
    /// When it was taken, ns, on the source's clock: a camera's capture timestamp, a
    /// recording's log time, a manifest's `t_s`, or the frame index times a set period.
    pub time_ns: u64,
}

/// The two images of a stereo head, taken together.
#[derive(Debug, Clone, PartialEq)]
pub struct StereoFrame {
    /// The left camera's frame.
    pub left: Frame,
    /// The right camera's frame.
    pub right: Frame,
}
