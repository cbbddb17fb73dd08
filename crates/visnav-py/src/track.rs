//! `visnav.track`: normalized cross-correlation (OpenCV's `TM_CCOEFF_NORMED`) and the target
//! tracker of the approach mission (visnav-track; what `visnav track` runs).

use crate::arrays::{Grey, ImageArg};
use crate::errors::{failure, invalid};
use numpy::{PyArray1, PyArrayMethods};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::sync::{Mutex, MutexGuard};
use visnav_track::{
    Method, NccMatcher, TargetSpec, TargetState as RustState, TargetTracker, TrackStatus,
    TrackerConfig,
};

fn lock<T>(m: &Mutex<T>) -> MutexGuard<'_, T> {
    m.lock().unwrap_or_else(std::sync::PoisonError::into_inner)
}

/// `cv2.matchTemplate(image, template, cv2.TM_CCOEFF_NORMED)`: the zero-mean normalized
/// cross-correlation of `template` at every placement in `image` (uint8 grey or BGR), a
/// float32 array of shape (H - h + 1, W - w + 1), within 5e-6 of OpenCV's.
///
/// Example:
///     >>> scores = visnav.track.match_template(frame, patch)
///     >>> y, x = numpy.unravel_index(scores.argmax(), scores.shape)
#[pyfunction]
fn match_template<'py>(
    py: Python<'py>,
    image: &Bound<'py, PyAny>,
    template: &Bound<'py, PyAny>,
) -> PyResult<Bound<'py, numpy::PyArray2<f32>>> {
    let img = ImageArg::extract(image, "image")?;
    let tpl = ImageArg::extract(template, "template")?;
    if tpl.shape.width > img.shape.width || tpl.shape.height > img.shape.height {
        return Err(PyValueError::new_err(format!(
            "template ({}x{}) is larger than image ({}x{})",
            tpl.shape.width, tpl.shape.height, img.shape.width, img.shape.height
        )));
    }
    let (img_data, tpl_data) = (img.data()?, tpl.data()?);
    let (img_shape, tpl_shape) = (img.shape, tpl.shape);
    let (scores, (w, h)) = py
        .detach(|| -> anyhow::Result<(Vec<f32>, (u32, u32))> {
            let image = Grey::new(img_data, img_shape)?;
            let template = Grey::new(tpl_data, tpl_shape)?;
            let mut matcher = NccMatcher::new();
            matcher.set_template(&template.view())?;
            matcher.match_window(&image.view())?;
            Ok((matcher.scores().to_vec(), matcher.scores_size()))
        })
        .map_err(failure)?;
    PyArray1::from_vec(py, scores).reshape([h as usize, w as usize])
}

/// One target's result in one frame.
///
/// Example:
///     >>> for s in tracker.track(frame):
///     ...     print(s.id, s.status, s.position, s.score)
#[pyclass(module = "visnav.track", frozen, get_all)]
pub(crate) struct TargetState {
    /// The caller's identifier.
    id: u32,
    /// "tracking" or "lost".
    status: &'static str,
    /// Centre `(x, y)`, pixels (the last found position when lost).
    centre: (f64, f64),
    /// Image scale relative to the designation frame.
    scale: f64,
    /// The target's box `(x, y, w, h)`, pixels.
    bbox: (f64, f64, f64, f64),
    /// Match score (the NCC peak, or Lucas-Kanade's ZNCC for the pure LK methods).
    score: f32,
    /// True when the template was cut again this frame.
    template_updated: bool,
}

#[pymethods]
impl TargetState {
    /// The centre when tracked, `None` when lost (what `visnav track` prints per frame).
    #[getter]
    fn position(&self) -> Option<(f64, f64)> {
        (self.status == "tracking").then_some(self.centre)
    }

    fn __repr__(&self) -> String {
        format!(
            "visnav.track.TargetState(id={}, status={:?}, centre=({:.3}, {:.3}), score={:.3})",
            self.id, self.status, self.centre.0, self.centre.1, self.score
        )
    }
}

fn state(s: &RustState) -> TargetState {
    TargetState {
        id: s.id,
        status: match s.status {
            TrackStatus::Tracking => "tracking",
            TrackStatus::Lost => "lost",
        },
        centre: s.centre,
        scale: s.scale,
        bbox: (s.bbox.x, s.bbox.y, s.bbox.w, s.bbox.h),
        score: s.score,
        template_updated: s.template_updated,
    }
}

/// The method named as `visnav track --method` names it.
fn method_from_name(name: &str) -> PyResult<Method> {
    match name {
        "best" => Ok(Method::BEST),
        "approach" => Ok(Method::APPROACH),
        _ => Method::from_name(name).ok_or_else(|| {
            PyValueError::new_err(format!(
                "unknown method {name:?}; expected best, approach or one of {}",
                Method::ALL.map(Method::name).join(", ")
            ))
        }),
    }
}

