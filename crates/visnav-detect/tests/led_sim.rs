//! Accuracy and robustness of the LED detectors on simulated images with exact ground truth.
//!
//! Figures measured when these tests were written (debug build, `visnav-sim` at the commit of
//! this file): differential, rover LED line across the view at 3 to 8 m, noise-free:
//! RMS about 0.02 px, max about 0.05 px; with the noisy sensor (shot noise, 15 e- read noise):
//! RMS about 0.06 px, max about 0.14 px. IR (dock scenario, noisy): every LED within 0.02 px.
#![allow(
    clippy::unwrap_used,
    clippy::panic,
    reason = "test helpers outside #[test] fns; a failure should stop the test"
)]

use nalgebra::{Isometry3, Point3};
use visnav_detect::led::{Config, Detections, LedDetector, LedError, RejectReason};
use visnav_geom::{CameraModel, Distortion, Intrinsics};
use visnav_image::Image;
use visnav_sim::SimRng;
use visnav_sim::render::{Led, RenderConfig, Renderer, Scene};
use visnav_sim::scenario::{Mission, Scenario, Simulation};
use visnav_sim::sensor::SensorConfig;

/// Distance from each truth to the nearest detection; `None` when a truth has no detection
/// within 1 px (a miss).
fn errors(found: &Detections, truths: &[[f64; 2]]) -> Vec<Option<f64>> {
    truths
        .iter()
        .map(|t| {
            found
                .blobs
                .iter()
                .map(|b| (b.centroid_px[0] - t[0]).hypot(b.centroid_px[1] - t[1]))
                .min_by(f64::total_cmp)
                .filter(|&e| e < 1.0)
        })
        .collect()
}

/// Centroid errors of both lander cameras with the rover's middle LED at `range_m` ahead
/// and the LED line across the view (heading about pi/2), and the largest moment elongation
/// of an accepted blob.
fn lander_errors(
    range_m: f64,
    heading: f64,
    sensor: SensorConfig,
    seed: u64,
    config: Config,
) -> (Vec<f64>, f64) {
    let mut s = Scenario::default_for("lander").unwrap();
    s.frames = 2;
    s.seed = seed;
    s.sensor = sensor;
    if let Mission::Lander(m) = &mut s.mission {
        m.rover_start.x_m = range_m;
        m.rover_start.y_m = 0.2;
        m.rover_start.heading = heading;
    }
    let mut sim = Simulation::new(&s).unwrap();
    let on = sim.step().unwrap().unwrap();
    let off = sim.step().unwrap().unwrap();
    let mut detector = LedDetector::new(config).unwrap();
    let mut all = Vec::new();
    let mut elongation = 0.0f64;
    for (v_on, v_off) in on.views.iter().zip(&off.views) {
        let found = detector
            .detect_differential(&v_on.image.view(), &v_off.image.view())
            .unwrap();
        let truths: Vec<[f64; 2]> = v_on.truth.leds.iter().filter_map(|l| l.px).collect();
        assert_eq!(truths.len(), 3);
        assert_eq!(
            found.blobs.len(),
            3,
            "range {range_m} m: {:?} {:?}",
            found.diagnostics,
            found.rejected
        );
        for e in errors(found, &truths) {
            all.push(e.unwrap_or_else(|| panic!("range {range_m} m: LED missed")));
        }
        for b in &found.blobs {
            assert!(!b.crowded);
            elongation = elongation.max(b.elongation);
        }
    }
    (all, elongation)
}

fn rms_max(e: &[f64]) -> (f64, f64) {
    let rms = (e.iter().map(|x| x * x).sum::<f64>() / e.len() as f64).sqrt();
    (rms, e.iter().copied().fold(0.0, f64::max))
}

/// Rover at 3.0, 3.5, ..., 8.0 m (66 LED images over both cameras): all errors and the
/// largest elongation.
fn sweep(label: &str, sensor: SensorConfig, config: Config) -> (f64, f64, f64) {
    let mut all = Vec::new();
    let mut worst_elongation = 0.0f64;
    for k in 0..=10u32 {
        let range_m = 3.0 + 0.5 * f64::from(k);
        let heading = 1.45 + 0.02 * f64::from(k);
        let (e, el) = lander_errors(range_m, heading, sensor, 7 + u64::from(k), config);
        let (rms, max) = rms_max(&e);
        eprintln!("{label} {range_m:.1} m: rms {rms:.4} px, max {max:.4} px, elongation {el:.3}");
        worst_elongation = worst_elongation.max(el);
        all.extend(e);
    }
    let (rms, max) = rms_max(&all);
    eprintln!(
        "{label} all: rms {rms:.4} px, max {max:.4} px over {}, elongation {worst_elongation:.3}",
        all.len()
    );
    (rms, max, worst_elongation)
}

