//! What several missions share: report plots. (Health reports and packet counters are the
//! runtime's: `visnav_bus::node::Bookkeeping`.)

pub mod faults;
pub mod plot;
