//! Round trips: arbitrary valid messages of every kind encode, then decode to themselves,
//! bit for bit, with their sequence number and sender.
#![allow(
    clippy::unwrap_used,
    reason = "test strategies unwrap known-valid constructors"
)]

mod strategies;

use proptest::prelude::*;
use visnav_bus::*;

fn round_trip(message: Message, sequence: u32, sender: u16) -> Result<(), TestCaseError> {
    prop_assert!(
        message.validate().is_ok(),
        "strategy made an invalid message"
    );
    let bytes = encode_to_vec(&message, sequence, NodeId(sender)).unwrap();
    prop_assert_eq!(bytes.get(3).copied(), Some(message.kind() as u8));
    let mut stats = DecodeStats::new();
    let envelope = stats.decode(&bytes).unwrap();
    prop_assert_eq!(envelope.sequence, sequence);
    prop_assert_eq!(envelope.sender, NodeId(sender));
    // Bit for bit: re-encoding the decoded message gives the same bytes (PartialEq on f64
    // would accept -0.0 for 0.0).
    let again = encode_to_vec(&envelope.message, sequence, NodeId(sender)).unwrap();
    prop_assert_eq!(&again, &bytes);
    prop_assert_eq!(envelope.message, message);
    prop_assert_eq!(stats.accepted, 1);
    prop_assert_eq!(stats.rejected(), 0);
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn goal(m in strategies::goal(), seq: u32, sender: u16) {
        round_trip(m.into(), seq, sender)?;
    }

    #[test]
    fn path(m in strategies::path(), seq: u32, sender: u16) {
        round_trip(m.into(), seq, sender)?;
    }

    #[test]
    fn pose_fix(m in strategies::pose_fix(), seq: u32, sender: u16) {
        round_trip(m.into(), seq, sender)?;
    }

    #[test]
    fn odometry(m in strategies::odometry(), seq: u32, sender: u16) {
        round_trip(m.into(), seq, sender)?;
    }

    #[test]
    fn board_command(m in strategies::board_command(), seq: u32, sender: u16) {
        round_trip(m.into(), seq, sender)?;
    }

    #[test]
    fn tracker_state(m in strategies::tracker_state(), seq: u32, sender: u16) {
        round_trip(m.into(), seq, sender)?;
    }

    #[test]
    fn actuator_command(m in strategies::actuator_command(), seq: u32, sender: u16) {
        round_trip(m.into(), seq, sender)?;
    }

    #[test]
    fn health(m in strategies::health(), seq: u32, sender: u16) {
        round_trip(m.into(), seq, sender)?;
    }

    #[test]
    fn telemetry(m in strategies::telemetry(), seq: u32, sender: u16) {
        round_trip(m.into(), seq, sender)?;
    }

    #[test]
    fn range_reading(m in strategies::range_reading(), seq: u32, sender: u16) {
        round_trip(m.into(), seq, sender)?;
    }

    #[test]
    fn rover_status(m in strategies::rover_status(), seq: u32, sender: u16) {
        round_trip(m.into(), seq, sender)?;
    }

    /// Several packets appended to one buffer each decode on their own.
    #[test]
    fn frames_concatenate(ms in prop::collection::vec(strategies::message(), 1..6)) {
        let mut buffer = Vec::new();
        let mut ends = Vec::new();
        for (i, m) in ms.iter().enumerate() {
            encode(m, i as u32, NodeId(9), &mut buffer).unwrap();
            ends.push(buffer.len());
        }
        let mut start = 0;
        for (m, &end) in ms.iter().zip(&ends) {
            prop_assert_eq!(&decode(&buffer[start..end]).unwrap().message, m);
            start = end;
        }
        // The same, finding the packet boundaries from the headers.
        let mut rest = &buffer[..];
        for (m, &end) in ms.iter().zip(&ends) {
            let (envelope, used) = decode_prefix(rest).unwrap();
            prop_assert_eq!(&envelope.message, m);
            rest = &rest[used..];
            prop_assert_eq!(buffer.len() - rest.len(), end);
        }
        prop_assert!(rest.is_empty());
        prop_assert!(decode_prefix(rest).is_err());
    }
}

#[test]
fn the_largest_path_round_trips() {
    let path = canonical::path_with(MAX_WAYPOINTS);
    let bytes = encode_to_vec(&path.clone().into(), 1, NodeId(1)).unwrap();
    assert!(bytes.len() <= HEADER_LEN + MAX_PAYLOAD_LEN + TRAILER_LEN);
    assert_eq!(decode(&bytes).unwrap().message, Message::Path(path));
}

#[test]
fn every_canonical_message_round_trips() {
    for m in canonical::all() {
        round_trip(m, 77, 3).unwrap();
    }
}
