//! Image files as sources: an explicit list of files for one camera, or two lists for a
//! stereo head.

use std::path::PathBuf;

use super::{Frame, FrameSource, SourceError, StereoFrame, StereoSource, load_gray};

/// Frame `index`'s time: `index * period_ns`, saturating (a period that overflows `u64` after
/// 584 years of frames is not worth an error).
pub(crate) fn indexed_time_ns(index: usize, period_ns: u64) -> u64 {
    u64::try_from(index)
        .unwrap_or(u64::MAX)
        .saturating_mul(period_ns)
}

/// A [`FrameSource`] over a list of image files, read in order and converted to grey
/// (colour files with OpenCV's BT.601 weights, as [`visnav_image::load_gray_u8`] does).
///
/// Frame `k` has time `k * period_ns`. A file that does not load is an error for that frame
/// ([`SourceError::Image`], naming the file); the next call goes on with the next file.
#[derive(Debug, Clone)]
pub struct ImageFiles {
    paths: Vec<PathBuf>,
    period_ns: u64,
    next: usize,
}

impl ImageFiles {
    /// The files in `paths`, one frame each, `period_ns` apart.
    pub fn new(paths: Vec<PathBuf>, period_ns: u64) -> Self {
        Self {
            paths,
            period_ns,
            next: 0,
        }
    }

    /// The files, in order.
    pub fn paths(&self) -> &[PathBuf] {
        &self.paths
    }
}

impl FrameSource for ImageFiles {
    fn next_frame(&mut self) -> Result<Option<Frame>, SourceError> {
        let index = self.next;
        let Some(path) = self.paths.get(index) else {
            return Ok(None);
        };
        self.next += 1;
        let image = load_gray(path)?;
        Ok(Some(Frame {
            image,
            time_ns: indexed_time_ns(index, self.period_ns),
        }))
    }

    fn describe(&self) -> String {
        format!("{} image files", self.paths.len())
    }
}

/// A [`StereoSource`] over two lists of image files: pair `k` is `left[k]` and `right[k]`, both
/// with time `k * period_ns`.
///
/// A pair whose images differ in size is an error for that pair
/// ([`SourceError::SizeMismatch`], naming the right file); the next call goes on.
#[derive(Debug, Clone)]
pub struct StereoImageFiles {
    left: ImageFiles,
    right: ImageFiles,
}

impl StereoImageFiles {
    /// The pairs `(left[k], right[k])`, `period_ns` apart.
    ///
    /// # Errors
    /// [`SourceError::UnequalLists`] if the lists differ in length.
    pub fn new(
        left: Vec<PathBuf>,
        right: Vec<PathBuf>,
        period_ns: u64,
    ) -> Result<Self, SourceError> {
        if left.len() != right.len() {
            return Err(SourceError::UnequalLists {
                left: left.len(),
                right: right.len(),
            });
        }
        Ok(Self {
            left: ImageFiles::new(left, period_ns),
            right: ImageFiles::new(right, period_ns),
        })
    }
}

impl StereoSource for StereoImageFiles {
    fn capture(&mut self) -> Result<Option<StereoFrame>, SourceError> {
        let index = self.right.next;
        // Both sides advance even when one fails, so the next call is the next pair.
        let left = self.left.next_frame();
        let right = self.right.next_frame();
        let (Some(left), Some(right)) = (left?, right?) else {
            return Ok(None);
        };
        if left.image.size() != right.image.size() {
            return Err(SourceError::SizeMismatch {
                image: self
                    .right
                    .paths
                    .get(index)
                    .map(|p| p.display().to_string())
                    .unwrap_or_default(),
                expected: left.image.size(),
                found: right.image.size(),
            });
        }
        Ok(Some(StereoFrame { left, right }))
    }

    fn describe(&self) -> String {
        format!("{} stereo pairs of image files", self.left.paths.len())
    }
}
