//! `visnav calibrate`: camera and stereo calibration from images of a chessboard or ChArUco
//! board (DESIGN.md, "Command-line contracts"), and `visnav calibrate diff` comparing two
//! calibrations of one camera over the image.
//!
//! Output: OpenCV FileStorage YAML (what `cv2.FileStorage` reads back), a JSON report on stdout
//! with `--json`, and next to the output file two maps: `<stem>.coverage.png` (where corners
//! fell on the sensor) and `<stem>.uncertainty.png` (mrcal's projection uncertainty at
//! infinity, pixels). Warnings (image corners never reached, too little tilt) go to stderr
//! and into the report.

use anyhow::{Context, Result, bail};
use serde_json::{Value, json};
use std::path::{Path, PathBuf};
use std::time::Instant;
use visnav_calib::{
    BoardFinder, BoardSpec, BoardView, CameraOptions, Coverage, DiffAlignment, DistortionModel,
    Lens, MonoCalibration, MonoOptions, OutlierPolicy, StereoIntrinsics, StereoOptions,
    calibrate_mono, calibrate_stereo,
};
use visnav_image::Image;

/// Subcommands of `visnav calibrate`.
#[derive(Debug, clap::Subcommand)]
pub enum Command {
    /// Calibrate one camera: `visnav calibrate mono --board chessboard:9x6:0.025 left*.jpg
    /// --out cam.yml --json`. Writes the calibration and, next to it, `<stem>.coverage.png`
    /// (corners per cell) and `<stem>.uncertainty.png` (projection uncertainty, 0-1 px).
    Mono {
        #[command(flatten)]
        common: Common,
        /// Images of the board (grey or colour; one camera, one size).
        #[arg(required = true)]
        images: Vec<PathBuf>,
    },
    /// Calibrate a stereo pair from simultaneous images: `--left L... --right R...` in the
    /// same order.
    Stereo {
        #[command(flatten)]
        common: Common,
        /// Left camera images.
        #[arg(long, required = true, num_args = 1..)]
        left: Vec<PathBuf>,
        /// Right camera images, paired with --left in order.
        #[arg(long, required = true, num_args = 1..)]
        right: Vec<PathBuf>,
        /// Keep both cameras at their mono calibrations (CALIB_FIX_INTRINSIC) and solve only
        /// for R and T.
        #[arg(long)]
        fix_intrinsic: bool,
    },
    /// Compare two calibrations of one camera over the image: how far apart the two models
    /// project the same rays (pixels). With an uncertainty this is cross-validation: a small
    /// uncertainty and a large difference means the model or the data is wrong.
    Diff {
        /// First calibration (OpenCV YAML/XML or ROS camera_info).
        a: PathBuf,
        /// Second calibration of the same camera.
        b: PathBuf,
        /// Print the comparison as JSON.
        #[arg(long)]
        json: bool,
        /// Compare the models in one camera frame, without first fitting the rotation between
        /// the two calibrations' camera frames (mrcal fits it by default, as here).
        #[arg(long)]
        no_rotation: bool,
    },
}

/// Options shared by mono and stereo.
#[derive(Debug, clap::Args)]
pub struct Common {
    /// The board: `chessboard:COLSxROWS:SQUARE_M` (inner corners, square in metres) or
    /// `charuco:SXxSY:SQUARE_M:MARKER_M:DICT` (squares, as cv2.aruco.CharucoBoard).
    #[arg(long)]
    board: String,
    /// Output calibration file (`.yml`/`.yaml` YAML, `.xml` XML).
    #[arg(long)]
    out: PathBuf,
    /// Print the JSON report on stdout.
    #[arg(long)]
    json: bool,
    /// 8 distortion coefficients (CALIB_RATIONAL_MODEL) instead of 5.
    #[arg(long)]
    rational: bool,
    /// 12 coefficients: the rational model and the thin-prism terms s1..s4
    /// (CALIB_RATIONAL_MODEL | CALIB_THIN_PRISM_MODEL).
    #[arg(long, conflicts_with_all = ["rational", "fisheye"])]
    thin_prism: bool,
    /// 14 coefficients: the thin-prism model and a tilted sensor tau_x, tau_y
    /// (CALIB_TILTED_MODEL too; Scheimpflug cameras).
    #[arg(long, conflicts_with_all = ["rational", "fisheye", "thin_prism"])]
    tilted: bool,
    /// The fisheye model of cv2.fisheye (Kannala-Brandt, k1..k4 in the angle) for wide
    /// lenses; the file then says `distortion_model: fisheye`.
    #[arg(long, conflicts_with = "rational")]
    fisheye: bool,
    /// One focal length (CALIB_FIX_ASPECT_RATIO, aspect 1).
    #[arg(long)]
    fix_aspect_ratio: bool,
    /// Principal point at the image centre (CALIB_FIX_PRINCIPAL_POINT).
    #[arg(long)]
    fix_principal_point: bool,
    /// No tangential distortion (CALIB_ZERO_TANGENT_DIST).
    #[arg(long)]
    zero_tangent: bool,
    /// Hold k3 at 0 (CALIB_FIX_K3).
    #[arg(long)]
    fix_k3: bool,
    /// Keep every corner and view (as OpenCV); by default corners beyond 4 sigma and views
    /// adding under 0.2 nats are rejected, listed, and the problem solved again.
    #[arg(long)]
    keep_outliers: bool,
}

