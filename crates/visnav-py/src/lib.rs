//! Python bindings of VisNav: the extension module `visnav._visnav` behind the `visnav`
//! package (`python/visnav/`), built by maturin (`pyproject.toml`).
//!
//! # Example (Python)
//! ```python
//! import cv2, visnav
//! frame = cv2.imread("markers.jpg")                          # borrowed, not copied
//! corners, ids = visnav.aruco.detect(frame, "DICT_6X6_250")  # OpenCV 5.1's shapes
//! cv2.aruco.drawDetectedMarkers(frame, corners, ids)
//! pose = visnav.aruco.estimate_pose(corners[0], 0.07, visnav.camera.read("cam.yml"))
//! ```
//!
//! Build: `maturin build --release -m crates/visnav-py/Cargo.toml` (see `README.md`); the
//! tests are `tests/*.py` (pytest, on the installed wheel), the benchmark
//! `bench/bench_detect.py`.
//!
//! # Layout
//! One Rust module per Python module, each mirroring a crate: `aruco` (visnav-detect's
//! fiducials and visnav-pose's IPPE), `camera` (visnav-geom's camera model, visnav-io's
//! files), `lander` (LED detection and the lander's stereo line fix from visnav-missions),
//! `calib` (visnav-calib), `track` (visnav-track) and `sim` (visnav-sim); `image` reads
//! files as the CLI does. `arrays` turns NumPy arrays into images and points and back;
//! `errors` maps Rust errors onto Python exceptions.
//!
//! # Rules every binding keeps
//! - Images are borrowed from C-contiguous uint8 arrays without a copy; anything else is a
//!   `TypeError` or `ValueError` raised before any computation.
//! - Every computation runs with the GIL released (`Python::detach`), so Python threads run
//!   in parallel with it. The array must not be written by another thread meanwhile (the
//!   same contract as OpenCV's functions, which release the GIL too).
//! - No panic reaches Python: inputs are validated, the library crates return `Result`, and
//!   their errors become `visnav.VisnavError` with the Rust message (anyhow's chain).
//! - Results come back in OpenCV's shapes and dtypes where OpenCV has the same function.

mod arrays;
mod aruco;
mod calib;
mod camera;
mod errors;
mod image;
mod lander;
mod sim;
mod track;

use pyo3::prelude::*;

/// Adds a submodule `name` built by `fill` to `parent`.
fn submodule(
    parent: &Bound<'_, PyModule>,
    name: &str,
    fill: fn(&Bound<'_, PyModule>) -> PyResult<()>,
) -> PyResult<()> {
    let m = PyModule::new(parent.py(), name)?;
    fill(&m)?;
    parent.add_submodule(&m)
}

#[pymodule]
fn _visnav(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("VisnavError", m.py().get_type::<errors::VisnavError>())?;
    submodule(m, "aruco", aruco::register)?;
    submodule(m, "camera", camera::register)?;
    submodule(m, "image", image::register)?;
    submodule(m, "lander", lander::register)?;
    submodule(m, "calib", calib::register)?;
    submodule(m, "track", track::register)?;
    submodule(m, "sim", sim::register)?;
    Ok(())
}
