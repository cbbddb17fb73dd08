//! `visnav follow`: the follow mission (APPSTACLE rover follower).
//!
//! With no source it runs on the simulator: the paper's static tables (the leader 70 and
//! 100 cm ahead, turned -30..30 deg) and the moving-leader closed loop, with the figures on
//! stdout and, with `--report DIR`, the plot of both vehicles' paths. With `--frames DIR` or
//! `--camera DEV` and `--calib` it runs the follower on those frames and prints, per frame,
//! what it saw and the command it would give (one JSON line each).

use anyhow::{Context, Result, bail};
use serde_json::{Map, Value, json};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use visnav_control::follow::{DriveFeedback, StepFollowerConfig};
use visnav_io::source::{FrameSource, ImageFiles};
use visnav_missions::follow::experiment::{MovingRun, StaticTable, moving_leader, static_table};
use visnav_missions::follow::{
    Follower, FollowerConfig, LeaderSensor, LeaderSensorConfig, Telemetry,
};
use visnav_sim::scenario::{FollowScenario, Mission, Scenario};

/// Which drive logic.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum ControllerArg {
    /// Continuous pursuit of the leader's trail (ours).
    Pursuit,
    /// The paper's: observe, drive forward, rotate by the gyro.
    Steps,
}

/// How MAVLink drives the vehicle.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum DriveArg {
    /// SET_POSITION_TARGET_LOCAL_NED velocity and yaw rate, GUIDED mode.
    Velocity,
    /// MANUAL_CONTROL throttle and steering, MANUAL mode.
    Manual,
}

/// Arguments of `visnav follow`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Images of the follower's camera, in name order (needs --calib).
    #[arg(long, value_name = "DIR", conflicts_with = "camera")]
    frames: Option<PathBuf>,
    /// A V4L2 camera such as /dev/video0 (needs --calib and the `v4l` feature).
    #[arg(long, value_name = "DEV")]
    camera: Option<PathBuf>,
    /// The camera's OpenCV calibration (`camera_matrix`, `distortion_coefficients`).
    #[arg(long, value_name = "FILE")]
    calib: Option<PathBuf>,
    /// Drive an ArduPilot or PX4 rover over MAVLink (a connection string such as
    /// `udpout:127.0.0.1:14550`); the simulator's vehicle when absent.
    #[arg(long, value_name = "ADDRESS")]
    mavlink: Option<String>,
    /// How MAVLink drives: velocity and yaw-rate targets in GUIDED
    /// (SET_POSITION_TARGET_LOCAL_NED, body frame), or MANUAL_CONTROL throttle and steering in
    /// MANUAL (full scale 0.5 m/s and 2 rad/s).
    #[arg(long, value_enum, default_value_t = DriveArg::Velocity)]
    drive: DriveArg,
    /// The drive logic.
    #[arg(long, value_enum, default_value_t = ControllerArg::Pursuit)]
    controller: ControllerArg,
    /// The leader's marker id (DICT_6X6_250); the largest marker seen when absent.
    #[arg(long)]
    marker_id: Option<u32>,
    /// The marker's side, black border included, metres.
    #[arg(long, default_value_t = 0.07)]
    marker_length: f64,
    /// Frame rate of --frames, Hz (sets each frame's time).
    #[arg(long, default_value_t = 20.0)]
    fps: f64,
    /// A follow scenario (JSON) for the simulator; the built-in one when absent.
    #[arg(long, value_name = "FILE")]
    scenario: Option<PathBuf>,
    /// With --mavlink: how long to follow, seconds (then stop the vehicle).
    #[arg(long, default_value_t = 60.0)]
    duration: f64,
    /// Noise seed of the simulator.
    #[arg(long, default_value_t = 21)]
    seed: u64,
    /// Print the simulator's figures as one JSON object.
    #[arg(long)]
    json: bool,
    /// Write the plot of the leader's and the follower's paths (SVG) and follow.json here.
    #[arg(long, value_name = "DIR")]
    report: Option<PathBuf>,
}

/// Runs `visnav follow`.
pub fn run(args: &Args) -> Result<()> {
    if let Some(address) = &args.mavlink {
        return run_mavlink(args, address);
    }
    if args.frames.is_some() || args.camera.is_some() {
        return run_frames(args);
    }
    let follow = scenario(args)?;
    let config = follower_config(args);
    eprintln!("follow: the paper's tables (10 placements), then the moving leader");
    let tables = paper_tables(&[-30.0, -15.0, 0.0, 15.0, 30.0])?;
    let run = moving_leader(follow, config, args.seed)?;
    let figures = figures(&tables, &run);
    if args.json {
        println!("{}", Value::Object(figures.clone()));
    } else {
        for (k, v) in &figures {
            println!("{k:<40} {v}");
        }
    }
    if let Some(dir) = &args.report {
        write_report(dir, &run, &figures)?;
        eprintln!("report: {}", dir.join("follow_paths.svg").display());
    }
    Ok(())
}

