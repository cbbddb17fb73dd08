//! `visnav.sim`: the simulator (visnav-sim) rendering a scenario's frames with their exact
//! ground truth (camera poses, marker corners, LED pixels, vehicle states), what
//! `visnav sim render` writes to files.

use crate::arrays::image_array;
use crate::camera::Camera;
use crate::errors::{failure, invalid};
use numpy::{PyArray1, PyArrayMethods};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::sync::{Mutex, MutexGuard};
use visnav_geom::CameraModel;
use visnav_sim::scenario::{MISSIONS, Mission, Scenario, SimFrame, Simulation as RustSimulation};

fn lock<T>(m: &Mutex<T>) -> MutexGuard<'_, T> {
    m.lock().unwrap_or_else(std::sync::PoisonError::into_inner)
}

/// A JSON value as Python objects (through the `json` module, so numbers and nesting are
/// exactly what `json.load` of the CLI's `truth.json` gives).
fn py_json<'py>(py: Python<'py>, value: &serde_json::Value) -> PyResult<Bound<'py, PyAny>> {
    let text = serde_json::to_string(value).map_err(failure)?;
    py.import("json")?.call_method1("loads", (text,))
}

/// A built-in scenario as a dict (`visnav sim show MISSION`): a starting point for one's own.
///
/// Example:
///     >>> s = visnav.sim.scenario("follow"); s["frames"] = 10
///     >>> sim = visnav.sim.Simulation(s)
#[pyfunction]
fn scenario<'py>(py: Python<'py>, mission: &str) -> PyResult<Bound<'py, PyAny>> {
    let s = Scenario::default_for(mission).map_err(invalid)?;
    py_json(py, &serde_json::to_value(&s).map_err(failure)?)
}

/// The scenario argument: a built-in name, a dict, JSON text or the path of a JSON file.
fn scenario_arg(obj: &Bound<'_, PyAny>) -> PyResult<Scenario> {
    let py = obj.py();
    if let Ok(d) = obj.cast::<PyDict>() {
        let text: String = py.import("json")?.call_method1("dumps", (d,))?.extract()?;
        return Scenario::from_json(&text).map_err(invalid);
    }
    let Ok(text) = obj.extract::<String>() else {
        return Err(PyTypeError::new_err(
            "scenario must be a built-in name (lander, dock, follow, approach), a dict, JSON \
             text or a path",
        ));
    };
    if MISSIONS.contains(&text.as_str()) {
        return Scenario::default_for(&text).map_err(invalid);
    }
    if text.trim_start().starts_with('{') {
        return Scenario::from_json(&text).map_err(invalid);
    }
    let body = std::fs::read_to_string(&text).map_err(|e| {
        PyValueError::new_err(format!(
            "{text:?} is neither a built-in scenario ({}) nor a readable file: {e}",
            MISSIONS.join(", ")
        ))
    })?;
    Scenario::from_json(&body).map_err(|e| invalid(format!("parsing scenario {text}: {e}")))
}

/// The cameras a scenario renders, by view name (what the renderers are built from).
fn cameras(scenario: &Scenario) -> anyhow::Result<Vec<(&'static str, CameraModel)>> {
    Ok(match &scenario.mission {
        Mission::Lander(m) => {
            let head = m.head.build()?;
            vec![("left", head.left), ("right", head.right)]
        }
        Mission::Dock(m) => vec![("camera", m.camera.model()?)],
        Mission::Follow(m) => vec![("camera", m.camera.model()?)],
        Mission::Approach(m) => {
            let navcams = m.mast.navcams(0.0, 0.0)?;
            vec![("left", navcams.camera), ("right", navcams.camera)]
        }
    })
}

/// One camera's image of a frame and its truth.
///
/// Example:
///     >>> view = next(iter(visnav.sim.Simulation("follow"))).views["camera"]
///     >>> view.image.shape, view.truth["quads"][0]["keypoints_px"]
#[pyclass(module = "visnav.sim", frozen)]
pub(crate) struct View {
    /// The camera's name ("left", "right", "camera").
    #[pyo3(get)]
    camera_name: &'static str,
    /// The grey image, uint8 HxW (a 16-bit sensor's top 8 bits).
    #[pyo3(get)]
    image: Py<PyAny>,
    /// The 16-bit image (uint16 HxW) when the scenario's sensor has 16 bits, else `None`.
    #[pyo3(get)]
    image_u16: Option<Py<PyAny>>,
    /// Exact ground truth: `world_from_camera_r` (rows), `world_from_camera_t_m`, `quads`
    /// (marker corners in pixels), `leds` (pixels), `ground_points`, as in `truth.json`.
    #[pyo3(get)]
    truth: Py<PyAny>,
}

