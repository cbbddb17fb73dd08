//! Camera frames in MCAP recordings: exact round trips, and cut, damaged or wrong messages are
//! errors that say what happened, never panics.
#![cfg(feature = "recording")]
#![allow(clippy::unwrap_used, reason = "test helpers outside #[test] functions")]

use std::path::{Path, PathBuf};

use visnav_image::Image;
use visnav_io::recording::{Recorder, RecorderOptions};
use visnav_io::source::{
    Frame, FrameRecorder, FrameSource, GRAY_IMAGE_ENCODING, GRAY_IMAGE_SCHEMA, RecordedFrames,
    RecordedStereo, SourceError, StereoFrame, StereoSource, camera_topic, decode_gray_image,
    encode_gray_image,
};

fn tmp(name: &str) -> PathBuf {
    std::env::temp_dir().join(format!("visnav-src-rec-{}-{name}.mcap", std::process::id()))
}

/// Frame `k` of camera `side`: sizes vary (1x1 among them), pixels differ per side and frame.
fn frame(k: u32, side: u8) -> Frame {
    let (w, h) = [(16, 8), (1, 1), (37, 11), (16, 8)][k as usize % 4];
    let data = (0..w * h)
        .map(|i| {
            (i as u8)
                .wrapping_mul(13)
                .wrapping_add((k as u8).wrapping_mul(31).wrapping_add(side))
        })
        .collect();
    Frame {
        image: Image::from_vec(w, h, 1, data).unwrap(),
        time_ns: 1_000_000_007 * u64::from(k) + u64::from(side),
    }
}

fn write_stereo(path: &Path, n: u32, flush_every: usize) {
    let options = RecorderOptions {
        flush_every,
        ..RecorderOptions::default()
    };
    let mut rec = FrameRecorder::create(path, options).unwrap();
    let left = rec.camera("left").unwrap();
    let right = rec.camera("right").unwrap();
    for k in 0..n {
        let pair = StereoFrame {
            left: frame(k, 0),
            right: frame(k, 1),
        };
        rec.write_stereo(left, right, &pair).unwrap();
    }
    let summary = rec.finish().unwrap();
    assert_eq!((summary.messages, summary.channels), (2 * u64::from(n), 2));
}

#[test]
fn frames_written_then_read_back_are_byte_identical() {
    let path = tmp("roundtrip");
    write_stereo(&path, 10, 3);
    let mut left = RecordedFrames::open(&path, &camera_topic("left")).unwrap();
    assert!(left.describe().contains("/camera/left/image"));
    for k in 0..10 {
        assert_eq!(
            left.next_frame().unwrap().unwrap(),
            frame(k, 0),
            "frame {k}"
        );
    }
    assert!(left.next_frame().unwrap().is_none());

    let mut head: Box<dyn StereoSource + Send> = Box::new(
        RecordedStereo::open(&path, &camera_topic("left"), &camera_topic("right")).unwrap(),
    );
    for k in 0..10 {
        let pair = head.capture().unwrap().unwrap();
        assert_eq!(
            (pair.left, pair.right),
            (frame(k, 0), frame(k, 1)),
            "pair {k}"
        );
    }
    assert!(head.capture().unwrap().is_none());
    std::fs::remove_file(&path).ok();
}

#[test]
fn the_message_layout_is_a_little_endian_header_then_rows() {
    let image = Image::from_vec(3, 2, 1, vec![1, 2, 3, 4, 5, 6]).unwrap();
    let bytes = encode_gray_image(&image).unwrap();
    assert_eq!(bytes, [3, 0, 0, 0, 2, 0, 0, 0, 1, 2, 3, 4, 5, 6]);
    assert_eq!(decode_gray_image(&bytes).unwrap(), image);
    assert!(matches!(
        decode_gray_image(&bytes[..13]).unwrap_err(),
        SourceError::BufferTooShort {
            expected: 14,
            found: 13
        }
    ));
    assert!(matches!(
        decode_gray_image(&bytes[..5]).unwrap_err(),
        SourceError::BufferTooShort {
            expected: 8,
            found: 5
        }
    ));
    let rgb = Image::<u8>::new(2, 2, 3).unwrap();
    assert!(matches!(
        encode_gray_image(&rgb).unwrap_err(),
        SourceError::NotGrey { channels: 3 }
    ));
}

