//! What several missions share: health reports and report plots.

pub mod health;
pub mod plot;

pub use health::{Counts, health};