impl Common {
    fn camera_options(&self) -> CameraOptions {
        let mut fix_radial = [false; 6];
        fix_radial[2] = self.fix_k3;
        CameraOptions {
            distortion: if self.fisheye {
                DistortionModel::Fisheye
            } else if self.tilted {
                DistortionModel::Tilted
            } else if self.thin_prism {
                DistortionModel::ThinPrism
            } else if self.rational {
                DistortionModel::Rational
            } else {
                DistortionModel::Standard
            },
            fix_principal_point: self.fix_principal_point,
            fix_aspect_ratio: self.fix_aspect_ratio,
            zero_tangent: self.zero_tangent,
            fix_radial,
            estimate_skew: false,
        }
    }

    fn outliers(&self) -> OutlierPolicy {
        if self.keep_outliers {
            OutlierPolicy::KEEP_ALL
        } else {
            OutlierPolicy::default()
        }
    }
}

/// Runs `visnav calibrate`.
pub fn run(cmd: Command) -> Result<()> {
    match cmd {
        Command::Mono { common, images } => mono(&common, &images),
        Command::Stereo {
            common,
            left,
            right,
            fix_intrinsic,
        } => stereo(&common, &left, &right, fix_intrinsic),
        Command::Diff {
            a,
            b,
            json,
            no_rotation,
        } => diff(&a, &b, json, no_rotation),
    }
}

/// What finding the board in one image gave.
struct Found {
    file: PathBuf,
    size: (u32, u32),
    view: Option<BoardView>,
    error: Option<String>,
}

