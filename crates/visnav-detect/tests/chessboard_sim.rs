//! Simulator renders with exact truth: the chessboard detector's corners against the projected
//! inner corners over poses (frontal, 90 and 180 deg about the view axis, 60 deg tilt), low
//! contrast, a board with no white border on a dark background and a board whose border is
//! partly covered; the saddle refiner against cornerSubPix on the same detections; and no
//! board on the simulator's terrain or on noise.
//!
//! Run with `--nocapture` for the figures.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    reason = "test helpers outside #[test] functions"
)]

use nalgebra::{Isometry3, Point2, Translation3, UnitQuaternion, Vector3};
use std::f64::consts::PI;
use std::sync::Arc;
use visnav_detect::chessboard::{
    ChessboardConfig, ChessboardDetector, PatternSize, Refiner, SubPixConfig, corner_sub_pix,
    find_corners,
};
use visnav_geom::{CameraModel, Distortion, Intrinsics};
use visnav_image::Image;
use visnav_sim::render::{RenderConfig, Renderer, Scene, TexturedQuad};
use visnav_sim::rng::SimRng;
use visnav_sim::sensor::SensorConfig;
use visnav_sim::texture::AreaTexture;

const PATTERN: PatternSize = PatternSize { cols: 9, rows: 6 };
/// Square side, metres.
const SQUARE_M: f64 = 0.025;

/// How the board is printed.
#[derive(Clone, Copy)]
struct Print {
    /// Grey of the dark and the light squares (albedo 0..1).
    dark: f32,
    light: f32,
    /// Squares of white margin around the 10 x 7 squares (0: none).
    margin: usize,
}

const CLASSIC: Print = Print {
    dark: 0.05,
    light: 0.95,
    margin: 1,
};

/// A board of 10 x 7 squares (top-left dark, as OpenCV's pattern) with `margin` squares of
/// white around it, one texel per square; and its 54 inner corners in the quad frame (centre
/// origin, x right, y up), row-major from the top-left.
fn board(print: Print) -> (AreaTexture, [f64; 2], Vec<[f64; 2]>) {
    let (sx, sy) = (10 + 2 * print.margin, 7 + 2 * print.margin);
    let m = print.margin;
    let texels: Vec<f32> = (0..sy)
        .flat_map(|j| {
            (0..sx).map(move |i| {
                if i < m || j < m || i >= sx - m || j >= sy - m {
                    0.95
                } else if (i - m + j - m).is_multiple_of(2) {
                    print.dark
                } else {
                    print.light
                }
            })
        })
        .collect();
    let tex = AreaTexture::new(sx, sy, &texels).unwrap();
    let size = [sx as f64 * SQUARE_M, sy as f64 * SQUARE_M];
    let corners = (0..6)
        .flat_map(|j| {
            (0..9).map(move |i| {
                let x = (m + i + 1) as f64 * SQUARE_M;
                let y = (m + j + 1) as f64 * SQUARE_M;
                [x - size[0] / 2.0, size[1] / 2.0 - y]
            })
        })
        .collect();
    (tex, size, corners)
}

fn camera() -> CameraModel {
    CameraModel::new(
        640,
        480,
        Intrinsics {
            fx: 800.0,
            fy: 800.0,
            cx: 319.5,
            cy: 239.5,
            skew: 0.0,
        },
        Distortion {
            k1: -0.05,
            ..Default::default()
        },
    )
    .unwrap()
}

/// The board seen upright and face-on, then turned by `roll` about the view axis, tilted by
/// `tilt` about its own horizontal axis and `yaw` about its vertical one, its centre at `t_m`.
fn pose(t_m: [f64; 3], roll: f64, tilt: f64, yaw: f64) -> Isometry3<f64> {
    let facing = UnitQuaternion::from_axis_angle(&Vector3::x_axis(), PI);
    let r = facing
        * UnitQuaternion::from_axis_angle(&Vector3::z_axis(), roll)
        * UnitQuaternion::from_axis_angle(&Vector3::x_axis(), tilt)
        * UnitQuaternion::from_axis_angle(&Vector3::y_axis(), yaw);
    Isometry3::from_parts(Translation3::new(t_m[0], t_m[1], t_m[2]), r)
}

struct Case {
    name: &'static str,
    print: Print,
    world_from_board: Isometry3<f64>,
    sky: f32,
    /// An occluder over part of the border: (centre in the board's frame x, y, size w, h), 5 cm
    /// in front of the board.
    occluder: Option<[f64; 4]>,
    /// Defocus blur of the sensor model, pixels (standard deviation; 0: the lens's 0.7 px only).
    defocus_px: f64,
}

