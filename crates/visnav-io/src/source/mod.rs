//! Image sources: where frames come from, behind two traits that a node is handed without
//! knowing which implementation it got (DESIGN.md, "Data flow").
//!
//! - [`FrameSource`]: one camera. [`FrameSource::next_frame`] gives the next [`Frame`] (a grey
//!   [`Image<u8>`](visnav_image::Image) and its time in ns), `Ok(None)` at the end.
//! - [`StereoSource`]: a stereo head. [`StereoSource::capture`] gives the next [`StereoFrame`].
//!
//! Both are object-safe (`Box<dyn StereoSource + Send>`) and implemented for `Box<T>`, so the
//! runtime picks an implementation from the command line and hands it on.
//!
//! | implementation | trait | feature |
//! |---|---|---|
//! | [`ImageFiles`]: a list of image files | [`FrameSource`] | none |
//! | [`StereoImageFiles`]: two lists, left and right | [`StereoSource`] | none |
//! | [`SequenceFiles`]: the frames of a `sequence.json` ([`SequenceManifest`]) | [`FrameSource`] | none |
//! | [`OnOffSetFiles`]: the lander's on/off sets of a `sets.json` ([`SetsManifest`]) | its own [`OnOffSetFiles::next_set`] | none |
//! | `RecordedFrames` / `RecordedStereo`: image channels of an MCAP recording that `FrameRecorder` wrote | both | `recording` (on by default) |
//! | `V4l2Camera` / `V4l2StereoPair`: V4L2 cameras, mmap streaming | both | `v4l` (needs libclang to build) |
//! | the simulator's rendered cameras | both | in `visnav-sim`, not here |
//!
//! Cameras and files share one conversion to grey, [`gray_from_buffer`]: a V4L2 buffer in any
//! [`PixelFormat`] (GREY, YUYV, RGB24, BGR24, MJPEG) becomes the same grey image that loading
//! the equivalent file gives.
//!
//! ```
//! use visnav_image::{Image, save_u8};
//! use visnav_io::source::{FrameSource, ImageFiles, StereoImageFiles, StereoSource};
//!
//! let dir = std::env::temp_dir().join(format!("visnav-source-doc-{}", std::process::id()));
//! std::fs::create_dir_all(&dir)?;
//! let (mut left, mut right) = (Vec::new(), Vec::new());
//! for k in 0..3u8 {
//!     let image = Image::from_vec(4, 2, 1, vec![k; 8])?;
//!     for (side, list) in [("left", &mut left), ("right", &mut right)] {
//!         let path = dir.join(format!("{side}-{k}.png"));
//!         save_u8(&path, &image.view())?;
//!         list.push(path);
//!     }
//! }
//! // One camera: frames in order, 100 ms apart.
//! let mut camera = ImageFiles::new(left.clone(), 100_000_000);
//! let mut times = Vec::new();
//! while let Some(frame) = camera.next_frame()? {
//!     times.push(frame.time_ns);
//! }
//! assert_eq!(times, [0, 100_000_000, 200_000_000]);
//!
//! // A stereo head, boxed as a node would be handed it.
//! let mut head: Box<dyn StereoSource + Send> =
//!     Box::new(StereoImageFiles::new(left, right, 100_000_000)?);
//! let pair = head.capture()?.expect("three pairs");
//! assert_eq!(pair.right.image.as_slice(), &[0; 8]);
//! # std::fs::remove_dir_all(&dir).ok();
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod error;
mod files;
mod frame;
mod pixel_format;
#[cfg(feature = "recording")]
mod recorded;
mod sequence;
mod sets;
#[cfg(feature = "v4l")]
mod v4l2;

pub use error::SourceError;
pub use files::{ImageFiles, StereoImageFiles};
pub use frame::{Frame, StereoFrame};
pub use pixel_format::{PixelFormat, gray_from_buffer};
#[cfg(feature = "recording")]
pub use recorded::{
    FrameChannel, FrameRecorder, GRAY_IMAGE_ENCODING, GRAY_IMAGE_SCHEMA, RecordedFrames,
    RecordedStereo, camera_topic, decode_gray_image, encode_gray_image,
};
pub use sequence::{SequenceCamera, SequenceFiles, SequenceFrame, SequenceManifest};
pub use sets::{ConstellationSpec, OnOffSet, OnOffSetFiles, OnOffSetPaths, SetsManifest};
#[cfg(feature = "v4l")]
pub use v4l2::{CameraConfig, StereoPairConfig, V4l2Camera, V4l2StereoPair};

/// A source of grey frames from one camera: a device, files, a recording or the simulator.
pub trait FrameSource {
    /// The next frame; `Ok(None)` when the source has ended (the last file, the end of the
    /// recording). An error concerns this frame only where the implementation says so (a
    /// file that does not load); the caller decides whether to go on.
    ///
    /// # Errors
    /// [`SourceError`], naming the file, topic or device.
    fn next_frame(&mut self) -> Result<Option<Frame>, SourceError>;

    /// What this source is, for logs (`V4L2 /dev/video0 640x480 YUYV`, `3 image files`).
    fn describe(&self) -> String;
}

/// A source of stereo pairs: two cameras, two lists of files, a recording or the simulator.
pub trait StereoSource {
    /// The next pair; `Ok(None)` when the source has ended.
    ///
    /// # Errors
    /// [`SourceError`], naming the file, topic or device.
    fn capture(&mut self) -> Result<Option<StereoFrame>, SourceError>;

    /// What this source is, for logs.
    fn describe(&self) -> String;
}

impl<T: FrameSource + ?Sized> FrameSource for Box<T> {
    fn next_frame(&mut self) -> Result<Option<Frame>, SourceError> {
        (**self).next_frame()
    }

    fn describe(&self) -> String {
        (**self).describe()
    }
}

impl<T: StereoSource + ?Sized> StereoSource for Box<T> {
    fn capture(&mut self) -> Result<Option<StereoFrame>, SourceError> {
        (**self).capture()
    }

    fn describe(&self) -> String {
        (**self).describe()
    }
}

/// Loads an image file as grey, exactly as `visnav localize stereo` always has.
pub(crate) fn load_gray(path: &std::path::Path) -> Result<visnav_image::Image<u8>, SourceError> {
    visnav_image::load_gray_u8(path).map_err(|source| SourceError::Image {
        path: path.to_path_buf(),
        source,
    })
}