#[test]
fn differential_centroids_noise_free_3_to_8_m() {
    let (rms, max, elongation) = sweep("noise-free", SensorConfig::default(), Config::default());
    // The renderer integrates each LED's Gaussian exactly over the pixels, so what is left
    // is 8-bit quantization of two frames and the tails below 1 DN beyond the 2 px margin:
    // a few hundredths of a pixel (about 0.02 RMS measured).
    assert!(rms < 0.035, "rms {rms}");
    assert!(max < 0.07, "max {max}");
    // One LED's spot is round: well inside the default limit.
    assert!(elongation < 1.25, "elongation {elongation}");
}

#[test]
fn differential_centroids_noisy_3_to_8_m() {
    let (rms, max, elongation) = sweep("noisy", SensorConfig::noisy(), Config::default());
    // Shot noise on the difference of two frames is about 2.3 DN per pixel over a 6x6 box
    // against a total signal of 180 (8 m) to 1200 DN (3 m); the saturating difference also
    // turns negative noise into zero, a small pull toward the box centre. Expected spread
    // about 0.05 px at 8 m, so an RMS bound of 0.1 and a max of 0.25 (about 4 sigma).
    assert!(rms < 0.1, "rms {rms}");
    assert!(max < 0.25, "max {max}");
    assert!(elongation < 1.35, "elongation {elongation}");
}

#[test]
#[ignore = "exploration: prints the sweep for several weight offsets and binary weights"]
fn explore_weight_offset() {
    let binary = Config {
        weighting: visnav_detect::led::Weighting::Binary,
        ..Config::default()
    };
    sweep("binary noise-free", SensorConfig::default(), binary);
    sweep("binary noisy", SensorConfig::noisy(), binary);
    for margin in [1u32, 3, 4] {
        let config = Config {
            centroid_margin_px: margin,
            ..Config::default()
        };
        sweep(
            &format!("margin {margin} noise-free"),
            SensorConfig::default(),
            config,
        );
        sweep(
            &format!("margin {margin} noisy"),
            SensorConfig::noisy(),
            config,
        );
    }
    for offset in [0u8, 2, 3, 4, 6] {
        let config = Config {
            diff_offset_dn: offset,
            ..Config::default()
        };
        sweep(
            &format!("noisy offset {offset}"),
            SensorConfig::noisy(),
            config,
        );
        sweep(
            &format!("noise-free offset {offset}"),
            SensorConfig::default(),
            config,
        );
    }
}

/// A 640x480 camera looking along +z from the origin, fx = fy = 686 px (the lander head's).
fn camera() -> CameraModel {
    CameraModel::new(
        640,
        480,
        Intrinsics {
            fx: 686.0,
            fy: 686.0,
            cx: 319.5,
            cy: 239.5,
            skew: 0.0,
        },
        Distortion::default(),
    )
    .unwrap()
}

fn led(name: &str, x: f64, y: f64, z: f64, flux: f64, on: bool) -> Led {
    Led {
        name: name.into(),
        position_in_world: Point3::new(x, y, z),
        radius_m: 0.0025,
        flux_at_1m: flux,
        brightness: 1.0,
        on,
    }
}

/// Renders `scene` once with the LEDs as given (on frame) and once with every LED named
/// `led*` off (off frame); other LEDs (glints) stay as they are in both.
fn render_pair(scene: &Scene, sensor: SensorConfig, seed: u64) -> (Image<u8>, Image<u8>) {
    let mut renderer = Renderer::new(
        camera(),
        RenderConfig {
            sensor,
            ..RenderConfig::default()
        },
    )
    .unwrap();
    let pose = Isometry3::identity();
    let mut on = Image::default();
    renderer
        .render_u8(scene, &pose, &mut SimRng::fork(seed, 1), &mut on)
        .unwrap();
    let mut dark = scene.clone();
    for l in &mut dark.leds {
        if l.name.starts_with("led") {
            l.on = false;
        }
    }
    let mut off = Image::default();
    renderer
        .render_u8(&dark, &pose, &mut SimRng::fork(seed, 2), &mut off)
        .unwrap();
    (on, off)
}