#[test]
fn a_file_cut_anywhere_replays_a_prefix_then_says_it_was_cut() {
    let path = tmp("cut-source");
    write_stereo(&path, 12, 2);
    let bytes = std::fs::read(&path).unwrap();
    let cut_path = tmp("cut");
    let (mut truncated, mut unreadable, mut most) = (0, 0, 0);
    for cut in 0..bytes.len() {
        std::fs::write(&cut_path, &bytes[..cut]).unwrap();
        let mut source = match RecordedFrames::open(&cut_path, &camera_topic("left")) {
            Ok(s) => s,
            Err(SourceError::Recording(_)) => {
                unreadable += 1;
                continue;
            }
            Err(e) => panic!("cut at {cut}: {e}"),
        };
        let mut k = 0;
        loop {
            match source.next_frame() {
                Ok(Some(f)) => {
                    assert_eq!(f, frame(k, 0), "cut at {cut}, frame {k}");
                    k += 1;
                }
                Ok(None) => panic!("cut at {cut}: ended without saying the file was cut"),
                Err(SourceError::Truncated { frames, .. }) => {
                    assert_eq!(frames, k as usize);
                    truncated += 1;
                    break;
                }
                Err(e) => panic!("cut at {cut}: {e}"),
            }
        }
        most = most.max(k);
        assert!(source.next_frame().unwrap().is_none());
    }
    // A crash loses at most the chunk being filled (2 messages: one stereo pair) and the
    // summary; nearly every cut still opens.
    assert!(most >= 11, "at most {most} frames survived a cut");
    assert!(unreadable <= 8, "{unreadable} cuts could not be opened");
    println!(
        "{} cuts: {truncated} replayed a prefix, {unreadable} unreadable, best {most} of 12 frames",
        bytes.len()
    );
    std::fs::remove_file(&path).ok();
    std::fs::remove_file(&cut_path).ok();
}

#[test]
fn damaged_bytes_never_panic() {
    let path = tmp("damage-source");
    write_stereo(&path, 6, 2);
    let bytes = std::fs::read(&path).unwrap();
    let damaged_path = tmp("damaged");
    for at in 0..bytes.len() {
        let mut damaged = bytes.clone();
        damaged[at] ^= [0xA5, 0xFF, 0x01][at % 3];
        std::fs::write(&damaged_path, &damaged).unwrap();
        if let Ok(mut s) =
            RecordedStereo::open(&damaged_path, &camera_topic("left"), &camera_topic("right"))
        {
            // Bounded: each call consumes a pair or ends.
            for _ in 0..20 {
                if let Ok(None) = s.capture() {
                    break;
                }
            }
        }
    }
    std::fs::remove_file(&path).ok();
    std::fs::remove_file(&damaged_path).ok();
}

#[test]
fn wrong_messages_topics_and_counts_are_clear_errors() {
    let path = tmp("wrong");
    let mut rec = Recorder::create(&path, RecorderOptions::default()).unwrap();
    let left = rec
        .channel(
            &camera_topic("left"),
            GRAY_IMAGE_SCHEMA,
            GRAY_IMAGE_ENCODING,
        )
        .unwrap();
    let right = rec
        .channel(
            &camera_topic("right"),
            GRAY_IMAGE_SCHEMA,
            GRAY_IMAGE_ENCODING,
        )
        .unwrap();
    let other = rec
        .channel("/camera/odd/image", "visnav.Other", "json")
        .unwrap();
    let good = encode_gray_image(&frame(0, 0).image).unwrap();
    // Header says 16x8 (136 bytes); the message has 100.
    rec.write(left, 5, 5, &good[..100]).unwrap();
    rec.write(left, 6, 6, &good).unwrap();
    rec.write(left, 7, 7, &good).unwrap();
    rec.write(right, 5, 5, &good).unwrap();
    rec.write(right, 6, 6, &good).unwrap();
    rec.write(other, 1, 1, b"{}").unwrap();
    rec.finish().unwrap();

    let mut source = RecordedFrames::open(&path, &camera_topic("left")).unwrap();
    let err = source.next_frame().unwrap_err();
    assert!(
        matches!(&err, SourceError::MessageSize { index: 0, expected: 136, found: 100, topic, .. }
            if topic == "/camera/left/image"),
        "{err}"
    );
    assert_eq!(source.next_frame().unwrap().unwrap().time_ns, 6);

    let mut odd = RecordedFrames::open(&path, "/camera/odd/image").unwrap();
    assert!(matches!(
        odd.next_frame().unwrap_err(),
        SourceError::WrongSchema { found, .. } if found == "visnav.Other"
    ));

    let err = RecordedFrames::open(&path, "/camera/front/image").unwrap_err();
    match &err {
        SourceError::NoSuchTopic { available, .. } => assert_eq!(available.len(), 3),
        other => panic!("{other}"),
    }
    assert!(err.to_string().contains("/camera/front/image"), "{err}");

    // Left has 3 frames, right 2: the first pair's left is the bad message, then one good
    // pair, then the unpaired frame is reported.
    let mut stereo =
        RecordedStereo::open(&path, &camera_topic("left"), &camera_topic("right")).unwrap();
    assert!(matches!(
        stereo.capture().unwrap_err(),
        SourceError::MessageSize { .. }
    ));
    assert!(stereo.capture().unwrap().is_some());
    let err = stereo.capture().unwrap_err();
    assert!(
        matches!(
            err,
            SourceError::Unpaired {
                left_frames: 3,
                right_frames: 2,
                ..
            }
        ),
        "{err}"
    );
    assert!(stereo.capture().unwrap().is_none());

    let not_mcap = tmp("not-mcap");
    std::fs::write(&not_mcap, b"definitely not an MCAP file").unwrap();
    assert!(matches!(
        RecordedFrames::open(&not_mcap, "/x").unwrap_err(),
        SourceError::Recording(_)
    ));
    std::fs::remove_file(&path).ok();
    std::fs::remove_file(&not_mcap).ok();
}
