//! The VisNav half of `tools/peer/peer_sgm.py`: writes the lander scenario's rectified stereo
//! pair (left.png, right.png), its true disparity (truth.f32, little-endian, row-major) and the
//! valid region (meta.json) to DIR, runs semi-global matching on it REPEATS times, writes the
//! disparity (visnav.f32, NaN where invalid) and prints the best time as JSON.
//!
//! `cargo run --release -p visnav-terrain --example peer_sgm -- DIR [REPEATS]`
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "a benchmark driver"
)]

#[path = "../tests/common/lander_pair.rs"]
#[allow(
    dead_code,
    reason = "the test uses the whole pair; this driver not the world pose"
)]
mod lander_pair;

use std::io::Write;
use std::time::Instant;
use visnav_image::Image;
use visnav_terrain::{Sgm, SgmConfig, filter_speckles};

fn write_f32(path: &std::path::Path, values: impl Iterator<Item = f32>) {
    let mut f = std::io::BufWriter::new(std::fs::File::create(path).unwrap());
    for v in values {
        f.write_all(&v.to_le_bytes()).unwrap();
    }
}

fn main() {
    let mut args = std::env::args().skip(1);
    let dir = std::path::PathBuf::from(args.next().expect("usage: peer_sgm DIR [REPEATS]"));
    let repeats: usize = args.next().map_or(3, |s| s.parse().unwrap());
    let pair = lander_pair::lander_pair();
    let (w, h) = pair.rectifier.size();
    visnav_image::io::save_u8(dir.join("left.png"), &pair.left.view()).unwrap();
    visnav_image::io::save_u8(dir.join("right.png"), &pair.right.view()).unwrap();
    write_f32(&dir.join("truth.f32"), pair.truth.iter().map(|&d| d as f32));
    let roi = pair.rectifier.rectification().roi1;
    // The settings ground control uses (crates/visnav-missions/src/lander/traverse.rs).
    let config = SgmConfig::sparse_census(16, 208).unwrap();
    let meta = serde_json::json!({
        "width": w, "height": h, "min_disparity": 16, "num_disparities": 208,
        "roi": [roi.x, roi.y, roi.width, roi.height],
    });
    std::fs::write(dir.join("meta.json"), meta.to_string()).unwrap();
    let mut sgm = Sgm::new(config, w, h).unwrap();
    let mut disparity = Image::default();
    let (mut labels, mut stack) = (Vec::new(), Vec::new());
    let mut best = f64::INFINITY;
    for _ in 0..repeats {
        let t0 = Instant::now();
        sgm.compute(&pair.left, &pair.right, &mut disparity)
            .unwrap();
        filter_speckles(&mut disparity, 1.0, 400, &mut labels, &mut stack);
        best = best.min(t0.elapsed().as_secs_f64());
    }
    write_f32(
        &dir.join("visnav.f32"),
        disparity.as_slice().iter().copied(),
    );
    println!("{}", serde_json::json!({ "seconds": best }));
}
