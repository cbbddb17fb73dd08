//! The LED detector on hand-made images: threshold choice, labelling against a plain
//! whole-image reference, borders, strides, weighting, and no panics on arbitrary input.
#![allow(
    clippy::unwrap_used,
    reason = "test helpers outside #[test] fns; a failure should stop the test"
)]

use proptest::prelude::*;
use std::collections::BTreeSet;
use visnav_detect::led::{BoundingBox, Config, LedDetector, RejectReason, Weighting};
use visnav_image::{Image, ImageView};

fn image(w: u32, h: u32, fill: u8) -> Image<u8> {
    Image::from_vec(w, h, 1, vec![fill; (w * h) as usize]).unwrap()
}

fn set(img: &mut Image<u8>, x: u32, y: u32, v: u8) {
    let w = img.width();
    img.as_mut_slice()[(y * w + x) as usize] = v;
}

/// A separable Gaussian spot (peak `amp` grey levels) centred on `(cx, cy)`, added.
fn spot(img: &mut Image<u8>, cx: f64, cy: f64, sigma: f64, amp: f64) {
    let (w, h) = img.size();
    for y in 0..h {
        for x in 0..w {
            let r2 = (f64::from(x) - cx).powi(2) + (f64::from(y) - cy).powi(2);
            let v = amp * (-r2 / (2.0 * sigma * sigma)).exp();
            let p = &mut img.as_mut_slice()[(y * w + x) as usize];
            *p = (f64::from(*p) + v).round().min(255.0) as u8;
        }
    }
}

#[test]
fn threshold_lets_about_the_budget_through() {
    // Budget 1 LED x 10 px. Values 200 (4 px), 150 (4 px), 100 (4 px), 60 (20 px), all in one
    // 8-connected patch. 200 and 150 give 8 <= 10; adding 100 gives 12 > 10: threshold 101.
    let off = image(64, 16, 0);
    let mut on = off.clone();
    let values = [[200u8; 4], [150; 4], [100; 4]];
    for (row, vals) in values.iter().enumerate() {
        for (i, &v) in vals.iter().enumerate() {
            set(&mut on, 10 + i as u32, 5 + row as u32, v);
        }
    }
    for i in 0..20 {
        set(&mut on, 8 + i % 10, 8 + i / 10, 60);
    }
    let mut detector = LedDetector::new(Config {
        max_elongation: 10.0,
        max_moment_elongation: 10.0,
        ..Config::new(1, 10).unwrap()
    })
    .unwrap();
    let found = detector
        .detect_differential(&on.view(), &off.view())
        .unwrap();
    let d = found.diagnostics;
    assert_eq!(d.threshold, 101);
    assert_eq!(d.histogram_threshold, Some(101));
    assert_eq!(d.pixels_above_threshold, 8);
    assert_eq!(d.pixels_above_floor, 32);
    assert_eq!(found.blobs.len(), 1);
    assert_eq!(found.blobs[0].pixel_count, 8);
    assert_eq!(found.blobs[0].peak, 200);
    assert_eq!(
        found.blobs[0].bbox,
        BoundingBox {
            x: 10,
            y: 5,
            width: 4,
            height: 2
        }
    );
    // The floor wins over a lower histogram level: a faint frame gives nothing.
    let mut faint = off.clone();
    for x in 0..5 {
        set(&mut faint, 20 + x, 3, 20);
    }
    let found = detector
        .detect_differential(&faint.view(), &off.view())
        .unwrap();
    assert!(found.blobs.is_empty());
    assert_eq!(found.diagnostics.histogram_threshold, None);
    assert_eq!(found.diagnostics.threshold, 24);
    // A top level that alone exceeds the budget: threshold 255, the saturated core only.
    let mut hot = off.clone();
    for i in 0..16 {
        set(&mut hot, 30 + i % 4, 4 + i / 4, 255);
    }
    let found = detector
        .detect_differential(&hot.view(), &off.view())
        .unwrap();
    assert_eq!(found.diagnostics.threshold, 255);
    assert_eq!(found.blobs.len(), 1);
    assert_eq!(found.blobs[0].centroid_px, [31.5, 5.5]);
}

