//! Guidance, control and estimation for VisNav's vehicles.
//!
//! - [`brightness`]: the marker board's LED brightness, the Micro-RoSA-2 paper's open-loop law
//!   from distance and a closed loop on the imaged spot (levels `0..=63` as plain `u8`).
//! - [`ekf`]: the rover's pose on the ground from wheel odometry, corrected by external fixes
//!   (the lander's LED fixes in the lander mission), as an extended Kalman filter.
//! - [`guidance`]: pure pursuit of a path on the pose estimate, driving or turning on the spot.
//! - [`path`]: a path of waypoints with an off-track margin; cross-track error and progress.
//! - [`supervisor`]: the rover's safe mode: stop when fixes are stale or the rover leaves the
//!   off-track margin, resume when both are good again.
//!
//! Times are nanoseconds of an injected clock; nothing here reads the wall clock.
#![deny(missing_docs)]

pub mod brightness;
pub mod ekf;
mod error;
pub mod guidance;
pub mod path;
pub mod supervisor;

pub use error::ControlError;
