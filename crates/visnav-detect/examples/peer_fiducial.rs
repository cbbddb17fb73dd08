//! Peer harness for `tools/peer/peer_fiducial.py --visnav`: times VisNav's fiducial detector on
//! the same inputs as OpenCV, in the same run.
//!
//! - `peer_fiducial --write-sim DIR`: renders the simulated 640x480 follow-mission frame (the
//!   one `benches/fiducial.rs` times: DICT_6X6_250 id 23, 7 cm at 0.6 m, tilted, defocus
//!   0.5 px, read noise) and a frame with no marker (the flat sky), as `DIR/sim_follow.png` and
//!   `DIR/sim_empty.png`.
//! - `peer_fiducial [--loop N] IMAGE DICT [IMAGE DICT ...]`: for each grey image, times
//!   [`Detector::detect_into`] on one core (median over at least 0.5 s and 101 calls after 20
//!   warm-up calls) and prints one JSON object per image: `{"file", "dict", "ns_median",
//!   "found", "ids", "corners"}` (corners per detection in OpenCV's order and convention). `--loop N` instead runs N detections of each image without timing (for
//!   `perf record` and `valgrind --tool=callgrind`).
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a command-line harness: a failure should stop it with the message"
)]

#[path = "../../../tools/peer/peer_harness.rs"]
#[allow(dead_code, reason = "each peer driver uses part of the shared harness")]
mod peer_harness;
use peer_harness::median_ns;
use std::path::Path;

use visnav_detect::fiducial::{Detector, DetectorConfig, Dictionary};
use visnav_image::{load_gray_u8, save_u8};

#[path = "../benches/support/follow_frame.rs"]
mod follow_frame;
use follow_frame::sim_frame;

fn main() {
    let mut args: Vec<String> = std::env::args().skip(1).collect();
    if let [flag, dir] = args.as_slice()
        && flag == "--write-sim"
    {
        let dir = Path::new(dir);
        std::fs::create_dir_all(dir).unwrap();
        save_u8(dir.join("sim_follow.png"), &sim_frame(true).view()).unwrap();
        save_u8(dir.join("sim_empty.png"), &sim_frame(false).view()).unwrap();
        return;
    }
    let mut loops = None;
    if args.first().is_some_and(|a| a == "--loop") && args.len() >= 2 {
        loops = Some(args[1].parse::<usize>().unwrap());
        args.drain(..2);
    }
    if args.is_empty() || !args.len().is_multiple_of(2) {
        eprintln!("usage: peer_fiducial --write-sim DIR | peer_fiducial [--loop N] IMAGE DICT ...");
        std::process::exit(2);
    }
    for pair in args.chunks(2) {
        let (path, dict) = (&pair[0], &pair[1]);
        let img = load_gray_u8(path).unwrap();
        let d = Dictionary::predefined(dict).unwrap().clone();
        let mut det = Detector::new(d, DetectorConfig::default()).unwrap();
        let mut out = Vec::new();
        if let Some(n) = loops {
            for _ in 0..n {
                det.detect_into(std::hint::black_box(&img.view()), &mut out)
                    .unwrap();
            }
            eprintln!("{path}: {} found", out.len());
            continue;
        }
        let ns = median_ns(20, || {
            det.detect_into(std::hint::black_box(&img.view()), &mut out)
                .unwrap();
        });
        let ids: Vec<u32> = out.iter().map(|d| d.id).collect();
        let corners: Vec<[[f64; 2]; 4]> = out.iter().map(|d| d.corners).collect();
        let name = path.rsplit('/').next().unwrap_or(path);
        println!(
            "{}",
            serde_json::json!({
                "file": name,
                "dict": dict,
                "ns_median": ns,
                "found": out.len(),
                "ids": ids,
                "corners": corners,
            })
        );
    }
}
