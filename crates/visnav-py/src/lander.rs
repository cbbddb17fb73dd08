//! `visnav.lander`: the Micro-RoSA-2 lander's rover localization. LED detection on an on/off
//! pair (visnav-detect's `led`) and the stereo fix of the rover's LED line (visnav-missions'
//! `LanderLocalizer`, what `visnav localize stereo` runs).

use crate::arrays::{Grey, ImageArg, ImageShape, array2, points_array};
use crate::camera::StereoCalibration;
use crate::errors::{failure, invalid};
use numpy::PyArray1;
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use std::path::PathBuf;
use std::sync::{Mutex, MutexGuard};
use visnav_detect::led::{
    Config as LedConfig, LedBlob as RustBlob, LedDetector as RustLedDetector,
};
use visnav_missions::lander::LanderLocalizer;
use visnav_missions::lander::localizer::rig_from_calibration;
use visnav_pose::constellation::{LineConstellation, LineFix as RustFix};

fn lock<T>(m: &Mutex<T>) -> MutexGuard<'_, T> {
    m.lock().unwrap_or_else(std::sync::PoisonError::into_inner)
}

/// One detected LED.
///
/// Example:
///     >>> b = visnav.lander.detect_leds(on, off)[0]
///     >>> b.centroid_px, b.pixel_count, b.peak
#[pyclass(module = "visnav.lander", frozen, get_all)]
pub(crate) struct LedBlob {
    /// Intensity-weighted centroid `(x, y)`, pixels (OpenCV's convention).
    centroid_px: (f64, f64),
    /// Brightest difference value in the blob.
    peak: u8,
    /// Sum of the blob's difference values.
    sum: u64,
    /// Pixels in the blob.
    pixel_count: u32,
    /// Bounding box `(x, y, width, height)`, pixels.
    bbox: (u32, u32, u32, u32),
    /// Bounding-box elongation (long side over short side).
    elongation: f64,
    /// Index of the merged region this blob was split from, or `None`.
    split_from: Option<u32>,
}

#[pymethods]
impl LedBlob {
    fn __repr__(&self) -> String {
        format!(
            "visnav.lander.LedBlob(centroid_px=({:.3}, {:.3}), peak={}, pixel_count={})",
            self.centroid_px.0, self.centroid_px.1, self.peak, self.pixel_count
        )
    }
}

fn blob(b: &RustBlob) -> LedBlob {
    LedBlob {
        centroid_px: (b.centroid_px[0], b.centroid_px[1]),
        peak: b.peak,
        sum: b.sum,
        pixel_count: b.pixel_count,
        bbox: (b.bbox.x, b.bbox.y, b.bbox.width, b.bbox.height),
        elongation: b.elongation,
        split_from: b.split_from,
    }
}

/// A reusable LED detector (keeps its buffers between frames).
///
/// Example:
///     >>> det = visnav.lander.LedDetector(expected_leds=3)
///     >>> blobs = det.detect_pair(on, off)      # LEDs lit in `on`, dark in `off`
///     >>> [b.centroid_px for b in blobs]
#[pyclass(module = "visnav.lander", frozen)]
pub(crate) struct LedDetector {
    inner: Mutex<RustLedDetector>,
}

/// Two image arguments of one size (grey or BGR).
fn pair<'py>(
    a: &Bound<'py, PyAny>,
    a_name: &str,
    b: &Bound<'py, PyAny>,
    b_name: &str,
) -> PyResult<(ImageArg<'py>, ImageArg<'py>)> {
    let a = ImageArg::extract(a, a_name)?;
    let b = ImageArg::extract(b, b_name)?;
    if a.shape.size() != b.shape.size() {
        return Err(PyValueError::new_err(format!(
            "{a_name} is {}x{} but {b_name} is {}x{}",
            a.shape.width, a.shape.height, b.shape.width, b.shape.height
        )));
    }
    Ok((a, b))
}

#[pymethods]
impl LedDetector {
    /// A detector for `expected_leds` LEDs of about `expected_pixels_per_led` pixels each
    /// (visnav-detect's `led::Config::new`; the other settings at their defaults).
    #[new]
    #[pyo3(signature = (expected_leds = 3, expected_pixels_per_led = 12))]
    fn new(expected_leds: u32, expected_pixels_per_led: u32) -> PyResult<Self> {
        let config = LedConfig::new(expected_leds, expected_pixels_per_led).map_err(invalid)?;
        Ok(Self {
            inner: Mutex::new(RustLedDetector::new(config).map_err(invalid)?),
        })
    }