/// A target argument: `(id, (x, y))`, `(id, (x, y), (bx, by, bw, bh))` or a dict with `id`,
/// `xy` and optionally `box` (as `sequence.json` has them).
fn target_spec(obj: &Bound<'_, PyAny>) -> PyResult<TargetSpec> {
    if let Ok(d) = obj.cast::<PyDict>() {
        let get = |k: &str| -> PyResult<Option<Bound<'_, PyAny>>> { d.get_item(k) };
        let id: u32 = get("id")?
            .ok_or_else(|| PyValueError::new_err("a target dict needs \"id\""))?
            .extract()?;
        let xy: [f64; 2] = get("xy")?
            .ok_or_else(|| PyValueError::new_err("a target dict needs \"xy\""))?
            .extract()?;
        let xy = (xy[0], xy[1]);
        let bbox: Option<[f64; 4]> = match get("box")? {
            Some(b) if !b.is_none() => Some(b.extract()?),
            _ => None,
        };
        return Ok(TargetSpec { id, xy, bbox });
    }
    if let Ok((id, xy)) = obj.extract::<(u32, [f64; 2])>() {
        return Ok(TargetSpec {
            id,
            xy: (xy[0], xy[1]),
            bbox: None,
        });
    }
    if let Ok((id, xy, b)) = obj.extract::<(u32, [f64; 2], [f64; 4])>() {
        return Ok(TargetSpec {
            id,
            xy: (xy[0], xy[1]),
            bbox: Some(b),
        });
    }
    Err(PyTypeError::new_err(
        "a target must be (id, (x, y)), (id, (x, y), (x, y, w, h)) or {\"id\", \"xy\", \"box\"}",
    ))
}

/// The target tracker: several designated targets followed through a sequence, with
/// template updates, re-anchoring and a "lost" verdict. `method` as `visnav track --method`
/// ("best", "approach", "ncc", "ncc-magnify", ..., "lk-affine"); `search_size` the NCC search
/// window, pixels (the CLI's `--search`, default 141).
///
/// Example:
///     >>> tr = visnav.track.Tracker("ncc")
///     >>> tr.designate(frame0, [(1, (320.0, 240.0))])
///     >>> for frame in frames: print(tr.track(frame)[0].position)
#[pyclass(module = "visnav.track", frozen)]
pub(crate) struct Tracker {
    inner: Mutex<TargetTracker>,
}

#[pymethods]
impl Tracker {
    #[new]
    #[pyo3(signature = (method = "best", *, template_size = None, search_size = None))]
    fn new(method: &str, template_size: Option<u32>, search_size: Option<u32>) -> PyResult<Self> {
        let m = method_from_name(method)?;
        let mut config = if m == Method::APPROACH {
            TrackerConfig::approach()
        } else {
            TrackerConfig::with_method(m)
        };
        if let Some(t) = template_size {
            config.template_size = (t, t);
        }
        if let Some(s) = search_size {
            config.search_size = (s, s);
        }
        Ok(Self {
            inner: Mutex::new(TargetTracker::new(config).map_err(invalid)?),
        })
    }

    /// Starts tracking `targets` in `frame` (uint8 grey or BGR), replacing earlier ones;
    /// `range_m` is the camera-to-target range in this frame if known.
    #[pyo3(signature = (frame, targets, range_m = None))]
    fn designate(
        &self,
        py: Python<'_>,
        frame: &Bound<'_, PyAny>,
        targets: &Bound<'_, PyAny>,
        range_m: Option<f64>,
    ) -> PyResult<()> {
        let specs: Vec<TargetSpec> = targets
            .try_iter()?
            .map(|t| target_spec(&t?))
            .collect::<PyResult<_>>()?;
        let arg = ImageArg::extract(frame, "frame")?;
        let data = arg.data()?;
        let shape = arg.shape;
        py.detach(|| -> anyhow::Result<()> {
            let grey = Grey::new(data, shape)?;
            lock(&self.inner).designate(&grey.view(), &specs, range_m)?;
            Ok(())
        })
        .map_err(failure)
    }

    /// Tracks every target into `frame` (the designation frame's size); `range_m` this
    /// frame's range if known. One state per target, in designation order.
    #[pyo3(signature = (frame, range_m = None))]
    fn track(
        &self,
        py: Python<'_>,
        frame: &Bound<'_, PyAny>,
        range_m: Option<f64>,
    ) -> PyResult<Vec<TargetState>> {
        let arg = ImageArg::extract(frame, "frame")?;
        let data = arg.data()?;
        let shape = arg.shape;
        py.detach(|| -> anyhow::Result<Vec<TargetState>> {
            let grey = Grey::new(data, shape)?;
            let mut tracker = lock(&self.inner);
            let states = tracker.track(&grey.view(), range_m)?;
            Ok(states.iter().map(state).collect())
        })
        .map_err(failure)
    }
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<TargetState>()?;
    m.add_class::<Tracker>()?;
    m.add_function(wrap_pyfunction!(match_template, m)?)?;
    Ok(())
}