fn find_boards(finder: &mut BoardFinder, images: &[PathBuf], label: &str) -> Vec<Found> {
    let bar = indicatif::ProgressBar::new(images.len() as u64);
    bar.set_style(
        indicatif::ProgressStyle::with_template("{prefix} {bar:30} {pos}/{len} images {msg}")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    bar.set_prefix(format!("finding boards ({label})"));
    let mut out = Vec::with_capacity(images.len());
    for file in images {
        let result: Result<(Image<u8>, Option<BoardView>)> = (|| {
            let img = visnav_image::io::load_gray_u8(file)
                .with_context(|| format!("reading {}", file.display()))?;
            let found = finder.find(&img.view())?;
            Ok((img, found.map(|f| f.view)))
        })();
        match result {
            Ok((img, view)) => out.push(Found {
                file: file.clone(),
                size: (img.width(), img.height()),
                view,
                error: None,
            }),
            Err(e) => {
                bar.suspend(|| eprintln!("warning: {e:#}; image skipped"));
                out.push(Found {
                    file: file.clone(),
                    size: (0, 0),
                    view: None,
                    error: Some(format!("{e:#}")),
                });
            }
        }
        bar.inc(1);
    }
    bar.finish_and_clear();
    out
}

/// The one image size of the images read; an error naming the first that differs.
fn common_size(found: &[&Found]) -> Result<(u32, u32)> {
    let mut size = None;
    for f in found.iter().filter(|f| f.error.is_none()) {
        match size {
            None => size = Some((f.size, &f.file)),
            Some((s, first)) if s != f.size => bail!(
                "{} is {}x{} but {} is {}x{}: calibrate one camera at one resolution",
                f.file.display(),
                f.size.0,
                f.size.1,
                first.display(),
                s.0,
                s.1
            ),
            Some(_) => {}
        }
    }
    size.map(|(s, _)| s).context("no image could be read")
}

fn image_json(f: &Found) -> Value {
    match (&f.error, &f.view) {
        (Some(e), _) => json!({"file": f.file, "error": e}),
        (None, Some(v)) => json!({"file": f.file, "found": true, "corners": v.len()}),
        (None, None) => json!({"file": f.file, "found": false}),
    }
}

fn rows3(m: &[f64; 9]) -> Value {
    json!([[m[0], m[1], m[2]], [m[3], m[4], m[5]], [m[6], m[7], m[8]]])
}

fn std_dev_json(std: &[f64; visnav_calib::model::NP], model: DistortionModel) -> Value {
    let mut map = serde_json::Map::new();
    for (i, name) in visnav_calib::model::parameter_names(model)
        .iter()
        .enumerate()
    {
        if *name == "skew" {
            continue;
        }
        map.insert((*name).to_owned(), json!(std[i]));
    }
    Value::Object(map)
}

fn write_lens(path: &Path, lens: &Lens) -> Result<()> {
    match lens {
        Lens::Standard(c) => visnav_io::write_camera(path, c),
        Lens::Fisheye(f) => visnav_io::write_fisheye_camera(path, f),
    }
    .with_context(|| format!("writing {}", path.display()))
}

/// A calibration file of either model (a fisheye file says so).
fn read_lens(path: &Path) -> Result<Lens> {
    match visnav_io::read_camera(path) {
        Ok(c) => Ok(Lens::Standard(c)),
        Err(e) if e.to_string().contains("fisheye calibration") => {
            Ok(Lens::Fisheye(visnav_io::read_fisheye_camera(path)?))
        }
        Err(e) => Err(e.into()),
    }
}

fn side_path(out: &Path, suffix: &str) -> PathBuf {
    let stem = out
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "calibration".to_owned());
    out.with_file_name(format!("{stem}.{suffix}"))
}

/// A colour ramp (dark blue, green, yellow, white) for `t` in [0, 1].
fn ramp(t: f64) -> [u8; 3] {
    let t = t.clamp(0.0, 1.0);
    let stops = [
        [20.0, 20.0, 90.0],
        [30.0, 150.0, 110.0],
        [240.0, 220.0, 50.0],
        [255.0, 255.0, 255.0],
    ];
    let x = t * 3.0;
    let i = (x.floor() as usize).min(2);
    let f = x - i as f64;
    let c = |k: usize| (stops[i][k] * (1.0 - f) + stops[i + 1][k] * f).round() as u8;
    [c(0), c(1), c(2)]
}

/// Writes a `columns x rows` field of values as a PNG of the image's size (cells as blocks),
/// `max` mapped to the top of the ramp.
fn write_field_png(
    path: &Path,
    size: (u32, u32),
    columns: usize,
    rows: usize,
    values: &[f64],
    max: f64,
) -> Result<()> {
    let (w, h) = size;
    let mut data = vec![0u8; w as usize * h as usize * 3];
    for y in 0..h as usize {
        let r = (y * rows / h as usize).min(rows - 1);
        for x in 0..w as usize {
            let c = (x * columns / w as usize).min(columns - 1);
            let v = values.get(r * columns + c).copied().unwrap_or(0.0);
            let rgb = ramp(if max > 0.0 { v / max } else { 0.0 });
            data[(y * w as usize + x) * 3..][..3].copy_from_slice(&rgb);
        }
    }
    let img = Image::from_vec(w, h, 3, data)?;
    visnav_image::io::save_u8(path, &img.view())
        .with_context(|| format!("writing {}", path.display()))
}

/// Coverage and uncertainty maps next to `out`; returns their paths and the figures.
fn write_maps(
    out: &Path,
    cal: &MonoCalibration,
    coverage: &Coverage,
    size: (u32, u32),
) -> Result<Value> {
    let cov_path = side_path(out, "coverage.png");
    let counts: Vec<f64> = coverage.counts.iter().map(|&n| f64::from(n)).collect();
    let max = counts.iter().copied().fold(0.0, f64::max);
    write_field_png(
        &cov_path,
        size,
        coverage.columns,
        coverage.rows,
        &counts,
        max,
    )?;
    let (uc, ur) = (32, 24);
    let grid = cal.uncertainty.stdev_grid(uc, ur, None)?;
    let unc_path = side_path(out, "uncertainty.png");
    // Saturate at 1 px: beyond that the model is not to be trusted anyway.
    write_field_png(&unc_path, size, uc, ur, &grid, 1.0)?;
    let centre = cal.uncertainty.projection_stdev_px(
        &nalgebra::Point2::new(f64::from(size.0) / 2.0, f64::from(size.1) / 2.0),
        None,
    )?;
    let worst = grid.iter().copied().fold(0.0, f64::max);
    Ok(json!({
        "coverage_map": cov_path,
        "uncertainty_map": unc_path,
        "uncertainty_px": {"centre": centre, "max_over_image": worst, "at": "infinity, worst direction (mrcal)"},
    }))
}

