//! The runtime: drives nodes, routes their messages within the process and over a transport,
//! records them.

use super::{Bookkeeping, Clock, Input, Node, NodeErrorKind, NodeRecorder, Output};
use crate::{Message, NodeId};
use std::collections::VecDeque;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Duration;

/// A transport failed (opening, declaring, sending).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("transport: {0}")]
pub struct TransportError(pub String);

/// How a runtime reaches the nodes of other processes.
pub trait Transport {
    /// This process's id on the bus: packets it sends carry it, and packets that carry it are
    /// not delivered back (the runtime already delivered them locally).
    fn local_id(&self) -> NodeId;
    /// Receive messages on `key_expr` from now on.
    fn subscribe(&mut self, key_expr: &str) -> Result<(), TransportError>;
    /// Send `message` on `topic`.
    fn publish(&mut self, topic: &str, message: &Message) -> Result<(), TransportError>;
    /// Appends the messages received (as [`Input::Message`]), waiting at most `timeout` for the
    /// first one.
    fn poll(&mut self, timeout: Duration, into: &mut Vec<Input>) -> Result<(), TransportError>;
    /// Packets rejected on decoding and packets known lost (sequence gaps), so far.
    fn losses(&self) -> TransportLosses {
        TransportLosses::default()
    }
}

/// What a transport lost so far.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct TransportLosses {
    /// Packets rejected on decoding (malformed, corrupt, foreign).
    pub rejected: u64,
    /// Packets known lost (its bounded queues overflowed, or sequence gaps).
    pub missed: u64,
    /// Packets refused by the bus's access control: their sender's role may not publish them.
    pub unauthorized: u64,
}

/// What can stop a runtime.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum RuntimeError {
    /// The transport refused a subscription.
    #[error("subscribing {node} to {key}: {source}")]
    Subscribe {
        /// The node.
        node: String,
        /// The key expression.
        key: String,
        /// Why.
        source: TransportError,
    },
    /// A node's start failed: it cannot run.
    #[error(transparent)]
    Start(#[from] super::NodeError),
    /// Invalid arguments.
    #[error("{0}")]
    Invalid(&'static str),
}

/// Counters of a runtime.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct RuntimeStats {
    /// Inputs handed to nodes (ticks and messages).
    pub inputs: u64,
    /// Messages the process's nodes sent.
    pub sent: u64,
    /// Messages received from the transport.
    pub received: u64,
    /// Failures nodes returned (logged; the node goes on).
    pub node_errors: u64,
    /// Inputs nodes refused (counted in their health reports).
    pub refused: u64,
    /// Recording failures (logged; the node goes on unrecorded).
    pub record_errors: u64,
    /// Sends or polls the transport failed (logged).
    pub transport_errors: u64,
    /// Messages dropped because one event set off more than [`MAX_CASCADE`] deliveries.
    pub cascade_drops: u64,
    /// Packets the transport rejected (malformed, corrupt, foreign).
    pub rejected: u64,
    /// Packets the transport knows it lost (its bounded queues overflowed, or the network).
    pub missed: u64,
    /// Packets the transport's access control refused (a sender of the wrong role).
    pub unauthorized: u64,
}

/// The most deliveries one event may cause (a guard against nodes answering each other in a
/// loop).
const MAX_CASCADE: usize = 10_000;

struct Slot {
    node: Box<dyn Node>,
    books: Bookkeeping,
    recorder: Option<NodeRecorder>,
    subscriptions: Vec<String>,
    period_ns: u64,
    next_tick_ns: u64,
}

/// Drives a set of nodes.
pub struct Runtime {
    slots: Vec<Slot>,
    transport: Option<Box<dyn Transport>>,
    stats: RuntimeStats,
    /// Outputs waiting for delivery, with the slot that sent each.
    queue: VecDeque<(usize, Output)>,
    out: Vec<Output>,
}

impl std::fmt::Debug for Runtime {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Runtime")
            .field(
                "nodes",
                &self.slots.iter().map(|s| s.node.name()).collect::<Vec<_>>(),
            )
            .field("transport", &self.transport.is_some())
            .field("stats", &self.stats)
            .finish()
    }
}

