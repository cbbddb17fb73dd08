//! Malformed and foreign packets: random bytes, every single-byte mutation and every truncation
//! of valid packets, and hand-made packets with a valid CRC but bad content. None may panic; each
//! is rejected with the right error, or decodes to a message that passes its checks; and the
//! receiver's `DecodeStats` counts every one.
#![allow(
    clippy::unwrap_used,
    reason = "test helpers unwrap packets they just encoded"
)]

mod strategies;

use proptest::prelude::*;
use visnav_bus::crc32::crc32;
use visnav_bus::*;

/// A packet around an arbitrary payload, with a correct length and CRC: what a buggy or foreign
/// peer that speaks the framing could send.
fn packet(version: u8, kind: u8, payload: &[u8]) -> Vec<u8> {
    let mut f = Vec::new();
    f.extend_from_slice(&MAGIC);
    f.push(version);
    f.push(kind);
    f.extend_from_slice(&5u32.to_le_bytes());
    f.extend_from_slice(&1u16.to_le_bytes());
    f.extend_from_slice(&(payload.len() as u32).to_le_bytes());
    f.extend_from_slice(payload);
    let crc = crc32(&f);
    f.extend_from_slice(&crc.to_le_bytes());
    f
}

/// The payload of a valid encoding of `m`.
fn payload_of(m: &Message) -> Vec<u8> {
    let bytes = encode_to_vec(m, 0, NodeId(0)).unwrap();
    bytes[HEADER_LEN..bytes.len() - TRAILER_LEN].to_vec()
}

/// Decodes through `stats` and checks the outcome is consistent: an accepted packet holds a
/// valid message that re-encodes to the same bytes.
fn decode_checked(stats: &mut DecodeStats, bytes: &[u8]) -> Result<Envelope, DecodeError> {
    let before = stats.total();
    let result = stats.decode(bytes);
    assert_eq!(stats.total(), before + 1, "every packet is counted once");
    if let Ok(e) = &result {
        assert!(e.message.validate().is_ok());
        assert_eq!(
            encode_to_vec(&e.message, e.sequence, e.sender).unwrap(),
            bytes
        );
    }
    result
}

#[test]
fn every_single_byte_mutation_is_rejected_with_the_right_error() {
    let mut stats = DecodeStats::new();
    let mut tries = 0u64;
    for m in canonical::all() {
        let good = encode_to_vec(&m, 1234, NodeId(7)).unwrap();
        for i in 0..good.len() {
            for delta in 1..=255u8 {
                let mut bad = good.clone();
                bad[i] = bad[i].wrapping_add(delta);
                tries += 1;
                let err = decode_checked(&mut stats, &bad).unwrap_err();
                match i {
                    0 | 1 => assert!(matches!(err, DecodeError::BadMagic { .. })),
                    2 => assert!(matches!(err, DecodeError::UnsupportedVersion { .. })),
                    10..=13 => assert!(matches!(
                        err,
                        DecodeError::Truncated { .. }
                            | DecodeError::LengthMismatch { .. }
                            | DecodeError::BadChecksum { .. }
                    )),
                    _ => assert!(matches!(err, DecodeError::BadChecksum { .. }), "{err}"),
                }
            }
        }
    }
    assert_eq!(stats.accepted, 0);
    assert_eq!(stats.rejected(), tries);
    let kinds = MessageKind::ALL.len() as u64;
    assert_eq!(stats.bad_magic, 2 * 255 * kinds);
    assert_eq!(stats.unsupported_version, 255 * kinds);
}

#[test]
fn every_truncation_and_extension_is_rejected() {
    let mut stats = DecodeStats::new();
    let mut n = 0;
    for m in canonical::all() {
        let good = encode_to_vec(&m, 1, NodeId(1)).unwrap();
        for len in 0..good.len() {
            let err = decode_checked(&mut stats, &good[..len]).unwrap_err();
            assert!(matches!(err, DecodeError::Truncated { .. }), "{len}: {err}");
            n += 1;
        }
        let mut longer = good.clone();
        longer.push(0);
        assert!(matches!(
            decode_checked(&mut stats, &longer).unwrap_err(),
            DecodeError::LengthMismatch { .. }
        ));
        n += 1;
    }
    assert_eq!(stats.truncated + stats.length_mismatch, n);
    assert_eq!(stats.rejected(), n);
}

