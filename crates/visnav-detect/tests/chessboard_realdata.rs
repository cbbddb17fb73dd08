//! Real photos: the 28 images of OpenCV's stereo calibration sample (9x6 inner corners,
//! `../shared/realdata/opencv_stereo_chessboard_9x6`) against OpenCV 5.1's corners
//! (`tests/golden/chessboard_9x6.json`, made by `tools/golden/gen_chessboard.py`).
//!
//! Run with `--nocapture` for the figures.
#![allow(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    reason = "test helpers outside #[test] functions"
)]

use nalgebra::Point2;
use visnav_detect::chessboard::{
    ChessboardConfig, ChessboardDetector, PatternSize, Refiner, SubPixConfig, corner_sub_pix,
};
use visnav_image::{Image, load_gray_u8};

const DATA: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../../shared/realdata/opencv_stereo_chessboard_9x6"
);
const GOLDEN: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/golden/chessboard_9x6.json"
);
const PATTERN: PatternSize = PatternSize { cols: 9, rows: 6 };

struct Golden {
    file: String,
    /// findChessboardCorners' corners (before cornerSubPix).
    corners: Option<Vec<Point2<f64>>>,
    /// After cornerSubPix((11, 11), (-1, -1), 30 iterations, 0.01).
    subpix: Option<Vec<Point2<f64>>>,
    /// findChessboardCornersSB, in SB's own order.
    sb: Option<Vec<Point2<f64>>>,
}

fn points(v: &serde_json::Value) -> Option<Vec<Point2<f64>>> {
    v.as_array().map(|a| {
        a.iter()
            .map(|p| Point2::new(p[0].as_f64().unwrap(), p[1].as_f64().unwrap()))
            .collect()
    })
}

fn golden() -> Vec<Golden> {
    let text =
        std::fs::read_to_string(GOLDEN).expect("golden file (tools/golden/gen_chessboard.py)");
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert_eq!(v["opencv_version"], "5.1.0");
    let images = v["images"].as_array().unwrap();
    assert_eq!(images.len(), 28, "28 photos in the golden file");
    images
        .iter()
        .map(|r| Golden {
            file: r["file"].as_str().unwrap().to_string(),
            corners: points(&r["corners"]),
            subpix: points(&r["subpix"]),
            sb: points(&r["sb"]),
        })
        .collect()
}

fn load(file: &str) -> Image<u8> {
    load_gray_u8(format!("{DATA}/{file}"))
        .unwrap_or_else(|e| panic!("{DATA}/{file}: {e} (the real data must be there)"))
}

/// RMS and largest distance between two corner lists of the same order.
fn rms_max(a: &[Point2<f64>], b: &[Point2<f64>]) -> (f64, f64) {
    assert_eq!(a.len(), b.len());
    let d: Vec<f64> = a.iter().zip(b).map(|(p, q)| (p - q).norm()).collect();
    let rms = (d.iter().map(|x| x * x).sum::<f64>() / d.len() as f64).sqrt();
    (rms, d.iter().copied().fold(0.0, f64::max))
}

/// SB orders its corners from the other end on these photos: reverse it when its first corner
/// is nearer our last.
fn in_our_order(sb: &[Point2<f64>], ours: &[Point2<f64>]) -> Vec<Point2<f64>> {
    let n = sb.len();
    if (sb[0] - ours[0]).norm() <= (sb[0] - ours[n - 1]).norm() {
        sb.to_vec()
    } else {
        sb.iter().rev().copied().collect()
    }
}

struct Stats {
    sum2: f64,
    n: usize,
    max: f64,
}

impl Stats {
    fn new() -> Self {
        Self {
            sum2: 0.0,
            n: 0,
            max: 0.0,
        }
    }
    fn add(&mut self, a: &[Point2<f64>], b: &[Point2<f64>]) {
        for (p, q) in a.iter().zip(b) {
            let d = (p - q).norm();
            self.sum2 += d * d;
            self.n += 1;
            self.max = self.max.max(d);
        }
    }
    fn rms(&self) -> f64 {
        (self.sum2 / self.n.max(1) as f64).sqrt()
    }
}

/// Index of the corner of `list` nearest `p`.
fn nearest(list: &[Point2<f64>], p: &Point2<f64>) -> usize {
    (0..list.len())
        .min_by(|&a, &b| (list[a] - p).norm().total_cmp(&(list[b] - p).norm()))
        .unwrap()
}

