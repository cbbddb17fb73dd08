//! The marker board driver against the firmware emulator over a real pseudo-terminal pair.
#![cfg(all(feature = "serial", unix))]
#![allow(
    clippy::unwrap_used,
    reason = "test helpers outside #[test] fns unwrap"
)]

use std::time::{Duration, Instant};

use visnav_io::markerboard::{
    BAUD_RATE, BoardState, Brightness, Command, MarkerBoard, MarkerBoardConfig,
    MarkerBoardEmulator, MarkerBoardError, MarkerPosition, NAK, Pattern, Ring, decode,
};

const WAIT: Duration = Duration::from_secs(2);
const ACK: Duration = Duration::from_millis(300);

fn acked(emulator: &MarkerBoardEmulator) -> MarkerBoard {
    MarkerBoard::open(MarkerBoardConfig::new(emulator.port_path()).with_acknowledge(ACK)).unwrap()
}

fn every_command() -> Vec<Command> {
    (0..=255u8).filter_map(|b| decode(b).ok()).collect()
}

#[test]
fn every_command_round_trips_with_acknowledgements() {
    let emulator = MarkerBoardEmulator::spawn(true).unwrap();
    let reader = emulator.reader();
    let mut board = acked(&emulator);
    let mut expected = BoardState::default();
    for command in every_command() {
        board.send(command).unwrap();
        expected = expected.apply(command);
        // The echo comes after the state is updated.
        assert_eq!(reader.state(), expected, "after {command:?}");
    }
    assert_eq!(board.commanded_state(), expected);
    // The counter of bytes sent is bumped after the write returns, which may be after the
    // driver has already read the last echo.
    assert!(reader.wait_until(WAIT, |s| s.bytes_sent == 192));
    let stats = reader.stats();
    assert_eq!(stats.commands_applied, 192);
    assert_eq!(stats.invalid_bytes, 0);
}

#[test]
fn every_command_reaches_a_write_only_board() {
    let emulator = MarkerBoardEmulator::spawn(false).unwrap();
    let reader = emulator.reader();
    let mut board = MarkerBoard::open(MarkerBoardConfig::new(emulator.port_path())).unwrap();
    let mut expected = BoardState::default();
    for (i, command) in every_command().into_iter().enumerate() {
        board.send(command).unwrap();
        expected = expected.apply(command);
        assert!(reader.wait_for_bytes(i as u64 + 1, WAIT));
        assert_eq!(reader.state(), expected, "after {command:?}");
    }
    assert_eq!(reader.stats().bytes_sent, 0);
}

#[test]
fn driver_configures_2400_8n1() {
    let emulator = MarkerBoardEmulator::spawn(false).unwrap();
    let board = MarkerBoard::open(MarkerBoardConfig::new(emulator.port_path())).unwrap();
    let line = board.line_settings().unwrap();
    assert_eq!(line.baud_rate, BAUD_RATE);
    assert!(line.is_board_line(), "{line}");
    assert_eq!(line.to_string(), "2400 8N1");
}

#[test]
fn set_state_and_led_levels_drive_the_simulator() {
    let emulator = MarkerBoardEmulator::spawn(true).unwrap();
    let reader = emulator.reader();
    let mut board = acked(&emulator);
    let target = BoardState {
        pattern: Pattern::OFF
            .with(MarkerPosition::Back, Ring::Outer, true)
            .with(MarkerPosition::Front, Ring::Inner, true),
        inner: Brightness::new(21).unwrap(),
        outer: Brightness::MAX,
    };
    board.set_state(&target).unwrap();
    let leds = reader.state();
    assert_eq!(leds, target);
    assert_eq!(leds.led_level(MarkerPosition::Back, Ring::Outer), 1.0);
    assert_eq!(leds.led_level(MarkerPosition::Middle, Ring::Outer), 0.0);
    assert!((leds.led_level(MarkerPosition::Front, Ring::Inner) - 1.0 / 3.0).abs() < 1e-12);
}

#[test]
fn a_silent_board_times_out_within_the_configured_time() {
    let emulator = MarkerBoardEmulator::spawn(true).unwrap();
    emulator.set_silent(true);
    let mut board = MarkerBoard::open(
        MarkerBoardConfig::new(emulator.port_path()).with_acknowledge(Duration::from_millis(100)),
    )
    .unwrap();
    let start = Instant::now();
    let err = board.set_pattern(Pattern::ALL_ON).unwrap_err();
    let elapsed = start.elapsed();
    assert!(
        matches!(
            err,
            MarkerBoardError::AckTimeout {
                sent: 0x3F,
                timeout_ms: 100,
                ..
            }
        ),
        "{err}"
    );
    assert!(elapsed >= Duration::from_millis(100), "{elapsed:?}");
    // Generous for a loaded CI machine; the point is that it does not wait much longer.
    assert!(elapsed < Duration::from_millis(600), "{elapsed:?}");
    assert!(err.to_string().contains("no acknowledgement"));
    // Nothing was applied and the driver does not believe it was.
    assert_eq!(emulator.reader().state(), BoardState::default());
    assert_eq!(board.commanded_state(), BoardState::default());
    // The board comes back.
    emulator.set_silent(false);
    board.set_pattern(Pattern::ALL_ON).unwrap();
    assert_eq!(emulator.reader().state().pattern, Pattern::ALL_ON);
}