fn grey_scene(leds: Vec<Led>) -> Scene {
    Scene {
        sky: 0.5,
        illumination: 1.0,
        ir_leak: 1.0,
        leds,
        ..Scene::default()
    }
}

#[test]
fn noise_only_pairs_give_no_detections() {
    // Lander frames 1 and 3 are both LEDs-off: their difference is sensor noise alone.
    let mut s = Scenario::default_for("lander").unwrap();
    s.frames = 4;
    let mut sim = Simulation::new(&s).unwrap();
    let frames: Vec<_> = (0..4).map(|_| sim.step().unwrap().unwrap()).collect();
    let mut detector = LedDetector::new(Config::default()).unwrap();
    for k in 0..2 {
        let (a, b) = (&frames[1].views[k].image, &frames[3].views[k].image);
        for (on, off) in [(a, b), (b, a)] {
            let found = detector
                .detect_differential(&on.view(), &off.view())
                .unwrap();
            assert!(found.blobs.is_empty(), "{:?}", found.blobs);
            assert_eq!(found.diagnostics.threshold, Config::default().min_threshold);
        }
    }
    // A bright, flat, noisy scene (mid grey: the largest shot noise) at several seeds.
    for seed in 0..4 {
        let (a, b) = render_pair(&grey_scene(vec![]), SensorConfig::noisy(), seed);
        let found = detector.detect_differential(&a.view(), &b.view()).unwrap();
        assert!(found.blobs.is_empty(), "seed {seed}: {:?}", found.blobs);
        assert_eq!(found.diagnostics.pixels_above_floor, 0);
    }
}

#[test]
fn a_glint_in_both_frames_cancels() {
    // A saturating glint (much brighter than the LED) lit in both frames, and one LED.
    let scene = grey_scene(vec![
        led("glint", -0.3, 0.1, 3.0, 400.0, true),
        led("led", 0.2, -0.1, 5.0, 60.0, true),
    ]);
    let (on, off) = render_pair(&scene, SensorConfig::noisy(), 3);
    let mut detector = LedDetector::new(Config::default()).unwrap();
    let found = detector
        .detect_differential(&on.view(), &off.view())
        .unwrap();
    let truth = camera().project(&Point3::new(0.2, -0.1, 5.0)).unwrap();
    assert_eq!(found.blobs.len(), 1, "{:?}", found.blobs);
    let e = errors(found, &[[truth.x, truth.y]]);
    assert!(e[0].unwrap() < 0.15, "{e:?}");
    // Thresholding the on image alone (the IR detector) finds the glint, saturated and
    // blooming: the differential is what removes it.
    let glint = camera().project(&Point3::new(-0.3, 0.1, 3.0)).unwrap();
    let ir = detector.detect_ir(&on.view()).unwrap();
    let mut boxes = ir
        .blobs
        .iter()
        .map(|b| b.bbox)
        .chain(ir.rejected.iter().map(|r| r.bbox));
    let inside = |b: visnav_detect::led::BoundingBox| {
        let (x, y) = (glint.x.round() as u32, glint.y.round() as u32);
        (b.x..b.x + b.width).contains(&x) && (b.y..b.y + b.height).contains(&y)
    };
    assert!(boxes.any(inside), "{:?}", ir);
}

