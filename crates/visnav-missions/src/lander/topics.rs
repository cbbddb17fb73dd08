//! The lander mission's keys on the bus (`visnav/{mission}/{vehicle}/{topic}`,
//! `visnav_bus::transport::key`). A ground station sees the whole mission on `visnav/lander/**`.

/// Every key of the mission.
pub const ALL: &str = "visnav/lander/**";
/// Lander -> rover: the rover's pose fix from the LED line (lander left camera frame).
pub const FIX: &str = "visnav/lander/rover1/fix";
/// Ground -> rover: the path to follow (world frame).
pub const PATH: &str = "visnav/lander/rover1/path";
/// Ground -> all: the designated site.
pub const GOAL: &str = "visnav/lander/rover1/goal";
/// Rover vehicle -> rover controller: wheel odometry.
pub const ODOMETRY: &str = "visnav/lander/rover1/odometry";
/// Rover controller -> rover vehicle: drive commands.
pub const COMMAND: &str = "visnav/lander/rover1/command";
/// Rover vehicle -> rover controller: the local hazard sensor's range to the nearest obstacle
/// ahead (`RangeReading`).
pub const HAZARD: &str = "visnav/lander/rover1/hazard";
/// Rover controller -> ground: estimate, mode, progress (`RoverStatus`).
pub const STATUS: &str = "visnav/lander/rover1/status";
/// Rover controller -> ground: state (driving, safe mode and why).
pub const ROVER_HEALTH: &str = "visnav/lander/rover1/health";
/// Simulated rover vehicle -> simulated lander camera and evaluation: the true pose (world
/// frame). Simulation only: on hardware the cameras see the rover itself.
pub const TRUTH: &str = "visnav/lander/rover1/truth";
/// Lander -> ground: state.
pub const LANDER_HEALTH: &str = "visnav/lander/lander/health";
/// Ground -> all: state.
pub const GROUND_HEALTH: &str = "visnav/lander/ground/health";

/// Who may publish what: each role (a process, `visnav node NAME`) and the keys its nodes
/// send, for the secured bus's access control (`visnav bus credentials`). The rover's
/// process holds both its controller and its vehicle, so only it may send drive commands.
pub const PUBLISHERS: &[(&str, &[&str])] = &[
    ("ground", &[GOAL, PATH, GROUND_HEALTH]),
    ("lander", &[FIX, LANDER_HEALTH]),
    (
        "rover",
        &[ODOMETRY, COMMAND, HAZARD, STATUS, ROVER_HEALTH, TRUTH],
    ),
];