#[test]
fn every_board_opencv_finds_is_found_in_its_order() {
    let golden = golden();
    let mut det = ChessboardDetector::new(ChessboardConfig::default()).unwrap();
    let (mut cv_found, mut found) = (0, 0);
    let mut worst: f64 = 0.0;
    // `VISNAV_CHESSBOARD_DUMP=FILE` writes our corners for `gen_chessboard.py --peers FILE`
    // (calibration RMS of every detector's corners).
    let mut dump = serde_json::Map::new();
    for g in &golden {
        let img = load(&g.file);
        let ours = det.find(&img.view(), PATTERN).unwrap();
        if let Some(c) = &ours {
            let list: Vec<[f64; 2]> = c.iter().map(|p| [p.x, p.y]).collect();
            dump.insert(g.file.clone(), serde_json::json!(list));
        }
        let Some(cv) = &g.corners else {
            assert!(ours.is_none(), "{}: OpenCV finds no board, we do", g.file);
            continue;
        };
        cv_found += 1;
        let ours = ours.unwrap_or_else(|| panic!("{}: OpenCV finds the board, we do not", g.file));
        assert_eq!(ours.len(), 54, "{}", g.file);
        found += 1;
        // The same order: each of our corners is nearest OpenCV's corner of the same index.
        for (k, p) in ours.iter().enumerate() {
            assert_eq!(
                nearest(cv, p),
                k,
                "{}: our corner {k} is nearest another of OpenCV's",
                g.file
            );
        }
        // OpenCV's corners before cornerSubPix are whole pixels where its quad corners were
        // not refined (right12's corner 50 at (60, 278), 4 px from both refiners and from SB),
        // and cornerSubPix drifts by up to 6 px on some outer corners (left02; right02's corner
        // 45 has both: (299, 409) and (298.9, 415.6), where SB and we agree on (299.7, 411.2)):
        // each of our corners must be within 1 px (measured 0.79) of one of OpenCV's estimates.
        let subpix = g.subpix.as_ref().unwrap();
        let sb = g.sb.as_ref().map(|sb| in_our_order(sb, &ours));
        let max = ours
            .iter()
            .enumerate()
            .map(|(k, p)| {
                let d = (p - cv[k]).norm().min((p - subpix[k]).norm());
                sb.as_ref().map_or(d, |sb| d.min((p - sb[k]).norm()))
            })
            .fold(0.0, f64::max);
        assert!(
            max < 1.0,
            "{}: a corner {max:.2} px from OpenCV's of the same index",
            g.file
        );
        worst = worst.max(max);
    }
    eprintln!(
        "found {found} of the {cv_found} boards OpenCV finds, in its order; every refined corner \
         within {worst:.2} px of OpenCV's corner of the same index (before or after cornerSubPix, or SB)"
    );
    assert_eq!(found, cv_found);
    assert_eq!(cv_found, 28);
    if let Ok(path) = std::env::var("VISNAV_CHESSBOARD_DUMP") {
        std::fs::write(&path, serde_json::Value::Object(dump).to_string()).unwrap();
        eprintln!("wrote our corners to {path}");
    }
}

