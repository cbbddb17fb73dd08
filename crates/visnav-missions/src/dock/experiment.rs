//! The paper's closed-loop experiments on the simulator: x regulation from 0.24 m to 0 and z
//! regulation from 0.855 m to 0.6 m, each with the paper's controller and ours, as nodes on
//! the runtime in lockstep (vehicle, sensor, controller), and the figures the issue asks
//! for: time to within 1 cm, the error held over the last 10 s, and the propellant (total
//! valve-open time).

use super::controller::{ControllerConfig, Design, DockController};
use super::nodes::sensor::DockCamera;
use super::nodes::{ChaserVehicleNode, DockControlNode, DockSensorNode, SimulatedCamera};
use super::sensor::{ChaserPose, DockSensor, dock_detector_config};
use super::simulated::{SharedDock, SimulatedDock, TraceSample};
use anyhow::{Context, Result, anyhow};
use serde::Serialize;
use visnav_bus::node::Runtime;
use visnav_pose::three_led::{ThreeLedConfig, ThreeLedTarget};
use visnav_sim::scenario::{Mission, Scenario};
use visnav_sim::sensor::SensorConfig;
use visnav_sim::vehicles::chaser::ChaserState;

/// Which experiment.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum Experiment {
    /// Lateral regulation: x from 0.24 m to 0 at 0.855 m from the target.
    XRegulation,
    /// Approach regulation: the distance from 0.855 m to 0.6 m.
    ZRegulation,
}

impl Experiment {
    /// Both, in the paper's order.
    pub const ALL: [Experiment; 2] = [Experiment::XRegulation, Experiment::ZRegulation];

    /// A short name (`x_regulation`).
    pub fn name(self) -> &'static str {
        match self {
            Experiment::XRegulation => "x_regulation",
            Experiment::ZRegulation => "z_regulation",
        }
    }

    /// Where the chaser starts (at rest) and where it is sent.
    pub fn start_and_setpoint(self) -> (ChaserState, ChaserPose) {
        match self {
            Experiment::XRegulation => (
                ChaserState {
                    x_m: 0.24,
                    z_m: -0.855,
                    ..ChaserState::default()
                },
                ChaserPose {
                    x_m: 0.0,
                    z_m: -0.855,
                    yaw: 0.0,
                },
            ),
            Experiment::ZRegulation => (
                ChaserState {
                    z_m: -0.855,
                    ..ChaserState::default()
                },
                ChaserPose {
                    x_m: 0.0,
                    z_m: -0.6,
                    yaw: 0.0,
                },
            ),
        }
    }

    /// The regulated coordinate of a state and of the set point, metres.
    fn regulated(self, s: &ChaserState, setpoint: &ChaserPose) -> f64 {
        match self {
            Experiment::XRegulation => s.x_m - setpoint.x_m,
            Experiment::ZRegulation => s.z_m - setpoint.z_m,
        }
    }
}

/// Settings of a run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunConfig {
    /// Length of the run, seconds.
    pub duration_s: f64,
    /// The noise seed.
    pub seed: u64,
}

impl Default for RunConfig {
    fn default() -> Self {
        Self {
            duration_s: 30.0,
            seed: 7,
        }
    }
}

/// A run's figures.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RunFigures {
    /// First time after which the regulated error stays within 1 cm, seconds (`None`: never).
    pub time_to_1cm_s: Option<f64>,
    /// Largest regulated error over the last 10 s, millimetres.
    pub hold_error_mm: f64,
    /// Largest error of the other position coordinate over the last 10 s, millimetres.
    pub cross_error_mm: f64,
    /// Largest yaw error over the last 10 s, degrees.
    pub hold_yaw_deg: f64,
    /// Total valve-open time of the eight jets, seconds (the propellant).
    pub propellant_valve_s: f64,
    /// Frames the chaser was simulated for.
    pub frames: usize,
}

/// One run.
#[derive(Debug, Clone, Serialize)]
pub struct RunResult {
    /// The experiment.
    pub experiment: Experiment,
    /// The controller.
    pub design: Design,
    /// The set point.
    pub setpoint: ChaserPose,
    /// The figures.
    pub figures: RunFigures,
    /// The chaser's true state and jets at each frame.
    pub trace: Vec<TraceSample>,
}

/// The simulator scenario of `experiment`: the default dock scenario (640x480 camera,
/// `a = 0.15 m`, `b = 0.10 m`), 10 Hz frames, the noisy sensor, the chaser at rest at the
/// experiment's start.
pub fn scenario(experiment: Experiment, config: &RunConfig) -> Result<Scenario> {
    let mut s = Scenario::default_for("dock").context("the dock scenario")?;
    if !(config.duration_s.is_finite() && config.duration_s > 0.0 && config.duration_s < 3600.0) {
        return Err(anyhow!(
            "a run lasts 0 to 3600 s, not {}",
            config.duration_s
        ));
    }
    s.frame_rate_hz = 10.0;
    s.frames = (config.duration_s * 10.0).round() as u32 + 1;
    s.seed = config.seed;
    s.sensor = SensorConfig::noisy();
    let Mission::Dock(m) = &mut s.mission else {
        return Err(anyhow!("the default dock scenario is not a dock mission"));
    };
    m.start = experiment.start_and_setpoint().0;
    Ok(s)
}

/// The controller of `experiment` with `design`, for the chaser of the default dock
/// scenario.
pub fn controller(experiment: Experiment, design: Design) -> Result<DockController> {
    let scenario = Scenario::default_for("dock").context("the dock scenario")?;
    let Mission::Dock(m) = &scenario.mission else {
        return Err(anyhow!("not a dock scenario"));
    };
    let (_, setpoint) = experiment.start_and_setpoint();
    DockController::new(ControllerConfig::new(design, &m.chaser, setpoint))
}

