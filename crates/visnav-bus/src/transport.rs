//! The transport: VisNav packets over Eclipse Zenoh.
//!
//! A [`Bus`] is one node's Zenoh session. Keys follow `visnav/{mission}/{vehicle}/{topic}`
//! ([`key`]), so a ground station can subscribe to `visnav/lander/**` and see everything of
//! that mission. [`BusPublisher::send`] encodes with [`crate::codec`] and stamps each packet
//! with the node's id and a per-publisher sequence number; [`BusSubscriber`] decodes into
//! [`Envelope`]s through a bounded ring (the oldest packets are dropped when a reader falls
//! behind, so a flood cannot grow memory), counts malformed packets in its [`DecodeStats`]
//! and counts missing sequence numbers per sender as drops.
//!
//! [`BusConfig::loopback`] gives peer mode on 127.0.0.1 with explicit endpoints (no multicast,
//! which sandboxes and CI machines often lack); [`BusConfig::default`] is Zenoh's own peer mode
//! with multicast scouting, in which nodes on one machine or one LAN find each other with no
//! configuration; [`BusConfig::client`] connects to a router for several machines.

use crate::{DecodeStats, Envelope, Message, NodeId, encode};
use std::collections::HashMap;
use std::time::Duration;
use zenoh::Wait;
use zenoh::handlers::{RingChannel, RingChannelHandler};
use zenoh::pubsub::{Publisher, Subscriber};
use zenoh::sample::Sample;

/// What can go wrong on the bus.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum BusError {
    /// Zenoh refused (session, declaration, put).
    #[error("zenoh: {0}")]
    Zenoh(String),
    /// A message that cannot be encoded (invalid field values).
    #[error("encode: {0}")]
    Encode(#[from] crate::EncodeError),
    /// A key that is not a valid key expression.
    #[error("invalid key {key:?}: {why}")]
    InvalidKey {
        /// The key.
        key: String,
        /// Why.
        why: String,
    },
}

fn zerr(e: impl std::fmt::Display) -> BusError {
    BusError::Zenoh(e.to_string())
}

/// The key of a topic: `visnav/{mission}/{vehicle}/{topic}`.
pub fn key(mission: &str, vehicle: &str, topic: &str) -> String {
    format!("visnav/{mission}/{vehicle}/{topic}")
}

/// How a node joins the bus.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct BusConfig {
    /// `"peer"` or `"client"`.
    pub mode: &'static str,
    /// Endpoints to listen on, e.g. `tcp/127.0.0.1:7447`.
    pub listen: Vec<String>,
    /// Endpoints to connect to.
    pub connect: Vec<String>,
    /// Multicast scouting (automatic discovery on a LAN).
    pub multicast_scouting: bool,
    /// A Zenoh configuration file (JSON5) to start from: credentials and access control
    /// ([`crate::security`]) or any other Zenoh setting. The fields above override its mode,
    /// endpoints and scouting.
    pub zenoh_config: Option<std::path::PathBuf>,
}

impl Default for BusConfig {
    /// Zenoh's peer mode with multicast scouting: no configuration on one machine or LAN.
    fn default() -> Self {
        Self {
            mode: "peer",
            listen: vec![],
            connect: vec![],
            multicast_scouting: true,
            zenoh_config: None,
        }
    }
}

impl BusConfig {
    /// Peer mode on loopback: listen on `127.0.0.1:listen_port` (0: any free port) and connect
    /// to the given loopback ports; no multicast.
    pub fn loopback(listen_port: u16, connect_ports: &[u16]) -> Self {
        Self {
            mode: "peer",
            listen: vec![format!("tcp/127.0.0.1:{listen_port}")],
            connect: connect_ports
                .iter()
                .map(|p| format!("tcp/127.0.0.1:{p}"))
                .collect(),
            multicast_scouting: false,
            zenoh_config: None,
        }
    }

    /// Client of a router (several machines).
    pub fn client(router: &str) -> Self {
        Self {
            mode: "client",
            listen: vec![],
            connect: vec![router.to_owned()],
            multicast_scouting: false,
            zenoh_config: None,
        }
    }