#[test]
fn merged_pairs_are_split_at_their_saddle_or_rejected() {
    // Pairs of LEDs at 3 m (spot sigma 0.76 px), centres `s` px apart along a direction,
    // near enough to merge into one region above the threshold. A bounding box sees a
    // horizontal pair as 1.5 to 2 times wider than tall and a diagonal one as square; the
    // second moments see both (about sqrt(1 + s^2 / (4 sigma^2)) = 1.6 at s = 2 px). With two
    // peaks and a saddle the region is split into two blobs from its moments; without, it is
    // rejected as not round, and either way listed as merged with the pair's mean.
    let mut detector = LedDetector::new(Config::default()).unwrap();
    let z = 3.0;
    let px_to_m = z / 686.0;
    let mut worst_split = 0.0f64;
    let mut worst_mean = 0.0f64;
    let mut split = 0;
    let cases = [
        (2.0, 0.0),
        (2.5, 0.0),
        (2.0, 0.785),
        (2.5, 2.3),
        (3.0, 1.571),
        (3.0, 0.4),
        (3.5, 2.0),
        (4.0, 0.785),
    ];
    for (k, (s_px, angle)) in cases.into_iter().enumerate() {
        let (dx, dy) = (
            s_px * px_to_m * f64::cos(angle),
            s_px * px_to_m * f64::sin(angle),
        );
        // A lone LED far from the pair is found as usual.
        let scene = grey_scene(vec![
            led("led1", 0.01, 0.0, z, 40.0, true),
            led("led2", 0.01 + dx, dy, z, 40.0, true),
            led("led3", -0.2, 0.05, z, 40.0, true),
        ]);
        let (on, off) = render_pair(&scene, SensorConfig::noisy(), 40 + k as u64);
        let found = detector
            .detect_differential(&on.view(), &off.view())
            .unwrap();
        let cam = camera();
        let lone = cam.project(&Point3::new(-0.2, 0.05, z)).unwrap();
        let a = cam.project(&Point3::new(0.01, 0.0, z)).unwrap();
        let b = cam.project(&Point3::new(0.01 + dx, dy, z)).unwrap();
        assert!(errors(found, &[[lone.x, lone.y]])[0].is_some());
        assert_eq!(found.merged.len(), 1, "s {s_px} px at {angle}: {found:?}");
        let merged = found.merged[0];
        let mean = [(a.x + b.x) / 2.0, (a.y + b.y) / 2.0];
        let e_mean = (merged.centroid_px[0] - mean[0]).hypot(merged.centroid_px[1] - mean[1]);
        worst_mean = worst_mean.max(e_mean);
        if merged.split {
            split += 1;
            assert_eq!(found.blobs.len(), 3, "{:?}", found.blobs);
            assert_eq!(found.diagnostics.split_pairs, 1);
            let e = errors(found, &[[a.x, a.y], [b.x, b.y]]);
            let e = e.iter().map(|e| e.unwrap()).fold(0.0, f64::max);
            eprintln!("pair {s_px} px at {angle:.2} rad: split, worst centre {e:.3} px");
            worst_split = worst_split.max(e);
            assert!(found.rejected.is_empty(), "{:?}", found.rejected);
        } else {
            assert_eq!(
                found.blobs.len(),
                1,
                "s {s_px} px at {angle}: {:?}",
                found.blobs
            );
            assert_eq!(found.rejected.len(), 1, "{:?}", found.rejected);
            let reason = found.rejected[0].reason;
            eprintln!("pair {s_px} px at {angle:.2} rad: {reason:?}, mean off {e_mean:.3} px");
            assert!(
                matches!(reason, RejectReason::NotRound { .. }),
                "{reason:?}"
            );
            assert_eq!(found.diagnostics.rejected_not_round, 1);
        }
    }
    eprintln!(
        "split {split} of {}; worst split centre {worst_split:.3} px, worst mean {worst_mean:.3} px",
        cases.len()
    );
    // Measured: 6 of 8 split (every pair 2.5 px apart or more), worst split centre 0.131 px
    // (the two-spot fit; the moment split it starts from was off by up to 0.25 px); the
    // merged mean within 0.023 px, which is why the lander's fit uses the mean of a merged
    // region rather than its split centres.
    assert!(split >= 6, "{split}");
    assert!(worst_split < 0.15, "{worst_split}");
    assert!(worst_mean < 0.03, "{worst_mean}");
    // A merged row of six LEDs is too big for a small box limit.
    let row: Vec<Led> = (0..6)
        .map(|k| {
            led(
                &format!("led{k}"),
                0.005 * f64::from(k),
                0.0,
                3.0,
                40.0,
                true,
            )
        })
        .collect();
    let (on, off) = render_pair(&grey_scene(row), SensorConfig::default(), 5);
    let mut strict = LedDetector::new(Config {
        max_box_side_px: 6,
        ..Config::default()
    })
    .unwrap();
    let found = strict.detect_differential(&on.view(), &off.view()).unwrap();
    assert!(found.blobs.is_empty());
    assert_eq!(found.rejected.len(), 1);
    assert_eq!(found.rejected[0].reason, RejectReason::TooBig);
    assert_eq!(found.diagnostics.rejected_too_big, 1);
}