#[test]
fn a_write_only_board_never_acknowledges() {
    let emulator = MarkerBoardEmulator::spawn(false).unwrap();
    let mut board = MarkerBoard::open(
        MarkerBoardConfig::new(emulator.port_path()).with_acknowledge(Duration::from_millis(50)),
    )
    .unwrap();
    let err = board.set_pattern(Pattern::ALL_ON).unwrap_err();
    assert!(matches!(err, MarkerBoardError::AckTimeout { .. }), "{err}");
    // The command did arrive: a write-only board cannot say so.
    assert!(
        emulator
            .reader()
            .wait_until(WAIT, |s| s.commands_applied == 1)
    );
}

#[test]
fn a_lost_byte_is_a_timeout_and_the_next_command_works() {
    let emulator = MarkerBoardEmulator::spawn(true).unwrap();
    let mut board = acked(&emulator);
    emulator.drop_next(1);
    let err = board
        .set_brightness(Ring::Inner, Brightness::new(7).unwrap())
        .unwrap_err();
    assert!(
        matches!(err, MarkerBoardError::AckTimeout { sent: 0x87, .. }),
        "{err}"
    );
    assert!(emulator.reader().wait_until(WAIT, |s| s.bytes_dropped == 1));
    assert_eq!(emulator.reader().state().inner, Brightness::ZERO);
    board
        .set_brightness(Ring::Inner, Brightness::new(7).unwrap())
        .unwrap();
    assert_eq!(emulator.reader().state().inner.level(), 7);
}

#[test]
fn garbage_from_the_board_is_reported_and_the_driver_recovers() {
    let emulator = MarkerBoardEmulator::spawn(true).unwrap();
    let mut board = acked(&emulator);
    for garbage in [0x55u8, 0x00, 0xFF, NAK] {
        emulator.inject_garbage(&[garbage]);
        let err = board
            .set_pattern(Pattern::from_bits(0b10_1010).unwrap())
            .unwrap_err();
        if garbage == NAK {
            assert!(
                matches!(err, MarkerBoardError::Rejected { sent: 0x2A }),
                "{err}"
            );
        } else {
            assert!(
                matches!(err, MarkerBoardError::UnexpectedByte { sent: 0x2A, received } if received == garbage),
                "{err}"
            );
        }
        // The command itself reached the board; its late echo is discarded before the next.
        assert_eq!(emulator.reader().state().pattern.bits(), 0b10_1010);
        board.set_pattern(Pattern::OFF).unwrap();
        assert_eq!(emulator.reader().state().pattern, Pattern::OFF);
    }
    // The rest of a burst of garbage (and the late echo) is dropped with the error, so even
    // the same command sent again is acknowledged by its own echo only.
    emulator.inject_garbage(&[1, 2, 3, 4, 5]);
    let err = board.set_pattern(Pattern::ALL_ON).unwrap_err();
    assert!(
        matches!(err, MarkerBoardError::UnexpectedByte { received: 1, .. }),
        "{err}"
    );
    assert!(board.drain(Duration::from_millis(20)).unwrap().is_empty());
    emulator.drop_next(1);
    let err = board.set_pattern(Pattern::ALL_ON).unwrap_err();
    assert!(matches!(err, MarkerBoardError::AckTimeout { .. }), "{err}");
    board.set_pattern(Pattern::OFF).unwrap();
}

#[test]
fn garbage_from_a_misbehaving_host_is_ignored_and_nakked() {
    let emulator = MarkerBoardEmulator::spawn(true).unwrap();
    let reader = emulator.reader();
    let mut board = acked(&emulator);
    board
        .set_state(&BoardState {
            pattern: Pattern::ALL_ON,
            inner: Brightness::new(5).unwrap(),
            outer: Brightness::new(9).unwrap(),
        })
        .unwrap();
    let before = reader.state();
    // Every non-command byte, raw.
    let junk: Vec<u8> = (0x40..=0x7Fu8).collect();
    board.write_raw(&junk).unwrap();
    assert!(reader.wait_until(WAIT, |s| s.invalid_bytes == 64));
    assert_eq!(reader.state(), before);
    let naks = board.drain(Duration::from_millis(50)).unwrap();
    assert_eq!(naks, vec![NAK; 64]);
    // A raw invalid byte through the acknowledged path is a clear rejection.
    board.write_raw(&[0x41]).unwrap();
    assert!(reader.wait_until(WAIT, |s| s.invalid_bytes == 65));
    assert_eq!(board.drain(Duration::from_millis(50)).unwrap(), vec![NAK]);
    board.set_pattern(Pattern::OFF).unwrap();
    assert_eq!(reader.state().pattern, Pattern::OFF);
}