    /// The same, starting from the Zenoh configuration file `path` (a role's file of a
    /// [`crate::security::CredentialSet`], for one).
    pub fn with_zenoh_config(self, path: impl Into<std::path::PathBuf>) -> Self {
        Self {
            zenoh_config: Some(path.into()),
            ..self
        }
    }

    fn zenoh(&self) -> Result<zenoh::Config, BusError> {
        let mut c = match &self.zenoh_config {
            None => zenoh::Config::default(),
            Some(path) => zenoh::Config::from_file(path).map_err(|e| {
                BusError::Zenoh(format!("reading the configuration {}: {e}", path.display()))
            })?,
        };
        // A secured bus (its file names a certificate authority) runs on TLS links only: the
        // same host and port, `tls/` for `tcp/` (and for `udp/`: TLS needs a stream).
        let tls = c
            .get_json("transport/link/tls/root_ca_certificate")
            .is_ok_and(|v| v != "null");
        let scheme = |v: &Vec<String>| -> Vec<String> {
            v.iter()
                .map(|e| match e.split_once('/') {
                    Some(("tcp" | "udp", rest)) if tls => format!("tls/{rest}"),
                    _ => e.clone(),
                })
                .collect()
        };
        let json = |v: &Vec<String>| serde_json::to_string(&scheme(v)).map_err(zerr);
        c.insert_json5("mode", &format!("\"{}\"", self.mode))
            .map_err(zerr)?;
        c.insert_json5("listen/endpoints", &json(&self.listen)?)
            .map_err(zerr)?;
        c.insert_json5("connect/endpoints", &json(&self.connect)?)
            .map_err(zerr)?;
        c.insert_json5(
            "scouting/multicast/enabled",
            if self.multicast_scouting {
                "true"
            } else {
                "false"
            },
        )
        .map_err(zerr)?;
        // Peers only talk to the endpoints they are given: with gossip, a peer that learnt of
        // another through a third would connect to it directly, around a proxy or partition.
        if !self.multicast_scouting {
            c.insert_json5("scouting/gossip/enabled", "false")
                .map_err(zerr)?;
        }
        Ok(c)
    }
}

/// One node's connection to the bus.
pub struct Bus {
    session: zenoh::Session,
    node: NodeId,
}

impl std::fmt::Debug for Bus {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Bus")
            .field("node", &self.node)
            .field("zid", &self.session.zid())
            .finish()
    }
}

impl Bus {
    /// Opens a session.
    pub fn open(config: &BusConfig, node: NodeId) -> Result<Self, BusError> {
        let session = zenoh::open(config.zenoh()?).wait().map_err(zerr)?;
        Ok(Self { session, node })
    }

    /// This node's id.
    pub fn node(&self) -> NodeId {
        self.node
    }

    /// How many peers this session has a link with now (a node of a secured bus that lacks
    /// credentials has none).
    pub fn peer_count(&self) -> usize {
        self.session.info().peers_zid().wait().count()
    }

    /// A publisher on `key`.
    pub fn publisher(&self, key: &str) -> Result<BusPublisher, BusError> {
        let publisher = self
            .session
            .declare_publisher(key.to_owned())
            .wait()
            .map_err(|e| BusError::InvalidKey {
                key: key.to_owned(),
                why: e.to_string(),
            })?;
        Ok(BusPublisher {
            publisher,
            node: self.node,
            sequence: 0,
            buffer: Vec::new(),
        })
    }

    /// A subscriber on `key` (a key expression: `*` and `**` allowed) keeping at most
    /// `capacity` undelivered packets (the oldest are dropped first).
    pub fn subscriber(&self, key: &str, capacity: usize) -> Result<BusSubscriber, BusError> {
        let subscriber = self
            .session
            .declare_subscriber(key.to_owned())
            .with(RingChannel::new(capacity.max(1)))
            .wait()
            .map_err(|e| BusError::InvalidKey {
                key: key.to_owned(),
                why: e.to_string(),
            })?;
        Ok(BusSubscriber {
            subscriber,
            stats: DecodeStats::new(),
            next_sequence: HashMap::new(),
            missed: 0,
            restarts: 0,
        })
    }

