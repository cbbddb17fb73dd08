//! `visnav dock`: the dock mission (AUDASS). `visnav dock fix` fixes the target's three IR
//! LEDs in images (DESIGN.md's contract); `visnav dock` alone runs the paper's two closed-loop
//! experiments on the simulator with the paper's controller and ours, prints the figures and
//! can write the plots.

use anyhow::{Context, Result, bail};
use serde_json::{Map, Value, json};
use std::path::{Path, PathBuf};
use visnav_missions::common::plot::{Series, line_plot};
use visnav_missions::dock::{
    Design, DockReport, DockSensor, Experiment, RunConfig, RunResult, dock_detector_config,
};
use visnav_pose::three_led::{ThreeLedConfig, ThreeLedTarget};

/// Arguments of `visnav dock`.
#[derive(Debug, clap::Args)]
#[command(args_conflicts_with_subcommands = true)]
pub struct Args {
    #[command(subcommand)]
    command: Option<Command>,
    #[command(flatten)]
    run: RunArgs,
}

/// Subcommands of `visnav dock`.
#[derive(Debug, clap::Subcommand)]
pub enum Command {
    /// The target's pose from its three IR LEDs in each image: one JSON line per image,
    /// `{"file", "t_m", "yaw_rad", "leds_px"}` or `{"file", "error"}`.
    Fix(FixArgs),
}

/// Arguments of `visnav dock fix`.
#[derive(Debug, clap::Args)]
pub struct FixArgs {
    /// Camera calibration (OpenCV YAML/XML or ROS camera_info).
    #[arg(long)]
    camera: PathBuf,
    /// The LED layout `A,B` in metres: L1 = (0,-A,0), L2 = (0,0,-B), L3 = (0,A,0).
    #[arg(long, value_name = "A,B")]
    leds: String,
    /// The lowest grey level an LED pixel may have (the detector's threshold floor; it picks
    /// the threshold from each image's histogram above it). Default 24.
    #[arg(long)]
    threshold: Option<u8>,
    /// JSON lines (the only output format; accepted for scripts).
    #[arg(long)]
    jsonl: bool,
    /// IR images.
    #[arg(required = true)]
    images: Vec<PathBuf>,
}

/// Arguments of `visnav dock` (the experiments).
#[derive(Debug, clap::Args)]
pub struct RunArgs {
    /// Length of each run, simulated seconds.
    #[arg(long, default_value_t = 30.0)]
    duration: f64,
    /// Noise seed.
    #[arg(long, default_value_t = 7)]
    seed: u64,
    /// Print the figures as one JSON object.
    #[arg(long)]
    json: bool,
    /// Write the plots (position and jet activity of each experiment, SVG) and dock.json here.
    #[arg(long, value_name = "DIR")]
    report: Option<PathBuf>,
}

/// Runs `visnav dock`.
pub fn run(args: &Args) -> Result<()> {
    match &args.command {
        Some(Command::Fix(fix)) => run_fix(fix),
        None => run_experiments(&args.run),
    }
}

fn parse_leds(spec: &str) -> Result<ThreeLedTarget> {
    let parts: Vec<&str> = spec.split(',').collect();
    let [a, b] = parts.as_slice() else {
        bail!("--leds takes A,B (two lengths in metres), not {spec:?}");
    };
    let a: f64 = a
        .trim()
        .parse()
        .with_context(|| format!("--leds: A = {a:?} is not a number"))?;
    let b: f64 = b
        .trim()
        .parse()
        .with_context(|| format!("--leds: B = {b:?} is not a number"))?;
    ThreeLedTarget::new(a, b).context("--leds")
}

fn run_fix(args: &FixArgs) -> Result<()> {
    let target = parse_leds(&args.leds)?;
    let mut detector = dock_detector_config();
    if let Some(t) = args.threshold {
        if t == 0 {
            bail!("--threshold must be 1..=255");
        }
        detector.min_threshold = t;
    }
    let mut sensor: Option<DockSensor> = None;
    let (mut failed, mut first_failure) = (0usize, None);
    for path in &args.images {
        let file = path.display().to_string();
        // A bad image is reported in its line and the next one goes on; the run then exits
        // with EXIT_FAILURE, as every batch command does.
        let line = match fix_one(path, &args.camera, &target, detector, &mut sensor) {
            Ok(v) => v,
            Err(e) => {
                failed += 1;
                let text = super::error_text(&e);
                first_failure.get_or_insert_with(|| text.clone());
                json!({"file": file, "error": text})
            }
        };
        println!("{}", serde_json::to_string(&line)?);
    }
    if let Some(first) = first_failure {
        bail!(
            "{failed} of {} images failed (each has an \"error\" line on stdout); the first: \
             {first}",
            args.images.len()
        );
    }
    Ok(())
}

fn fix_one(
    path: &Path,
    camera_path: &Path,
    target: &ThreeLedTarget,
    detector: visnav_detect::led::Config,
    sensor: &mut Option<DockSensor>,
) -> Result<Value> {
    let image = visnav_image::load_gray_u8(path)
        .with_context(|| format!("reading image {}", path.display()))?;
    if sensor.is_none() {
        // A calibration without an image size takes the first image's.
        let camera = visnav_io::read_camera(camera_path)
            .or_else(|_| visnav_io::read_camera_with_fallback_size(camera_path, image.size()))
            .with_context(|| format!("reading camera {}", camera_path.display()))?;
        *sensor = Some(DockSensor::new(
            camera,
            *target,
            detector,
            ThreeLedConfig::default(),
        )?);
    }
    let Some(s) = sensor.as_mut() else {
        bail!("no sensor");
    };
    let (w, h) = (s.camera().width, s.camera().height);
    if image.size() != (w, h) {
        bail!(
            "image is {}x{}, the camera {w}x{h}",
            image.size().0,
            image.size().1
        );
    }
    let fix = s.fix(&image.view())?;
    let t = fix.fix.t_m;
    Ok(json!({
        "file": path.display().to_string(),
        "t_m": [t.x, t.y, t.z],
        "yaw_rad": fix.fix.yaw_rad,
        "leds_px": fix.leds_px,
        "rms_px": fix.fix.rms_px,
    }))
}