fn mono_json(
    cal: &MonoCalibration,
    found: &[Found],
    spec: &BoardSpec,
    coverage: &Coverage,
    model: DistortionModel,
) -> Value {
    let k = cal.camera.intrinsics().to_matrix_rows();
    let (w, h) = cal.camera.size();
    json!({
        "rms_px": cal.rms_px,
        "camera_matrix": rows3(&k),
        "distortion_coefficients": cal.camera.distortion_opencv(),
        "distortion_model": if model == DistortionModel::Fisheye { "fisheye" } else { "opencv" },
        "image_size": [w, h],
        "per_view_rms_px": cal.per_view_rms_px,
        "std_dev": std_dev_json(&cal.std_dev, model),
        "views_used": cal.views_used.iter().map(|&i| &found[i].file).collect::<Vec<_>>(),
        "board": spec.to_spec(),
        "square_m": spec.square_m(),
        "corners_used": cal.corners_used,
        "rejected_corners": cal.rejected_corners.iter().map(|c| json!({"file": found[c.view].file, "id": c.id, "error_px": c.error_px})).collect::<Vec<_>>(),
        "rejected_views": cal.rejected_views.iter().map(|v| json!({"file": found[v.view].file, "information_nats": v.information_nats})).collect::<Vec<_>>(),
        "coverage": {
            "covered_fraction": coverage.covered_fraction,
            "image_corners_reached": coverage.image_corners_reached,
            "max_tilt_deg": coverage.max_tilt_deg,
        },
        "warnings": coverage.warnings,
    })
}

/// Views with a board, and the index of each in `found`.
fn usable(found: &[Found]) -> (Vec<BoardView>, Vec<usize>) {
    let mut views = Vec::new();
    let mut index = Vec::new();
    for (i, f) in found.iter().enumerate() {
        if let Some(v) = &f.view {
            views.push(v.clone());
            index.push(i);
        }
    }
    (views, index)
}

/// Re-indexes a calibration's per-view lists from usable views to all images.
fn reindex(cal: &mut MonoCalibration, index: &[usize], total: usize) {
    let mut rms = vec![None; total];
    let mut poses = vec![None; total];
    for (k, &i) in index.iter().enumerate() {
        rms[i] = cal.per_view_rms_px[k];
        poses[i] = cal.poses[k];
    }
    cal.per_view_rms_px = rms;
    cal.poses = poses;
    for v in &mut cal.views_used {
        *v = index[*v];
    }
    for c in &mut cal.rejected_corners {
        c.view = index[c.view];
    }
    for v in &mut cal.rejected_views {
        v.view = index[v.view];
    }
}

fn all_views(found: &[Found]) -> Vec<BoardView> {
    found
        .iter()
        .map(|f| f.view.clone().unwrap_or_default())
        .collect()
}

fn warn_all(warnings: &[String]) {
    for w in warnings {
        eprintln!("warning: {w}");
    }
}

