//! Image files, on/off sets and image sequences as sources.
#![allow(clippy::unwrap_used, reason = "test helpers outside #[test] functions")]

use std::error::Error;
use std::path::{Path, PathBuf};

use visnav_image::{Image, load_gray_u8, save_u8};
use visnav_io::source::{
    ConstellationSpec, FrameSource, ImageFiles, OnOffSetFiles, SequenceFiles, SequenceManifest,
    SetsManifest, SourceError, StereoImageFiles, StereoSource,
};

fn tmp_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("visnav-src-{}-{name}", std::process::id()));
    std::fs::remove_dir_all(&dir).ok();
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// A `w x h` grey PNG whose pixels are `seed + x + 7 y`.
fn png(dir: &Path, name: &str, w: u32, h: u32, seed: u8) -> PathBuf {
    let data = (0..h)
        .flat_map(|y| (0..w).map(move |x| seed.wrapping_add((x + 7 * y) as u8)))
        .collect();
    let image = Image::from_vec(w, h, 1, data).unwrap();
    let path = dir.join(name);
    save_u8(&path, &image.view()).unwrap();
    path
}

/// An error and its sources joined by `: `, as anyhow's `{:#}` prints them.
fn chain(e: &dyn Error) -> String {
    let mut text = e.to_string();
    let mut source = e.source();
    while let Some(s) = source {
        text.push_str(": ");
        text.push_str(&s.to_string());
        source = s.source();
    }
    text
}

#[test]
fn image_files_come_in_order_at_the_period_and_a_bad_file_is_that_frame_only() {
    let dir = tmp_dir("files");
    let a = png(&dir, "a.png", 5, 4, 0);
    let missing = dir.join("missing.png");
    let b = png(&dir, "b.png", 5, 4, 100);
    let mut source = ImageFiles::new(vec![a.clone(), missing.clone(), b.clone()], 40_000_000);
    assert_eq!(source.describe(), "3 image files");
    let first = source.next_frame().unwrap().unwrap();
    assert_eq!(first.image, load_gray_u8(&a).unwrap());
    assert_eq!(first.time_ns, 0);
    let err = source.next_frame().unwrap_err();
    assert!(matches!(&err, SourceError::Image { path, .. } if *path == missing));
    let third = source.next_frame().unwrap().unwrap();
    assert_eq!(third.image, load_gray_u8(&b).unwrap());
    assert_eq!(third.time_ns, 80_000_000);
    assert!(source.next_frame().unwrap().is_none());
    assert!(source.next_frame().unwrap().is_none());
}

#[test]
fn stereo_files_pair_by_index_and_reject_a_size_mismatch() {
    let dir = tmp_dir("stereo");
    let l0 = png(&dir, "l0.png", 6, 3, 1);
    let r0 = png(&dir, "r0.png", 6, 3, 2);
    let l1 = png(&dir, "l1.png", 6, 3, 3);
    let r1 = png(&dir, "r1.png", 5, 3, 4);
    let l2 = png(&dir, "l2.png", 6, 3, 5);
    let r2 = png(&dir, "r2.png", 6, 3, 6);
    // Handed on as a node would be: boxed, Send, behind the trait.
    let mut head: Box<dyn StereoSource + Send> = Box::new(
        StereoImageFiles::new(
            vec![l0, l1, l2.clone()],
            vec![r0.clone(), r1.clone(), r2],
            1_000,
        )
        .unwrap(),
    );
    let pair = head.capture().unwrap().unwrap();
    assert_eq!(pair.right.image, load_gray_u8(&r0).unwrap());
    let err = head.capture().unwrap_err();
    match &err {
        SourceError::SizeMismatch {
            image,
            expected,
            found,
        } => {
            assert_eq!(image, &r1.display().to_string());
            assert_eq!((*expected, *found), ((6, 3), (5, 3)));
        }
        other => panic!("{other}"),
    }
    assert!(err.to_string().contains("r1.png"), "{err}");
    // The pairing survives the error.
    let pair = head.capture().unwrap().unwrap();
    assert_eq!(pair.left.image, load_gray_u8(&l2).unwrap());
    assert_eq!((pair.left.time_ns, pair.right.time_ns), (2_000, 2_000));
    assert!(head.capture().unwrap().is_none());

    let err = StereoImageFiles::new(vec![], vec![PathBuf::from("x.png")], 1).unwrap_err();
    assert!(matches!(
        err,
        SourceError::UnequalLists { left: 0, right: 1 }
    ));
}

