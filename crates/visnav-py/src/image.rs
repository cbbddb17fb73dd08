//! `visnav.image`: image files read as the `visnav` command line reads them (visnav-image's
//! decoders), so that a Python result can be compared with the CLI's bit for bit.

use crate::arrays::image_array;
use crate::errors::failure;
use pyo3::prelude::*;
use std::path::PathBuf;

/// Reads an image file (PNG, JPEG, PGM/PPM) as uint8 grey HxW, with the decoder and the
/// grey conversion the `visnav` command line uses. (`cv2.imread` decodes JPEG with another
/// IDCT, so its pixels can differ by a grey level; PNG and PGM are identical.)
///
/// Example:
///     >>> grey = visnav.image.load_gray("frame.png")
#[pyfunction]
fn load_gray<'py>(py: Python<'py>, path: PathBuf) -> PyResult<Bound<'py, numpy::PyArray2<u8>>> {
    let image = py
        .detach(|| visnav_image::load_gray_u8(&path))
        .map_err(|e| {
            failure(anyhow::Error::from(e).context(format!("reading {}", path.display())))
        })?;
    image_array(py, &image.view())
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(load_gray, m)?)?;
    Ok(())
}
