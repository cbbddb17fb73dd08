//! MCAP recordings: exact round trips, and a file cut anywhere (a crash) loses at most the
//! chunk being filled.
#![cfg(feature = "recording")]
#![allow(clippy::unwrap_used, reason = "test helpers outside #[test] functions")]

use std::path::PathBuf;
use visnav_io::recording::{Recorder, RecorderOptions, read_recording};

fn tmp(name: &str) -> PathBuf {
    std::env::temp_dir().join(format!("visnav-rec-{}-{name}.mcap", std::process::id()))
}

fn payload(k: u64) -> Vec<u8> {
    // Varying lengths, including empty, so chunk boundaries fall everywhere.
    (0..(k * 7 % 53))
        .map(|i| (i as u8).wrapping_mul(31).wrapping_add(k as u8))
        .collect()
}

fn write(path: &PathBuf, n: u64, flush_every: usize) {
    let mut rec = Recorder::create(
        path,
        RecorderOptions {
            flush_every,
            ..Default::default()
        },
    )
    .unwrap();
    let fix = rec
        .channel("/lander/fix", "visnav.PoseFix", "visnav-bus")
        .unwrap();
    let odo = rec
        .channel("/rover/odometry", "visnav.Odometry", "visnav-bus")
        .unwrap();
    for k in 0..n {
        let ch = if k.is_multiple_of(3) { odo } else { fix };
        rec.write(ch, 1_000 * k, 1_000 * k - k, &payload(k))
            .unwrap();
    }
    let summary = rec.finish().unwrap();
    assert_eq!(summary.messages, n);
}

#[test]
fn round_trip_is_exact() {
    let path = tmp("roundtrip");
    write(&path, 500, 32);
    let r = read_recording(&path).unwrap();
    assert!(r.complete, "{:?}", r.stopped_because);
    assert_eq!(r.messages.len(), 500);
    for (k, m) in r.messages.iter().enumerate() {
        let k = k as u64;
        assert_eq!(m.data, payload(k));
        assert_eq!(m.log_time_ns, 1_000 * k);
        assert_eq!(m.publish_time_ns, 1_000 * k - k);
        assert_eq!(m.sequence, k as u32);
        assert_eq!(
            m.topic,
            if k.is_multiple_of(3) {
                "/rover/odometry"
            } else {
                "/lander/fix"
            }
        );
    }
    std::fs::remove_file(&path).ok();
}

#[test]
fn a_file_cut_anywhere_keeps_every_complete_chunk() {
    let path = tmp("cut");
    let flush_every = 16;
    // Write while watching the file on disk: each time it grows, a chunk has been written
    // through, and the messages so far are safe from a crash from then on.
    let mut safe_points: Vec<(u64, usize)> = Vec::new();
    let n = 200u64;
    let mut rec = Recorder::create(
        &path,
        RecorderOptions {
            flush_every,
            ..Default::default()
        },
    )
    .unwrap();
    let ch = rec
        .channel("/lander/fix", "visnav.PoseFix", "visnav-bus")
        .unwrap();
    let mut last_len = 0;
    for k in 0..n {
        rec.write(ch, k, k, &payload(k)).unwrap();
        let len = std::fs::metadata(&path).unwrap().len();
        if (k as usize + 1).is_multiple_of(flush_every) {
            // The recorder ended a chunk: it must be on disk now.
            assert!(
                len > last_len,
                "chunk after message {k} not written through"
            );
            safe_points.push((len, k as usize + 1));
        }
        last_len = len;
    }
    rec.finish().unwrap();
    assert!(
        safe_points.len() >= (n as usize) / flush_every,
        "chunks were not written through"
    );
    let bytes = std::fs::read(&path).unwrap();
    let full = read_recording(&path).unwrap().messages;
    assert_eq!(full.len(), n as usize);
    let cut_path = tmp("cut-prefix");
    let mut cuts: Vec<usize> = (8..bytes.len()).step_by(37).collect();
    cuts.extend([bytes.len() - 1, bytes.len() - 9]);
    for cut in cuts {
        std::fs::write(&cut_path, &bytes[..cut]).unwrap();
        let r = read_recording(&cut_path).unwrap();
        assert!(
            !r.complete,
            "cut at {cut} of {} read as complete",
            bytes.len()
        );
        // What was read is a prefix of the truth...
        assert_eq!(r.messages[..], full[..r.messages.len()], "cut at {cut}");
        // ...with at least every message that was safe on disk before the cut.
        let safe = safe_points
            .iter()
            .filter(|(len, _)| *len as usize <= cut)
            .map(|&(_, m)| m)
            .max()
            .unwrap_or(0);
        assert!(
            r.messages.len() >= safe,
            "cut at {cut}: read {} of {safe} safe messages",
            r.messages.len()
        );
    }
    std::fs::remove_file(&path).ok();
    std::fs::remove_file(&cut_path).ok();
}

#[test]
fn garbage_and_missing_files_are_errors_not_panics() {
    let path = tmp("garbage");
    std::fs::write(&path, b"definitely not mcap").unwrap();
    assert!(read_recording(&path).is_err());
    std::fs::write(&path, b"").unwrap();
    assert!(read_recording(&path).is_err());
    // The right magic, then garbage: no messages, incomplete, no panic.
    let mut bytes = b"\x89MCAP0\r\n".to_vec();
    bytes.extend((0..4000u32).map(|i| (i.wrapping_mul(2654435761) >> 13) as u8));
    std::fs::write(&path, &bytes).unwrap();
    if let Ok(r) = read_recording(&path) {
        assert!(!r.complete);
    }
    assert!(read_recording(tmp("does-not-exist")).is_err());
    std::fs::remove_file(&path).ok();
    // A channel id handed out by another recorder is refused.
    let mut rec = Recorder::create(tmp("badchan"), RecorderOptions::default()).unwrap();
    let fake = {
        let mut other = Recorder::create(tmp("badchan2"), RecorderOptions::default()).unwrap();
        other.channel("/a", "A", "x").unwrap();
        other.channel("/b", "B", "x").unwrap()
    };
    assert!(rec.write(fake, 0, 0, b"x").is_err());
    assert!(
        Recorder::create(
            tmp("zero"),
            RecorderOptions {
                flush_every: 0,
                ..Default::default()
            }
        )
        .is_err()
    );
}

#[test]
fn a_damaged_byte_anywhere_is_reported_never_a_panic() {
    // The mcap reader underflows (a panic with overflow checks on) on a chunk whose records
    // overrun it; read_recording cuts such a chunk off and reports it.
    let path = tmp("damage-source");
    write(&path, 40, 4);
    let bytes = std::fs::read(&path).unwrap();
    let damaged_path = tmp("damaged");
    let mut reported = 0;
    for at in 0..bytes.len() {
        let mut damaged = bytes.clone();
        damaged[at] ^= 0x80;
        std::fs::write(&damaged_path, &damaged).unwrap();
        if let Ok(r) = read_recording(&damaged_path)
            && r.stopped_because
                .as_deref()
                .is_some_and(|w| w.contains("is damaged"))
        {
            assert!(!r.complete);
            reported += 1;
        }
    }
    assert!(reported > 0, "no damaged chunk was reported");
    println!(
        "{} damaged files, {reported} reported as a damaged chunk",
        bytes.len()
    );
    std::fs::remove_file(&path).ok();
    std::fs::remove_file(&damaged_path).ok();
}
