//! Recording a node's inputs and outputs to MCAP, and replaying them through a node.
//!
//! Channels of a node recording (one file per node):
//! - `/start`, `/tick`, `/stop`: lifecycle calls; the data is the call's `now_ns`, 8 bytes
//!   little-endian (schema `visnav.Time`);
//! - `/in/{key}`: a message the node was handed, as the packet it arrived in (schema
//!   `visnav.{kind}`, encoding `visnav-bus`: [`crate::codec`]);
//! - `/out/{key}`: a message the node sent, as a packet with the node's id.
//!
//! Every record's log time is the `now_ns` of the call, and records are written in the order the
//! calls happened, so the file is the node's whole history: [`replay`] needs nothing else.

use super::{Bookkeeping, Input, Node, NodeErrorKind, Output};
use crate::{DecodeError, Message, NodeId, decode, encode};
use std::collections::HashMap;
use std::path::Path;
use visnav_io::recording::{
    ChannelId, Recorder, RecorderOptions, Recording, RecordingError, RecordingSummary,
};

/// The channel of tick calls.
pub const TICK_TOPIC: &str = "/tick";
const START_TOPIC: &str = "/start";
const STOP_TOPIC: &str = "/stop";
const TIME_SCHEMA: &str = "visnav.Time";
const ENCODING: &str = "visnav-bus";

/// Records one node's inputs and outputs.
#[derive(Debug)]
pub struct NodeRecorder {
    recorder: Recorder,
    channels: HashMap<String, ChannelId>,
    buffer: Vec<u8>,
    out_sequence: u32,
    node: NodeId,
}

impl NodeRecorder {
    /// Creates (or truncates) `path` for node `node`. A node's messages are few (tens per
    /// second), so `options.flush_every` can be small: 1 loses nothing in a crash.
    pub fn create(
        path: impl AsRef<Path>,
        node: NodeId,
        options: RecorderOptions,
    ) -> Result<Self, RecordingError> {
        Ok(Self {
            recorder: Recorder::create(path, options)?,
            channels: HashMap::new(),
            buffer: Vec::new(),
            out_sequence: 0,
            node,
        })
    }

    fn channel(&mut self, topic: &str, schema: &str) -> Result<ChannelId, RecordingError> {
        if let Some(&c) = self.channels.get(topic) {
            return Ok(c);
        }
        let encoding = if schema == TIME_SCHEMA {
            "u64le"
        } else {
            ENCODING
        };
        let c = self.recorder.channel(topic, schema, encoding)?;
        self.channels.insert(topic.to_owned(), c);
        Ok(c)
    }

    fn time(&mut self, topic: &str, now_ns: u64) -> Result<(), RecordingError> {
        let c = self.channel(topic, TIME_SCHEMA)?;
        self.recorder
            .write(c, now_ns, now_ns, &now_ns.to_le_bytes())
    }

    fn packet(
        &mut self,
        topic: String,
        now_ns: u64,
        message: &Message,
        sequence: u32,
        sender: NodeId,
    ) -> Result<(), RecordingError> {
        self.buffer.clear();
        if let Err(e) = encode(message, sequence, sender, &mut self.buffer) {
            // Messages reach the recorder after the runtime encoded or decoded them, so an
            // invalid one here is a bug upstream; record nothing rather than a corrupt packet.
            tracing::warn!("recorder: not recording an invalid message on {topic}: {e}");
            return Ok(());
        }
        let schema = format!("visnav.{}", message.kind().name());
        let c = self.channel(&topic, &schema)?;
        let data = std::mem::take(&mut self.buffer);
        let r = self.recorder.write(c, now_ns, now_ns, &data);
        self.buffer = data;
        r
    }

    /// The node was started at `now_ns`.
    pub fn start(&mut self, now_ns: u64) -> Result<(), RecordingError> {
        self.time(START_TOPIC, now_ns)
    }

    /// The node was stopped at `now_ns`.
    pub fn stop(&mut self, now_ns: u64) -> Result<(), RecordingError> {
        self.time(STOP_TOPIC, now_ns)?;
        self.recorder.flush()
    }

    /// The node was handed `input` at `now_ns`.
    pub fn input(&mut self, now_ns: u64, input: &Input) -> Result<(), RecordingError> {
        match input {
            Input::Tick => self.time(TICK_TOPIC, now_ns),
            Input::Message {
                topic,
                sender,
                message,
            } => self.packet(format!("/in/{topic}"), now_ns, message, 0, *sender),
        }
    }

    /// The node sent `output` at `now_ns`.
    pub fn output(&mut self, now_ns: u64, output: &Output) -> Result<(), RecordingError> {
        let sequence = self.out_sequence;
        self.out_sequence = self.out_sequence.wrapping_add(1);
        let node = self.node;
        self.packet(
            format!("/out/{}", output.topic),
            now_ns,
            &output.message,
            sequence,
            node,
        )
    }

    /// Ends the file (also done on drop).
    pub fn finish(self) -> Result<RecordingSummary, RecordingError> {
        self.recorder.finish()
    }
}

/// What went wrong replaying a recording.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ReplayError {
    /// A packet in the recording does not decode.
    #[error("recorded message {index} on {topic}: {source}")]
    Corrupt {
        /// Its index in the file.
        index: usize,
        /// Its channel.
        topic: String,
        /// Why.
        source: DecodeError,
    },
    /// A lifecycle record without its 8 bytes of time.
    #[error("recorded message {index} on {topic}: not 8 bytes of time")]
    BadTime {
        /// Its index in the file.
        index: usize,
        /// Its channel.
        topic: String,
    },
    /// A channel that is not part of a node recording.
    #[error("recorded message {index}: unknown channel {topic:?} (not a node recording?)")]
    UnknownChannel {
        /// Its index in the file.
        index: usize,
        /// Its channel.
        topic: String,
    },
}