fn write_sets(dir: &Path) -> PathBuf {
    for (k, name) in ["l1", "l0", "r1", "r0"].iter().enumerate() {
        png(dir, &format!("{name}.png"), 8, 6, 40 * k as u8);
    }
    let sets = dir.join("sets.json");
    std::fs::write(
        &sets,
        r#"{"comment": "unknown keys are ignored",
            "frames": [
              {"left_on": "l1.png", "left_off": "l0.png", "right_on": "r1.png", "right_off": "r0.png", "note": 3},
              {"left_on": "l1.png", "left_off": "gone.png", "right_on": "r1.png", "right_off": "r0.png"},
              {"left_on": "l1.png", "left_off": "l0.png", "right_on": "r1.png", "right_off": "r0.png"}
            ],
            "constellation": {"kind": "line", "lbm_m": 0.1, "lmf_m": 0.3, "extra": true}}"#,
    )
    .unwrap();
    sets
}

#[test]
fn sets_manifest_resolves_paths_against_its_folder_and_reads_the_constellation() {
    let dir = tmp_dir("sets");
    let sets = write_sets(&dir);
    let manifest = SetsManifest::read(&sets).unwrap();
    assert_eq!(manifest.frames.len(), 3);
    assert_eq!(manifest.frames[0].left_on, dir.join("l1.png"));
    assert_eq!(manifest.frames[1].left_off, dir.join("gone.png"));
    assert!(manifest.frames[0].right_off.is_absolute());
    assert_eq!(
        manifest.constellation,
        Some(ConstellationSpec {
            kind: "line".into(),
            lbm_m: 0.1,
            lmf_m: 0.3
        })
    );
    let without = SetsManifest::parse(r#"{"frames": []}"#, Path::new("rel/sets.json")).unwrap();
    assert!(without.constellation.is_none() && without.frames.is_empty());
}

#[test]
fn a_set_with_a_missing_image_is_an_error_naming_it_and_the_next_set_goes_on() {
    let dir = tmp_dir("sets-missing");
    let sets = write_sets(&dir);
    let mut reader = OnOffSetFiles::open(&sets).unwrap();
    let first = reader.next_set().unwrap().unwrap();
    assert_eq!(first.left_on, load_gray_u8(dir.join("l1.png")).unwrap());
    assert_eq!(first.left_off, load_gray_u8(dir.join("l0.png")).unwrap());
    assert_eq!(first.right_on, load_gray_u8(dir.join("r1.png")).unwrap());
    assert_eq!(first.right_off, load_gray_u8(dir.join("r0.png")).unwrap());

    let err = reader.next_set().unwrap().unwrap_err();
    let gone = dir.join("gone.png");
    assert!(matches!(&err, SourceError::Image { path, .. } if *path == gone));
    // The text `visnav localize stereo` printed for this set: anyhow's context
    // `reading FILE` over visnav-image's error, printed with `{:#}`.
    let old = format!(
        "reading {}: {}",
        gone.display(),
        chain(&load_gray_u8(&gone).unwrap_err())
    );
    assert_eq!(chain(&err), old);
    assert!(old.contains("gone.png"), "{old}");

    assert!(reader.next_set().unwrap().is_ok());
    assert!(reader.next_set().is_none());
}

#[test]
fn malformed_manifests_say_where() {
    let dir = tmp_dir("bad-manifest");
    let path = dir.join("sets.json");
    std::fs::write(&path, "{\"frames\": [\n  {\"left_on\": \"a.png\"}\n]}").unwrap();
    let err = SetsManifest::read(&path).unwrap_err();
    match &err {
        SourceError::Manifest {
            path: p,
            line,
            message,
            ..
        } => {
            assert_eq!(p, &path);
            assert_eq!(*line, 2);
            assert!(message.contains("left_off"), "{message}");
            assert!(!message.contains("at line"), "{message}");
        }
        other => panic!("{other}"),
    }
    assert!(
        err.to_string()
            .starts_with(&format!("{}:2:", path.display())),
        "{err}"
    );

    std::fs::write(&path, "{\"frames\": [").unwrap();
    assert!(matches!(
        SetsManifest::read(&path).unwrap_err(),
        SourceError::Manifest { .. }
    ));
    let missing = dir.join("none.json");
    assert!(matches!(
        SetsManifest::read(&missing).unwrap_err(),
        SourceError::Io { path, .. } if path == missing
    ));
}

fn write_sequence(dir: &Path, frames: &str) -> PathBuf {
    let path = dir.join("sequence.json");
    std::fs::write(
        &path,
        format!(
            r#"{{"camera": {{"fx": 612.0, "fy": 611.0, "cx": 3.5, "cy": 2.5, "width": 8, "height": 6}},
                "frames": {frames},
                "targets": [{{"id": 1, "xy": [4, 3]}}]}}"#
        ),
    )
    .unwrap();
    path
}