#[test]
fn refined_corners_agree_with_opencv() {
    let golden = golden();
    let mut det = ChessboardDetector::new(ChessboardConfig::default()).unwrap();
    let subpix_cfg = ChessboardConfig {
        refiner: Refiner::CornerSubPix(SubPixConfig::default()),
        ..Default::default()
    };
    let mut det_subpix = ChessboardDetector::new(subpix_cfg).unwrap();
    let (mut vs_subpix, mut vs_sb, mut sb_vs_subpix, mut ours_subpix) =
        (Stats::new(), Stats::new(), Stats::new(), Stats::new());
    let mut per_image = Vec::new();
    for g in &golden {
        let img = load(&g.file);
        let ours = det.find(&img.view(), PATTERN).unwrap().unwrap();
        let ours_sp = det_subpix.find(&img.view(), PATTERN).unwrap().unwrap();
        let subpix = g.subpix.as_ref().unwrap();
        let (r, m) = rms_max(&ours, subpix);
        vs_subpix.add(&ours, subpix);
        ours_subpix.add(&ours_sp, subpix);
        let mut line = format!("{:12} saddle vs cornerSubPix RMS {r:.3} max {m:.3}", g.file);
        if let Some(sb) = &g.sb {
            let sb = in_our_order(sb, &ours);
            let (r, m) = rms_max(&ours, &sb);
            line += &format!(", vs SB RMS {r:.3} max {m:.3}");
            vs_sb.add(&ours, &sb);
            sb_vs_subpix.add(&sb, subpix);
        }
        per_image.push(line);
    }
    for l in &per_image {
        eprintln!("{l}");
    }
    eprintln!(
        "saddle vs cornerSubPix: RMS {:.3} px, max {:.3} px over {} corners",
        vs_subpix.rms(),
        vs_subpix.max,
        vs_subpix.n
    );
    eprintln!(
        "saddle vs SB: RMS {:.3} px, max {:.3} px over {} corners",
        vs_sb.rms(),
        vs_sb.max,
        vs_sb.n
    );
    eprintln!(
        "(OpenCV's SB vs its cornerSubPix: RMS {:.3} px, max {:.3} px)",
        sb_vs_subpix.rms(),
        sb_vs_subpix.max
    );
    eprintln!(
        "our detection + Refiner::CornerSubPix vs OpenCV's cornerSubPix: RMS {:.4} px, max {:.4} px",
        ours_subpix.rms(),
        ours_subpix.max
    );
    // OpenCV's cornerSubPix with its 23 px window drifts by up to 6 px on the outer corners of
    // the smaller boards (left02, right02: the window reaches the board's outer edge), and SB
    // and cornerSubPix differ by as much among themselves (7.6 px): the max is theirs. Measured:
    // 0.455 / 6.29 px and 0.302 / 1.75 px.
    assert!(
        vs_subpix.rms() < 0.50 && vs_subpix.max < 6.6,
        "vs cornerSubPix"
    );
    assert!(vs_sb.rms() < 0.33 && vs_sb.max < 1.9, "vs SB");
    // Our cornerSubPix from our own detection lands on OpenCV's: the start differs, the fixed
    // point does not (JPEG decoding differences bound it). Measured 0.0017 / 0.021 px.
    assert!(
        ours_subpix.rms() < 0.003 && ours_subpix.max < 0.03,
        "CornerSubPix refiner"
    );
}

#[test]
fn corner_sub_pix_matches_opencv_from_the_same_start() {
    let golden = golden();
    let mut all = Stats::new();
    for g in &golden {
        let (Some(start), Some(want)) = (&g.corners, &g.subpix) else {
            continue;
        };
        let img = load(&g.file);
        let mut got = start.clone();
        corner_sub_pix(&img, &mut got, &SubPixConfig::default()).unwrap();
        all.add(&got, want);
    }
    eprintln!(
        "corner_sub_pix vs cv2.cornerSubPix on the photos, from OpenCV's corners: RMS {:.2e} px, \
         max {:.2e} px over {} corners",
        all.rms(),
        all.max,
        all.n
    );
    // The Rust JPEG decoder and libjpeg differ by one grey level on ~0.7 % of the pixels,
    // which moves where the 0.01 px stopping rule fires: measured 1.0e-3 / 8.9e-3 px.
    assert!(all.rms() < 2e-3 && all.max < 0.012);
}

#[test]
fn corner_sub_pix_matches_opencv_on_a_lossless_image() {
    let text = std::fs::read_to_string(GOLDEN).unwrap();
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    let case = &v["subpix_parity"];
    let img = load_gray_u8(format!(
        "{}/tests/golden/{}",
        env!("CARGO_MANIFEST_DIR"),
        case["image"].as_str().unwrap()
    ))
    .unwrap();
    let start = points(&case["start"]).unwrap();
    let truth = points(&case["truth"]).unwrap();
    for c in case["cases"].as_array().unwrap() {
        let win = [
            c["win"][0].as_u64().unwrap() as u32,
            c["win"][1].as_u64().unwrap() as u32,
        ];
        let zero = c["zero_zone"][0].as_i64().unwrap();
        let cfg = SubPixConfig {
            win,
            zero_zone: (zero >= 0)
                .then(|| [zero as u32, c["zero_zone"][1].as_i64().unwrap() as u32]),
            max_iterations: c["max_iter"].as_u64().unwrap() as u32,
            epsilon_px: c["eps"].as_f64().unwrap(),
        };
        let want = points(&c["result"]).unwrap();
        let mut got = start.clone();
        corner_sub_pix(&img, &mut got, &cfg).unwrap();
        let (rms, max) = rms_max(&got, &want);
        let (t_rms, t_max) = rms_max(&want, &truth);
        eprintln!(
            "win {win:?} zero zone {zero}: corner_sub_pix vs cv2.cornerSubPix RMS {rms:.2e} max \
             {max:.2e} px (OpenCV vs truth RMS {t_rms:.3} max {t_max:.3})"
        );
        assert!(max < 1e-4, "win {win:?}: {max} px");
    }
}

