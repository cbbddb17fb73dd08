//! The lander's sources without the simulator: on/off image sets and recorded frames serve what
//! they hold, refuse what they cannot give with a clear error, and a recording of what a source
//! took replays byte for byte.
#![allow(clippy::unwrap_used, clippy::expect_used, reason = "test helpers")]

use std::path::{Path, PathBuf};
use visnav_image::Image;
use visnav_io::source::OnOffSetFiles;
use visnav_missions::lander::source::{
    FrameRecordingSource, LedStereoSource, RecordedLedFrames, SetFiles,
};

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("visnav-sources-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A 16x12 grey image whose pixels depend on `k`.
fn image(k: u8) -> Image<u8> {
    let data = (0..16u32 * 12)
        .map(|i| (i as u8).wrapping_mul(7).wrapping_add(k.wrapping_mul(31)))
        .collect();
    Image::from_vec(16, 12, 1, data).unwrap()
}

/// Writes `sets` on/off sets (set s: images 4s..4s+3) and their manifest; returns its path.
fn write_sets(dir: &Path, sets: u8) -> PathBuf {
    let names = ["left_on", "left_off", "right_on", "right_off"];
    let mut frames = Vec::new();
    for s in 0..sets {
        let mut set = serde_json::Map::new();
        for (i, n) in names.iter().enumerate() {
            let file = format!("{n}_{s}.png");
            visnav_image::save_u8(dir.join(&file), &image(4 * s + i as u8).view()).unwrap();
            set.insert((*n).into(), file.into());
        }
        frames.push(serde_json::Value::Object(set));
    }
    let path = dir.join("sets.json");
    std::fs::write(&path, serde_json::json!({ "frames": frames }).to_string()).unwrap();
    path
}

fn set_files(path: &Path) -> SetFiles {
    SetFiles::new(OnOffSetFiles::open(path).unwrap())
}

#[test]
fn image_sets_give_lit_then_dark_frames_and_refuse_single_leds() {
    let dir = scratch("sets");
    let mut source = set_files(&write_sets(&dir, 2));
    assert!(!source.lights_leds_singly());
    for s in 0..2u8 {
        let on = source.capture([true; 3]).unwrap().unwrap();
        let off = source.capture([false; 3]).unwrap().unwrap();
        assert_eq!(on[0], image(4 * s));
        assert_eq!(off[0], image(4 * s + 1));
        assert_eq!(on[1], image(4 * s + 2));
        assert_eq!(off[1], image(4 * s + 3));
    }
    let err = source
        .capture([true, false, false])
        .unwrap_err()
        .to_string();
    assert!(err.contains("all-lit and dark frames only"), "{err}");
    assert!(!source.exhausted());
    assert!(source.capture([true; 3]).unwrap().is_none());
    assert!(source.exhausted());
    // A dark frame before any lit one is an error, not a panic.
    let mut fresh = set_files(&dir.join("sets.json"));
    assert!(fresh.capture([false; 3]).is_err());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn recorded_frames_replay_byte_for_byte_and_refuse_another_schedule() {
    let dir = scratch("recorded");
    let sets = write_sets(&dir, 3);
    let recording = dir.join("frames.mcap");
    let mut taken = Vec::new();
    {
        let mut recorder =
            FrameRecordingSource::new(Box::new(set_files(&sets)), &recording).unwrap();
        for lit in [[true; 3], [false; 3]].iter().cycle().take(6) {
            taken.push(recorder.capture(*lit).unwrap().unwrap());
        }
        assert!(recorder.capture([true; 3]).unwrap().is_none());
    } // dropping the recorder finishes the file
    let mut replay = RecordedLedFrames::open(&recording).unwrap();
    assert_eq!(replay.image_size(), Some((16, 12)));
    for (k, images) in taken.iter().enumerate() {
        let lit = [k % 2 == 0; 3];
        assert_eq!(&replay.capture(lit).unwrap().unwrap(), images, "frame {k}");
    }
    assert!(replay.capture([true; 3]).unwrap().is_none());
    assert!(replay.exhausted());
    // Asking for other LEDs than the recorded frame had is an error naming both.
    let mut other = RecordedLedFrames::open(&recording).unwrap();
    let err = other.capture([false, true, false]).unwrap_err().to_string();
    assert!(
        err.contains("asked for") && err.contains("[true, true, true]"),
        "{err}"
    );
    // A damaged recording is an error, never a panic.
    let mut bytes = std::fs::read(&recording).unwrap();
    bytes.truncate(bytes.len() / 2);
    let cut = dir.join("cut.mcap");
    std::fs::write(&cut, &bytes).unwrap();
    if let Ok(mut partial) = RecordedLedFrames::open(&cut) {
        for _ in 0..8 {
            if !matches!(partial.capture([true; 3]), Ok(Some(_))) {
                break;
            }
            let _ = partial.capture([false; 3]);
        }
    }
    assert!(RecordedLedFrames::open(dir.join("missing.mcap")).is_err());
    let _ = std::fs::remove_dir_all(&dir);
}