#[test]
fn gaussian_spots_are_located_to_hundredths() {
    // Sub-pixel centres at every phase, on a textured background that cancels.
    let mut off = image(100, 60, 0);
    for (i, p) in off.as_mut_slice().iter_mut().enumerate() {
        *p = (i * 37 % 90) as u8;
    }
    let mut detector = LedDetector::new(Config::new(3, 12).unwrap()).unwrap();
    let mut worst = 0.0f64;
    for k in 0..25 {
        let (fx, fy) = (f64::from(k % 5) * 0.2, f64::from(k / 5) * 0.2);
        let centres = [
            (20.0 + fx, 15.0 + fy),
            (50.3 + fy, 30.0 - fx),
            (80.0 - fx, 45.5),
        ];
        let mut on = off.clone();
        for &(x, y) in &centres {
            spot(&mut on, x, y, 0.9, 150.0);
        }
        let found = detector
            .detect_differential(&on.view(), &off.view())
            .unwrap();
        assert_eq!(found.blobs.len(), 3);
        for &(x, y) in &centres {
            let e = found
                .blobs
                .iter()
                .map(|b| (b.centroid_px[0] - x).hypot(b.centroid_px[1] - y))
                .fold(f64::INFINITY, f64::min);
            worst = worst.max(e);
        }
    }
    // Point-sampled Gaussians (not pixel-integrated) rounded to whole grey levels, tails
    // below the 4-DN weight offset cut symmetrically: a few hundredths.
    assert!(worst < 0.05, "worst {worst}");
}

#[test]
fn spots_at_borders_and_in_row_remainders() {
    // Widths that are not multiples of the 32-pixel chunk; spots in the last partial chunk
    // and touching every border.
    for w in [1u32, 3, 31, 33, 47, 65] {
        let h = 9;
        let off = image(w, h, 5);
        let mut on = off.clone();
        let x = w - 1;
        set(&mut on, x, 0, 100);
        set(&mut on, x, 1, 100);
        // A bare 1x2 region (no blur tails) is elongated by the moments test; this test is
        // about borders, so that test is relaxed.
        let mut detector = LedDetector::new(Config {
            max_moment_elongation: 3.0,
            ..Config::new(1, 4).unwrap()
        })
        .unwrap();
        let found = detector
            .detect_differential(&on.view(), &off.view())
            .unwrap();
        assert_eq!(found.blobs.len(), 1, "w {w}");
        assert_eq!(found.blobs[0].centroid_px, [f64::from(x), 0.5], "w {w}");
        let ir = detector.detect_ir(&on.view()).unwrap();
        assert_eq!(ir.blobs.len(), 1, "w {w}");
        assert_eq!(ir.blobs[0].centroid_px, [f64::from(x), 0.5], "w {w}");
    }
}

#[test]
fn views_with_a_stride_give_the_same_result() {
    let (w, h) = (70u32, 40u32);
    let mut off = image(w, h, 30);
    let mut on = off.clone();
    spot(&mut on, 40.3, 20.7, 1.0, 120.0);
    spot(&mut on, 60.1, 5.2, 1.0, 120.0);
    set(&mut off, 3, 3, 200); // off brighter than on: saturates to 0
    let mut detector = LedDetector::new(Config::default()).unwrap();
    let whole = detector
        .detect_differential(&on.view(), &off.view())
        .unwrap()
        .clone();
    assert_eq!(whole.blobs.len(), 2);
    // The region x 20..70, y 0..40 as a strided view: centroids shift by 20 in x.
    let roi_on = on.view().roi(20, 0, 50, 40).unwrap();
    let roi_off = off.view().roi(20, 0, 50, 40).unwrap();
    assert_eq!(roi_on.stride(), 70);
    let part = detector.detect_differential(&roi_on, &roi_off).unwrap();
    assert_eq!(part.blobs.len(), 2);
    for (a, b) in whole.blobs.iter().zip(&part.blobs) {
        assert!((a.centroid_px[0] - 20.0 - b.centroid_px[0]).abs() < 1e-12);
        assert!((a.centroid_px[1] - b.centroid_px[1]).abs() < 1e-12);
    }
    // A view over a longer buffer with padding bytes of 255 that must never be read.
    let mut padded = vec![255u8; (w as usize + 13) * h as usize];
    for y in 0..h as usize {
        padded[y * (w as usize + 13)..][..w as usize]
            .copy_from_slice(&on.as_slice()[y * w as usize..][..w as usize]);
    }
    let view = ImageView::with_stride(&padded, w, h, 1, w as usize + 13).unwrap();
    let found = detector.detect_differential(&view, &off.view()).unwrap();
    assert_eq!(found.blobs, whole.blobs);
}

