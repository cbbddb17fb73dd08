//! Every crash the fuzzers found, as the input that caused it (`regressions/<target>/`), each
//! in a test named after the bug. A new crash: commit its input there and add a test here.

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
