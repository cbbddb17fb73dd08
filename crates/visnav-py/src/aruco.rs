//! `visnav.aruco`: square fiducials (every OpenCV ArUco and AprilTag dictionary) and the pose
//! of one marker with both IPPE solutions (visnav-detect's `fiducial`, visnav-pose's
//! `marker`).

use crate::arrays::{Grey, ImageArg, ImageShape, array2, points};
use crate::camera::Camera;
use crate::errors::{failure, invalid};
use numpy::{PyArray1, PyArrayMethods};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyTuple;
use std::sync::{Mutex, MutexGuard};
use visnav_detect::fiducial::{
    Detection, Detector as RustDetector, DetectorConfig, Dictionary as RustDictionary,
};
use visnav_pose::marker::{MarkerPoseConfig, PlanarSolution as RustSolution, solve_square};

/// The dictionary used when none is named: the follow mission's (and OpenCV's tutorials').
const DEFAULT_DICTIONARY: &str = "DICT_6X6_250";

/// A lock that a panic elsewhere cannot make unusable (the data is rebuilt per call anyway).
fn lock<T>(m: &Mutex<T>) -> MutexGuard<'_, T> {
    m.lock().unwrap_or_else(std::sync::PoisonError::into_inner)
}

/// A marker dictionary: one of OpenCV 5.1's predefined ones by name (bit-identical codes), or
/// one read from OpenCV's YAML.
///
/// Example:
///     >>> d = visnav.aruco.Dictionary("DICT_6X6_250")
///     >>> len(d), d.marker_size
///     (250, 6)
#[pyclass(module = "visnav.aruco", frozen, from_py_object)]
#[derive(Clone)]
pub(crate) struct Dictionary {
    inner: RustDictionary,
}

#[pymethods]
impl Dictionary {
    /// The predefined dictionary `name` (OpenCV's name, such as "DICT_6X6_250",
    /// "DICT_ARUCO_ORIGINAL", "DICT_APRILTAG_36h11").
    #[new]
    fn new(name: &str) -> PyResult<Self> {
        Ok(Self {
            inner: RustDictionary::predefined(name).map_err(invalid)?.clone(),
        })
    }

    /// A dictionary from OpenCV's YAML (`nmarkers`, `markersize`, `marker_<i>`), as
    /// `cv2.aruco.Dictionary.writeDictionary` writes it.
    #[staticmethod]
    #[pyo3(signature = (text, name = "custom"))]
    fn from_opencv_yaml(text: &str, name: &str) -> PyResult<Self> {
        Ok(Self {
            inner: RustDictionary::from_opencv_yaml(name, text).map_err(invalid)?,
        })
    }

    /// Every predefined name.
    #[staticmethod]
    fn names() -> Vec<&'static str> {
        RustDictionary::predefined_names()
    }

    /// The dictionary's name.
    #[getter]
    fn name(&self) -> String {
        self.inner.name().to_owned()
    }

    /// Cells per side of the data area (6 for DICT_6X6_250), OpenCV's `markerSize`.
    #[getter]
    fn marker_size(&self) -> usize {
        self.inner.marker_size()
    }

    /// OpenCV's `maxCorrectionBits`.
    #[getter]
    fn max_correction_bits(&self) -> u32 {
        self.inner.max_correction_bits()
    }

    fn __len__(&self) -> usize {
        self.inner.len()
    }

    fn __repr__(&self) -> String {
        format!(
            "visnav.aruco.Dictionary({:?}, {} markers of {}x{})",
            self.inner.name(),
            self.inner.len(),
            self.inner.marker_size(),
            self.inner.marker_size()
        )
    }

    /// The image of marker `id`, `side_px` square, as `cv2.aruco.generateImageMarker` draws
    /// it (bit-identical): uint8, 0 black and 255 white, no quiet zone.
    #[pyo3(signature = (id, side_px, border_bits = 1))]
    fn render<'py>(
        &self,
        py: Python<'py>,
        id: u32,
        side_px: u32,
        border_bits: u32,
    ) -> PyResult<Bound<'py, numpy::PyArray2<u8>>> {
        let pixels = self
            .inner
            .render(id, side_px, border_bits)
            .map_err(invalid)?;
        let side = side_px as usize;
        PyArray1::from_vec(py, pixels).reshape([side, side])
    }
}

/// `Dictionary(name)`, spelled as OpenCV spells it.
///
/// Example:
///     >>> d = visnav.aruco.get_predefined_dictionary("DICT_APRILTAG_36h11")
#[pyfunction]
fn get_predefined_dictionary(name: &str) -> PyResult<Dictionary> {
    Dictionary::new(name)
}