fn mono(common: &Common, images: &[PathBuf]) -> Result<()> {
    let spec = BoardSpec::parse(&common.board)?;
    let mut finder = BoardFinder::new(&spec)?;
    let t0 = Instant::now();
    let found = find_boards(&mut finder, images, "mono");
    let t_find = t0.elapsed().as_secs_f64();
    let size = common_size(&found.iter().collect::<Vec<_>>())?;
    let (views, index) = usable(&found);
    eprintln!(
        "board {} found in {} of {} images ({:.2} s); square {} m",
        spec.to_spec(),
        views.len(),
        images.len(),
        t_find,
        spec.square_m()
    );
    let options = MonoOptions {
        camera: common.camera_options(),
        outliers: common.outliers(),
        ..MonoOptions::default()
    };
    let t1 = Instant::now();
    let mut cal = calibrate_mono(&views, size, &options).context("calibrating")?;
    let t_cal = t1.elapsed().as_secs_f64();
    reindex(&mut cal, &index, found.len());
    write_lens(&common.out, &cal.camera)?;
    let coverage = Coverage::new(&all_views(&found), &cal.poses, size);
    warn_all(&coverage.warnings);
    let maps = write_maps(&common.out, &cal, &coverage, size)?;
    eprintln!(
        "rms {:.4} px over {} corners of {} views; wrote {}",
        cal.rms_px,
        cal.corners_used,
        cal.views_used.len(),
        common.out.display()
    );
    if common.json {
        let mut report = mono_json(&cal, &found, &spec, &coverage, options.camera.distortion);
        report["images"] = Value::Array(found.iter().map(image_json).collect());
        report["files"] = json!({"calibration": common.out, "maps": maps});
        report["seconds"] = json!({"find_boards": t_find, "calibrate": t_cal});
        println!("{}", serde_json::to_string_pretty(&report)?);
    }
    Ok(())
}

fn stereo(common: &Common, left: &[PathBuf], right: &[PathBuf], fix_intrinsic: bool) -> Result<()> {
    if left.len() != right.len() {
        bail!(
            "{} left and {} right images: --left and --right must pair up in order",
            left.len(),
            right.len()
        );
    }
    let spec = BoardSpec::parse(&common.board)?;
    let mut finder = BoardFinder::new(&spec)?;
    let t0 = Instant::now();
    let fl = find_boards(&mut finder, left, "left");
    let fr = find_boards(&mut finder, right, "right");
    let t_find = t0.elapsed().as_secs_f64();
    let size = common_size(&fl.iter().chain(&fr).collect::<Vec<_>>())?;
    // Pairs with the board in both images.
    let pairs: Vec<usize> = (0..left.len())
        .filter(|&i| fl[i].view.is_some() && fr[i].view.is_some())
        .collect();
    eprintln!(
        "board {} found in both images of {} of {} pairs ({:.2} s); square {} m",
        spec.to_spec(),
        pairs.len(),
        left.len(),
        t_find,
        spec.square_m()
    );
    let lv: Vec<BoardView> = pairs.iter().filter_map(|&i| fl[i].view.clone()).collect();
    let rv: Vec<BoardView> = pairs.iter().filter_map(|&i| fr[i].view.clone()).collect();
    let options = StereoOptions {
        left: common.camera_options(),
        right: common.camera_options(),
        intrinsics: if fix_intrinsic {
            StereoIntrinsics::Fixed
        } else {
            StereoIntrinsics::Refine
        },
        outliers: common.outliers(),
        ..StereoOptions::default()
    };
    let t1 = Instant::now();
    let mut cal = calibrate_stereo(&lv, &rv, size, &options).context("calibrating the pair")?;
    let t_cal = t1.elapsed().as_secs_f64();
    match (cal.left, cal.right) {
        (Lens::Standard(l), Lens::Standard(r)) => {
            let file = visnav_io::StereoCalibration {
                image_size: Some(size),
                k1: l.intrinsics,
                d1: l.distortion,
                k2: r.intrinsics,
                d2: r.distortion,
                r: cal.r,
                t: cal.t,
                rectification: None,
            };
            visnav_io::write_stereo(&common.out, &file)
        }
        (Lens::Fisheye(l), Lens::Fisheye(r)) => visnav_io::write_fisheye_stereo(
            &common.out,
            &visnav_io::FisheyeStereo {
                left: l,
                right: r,
                r: cal.r,
                t: cal.t,
            },
        ),
        _ => bail!("the two cameras came back in different lens models"),
    }
    .with_context(|| format!("writing {}", common.out.display()))?;
    reindex(&mut cal.left_mono, &pairs, left.len());
    reindex(&mut cal.right_mono, &pairs, left.len());
    let cov_l = Coverage::new(&all_views(&fl), &cal.left_mono.poses, size);
    let cov_r = Coverage::new(&all_views(&fr), &cal.right_mono.poses, size);
    for (name, c) in [("left", &cov_l), ("right", &cov_r)] {
        for w in &c.warnings {
            eprintln!("warning: {name} camera: {w}");
        }
    }
    let maps_l = write_maps(
        &side_path(&common.out, "left.yml"),
        &cal.left_mono,
        &cov_l,
        size,
    )?;
    let maps_r = write_maps(
        &side_path(&common.out, "right.yml"),
        &cal.right_mono,
        &cov_r,
        size,
    )?;
    eprintln!(
        "rms {:.4} px; baseline {:.5} m; wrote {}",
        cal.rms_px,
        cal.t.norm(),
        common.out.display()
    );
    if common.json {
        let rt = cal.r.transpose();
        let r: Vec<f64> = rt.as_slice().to_vec();
        let mut per_view = vec![Value::Null; left.len()];
        for (k, &i) in pairs.iter().enumerate() {
            per_view[i] = json!(cal.per_view_rms_px[k]);
        }
        let report = json!({
            "rms_px": cal.rms_px,
            "K1": rows3(&cal.left.intrinsics().to_matrix_rows()),
            "D1": cal.left.distortion_opencv(),
            "K2": rows3(&cal.right.intrinsics().to_matrix_rows()),
            "D2": cal.right.distortion_opencv(),
            "R": [[r[0], r[1], r[2]], [r[3], r[4], r[5]], [r[6], r[7], r[8]]],
            "T": [cal.t.x, cal.t.y, cal.t.z],
            "baseline_m": cal.t.norm(),
            "E": rows3(&std::array::from_fn(|i| cal.e[(i / 3, i % 3)])),
            "F": rows3(&std::array::from_fn(|i| cal.f[(i / 3, i % 3)])),
            "per_view_rms_px": per_view,
            "std_dev": {
                "rvec": &cal.rig_std_dev[..3],
                "T_m": &cal.rig_std_dev[3..],
                "left": std_dev_json(&cal.left_std_dev, options.left.distortion),
                "right": std_dev_json(&cal.right_std_dev, options.right.distortion),
            },
            "intrinsics": if fix_intrinsic { "fixed at the mono calibrations" } else { "refined jointly" },
            "board": spec.to_spec(),
            "square_m": spec.square_m(),
            "image_size": [size.0, size.1],
            "pairs_used": cal.views_used.iter().map(|&k| &fl[pairs[k]].file).collect::<Vec<_>>(),
            "left": mono_json(&cal.left_mono, &fl, &spec, &cov_l, options.left.distortion),
            "right": mono_json(&cal.right_mono, &fr, &spec, &cov_r, options.right.distortion),
            "images": fl.iter().chain(&fr).map(image_json).collect::<Vec<_>>(),
            "files": {"calibration": common.out, "left_maps": maps_l, "right_maps": maps_r},
            "seconds": {"find_boards": t_find, "calibrate": t_cal},
        });
        println!("{}", serde_json::to_string_pretty(&report)?);
    }
    Ok(())
}

