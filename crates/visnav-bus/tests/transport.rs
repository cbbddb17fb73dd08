//! Packets over a real Zenoh transport on loopback: delivery, malformed packets counted, a
//! flood bounded and its drops counted.
#![cfg(feature = "zenoh")]
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "test helpers outside #[test] functions"
)]

use std::time::{Duration, Instant};
use visnav_bus::transport::{Bus, BusConfig, BusPublisher, BusSubscriber, key};
use visnav_bus::{Message, NodeId, canonical};

fn free_port() -> u16 {
    std::net::TcpListener::bind("127.0.0.1:0")
        .unwrap()
        .local_addr()
        .unwrap()
        .port()
}

/// Two peers on loopback, the second connected to the first, and a publisher/subscriber pair
/// that has exchanged one packet (so the subscription has propagated).
fn pair(topic: &str, capacity: usize) -> (Bus, Bus, BusPublisher, BusSubscriber) {
    let port = free_port();
    let lander = Bus::open(&BusConfig::loopback(port, &[]), NodeId(2)).unwrap();
    let rover = Bus::open(&BusConfig::loopback(0, &[port]), NodeId(3)).unwrap();
    let k = key("lander", "rover1", topic);
    let mut sub = rover.subscriber(&k, capacity).unwrap();
    let mut publ = lander.publisher(&k).unwrap();
    let start = Instant::now();
    loop {
        publ.send(&Message::Health(canonical::health())).unwrap();
        if sub
            .recv_timeout(Duration::from_millis(50))
            .unwrap()
            .is_some()
        {
            break;
        }
        assert!(
            start.elapsed() < Duration::from_secs(10),
            "peers never connected"
        );
    }
    // Drain the warm-up packets.
    while sub
        .recv_timeout(Duration::from_millis(100))
        .unwrap()
        .is_some()
    {}
    (lander, rover, publ, sub)
}

#[test]
fn fixes_cross_the_loopback_transport_intact_and_in_order() {
    let (_l, _r, mut publ, mut sub) = pair("fix", 256);
    let fix = Message::PoseFix(canonical::pose_fix());
    let first = publ.send(&fix).unwrap();
    for _ in 1..100 {
        publ.send(&fix).unwrap();
    }
    let mut got = Vec::new();
    while let Some(e) = sub.recv_timeout(Duration::from_millis(500)).unwrap() {
        got.push(e);
        if got.len() == 100 {
            break;
        }
    }
    assert_eq!(got.len(), 100);
    for (k, e) in got.iter().enumerate() {
        assert_eq!(e.message, fix);
        assert_eq!(e.sender, NodeId(2));
        assert_eq!(e.sequence, first + k as u32);
    }
    assert_eq!(sub.missed(), 0);
}

#[test]
fn malformed_and_foreign_packets_are_counted_and_skipped() {
    let (_l, _r, mut publ, mut sub) = pair("junk", 64);
    let before = sub.stats().rejected();
    publ.send_raw(b"not a visnav packet").unwrap();
    publ.send_raw(&[]).unwrap();
    let mut bad =
        visnav_bus::encode_to_vec(&Message::Odometry(canonical::odometry()), 0, NodeId(9)).unwrap();
    let last = bad.len() - 1;
    bad[last] ^= 0xFF; // CRC broken
    publ.send_raw(&bad).unwrap();
    publ.send(&Message::Odometry(canonical::odometry()))
        .unwrap();
    let e = sub
        .recv_timeout(Duration::from_secs(2))
        .unwrap()
        .expect("the valid packet after the junk");
    assert_eq!(e.message, Message::Odometry(canonical::odometry()));
    assert_eq!(sub.stats().rejected() - before, 3);
    assert_eq!(sub.stats().bad_checksum, 1);
}

#[test]
fn a_flood_is_bounded_by_the_ring_and_its_drops_are_counted() {
    let capacity = 32;
    let (_l, _r, mut publ, mut sub) = pair("flood", capacity);
    let n = 5_000;
    for _ in 0..n {
        publ.send(&Message::Health(canonical::health())).unwrap();
    }
    // Give the transport time to deliver everything into the ring, then read: only the last
    // `capacity` packets are kept.
    std::thread::sleep(Duration::from_millis(1500));
    let mut received = 0;
    while sub
        .recv_timeout(Duration::from_millis(200))
        .unwrap()
        .is_some()
    {
        received += 1;
    }
    assert!(
        received <= capacity + 1,
        "received {received} from a ring of {capacity}"
    );
    assert!(received > 0);
    // Every packet is either received or counted as missed (the gap in sequence numbers).
    assert_eq!(
        received as u64 + sub.missed(),
        n as u64,
        "received {received}, missed {}",
        sub.missed()
    );
}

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