#[test]
fn binary_weighting_and_crowding() {
    let off = image(40, 20, 0);
    let mut on = off.clone();
    // A 2x2 square with one bright pixel: the binary centroid is the square's centre, the
    // intensity one is pulled toward the bright pixel.
    set(&mut on, 5, 5, 250);
    set(&mut on, 6, 5, 60);
    set(&mut on, 5, 6, 60);
    set(&mut on, 6, 6, 60);
    let mut detector = LedDetector::new(Config {
        weighting: Weighting::Binary,
        ..Config::new(1, 4).unwrap()
    })
    .unwrap();
    let found = detector
        .detect_differential(&on.view(), &off.view())
        .unwrap();
    assert_eq!(found.blobs.len(), 1);
    assert_eq!(found.blobs[0].centroid_px, [5.5, 5.5]);
    assert_eq!(found.blobs[0].sum, 4);
    let mut intensity = LedDetector::new(Config::new(1, 4).unwrap()).unwrap();
    let found = intensity
        .detect_differential(&on.view(), &off.view())
        .unwrap();
    // Weights 246, 56, 56, 56 (the 4-DN offset taken off): x = 5 + 112 / 414.
    let c = found.blobs[0].centroid_px;
    assert!((c[0] - (5.0 + 112.0 / 414.0)).abs() < 1e-12, "{c:?}");
    assert_eq!(c[0], c[1]);
    // Two 2x2 spots with a 1-column gap: each is inside the other's 2-px margin.
    let mut on = off.clone();
    for (x, y) in [
        (10, 8),
        (11, 8),
        (10, 9),
        (11, 9),
        (13, 8),
        (14, 8),
        (13, 9),
        (14, 9),
    ] {
        set(&mut on, x, y, 200);
    }
    let mut detector = LedDetector::new(Config::new(2, 4).unwrap()).unwrap();
    let found = detector
        .detect_differential(&on.view(), &off.view())
        .unwrap();
    assert_eq!(found.blobs.len(), 2);
    assert!(found.blobs.iter().all(|b| b.crowded));
    // The neighbour's pixels are excluded: each centroid is its own spot's centre (to 1e-8
    // px: deblending subtracts the neighbour's modelled Gaussian tail, which is all but zero
    // on these hard-edged squares).
    let mut xs: Vec<f64> = found.blobs.iter().map(|b| b.centroid_px[0]).collect();
    xs.sort_by(f64::total_cmp);
    assert!(
        (xs[0] - 10.5).abs() < 1e-8 && (xs[1] - 13.5).abs() < 1e-8,
        "{xs:?}"
    );
}

