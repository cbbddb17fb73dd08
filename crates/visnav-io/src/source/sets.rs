//! The lander's on/off sets: `sets.json`, the input of `visnav localize stereo` (DESIGN.md).
//!
//! ```json
//! {"frames": [{"left_on": "l1.png", "left_off": "l0.png", "right_on": "r1.png", "right_off": "r0.png"}],
//!  "constellation": {"kind": "line", "lbm_m": 0.10, "lmf_m": 0.30}}
//! ```
//!
//! Each set is the two cameras' images with the rover's LEDs on and with them off (the marker
//! board blinks them). Image paths are relative to the manifest's folder; unknown keys are
//! ignored; `constellation` is optional.

use std::path::{Path, PathBuf};

use serde::Deserialize;
use visnav_image::Image;

use super::error::{manifest_error, read_text};
use super::{SourceError, load_gray};

/// The LED constellation a sets file may carry.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct ConstellationSpec {
    /// The constellation's kind; `visnav localize stereo` knows `"line"`.
    pub kind: String,
    /// Back LED to middle LED, metres.
    pub lbm_m: f64,
    /// Middle LED to front LED, metres.
    pub lmf_m: f64,
}

/// The four image files of one set, resolved against the manifest's folder.
#[derive(Debug, Clone, PartialEq, Eq, Deserialize)]
pub struct OnOffSetPaths {
    /// Left camera, LEDs on.
    pub left_on: PathBuf,
    /// Left camera, LEDs off.
    pub left_off: PathBuf,
    /// Right camera, LEDs on.
    pub right_on: PathBuf,
    /// Right camera, LEDs off.
    pub right_off: PathBuf,
}

impl OnOffSetPaths {
    fn resolved(self, base: &Path) -> Self {
        Self {
            left_on: base.join(self.left_on),
            left_off: base.join(self.left_off),
            right_on: base.join(self.right_on),
            right_off: base.join(self.right_off),
        }
    }
}

/// A `sets.json` read and its paths resolved.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct SetsManifest {
    /// The sets, in file order. Paths are the manifest's folder joined with the path in the
    /// file, as `visnav localize stereo` has always resolved them (`dir/sets.json` and
    /// `"a.png"` give `dir/a.png`; absolute where the manifest's path is, or where the entry
    /// is absolute).
    pub frames: Vec<OnOffSetPaths>,
    /// The constellation, if the file names one.
    #[serde(default)]
    pub constellation: Option<ConstellationSpec>,
}

impl SetsManifest {
    /// Reads and resolves `path`.
    ///
    /// # Errors
    /// [`SourceError::Io`] if the file cannot be read, [`SourceError::Manifest`] (with line
    /// and column) if it is not JSON of this shape.
    pub fn read(path: impl AsRef<Path>) -> Result<Self, SourceError> {
        let path = path.as_ref();
        let text = read_text(path)?;
        Self::parse(&text, path)
    }

    /// Parses `text` as the manifest at `path` (used to resolve the image paths and to name
    /// the file in errors).
    ///
    /// # Errors
    /// [`SourceError::Manifest`].
    pub fn parse(text: &str, path: &Path) -> Result<Self, SourceError> {
        let raw: SetsManifest = serde_json::from_str(text).map_err(|e| manifest_error(path, &e))?;
        let base = path.parent().unwrap_or(Path::new("."));
        Ok(Self {
            frames: raw.frames.into_iter().map(|f| f.resolved(base)).collect(),
            constellation: raw.constellation,
        })
    }
}

/// One on/off set, loaded grey.
#[derive(Debug, Clone, PartialEq)]
pub struct OnOffSet {
    /// Left camera, LEDs on.
    pub left_on: Image<u8>,
    /// Left camera, LEDs off.
    pub left_off: Image<u8>,
    /// Right camera, LEDs on.
    pub right_on: Image<u8>,
    /// Right camera, LEDs off.
    pub right_off: Image<u8>,
}

/// The sets of a [`SetsManifest`], loaded one at a time with [`visnav_image::load_gray_u8`]
/// (colour files converted with OpenCV's BT.601 weights).
///
/// A set with an image that does not load is an error for that set, naming the file
/// ([`SourceError::Image`]); the next call goes on with the next set. Also an [`Iterator`]
/// of the same items.
#[derive(Debug, Clone)]
pub struct OnOffSetFiles {
    manifest: SetsManifest,
    next: usize,
}

impl OnOffSetFiles {
    /// The sets of `manifest`, in order.
    pub fn new(manifest: SetsManifest) -> Self {
        Self { manifest, next: 0 }
    }

    /// Reads the manifest at `path`.
    ///
    /// # Errors
    /// As [`SetsManifest::read`].
    pub fn open(path: impl AsRef<Path>) -> Result<Self, SourceError> {
        Ok(Self::new(SetsManifest::read(path)?))
    }

    /// The manifest (its constellation, its paths).
    pub fn manifest(&self) -> &SetsManifest {
        &self.manifest
    }

    /// The next set, `None` after the last; an `Err` is that set's only.
    pub fn next_set(&mut self) -> Option<Result<OnOffSet, SourceError>> {
        let paths = self.manifest.frames.get(self.next)?;
        self.next += 1;
        Some(load_set(paths))
    }
}

fn load_set(paths: &OnOffSetPaths) -> Result<OnOffSet, SourceError> {
    // The order `visnav localize stereo` loaded them in: the first failure is the one reported.
    Ok(OnOffSet {
        left_on: load_gray(&paths.left_on)?,
        left_off: load_gray(&paths.left_off)?,
        right_on: load_gray(&paths.right_on)?,
        right_off: load_gray(&paths.right_off)?,
    })
}

impl Iterator for OnOffSetFiles {
    type Item = Result<OnOffSet, SourceError>;

    fn next(&mut self) -> Option<Self::Item> {
        self.next_set()
    }
}