fn scenario(args: &Args) -> Result<FollowScenario> {
    Ok(match &args.scenario {
        Some(path) => {
            let text = std::fs::read_to_string(path)
                .with_context(|| format!("reading {}", path.display()))?;
            let s = Scenario::from_json(&text).with_context(|| format!("{}", path.display()))?;
            match s.mission {
                Mission::Follow(f) => f,
                _ => bail!("{} is not a follow scenario", path.display()),
            }
        }
        None => FollowScenario::default(),
    })
}

fn follower_config(args: &Args) -> FollowerConfig {
    match args.controller {
        ControllerArg::Pursuit => FollowerConfig::default(),
        ControllerArg::Steps => FollowerConfig::paper(),
    }
}

#[cfg(not(feature = "mavlink"))]
fn run_mavlink(_args: &Args, _address: &str) -> Result<()> {
    bail!(
        "--mavlink needs the `mavlink` feature: cargo build --release -p visnav --features mavlink"
    )
}

/// Drives a MAVLink rover: GUIDED, armed, then the follower's commands each frame, from
/// --frames/--camera or (with neither) from the simulator's camera rendered at the pose the
/// vehicle reports, behind the scenario's simulated leader. Stops the vehicle at the end and
/// when its heartbeat is lost.
#[cfg(feature = "mavlink")]
fn run_mavlink(args: &Args, address: &str) -> Result<()> {
    use std::time::Duration;
    use visnav_io::mavlink::{ArduRoverMode, DriveInterface, ManualControlConfig, MavlinkConfig};
    use visnav_missions::follow::FollowVehicle as _;
    use visnav_missions::follow::mavlink::{MavlinkVehicle, follow_through_mavlink};
    let (drive, mode) = match args.drive {
        DriveArg::Velocity => (DriveInterface::VelocityTarget, ArduRoverMode::Guided),
        DriveArg::Manual => (
            DriveInterface::ManualControl(ManualControlConfig::default()),
            ArduRoverMode::Manual,
        ),
    };
    let rover =
        visnav_io::mavlink::MavlinkRover::connect(address, MavlinkConfig::with_drive(drive)?)
            .with_context(|| format!("connecting to {address}"))?;
    let mut vehicle = MavlinkVehicle::new(rover);
    eprintln!("follow: waiting for the vehicle at {address}, then {mode:?} and arming");
    vehicle.arm_in(mode, Duration::from_secs(10))?;
    if !(args.duration.is_finite() && args.duration > 0.0) {
        bail!("--duration must be positive, got {}", args.duration);
    }
    let duration = Duration::from_secs_f64(args.duration);
    if args.frames.is_none() && args.camera.is_none() {
        let scenario = visnav_missions::follow::experiment::scenario_with(
            scenario(args)?,
            args.seed,
            args.duration + 1.0,
        )?;
        let mut sim = visnav_missions::follow::SimulatedFollow::new(&scenario)?;
        let sensor = LeaderSensor::new(*sim.camera(), LeaderSensorConfig::default())?;
        let mut follower = Follower::new(sensor, follower_config(args))?;
        let summary =
            follow_through_mavlink(&mut sim, &mut vehicle, &mut follower, duration, |_| {})?;
        println!(
            "{}",
            json!({"frames": summary.frames, "frames_seen": summary.frames_seen,
                   "vehicle_silent": summary.vehicle_silent, "silent_after_s": summary.silent_after_s})
        );
        return Ok(());
    }
    let mut follower = frames_follower(args)?;
    let mut source = open_source(args)?;
    let start = std::time::Instant::now();
    let mut index = 0usize;
    while start.elapsed() < duration {
        let Some(frame) = source.next_frame()? else {
            break;
        };
        let telemetry = vehicle.telemetry()?;
        let out = follower.on_frame(&frame.image.view(), telemetry.time_ns, &telemetry)?;
        println!("{}", frame_line(index, frame.time_ns, &out));
        if out.mode == visnav_missions::follow::FollowerMode::VehicleSilent {
            bail!("the vehicle's heartbeat stopped: stopped following");
        }
        vehicle.drive(out.command)?;
        index += 1;
    }
    vehicle.drive(visnav_control::follow::DriveCommand::STOP)?;
    Ok(())
}