fn round(v: f64, digits: i32) -> f64 {
    let s = 10f64.powi(digits);
    (v * s).round() / s
}

/// The figures of both experiments, keyed for `visnav demo --json` (`missions.dock`).
pub fn figures(report: &DockReport) -> Map<String, Value> {
    let mut m = Map::new();
    for r in &report.runs {
        let axis = match r.experiment {
            Experiment::XRegulation => "x",
            Experiment::ZRegulation => "z",
        };
        let who = match r.design {
            Design::Ours => "",
            Design::Paper => "_paper_controller",
        };
        let f = &r.figures;
        m.insert(
            format!("{axis}_time_to_1cm_s{who}"),
            json!(f.time_to_1cm_s.map(|t| round(t, 2))),
        );
        m.insert(
            format!("{axis}_hold_error_mm{who}"),
            json!(round(f.hold_error_mm, 3)),
        );
        m.insert(
            format!("{axis}_propellant_valve_s{who}"),
            json!(round(f.propellant_valve_s, 2)),
        );
    }
    m
}

fn run_experiments(args: &RunArgs) -> Result<()> {
    let config = RunConfig {
        duration_s: args.duration,
        seed: args.seed,
    };
    if args.duration.is_nan() || args.duration < 12.0 {
        bail!("--duration must be at least 12 s (the hold is measured over the last 10 s)");
    }
    eprintln!(
        "dock: 2 experiments x 2 controllers, {} simulated s each",
        args.duration
    );
    let report = visnav_missions::dock::run_all(&config)?;
    if args.json {
        println!("{}", json!({ "dock": figures(&report) }));
    } else {
        print_table(&report);
    }
    if let Some(dir) = &args.report {
        let written = write_plots(dir, &report)?;
        for p in written {
            eprintln!("wrote {}", p.display());
        }
    }
    Ok(())
}

fn print_table(report: &DockReport) {
    println!(
        "{:<14} {:<18} {:>14} {:>16} {:>16}",
        "experiment", "controller", "to 1 cm (s)", "held (mm)", "propellant (s)"
    );
    for r in &report.runs {
        let f = &r.figures;
        println!(
            "{:<14} {:<18} {:>14} {:>16.3} {:>16.2}",
            r.experiment.name(),
            format!("{:?}", r.design),
            f.time_to_1cm_s
                .map_or_else(|| "never".to_owned(), |t| format!("{t:.1}")),
            f.hold_error_mm,
            f.propellant_valve_s
        );
    }
    println!("paper (AUDASS): about 10 s to 1 cm in x, 2 mm and 0.2 deg sensor accuracy at 5 Hz");
}

fn series(
    run: &RunResult,
    name: &str,
    f: impl Fn(&visnav_missions::dock::simulated::TraceSample) -> f64,
) -> Series {
    Series {
        name: name.to_owned(),
        points: run.trace.iter().map(|t| (t.time_s, f(t))).collect(),
    }
}

/// The position and jet-activity plots of both experiments: `(file name, SVG)`.
pub fn plots(report: &DockReport) -> Result<Vec<(String, String)>> {
    let mut out = Vec::new();
    for experiment in Experiment::ALL {
        let (Some(ours), Some(paper)) = (
            report.get(experiment, Design::Ours),
            report.get(experiment, Design::Paper),
        ) else {
            bail!("the report lacks a run of {}", experiment.name());
        };
        let (title, label, coord): (
            &str,
            &str,
            fn(&visnav_missions::dock::simulated::TraceSample) -> f64,
        ) = match experiment {
            Experiment::XRegulation => ("x regulation: lateral position", "x (m)", |t| t.state.x_m),
            Experiment::ZRegulation => (
                "z regulation: distance to the target",
                "distance (m)",
                |t| -t.state.z_m,
            ),
        };
        let position = line_plot(
            title,
            "time (s)",
            label,
            &[
                series(ours, "ours", coord),
                series(paper, "paper's controller", coord),
            ],
        );
        let jets =
            |t: &visnav_missions::dock::simulated::TraceSample| t.valves_on_s.iter().sum::<f64>();
        let activity = line_plot(
            &format!("{}: jet activity", experiment.name()),
            "time (s)",
            "valve-open time per 0.1 s period, all jets (s)",
            &[
                series(ours, "ours", jets),
                series(paper, "paper's controller", jets),
            ],
        );
        out.push((format!("dock_{}_position.svg", experiment.name()), position));
        out.push((format!("dock_{}_jets.svg", experiment.name()), activity));
    }
    Ok(out)
}

/// Writes [`plots`] and `dock.json` into `dir`.
pub fn write_plots(dir: &Path, report: &DockReport) -> Result<Vec<PathBuf>> {
    std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    let mut written = Vec::new();
    for (name, svg) in plots(report)? {
        let path = dir.join(name);
        std::fs::write(&path, svg).with_context(|| format!("writing {}", path.display()))?;
        written.push(path);
    }
    let path = dir.join("dock.json");
    std::fs::write(
        &path,
        serde_json::to_string_pretty(&json!({ "dock": figures(report) }))?,
    )
    .with_context(|| format!("writing {}", path.display()))?;
    written.push(path);
    Ok(written)
}