impl Default for Runtime {
    fn default() -> Self {
        Self::new()
    }
}

/// Whether `key` matches the key expression `expr`: `/`-separated segments, `*` matches one
/// segment and `**` any number of them (Zenoh's rules for these two wildcards).
pub fn key_matches(expr: &str, key: &str) -> bool {
    fn go(e: &[&str], k: &[&str]) -> bool {
        match (e.first(), k.first()) {
            (None, None) => true,
            (Some(&"**"), _) => go(&e[1..], k) || (!k.is_empty() && go(e, &k[1..])),
            (Some(&"*"), Some(_)) => go(&e[1..], &k[1..]),
            (Some(a), Some(b)) if a == b => go(&e[1..], &k[1..]),
            _ => false,
        }
    }
    let e: Vec<&str> = expr.split('/').collect();
    let k: Vec<&str> = key.split('/').collect();
    go(&e, &k)
}

impl Runtime {
    /// A runtime with no nodes and no transport (lockstep, one process).
    pub fn new() -> Self {
        Self {
            slots: Vec::new(),
            transport: None,
            stats: RuntimeStats::default(),
            queue: VecDeque::new(),
            out: Vec::new(),
        }
    }

    /// A runtime whose nodes also talk to other processes over `transport`.
    pub fn with_transport(transport: Box<dyn Transport>) -> Self {
        Self {
            transport: Some(transport),
            ..Self::new()
        }
    }

    /// Adds a node, recorded by `recorder` if given. Nodes tick in the order they were added.
    pub fn add(
        &mut self,
        node: Box<dyn Node>,
        recorder: Option<NodeRecorder>,
    ) -> Result<(), RuntimeError> {
        let subscriptions = node.subscriptions();
        if let Some(t) = self.transport.as_mut() {
            for key in &subscriptions {
                t.subscribe(key).map_err(|source| RuntimeError::Subscribe {
                    node: node.name().to_owned(),
                    key: key.clone(),
                    source,
                })?;
            }
        }
        self.slots.push(Slot {
            period_ns: node.tick_period_ns(),
            node,
            books: Bookkeeping::new(),
            recorder,
            subscriptions,
            next_tick_ns: 0,
        });
        Ok(())
    }

    /// Receive `key_expr` from the transport for the observer only (a monitor with no node).
    pub fn observe(&mut self, key_expr: &str) -> Result<(), RuntimeError> {
        if let Some(t) = self.transport.as_mut() {
            t.subscribe(key_expr)
                .map_err(|source| RuntimeError::Subscribe {
                    node: "observer".to_owned(),
                    key: key_expr.to_owned(),
                    source,
                })?;
        }
        Ok(())
    }

    /// The counters so far.
    pub fn stats(&self) -> RuntimeStats {
        let mut s = self.stats;
        if let Some(t) = self.transport.as_ref() {
            let losses = t.losses();
            (s.rejected, s.missed, s.unauthorized) =
                (losses.rejected, losses.missed, losses.unauthorized);
        }
        s
    }

    fn record<F: FnOnce(&mut NodeRecorder) -> Result<(), visnav_io::recording::RecordingError>>(
        stats: &mut RuntimeStats,
        slot: &mut Slot,
        f: F,
    ) {
        if let Some(r) = slot.recorder.as_mut()
            && let Err(e) = f(r)
        {
            stats.record_errors += 1;
            tracing::warn!("{}: recording: {e}", slot.node.name());
        }
    }

    /// The slots subscribed to `topic`, except `origin` (a node does not hear itself).
    fn subscribers_of(&self, topic: &str, origin: Option<usize>) -> Vec<usize> {
        (0..self.slots.len())
            .filter(|&j| {
                Some(j) != origin
                    && self.slots[j]
                        .subscriptions
                        .iter()
                        .any(|s| key_matches(s, topic))
            })
            .collect()
    }