    /// Closes the session (also done on drop).
    pub fn close(self) -> Result<(), BusError> {
        self.session.close().wait().map_err(zerr)
    }
}

/// Publishes encoded messages on one key.
pub struct BusPublisher {
    publisher: Publisher<'static>,
    node: NodeId,
    sequence: u32,
    buffer: Vec<u8>,
}

impl std::fmt::Debug for BusPublisher {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("BusPublisher")
            .field("key", &self.publisher.key_expr().as_str())
            .field("sequence", &self.sequence)
            .finish()
    }
}

impl BusPublisher {
    /// Encodes and sends a message; returns the sequence number it carried.
    pub fn send(&mut self, message: &Message) -> Result<u32, BusError> {
        let sequence = self.sequence;
        self.buffer.clear();
        encode(message, sequence, self.node, &mut self.buffer)?;
        self.publisher
            .put(self.buffer.clone())
            .wait()
            .map_err(zerr)?;
        self.sequence = self.sequence.wrapping_add(1);
        Ok(sequence)
    }

    /// Sends raw bytes (a misbehaving or foreign node; for tests and tools).
    pub fn send_raw(&mut self, bytes: &[u8]) -> Result<(), BusError> {
        self.publisher.put(bytes.to_vec()).wait().map_err(zerr)
    }
}

/// Receives and decodes messages from one key expression.
pub struct BusSubscriber {
    subscriber: Subscriber<RingChannelHandler<Sample>>,
    stats: DecodeStats,
    next_sequence: HashMap<NodeId, u32>,
    missed: u64,
    restarts: u64,
}

impl std::fmt::Debug for BusSubscriber {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("BusSubscriber")
            .field("stats", &self.stats)
            .field("missed", &self.missed)
            .finish()
    }
}

impl BusSubscriber {
    /// The next valid message within `timeout`, or `None`. Malformed packets are counted in
    /// [`Self::stats`] and skipped; gaps in a sender's sequence are counted in [`Self::missed`].
    pub fn recv_timeout(&mut self, timeout: Duration) -> Result<Option<Envelope>, BusError> {
        Ok(self.recv_keyed_timeout(timeout)?.map(|(_, e)| e))
    }

    /// As [`Self::recv_timeout`], with the key the message came on (a subscriber on a key
    /// expression receives several keys).
    pub fn recv_keyed_timeout(
        &mut self,
        timeout: Duration,
    ) -> Result<Option<(String, Envelope)>, BusError> {
        let deadline = std::time::Instant::now() + timeout;
        loop {
            let left = deadline.saturating_duration_since(std::time::Instant::now());
            let sample = match self.subscriber.handler().recv_timeout(left) {
                Ok(Some(s)) => s,
                Ok(None) => return Ok(None),
                Err(e) => return Err(zerr(e)),
            };
            let bytes = sample.payload().to_bytes();
            match self.stats.decode(&bytes) {
                Ok(envelope) => {
                    if let Some(&expected) = self.next_sequence.get(&envelope.sender) {
                        let gap = envelope.sequence.wrapping_sub(expected);
                        if gap < u32::MAX / 2 {
                            self.missed += u64::from(gap);
                        } else {
                            // The sequence went back: the sender restarted (a new process).
                            self.restarts += 1;
                        }
                    }
                    self.next_sequence
                        .insert(envelope.sender, envelope.sequence.wrapping_add(1));
                    return Ok(Some((sample.key_expr().as_str().to_owned(), envelope)));
                }
                // Counted by `stats`; a bad packet is not the caller's problem.
                Err(_) => {
                    if left.is_zero() {
                        return Ok(None);
                    }
                }
            }
        }
    }

    /// Counts of accepted and rejected packets.
    pub fn stats(&self) -> &DecodeStats {
        &self.stats
    }

    /// Packets known lost: gaps in the senders' sequence numbers (ring overflow, network).
    pub fn missed(&self) -> u64 {
        self.missed
    }

    /// Senders seen to restart (their sequence numbers went back).
    pub fn restarts(&self) -> u64 {
        self.restarts
    }
}