/// The dictionary argument: a `Dictionary` or a predefined name.
fn dictionary_arg(obj: &Bound<'_, PyAny>) -> PyResult<RustDictionary> {
    if let Ok(d) = obj.cast::<Dictionary>() {
        return Ok(d.get().inner.clone());
    }
    let name: String = obj.extract().map_err(|_| {
        pyo3::exceptions::PyTypeError::new_err(
            "dictionary must be a visnav.aruco.Dictionary or a name such as \"DICT_6X6_250\"",
        )
    })?;
    Ok(RustDictionary::predefined(&name).map_err(invalid)?.clone())
}

/// One detected marker with what OpenCV's tuple leaves out.
///
/// Example:
///     >>> for m in visnav.aruco.Detector().detect_markers(frame):
///     ...     print(m.id, m.hamming, m.confidence, m.corners[0])
#[pyclass(module = "visnav.aruco", frozen)]
pub(crate) struct Marker {
    /// The marker's id in its dictionary.
    #[pyo3(get)]
    id: u32,
    /// Data bits that differed from the dictionary's code (corrected).
    #[pyo3(get)]
    hamming: u32,
    /// Decoding confidence in [0, 1]: how far the cell means sit from the black/white
    /// threshold (1: every data cell at least half the contrast away), reduced by corrected
    /// bits.
    #[pyo3(get)]
    confidence: f64,
    corners_px: [[f64; 2]; 4],
}

#[pymethods]
impl Marker {
    /// Corners, (4, 2) float64 pixels, OpenCV's order (top-left, top-right, bottom-right,
    /// bottom-left of the marker) and pixel convention.
    #[getter]
    fn corners<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, numpy::PyArray2<f64>>> {
        array2(
            py,
            self.corners_px.iter().flatten().copied().collect(),
            4,
            2,
        )
    }

    fn __repr__(&self) -> String {
        format!(
            "visnav.aruco.Marker(id={}, hamming={}, confidence={:.3})",
            self.id, self.hamming, self.confidence
        )
    }
}

/// A reusable marker detector: it keeps its buffers between frames, so a video loop allocates
/// nothing after the first frame. Safe to share between threads (calls on one detector take
/// turns; use one detector per thread to run them in parallel).
///
/// Example:
///     >>> det = visnav.aruco.Detector("DICT_6X6_250")
///     >>> corners, ids = det.detect(frame)          # frame: uint8 HxW or HxWx3 (BGR)
///     >>> cv2.aruco.drawDetectedMarkers(frame, corners, ids)
#[pyclass(module = "visnav.aruco", frozen)]
pub(crate) struct Detector {
    detector: Mutex<RustDetector>,
    dictionary: RustDictionary,
}

/// Detects into `found` with `detector`; runs without the GIL.
fn run(
    detector: &mut RustDetector,
    image: ImageShape,
    data: &[u8],
    found: &mut Vec<Detection>,
) -> anyhow::Result<()> {
    let grey = Grey::new(data, image)?;
    detector.detect_into(&grey.view(), found)?;
    Ok(())
}

fn config_from(
    threshold_window_px: Option<usize>,
    threshold_constant: Option<i32>,
    min_side_px: Option<f64>,
    max_levels: Option<usize>,
    error_correction_rate: Option<f64>,
    refine_iterations: Option<usize>,
) -> DetectorConfig {
    let d = DetectorConfig::default();
    DetectorConfig {
        threshold_window_px: threshold_window_px.unwrap_or(d.threshold_window_px),
        threshold_constant: threshold_constant.unwrap_or(d.threshold_constant),
        min_side_px: min_side_px.unwrap_or(d.min_side_px),
        max_levels: max_levels.unwrap_or(d.max_levels),
        error_correction_rate: error_correction_rate.unwrap_or(d.error_correction_rate),
        refine_iterations: refine_iterations.unwrap_or(d.refine_iterations),
        ..d
    }
}