#[test]
fn ir_detection_on_the_dock_scenario() {
    let mut s = Scenario::default_for("dock").unwrap();
    s.frames = 6;
    let mut sim = Simulation::new(&s).unwrap();
    let mut detector = LedDetector::new(Config::default()).unwrap();
    let mut worst = 0.0f64;
    while let Some(frame) = sim.step().unwrap() {
        let view = &frame.views[0];
        let truths: Vec<[f64; 2]> = view.truth.leds.iter().filter_map(|l| l.px).collect();
        assert_eq!(truths.len(), 3);
        let found = detector.detect_ir(&view.image.view()).unwrap();
        assert_eq!(found.blobs.len(), 3, "{:?}", found.diagnostics);
        for e in errors(found, &truths) {
            worst = worst.max(e.unwrap());
        }
    }
    eprintln!("dock IR worst error {worst:.4} px");
    // The brief's bound; about 0.015 px is measured.
    assert!(worst < 0.1, "worst {worst}");
}

#[test]
fn buffers_are_reused_and_results_repeat() {
    let scene = grey_scene(vec![
        led("led1", 0.0, 0.0, 4.0, 60.0, true),
        led("led2", 0.2, 0.0, 4.0, 60.0, true),
    ]);
    let (on, off) = render_pair(&scene, SensorConfig::noisy(), 9);
    let mut detector = LedDetector::new(Config::default()).unwrap();
    let first = detector
        .detect_differential(&on.view(), &off.view())
        .unwrap()
        .clone();
    // A frame of another size in between, then the same pair again.
    let small = Image::from_vec(8, 8, 1, vec![0u8; 64]).unwrap();
    assert!(
        detector
            .detect_differential(&small.view(), &small.view())
            .unwrap()
            .blobs
            .is_empty()
    );
    for _ in 0..3 {
        let again = detector
            .detect_differential(&on.view(), &off.view())
            .unwrap();
        assert_eq!(again, &first);
    }
    assert_eq!(first.blobs.len(), 2);
    assert_eq!(detector.last(), &first);
}

#[test]
fn label_numbering_wraps_without_stale_labels() {
    // With the largest region cap, labels run out after 65535 frames; the label image is then
    // cleared once. A spot must be found in every frame across the wrap.
    let mut detector = LedDetector::new(Config {
        max_regions: 65536,
        ..Config::new(1, 4).unwrap()
    })
    .unwrap();
    let off = Image::from_vec(4, 4, 1, vec![0u8; 16]).unwrap();
    let mut on = off.clone();
    for i in [5, 6, 9, 10] {
        on.as_mut_slice()[i] = 100;
    }
    for frame in 0..65_600 {
        let found = detector
            .detect_differential(&on.view(), &off.view())
            .unwrap();
        assert_eq!(found.blobs.len(), 1, "frame {frame}");
        assert_eq!(found.blobs[0].centroid_px, [1.5, 1.5]);
    }
}

#[test]
fn errors_not_panics() {
    let mut detector = LedDetector::new(Config::default()).unwrap();
    let a = Image::from_vec(16, 8, 1, vec![0u8; 128]).unwrap();
    let b = Image::from_vec(8, 16, 1, vec![0u8; 128]).unwrap();
    assert_eq!(
        detector.detect_differential(&a.view(), &b.view()),
        Err(LedError::SizeMismatch {
            on: (16, 8),
            off: (8, 16)
        })
        .map(|_: ()| unreachable!())
    );
    let empty = Image::<u8>::default();
    assert!(matches!(
        detector.detect_differential(&empty.view(), &empty.view()),
        Err(LedError::EmptyImage { .. })
    ));
    assert!(matches!(
        detector.detect_ir(&empty.view()),
        Err(LedError::EmptyImage { .. })
    ));
    let wide = Image::<u8>::new(0, 5, 1).unwrap();
    assert!(matches!(
        detector.detect_ir(&wide.view()),
        Err(LedError::EmptyImage { .. })
    ));
    let rgb = Image::<u8>::new(4, 4, 3).unwrap();
    assert!(matches!(
        detector.detect_differential(&rgb.view(), &rgb.view()),
        Err(LedError::NotGrey { channels: 3 })
    ));
    // Invalid settings.
    assert!(matches!(
        Config::new(0, 10),
        Err(LedError::InvalidConfig {
            field: "expected_leds",
            ..
        })
    ));
    assert!(Config::new(3, 0).is_err());
    for bad in [
        Config {
            min_threshold: 0,
            ..Config::default()
        },
        Config {
            max_elongation: f64::NAN,
            ..Config::default()
        },
        Config {
            max_elongation: 0.5,
            ..Config::default()
        },
        Config {
            min_box_side_px: 30,
            max_box_side_px: 20,
            ..Config::default()
        },
        Config {
            max_regions: 0,
            ..Config::default()
        },
    ] {
        assert!(LedDetector::new(bad).is_err(), "{bad:?}");
    }
}

