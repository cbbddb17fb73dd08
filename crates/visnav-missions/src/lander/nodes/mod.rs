//! The runtime's nodes (`visnav_bus::node::Node`): each mission stage as a small stateful object
//! driven with an injected clock, whose inputs and outputs are `visnav_bus` messages. The same
//! node code runs in one process in lockstep (`visnav demo`), as separate processes over Zenoh
//! (`visnav node`, feature `zenoh`), and from a recording (`visnav replay`).
//!
//! The lander mission: [`ground::GroundNode`] plans and sends the path, [`lander::LanderNode`]
//! localizes the rover from its LEDs and sends fixes, [`rover::RoverNode`] follows the path on
//! fused fixes and odometry, and [`vehicle::RoverVehicleNode`] is the simulated rover's wheels,
//! encoders and gyro (the simulator as a source and an actuator, nothing else).

pub mod ground;
pub mod lander;
pub mod rover;
pub mod vehicle;
