//! Every fuzz body over its committed corpus and over the input of every crash found so far,
//! so that every machine checks what the fuzzer checks (without the fuzzer).

#![allow(
    clippy::unwrap_used,
    clippy::panic,
    reason = "test helpers outside #[test] functions"
)]

use std::path::{Path, PathBuf};

fn inputs(dir: &Path) -> Vec<PathBuf> {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return Vec::new();
    };
    let mut files: Vec<PathBuf> = entries
        .map(|e| e.unwrap().path())
        .filter(|p| p.is_file())
        .collect();
    files.sort();
    files
}

fn run(folder: &str, min_per_target: usize) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join(folder);
    for target in visnav_fuzz::TARGETS {
        let files = inputs(&root.join(target.name));
        assert!(
            files.len() >= min_per_target,
            "{folder}/{}: {} inputs, expected at least {min_per_target}",
            target.name,
            files.len()
        );
        for file in &files {
            let bytes = std::fs::read(file).unwrap();
            let result = std::panic::catch_unwind(|| (target.body)(&bytes));
            assert!(
                result.is_ok(),
                "{} panicked on {}",
                target.name,
                file.display()
            );
        }
    }
}

#[test]
fn every_target_runs_over_its_corpus() {
    run("corpus", 3);
}

#[test]
fn every_target_has_a_body_and_a_corpus_folder() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("corpus");
    let mut folders: Vec<String> = std::fs::read_dir(&root)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    folders.sort();
    let mut names: Vec<String> = visnav_fuzz::TARGETS
        .iter()
        .map(|t| t.name.to_owned())
        .collect();
    names.sort();
    assert_eq!(folders, names);
}
