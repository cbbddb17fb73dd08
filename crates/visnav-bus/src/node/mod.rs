//! Node lifecycle: what a VisNav node is, how it is driven, recorded and replayed.
//!
//! A [`Node`] is the unit of the runtime (DESIGN.md: `ground`, `lander`, `rover`, `chaser`,
//! `follower`). It is constructed (`new`, the setup: devices opened, maps built), then driven by
//! a [`Runtime`] through [`Node::start`], one [`Node::handle`] per [`Input`] (a message on a
//! topic it subscribes to, or a tick of its period), and [`Node::stop`]. Every call is given the
//! time, `now_ns`, of the runtime's injected [`Clock`]; a node never reads the wall clock, so the
//! same inputs at the same times give the same outputs, bit for bit. That is what makes
//! [`replay`] possible: a [`NodeRecorder`] writes every input (with its time) and every output
//! of a node to MCAP, and [`replay`] feeds the inputs back through a fresh node and compares
//! what it sends with what was recorded.
//!
//! The [`Runtime`] routes outputs to the nodes of the same process directly and, with a
//! [`Transport`] (Zenoh, `crate::transport::ZenohTransport`), to other processes. Without a
//! transport it runs in lockstep on simulated time ([`Runtime::run_lockstep`]), as fast as the
//! nodes compute, which is how `visnav demo` runs the missions in one process.
//!
//! ```
//! use visnav_bus::node::{Input, Node, NodeError, Output, Runtime};
//! use visnav_bus::{Message, NodeId, Telemetry, TelemetryValue};
//!
//! /// Counts its ticks and reports the count.
//! struct Counter(u32);
//! impl Node for Counter {
//!     fn name(&self) -> &str { "counter" }
//!     fn id(&self) -> NodeId { NodeId(7) }
//!     fn subscriptions(&self) -> Vec<String> { vec![] }
//!     fn tick_period_ns(&self) -> u64 { 100_000_000 }
//!     fn handle(&mut self, now_ns: u64, input: &Input, out: &mut Vec<Output>)
//!         -> Result<(), NodeError> {
//!         if let Input::Tick = input {
//!             self.0 += 1;
//!             let value = TelemetryValue { name: "ticks".into(), value: f64::from(self.0) };
//!             out.push(Output::new("visnav/demo/counter/telemetry",
//!                 Message::Telemetry(Telemetry { time_ns: now_ns, values: vec![value] })));
//!         }
//!         Ok(())
//!     }
//! }
//!
//! let mut runtime = Runtime::new();
//! runtime.add(Box::new(Counter(0)), None)?;
//! let mut sent = 0;
//! runtime.run_lockstep(0, 1_000_000_000, |_, _, _| sent += 1)?;
//! assert_eq!(sent, 11); // ticks at 0, 0.1, ..., 1.0 s
//! # Ok::<(), visnav_bus::node::RuntimeError>(())
//! ```

mod bookkeeping;
mod record;
mod runtime;

pub use bookkeeping::{Bookkeeping, HEALTH_PERIOD_NS, NodeStatus, PacketCounts, wire_detail};
pub use record::{
    NodeRecorder, ReplayError, ReplayReport, TICK_TOPIC, recorded_inputs, recorded_outputs, replay,
};
pub use runtime::{
    Runtime, RuntimeError, RuntimeStats, Transport, TransportError, TransportLosses, key_matches,
};

use crate::{Message, NodeId};

/// Where the time comes from. Nodes are handed `now_ns`; only the runtime holds a clock.
pub trait Clock {
    /// Nanoseconds since the clock's epoch.
    fn now_ns(&self) -> u64;
}

/// The system's wall clock, nanoseconds since the UNIX epoch: the same on every process of a
/// machine, so a fix's time of validity means the same to the lander and the rover.
#[derive(Debug, Default, Clone, Copy)]
pub struct SystemClock;

impl Clock for SystemClock {
    fn now_ns(&self) -> u64 {
        std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(0, |d| d.as_nanos() as u64)
    }
}

/// What a node is handed.
#[derive(Debug, Clone, PartialEq)]
#[allow(
    clippy::large_enum_variant,
    reason = "inputs are handed by reference, a few tens per second; boxing the message would \
              cost an allocation per input for nothing"
)]
pub enum Input {
    /// The node's period elapsed.
    Tick,
    /// A message on a topic the node subscribes to.
    Message {
        /// The key it came on.
        topic: String,
        /// The node (process) that sent it.
        sender: NodeId,
        /// The message.
        message: Message,
    },
}

/// What a node sends: a message on a topic.
#[derive(Debug, Clone, PartialEq)]
pub struct Output {
    /// The key, `visnav/{mission}/{vehicle}/{topic}`.
    pub topic: String,
    /// The message.
    pub message: Message,
}

impl Output {
    /// A message for `topic`.
    pub fn new(topic: impl Into<String>, message: Message) -> Self {
        Self {
            topic: topic.into(),
            message,
        }
    }
}

/// Whether a node failed at something or refused an input.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum NodeErrorKind {
    /// It could not do what it was asked (no fix from these images, a device error): logged
    /// and counted as a node error.
    Failed,
    /// It refused an input (the wrong kind of message on a topic, a path it cannot follow):
    /// counted in its health report's `packets_rejected`.
    Refused,
}

/// A node could not do what it was asked; the runtime logs it, counts it and goes on.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("node {node}: {message}")]
pub struct NodeError {
    /// The node's name.
    pub node: String,
    /// Failed or refused.
    pub kind: NodeErrorKind,
    /// What went wrong.
    pub message: String,
}

impl NodeError {
    /// A failure of node `node`.
    pub fn new(node: &str, message: impl std::fmt::Display) -> Self {
        Self {
            node: node.to_owned(),
            kind: NodeErrorKind::Failed,
            message: message.to_string(),
        }
    }

    /// Node `node` refused an input.
    pub fn refused(node: &str, message: impl std::fmt::Display) -> Self {
        Self {
            kind: NodeErrorKind::Refused,
            ..Self::new(node, message)
        }
    }
}

/// A VisNav node: set up when constructed, then driven by a [`Runtime`].
pub trait Node {
    /// A short name (`"rover"`), for logs and recordings.
    fn name(&self) -> &str;
    /// The id its packets carry.
    fn id(&self) -> NodeId;
    /// The keys (or key expressions, see [`key_matches`]) it receives.
    fn subscriptions(&self) -> Vec<String>;
    /// Its tick period, ns (0: no ticks).
    fn tick_period_ns(&self) -> u64;
    /// The key its health reports go to, or `None` (the default) for a node that sends none.
    /// The runtime sends them after a tick, with the node's packet counters
    /// ([`Bookkeeping`]): when [`Node::status`]'s state or reason changed, and at least every
    /// [`HEALTH_PERIOD_NS`].
    fn health_topic(&self) -> Option<String> {
        None
    }
    /// How the node is, for its next health report.
    fn status(&self) -> NodeStatus {
        NodeStatus::nominal()
    }
    /// Called once before the first input.
    fn start(&mut self, now_ns: u64, out: &mut Vec<Output>) -> Result<(), NodeError> {
        let _ = (now_ns, out);
        Ok(())
    }
    /// One input.
    fn handle(
        &mut self,
        now_ns: u64,
        input: &Input,
        out: &mut Vec<Output>,
    ) -> Result<(), NodeError>;
    /// Called once after the last input.
    fn stop(&mut self, now_ns: u64, out: &mut Vec<Output>) -> Result<(), NodeError> {
        let _ = (now_ns, out);
        Ok(())
    }
}
