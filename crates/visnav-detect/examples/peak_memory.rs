//! The VisNav side of `tools/peer/peer_memory.py`: one detector, once, on 1920x1080 frames, in a
//! process that does nothing else, so that the parent can read the process's peak resident
//! memory when it exits.
//!
//! - `peak_memory write DIR`: renders the 1920x1080 simulator frames, `DIR/lander_on.png` and
//!   `DIR/lander_off.png` (the default lander scenario's first on/off pair, left camera, its
//!   stereo head at 1920x1080 landscape with the same 50 deg vertical field of view) and
//!   `DIR/dock_ir.png` (the default dock scenario's first frame, its camera at 1920x1080 with
//!   the focal length scaled from 640x480 by 3).
//! - `peak_memory JOB FILE...`: decodes the grey images, runs the job once and prints one JSON
//!   object `{"job", "found", ...}`. Jobs: `load` (decode only: the baseline the parent
//!   subtracts in its own column), `aruco` (DICT_6X6_250), `apriltag` (DICT_APRILTAG_36h11),
//!   `led-pair ON OFF` (differential detection), `ir` (IR blobs), `chessboard` (9x6 inner
//!   corners).
#![allow(
    clippy::unwrap_used,
    reason = "a command-line harness: a failure should stop it with the message"
)]

use std::path::Path;
use visnav_detect::chessboard::{ChessboardConfig, ChessboardDetector, PatternSize};
use visnav_detect::fiducial::{Detector, DetectorConfig, Dictionary};
use visnav_detect::led::{Config, LedDetector};
use visnav_image::{Image, load_gray_u8, save_u8};
use visnav_sim::scenario::{CameraSpec, Mission, Scenario, Simulation};

const WIDTH: u32 = 1920;
const HEIGHT: u32 = 1080;

fn write(dir: &Path) {
    std::fs::create_dir_all(dir).unwrap();
    let mut s = Scenario::default_for("lander").unwrap();
    s.frames = 2;
    if let Mission::Lander(l) = &mut s.mission {
        l.head.width_px = WIDTH;
        l.head.height_px = HEIGHT;
    }
    let mut sim = Simulation::new(&s).unwrap();
    let on = sim.step().unwrap().unwrap();
    let off = sim.step().unwrap().unwrap();
    save_u8(dir.join("lander_on.png"), &on.views[0].image.view()).unwrap();
    save_u8(dir.join("lander_off.png"), &off.views[0].image.view()).unwrap();

    let mut s = Scenario::default_for("dock").unwrap();
    s.frames = 1;
    if let Mission::Dock(d) = &mut s.mission {
        let scale = f64::from(WIDTH) / f64::from(d.camera.width);
        d.camera = CameraSpec {
            width: WIDTH,
            height: HEIGHT,
            fx: d.camera.fx * scale,
            fy: d.camera.fy * scale,
            cx: (f64::from(WIDTH) - 1.0) / 2.0,
            cy: (f64::from(HEIGHT) - 1.0) / 2.0,
            distortion: d.camera.distortion,
        };
    }
    let ir = Simulation::new(&s).unwrap().step().unwrap().unwrap();
    save_u8(dir.join("dock_ir.png"), &ir.views[0].image.view()).unwrap();
}

fn fiducials(dict: &str, image: &Image<u8>) -> serde_json::Value {
    let d = Dictionary::predefined(dict).unwrap().clone();
    let mut detector = Detector::new(d, DetectorConfig::default()).unwrap();
    let mut out = Vec::new();
    detector.detect_into(&image.view(), &mut out).unwrap();
    serde_json::json!({ "found": out.len() })
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let Some((job, files)) = args.split_first() else {
        eprintln!("usage: peak_memory write DIR | peak_memory JOB FILE...");
        std::process::exit(2);
    };
    if job == "write" {
        let [dir] = files else {
            eprintln!("usage: peak_memory write DIR");
            std::process::exit(2);
        };
        write(Path::new(dir));
        return;
    }
    let images: Vec<Image<u8>> = files.iter().map(|f| load_gray_u8(f).unwrap()).collect();
    let mut result = match (job.as_str(), images.as_slice()) {
        ("load", [_, ..]) => serde_json::json!({ "found": 0 }),
        ("aruco", [image]) => fiducials("DICT_6X6_250", image),
        ("apriltag", [image]) => fiducials("DICT_APRILTAG_36h11", image),
        ("led-pair", [on, off]) => {
            let mut detector = LedDetector::new(Config::default()).unwrap();
            let found = detector
                .detect_differential(&on.view(), &off.view())
                .unwrap();
            serde_json::json!({
                "found": found.blobs.len(),
                "threshold": found.diagnostics.threshold,
            })
        }
        ("ir", [image]) => {
            let mut detector = LedDetector::new(Config::default()).unwrap();
            let found = detector.detect_ir(&image.view()).unwrap();
            serde_json::json!({
                "found": found.blobs.len(),
                "threshold": found.diagnostics.threshold,
            })
        }
        ("chessboard", [image]) => {
            let mut detector = ChessboardDetector::new(ChessboardConfig::default()).unwrap();
            let pattern = PatternSize { cols: 9, rows: 6 };
            let corners = detector.find(&image.view(), pattern).unwrap();
            serde_json::json!({ "found": corners.map_or(0, |c| c.len()) })
        }
        _ => {
            eprintln!("peak_memory: unknown job {job:?} or wrong number of images");
            std::process::exit(2);
        }
    };
    result["job"] = serde_json::json!(job);
    println!("{result}");
}
