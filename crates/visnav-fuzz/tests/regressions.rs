//! Every crash the fuzzers found, as the input that caused it (`regressions/<target>/`), each
//! in a test named after the bug. A new crash: commit its input there and add a test here.

#![allow(
    clippy::unwrap_used,
    clippy::panic,
    reason = "test helpers outside #[test] functions"
)]

use std::path::Path;

fn inputs(target: &str, prefix: &str) -> Vec<(String, Vec<u8>)> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("regressions")
        .join(target);
    let mut found: Vec<(String, Vec<u8>)> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| {
            p.file_name()
                .is_some_and(|n| n.to_string_lossy().starts_with(prefix))
        })
        .map(|p| (p.display().to_string(), std::fs::read(&p).unwrap()))
        .collect();
    found.sort();
    assert!(!found.is_empty(), "no {target}/{prefix}* inputs");
    found
}

/// Each `recording/{prefix}*` input, read, is an incomplete recording whose reason for stopping
/// says `reason` (or an error), and its fuzz body does not panic.
fn recordings_stop_as_damage(prefix: &str, reason: &str) {
    for (name, bytes) in inputs("recording", prefix) {
        let rec = visnav_io::recording::parse_recording(&bytes, Path::new(&name));
        if let Ok(rec) = &rec {
            assert!(!rec.complete, "{name}");
            assert!(
                rec.stopped_because
                    .as_deref()
                    .is_some_and(|w| w.contains(reason)),
                "{name}: {:?}",
                rec.stopped_because
            );
        }
        visnav_fuzz::recording(&bytes);
    }
}

/// serde_json's default float parser can be 1 ulp off (0.22222222226179938 read as
/// ...936): a scenario written as JSON and read back was not the same scenario. Fixed by
/// serde_json's `float_roundtrip` feature in the workspace.
#[test]
fn scenario_floats_survive_a_json_round_trip() {
    for (name, bytes) in inputs("manifests", "float-not-round-tripped") {
        let text = std::str::from_utf8(&bytes).unwrap();
        let scenario = visnav_sim::scenario::Scenario::from_json(text)
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        let again =
            visnav_sim::scenario::Scenario::from_json(&serde_json::to_string(&scenario).unwrap())
                .unwrap();
        assert_eq!(again, scenario, "{name}");
        visnav_fuzz::manifests(&bytes);
    }
    // The value of the first input, exactly.
    let v: f64 = serde_json::from_str("0.22222222226179938").unwrap();
    assert_eq!(v, 0.22222222226179938_f64);
}

/// A record whose length is near `u64::MAX` (or far past the end of the file) made the mcap
/// reader overflow (`attempt to add with overflow` in its linear reader, a subtraction in its
/// chunk reader): a panic with overflow checks on, a wrapped length without. Fixed in
/// `visnav_io::recording`: such a record is damage, cut off and reported before the reader
/// sees it.
#[test]
fn a_record_length_past_the_file_is_damage_not_an_overflow() {
    recordings_stop_as_damage("record-length-overflows", "more than the file holds");
}

/// An attachment record whose name, media type and data lengths add up to more than the record
/// made the mcap reader slice out of range (`slice index starts at 32 but ends at 28`): a
/// panic in every build. Fixed in `visnav_io::recording`: such an attachment is damage.
#[test]
fn an_attachment_whose_lengths_overrun_it_is_damage_not_a_panic() {
    recordings_stop_as_damage("attachment-overruns", "attachment");
}

/// A chunk cut by the end of the file made the mcap reader's chunk reader underflow
/// (`attempt to subtract with overflow`). Fixed in `visnav_io::recording`: the file is read up
/// to that chunk, and the cut is the reason it stopped.
#[test]
fn a_chunk_cut_by_the_end_of_the_file_is_a_cut_not_an_underflow() {
    for (name, bytes) in inputs("recording", "chunk-cut-short") {
        if let Ok(rec) = visnav_io::recording::parse_recording(&bytes, Path::new(&name)) {
            assert!(!rec.complete, "{name}");
        }
        visnav_fuzz::recording(&bytes);
    }
}
