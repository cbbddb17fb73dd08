//! Semi-global matching on the lander scenario's simulated stereo pair of the flat regolith
//! ground, against the ground-truth disparity of the plane z = 0 computed from the geometry.
#![allow(
    clippy::unwrap_used,
    clippy::panic,
    reason = "test helpers outside #[test] functions"
)]

use nalgebra::{Point3, Vector2};
use std::time::Instant;
use visnav_image::Image;
use visnav_terrain::{ElevationMap, GridSpec, Sgm, SgmConfig, points_from_disparity};

#[path = "common/lander_pair.rs"]
mod lander_pair;
use lander_pair::lander_pair;

#[test]
fn sgm_on_the_lander_ground_matches_the_plane() {
    let pair = lander_pair();
    let (w, h) = pair.rectifier.size();
    let finite: Vec<f64> = pair
        .truth
        .iter()
        .copied()
        .filter(|d| d.is_finite())
        .collect();
    let (dlo, dhi) = finite
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &d| {
            (a.min(d), b.max(d))
        });
    println!(
        "truth disparity range {dlo:.1} .. {dhi:.1} px over {} px",
        finite.len()
    );
    // The simulated regolith is smooth at the pixel scale in the near field (1 cm texels seen
    // from 1.3 m span 5 pixels): a 3-pixel box prefilter and a sparse 7x7 census over 19x19
    // pixels (stride 3) find the texture that a dense 7x7 census on the noisy pixels misses
    // (measured: median error 1.2 px dense, 0.6 px sparse). The range covers the truth's
    // 31..212 px.
    let config = SgmConfig::sparse_census(16, 208).unwrap();
    let mut sgm = Sgm::new(config, w, h).unwrap();
    let mut disparity = Image::default();
    let t0 = Instant::now();
    let stats = sgm
        .compute(&pair.left, &pair.right, &mut disparity)
        .unwrap();
    println!("sgm {:?} in {:.2} s", stats, t0.elapsed().as_secs_f64());
    let roi = pair.rectifier.rectification().roi1;
    let mut errors = Vec::new();
    let mut evaluated = 0usize;
    for v in 0..h as usize {
        for u in 0..w as usize {
            let t = pair.truth[v * w as usize + u];
            let inside = (u as i32) >= roi.x + 4
                && (u as i32) < roi.x + roi.width - 4
                && (v as i32) >= roi.y + 4
                && (v as i32) < roi.y + roi.height - 4;
            if !(t.is_finite() && inside && (16.0..16.0 + 208.0).contains(&t)) {
                continue;
            }
            evaluated += 1;
            let d = disparity.as_slice()[v * w as usize + u];
            if d.is_finite() {
                errors.push((f64::from(d) - t).abs());
            }
        }
    }
    errors.sort_by(f64::total_cmp);
    let valid_fraction = errors.len() as f64 / evaluated as f64;
    let median = errors[errors.len() / 2];
    let p95 = errors[errors.len() * 95 / 100];
    let gross = errors.iter().filter(|e| **e > 1.0).count() as f64 / errors.len() as f64;
    println!(
        "evaluated {evaluated} px: valid {:.3}, median |err| {median:.3} px, p95 {p95:.3} px, >1 px {:.4}",
        valid_fraction, gross
    );
    // Measured (seed 1, frame 0): valid 0.683, median 0.57 px, 26 % above 1 px. The
    // tolerances leave room for renderer changes but fail a matcher that loses the texture
    // (dense census: median 1.2 px) or accepts everything (no checks: 1.7 px).
    assert!(valid_fraction > 0.60, "valid fraction {valid_fraction}");
    assert!(median < 0.75, "median |error| {median} px");
    assert!(gross < 0.35, "fraction above 1 px {gross}");
    let mut points = Vec::new();
    let q = pair.rectifier.rectification().q;
    points_from_disparity(&disparity, &q, 20.0, &mut points).unwrap();
    let world: Vec<Point3<f64>> = points
        .iter()
        .map(|p| pair.world_from_rectified_left * p.point_in_rectified_left)
        .collect();
    let spec = GridSpec::new(Vector2::new(1.0, -3.0), 0.1, 70, 60).unwrap();
    let elevation = ElevationMap::from_points(spec, &world).unwrap();
    let mut worst = 0.0f64;
    let mut means = Vec::new();
    for cell in elevation.cells().iter().flatten() {
        if cell.count >= 20 {
            worst = worst.max(cell.mean_m.abs());
            means.push(cell.mean_m.abs());
        }
    }
    means.sort_by(f64::total_cmp);
    let pct = |p: usize| means[(means.len() * p / 100).min(means.len() - 1)];
    println!(
        "elevation: {} cells with >= 20 points, |mean z| median {:.4} m, p90 {:.4} m, p95 {:.4} m, worst {worst:.4} m",
        means.len(),
        pct(50),
        pct(90),
        pct(95)
    );
    // Measured: median 6 mm, p90 19 mm. Isolated cells hold mismatched speckles (no speckle
    // filter yet), so the worst cell is not asserted.
    assert!(pct(50) < 0.015, "median |mean z| {}", pct(50));
    assert!(pct(90) < 0.03, "p90 |mean z| {}", pct(90));
    assert!(means.len() > 800, "{} cells", means.len());
}