/// Projection difference of two models of one camera over a grid
/// ([`visnav_calib::projection_difference`]).
fn diff(a: &Path, b: &Path, as_json: bool, no_rotation: bool) -> Result<()> {
    let ca = read_lens(a).with_context(|| format!("reading {}", a.display()))?;
    let cb = read_lens(b).with_context(|| format!("reading {}", b.display()))?;
    let ((wa, ha), (wb, hb)) = (ca.size(), cb.size());
    if (wa, ha) != (wb, hb) {
        bail!(
            "{} is {wa}x{ha} and {} is {wb}x{hb}: not calibrations of one camera at one resolution",
            a.display(),
            b.display(),
        );
    }
    let alignment = if no_rotation {
        DiffAlignment::None
    } else {
        DiffAlignment::FitRotation
    };
    let d = visnav_calib::projection_difference(&ca, &cb, 32, 24, alignment)?;
    let (centre, median, max) = (d.centre_px, d.median_px, d.max_px);
    let map = side_path(a, "diff.png");
    write_field_png(
        &map,
        (wa, ha),
        d.columns,
        d.rows,
        &d.values_px,
        max.max(1e-9),
    )?;
    if as_json {
        println!(
            "{}",
            serde_json::to_string_pretty(&json!({
                "a": a, "b": b,
                "difference_px": {"centre": centre, "median": median, "max": max},
                "rotation_fitted_deg": if no_rotation { None } else { Some(d.rotation_deg) },
                "grid": {"columns": d.columns, "rows": d.rows, "values_px": d.values_px},
                "map": map,
            }))?
        );
    } else {
        println!(
            "projection difference: centre {centre:.3} px, median {median:.3} px, max {max:.3} px (map {})",
            map.display()
        );
    }
    Ok(())
}