#[test]
fn foreign_and_future_packets() {
    let mut stats = DecodeStats::new();
    let pose = payload_of(&canonical::pose_fix().into());
    // Another protocol entirely.
    let json = br#"{"position_m": [1, 2, 3]}"#;
    assert!(matches!(
        decode_checked(&mut stats, json),
        Err(DecodeError::BadMagic { .. })
    ));
    assert!(matches!(
        decode_checked(&mut stats, b"{"),
        Err(DecodeError::BadMagic { .. })
    ));
    // A newer format version, and a kind this build does not know, both in well-formed packets.
    let newer = FORMAT_VERSION + 1;
    assert_eq!(
        decode_checked(&mut stats, &packet(newer, 3, &pose)),
        Err(DecodeError::UnsupportedVersion { version: newer })
    );
    // And the format before this one (Health without `packets_unauthorized`).
    assert_eq!(
        decode_checked(&mut stats, &packet(1, 3, &pose)),
        Err(DecodeError::UnsupportedVersion { version: 1 })
    );
    let unknown = MessageKind::ALL.len() as u8 + 1;
    for kind in [0u8, unknown, 200, 255] {
        assert_eq!(
            decode_checked(&mut stats, &packet(FORMAT_VERSION, kind, &pose)),
            Err(DecodeError::UnknownKind { kind })
        );
    }
    // A payload of the wrong kind: a pose fix's bytes labelled as odometry.
    assert!(decode_checked(&mut stats, &packet(FORMAT_VERSION, 4, &pose)).is_err());
    assert_eq!(stats.unsupported_version, 2);
    assert_eq!(stats.unknown_kind, 4);
    assert_eq!(stats.bad_magic, 2);
    assert_eq!(stats.accepted, 0);
}

#[test]
fn a_huge_payload_length_is_refused_before_anything_else() {
    let mut f = packet(FORMAT_VERSION, 2, &[]);
    f[10..14].copy_from_slice(&u32::MAX.to_le_bytes());
    assert!(matches!(
        decode(&f),
        Err(DecodeError::LengthMismatch { .. })
    ));
    // Just over the cap, with the bytes present.
    let big = vec![0u8; MAX_PAYLOAD_LEN + 1];
    assert!(matches!(
        decode(&packet(FORMAT_VERSION, 2, &big)),
        Err(DecodeError::LengthMismatch { .. })
    ));
}

#[test]
fn list_counts_are_capped_and_checked_against_the_bytes() {
    let mut payload = payload_of(&canonical::path().into());
    // The waypoint count sits after path_id, goal_id, issued_ns, frame, off_track_margin_m.
    let at = 4 + 4 + 8 + 1 + 8;
    assert_eq!(u16::from_le_bytes([payload[at], payload[at + 1]]), 4);
    payload[at..at + 2].copy_from_slice(&u16::MAX.to_le_bytes());
    assert_eq!(
        decode(&packet(FORMAT_VERSION, 2, &payload)),
        Err(DecodeError::InvalidValue { field: "waypoints" })
    );
    payload[at..at + 2].copy_from_slice(&(MAX_WAYPOINTS as u16).to_le_bytes());
    assert!(matches!(
        decode(&packet(FORMAT_VERSION, 2, &payload)),
        Err(DecodeError::LengthMismatch { .. })
    ));
    payload[at..at + 2].copy_from_slice(&0u16.to_le_bytes());
    // No waypoints: the four waypoints' bytes are left over.
    assert!(matches!(
        decode(&packet(FORMAT_VERSION, 2, &payload)),
        Err(DecodeError::LengthMismatch { .. })
    ));
    payload.truncate(at + 2);
    assert_eq!(
        decode(&packet(FORMAT_VERSION, 2, &payload)),
        Err(DecodeError::InvalidValue { field: "waypoints" })
    );
}

