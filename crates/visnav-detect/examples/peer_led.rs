//! Peer harness for `tools/peer/peer_led.py`.
//!
//! - `peer_led --write DIR`: simulates the default lander scenario's first on/off pair (left
//!   camera, noisy sensor) and the default dock scenario's first frame, and writes
//!   `DIR/on.png`, `DIR/off.png` and `DIR/ir.png`.
//! - `peer_led DIR`: reads them, times [`LedDetector::detect_differential`] on the pair and
//!   [`LedDetector::detect_ir`] on the IR frame, on one core (median over at least 0.5 s of
//!   calls each), and prints one JSON object: `{"width", "height", "led_differential_ns",
//!   "threshold", "blobs": [[x, y] ...], "led_ir_ns", "ir_threshold", "ir_blobs"}`.
#![allow(
    clippy::unwrap_used,
    reason = "a command-line harness: a failure should stop it with the message"
)]

#[path = "../../../tools/peer/peer_harness.rs"]
#[allow(dead_code, reason = "each peer driver uses part of the shared harness")]
mod peer_harness;
use peer_harness::median_ns;
use std::path::Path;
use visnav_detect::led::{Config, LedDetector};
use visnav_image::{load_gray_u8, save_u8};
use visnav_sim::scenario::{Scenario, Simulation};

fn write(dir: &Path) {
    std::fs::create_dir_all(dir).unwrap();
    let mut s = Scenario::default_for("lander").unwrap();
    s.frames = 2;
    let mut sim = Simulation::new(&s).unwrap();
    let on = sim.step().unwrap().unwrap();
    let off = sim.step().unwrap().unwrap();
    save_u8(dir.join("on.png"), &on.views[0].image.view()).unwrap();
    save_u8(dir.join("off.png"), &off.views[0].image.view()).unwrap();
    let mut s = Scenario::default_for("dock").unwrap();
    s.frames = 1;
    let ir = Simulation::new(&s).unwrap().step().unwrap().unwrap();
    save_u8(dir.join("ir.png"), &ir.views[0].image.view()).unwrap();
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.as_slice() {
        [flag, dir] if flag == "--write" => write(Path::new(dir)),
        [dir] => {
            let dir = Path::new(dir);
            let on = load_gray_u8(dir.join("on.png")).unwrap();
            let off = load_gray_u8(dir.join("off.png")).unwrap();
            let mut detector = LedDetector::new(Config::default()).unwrap();
            let ns = median_ns(50, || {
                let found = detector
                    .detect_differential(&on.view(), &off.view())
                    .unwrap();
                std::hint::black_box(found.blobs.len());
            });
            let found = detector
                .detect_differential(&on.view(), &off.view())
                .unwrap();
            let blobs: Vec<[f64; 2]> = found.blobs.iter().map(|b| b.centroid_px).collect();
            let threshold = found.diagnostics.threshold;
            let ir = load_gray_u8(dir.join("ir.png")).unwrap();
            let ir_ns = median_ns(50, || {
                let found = detector.detect_ir(&ir.view()).unwrap();
                std::hint::black_box(found.blobs.len());
            });
            let found = detector.detect_ir(&ir.view()).unwrap();
            let ir_blobs: Vec<[f64; 2]> = found.blobs.iter().map(|b| b.centroid_px).collect();
            println!(
                "{}",
                serde_json::json!({
                    "width": on.width(),
                    "height": on.height(),
                    "led_differential_ns": ns,
                    "threshold": threshold,
                    "blobs": blobs,
                    "led_ir_ns": ir_ns,
                    "ir_threshold": found.diagnostics.threshold,
                    "ir_blobs": ir_blobs,
                })
            );
        }
        _ => {
            eprintln!("usage: peer_led --write DIR | peer_led DIR");
            std::process::exit(2);
        }
    }
}