/// The simulated side of `experiment`: the chaser (vehicle node) and its camera's vision
/// sensor node, fixing at `design`'s rate; and the simulation they share.
pub fn simulated_chaser(
    experiment: Experiment,
    design: Design,
    config: &RunConfig,
) -> Result<(ChaserVehicleNode, DockSensorNode, SharedDock)> {
    let scenario = scenario(experiment, config)?;
    let dock = SimulatedDock::new(&scenario)?;
    let Mission::Dock(m) = &scenario.mission else {
        return Err(anyhow!("not a dock scenario"));
    };
    let target = ThreeLedTarget::new(m.a_m, m.b_m)?;
    let (_, setpoint) = experiment.start_and_setpoint();
    let fix_period_s = ControllerConfig::new(design, &m.chaser, setpoint).fix_period_s;
    let sensor = DockSensor::new(
        *dock.camera(),
        target,
        dock_detector_config(),
        ThreeLedConfig::default(),
    )?;
    let dock = dock.shared();
    let vehicle = ChaserVehicleNode::new(dock.clone());
    let sensor = DockSensorNode::new(
        Box::new(SimulatedCamera::new(dock.clone())),
        sensor,
        (fix_period_s * 1e9).round() as u64,
    );
    Ok((vehicle, sensor, dock))
}

/// Runs `experiment` with `design` in lockstep and measures it.
pub fn run(experiment: Experiment, design: Design, config: &RunConfig) -> Result<RunResult> {
    run_observed(experiment, design, config, |camera| camera, |_, _, _| {})
}

/// [`run`] with the sensor's camera wrapped by `camera` (fault injection) and `observe` seeing
/// every message sent, with the simulated time.
pub fn run_observed(
    experiment: Experiment,
    design: Design,
    config: &RunConfig,
    camera: impl FnOnce(Box<dyn DockCamera>) -> Box<dyn DockCamera>,
    mut observe: impl FnMut(u64, &str, &visnav_bus::Message),
) -> Result<RunResult> {
    let (vehicle, sensor, dock) = simulated_chaser(experiment, design, config)?;
    let sensor = sensor.with_camera(camera);
    let (_, setpoint) = experiment.start_and_setpoint();
    let mut runtime = Runtime::new();
    runtime.add(Box::new(vehicle), None)?;
    runtime.add(Box::new(sensor), None)?;
    runtime.add(
        Box::new(DockControlNode::new(controller(experiment, design)?)),
        None,
    )?;
    let end_ns = (config.duration_s * 1e9).round() as u64;
    let stats = runtime.run_lockstep(0, end_ns, |now, topic, message| {
        observe(now, topic, message);
    })?;
    if stats.node_errors > 0 {
        tracing::warn!(
            "dock {}: {} node errors",
            experiment.name(),
            stats.node_errors
        );
    }
    let trace = dock.borrow().trace().to_vec();
    let figures = figures(experiment, &setpoint, &trace, config.duration_s)?;
    Ok(RunResult {
        experiment,
        design,
        setpoint,
        figures,
        trace,
    })
}

fn figures(
    experiment: Experiment,
    setpoint: &ChaserPose,
    trace: &[TraceSample],
    duration_s: f64,
) -> Result<RunFigures> {
    let last = trace
        .last()
        .ok_or_else(|| anyhow!("the run simulated nothing"))?;
    let errors: Vec<f64> = trace
        .iter()
        .map(|t| experiment.regulated(&t.state, setpoint))
        .collect();
    let mut time_to_1cm_s = None;
    for (k, t) in trace.iter().enumerate().rev() {
        if errors[k].abs() >= 0.01 {
            break;
        }
        time_to_1cm_s = Some(t.time_s);
    }
    let hold_from = duration_s - 10.0;
    let window = trace
        .iter()
        .zip(&errors)
        .filter(|(t, _)| t.time_s >= hold_from);
    let (mut hold, mut cross, mut yaw) = (0.0f64, 0.0f64, 0.0f64);
    for (t, e) in window {
        hold = hold.max(e.abs());
        let other = match experiment {
            Experiment::XRegulation => t.state.z_m - setpoint.z_m,
            Experiment::ZRegulation => t.state.x_m - setpoint.x_m,
        };
        cross = cross.max(other.abs());
        yaw = yaw.max((t.state.yaw - setpoint.yaw).abs());
    }
    Ok(RunFigures {
        time_to_1cm_s,
        hold_error_mm: hold * 1e3,
        cross_error_mm: cross * 1e3,
        hold_yaw_deg: yaw.to_degrees(),
        propellant_valve_s: last.valve_open_total_s,
        frames: trace.len(),
    })
}

/// Both experiments with both controllers.
#[derive(Debug, Clone, Serialize)]
pub struct DockReport {
    /// The runs: x regulation ours, paper; z regulation ours, paper.
    pub runs: Vec<RunResult>,
}

impl DockReport {
    /// The run of `experiment` with `design`.
    pub fn get(&self, experiment: Experiment, design: Design) -> Option<&RunResult> {
        self.runs
            .iter()
            .find(|r| r.experiment == experiment && r.design == design)
    }
}

/// Runs both experiments with both controllers.
pub fn run_all(config: &RunConfig) -> Result<DockReport> {
    let mut runs = Vec::with_capacity(4);
    for experiment in Experiment::ALL {
        for design in [Design::Ours, Design::Paper] {
            runs.push(
                run(experiment, design, config)
                    .with_context(|| format!("{} with {design:?}", experiment.name()))?,
            );
        }
    }
    Ok(DockReport { runs })
}
