//! The missions: each one's pipeline (library code the CLI, the demo and, later, the runtime's
//! nodes share) and its evaluation on the simulator.

pub mod lander;
pub mod plot;
pub mod traverse;