    /// LEDs that are lit in `on` and dark in `off` (uint8 grey or BGR, one size): the blobs of
    /// the saturating difference `on - off`, largest first.
    fn detect_pair(
        &self,
        py: Python<'_>,
        on: &Bound<'_, PyAny>,
        off: &Bound<'_, PyAny>,
    ) -> PyResult<Vec<LedBlob>> {
        let (on, off) = pair(on, "on", off, "off")?;
        let (on_data, off_data) = (on.data()?, off.data()?);
        let (on_shape, off_shape) = (on.shape, off.shape);
        py.detach(|| -> anyhow::Result<Vec<LedBlob>> {
            let on = Grey::new(on_data, on_shape)?;
            let off = Grey::new(off_data, off_shape)?;
            let mut det = lock(&self.inner);
            let found = det.detect_differential(&on.view(), &off.view())?;
            Ok(found.blobs.iter().map(blob).collect())
        })
        .map_err(failure)
    }

    /// Bright spots in one image of an IR-filtered camera (the dock mission), largest first.
    fn detect_ir(&self, py: Python<'_>, image: &Bound<'_, PyAny>) -> PyResult<Vec<LedBlob>> {
        let arg = ImageArg::extract(image, "image")?;
        let data = arg.data()?;
        let shape = arg.shape;
        py.detach(|| -> anyhow::Result<Vec<LedBlob>> {
            let grey = Grey::new(data, shape)?;
            let mut det = lock(&self.inner);
            let found = det.detect_ir(&grey.view())?;
            Ok(found.blobs.iter().map(blob).collect())
        })
        .map_err(failure)
    }
}

/// LEDs lit in `on` and dark in `off`: `LedDetector(expected_leds).detect_pair(on, off)`.
///
/// Example:
///     >>> blobs = visnav.lander.detect_leds(left_on, left_off)
#[pyfunction]
#[pyo3(signature = (on, off, expected_leds = 3, expected_pixels_per_led = 12))]
fn detect_leds(
    py: Python<'_>,
    on: &Bound<'_, PyAny>,
    off: &Bound<'_, PyAny>,
    expected_leds: u32,
    expected_pixels_per_led: u32,
) -> PyResult<Vec<LedBlob>> {
    LedDetector::new(expected_leds, expected_pixels_per_led)?.detect_pair(py, on, off)
}

/// The rover's LED line in the left camera frame.
///
/// Example:
///     >>> fix = visnav.lander.Localizer("stereo.yml").fix(left_on, left_off, right_on, right_off)
///     >>> fix.position_m, fix.heading, numpy.sqrt(numpy.diag(fix.covariance))
#[pyclass(module = "visnav.lander", frozen)]
pub(crate) struct LineFix {
    inner: RustFix,
    /// How it was obtained: "pair" (all three LEDs separate in both images, the paper's
    /// method) or "merged" (LEDs merged in an image: the line's pose fitted to the blobs).
    #[pyo3(get)]
    mode: &'static str,
}

#[pymethods]
impl LineFix {
    /// The middle LED's position, (3,) metres.
    #[getter]
    fn position_m<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_vec(py, self.inner.position_in_left_m.to_vec())
    }

    /// The unit heading from the back LED to the front one, (3,).
    #[getter]
    fn heading<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_vec(py, self.inner.heading_in_left.to_vec())
    }

    /// The back, middle and front LEDs, (3, 3) metres (one row each).
    #[getter]
    fn leds_m<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, numpy::PyArray2<f64>>> {
        points_array(py, &self.inner.leds_in_left_m)
    }

    /// RMS distance of the LEDs from the fitted line model, metres.
    #[getter]
    fn residual_m(&self) -> f64 {
        self.inner.residual_m
    }

    /// Measured back-middle and middle-front distances, (2,) metres.
    #[getter]
    fn segment_lengths_m<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_vec(py, self.inner.segment_lengths_m.to_vec())
    }

    /// First-order covariance of (position_m, heading), (6, 6).
    #[getter]
    fn covariance<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, numpy::PyArray2<f64>>> {
        array2(
            py,
            self.inner.covariance.iter().flatten().copied().collect(),
            6,
            6,
        )
    }

    fn __repr__(&self) -> String {
        let p = self.inner.position_in_left_m;
        format!(
            "visnav.lander.LineFix(position_m=[{:.4}, {:.4}, {:.4}], residual_m={:.5}, mode={:?})",
            p[0], p[1], p[2], self.inner.residual_m, self.mode
        )
    }
}

/// The localizer, built at the first fix when the calibration has no image size (as
/// stereoCalibrate's files often have none: the first image's size is used, as the CLI does).
struct LocalizerState {
    calibration: visnav_io::StereoCalibration,
    line: LineConstellation,
    built: Option<(ImageShape, LanderLocalizer)>,
}

impl LocalizerState {
    fn localizer(&mut self, shape: ImageShape) -> anyhow::Result<&mut LanderLocalizer> {
        if let Some(size) = self.calibration.image_size
            && size != shape.size()
        {
            anyhow::bail!(
                "the images are {}x{}, the calibration {}x{}",
                shape.width,
                shape.height,
                size.0,
                size.1
            );
        }
        match &mut self.built {
            Some((s, _)) if s.size() != shape.size() => anyhow::bail!(
                "the images are {}x{}, the earlier ones {}x{}",
                shape.width,
                shape.height,
                s.width,
                s.height
            ),
            Some(_) => {}
            None => {
                let rig = rig_from_calibration(&self.calibration, Some(shape.size()))?;
                self.built = Some((shape, LanderLocalizer::new(&rig, self.line)?));
            }
        }
        match &mut self.built {
            Some((_, l)) => Ok(l),
            None => anyhow::bail!("localizer not built"),
        }
    }
}

