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
pub mod topics;
pub mod vehicle;

use visnav_bus::node::Output;
use visnav_bus::{Health, HealthReason, Message, NodeState};

/// A node's packet counters, as its health reports them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub(crate) struct Counts {
    pub sent: u64,
    pub received: u64,
    pub rejected: u64,
}

/// A health report on `topic`; `detail` is cut to what the message carries (no control
/// characters, at most `visnav_bus::MAX_DETAIL_BYTES` bytes of UTF-8).
pub(crate) fn health(
    topic: &str,
    time_ns: u64,
    state: NodeState,
    reason: HealthReason,
    counts: Counts,
    detail: &str,
) -> Output {
    let detail: String = detail
        .chars()
        .filter(|c| !c.is_control())
        .scan(0usize, |n, c| {
            *n += c.len_utf8();
            (*n <= visnav_bus::MAX_DETAIL_BYTES).then_some(c)
        })
        .collect();
    Output::new(
        topic,
        Message::Health(Health {
            time_ns,
            state,
            reason,
            packets_sent: counts.sent,
            packets_received: counts.received,
            packets_dropped: 0,
            packets_rejected: counts.rejected,
            detail,
        }),
    )
}
