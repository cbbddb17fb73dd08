//! Node recordings: a node driven in lockstep and recorded replays identically; a node set up
//! differently is caught at its first differing output; a recording cut by a crash still reads
//! and replays up to the cut.
#![allow(clippy::unwrap_used, reason = "tests")]

use visnav_bus::node::{Input, Node, NodeError, NodeRecorder, Output, Runtime, replay};
use visnav_bus::{Message, NodeId, Telemetry, TelemetryValue};
use visnav_io::recording::{RecorderOptions, read_recording};

/// Integrates what it hears (a gain times each value) and reports the sum every tick.
struct Integrator {
    gain: f64,
    sum: f64,
}

impl Node for Integrator {
    fn name(&self) -> &str {
        "integrator"
    }
    fn id(&self) -> NodeId {
        NodeId(5)
    }
    fn subscriptions(&self) -> Vec<String> {
        vec!["t/in".into()]
    }
    fn tick_period_ns(&self) -> u64 {
        10_000_000
    }
    fn handle(
        &mut self,
        now_ns: u64,
        input: &Input,
        out: &mut Vec<Output>,
    ) -> Result<(), NodeError> {
        match input {
            Input::Message {
                message: Message::Telemetry(t),
                ..
            } => self.sum += self.gain * t.values.iter().map(|v| v.value).sum::<f64>(),
            Input::Message { .. } => {}
            Input::Tick => out.push(Output::new(
                "t/out",
                Message::Telemetry(Telemetry {
                    time_ns: now_ns,
                    values: vec![TelemetryValue {
                        name: "sum".into(),
                        value: self.sum,
                    }],
                }),
            )),
        }
        Ok(())
    }
}

/// Feeds the integrator: a value every 7 ms.
struct Source(f64);

impl Node for Source {
    fn name(&self) -> &str {
        "source"
    }
    fn id(&self) -> NodeId {
        NodeId(6)
    }
    fn subscriptions(&self) -> Vec<String> {
        vec![]
    }
    fn tick_period_ns(&self) -> u64 {
        7_000_000
    }
    fn handle(&mut self, now_ns: u64, _: &Input, out: &mut Vec<Output>) -> Result<(), NodeError> {
        self.0 = (self.0 * 1.7 + 0.3) % 5.0;
        out.push(Output::new(
            "t/in",
            Message::Telemetry(Telemetry {
                time_ns: now_ns,
                values: vec![TelemetryValue {
                    name: "v".into(),
                    value: self.0,
                }],
            }),
        ));
        Ok(())
    }
}

#[test]
fn a_recorded_node_replays_identically_and_a_changed_one_does_not() {
    let path = std::env::temp_dir().join(format!("visnav-node-replay-{}.mcap", std::process::id()));
    let mut rt = Runtime::new();
    rt.add(Box::new(Source(0.1)), None).unwrap();
    let rec = NodeRecorder::create(&path, NodeId(5), RecorderOptions::default()).unwrap();
    rt.add(
        Box::new(Integrator {
            gain: 0.5,
            sum: 0.0,
        }),
        Some(rec),
    )
    .unwrap();
    rt.run_lockstep(0, 2_000_000_000, |_, _, _| {}).unwrap();
    drop(rt); // finishes the recording

    let recording = read_recording(&path).unwrap();
    assert!(recording.complete);
    let same = replay(
        &recording,
        &mut Integrator {
            gain: 0.5,
            sum: 0.0,
        },
    )
    .unwrap();
    assert!(same.identical(), "{same:?}");
    assert_eq!(same.recorded_outputs, 201); // ticks at 0, 10, ..., 2000 ms
    assert_eq!(same.inputs, 201 + 286); // ticks and the source's values (0, 7, ..., 1995 ms)

    let changed = replay(
        &recording,
        &mut Integrator {
            gain: 0.6,
            sum: 0.0,
        },
    )
    .unwrap();
    assert!(!changed.identical());
    assert!(changed.first_mismatch.unwrap().starts_with("output 0:"));

    // A crash cuts the file: what was flushed still reads, and replays as far as it goes.
    let bytes = std::fs::read(&path).unwrap();
    let cut = path.with_extension("cut.mcap");
    std::fs::write(&cut, &bytes[..bytes.len() * 2 / 3]).unwrap();
    let partial = read_recording(&cut).unwrap();
    assert!(!partial.complete);
    let r = replay(
        &partial,
        &mut Integrator {
            gain: 0.5,
            sum: 0.0,
        },
    )
    .unwrap();
    assert!(r.recorded_outputs > 50 && r.mismatches == 0, "{r:?}");
    std::fs::remove_file(&path).ok();
    std::fs::remove_file(&cut).ok();
}