/// The lander's localizer: LED detection in both on/off pairs, stereo triangulation and the
/// fit of the rover's LED line (back-middle `lbm_m`, middle-front `lmf_m`, metres; default the
/// Micro-RoSA-2 line 0.10, 0.30), what `visnav localize stereo` computes per set.
///
/// Example:
///     >>> loc = visnav.lander.Localizer("stereo.yml")       # or a StereoCalibration
///     >>> fix = loc.fix(left_on, left_off, right_on, right_off)
///     >>> fix.position_m, fix.heading
#[pyclass(module = "visnav.lander", frozen)]
pub(crate) struct Localizer {
    state: Mutex<LocalizerState>,
}

#[pymethods]
impl Localizer {
    /// A localizer for a stereo calibration (a `visnav.camera.StereoCalibration` or the path of
    /// a file `visnav.camera.read_stereo` reads) and an LED line.
    #[new]
    #[pyo3(signature = (calibration, lbm_m = 0.10, lmf_m = 0.30))]
    fn new(
        py: Python<'_>,
        calibration: &Bound<'_, PyAny>,
        lbm_m: f64,
        lmf_m: f64,
    ) -> PyResult<Self> {
        let calibration = if let Ok(s) = calibration.cast::<StereoCalibration>() {
            s.get().inner
        } else if let Ok(path) = calibration.extract::<PathBuf>() {
            py.detach(|| visnav_io::read_stereo(&path))
                .map_err(failure)?
        } else {
            return Err(PyTypeError::new_err(
                "calibration must be a visnav.camera.StereoCalibration or a path",
            ));
        };
        let line = LineConstellation::new(lbm_m, lmf_m).map_err(invalid)?;
        let mut state = LocalizerState {
            calibration,
            line,
            built: None,
        };
        if let Some((width, height)) = calibration.image_size {
            // Build now, so that a bad calibration fails here rather than at the first fix.
            state
                .localizer(ImageShape {
                    width,
                    height,
                    channels: 1,
                })
                .map_err(invalid)?;
        }
        Ok(Self {
            state: Mutex::new(state),
        })
    }

    /// The fix from one on/off set (uint8 grey or BGR images, one size): the rover's LED line
    /// in the left camera frame. Raises `visnav.VisnavError` for a set it cannot solve
    /// (fewer than three LEDs seen, no consistent triangle).
    fn fix(
        &self,
        py: Python<'_>,
        left_on: &Bound<'_, PyAny>,
        left_off: &Bound<'_, PyAny>,
        right_on: &Bound<'_, PyAny>,
        right_off: &Bound<'_, PyAny>,
    ) -> PyResult<LineFix> {
        let (lon, loff) = pair(left_on, "left_on", left_off, "left_off")?;
        let (ron, roff) = pair(right_on, "right_on", right_off, "right_off")?;
        if lon.shape.size() != ron.shape.size() {
            return Err(PyValueError::new_err(
                "the left and right images must have the same size",
            ));
        }
        if let Some(size) = lock(&self.state).calibration.image_size
            && size != lon.shape.size()
        {
            return Err(PyValueError::new_err(format!(
                "the images are {}x{}, the calibration {}x{}",
                lon.shape.width, lon.shape.height, size.0, size.1
            )));
        }
        let data = [lon.data()?, loff.data()?, ron.data()?, roff.data()?];
        let shapes = [lon.shape, loff.shape, ron.shape, roff.shape];
        let fix = py
            .detach(|| -> anyhow::Result<visnav_missions::lander::SetFix> {
                let [a, b, c, d] = [0, 1, 2, 3].map(|i| Grey::new(data[i], shapes[i]));
                let (a, b, c, d) = (a?, b?, c?, d?);
                let mut state = lock(&self.state);
                let localizer = state.localizer(shapes[0])?;
                localizer.fix_set(
                    &a.view(),
                    &b.view(),
                    &c.view(),
                    &d.view(),
                    visnav_missions::lander::MergedLeds::Fit,
                )
            })
            .map_err(failure)?;
        Ok(LineFix {
            inner: fix.fix,
            mode: match fix.mode {
                visnav_missions::lander::FixMode::Pair => "pair",
                visnav_missions::lander::FixMode::Merged => "merged",
                visnav_missions::lander::FixMode::Sequential => "sequential",
            },
        })
    }
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<LedBlob>()?;
    m.add_class::<LedDetector>()?;
    m.add_class::<LineFix>()?;
    m.add_class::<Localizer>()?;
    m.add_function(wrap_pyfunction!(detect_leds, m)?)?;
    Ok(())
}
