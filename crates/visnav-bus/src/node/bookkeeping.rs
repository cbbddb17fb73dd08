//! Node bookkeeping, done once for every node: packet counters and health reports.
//!
//! A node's code is its logic. What every node used to repeat (count what it sent, received and
//! refused; every period, and whenever its state changes, send a [`Health`] report with those
//! counters) is done here, by the [`super::Runtime`] after each call and by [`super::replay`] in
//! the same way, so a replayed node reproduces its health reports too.
//!
//! A node opts in by naming its [`Node::health_topic`] and saying how it is with
//! [`Node::status`]; it refuses an input by returning [`NodeError::refused`], which is counted
//! as `packets_rejected` (and not logged as a failure).

use super::{Input, Node, NodeError, NodeErrorKind, Output};
use crate::{Health, HealthReason, MAX_DETAIL_BYTES, Message, NodeState};

/// How often a node's health is reported, at most, when nothing changes, ns.
pub const HEALTH_PERIOD_NS: u64 = 1_000_000_000;

/// What a node says of itself in its health reports.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct NodeStatus {
    /// Its state.
    pub state: NodeState,
    /// Why it is in that state.
    pub reason: HealthReason,
    /// A short human-readable note (cut to [`MAX_DETAIL_BYTES`], control characters dropped).
    pub detail: String,
}

impl NodeStatus {
    /// Running, nothing to report.
    pub fn nominal() -> Self {
        Self::running(String::new())
    }

    /// Running nominally, with a note.
    pub fn running(detail: impl Into<String>) -> Self {
        Self {
            state: NodeState::Running,
            reason: HealthReason::Nominal,
            detail: detail.into(),
        }
    }
}

/// A node's packet counters.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct PacketCounts {
    /// Messages it sent.
    pub sent: u64,
    /// Messages it was handed.
    pub received: u64,
    /// Messages it refused ([`NodeError::refused`]).
    pub refused: u64,
}

/// One node's counters and health timer.
#[derive(Debug, Clone, Default)]
pub struct Bookkeeping {
    counts: PacketCounts,
    last_report_ns: Option<u64>,
    last_reported: Option<(NodeState, HealthReason)>,
}

impl Bookkeeping {
    /// Nothing counted yet.
    pub fn new() -> Self {
        Self::default()
    }

    /// The counters so far.
    pub fn counts(&self) -> PacketCounts {
        self.counts
    }

    /// Accounts for one call of `node` that put `out` (the call's outputs, appended to) and
    /// returned `result`. `input` is the input handled, or `None` for `start` and `stop`. After
    /// a tick, appends the health report when one is due (the node's state changed since the
    /// last one, or [`HEALTH_PERIOD_NS`] passed); its counters are those before this call.
    pub fn account(
        &mut self,
        node: &dyn Node,
        now_ns: u64,
        input: Option<&Input>,
        result: &Result<(), NodeError>,
        out: &mut Vec<Output>,
    ) {
        if let Some(Input::Message { .. }) = input {
            self.counts.received += 1;
        }
        if let Err(e) = result
            && e.kind == NodeErrorKind::Refused
        {
            self.counts.refused += 1;
        }
        if let (Some(Input::Tick), Some(topic)) = (input, node.health_topic()) {
            let status = node.status();
            let key = (status.state, status.reason);
            let changed = self.last_reported != Some(key);
            let due = self
                .last_report_ns
                .is_none_or(|t| now_ns.saturating_sub(t) >= HEALTH_PERIOD_NS);
            if changed || due {
                if changed {
                    tracing::info!(
                        "{}: {:?} ({:?}) {}",
                        node.name(),
                        status.state,
                        status.reason,
                        status.detail
                    );
                }
                self.last_report_ns = Some(now_ns);
                self.last_reported = Some(key);
                out.push(Output::new(
                    topic,
                    Message::Health(Health {
                        time_ns: now_ns,
                        state: status.state,
                        reason: status.reason,
                        packets_sent: self.counts.sent,
                        packets_received: self.counts.received,
                        packets_dropped: 0,
                        packets_rejected: self.counts.refused,
                        packets_unauthorized: 0,
                        detail: wire_detail(&status.detail),
                    }),
                ));
            }
        }
        self.counts.sent += out.len() as u64;
    }
}