#[test]
fn a_missing_port_is_a_clear_error() {
    let err =
        MarkerBoard::open(MarkerBoardConfig::new("/dev/visnav-no-such-markerboard")).unwrap_err();
    assert!(matches!(err, MarkerBoardError::Open { .. }), "{err}");
    let text = err.to_string();
    assert!(text.contains("/dev/visnav-no-such-markerboard"), "{text}");
    assert!(text.contains("cannot open marker board port"), "{text}");
}

#[test]
fn invalid_configs_are_rejected_before_opening() {
    let emulator = MarkerBoardEmulator::spawn(false).unwrap();
    for config in [
        MarkerBoardConfig::new(""),
        MarkerBoardConfig::new(emulator.port_path()).with_acknowledge(Duration::ZERO),
        MarkerBoardConfig {
            write_timeout: Duration::from_secs(3600),
            ..MarkerBoardConfig::new(emulator.port_path())
        },
    ] {
        assert!(matches!(
            MarkerBoard::open(config),
            Err(MarkerBoardError::InvalidConfig { .. })
        ));
    }
}

#[test]
fn the_driver_reconnects_to_a_running_emulator() {
    let emulator = MarkerBoardEmulator::spawn(true).unwrap();
    {
        let mut board = acked(&emulator);
        board.set_pattern(Pattern::ALL_ON).unwrap();
    }
    let mut board = acked(&emulator);
    board.set_pattern(Pattern::OFF).unwrap();
    assert_eq!(emulator.reader().state().pattern, Pattern::OFF);
    assert_eq!(emulator.reader().stats().io_errors, 0);
}

/// The board half of a blink cycle (the identification half is `visnav-detect`'s
/// `tests/led_blink.rs`): a brightness level set explicitly (31, what the Micro-RoSA-2 law
/// gives at 5 m, `visnav_control::brightness`) holds, and frame by frame the board lights
/// exactly the LEDs the default code set (`0b011`, `0b101`, `0b110`, bit `k` lit in frame
/// `k`; `visnav_detect::led::blink::BlinkCodeSet::three_leds`) lights.
#[test]
fn a_blink_cycle_through_the_board_lights_each_frames_leds() {
    let emulator = MarkerBoardEmulator::spawn(true).unwrap();
    let reader = emulator.reader();
    let mut board = acked(&emulator);
    board
        .set_brightness(Ring::Outer, Brightness::new(31).unwrap())
        .unwrap();
    assert_eq!(reader.state().outer.level(), 31);

    let codes: [u16; 3] = [0b011, 0b101, 0b110];
    let expected_bits = [0b11_0000, 0b10_1000, 0b01_1000];
    for (k, bits) in expected_bits.into_iter().enumerate() {
        let lit = codes.map(|c| c & (1 << k) != 0);
        let pattern = Pattern::on_ring(Ring::Outer, lit);
        assert_eq!(pattern.bits(), bits, "frame {k}");
        board.set_pattern(pattern).unwrap();
        let leds = reader.state();
        for position in MarkerPosition::ALL {
            assert_eq!(
                leds.led_level(position, Ring::Outer) > 0.0,
                lit[position.index()],
                "frame {k}, {position:?}"
            );
            assert_eq!(leds.led_level(position, Ring::Inner), 0.0);
        }
    }
    assert_eq!(
        Pattern::on_ring(Ring::Inner, codes.map(|c| c & (1 << 2) != 0)).bits(),
        0b00_0011
    );
}

#[test]
fn a_board_that_goes_away_is_an_error_not_a_hang() {
    let emulator = MarkerBoardEmulator::spawn(true).unwrap();
    let mut board = acked(&emulator);
    board.set_pattern(Pattern::ALL_ON).unwrap();
    // Unplugged: the pty's master side closes under the open driver.
    drop(emulator);
    let start = Instant::now();
    for _ in 0..3 {
        let err = board.set_pattern(Pattern::OFF).unwrap_err();
        assert!(
            matches!(
                err,
                MarkerBoardError::Write { .. }
                    | MarkerBoardError::Read { .. }
                    | MarkerBoardError::Drain { .. }
                    | MarkerBoardError::AckTimeout { .. }
            ),
            "{err}"
        );
    }
    assert!(start.elapsed() < Duration::from_secs(2));
    assert_eq!(board.commanded_state().pattern, Pattern::ALL_ON);
}