    /// Hands `input` to slot `i` and queues what it sends.
    fn call(&mut self, i: usize, now_ns: u64, input: &Input) {
        let Some(slot) = self.slots.get_mut(i) else {
            return;
        };
        self.stats.inputs += 1;
        Self::record(&mut self.stats, slot, |r| r.input(now_ns, input));
        self.out.clear();
        let result = slot.node.handle(now_ns, input, &mut self.out);
        Self::count_error(&mut self.stats, &result);
        slot.books.account(
            slot.node.as_ref(),
            now_ns,
            Some(input),
            &result,
            &mut self.out,
        );
        self.queue_outputs(i, now_ns);
    }

    /// Logs and counts what a node call returned: a failure as a node error, a refusal (which
    /// its health report counts) at debug level.
    fn count_error(stats: &mut RuntimeStats, result: &Result<(), super::NodeError>) {
        match result {
            Ok(()) => {}
            Err(e) if e.kind == NodeErrorKind::Refused => {
                stats.refused += 1;
                tracing::debug!("{e}");
            }
            Err(e) => {
                stats.node_errors += 1;
                tracing::warn!("{e}");
            }
        }
    }

    /// Records what slot `i` just put in `self.out` and queues it for delivery.
    fn queue_outputs(&mut self, i: usize, now_ns: u64) {
        let Some(slot) = self.slots.get_mut(i) else {
            return;
        };
        for o in self.out.drain(..) {
            Self::record(&mut self.stats, slot, |r| r.output(now_ns, &o));
            self.queue.push_back((i, o));
        }
    }

    /// Delivers everything queued (and what that sets off) at `now_ns`.
    fn drain<O: FnMut(u64, &str, &Message)>(&mut self, now_ns: u64, observe: &mut O) {
        let mut delivered = 0usize;
        while let Some((origin, mut output)) = self.queue.pop_front() {
            delivered += 1;
            if delivered > MAX_CASCADE {
                self.stats.cascade_drops += 1 + self.queue.len() as u64;
                self.queue.clear();
                tracing::warn!("runtime: more than {MAX_CASCADE} deliveries for one event");
                break;
            }
            // The transport's refusals belong to the process, not to the node's own logic.
            if let (Message::Health(h), Some(t)) = (&mut output.message, self.transport.as_ref()) {
                h.packets_unauthorized = t.losses().unauthorized;
            }
            observe(now_ns, &output.topic, &output.message);
            self.stats.sent += 1;
            if let Some(t) = self.transport.as_mut()
                && let Err(e) = t.publish(&output.topic, &output.message)
            {
                self.stats.transport_errors += 1;
                tracing::warn!("publishing {}: {e}", output.topic);
            }
            let sender = self.slots.get(origin).map_or(NodeId(0), |s| s.node.id());
            let targets = self.subscribers_of(&output.topic, Some(origin));
            let input = Input::Message {
                topic: output.topic,
                sender,
                message: output.message,
            };
            for j in targets {
                self.call(j, now_ns, &input);
            }
        }
    }

    /// A message from another process.
    fn received<O: FnMut(u64, &str, &Message)>(
        &mut self,
        now_ns: u64,
        input: Input,
        observe: &mut O,
    ) {
        let Input::Message { topic, message, .. } = &input else {
            return;
        };
        self.stats.received += 1;
        observe(now_ns, topic, message);
        let targets = self.subscribers_of(topic, None);
        for j in targets {
            self.call(j, now_ns, &input);
        }
        self.drain(now_ns, observe);
    }

    fn start_all<O: FnMut(u64, &str, &Message)>(
        &mut self,
        now_ns: u64,
        observe: &mut O,
    ) -> Result<(), RuntimeError> {
        for i in 0..self.slots.len() {
            let slot = &mut self.slots[i];
            Self::record(&mut self.stats, slot, |r| r.start(now_ns));
            self.out.clear();
            let result = slot.node.start(now_ns, &mut self.out);
            slot.books
                .account(slot.node.as_ref(), now_ns, None, &result, &mut self.out);
            result?;
            slot.next_tick_ns = now_ns;
            self.queue_outputs(i, now_ns);
        }
        self.drain(now_ns, observe);
        Ok(())
    }

