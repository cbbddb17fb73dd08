//! Blink identification: a cycle as the marker board lights it, and property tests
//! (well-separated LEDs, glints, motion, shuffled blob order and a lost detection are never
//! misidentified).
#![allow(
    clippy::unwrap_used,
    reason = "test helpers outside #[test] fns unwrap"
)]

use proptest::prelude::*;
use visnav_detect::led::blink::{BlinkCodeSet, BlinkIdConfig, identify};

/// Points at least `min_sep` apart in a 640x480 image (rejection with a fixed candidate list).
fn separated(candidates: &[(f64, f64)], min_sep: f64, count: usize) -> Option<Vec<[f64; 2]>> {
    let mut out: Vec<[f64; 2]> = Vec::new();
    for &(x, y) in candidates {
        if out.iter().all(|p| (p[0] - x).hypot(p[1] - y) >= min_sep) {
            out.push([x, y]);
            if out.len() == count {
                return Some(out);
            }
        }
    }
    None
}

fn distance(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

/// The identification half of a blink cycle through the marker board (the board half, that it
/// lights what `BlinkCodeSet::lit` says, is `visnav-io`'s `markerboard_pty.rs`): a stand-in
/// camera sees each lit LED as a blob at its pixel, plus a glint in every frame.
#[test]
fn a_blink_cycle_as_the_board_lights_it_identifies_the_leds() {
    let pixels = [[300.0, 250.0], [330.0, 251.0], [420.0, 255.0]];
    let codes = BlinkCodeSet::three_leds();
    let mut frames = Vec::new();
    for k in 0..codes.frames() {
        let lit: [bool; 3] = codes.lit(k);
        let mut blobs = vec![[50.0, 60.0]];
        for (pixel, on) in pixels.iter().zip(lit) {
            if on {
                blobs.push(*pixel);
            }
        }
        frames.push(blobs);
    }
    let id = identify(&codes, &frames, &BlinkIdConfig::default()).unwrap();
    assert!(id.all_identified(), "{id:?}");
    for (led, pixel) in pixels.iter().enumerate() {
        assert_eq!(id.centroid(led), Some(*pixel));
    }
    assert_eq!(id.glints.len(), 1);
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    /// Tolerances: LEDs and glints at least 20 px apart (over three times the 6 px match
    /// radius), LED motion at most 1.5 px per frame, glints static within 0.3 px (under the
    /// 1 px glint tolerance).
    #[test]
    fn leds_are_identified_or_reported_never_swapped(
        candidates in prop::collection::vec((0.0f64..640.0, 0.0f64..480.0), 40),
        glints in 0usize..3,
        motion in (-1.5f64..1.5, -1.5f64..1.5),
        noise in prop::collection::vec((-0.3f64..0.3, -0.3f64..0.3), 30),
        drop in prop::option::of((0usize..3, 0usize..2)),
        shuffle in any::<u64>(),
    ) {
        let codes = BlinkCodeSet::three_leds();
        let Some(points) = separated(&candidates, 20.0, 3 + glints) else {
            return Ok(());
        };
        let (leds, glint_points) = points.split_at(3);
        let mut frames: Vec<Vec<[f64; 2]>> = vec![Vec::new(); 3];
        let mut n = 0;
        for (k, frame) in frames.iter_mut().enumerate() {
            for (l, p) in leds.iter().enumerate() {
                if codes.is_lit(l, k) {
                    frame.push([p[0] + motion.0 * k as f64, p[1] + motion.1 * k as f64]);
                }
            }
            for g in glint_points {
                let (dx, dy) = noise[n % noise.len()];
                n += 1;
                frame.push([g[0] + dx, g[1] + dy]);
            }
        }
        // Lose one detection: LED `l`'s `j`-th lit frame.
        if let Some((l, j)) = drop {
            let lit: Vec<usize> = (0..3).filter(|&k| codes.is_lit(l, k)).collect();
            let k = lit[j];
            let p = [leds[l][0] + motion.0 * k as f64, leds[l][1] + motion.1 * k as f64];
            frames[k].retain(|q| *q != p);
        }
        // Shuffle each frame's blob order deterministically.
        for (k, frame) in frames.iter_mut().enumerate() {
            let r = shuffle.rotate_left(k as u32 * 7) as usize;
            if !frame.is_empty() {
                let len = frame.len();
                frame.rotate_left(r % len);
                if r & 1 == 1 {
                    frame.reverse();
                }
            }
        }

        let id = identify(&codes, &frames, &BlinkIdConfig::default()).unwrap();
        prop_assert_eq!(id.glints.len(), glints, "{:?}", id);
        prop_assert!(id.merged.is_empty() && id.ambiguous.is_empty() && id.unexplained.is_empty(), "{:?}", id);
        for (l, truth) in leds.iter().enumerate() {
            let found = id.leds[l].as_ref().unwrap();
            // The mean of the seen positions is within the motion of the truth.
            prop_assert!(distance(found.track.centroid, *truth) <= 2.0 * 1.5 * 2f64.sqrt() + 1e-9);
            prop_assert_eq!(found.complete, drop.is_none_or(|(d, _)| d != l));
        }
        prop_assert!(id.missing.is_empty());
    }
}