/// Renders `case` with `sensor` and returns the image and the true corners.
fn render_with(case: &Case, sensor: SensorConfig, seed: u64) -> (Image<u8>, Vec<Point2<f64>>) {
    let (tex, size, corners) = board(case.print);
    let mut quads = vec![TexturedQuad {
        name: "board".into(),
        world_from_quad: case.world_from_board,
        size_m: size,
        texture: Arc::new(tex),
        keypoints_m: corners,
        marker_id: None,
    }];
    if let Some([x, y, w, h]) = case.occluder {
        let shift = Isometry3::translation(x, y, 0.05);
        quads.push(TexturedQuad {
            name: "occluder".into(),
            world_from_quad: case.world_from_board * shift,
            size_m: [w, h],
            texture: Arc::new(AreaTexture::new(1, 1, &[0.6]).unwrap()),
            keypoints_m: vec![],
            marker_id: None,
        });
    }
    let scene = Scene {
        sky: case.sky,
        illumination: 1.0,
        ir_leak: 1.0,
        quads,
        ..Scene::default()
    };
    let mut renderer = Renderer::new(
        camera(),
        RenderConfig {
            sensor,
            ..Default::default()
        },
    )
    .unwrap();
    let mut img = Image::default();
    let truth = renderer
        .render_u8(
            &scene,
            &Isometry3::identity(),
            &mut SimRng::new(seed),
            &mut img,
        )
        .unwrap();
    let kp = truth.quads[0]
        .keypoints_px
        .iter()
        .map(|k| {
            let k = k.expect("every corner projects");
            Point2::new(k[0], k[1])
        })
        .collect();
    (img, kp)
}

/// Renders `case` with the noisy sensor (read and shot noise).
fn render(case: &Case, seed: u64) -> (Image<u8>, Vec<Point2<f64>>) {
    let sensor = SensorConfig {
        defocus_sigma_px: case.defocus_px,
        ..SensorConfig::noisy()
    };
    render_with(case, sensor, seed)
}

fn cases() -> Vec<Case> {
    let upright = |t, roll, tilt, yaw| pose(t, roll, tilt, yaw);
    vec![
        Case {
            name: "frontal 0.6 m",
            print: CLASSIC,
            world_from_board: upright([0.01, -0.005, 0.6], 0.05, 0.0, 0.0),
            sky: 0.4,
            occluder: None,
            defocus_px: 0.0,
        },
        Case {
            name: "roll 90 deg",
            print: CLASSIC,
            world_from_board: upright([0.0, 0.01, 0.6], PI / 2.0 + 0.1, 0.2, 0.0),
            sky: 0.4,
            occluder: None,
            defocus_px: 0.0,
        },
        Case {
            name: "roll 180 deg",
            print: CLASSIC,
            world_from_board: upright([-0.01, 0.0, 0.6], PI - 0.15, 0.0, 0.25),
            sky: 0.4,
            occluder: None,
            defocus_px: 0.0,
        },
        Case {
            name: "tilt 60 deg",
            print: CLASSIC,
            world_from_board: upright([0.0, 0.0, 0.5], 0.1, 60f64.to_radians(), 0.0),
            sky: 0.4,
            occluder: None,
            defocus_px: 0.0,
        },
        Case {
            name: "yaw 60 deg, roll 30",
            print: CLASSIC,
            world_from_board: upright([0.0, 0.0, 0.5], 0.5, 0.0, 60f64.to_radians()),
            sky: 0.4,
            occluder: None,
            defocus_px: 0.0,
        },
        Case {
            name: "low contrast 0.3-0.6",
            print: Print {
                dark: 0.3,
                light: 0.6,
                margin: 1,
            },
            world_from_board: upright([0.02, 0.0, 0.65], -0.3, 0.3, 0.2),
            sky: 0.45,
            occluder: None,
            defocus_px: 0.0,
        },
        Case {
            name: "no border, dark ground",
            print: Print {
                margin: 0,
                ..CLASSIC
            },
            world_from_board: upright([0.0, 0.0, 0.55], 0.2, -0.4, 0.3),
            sky: 0.05,
            occluder: None,
            defocus_px: 0.0,
        },
        Case {
            name: "border occluded",
            print: CLASSIC,
            // The left margin and 60 % of the left column of squares, full height; the board is
            // 12 x 9 squares of 25 mm (x from -0.15 m): cover x in [-0.16, -0.11].
            world_from_board: upright([0.0, 0.0, 0.6], 0.15, 0.25, -0.2),
            sky: 0.4,
            occluder: Some([-0.115, 0.0, 0.05, 0.26]),
            defocus_px: 0.0,
        },
        Case {
            name: "far 2.5 m, 8 px squares",
            print: CLASSIC,
            world_from_board: upright([0.05, 0.02, 2.5], 0.3, 0.2, 0.2),
            sky: 0.4,
            occluder: None,
            defocus_px: 0.0,
        },
        Case {
            name: "near 0.32 m, 60 px",
            print: CLASSIC,
            world_from_board: upright([0.0, 0.0, 0.32], 0.1, 0.2, 0.1),
            sky: 0.4,
            occluder: None,
            defocus_px: 0.0,
        },
        Case {
            name: "tilt 70 deg",
            print: CLASSIC,
            world_from_board: upright([0.0, 0.0, 0.45], 0.1, 70f64.to_radians(), 0.0),
            sky: 0.4,
            occluder: None,
            defocus_px: 0.0,
        },
        Case {
            name: "defocus 2 px",
            print: CLASSIC,
            world_from_board: upright([0.0, 0.01, 0.7], -0.2, 0.3, -0.3),
            sky: 0.4,
            occluder: None,
            defocus_px: 2.0,
        },
    ]
}