/// `detail` as a health message carries it: no control characters, at most
/// [`MAX_DETAIL_BYTES`] bytes of UTF-8 (cut at a character boundary).
pub fn wire_detail(detail: &str) -> String {
    detail
        .chars()
        .filter(|c| !c.is_control())
        .scan(0usize, |n, c| {
            *n += c.len_utf8();
            (*n <= MAX_DETAIL_BYTES).then_some(c)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::NodeId;

    /// Refuses anything but ticks; its state follows a flag.
    struct Picky {
        safe: bool,
    }

    impl Node for Picky {
        fn name(&self) -> &str {
            "picky"
        }
        fn id(&self) -> NodeId {
            NodeId(5)
        }
        fn subscriptions(&self) -> Vec<String> {
            vec!["x".into()]
        }
        fn tick_period_ns(&self) -> u64 {
            100_000_000
        }
        fn health_topic(&self) -> Option<String> {
            Some("picky/health".into())
        }
        fn status(&self) -> NodeStatus {
            if self.safe {
                NodeStatus {
                    state: NodeState::SafeMode,
                    reason: HealthReason::Hazard,
                    detail: "stop\u{7}ped".into(),
                }
            } else {
                NodeStatus::running("fine")
            }
        }
        fn handle(
            &mut self,
            _now_ns: u64,
            input: &Input,
            out: &mut Vec<Output>,
        ) -> Result<(), NodeError> {
            match input {
                Input::Tick => {
                    out.push(Output::new(
                        "picky/out",
                        Message::Telemetry(crate::Telemetry {
                            time_ns: 0,
                            values: Vec::new(),
                        }),
                    ));
                    Ok(())
                }
                Input::Message { .. } => Err(NodeError::refused("picky", "not for me")),
            }
        }
    }

    fn health_of(out: &[Output]) -> Option<&Health> {
        out.iter().find_map(|o| match &o.message {
            Message::Health(h) => Some(h),
            _ => None,
        })
    }

    #[test]
    fn reports_on_change_and_every_period_with_the_counts_before_the_call() {
        let mut node = Picky { safe: false };
        let mut books = Bookkeeping::new();
        let message = Input::Message {
            topic: "x".into(),
            sender: NodeId(1),
            message: Message::Telemetry(crate::Telemetry {
                time_ns: 0,
                values: Vec::new(),
            }),
        };
        let mut reports = Vec::new();
        for k in 0..25u64 {
            let now = k * 100_000_000;
            let input = if k % 5 == 4 { &message } else { &Input::Tick };
            if k == 12 {
                node.safe = true;
            }
            let mut out = Vec::new();
            let r = node.handle(now, input, &mut out);
            books.account(&node, now, Some(input), &r, &mut out);
            if let Some(h) = health_of(&out) {
                reports.push((now, h.clone()));
            }
        }
        let times: Vec<u64> = reports.iter().map(|(t, _)| t / 100_000_000).collect();
        // First tick, then each second, and at once when the state changed (tick 12).
        assert_eq!(times, vec![0, 10, 12, 22]);
        let (_, first) = &reports[0];
        assert_eq!((first.packets_sent, first.packets_received), (0, 0));
        let (_, at_10) = &reports[1];
        // Ticks 0-9 less 4 and 9 (messages) each sent one output, plus the first report.
        assert_eq!(at_10.packets_sent, 8 + 1);
        assert_eq!((at_10.packets_received, at_10.packets_rejected), (2, 2));
        assert_eq!(reports[2].1.state, NodeState::SafeMode);
        assert_eq!(reports[2].1.detail, "stopped");
        let counts = books.counts();
        assert_eq!((counts.received, counts.refused), (5, 5));
        assert_eq!(counts.sent, 20 + 4);
    }

    #[test]
    fn detail_is_cut_at_a_character_boundary() {
        let long = "é".repeat(MAX_DETAIL_BYTES);
        let cut = wire_detail(&long);
        assert!(cut.len() <= MAX_DETAIL_BYTES && cut.len() >= MAX_DETAIL_BYTES - 1);
        assert!(cut.chars().all(|c| c == 'é'));
    }
}
