//! The simulated chaser and its camera: one [`Simulation`] of the `dock` scenario, shared by
//! the vehicle node (the actuator: it applies the jets' on-times and moves the chaser) and the
//! sensor node's camera (the source: it hands out the frame rendered at each step).

use anyhow::{Context, Result, anyhow};
use serde::Serialize;
use std::cell::RefCell;
use std::rc::Rc;
use visnav_geom::CameraModel;
use visnav_image::Image;
use visnav_sim::scenario::{DockScenario, Mission, Scenario, Simulation};
use visnav_sim::vehicles::chaser::{ChaserState, JET_COUNT};

/// A frame as a camera gives it.
#[derive(Debug, Clone)]
pub struct CapturedFrame {
    /// When it was exposed, ns.
    pub time_ns: u64,
    /// The IR image.
    pub image: Image<u8>,
}

/// One step of the simulated chaser, for reports.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TraceSample {
    /// Time of the frame, seconds.
    pub time_s: f64,
    /// The chaser's true state at the frame.
    pub state: ChaserState,
    /// Each jet's commanded on-time over the period that ended at this frame, seconds.
    pub valves_on_s: [f64; JET_COUNT],
    /// Total valve-open time so far, seconds.
    pub valve_open_total_s: f64,
}

/// The simulation with its latest frame and the trace of the run.
#[derive(Debug)]
pub struct SimulatedDock {
    sim: Simulation,
    camera: CameraModel,
    scenario: DockScenario,
    period_ns: u64,
    latest: Option<CapturedFrame>,
    trace: Vec<TraceSample>,
}

/// The simulation as the vehicle node and the camera share it (one thread: lockstep or one
/// process's real-time loop).
pub type SharedDock = Rc<RefCell<SimulatedDock>>;

impl SimulatedDock {
    /// The simulation of `scenario` (its mission must be `dock`).
    pub fn new(scenario: &Scenario) -> Result<Self> {
        let Mission::Dock(dock) = &scenario.mission else {
            return Err(anyhow!("the dock simulation needs a dock scenario"));
        };
        let camera = dock.camera.model().context("dock camera")?;
        let sim = Simulation::new(scenario).context("dock simulation")?;
        Ok(Self {
            sim,
            camera,
            scenario: dock.clone(),
            period_ns: (1e9 / scenario.frame_rate_hz).round() as u64,
            latest: None,
            trace: Vec::new(),
        })
    }

    /// Shared, for the nodes.
    pub fn shared(self) -> SharedDock {
        Rc::new(RefCell::new(self))
    }

    /// The camera model.
    pub fn camera(&self) -> &CameraModel {
        &self.camera
    }

    /// The dock scenario.
    pub fn scenario(&self) -> &DockScenario {
        &self.scenario
    }

    /// The frame period, ns.
    pub fn period_ns(&self) -> u64 {
        self.period_ns
    }

    /// Applies `valves_on_s` over the period since the last frame, moves the chaser and
    /// renders the next frame, stamped `now_ns` (the runtime's clock: simulated in lockstep,
    /// the wall clock in real time). `false` when the scenario has no more frames.
    pub fn advance(&mut self, now_ns: u64, valves_on_s: [f64; JET_COUNT]) -> Result<bool> {
        self.sim
            .command_valves(valves_on_s)
            .context("commanding the valves")?;
        let Some(frame) = self.sim.step().context("simulating the dock")? else {
            return Ok(false);
        };
        let chaser = self
            .sim
            .chaser()
            .ok_or_else(|| anyhow!("the dock simulation has no chaser"))?;
        let applied = if self.trace.is_empty() {
            [0.0; JET_COUNT]
        } else {
            valves_on_s
        };
        self.trace.push(TraceSample {
            time_s: frame.time_s,
            state: chaser.state(),
            valves_on_s: applied,
            valve_open_total_s: chaser.total_valve_open_s(),
        });
        let image = frame
            .views
            .into_iter()
            .next()
            .ok_or_else(|| anyhow!("the dock simulation rendered no camera"))?
            .image;
        self.latest = Some(CapturedFrame {
            time_ns: now_ns,
            image,
        });
        Ok(true)
    }

    /// The frame rendered last.
    pub fn latest(&self) -> Option<&CapturedFrame> {
        self.latest.as_ref()
    }

    /// The run so far.
    pub fn trace(&self) -> &[TraceSample] {
        &self.trace
    }
}