fn errors(found: &[Point2<f64>], truth: &[Point2<f64>]) -> (f64, f64, [f64; 2]) {
    let d: Vec<[f64; 2]> = found
        .iter()
        .zip(truth)
        .map(|(p, t)| [p.x - t.x, p.y - t.y])
        .collect();
    let n = d.len() as f64;
    let rms = (d.iter().map(|e| e[0] * e[0] + e[1] * e[1]).sum::<f64>() / n).sqrt();
    let max = d.iter().map(|e| e[0].hypot(e[1])).fold(0.0, f64::max);
    let mean = [
        d.iter().map(|e| e[0]).sum::<f64>() / n,
        d.iter().map(|e| e[1]).sum::<f64>() / n,
    ];
    (rms, max, mean)
}

#[test]
fn rendered_boards_are_found_in_order_at_the_truth() {
    let mut det = ChessboardDetector::new(ChessboardConfig::default()).unwrap();
    let mut raw = ChessboardDetector::new(ChessboardConfig {
        refiner: Refiner::None,
        ..Default::default()
    })
    .unwrap();
    let (mut all_rms2, mut all_n, mut all_max) = (0.0, 0usize, 0.0f64);
    for (i, case) in cases().iter().enumerate() {
        let (img, truth) = render(case, 100 + i as u64);
        let found = det
            .find(&img.view(), PATTERN)
            .unwrap()
            .unwrap_or_else(|| panic!("{}: board not found", case.name));
        assert_eq!(found.len(), 54);
        // Index for index: OpenCV's order is the board's own (first corner at the top-left dark
        // square, rows along the long side), whatever its roll.
        let (rms, max, mean) = errors(&found, &truth);
        assert!(
            max < 0.5,
            "{}: corner {max:.3} px from the truth (order?)",
            case.name
        );
        let start = raw.find(&img.view(), PATTERN).unwrap().unwrap();
        let mut sp11 = start.clone();
        corner_sub_pix(&img, &mut sp11, &SubPixConfig::default()).unwrap();
        let mut sp5 = start.clone();
        corner_sub_pix(
            &img,
            &mut sp5,
            &SubPixConfig {
                win: [5, 5],
                ..Default::default()
            },
        )
        .unwrap();
        let (r11, m11, b11) = errors(&sp11, &truth);
        let (r5, m5, b5) = errors(&sp5, &truth);
        eprintln!(
            "{:24} saddle RMS {rms:.3} max {max:.3} mean ({:+.3}, {:+.3}) | cornerSubPix 11: RMS {r11:.3} max {m11:.3} mean ({:+.3}, {:+.3}) | 5: RMS {r5:.3} max {m5:.3} mean ({:+.3}, {:+.3}) px",
            case.name, mean[0], mean[1], b11[0], b11[1], b5[0], b5[1]
        );
        all_rms2 += rms * rms * 54.0;
        all_n += 54;
        all_max = all_max.max(max);
        // Measured per case: RMS 0.009 to 0.020 px, max 0.017 to 0.043 px (low contrast).
        assert!(
            rms < 0.03 && max < 0.06,
            "{}: saddle RMS {rms:.3} max {max:.3}",
            case.name
        );
    }
    let rms = (all_rms2 / all_n as f64).sqrt();
    eprintln!("saddle refiner over all cases: RMS {rms:.3} px, max {all_max:.3} px");
    // Measured 0.012 / 0.043 px.
    assert!(rms < 0.015 && all_max < 0.06);
}