#[test]
fn forbidden_values_are_named() {
    let pose = payload_of(&canonical::pose_fix().into());
    let with = |at: usize, bytes: &[u8]| {
        let mut p = pose.clone();
        p[at..at + bytes.len()].copy_from_slice(bytes);
        decode(&packet(FORMAT_VERSION, 3, &p))
    };
    // Payload offsets: source 0, time 1..9, reference 9, body 10, position 11..35,
    // orientation tag 35, heading 36..60, covariance 60..348, residual 348..356.
    let invalid = |field| Err(DecodeError::InvalidValue { field });
    assert_eq!(with(0, &[0]), invalid("source"));
    assert_eq!(with(9, &[99]), invalid("frame"));
    assert_eq!(
        with(11, &f64::NAN.to_le_bytes()),
        invalid("position_in_reference_m")
    );
    assert_eq!(
        with(19, &f64::INFINITY.to_le_bytes()),
        invalid("position_in_reference_m")
    );
    assert_eq!(with(35, &[7]), invalid("orientation"));
    assert_eq!(
        with(36, &0.7f64.to_le_bytes()),
        invalid("orientation.heading_in_reference")
    );
    assert_eq!(with(60, &(-1.0f64).to_le_bytes()), invalid("covariance"));
    assert_eq!(with(68, &f64::NAN.to_le_bytes()), invalid("covariance"));
    assert_eq!(with(348, &(-0.5f64).to_le_bytes()), invalid("residual_m"));
    // A negative off-diagonal covariance is fine.
    assert!(with(68, &(-1e-6f64).to_le_bytes()).is_ok());

    // A byte the marker board does not take (01xxxxxx).
    let mut board = payload_of(&canonical::board_command().into());
    board[10] = 0b0100_0001;
    assert_eq!(
        decode(&packet(FORMAT_VERSION, 5, &board)),
        invalid("commands")
    );

    // Text that is not UTF-8, or holds a control character.
    let mut health = payload_of(&canonical::health().into());
    let text_at = 8 + 1 + 1 + 5 * 8 + 1;
    health[text_at] = 0xFF;
    assert_eq!(
        decode(&packet(FORMAT_VERSION, 8, &health)),
        invalid("detail")
    );
    health[text_at] = b'\n';
    assert_eq!(
        decode(&packet(FORMAT_VERSION, 8, &health)),
        invalid("detail")
    );

    // An Option's presence byte other than 0 or 1.
    let mut tracker = payload_of(&canonical::tracker_state().into());
    tracker[8 + 4 + 1] = 2;
    assert_eq!(
        decode(&packet(FORMAT_VERSION, 6, &tracker)),
        invalid("pixel_px")
    );
}