/// The paper's tables at 70 and 100 cm over `angles_deg`: its logic (the drive on the
/// encoders) and ours (the camera and the ranger during the drive).
pub fn paper_tables(angles_deg: &[f64]) -> Result<[StaticTable; 2]> {
    let table = |feedback| {
        let steps = StepFollowerConfig {
            feedback,
            ..StepFollowerConfig::default()
        };
        static_table(&[0.7, 1.0], angles_deg, steps, 11)
    };
    Ok([
        table(DriveFeedback::Odometry)?,
        table(DriveFeedback::Camera)?,
    ])
}

fn round(v: f64, digits: i32) -> f64 {
    let s = 10f64.powi(digits);
    (v * s).round() / s
}

/// The figures the demo and `visnav follow` print, names with units.
pub fn figures(tables: &[StaticTable; 2], run: &MovingRun) -> Map<String, Value> {
    let [paper, ours] = tables;
    let f = &run.figures;
    // Name (units in the name), value in SI, scale to the unit, decimals.
    let rows = [
        (
            "initial_distance_error_max_cm",
            ours.max_initial_distance_error_m,
            100.0,
            3,
        ),
        (
            "initial_angle_error_max_deg",
            ours.max_initial_angle_error_deg,
            1.0,
            3,
        ),
        (
            "final_distance_error_max_cm",
            ours.max_final_distance_error_m,
            100.0,
            2,
        ),
        (
            "final_distance_error_max_cm_paper_logic",
            paper.max_final_distance_error_m,
            100.0,
            2,
        ),
        (
            "final_heading_error_max_deg",
            ours.max_final_heading_error_deg,
            1.0,
            3,
        ),
        (
            "stop_camera_error_max_cm",
            ours.max_final_camera_error_m,
            100.0,
            3,
        ),
        (
            "stop_ultrasonic_error_max_cm",
            ours.max_final_ultrasonic_error_m,
            100.0,
            2,
        ),
        ("following_error_rms_cm", f.path_error_rms_m, 100.0, 2),
        ("following_error_max_cm", f.path_error_max_m, 100.0, 2),
        ("distance_keeping_rms_cm", f.distance_error_rms_m, 100.0, 2),
    ];
    let mut m = Map::new();
    for (name, value, scale, digits) in rows {
        m.insert(name.to_owned(), json!(round(value * scale, digits)));
    }
    let mut put = |k: &str, v: Value| {
        m.insert(k.to_owned(), v);
    };
    put("min_gap_m", json!(round(f.min_gap_m, 3)));
    put("collisions", json!(u32::from(f.min_gap_m <= 0.0)));
    put(
        "marker_seen_frames",
        json!(format!("{}/{}", f.frames_seen, f.frames)),
    );
    m
}

/// The leader's and the follower's paths from above, equal axes.
pub fn paths_svg(run: &MovingRun) -> String {
    let (w, h, pad) = (640.0, 480.0, 40.0);
    let pts = |leader: bool| -> Vec<[f64; 2]> {
        run.trace
            .iter()
            .map(|s| {
                let p = if leader {
                    s.state.leader
                } else {
                    s.state.follower
                };
                [p.x_m, p.y_m]
            })
            .collect()
    };
    let (lead, foll) = (pts(true), pts(false));
    let all = lead.iter().chain(&foll);
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for p in all {
        x0 = x0.min(p[0]);
        x1 = x1.max(p[0]);
        y0 = y0.min(p[1]);
        y1 = y1.max(p[1]);
    }
    let scale = ((w - 2.0 * pad) / (x1 - x0).max(1e-3)).min((h - 2.0 * pad) / (y1 - y0).max(1e-3));
    let px = |p: &[f64; 2]| (pad + (p[0] - x0) * scale, h - pad - (p[1] - y0) * scale);
    let mut s = format!(
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" font-family="sans-serif" font-size="12"><rect width="{w}" height="{h}" fill="white"/><text x="{pad}" y="20">Follow: leader (blue) and follower (red) from above, {:.1} m across</text>"#,
        x1 - x0
    );
    for (points, colour) in [(&lead, "#1f77b4"), (&foll, "#d62728")] {
        let d: Vec<String> = points
            .iter()
            .map(|p| {
                let (x, y) = px(p);
                format!("{x:.1},{y:.1}")
            })
            .collect();
        let _ = write!(
            s,
            r#"<polyline fill="none" stroke="{colour}" stroke-width="2" points="{}"/>"#,
            d.join(" ")
        );
    }
    s.push_str("</svg>");
    s
}

fn write_report(dir: &Path, run: &MovingRun, figures: &Map<String, Value>) -> Result<()> {
    std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    let svg = dir.join("follow_paths.svg");
    std::fs::write(&svg, paths_svg(run)).with_context(|| format!("writing {}", svg.display()))?;
    let path = dir.join("follow.json");
    let body = json!({"figures": figures, "run": run.figures});
    std::fs::write(&path, serde_json::to_string_pretty(&body)?)
        .with_context(|| format!("writing {}", path.display()))?;
    Ok(())
}

