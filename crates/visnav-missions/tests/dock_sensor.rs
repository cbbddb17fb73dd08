//! The dock vision sensor on rendered 1280x1024 frames (`visnav_missions::dock::accuracy`):
//! 30 placements at 0.5 to 2 m with the noisy sensor. Measured (seed 3): position median
//! 0.025 mm, 95th percentile 0.16 mm; yaw 0.0027 / 0.012 deg; no failures. The assertions sit
//! just above. The targets:
//! 0.1 mm / 0.01 deg median, 0.5 mm / 0.05 deg 95th percentile (paper: 2 mm, 0.2 deg).
#![allow(clippy::unwrap_used, reason = "test")]

use visnav_missions::dock::accuracy::evaluate;

#[test]
fn sensor_meets_the_accuracy_targets_on_rendered_frames() {
    let a = evaluate(30, 3).unwrap();
    eprintln!("{a:?}");
    assert_eq!((a.frames, a.failures), (30, 0));
    assert!(
        a.position_median_mm <= 0.1 && a.position_p95_mm <= 0.5,
        "{a:?}"
    );
    assert!(a.yaw_median_deg <= 0.01 && a.yaw_p95_deg <= 0.05, "{a:?}");
}