#[test]
fn shape_tests_each_reject() {
    let off = image(64, 64, 0);
    let mut detector = LedDetector::new(Config {
        max_box_side_px: 10,
        ..Config::new(1, 400).unwrap()
    })
    .unwrap();
    let mut run = |pixels: &[(u32, u32)]| {
        let mut on = off.clone();
        for &(x, y) in pixels {
            set(&mut on, x, y, 200);
        }
        let found = detector
            .detect_differential(&on.view(), &off.view())
            .unwrap();
        assert!(found.blobs.is_empty(), "{:?}", found.blobs);
        found.rejected.first().map(|r| r.reason)
    };
    assert_eq!(run(&[(30, 30)]), Some(RejectReason::TooSmall));
    let line: Vec<(u32, u32)> = (0..8).map(|i| (20 + i, 40)).collect();
    assert_eq!(run(&line), Some(RejectReason::Elongated));
    let square: Vec<(u32, u32)> = (0..144).map(|i| (5 + i % 12, 5 + i / 12)).collect();
    assert_eq!(run(&square), Some(RejectReason::TooBig));
    // A diagonal pair of 2x2 squares: the box is square, the moments are not.
    let diagonal = [
        (10, 10),
        (11, 10),
        (10, 11),
        (11, 11),
        (12, 12),
        (13, 12),
        (12, 13),
        (13, 13),
    ];
    assert!(matches!(
        run(&diagonal),
        Some(RejectReason::NotRound { .. })
    ));
}

/// Whole-image 8-connected labelling (breadth-first), the reference: the set of regions as
/// (bbox, pixel count) for a threshold.
fn reference_regions(
    on: &Image<u8>,
    off: &Image<u8>,
    t: u8,
) -> BTreeSet<(u32, u32, u32, u32, u32)> {
    let (w, h) = (on.width() as i64, on.height() as i64);
    let d = |x: i64, y: i64| {
        let i = (y * w + x) as usize;
        on.as_slice()[i].saturating_sub(off.as_slice()[i])
    };
    let mut seen = vec![false; (w * h) as usize];
    let mut out = BTreeSet::new();
    for y in 0..h {
        for x in 0..w {
            if seen[(y * w + x) as usize] || d(x, y) < t {
                continue;
            }
            let mut queue = std::collections::VecDeque::from([(x, y)]);
            seen[(y * w + x) as usize] = true;
            let (mut x0, mut y0, mut x1, mut y1, mut n) = (x, y, x, y, 0u32);
            while let Some((px, py)) = queue.pop_front() {
                n += 1;
                (x0, y0, x1, y1) = (x0.min(px), y0.min(py), x1.max(px), y1.max(py));
                for (dx, dy) in [
                    (-1, -1),
                    (0, -1),
                    (1, -1),
                    (-1, 0),
                    (1, 0),
                    (-1, 1),
                    (0, 1),
                    (1, 1),
                ] {
                    let (nx, ny) = (px + dx, py + dy);
                    if nx < 0 || ny < 0 || nx >= w || ny >= h {
                        continue;
                    }
                    let i = (ny * w + nx) as usize;
                    if !seen[i] && d(nx, ny) >= t {
                        seen[i] = true;
                        queue.push_back((nx, ny));
                    }
                }
            }
            out.insert((
                x0 as u32,
                y0 as u32,
                (x1 - x0 + 1) as u32,
                (y1 - y0 + 1) as u32,
                n,
            ));
        }
    }
    out
}

fn sparse_pair() -> impl Strategy<Value = (Image<u8>, Image<u8>)> {
    (1u32..90, 1u32..40).prop_flat_map(|(w, h)| {
        let n = (w * h) as usize;
        (
            Just((w, h)),
            proptest::collection::vec(any::<u8>(), n),
            proptest::collection::vec((0..n, 20u8..=255), 0..40),
        )
            .prop_map(|((w, h), off, bright)| {
                let off: Vec<u8> = off.into_iter().map(|v| v / 8).collect();
                let mut on = off.clone();
                for (i, v) in bright {
                    on[i] = on[i].saturating_add(v);
                }
                (
                    Image::from_vec(w, h, 1, on).unwrap(),
                    Image::from_vec(w, h, 1, off).unwrap(),
                )
            })
    })
}