/// OpenCV's outputs: a tuple of (1, 4, 2) float32 corner arrays and an (N,) int32 id array
/// (OpenCV 5.1's shapes; `()` and an empty array when nothing is found).
fn opencv_outputs<'py>(py: Python<'py>, found: &[Detection]) -> PyResult<Bound<'py, PyTuple>> {
    let mut corners = Vec::with_capacity(found.len());
    for d in found {
        let flat: Vec<f32> = d.corners.iter().flatten().map(|&v| v as f32).collect();
        corners.push(PyArray1::from_vec(py, flat).reshape([1, 4, 2])?);
    }
    let ids: Vec<i32> = found
        .iter()
        .map(|d| i32::try_from(d.id).unwrap_or(i32::MAX))
        .collect();
    let corners = PyTuple::new(py, corners)?;
    PyTuple::new(
        py,
        [corners.into_any(), PyArray1::from_vec(py, ids).into_any()],
    )
}

fn markers(found: &[Detection]) -> Vec<Marker> {
    found
        .iter()
        .map(|d| Marker {
            id: d.id,
            hamming: d.hamming,
            confidence: d.confidence,
            corners_px: d.corners,
        })
        .collect()
}

#[pymethods]
impl Detector {
    /// A detector for `dictionary` (a `Dictionary` or a predefined name). The keyword
    /// settings are `visnav_detect::fiducial::DetectorConfig`'s; the defaults suit 640x480 to
    /// 1920x1080 frames.
    #[new]
    #[pyo3(signature = (dictionary = None, *, threshold_window_px = None, threshold_constant = None,
        min_side_px = None, max_levels = None, error_correction_rate = None, refine_iterations = None))]
    fn new(
        dictionary: Option<&Bound<'_, PyAny>>,
        threshold_window_px: Option<usize>,
        threshold_constant: Option<i32>,
        min_side_px: Option<f64>,
        max_levels: Option<usize>,
        error_correction_rate: Option<f64>,
        refine_iterations: Option<usize>,
    ) -> PyResult<Self> {
        let dictionary = match dictionary {
            Some(d) => dictionary_arg(d)?,
            None => RustDictionary::predefined(DEFAULT_DICTIONARY)
                .map_err(invalid)?
                .clone(),
        };
        let config = config_from(
            threshold_window_px,
            threshold_constant,
            min_side_px,
            max_levels,
            error_correction_rate,
            refine_iterations,
        );
        let detector = RustDetector::new(dictionary.clone(), config).map_err(invalid)?;
        Ok(Self {
            detector: Mutex::new(detector),
            dictionary,
        })
    }

    /// The dictionary searched for.
    #[getter]
    fn dictionary(&self) -> Dictionary {
        Dictionary {
            inner: self.dictionary.clone(),
        }
    }

    /// Markers in `image` (uint8, HxW grey or HxWx3 BGR, C-contiguous; borrowed, not
    /// copied), as `cv2.aruco.ArucoDetector.detectMarkers` returns them without its rejected
    /// candidates: `(corners, ids)`, a tuple of (1, 4, 2) float32 arrays and an (N,) int32
    /// array, sorted by id.
    fn detect<'py>(
        &self,
        py: Python<'py>,
        image: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyTuple>> {
        let arg = ImageArg::extract(image, "image")?;
        let data = arg.data()?;
        let mut found = Vec::new();
        py.detach(|| run(&mut lock(&self.detector), arg.shape, data, &mut found))
            .map_err(failure)?;
        opencv_outputs(py, &found)
    }

    /// As `detect`, as `Marker` objects (id, float64 corners, Hamming distance, confidence).
    fn detect_markers(&self, py: Python<'_>, image: &Bound<'_, PyAny>) -> PyResult<Vec<Marker>> {
        let arg = ImageArg::extract(image, "image")?;
        let data = arg.data()?;
        let mut found = Vec::new();
        py.detach(|| run(&mut lock(&self.detector), arg.shape, data, &mut found))
            .map_err(failure)?;
        Ok(markers(&found))
    }

    fn __repr__(&self) -> String {
        format!("visnav.aruco.Detector({:?})", self.dictionary.name())
    }
}

/// Detectors kept between calls of the module's `detect`, one per dictionary name: a call
/// allocates nothing once its dictionary has been used.
static CACHED: Mutex<Vec<(String, RustDetector)>> = Mutex::new(Vec::new());

/// Detects with the cached detector of `dict` (or a fresh one when another thread holds the
/// cache), into `found`.
fn detect_cached(
    dict: &RustDictionary,
    image: ImageShape,
    data: &[u8],
    found: &mut Vec<Detection>,
) -> anyhow::Result<()> {
    let fresh = || RustDetector::new(dict.clone(), DetectorConfig::default());
    let mut cache = match CACHED.try_lock() {
        Ok(c) => c,
        Err(std::sync::TryLockError::Poisoned(p)) => p.into_inner(),
        Err(std::sync::TryLockError::WouldBlock) => return run(&mut fresh()?, image, data, found),
    };
    let slot = match cache.iter().position(|(n, _)| n == dict.name()) {
        Some(i) => i,
        None => {
            cache.push((dict.name().to_owned(), fresh()?));
            cache.len() - 1
        }
    };
    let Some((_, detector)) = cache.get_mut(slot) else {
        anyhow::bail!("detector cache lost its entry");
    };
    run(detector, image, data, found)
}