#[test]
fn close_leds_are_flagged_not_silently_wrong() {
    // The default lander geometry with the rover heading toward or obliquely from the head:
    // the back and middle LEDs (0.10 m apart) are foreshortened to a few pixels and merge or
    // crowd each other. Every LED must then be either reported accurately, reported as
    // `crowded` (a bias of a fraction of a pixel is possible), or inside a rejected region;
    // never reported unflagged with a large error, and never lost without trace.
    let mut counts = [0usize; 4]; // clean, crowded, in a rejected region, split
    let mut worst_split = 0.0f64;
    for range_m in [3.0, 4.0, 5.0, 6.0, 7.0, 8.0] {
        for heading in [0.0, 0.3, 0.6, 1.0] {
            let mut s = Scenario::default_for("lander").unwrap();
            s.frames = 2;
            if let Mission::Lander(m) = &mut s.mission {
                m.rover_start.x_m = range_m;
                m.rover_start.heading = heading;
            }
            let mut sim = Simulation::new(&s).unwrap();
            let on = sim.step().unwrap().unwrap();
            let off = sim.step().unwrap().unwrap();
            let mut detector = LedDetector::new(Config::default()).unwrap();
            for (v_on, v_off) in on.views.iter().zip(&off.views) {
                let found = detector
                    .detect_differential(&v_on.image.view(), &v_off.image.view())
                    .unwrap();
                let truths: Vec<[f64; 2]> = v_on.truth.leds.iter().filter_map(|l| l.px).collect();
                for b in &found.blobs {
                    let e = truths
                        .iter()
                        .map(|t| (b.centroid_px[0] - t[0]).hypot(b.centroid_px[1] - t[1]))
                        .fold(f64::INFINITY, f64::min);
                    // Measured: clean blobs within 0.1 px, crowded ones within 0.3 px, the
                    // halves of a split pair within 0.30 px (small spots at 8 m).
                    if b.split_from.is_some() {
                        worst_split = worst_split.max(e);
                    }
                    let bound = if b.split_from.is_some() {
                        0.33
                    } else if b.crowded {
                        0.5
                    } else {
                        0.15
                    };
                    assert!(
                        e < bound,
                        "{range_m} m, heading {heading}: error {e} crowded {}",
                        b.crowded
                    );
                }
                for t in &truths {
                    let near = |x: f64, y: f64| (x - t[0]).hypot(y - t[1]) < 0.5;
                    if let Some(b) = found
                        .blobs
                        .iter()
                        .find(|b| near(b.centroid_px[0], b.centroid_px[1]))
                    {
                        counts[if b.split_from.is_some() {
                            3
                        } else {
                            usize::from(b.crowded)
                        }] += 1;
                        continue;
                    }
                    let in_rejected = found.rejected.iter().any(|r| {
                        let b = r.bbox;
                        t[0] >= f64::from(b.x) - 1.0
                            && t[0] <= f64::from(b.x + b.width)
                            && t[1] >= f64::from(b.y) - 1.0
                            && t[1] <= f64::from(b.y + b.height)
                    });
                    assert!(
                        in_rejected,
                        "{range_m} m, heading {heading}: LED at {t:?} lost: {found:?}"
                    );
                    counts[2] += 1;
                }
            }
        }
    }
    eprintln!(
        "clean {}, crowded {}, rejected {}, split {}; worst split {worst_split:.3} px",
        counts[0], counts[1], counts[2], counts[3]
    );
    // Most placements see three clean LEDs.
    assert!(counts[0] > 2 * (counts[1] + counts[2]), "{counts:?}");
}
