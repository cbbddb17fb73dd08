//! A node closing while a peer still sends to it logs no Zenoh ERROR. Its own test binary:
//! the tracing layer that counts Zenoh's errors is process-wide, and other tests' sessions
//! closing beside it would be counted too.
#![cfg(feature = "zenoh")]
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "test helpers outside #[test] functions"
)]

mod support;
use std::time::{Duration, Instant};
use support::free_port;
use visnav_bus::transport::{Bus, BusConfig, key};
use visnav_bus::{Message, NodeId, canonical};

/// Zenoh's ERROR events in this test process, with their messages.
static ZENOH_ERRORS: std::sync::Mutex<Vec<String>> = std::sync::Mutex::new(Vec::new());

struct CountErrors;

impl<S: tracing::Subscriber> tracing_subscriber::Layer<S> for CountErrors {
    fn on_event(&self, event: &tracing::Event<'_>, _: tracing_subscriber::layer::Context<'_, S>) {
        struct Text(String);
        impl tracing::field::Visit for Text {
            fn record_debug(&mut self, f: &tracing::field::Field, v: &dyn std::fmt::Debug) {
                if f.name() == "message" {
                    self.0 = format!("{v:?}");
                }
            }
        }
        if event.metadata().target().starts_with("zenoh") {
            let mut text = Text(String::new());
            event.record(&mut text);
            ZENOH_ERRORS.lock().unwrap().push(text.0);
        }
    }
}

/// A node that closes while a peer is still sending to it (every `visnav node` at the end of
/// its `--duration`, the others still running) logs no Zenoh ERROR. Zenoh's session close
/// empties its key tables before it closes its links, so a packet that arrives in between was
/// reported as "Received Data for unknown expr_id" (`visnav demo --distributed` showed it);
/// `ZenohTransport` undeclares its subscriptions first and lets them reach its peers.
#[test]
fn a_node_closing_while_its_peer_floods_it_logs_no_error() {
    use std::sync::atomic::{AtomicBool, Ordering};
    use tracing_subscriber::Layer as _;
    use tracing_subscriber::layer::SubscriberExt as _;
    use tracing_subscriber::util::SubscriberInitExt as _;
    use visnav_bus::node::Transport as _;
    tracing_subscriber::registry()
        .with(CountErrors.with_filter(tracing_subscriber::filter::LevelFilter::ERROR))
        .try_init()
        .unwrap();
    let rounds = 8;
    let mut received = 0;
    for round in 0..rounds {
        let port = free_port();
        let sender = Bus::open(&BusConfig::loopback(port, &[]), NodeId(2)).unwrap();
        let k = key("lander", "rover1", &format!("flood{round}"));
        let mut publisher = sender.publisher(&k).unwrap();
        let stop = std::sync::Arc::new(AtomicBool::new(false));
        let flood = {
            let stop = stop.clone();
            std::thread::spawn(move || {
                while !stop.load(Ordering::Relaxed) {
                    publisher
                        .send(&Message::Health(canonical::health()))
                        .unwrap();
                    std::thread::sleep(Duration::from_micros(200));
                }
            })
        };
        let bus = Bus::open(&BusConfig::loopback(0, &[port]), NodeId(3)).unwrap();
        let mut receiver = visnav_bus::transport::ZenohTransport::new(bus, 64);
        receiver.subscribe(&k).unwrap();
        let mut inputs = Vec::new();
        let start = Instant::now();
        while inputs.is_empty() {
            receiver
                .poll(Duration::from_millis(50), &mut inputs)
                .unwrap();
            assert!(
                start.elapsed() < Duration::from_secs(10),
                "peers never connected"
            );
        }
        received += inputs.len();
        drop(receiver);
        stop.store(true, Ordering::Relaxed);
        flood.join().unwrap();
    }
    assert!(received >= rounds);
    let errors = ZENOH_ERRORS.lock().unwrap();
    assert!(
        errors.is_empty(),
        "{} Zenoh errors: {:?}",
        errors.len(),
        &errors[..errors.len().min(5)]
    );
}