#[test]
fn sequence_frames_come_in_order_timed_by_t_s_or_the_period() {
    let dir = tmp_dir("sequence");
    let a = png(&dir, "0000.png", 8, 6, 0);
    let b = png(&dir, "0001.png", 8, 6, 50);
    let c = png(&dir, "0002.png", 8, 6, 90);
    write_sequence(
        &dir,
        r#"[{"file": "0000.png", "range_m": 10.5, "t_s": 1.25},
            {"file": "0001.png", "range_m": null},
            {"file": "0002.png"}]"#,
    );
    // A folder is read as its sequence.json, as `visnav track --sequence DIR` does.
    let manifest = SequenceManifest::read(&dir).unwrap();
    assert_eq!((manifest.camera.fx, manifest.camera.width), (612.0, 8));
    assert_eq!(
        manifest
            .frames
            .iter()
            .map(|f| f.range_m)
            .collect::<Vec<_>>(),
        [Some(10.5), None, None]
    );
    let mut source = SequenceFiles::new(manifest, 100_000_000);
    let mut got = Vec::new();
    while let Some(frame) = source.next_frame().unwrap() {
        got.push(frame);
    }
    assert_eq!(
        got.iter().map(|f| f.time_ns).collect::<Vec<_>>(),
        [1_250_000_000, 100_000_000, 200_000_000]
    );
    for (frame, path) in got.iter().zip([a, b, c]) {
        assert_eq!(frame.image, load_gray_u8(path).unwrap());
    }
    assert_eq!(source.next_index(), 3);
}

#[test]
fn sequence_errors_name_the_frame_or_field() {
    let dir = tmp_dir("sequence-bad");
    png(&dir, "small.png", 7, 6, 0);
    png(&dir, "ok.png", 8, 6, 0);
    let path = write_sequence(&dir, r#"[{"file": "small.png"}, {"file": "ok.png"}]"#);
    let mut source = SequenceFiles::open(&path, 1).unwrap();
    let err = source.next_frame().unwrap_err();
    assert!(
        matches!(&err, SourceError::SizeMismatch { expected: (8, 6), found: (7, 6), image }
            if image.ends_with("small.png")),
        "{err}"
    );
    assert!(source.next_frame().unwrap().is_some());

    let path = write_sequence(
        &dir,
        r#"[{"file": "ok.png"}, {"file": "ok.png", "t_s": -1}]"#,
    );
    let err = SequenceManifest::read(&path).unwrap_err();
    assert!(
        matches!(&err, SourceError::InvalidManifest { field, .. } if field == "frames[1].t_s"),
        "{err}"
    );
    let path = write_sequence(&dir, r#"[{"range_m": 3}]"#);
    let err = SequenceManifest::read(&path).unwrap_err();
    assert!(
        matches!(&err, SourceError::Manifest { message, .. } if message.contains("file")),
        "{err}"
    );
}