    fn stop_all<O: FnMut(u64, &str, &Message)>(&mut self, now_ns: u64, observe: &mut O) {
        for i in 0..self.slots.len() {
            let slot = &mut self.slots[i];
            self.out.clear();
            let result = slot.node.stop(now_ns, &mut self.out);
            Self::count_error(&mut self.stats, &result);
            slot.books
                .account(slot.node.as_ref(), now_ns, None, &result, &mut self.out);
            self.queue_outputs(i, now_ns);
            if let Some(slot) = self.slots.get_mut(i) {
                Self::record(&mut self.stats, slot, |r| r.stop(now_ns));
            }
        }
        self.drain(now_ns, observe);
    }

    /// Ticks every node whose tick is due at or before `now_ns` (once each).
    fn tick_due<O: FnMut(u64, &str, &Message)>(&mut self, now_ns: u64, observe: &mut O) {
        for i in 0..self.slots.len() {
            let slot = &mut self.slots[i];
            if slot.period_ns == 0 || slot.next_tick_ns > now_ns {
                continue;
            }
            // Catch up without a burst: the next tick is the first period boundary after now.
            let behind = (now_ns - slot.next_tick_ns) / slot.period_ns;
            slot.next_tick_ns += (behind + 1) * slot.period_ns;
            self.call(i, now_ns, &Input::Tick);
            self.drain(now_ns, observe);
        }
    }

    fn next_tick(&self) -> Option<u64> {
        self.slots
            .iter()
            .filter(|s| s.period_ns > 0)
            .map(|s| s.next_tick_ns)
            .min()
    }

    /// Runs on simulated time from `start_ns` to `end_ns` inclusive: every node ticks on its
    /// period, messages are delivered at once, and time jumps from one tick to the next. No
    /// transport is used. `observe` sees every message sent, with its time and topic.
    pub fn run_lockstep<O: FnMut(u64, &str, &Message)>(
        &mut self,
        start_ns: u64,
        end_ns: u64,
        mut observe: O,
    ) -> Result<RuntimeStats, RuntimeError> {
        if end_ns < start_ns {
            return Err(RuntimeError::Invalid("lockstep end before its start"));
        }
        self.start_all(start_ns, &mut observe)?;
        while let Some(t) = self.next_tick()
            && t <= end_ns
        {
            self.tick_due(t, &mut observe);
        }
        self.stop_all(end_ns, &mut observe);
        Ok(self.stats())
    }

    /// Runs in real time on `clock` until `end_ns` (if given) or until `stop` is set, polling
    /// the transport between ticks. `observe` sees every message sent and received.
    pub fn run_realtime<O: FnMut(u64, &str, &Message)>(
        &mut self,
        clock: &dyn Clock,
        end_ns: Option<u64>,
        stop: &AtomicBool,
        mut observe: O,
    ) -> Result<RuntimeStats, RuntimeError> {
        self.start_all(clock.now_ns(), &mut observe)?;
        let mut inbox = Vec::new();
        loop {
            let now = clock.now_ns();
            if stop.load(Ordering::Relaxed) || end_ns.is_some_and(|e| now >= e) {
                break;
            }
            self.tick_due(now, &mut observe);
            let now = clock.now_ns();
            let wait_ns = self
                .next_tick()
                .map_or(5_000_000, |t| t.saturating_sub(now))
                .min(5_000_000);
            match self.transport.as_mut() {
                Some(t) => {
                    if let Err(e) = t.poll(Duration::from_nanos(wait_ns), &mut inbox) {
                        self.stats.transport_errors += 1;
                        tracing::warn!("{e}");
                        std::thread::sleep(Duration::from_millis(5));
                    }
                }
                None => std::thread::sleep(Duration::from_nanos(wait_ns)),
            }
            for input in std::mem::take(&mut inbox) {
                let now = clock.now_ns();
                self.received(now, input, &mut observe);
            }
        }
        self.stop_all(clock.now_ns(), &mut observe);
        Ok(self.stats())
    }
}

