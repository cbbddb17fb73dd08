//! The dock mission (AUDASS): a chaser on an air-bearing table regulates its position and yaw
//! relative to a target from a camera behind an IR-pass filter that sees the target's three IR
//! LEDs, with eight on/off cold-gas jets.
//!
//! Pipeline: [`sensor`] (IR blobs, the three-LED fix with its covariance, the fix message),
//! [`controller`] (three PD loops, the thruster mapping derived from the jets, PWM; holding the
//! estimate with growing uncertainty when fixes are late, all jets off when they stop),
//! [`simulated`] (the simulator as the chaser and its camera), [`nodes`] (vision sensor,
//! controller and simulated vehicle on the runtime, [`topics`] their keys) and [`experiment`]
//! (the paper's x and z regulation in closed loop, the paper's controller against ours);
//! [`accuracy`] measures the sensor on rendered 1280x1024 frames.
//!
//! Messages: the fix travels as a `PoseFix` (source `DockLeds`, the target in the camera
//! frame, covariance of position and rotation vector) and the jet command as an
//! `ActuatorCommand` with `Actuation::Jets` duty cycles that expire at the end of their
//! control period, both kinds the bus already had for this mission.

pub mod accuracy;
pub mod controller;
pub mod experiment;
pub mod faults;
pub mod nodes;
pub mod sensor;
pub mod simulated;
pub mod topics;

pub use controller::{ControllerConfig, Design, DockController, JetCommand, Mode};
pub use experiment::{
    DockReport, Experiment, RunConfig, RunFigures, RunResult, controller, run, run_all,
    simulated_chaser,
};
pub use sensor::{ChaserPose, DockFix, DockSensor, dock_detector_config, pose_fix_message};
pub use simulated::{SharedDock, SimulatedDock};
