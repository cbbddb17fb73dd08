//! Criterion benchmarks of the chessboard detector on one core: OpenCV's 28 stereo calibration
//! photos (9x6 inner corners, `../shared/realdata/opencv_stereo_chessboard_9x6`).
//!
//! `cargo bench -p visnav-detect --bench chessboard`. The OpenCV comparison on the same photos
//! is `python3 tools/golden/gen_chessboard.py --time` (single-threaded
//! `cv2.findChessboardCorners` with `cv2.cornerSubPix`, best of 5).
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    reason = "benchmark setup on fixed, valid inputs"
)]

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use visnav_detect::chessboard::{
    ChessboardConfig, ChessboardDetector, PatternSize, Refiner, SubPixConfig,
};
use visnav_image::{Image, load_gray_u8};

const DATA: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../../shared/realdata/opencv_stereo_chessboard_9x6"
);
const PATTERN: PatternSize = PatternSize { cols: 9, rows: 6 };

fn photos() -> Vec<Image<u8>> {
    ["left", "right"]
        .iter()
        .flat_map(|side| (1..=14).map(move |i| format!("{DATA}/{side}{i:02}.jpg")))
        .map(|p| load_gray_u8(&p).unwrap_or_else(|e| panic!("{p}: {e}")))
        .collect()
}

fn bench(c: &mut Criterion) {
    let photos = photos();
    let mut g = c.benchmark_group("chessboard");
    for (name, refiner) in [
        ("find_28_photos_saddle", Refiner::default()),
        (
            "find_28_photos_cornersubpix",
            Refiner::CornerSubPix(SubPixConfig::default()),
        ),
        ("find_28_photos_unrefined", Refiner::None),
    ] {
        let mut det = ChessboardDetector::new(ChessboardConfig {
            refiner,
            ..Default::default()
        })
        .unwrap();
        for img in &photos {
            assert!(det.find(&img.view(), PATTERN).unwrap().is_some());
        }
        let mut corners = Vec::new();
        g.bench_function(name, |b| {
            b.iter(|| {
                for img in &photos {
                    black_box(
                        det.find_into(black_box(&img.view()), PATTERN, &mut corners)
                            .unwrap(),
                    );
                }
            })
        });
    }
    let mut det = ChessboardDetector::new(ChessboardConfig::default()).unwrap();
    let mut corners = Vec::new();
    g.bench_function("find_left01", |b| {
        b.iter(|| {
            black_box(
                det.find_into(black_box(&photos[0].view()), PATTERN, &mut corners)
                    .unwrap(),
            )
        })
    });
    // No board: the simulator's lander terrain (480x640, textured regolith), the worst case
    // for candidates.
    let (_, terrain, _) = visnav_sim::lander::scenario_ground_pair(7).unwrap();
    assert!(
        !det.find_into(&terrain.view(), PATTERN, &mut corners)
            .unwrap()
    );
    g.bench_function("no_board_terrain", |b| {
        b.iter(|| {
            black_box(
                det.find_into(black_box(&terrain.view()), PATTERN, &mut corners)
                    .unwrap(),
            )
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
