//! Criterion benchmarks of the fiducial detector on one core: the real photos of
//! `../shared/realdata` (OpenCV's tutorial photos, AprilTag 3's test photos) and a simulated
//! 640x480 follow-mission frame.
//!
//! `cargo bench -p visnav-detect --bench fiducial`. The OpenCV comparison on the same photos is
//! `tools/peer/peer_fiducial.py` (single-threaded `cv2.aruco.ArucoDetector`).
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    reason = "benchmark setup on fixed, valid inputs"
)]

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use visnav_detect::fiducial::{Detector, DetectorConfig, Dictionary};
use visnav_image::load_gray_u8;

mod support {
    pub mod follow_frame;
}
use support::follow_frame::sim_frame;

const REAL: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../../shared/realdata");

/// The photos and their dictionaries: the same list as `tools/peer/peer_fiducial.py`.
pub const PHOTOS: &[(&str, &str)] = &[
    (
        "opencv_contrib_aruco_tutorial/images/singlemarkersoriginal.jpg",
        "DICT_6X6_250",
    ),
    (
        "opencv_contrib_aruco_tutorial/images/choriginal.jpg",
        "DICT_6X6_250",
    ),
    (
        "apriltag3_test_data/33369213973_9d9bb4cc96_c.jpg",
        "DICT_APRILTAG_36h11",
    ),
    (
        "apriltag3_test_data/34085369442_304b6bafd9_c.jpg",
        "DICT_APRILTAG_36h11",
    ),
    (
        "apriltag3_test_data/34139872896_defdb2f8d9_c.jpg",
        "DICT_APRILTAG_36h11",
    ),
];

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("fiducial_detect");
    for (path, dict) in PHOTOS {
        let img = load_gray_u8(format!("{REAL}/{path}")).unwrap();
        let d = Dictionary::predefined(dict).unwrap().clone();
        let mut det = Detector::new(d, DetectorConfig::default()).unwrap();
        let name = path.rsplit('/').next().unwrap_or(path);
        let mut out = Vec::new();
        g.bench_function(name, |b| {
            b.iter(|| det.detect_into(black_box(&img.view()), &mut out).unwrap())
        });
    }
    let img = sim_frame(true);
    let d = Dictionary::predefined("DICT_6X6_250").unwrap().clone();
    let mut det = Detector::new(d, DetectorConfig::default()).unwrap();
    assert_eq!(det.detect(&img.view()).unwrap().len(), 1);
    let mut out = Vec::new();
    g.bench_function("sim_follow_640x480", |b| {
        b.iter(|| det.detect_into(black_box(&img.view()), &mut out).unwrap())
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
