//! Packets over a real Zenoh transport on loopback: delivery, malformed packets counted, a
//! flood bounded and its drops counted.
#![cfg(feature = "zenoh")]
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "test helpers outside #[test] functions"
)]

mod support;
use std::time::{Duration, Instant};
use support::free_port;
use visnav_bus::transport::{Bus, BusConfig, BusPublisher, BusSubscriber, key};
use visnav_bus::{Message, NodeId, canonical};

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
