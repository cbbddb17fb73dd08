//! The VisNav side of `tools/peer/peer_calib.py`: finds the chessboards in the 26 images of
//! OpenCV's 13 stereo pairs, calibrates both cameras and the pair, and prints the best of
//! `REPEATS` times of each step as one JSON object.
//!
//! `cargo run --release -p visnav-calib --example peer_calib -- DATA_DIR`

use std::time::Instant;
use visnav_calib::{
    BoardFinder, BoardSpec, BoardView, MonoOptions, OutlierPolicy, StereoOptions, calibrate_mono,
    calibrate_stereo,
};

const PAIRS: [&str; 13] = [
    "01", "02", "03", "04", "05", "06", "07", "08", "09", "11", "12", "13", "14",
];
const REPEATS: usize = 5;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let dir = std::env::args()
        .nth(1)
        .ok_or("usage: peer_calib DATA_DIR")?;
    let mut images = Vec::new();
    for side in ["left", "right"] {
        for p in PAIRS {
            images.push(visnav_image::io::load_gray_u8(format!(
                "{dir}/{side}{p}.jpg"
            ))?);
        }
    }
    let spec = BoardSpec::parse("chessboard:9x6:0.025")?;
    let mut finder = BoardFinder::new(&spec)?;
    let mut best_find = f64::INFINITY;
    let mut views: Vec<BoardView> = Vec::new();
    for _ in 0..REPEATS {
        let t0 = Instant::now();
        views.clear();
        for img in &images {
            let found = finder.find(&img.view())?.ok_or("a board was not found")?;
            views.push(found.view);
        }
        best_find = best_find.min(t0.elapsed().as_secs_f64());
    }
    let (left, right) = views.split_at(PAIRS.len());
    let keep = MonoOptions {
        outliers: OutlierPolicy::KEEP_ALL,
        ..MonoOptions::default()
    };
    let mut best_mono = f64::INFINITY;
    let mut rms = 0.0;
    for _ in 0..REPEATS {
        let t0 = Instant::now();
        let cal = calibrate_mono(left, (640, 480), &keep)?;
        best_mono = best_mono.min(t0.elapsed().as_secs_f64());
        rms = cal.rms_px;
    }
    let stereo_opts = StereoOptions {
        outliers: OutlierPolicy::KEEP_ALL,
        ..StereoOptions::default()
    };
    let mut best_stereo = f64::INFINITY;
    let mut stereo_rms = 0.0;
    for _ in 0..REPEATS {
        let t0 = Instant::now();
        let cal = calibrate_stereo(left, right, (640, 480), &stereo_opts)?;
        best_stereo = best_stereo.min(t0.elapsed().as_secs_f64());
        stereo_rms = cal.rms_px;
    }
    println!(
        "{{\"find_26_s\": {best_find}, \"mono_left_s\": {best_mono}, \"stereo_s\": {best_stereo}, \"mono_left_rms_px\": {rms}, \"stereo_rms_px\": {stereo_rms}}}"
    );
    Ok(())
}
