//! Health reports: a node's state, reason and packet counters on its health topic.

use visnav_bus::node::Output;
use visnav_bus::{Health, HealthReason, Message, NodeState};

/// A node's packet counters, as its health reports them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Counts {
    /// Packets sent.
    pub sent: u64,
    /// Packets received.
    pub received: u64,
    /// Packets refused.
    pub rejected: u64,
}

/// A health report on `topic`; `detail` is cut to what the message carries (no control
/// characters, at most `visnav_bus::MAX_DETAIL_BYTES` bytes of UTF-8).
pub fn health(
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
