//! The VisNav simulator: rendered camera images with exact ground truth, vehicle models and
//! scenario files.
//!
//! Principal types: [`render::Renderer`] draws a [`render::Scene`] (ground plane, textured
//! quads, LEDs) through a full `visnav-geom` camera model and returns [`render::FrameTruth`];
//! [`sensor::SensorConfig`] turns radiance into noisy 8- or 16-bit pixels; the vehicles in
//! [`vehicles`] move things; [`scenario::Simulation`] runs a [`scenario::Scenario`] frame by
//! frame on a simulation clock, deterministically.
//!
//! ```
//! use visnav_sim::scenario::{Scenario, Simulation};
//! let mut scenario = Scenario::default_for("dock").unwrap();
//! scenario.frames = 1;
//! let frame = Simulation::new(&scenario).unwrap().step().unwrap().unwrap();
//! let leds = &frame.views[0].truth.leds;
//! assert_eq!(leds.len(), 3);
//! ```
#![deny(missing_docs)]

pub mod approach;
pub mod blur;
pub mod calibration;
mod error;
pub mod lander;
pub mod led;
pub mod noise;
pub mod patterns;
pub mod relief;
pub mod render;
pub mod rng;
pub mod scenario;
pub mod sensor;
pub mod terrain;
pub mod texture;
pub mod vehicles;

pub use error::SimError;
pub use rng::SimRng;