#[test]
fn encoding_refuses_what_decoding_would_reject() {
    let mut out = vec![0xAA, 0xBB];
    let mut fix = canonical::pose_fix();
    fix.position_in_reference_m[1] = f64::NAN;
    assert_eq!(
        encode(&fix.into(), 0, NodeId(0), &mut out),
        Err(EncodeError::InvalidValue {
            field: "position_in_reference_m"
        })
    );
    let mut path = canonical::path();
    path.waypoints.clear();
    assert!(encode(&path.into(), 0, NodeId(0), &mut out).is_err());
    let path = canonical::path_with(MAX_WAYPOINTS + 1);
    assert!(encode(&path.into(), 0, NodeId(0), &mut out).is_err());
    let mut health = canonical::health();
    health.detail = "x".repeat(MAX_DETAIL_BYTES + 1);
    assert!(encode(&health.into(), 0, NodeId(0), &mut out).is_err());
    let mut cmd = canonical::actuator_command();
    cmd.expires_ns = cmd.issued_ns - 1;
    assert!(encode(&cmd.into(), 0, NodeId(0), &mut out).is_err());
    let mut cmd = canonical::actuator_command();
    cmd.actuation = Actuation::Jets { duty: [1.5; 8] };
    assert!(encode(&cmd.into(), 0, NodeId(0), &mut out).is_err());
    let mut board = canonical::board_command();
    board.commands.clear();
    assert!(encode(&board.into(), 0, NodeId(0), &mut out).is_err());
    let mut telemetry = canonical::telemetry();
    telemetry.values[0].name.clear();
    assert!(encode(&telemetry.into(), 0, NodeId(0), &mut out).is_err());
    // Nothing was appended by the failed encodes.
    assert_eq!(out, [0xAA, 0xBB]);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    /// Random bytes: rejected (or, astronomically rarely, a valid message), never a panic.
    #[test]
    fn random_bytes(bytes in prop::collection::vec(any::<u8>(), 0..600)) {
        let mut stats = DecodeStats::new();
        let _ = decode_checked(&mut stats, &bytes);
        prop_assert_eq!(stats.total(), 1);
    }

    /// `decode_prefix` on garbage, and on garbage after a valid packet.
    #[test]
    fn decode_prefix_on_random_bytes(
        m in strategies::message(),
        junk in prop::collection::vec(any::<u8>(), 0..300),
    ) {
        let _ = decode_prefix(&junk);
        let mut bytes = encode_to_vec(&m, 1, NodeId(1)).unwrap();
        let len = bytes.len();
        bytes.extend_from_slice(&junk);
        let (envelope, used) = decode_prefix(&bytes).unwrap();
        prop_assert_eq!(used, len);
        prop_assert_eq!(envelope.message, m);
        bytes.truncate(len - 1);
        prop_assert!(decode_prefix(&bytes).is_err());
    }

    /// Random payloads of every kind behind a valid header and CRC: the payload parser itself
    /// must reject what it cannot read.
    #[test]
    fn random_payloads_behind_a_valid_packet(
        kind in 0u8..12,
        payload in prop::collection::vec(any::<u8>(), 0..400),
    ) {
        let mut stats = DecodeStats::new();
        let _ = decode_checked(&mut stats, &packet(FORMAT_VERSION, kind, &payload));
        prop_assert_eq!(stats.total(), 1);
    }

    /// Arbitrary messages corrupted in several bytes, or truncated, or both.
    #[test]
    fn corrupted_arbitrary_messages(
        m in strategies::message(),
        edits in prop::collection::vec((any::<prop::sample::Index>(), any::<u8>()), 1..4),
        cut in any::<prop::sample::Index>(),
        truncate: bool,
    ) {
        let mut bytes = encode_to_vec(&m, 3, NodeId(4)).unwrap();
        for (at, value) in edits {
            let i = at.index(bytes.len());
            bytes[i] = value;
        }
        if truncate {
            bytes.truncate(cut.index(bytes.len()));
        }
        let mut stats = DecodeStats::new();
        let _ = decode_checked(&mut stats, &bytes);
        prop_assert_eq!(stats.total(), 1);
    }

    /// Corrupted payloads with the CRC recomputed (a bug in the sender, not noise on the
    /// line): the checks behind the CRC reject them or they decode to valid messages.
    #[test]
    fn corrupted_payloads_with_a_valid_crc(
        m in strategies::message(),
        edits in prop::collection::vec((any::<prop::sample::Index>(), any::<u8>()), 1..4),
    ) {
        let mut payload = payload_of(&m);
        if payload.is_empty() {
            return Ok(());
        }
        for (at, value) in edits {
            let i = at.index(payload.len());
            payload[i] = value;
        }
        let mut stats = DecodeStats::new();
        let _ = decode_checked(&mut stats, &packet(FORMAT_VERSION, m.kind() as u8, &payload));
        prop_assert_eq!(stats.total(), 1);
    }
}