/// A simulated frame: one view per camera and the vehicles' true states.
///
/// Example:
///     >>> frame = visnav.sim.Simulation("lander", frames=2).step()
///     >>> frame.index, frame.time_s, frame.vehicles["leds_on"], list(frame.views)
#[pyclass(module = "visnav.sim", frozen)]
pub(crate) struct Frame {
    /// Frame index.
    #[pyo3(get)]
    index: u32,
    /// Simulation time, seconds.
    #[pyo3(get)]
    time_s: f64,
    /// Views by camera name.
    #[pyo3(get)]
    views: Py<PyDict>,
    /// True vehicle states (mission-specific), as in `truth.json`.
    #[pyo3(get)]
    vehicles: Py<PyAny>,
}

fn frame(py: Python<'_>, f: &SimFrame) -> PyResult<Frame> {
    let views = PyDict::new(py);
    for v in &f.views {
        let image_u16 = match &v.image_u16 {
            Some(wide) => {
                let (w, h) = (wide.width() as usize, wide.height() as usize);
                let mut data = Vec::with_capacity(w * h);
                for row in wide.view().rows() {
                    data.extend_from_slice(row);
                }
                Some(
                    PyArray1::from_vec(py, data)
                        .reshape([h, w])?
                        .into_any()
                        .unbind(),
                )
            }
            None => None,
        };
        let truth = serde_json::to_value(&v.truth).map_err(failure)?;
        let view = View {
            camera_name: v.camera_name,
            image: image_array(py, &v.image.view())?.into_any().unbind(),
            image_u16,
            truth: py_json(py, &truth)?.unbind(),
        };
        views.set_item(v.camera_name, Py::new(py, view)?)?;
    }
    Ok(Frame {
        index: f.index,
        time_s: f.time_s,
        views: views.unbind(),
        vehicles: py_json(py, &f.vehicles)?.unbind(),
    })
}

/// A running simulation of a scenario: iterate over it (or call `step`) for its frames, each
/// rendered deterministically from the scenario's seed, byte for byte what
/// `visnav sim render` writes.
///
/// Example:
///     >>> for frame in visnav.sim.Simulation("follow", frames=3):
///     ...     corners_true = frame.views["camera"].truth["quads"]
///     ...     corners, ids = visnav.aruco.detect(frame.views["camera"].image)
#[pyclass(module = "visnav.sim", frozen)]
pub(crate) struct Simulation {
    inner: Mutex<RustSimulation>,
    scenario_json: serde_json::Value,
    cameras: Vec<(&'static str, CameraModel)>,
}

#[pymethods]
impl Simulation {
    /// `scenario`: a built-in name ("lander", "dock", "follow", "approach"), a dict (as
    /// `scenario()` returns), JSON text or a path; `frames` and `seed` override its own.
    #[new]
    #[pyo3(signature = (scenario, frames = None, seed = None))]
    fn new(
        py: Python<'_>,
        scenario: &Bound<'_, PyAny>,
        frames: Option<u32>,
        seed: Option<u64>,
    ) -> PyResult<Self> {
        let mut s = scenario_arg(scenario)?;
        if let Some(f) = frames {
            s.frames = f;
        }
        if let Some(seed) = seed {
            s.seed = seed;
        }
        let scenario_json = serde_json::to_value(&s).map_err(failure)?;
        let cams = cameras(&s).map_err(invalid)?;
        let inner = py.detach(|| RustSimulation::new(&s)).map_err(invalid)?;
        Ok(Self {
            inner: Mutex::new(inner),
            scenario_json,
            cameras: cams,
        })
    }

    /// The scenario being run, as a dict.
    #[getter]
    fn scenario<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        py_json(py, &self.scenario_json)
    }

    /// The simulated cameras by view name (their true calibration).
    #[getter]
    fn cameras<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for (name, model) in &self.cameras {
            d.set_item(*name, Camera { model: *model })?;
        }
        Ok(d)
    }

    /// The next frame, or `None` after the last.
    fn step(&self, py: Python<'_>) -> PyResult<Option<Frame>> {
        let next = py.detach(|| lock(&self.inner).step()).map_err(failure)?;
        next.map(|f| frame(py, &f)).transpose()
    }

    fn __iter__(slf: PyRef<'_, Self>) -> PyRef<'_, Self> {
        slf
    }

    fn __next__(&self, py: Python<'_>) -> PyResult<Option<Frame>> {
        self.step(py)
    }
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Simulation>()?;
    m.add_class::<Frame>()?;
    m.add_class::<View>()?;
    m.add_function(wrap_pyfunction!(scenario, m)?)?;
    Ok(())
}