/// Noise-free renders: what is left of a refiner's error is its bias (and the 8-bit
/// quantisation's). The saddle fit's fixed point is the corner's centre of symmetry; cornerSubPix's
/// is where the window's gradients balance, which the board's outer edge or the occluder pulls
/// when the 23 px window reaches them.
#[test]
fn saddle_refiner_bias_is_below_corner_sub_pix() {
    let mut det = ChessboardDetector::new(ChessboardConfig::default()).unwrap();
    let mut raw = ChessboardDetector::new(ChessboardConfig {
        refiner: Refiner::None,
        ..Default::default()
    })
    .unwrap();
    let (mut s2, mut c2, mut c52, mut n) = (0.0, 0.0, 0.0, 0.0);
    let (mut smax, mut cmax, mut c5max) = (0.0f64, 0.0f64, 0.0f64);
    for (i, case) in cases().iter().enumerate() {
        let sensor = SensorConfig {
            defocus_sigma_px: case.defocus_px,
            ..SensorConfig::default()
        };
        let (img, truth) = render_with(case, sensor, 200 + i as u64);
        let saddle = det.find(&img.view(), PATTERN).unwrap().unwrap();
        let start = raw.find(&img.view(), PATTERN).unwrap().unwrap();
        let mut sp = start.clone();
        corner_sub_pix(&img, &mut sp, &SubPixConfig::default()).unwrap();
        let mut sp5 = start;
        let win5 = SubPixConfig {
            win: [5, 5],
            ..Default::default()
        };
        corner_sub_pix(&img, &mut sp5, &win5).unwrap();
        let (rs, ms, _) = errors(&saddle, &truth);
        let (rc, mc, _) = errors(&sp, &truth);
        let (r5, m5, _) = errors(&sp5, &truth);
        eprintln!(
            "{:24} noise-free: saddle RMS {rs:.4} max {ms:.4} | cornerSubPix 11 RMS {rc:.4} max {mc:.4} | 5 RMS {r5:.4} max {m5:.4} px",
            case.name
        );
        s2 += rs * rs;
        c2 += rc * rc;
        c52 += r5 * r5;
        n += 1.0;
        smax = smax.max(ms);
        cmax = cmax.max(mc);
        c5max = c5max.max(m5);
    }
    let (rs, rc, r5) = ((s2 / n).sqrt(), (c2 / n).sqrt(), (c52 / n).sqrt());
    eprintln!(
        "noise-free, all cases: saddle RMS {rs:.4} max {smax:.4} px; cornerSubPix 11 RMS {rc:.4} max {cmax:.4}; 5 RMS {r5:.4} max {c5max:.4}"
    );
    // Measured: saddle 0.0081 / 0.021 px, cornerSubPix (5, 5) 0.027 / 0.043, (11, 11) 0.12 / 1.37.
    assert!(
        rs < 0.012 && smax < 0.03,
        "saddle bias RMS {rs:.4} max {smax:.4}"
    );
    assert!(
        rs < 0.5 * r5 && smax < 0.6 * c5max,
        "saddle bias not below cornerSubPix's"
    );
}

#[test]
fn no_board_on_terrain_or_noise() {
    let cfg = ChessboardConfig::default();
    let (_, left, right) = visnav_sim::lander::scenario_ground_pair(7).unwrap();
    for (name, img) in [("terrain left", &left), ("terrain right", &right)] {
        for pattern in [PATTERN, PatternSize { cols: 4, rows: 3 }] {
            assert_eq!(
                find_corners(img, pattern, &cfg).unwrap(),
                None,
                "{name} {pattern:?}"
            );
        }
    }
    let mut s = 12345u32;
    let noise: Vec<u8> = (0..640 * 480)
        .map(|_| {
            s = s.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
            (s >> 24) as u8
        })
        .collect();
    let img = Image::from_vec(640, 480, 1, noise).unwrap();
    for pattern in [PATTERN, PatternSize { cols: 3, rows: 3 }] {
        assert_eq!(
            find_corners(&img, pattern, &cfg).unwrap(),
            None,
            "noise {pattern:?}"
        );
    }
}

#[test]
fn wrong_pattern_size_is_not_found() {
    let (img, _) = render(&cases()[0], 3);
    let cfg = ChessboardConfig::default();
    // Larger than the board: no complete window.
    assert_eq!(
        find_corners(&img, PatternSize { cols: 10, rows: 6 }, &cfg).unwrap(),
        None
    );
    assert_eq!(
        find_corners(&img, PatternSize { cols: 9, rows: 7 }, &cfg).unwrap(),
        None
    );
    // The transposed size finds the same board, rows along the short side.
    let t = find_corners(&img, PatternSize { cols: 6, rows: 9 }, &cfg)
        .unwrap()
        .unwrap();
    assert_eq!(t.len(), 54);
}