/// OpenCV's order on other pattern parities (synthetic boards of the golden file, turned by 30,
/// 150 and 250 deg): even x even (8x6), odd x odd (7x5), even x odd (8x5), square (6x6) and
/// 9x6 again.
#[test]
fn order_matches_opencv_on_other_patterns() {
    let text = std::fs::read_to_string(GOLDEN).unwrap();
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    let cases = v["orders"].as_array().unwrap();
    assert_eq!(cases.len(), 15);
    let mut det = ChessboardDetector::new(ChessboardConfig::default()).unwrap();
    let mut agree = Vec::new();
    for c in cases {
        let name = c["image"].as_str().unwrap();
        let pattern = PatternSize {
            cols: c["pattern"][0].as_u64().unwrap() as u32,
            rows: c["pattern"][1].as_u64().unwrap() as u32,
        };
        let img = load_gray_u8(format!(
            "{}/tests/golden/{name}",
            env!("CARGO_MANIFEST_DIR")
        ))
        .unwrap();
        let cv = points(&c["corners"]).expect("OpenCV finds every synthetic board");
        let ours = det
            .find(&img.view(), pattern)
            .unwrap()
            .unwrap_or_else(|| panic!("{name}: not found"));
        let same = ours.iter().enumerate().all(|(k, p)| nearest(&cv, p) == k);
        let (rms, max) = rms_max(&ours, &cv);
        eprintln!("{name}: same order {same}, vs OpenCV RMS {rms:.3} max {max:.3} px");
        agree.push((name, same));
    }
    let differ: Vec<_> = agree.iter().filter(|a| !a.1).map(|a| a.0).collect();
    assert!(
        differ.is_empty(),
        "order differs from OpenCV's on {differ:?}"
    );
}

/// `img` turned by 90 deg counterclockwise `k` times, as `np.rot90(img, k)`.
fn rot90(img: &Image<u8>, k: u64) -> Image<u8> {
    let mut cur = img.clone();
    for _ in 0..k % 4 {
        let (w, h) = (cur.width() as usize, cur.height() as usize);
        let src = cur.as_slice();
        // out[y'][x'] = src[x'][w - 1 - y'], out is h wide and w high.
        let data: Vec<u8> = (0..w * h)
            .map(|i| {
                let (x2, y2) = (i % h, i / h);
                src[x2 * w + (w - 1 - y2)]
            })
            .collect();
        cur = Image::from_vec(h as u32, w as u32, 1, data).unwrap();
    }
    cur
}

/// The photos turned by 90, 180 and 270 deg: OpenCV's order is the board's own (its first
/// corner is the same physical corner in every view), and so is ours.
#[test]
fn order_matches_opencv_on_turned_photos() {
    let text = std::fs::read_to_string(GOLDEN).unwrap();
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    let cases = v["rotated"].as_array().unwrap();
    assert_eq!(cases.len(), 24);
    let mut det = ChessboardDetector::new(ChessboardConfig::default()).unwrap();
    let mut worst: f64 = 0.0;
    for c in cases {
        let file = c["file"].as_str().unwrap();
        let k = c["rot90"].as_u64().unwrap();
        let cv = points(&c["corners"]).expect("OpenCV finds every turned board");
        let img = rot90(&load(file), k);
        let ours = det
            .find(&img.view(), PATTERN)
            .unwrap()
            .unwrap_or_else(|| panic!("{file} turned {k}x90 deg: not found"));
        for (i, p) in ours.iter().enumerate() {
            assert_eq!(nearest(&cv, p), i, "{file} turned {k}x90 deg: corner {i}");
        }
        worst = worst.max(rms_max(&ours, &cv).1);
    }
    eprintln!(
        "24 turned photos: OpenCV's order; largest distance to its (unrefined) corners {worst:.2} px"
    );
}