/// Markers of `dictionary` in `image`, as `Detector(dictionary).detect(image)` (the detector
/// is kept between calls): `(corners, ids)` in OpenCV's shapes.
///
/// Example:
///     >>> corners, ids = visnav.aruco.detect(cv2.imread("markers.jpg"), "DICT_6X6_250")
///     >>> cv2.aruco.drawDetectedMarkers(image, corners, ids)
#[pyfunction]
#[pyo3(signature = (image, dictionary = None))]
fn detect<'py>(
    py: Python<'py>,
    image: &Bound<'py, PyAny>,
    dictionary: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyTuple>> {
    let dict = match dictionary {
        Some(d) => dictionary_arg(d)?,
        None => RustDictionary::predefined(DEFAULT_DICTIONARY)
            .map_err(invalid)?
            .clone(),
    };
    let arg = ImageArg::extract(image, "image")?;
    let data = arg.data()?;
    let mut found = Vec::new();
    py.detach(|| detect_cached(&dict, arg.shape, data, &mut found))
        .map_err(failure)?;
    opencv_outputs(py, &found)
}

/// One planar pose solution of a marker.
///
/// Example:
///     >>> s = visnav.aruco.estimate_pose(corners[0], 0.07, camera).best
///     >>> cv2.drawFrameAxes(frame, camera.camera_matrix, camera.dist_coeffs, s.rvec, s.tvec, 0.035)
#[pyclass(module = "visnav.aruco", frozen)]
#[derive(Clone)]
pub(crate) struct PlanarSolution {
    inner: RustSolution,
}

#[pymethods]
impl PlanarSolution {
    /// Rotation camera_from_marker, (3, 3) float64.
    #[getter(R)]
    fn rotation<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, numpy::PyArray2<f64>>> {
        let r = self.inner.camera_from_marker.rotation.to_rotation_matrix();
        let m = r.matrix();
        let rows: Vec<f64> = (0..3)
            .flat_map(|i| (0..3).map(move |j| m[(i, j)]))
            .collect();
        array2(py, rows, 3, 3)
    }

    /// Translation camera_from_marker (the marker's centre in the camera frame), (3,) metres.
    #[getter]
    fn t_m<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let t = self.inner.camera_from_marker.translation.vector;
        PyArray1::from_vec(py, vec![t.x, t.y, t.z])
    }

    /// OpenCV's `tvec`, (3, 1) metres (the same values as `t_m`).
    #[getter]
    fn tvec<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, numpy::PyArray2<f64>>> {
        let t = self.inner.camera_from_marker.translation.vector;
        array2(py, vec![t.x, t.y, t.z], 3, 1)
    }

    /// OpenCV's `rvec` (Rodrigues vector of R), (3, 1) radians.
    #[getter]
    fn rvec<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, numpy::PyArray2<f64>>> {
        let r = self.inner.rvec;
        array2(py, vec![r.x, r.y, r.z], 3, 1)
    }

    /// RMS reprojection error over the four corners, pixels.
    #[getter]
    fn reprojection_error_px(&self) -> f64 {
        self.inner.reprojection_error_px
    }

    fn __repr__(&self) -> String {
        let t = self.inner.camera_from_marker.translation.vector;
        format!(
            "visnav.aruco.PlanarSolution(t_m=[{:.4}, {:.4}, {:.4}], reprojection_error_px={:.4})",
            t.x, t.y, t.z, self.inner.reprojection_error_px
        )
    }
}

/// Both planar (IPPE) solutions of a square marker, the recommended one first.
///
/// Example:
///     >>> pose = visnav.aruco.estimate_pose(corners[0], 0.07, camera)
///     >>> if not pose.ambiguous: distance_m = numpy.linalg.norm(pose.best.t_m)
#[pyclass(module = "visnav.aruco", frozen)]
pub(crate) struct MarkerPose {
    /// The solution with the lower reprojection error: the one to use.
    #[pyo3(get)]
    best: PlanarSolution,
    /// The other planar solution (the "flip").
    #[pyo3(get)]
    alternative: PlanarSolution,
    /// True when the two errors are too close to call: the recommendation may be the flip.
    #[pyo3(get)]
    ambiguous: bool,
}