#[cfg(test)]
mod tests {
    use super::super::{NodeError, Output};
    use super::*;
    use crate::{Telemetry, TelemetryValue};

    /// Sends one telemetry on `out_topic` per tick (if `ticks`) and per message received
    /// (if `echo`), and counts what it receives by sender.
    struct Probe {
        id: NodeId,
        subs: Vec<String>,
        out_topic: &'static str,
        ticks: bool,
        echo: bool,
        heard: Vec<NodeId>,
    }

    fn telemetry(t: u64) -> Message {
        Message::Telemetry(Telemetry {
            time_ns: t,
            values: vec![TelemetryValue {
                name: "x".into(),
                value: 1.0,
            }],
        })
    }

    impl Node for Probe {
        fn name(&self) -> &str {
            "probe"
        }
        fn id(&self) -> NodeId {
            self.id
        }
        fn subscriptions(&self) -> Vec<String> {
            self.subs.clone()
        }
        fn tick_period_ns(&self) -> u64 {
            if self.ticks { 1_000 } else { 0 }
        }
        fn handle(
            &mut self,
            now_ns: u64,
            input: &Input,
            out: &mut Vec<Output>,
        ) -> Result<(), NodeError> {
            match input {
                Input::Tick => out.push(Output::new(self.out_topic, telemetry(now_ns))),
                Input::Message { sender, .. } => {
                    self.heard.push(*sender);
                    if self.echo {
                        out.push(Output::new(self.out_topic, telemetry(now_ns)));
                    }
                }
            }
            Ok(())
        }
    }

    fn probe(id: u16, subs: &[&str], out_topic: &'static str, ticks: bool, echo: bool) -> Probe {
        Probe {
            id: NodeId(id),
            subs: subs.iter().map(|s| s.to_string()).collect(),
            out_topic,
            ticks,
            echo,
            heard: Vec::new(),
        }
    }

    #[test]
    fn messages_reach_subscribers_but_not_their_sender() {
        let mut rt = Runtime::new();
        // A publishes on a/x and also subscribes to a/**; B subscribes to a/*.
        rt.add(Box::new(probe(1, &["a/**"], "a/x", true, false)), None)
            .unwrap();
        rt.add(Box::new(probe(2, &["a/*"], "b/y", false, false)), None)
            .unwrap();
        let mut seen = Vec::new();
        let stats = rt
            .run_lockstep(0, 4_000, |t, topic, _| seen.push((t, topic.to_owned())))
            .unwrap();
        assert_eq!(seen.len(), 5, "{seen:?}"); // ticks at 0, 1, 2, 3, 4 us
        assert_eq!(stats.sent, 5);
        assert_eq!(stats.inputs, 5 + 5); // A's ticks, B's deliveries: A never hears itself
        assert_eq!(stats.node_errors, 0);
    }

    #[test]
    fn two_nodes_echoing_each_other_are_cut_off_not_looped_forever() {
        let mut rt = Runtime::new();
        rt.add(Box::new(probe(1, &["b"], "a", true, true)), None)
            .unwrap();
        rt.add(Box::new(probe(2, &["a"], "b", false, true)), None)
            .unwrap();
        let stats = rt.run_lockstep(0, 0, |_, _, _| {}).unwrap();
        assert!(stats.cascade_drops > 0);
        assert!(stats.sent as usize <= MAX_CASCADE + 2);
    }

    #[test]
    fn key_expressions_match_like_zenoh() {
        assert!(key_matches(
            "visnav/lander/rover1/fix",
            "visnav/lander/rover1/fix"
        ));
        assert!(key_matches("visnav/lander/**", "visnav/lander/rover1/fix"));
        assert!(key_matches("visnav/**", "visnav"));
        assert!(key_matches(
            "visnav/*/rover1/fix",
            "visnav/lander/rover1/fix"
        ));
        assert!(!key_matches("visnav/*/fix", "visnav/lander/rover1/fix"));
        assert!(!key_matches(
            "visnav/lander/rover1/fix",
            "visnav/lander/rover1/path"
        ));
        assert!(key_matches("**/fix", "visnav/lander/rover1/fix"));
    }
}