/// One recorded call: what replay feeds back.
#[derive(Debug, Clone, PartialEq)]
enum Call {
    Start(u64),
    Handle(u64, Input),
    Stop(u64),
    Sent(u64, Output),
}

fn calls(recording: &Recording) -> Result<Vec<Call>, ReplayError> {
    let mut calls = Vec::with_capacity(recording.messages.len());
    for (index, m) in recording.messages.iter().enumerate() {
        let topic = m.topic.as_str();
        let time = || -> Result<u64, ReplayError> {
            let bytes: [u8; 8] =
                m.data
                    .as_slice()
                    .try_into()
                    .map_err(|_| ReplayError::BadTime {
                        index,
                        topic: m.topic.clone(),
                    })?;
            Ok(u64::from_le_bytes(bytes))
        };
        let packet = || {
            decode(&m.data).map_err(|source| ReplayError::Corrupt {
                index,
                topic: m.topic.clone(),
                source,
            })
        };
        let call = if topic == START_TOPIC {
            Call::Start(time()?)
        } else if topic == STOP_TOPIC {
            Call::Stop(time()?)
        } else if topic == TICK_TOPIC {
            Call::Handle(time()?, Input::Tick)
        } else if let Some(key) = topic.strip_prefix("/in/") {
            let e = packet()?;
            Call::Handle(
                m.log_time_ns,
                Input::Message {
                    topic: key.to_owned(),
                    sender: e.sender,
                    message: e.message,
                },
            )
        } else if let Some(key) = topic.strip_prefix("/out/") {
            Call::Sent(m.log_time_ns, Output::new(key, packet()?.message))
        } else {
            return Err(ReplayError::UnknownChannel {
                index,
                topic: m.topic.clone(),
            });
        };
        calls.push(call);
    }
    Ok(calls)
}

/// The inputs of a recording with their times, in order.
pub fn recorded_inputs(recording: &Recording) -> Result<Vec<(u64, Input)>, ReplayError> {
    Ok(calls(recording)?
        .into_iter()
        .filter_map(|c| match c {
            Call::Handle(t, i) => Some((t, i)),
            _ => None,
        })
        .collect())
}

/// The outputs of a recording with their times, in order.
pub fn recorded_outputs(recording: &Recording) -> Result<Vec<(u64, Output)>, ReplayError> {
    Ok(calls(recording)?
        .into_iter()
        .filter_map(|c| match c {
            Call::Sent(t, o) => Some((t, o)),
            _ => None,
        })
        .collect())
}

/// What a replay found.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ReplayReport {
    /// Inputs fed back (ticks and messages).
    pub inputs: usize,
    /// Outputs in the recording.
    pub recorded_outputs: usize,
    /// Outputs the node produced on replay.
    pub replayed_outputs: usize,
    /// Outputs that differ (by position).
    pub mismatches: usize,
    /// The first difference, described.
    pub first_mismatch: Option<String>,
    /// Errors the node returned on replay.
    pub node_errors: usize,
    /// Whether the recording ended cleanly (else it was cut, by a crash, at a chunk).
    pub complete: bool,
}

impl ReplayReport {
    /// The node sent exactly what was recorded.
    pub fn identical(&self) -> bool {
        self.mismatches == 0 && self.recorded_outputs == self.replayed_outputs
    }
}

/// Feeds `recording`'s inputs through `node` at their recorded times and compares what it sends
/// with the recorded outputs. `node` must be set up as the recorded one was (same scenario and
/// configuration); a node whose outputs depend only on its inputs and `now_ns` replays
/// identically.
pub fn replay(recording: &Recording, node: &mut dyn Node) -> Result<ReplayReport, ReplayError> {
    let calls = calls(recording)?;
    let mut report = ReplayReport {
        complete: recording.complete,
        ..Default::default()
    };
    let mut expected = Vec::new();
    let mut produced = Vec::new();
    let mut out = Vec::new();
    // The runtime's bookkeeping, applied the same way, reproduces the health reports.
    let mut books = Bookkeeping::new();
    for call in &calls {
        out.clear();
        let r = match call {
            Call::Start(t) => {
                let r = node.start(*t, &mut out);
                books.account(node, *t, None, &r, &mut out);
                r
            }
            Call::Handle(t, input) => {
                report.inputs += 1;
                let r = node.handle(*t, input, &mut out);
                books.account(node, *t, Some(input), &r, &mut out);
                r
            }
            Call::Stop(t) => {
                let r = node.stop(*t, &mut out);
                books.account(node, *t, None, &r, &mut out);
                r
            }
            Call::Sent(_, o) => {
                expected.push(o);
                Ok(())
            }
        };
        if r.as_ref().is_err_and(|e| e.kind == NodeErrorKind::Failed) {
            report.node_errors += 1;
        }
        produced.append(&mut out);
    }
    report.recorded_outputs = expected.len();
    report.replayed_outputs = produced.len();
    for (i, (e, p)) in expected.iter().zip(&produced).enumerate() {
        if *e != p {
            report.mismatches += 1;
            if report.first_mismatch.is_none() {
                report.first_mismatch = Some(format!(
                    "output {i}: recorded {:?} on {}, replayed {:?} on {}",
                    e.message, e.topic, p.message, p.topic
                ));
            }
        }
    }
    if report.first_mismatch.is_none() && expected.len() != produced.len() {
        report.first_mismatch = Some(format!(
            "{} outputs recorded, {} replayed",
            expected.len(),
            produced.len()
        ));
    }
    Ok(report)
}