fn open_source(args: &Args) -> Result<Box<dyn FrameSource>> {
    let period_ns = if args.fps.is_finite() && args.fps > 0.0 {
        (1e9 / args.fps).round() as u64
    } else {
        bail!("--fps must be positive, got {}", args.fps)
    };
    if let Some(dir) = &args.frames {
        let mut paths: Vec<PathBuf> = std::fs::read_dir(dir)
            .with_context(|| format!("reading {}", dir.display()))?
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| {
                p.extension().and_then(|e| e.to_str()).is_some_and(|e| {
                    matches!(
                        e.to_ascii_lowercase().as_str(),
                        "png" | "jpg" | "jpeg" | "pgm" | "bmp" | "tif" | "tiff"
                    )
                })
            })
            .collect();
        paths.sort();
        if paths.is_empty() {
            bail!(
                "{} holds no images (png, jpg, pgm, bmp, tif)",
                dir.display()
            );
        }
        return Ok(Box::new(ImageFiles::new(paths, period_ns)));
    }
    open_camera(args)
}

#[cfg(feature = "v4l")]
fn open_camera(args: &Args) -> Result<Box<dyn FrameSource>> {
    use visnav_io::source::{CameraConfig, V4l2Camera};
    let dev = args.camera.as_ref().context("no --camera given")?;
    let camera = V4l2Camera::open(dev, CameraConfig::default())
        .with_context(|| format!("opening {}", dev.display()))?;
    Ok(Box::new(camera))
}

#[cfg(not(feature = "v4l"))]
fn open_camera(_args: &Args) -> Result<Box<dyn FrameSource>> {
    bail!("--camera needs the `v4l` feature: cargo build --release -p visnav --features v4l")
}

fn frames_follower(args: &Args) -> Result<Follower> {
    let calib = args
        .calib
        .as_ref()
        .context("--frames and --camera need --calib calibration.yml")?;
    // Many calibration scripts save no image size: the PiCamera's 640x480 then (a frame of
    // another size is refused with both sizes named).
    let camera = visnav_io::read_camera_with_fallback_size(calib, (640, 480))
        .with_context(|| format!("reading {}", calib.display()))?;
    let sensor = LeaderSensor::new(
        camera,
        LeaderSensorConfig {
            marker_id: args.marker_id,
            marker_length_m: args.marker_length,
            ..LeaderSensorConfig::default()
        },
    )?;
    Follower::new(sensor, follower_config(args))
}

fn frame_line(index: usize, time_ns: u64, out: &visnav_missions::follow::FollowerStep) -> Value {
    let leader = out.fix.as_ref().map(|f| {
        let t = f.pose.best.camera_from_marker.translation.vector;
        json!({
            "id": f.marker_id,
            "corners": f.corners_px,
            "t_m": [t.x, t.y, t.z],
            "distance_m": f.distance_m,
            "rho_deg": f.rho_rad.to_degrees(),
            "euler_deg": f.euler_rad.map(f64::to_degrees),
            "ambiguous": f.pose.ambiguous,
        })
    });
    json!({
        "frame": index,
        "time_s": time_ns as f64 * 1e-9,
        "leader": leader,
        "mode": out.mode,
        "command": {"forward_m_s": out.command.forward_m_s, "yaw_rate_rad_s": out.command.yaw_rate_rad_s},
    })
}

fn run_frames(args: &Args) -> Result<()> {
    let mut follower = frames_follower(args)?;
    let mut source = open_source(args)?;
    let mut index = 0usize;
    let (mut failed, mut first_failure) = (0usize, None);
    while let Some(frame) = source.next_frame()? {
        // No vehicle: no gyro, no encoders, no ranger; the commands are what it would send.
        let telemetry = Telemetry {
            time_ns: frame.time_ns,
            alive: true,
            ..Telemetry::default()
        };
        // A frame that fails is reported in its line and the next one goes on; the run then
        // exits with EXIT_FAILURE, as every batch command does.
        let line = match follower.on_frame(&frame.image.view(), frame.time_ns, &telemetry) {
            Ok(out) => frame_line(index, frame.time_ns, &out),
            Err(e) => {
                failed += 1;
                let text = super::error_text(&e);
                first_failure.get_or_insert_with(|| text.clone());
                json!({"frame": index, "error": text})
            }
        };
        println!("{line}");
        index += 1;
    }
    if let Some(first) = first_failure {
        bail!(
            "{failed} of {index} frames failed (each has an \"error\" line on stdout); the \
             first: {first}"
        );
    }
    Ok(())
}