proptest! {
    /// The sparse labelling finds exactly the regions a whole-image labelling finds, and the
    /// threshold obeys its definition.
    #[test]
    fn regions_match_whole_image_labelling((on, off) in sparse_pair(), leds in 1u32..4, per in 1u32..10) {
        let config = Config { max_regions: 4096, ..Config::new(leds, per).unwrap() };
        let mut detector = LedDetector::new(config).unwrap();
        let found = detector.detect_differential(&on.view(), &off.view()).unwrap();
        let d = found.diagnostics;
        let t = d.threshold;
        let expected = reference_regions(&on, &off, t);
        let got: BTreeSet<_> = found
            .blobs
            .iter()
            .map(|b| (b.bbox, b.pixel_count))
            .chain(found.rejected.iter().map(|r| (r.bbox, r.pixel_count)))
            .map(|(b, n)| (b.x, b.y, b.width, b.height, n))
            .collect();
        prop_assert_eq!(got, expected);
        // A region split into two spots is two blobs.
        let unsplit = found.blobs.iter().filter(|b| b.split_from.is_none()).count();
        let split = found.merged.iter().filter(|m| m.split).count();
        prop_assert_eq!(d.regions_found as usize, unsplit + split + found.rejected.len());
        prop_assert_eq!(found.blobs.len(), unsplit + 2 * split);
        let count_at = |level: u8| -> u64 {
            on.as_slice().iter().zip(off.as_slice())
                .filter(|(a, b)| a.saturating_sub(**b) >= level).count() as u64
        };
        prop_assert_eq!(u64::from(d.pixels_above_threshold), count_at(t));
        if t > config.min_threshold && t < 255 {
            prop_assert!(count_at(t) <= config.pixel_budget());
            prop_assert!(count_at(t - 1) > config.pixel_budget());
        }
        for b in &found.blobs {
            // The centroid lies in the enlarged box.
            let m = f64::from(config.centroid_margin_px);
            prop_assert!(b.centroid_px[0] >= f64::from(b.bbox.x) - m);
            prop_assert!(b.centroid_px[0] <= f64::from(b.bbox.x + b.bbox.width - 1) + m);
            prop_assert!(b.centroid_px[1] >= f64::from(b.bbox.y) - m);
            prop_assert!(b.centroid_px[1] <= f64::from(b.bbox.y + b.bbox.height - 1) + m);
            prop_assert!(b.elongation >= 1.0 && b.elongation.is_finite());
        }
    }

    /// Arbitrary bytes, sizes and settings never panic, in either detector.
    #[test]
    fn arbitrary_input_never_panics(
        w in 0u32..40, h in 0u32..40, seed in any::<u64>(),
        floor in 1u8..=255, margin in 0u32..6, bg in any::<u8>(), binary in any::<bool>(),
    ) {
        let n = (w * h) as usize;
        let mut state = seed | 1;
        let mut next = || { state ^= state << 13; state ^= state >> 7; state ^= state << 17; state as u8 };
        let a: Vec<u8> = (0..n).map(|_| next()).collect();
        let b: Vec<u8> = (0..n).map(|_| next()).collect();
        let on = Image::from_vec(w, h, 1, a).unwrap();
        let off = Image::from_vec(w, h, 1, b).unwrap();
        let config = Config {
            min_threshold: floor,
            centroid_margin_px: margin,
            ir_background_dn: bg,
            diff_offset_dn: bg,
            weighting: if binary { Weighting::Binary } else { Weighting::Intensity },
            max_regions: 3,
            ..Config::default()
        };
        let mut detector = LedDetector::new(config).unwrap();
        let r = detector.detect_differential(&on.view(), &off.view());
        prop_assert_eq!(r.is_err(), n == 0);
        let r = detector.detect_ir(&on.view());
        if let Ok(found) = r {
            // Regions classified: the blobs not split from a region, the split regions (two
            // blobs each) and the rejected ones.
            let unsplit = found.blobs.iter().filter(|b| b.split_from.is_none()).count();
            let split = found.merged.iter().filter(|m| m.split).count();
            let classified = unsplit + split + found.rejected.len();
            prop_assert!(classified <= 3);
            prop_assert_eq!(found.blobs.len(), unsplit + 2 * split);
            prop_assert_eq!(
                found.diagnostics.regions_found,
                classified as u32 + found.diagnostics.regions_dropped
            );
        } else {
            prop_assert_eq!(n, 0);
        }
    }
}