/// The runtime's [`Transport`](crate::node::Transport) over a [`Bus`]: one publisher per topic,
/// one ring subscriber per key expression, the process's own packets filtered out.
#[derive(Debug)]
pub struct ZenohTransport {
    bus: Bus,
    capacity: usize,
    publishers: HashMap<String, BusPublisher>,
    subscribers: Vec<BusSubscriber>,
}

/// Counters over all of a [`ZenohTransport`]'s subscribers.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct TransportStats {
    /// Packets accepted.
    pub accepted: u64,
    /// Packets rejected (malformed, foreign, corrupt).
    pub rejected: u64,
    /// Packets known lost (sequence gaps: ring overflow, network).
    pub missed: u64,
    /// Senders seen to restart.
    pub restarts: u64,
}

impl ZenohTransport {
    /// A transport on `bus` whose subscribers each keep at most `capacity` packets.
    pub fn new(bus: Bus, capacity: usize) -> Self {
        Self {
            bus,
            capacity,
            publishers: HashMap::new(),
            subscribers: Vec::new(),
        }
    }

    /// The counters so far.
    pub fn stats(&self) -> TransportStats {
        let mut t = TransportStats::default();
        for s in &self.subscribers {
            t.accepted += s.stats().accepted;
            t.rejected += s.stats().rejected();
            t.missed += s.missed();
            t.restarts += s.restarts();
        }
        t
    }
}

/// How long a closing [`ZenohTransport`] waits between undeclaring its subscriptions and
/// closing its session.
pub const CLOSE_GRACE: Duration = Duration::from_millis(250);

impl Drop for ZenohTransport {
    /// Zenoh's session close empties its key tables before it closes its links, so a packet
    /// a peer sent just before would arrive in between and be logged as an ERROR ("Received
    /// Data for unknown expr_id"). Undeclaring the subscriptions first tells the peers to stop
    /// sending; what is already in flight then finds its key and no subscriber, and is dropped
    /// quietly; after [`CLOSE_GRACE`] the session closes on links that carry nothing for it.
    fn drop(&mut self) {
        if self.subscribers.is_empty() {
            return;
        }
        self.subscribers.clear();
        self.publishers.clear();
        std::thread::sleep(CLOSE_GRACE);
    }
}

fn terr(e: BusError) -> crate::node::TransportError {
    crate::node::TransportError(e.to_string())
}

impl crate::node::Transport for ZenohTransport {
    fn local_id(&self) -> NodeId {
        self.bus.node()
    }

    fn subscribe(&mut self, key_expr: &str) -> Result<(), crate::node::TransportError> {
        let s = self.bus.subscriber(key_expr, self.capacity).map_err(terr)?;
        self.subscribers.push(s);
        Ok(())
    }

    fn publish(
        &mut self,
        topic: &str,
        message: &Message,
    ) -> Result<(), crate::node::TransportError> {
        if !self.publishers.contains_key(topic) {
            let p = self.bus.publisher(topic).map_err(terr)?;
            self.publishers.insert(topic.to_owned(), p);
        }
        match self.publishers.get_mut(topic) {
            Some(p) => p.send(message).map(|_| ()).map_err(terr),
            None => Ok(()),
        }
    }

    fn poll(
        &mut self,
        timeout: Duration,
        into: &mut Vec<crate::node::Input>,
    ) -> Result<(), crate::node::TransportError> {
        let deadline = std::time::Instant::now() + timeout;
        let me = self.bus.node();
        loop {
            let before = into.len();
            for s in &mut self.subscribers {
                while let Some((topic, e)) = s.recv_keyed_timeout(Duration::ZERO).map_err(terr)? {
                    if e.sender != me {
                        into.push(crate::node::Input::Message {
                            topic,
                            sender: e.sender,
                            message: e.message,
                        });
                    }
                }
            }
            if into.len() > before || std::time::Instant::now() >= deadline {
                return Ok(());
            }
            std::thread::sleep(Duration::from_millis(1).min(timeout));
        }
    }

    fn losses(&self) -> crate::node::TransportLosses {
        let s = self.stats();
        crate::node::TransportLosses {
            rejected: s.rejected,
            missed: s.missed,
            unauthorized: crate::security::refused_publications(),
        }
    }
}