/// `img` averaged over 2x2 blocks (rounded): pixel `(x, y)` of the result covers full-size
/// pixels `2x, 2x + 1` by `2y, 2y + 1`, so its centre is full-size `(2x + 0.5, 2y + 0.5)`.
fn half_size(img: &Image<u8>) -> Image<u8> {
    let (w, h) = (img.width() as usize / 2, img.height() as usize / 2);
    let (s, fw) = (img.as_slice(), img.width() as usize);
    let data = (0..w * h)
        .map(|k| {
            let (x, y) = (2 * (k % w), 2 * (k / w));
            let sum: u32 = [
                s[y * fw + x],
                s[y * fw + x + 1],
                s[(y + 1) * fw + x],
                s[(y + 1) * fw + x + 1],
            ]
            .iter()
            .map(|&v| u32::from(v))
            .sum();
            ((sum + 2) / 4) as u8
        })
        .collect();
    Image::from_vec(w as u32, h as u32, 1, data).unwrap()
}

/// The photos at half size (320x240, squares of 12 to 18 px): every board is still found, and
/// its saddle corners, scaled back, land on the full-size ones (a check of the refiner that
/// needs no reference detector: its error at either scale shows up here).
#[test]
fn half_size_photos_give_the_same_corners() {
    let golden = golden();
    let mut det = ChessboardDetector::new(ChessboardConfig::default()).unwrap();
    let mut all = Stats::new();
    for g in &golden {
        let img = load(&g.file);
        let full = det.find(&img.view(), PATTERN).unwrap().unwrap();
        let half = det
            .find(&half_size(&img).view(), PATTERN)
            .unwrap()
            .unwrap_or_else(|| panic!("{}: not found at half size", g.file));
        let scaled: Vec<Point2<f64>> = half
            .iter()
            .map(|p| Point2::new(2.0 * p.x + 0.5, 2.0 * p.y + 0.5))
            .collect();
        all.add(&scaled, &full);
    }
    eprintln!(
        "half-size photos: 28 of 28 found; scaled back, RMS {:.3} px, max {:.3} px from the full-size corners",
        all.rms(),
        all.max
    );
    // Measured 0.072 / 0.426 px (full-size pixels).
    assert!(all.rms() < 0.09 && all.max < 0.5);
}

/// Gaussian samples from a seeded xorshift (Box-Muller).
struct Noise(u64);

impl Noise {
    fn uniform(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        ((self.0 >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    }
    fn gauss(&mut self) -> f64 {
        let (u1, u2) = (self.uniform(), self.uniform());
        (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
    }
}

/// A degradation of a pixel: `(value, x / width, noise) -> value`.
type Degrade<'a> = &'a dyn Fn(f64, f64, &mut Noise) -> f64;

/// The photos darkened, noisier and unevenly lit: every board is still found (OpenCV 5.1 finds
/// all 28 of each too), and the corners move by what the noise costs.
#[test]
fn degraded_photos_are_still_found() {
    let golden = golden();
    let mut det = ChessboardDetector::new(ChessboardConfig::default()).unwrap();
    let mut noise = Noise(0x2545_f491_4f6c_dd1d);
    let variants: [(&str, Degrade<'_>); 5] = [
        ("x0.15 (contrast ~30)", &|v, _, _| 0.15 * v),
        ("noise sigma 12", &|v, _, n| v + 12.0 * n.gauss()),
        ("noise sigma 20", &|v, _, n| v + 20.0 * n.gauss()),
        ("x0.3 + noise 4", &|v, _, n| 0.3 * v + 4.0 * n.gauss()),
        ("lit 0.25 to 1 across", &|v, x, _| v * (0.25 + 0.75 * x)),
    ];
    for (name, f) in variants {
        let mut moved = Stats::new();
        for g in &golden {
            let img = load(&g.file);
            let clean = det.find(&img.view(), PATTERN).unwrap().unwrap();
            let w = img.width() as usize;
            let data = img
                .as_slice()
                .iter()
                .enumerate()
                .map(|(k, &v)| {
                    let x = (k % w) as f64 / w as f64;
                    f(f64::from(v), x, &mut noise).round().clamp(0.0, 255.0) as u8
                })
                .collect();
            let bad = Image::from_vec(img.width(), img.height(), 1, data).unwrap();
            let found = det
                .find(&bad.view(), PATTERN)
                .unwrap()
                .unwrap_or_else(|| panic!("{} {name}: not found", g.file));
            moved.add(&found, &clean);
        }
        eprintln!(
            "{name:22}: 28 of 28 found; corners RMS {:.3} px, max {:.3} px from the clean photos'",
            moved.rms(),
            moved.max
        );
        assert!(
            moved.max < 1.0,
            "{name}: a corner moved {:.2} px",
            moved.max
        );
    }
}