#[pymethods]
impl MarkerPose {
    fn __repr__(&self) -> String {
        format!(
            "visnav.aruco.MarkerPose(best={}, ambiguous={})",
            self.best.__repr__(),
            self.ambiguous
        )
    }
}

/// The pose of one square marker of side `marker_length_m` (metres, the black square's outer
/// edge) from its four corners (pixels, OpenCV's order: (4, 2), or (1, 4, 2) as `detect`
/// returns them) seen by `camera`: IPPE's two solutions, each refined, with their
/// reprojection errors (what `cv2.solvePnPGeneric(..., cv2.SOLVEPNP_IPPE_SQUARE)` returns).
///
/// Example:
///     >>> corners, ids = visnav.aruco.detect(image)
///     >>> pose = visnav.aruco.estimate_pose(corners[0], 0.07, camera)
///     >>> pose.best.t_m, pose.alternative.reprojection_error_px
#[pyfunction]
fn estimate_pose(
    py: Python<'_>,
    corners: &Bound<'_, PyAny>,
    marker_length_m: f64,
    camera: PyRef<'_, Camera>,
) -> PyResult<MarkerPose> {
    let pts = points::<2>(corners, "corners")?;
    let corners: [[f64; 2]; 4] = pts.as_slice().try_into().map_err(|_| {
        PyValueError::new_err(format!(
            "corners must hold the 4 corners of one marker, got {} points",
            pts.len()
        ))
    })?;
    if !(marker_length_m.is_finite() && marker_length_m > 0.0) {
        return Err(PyValueError::new_err(format!(
            "marker_length_m must be a positive length in metres, got {marker_length_m}"
        )));
    }
    let model = camera.model;
    let pose = py
        .detach(|| {
            solve_square(
                &model,
                &corners,
                marker_length_m,
                &MarkerPoseConfig::default(),
            )
        })
        .map_err(failure)?;
    Ok(MarkerPose {
        best: PlanarSolution { inner: pose.best },
        alternative: PlanarSolution {
            inner: pose.alternative,
        },
        ambiguous: pose.ambiguous,
    })
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Dictionary>()?;
    m.add_class::<Detector>()?;
    m.add_class::<Marker>()?;
    m.add_class::<PlanarSolution>()?;
    m.add_class::<MarkerPose>()?;
    m.add_function(wrap_pyfunction!(get_predefined_dictionary, m)?)?;
    m.add_function(wrap_pyfunction!(detect, m)?)?;
    m.add_function(wrap_pyfunction!(estimate_pose, m)?)?;
    m.add_function(wrap_pyfunction!(time_rust_detect, m)?)?;
    Ok(())
}

/// For `bench/bench_detect.py`: the median time, nanoseconds, of `repeats` calls of the Rust
/// detector on `image` (after `warmup` calls), timed in Rust inside this process with the GIL
/// released, so that the Python call's overhead is measured against the bare Rust call on the
/// same pixels in the same process. Not part of the API.
#[pyfunction]
#[pyo3(name = "_time_rust_detect", signature = (image, dictionary, repeats, warmup = 20))]
fn time_rust_detect(
    py: Python<'_>,
    image: &Bound<'_, PyAny>,
    dictionary: &Bound<'_, PyAny>,
    repeats: usize,
    warmup: usize,
) -> PyResult<Vec<u64>> {
    let dict = dictionary_arg(dictionary)?;
    let arg = ImageArg::extract(image, "image")?;
    if arg.shape.channels != 1 {
        return Err(PyValueError::new_err(
            "the timing helper takes a grey image",
        ));
    }
    let data = arg.data()?;
    let shape = arg.shape;
    py.detach(|| -> anyhow::Result<Vec<u64>> {
        let view = visnav_image::ImageView::new(data, shape.width, shape.height, 1)?;
        let mut det = RustDetector::new(dict, DetectorConfig::default())?;
        let mut out = Vec::new();
        for _ in 0..warmup {
            det.detect_into(std::hint::black_box(&view), &mut out)?;
        }
        let mut times = Vec::with_capacity(repeats);
        for _ in 0..repeats {
            let t0 = std::time::Instant::now();
            det.detect_into(std::hint::black_box(&view), &mut out)?;
            times.push(t0.elapsed().as_nanos() as u64);
        }
        Ok(times)
    })
    .map_err(failure)
}
