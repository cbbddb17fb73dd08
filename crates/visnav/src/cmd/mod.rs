//! One module per subcommand.

pub mod approach;
pub mod calibrate;
pub mod camera;
pub mod demo;
pub mod detect;
pub mod dock;
pub mod follow;
pub mod lander;
pub mod localize;
pub mod marker;
pub mod node;
pub mod replay;
pub mod report;
pub mod sim;
pub mod stereo;
pub mod track;
