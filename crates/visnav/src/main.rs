//! `visnav`: vision-based navigation for robotic vehicles, from the command line.
//!
//! JSON results go to stdout, progress and logs to stderr (see `../shared/DESIGN.md`,
//! "Command-line contracts").

mod cmd;

use anyhow::Result;
use clap::{Parser, Subcommand};
use tracing_subscriber::layer::SubscriberExt as _;
use tracing_subscriber::util::SubscriberInitExt as _;
use tracing_subscriber::{EnvFilter, Layer as _};

/// Vision-based navigation for robotic vehicles: lander, dock, follow and approach missions.
#[derive(Debug, Parser)]
#[command(name = "visnav", version, about, long_about = None, propagate_version = true)]
struct Cli {
    /// More log output on stderr (-v info, -vv debug, -vvv trace). `RUST_LOG` overrides it.
    #[arg(short, long, action = clap::ArgAction::Count, global = true)]
    verbose: u8,

    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Run every mission that has landed on the built-in simulator and print its figures.
    Demo(cmd::demo::Args),
    /// Detect square fiducials (ArUco, AprilTag dictionaries) in images, with pose.
    Detect(cmd::detect::Args),
    /// Draw a fiducial marker (PNG identical to OpenCV's generateImageMarker, or SVG).
    Marker(cmd::marker::Args),
    /// Calibrate a camera or a stereo pair from images of a chessboard or ChArUco board
    /// (OpenCV-compatible YAML out), or compare two calibrations (`diff`).
    #[command(subcommand)]
    Calibrate(cmd::calibrate::Command),
    /// Read, check and convert camera calibration files (OpenCV YAML/XML, ROS camera_info).
    #[command(subcommand)]
    Camera(cmd::camera::Command),
    /// Stereo rectification (Bouguet, as cv2.stereoRectify) and rectified images.
    #[command(subcommand)]
    Stereo(cmd::stereo::Command),
    /// Localize a marker constellation from images (stereo LED line).
    #[command(subcommand)]
    Localize(cmd::localize::Command),
    /// The dock mission (AUDASS): `visnav dock fix` fixes three IR LEDs in images; `visnav
    /// dock` runs the paper's closed-loop experiments on the simulator and writes the plots.
    Dock(cmd::dock::Args),
    /// The follow mission (APPSTACLE): the paper's tables and a moving leader on the
    /// simulator, or the follower on frames or a camera (`--frames DIR --calib FILE`).
    Follow(cmd::follow::Args),
    /// The lander mission: the Micro-RoSA-2 experiment on the simulator.
    #[command(subcommand)]
    Lander(cmd::lander::Command),
    /// Run one of the missions' nodes (lander: ground, lander, rover; dock: dock-sensor,
    /// dock-control) as a process over Zenoh.
    Node(cmd::node::Args),
    /// The bus: `visnav bus credentials` makes a development credential set for the secured
    /// bus (Zenoh authentication and access control, a configuration file per role).
    #[command(subcommand)]
    Bus(cmd::bus::Command),
    /// Feed a node recording (MCAP) back through its node and check it sends the same.
    Replay(cmd::replay::Args),
    /// The simulator: render a scenario's camera images with exact ground truth.
    #[command(subcommand)]
    Sim(cmd::sim::Command),
    /// Track designated targets through a sequence (`DIR/sequence.json`): the approach
    /// mission's trackers (NCC with template magnification, Lucas-Kanade).
    Track(cmd::track::Args),
    /// Evaluate trackers on sequences with truth (`visnav eval track`).
    #[command(subcommand)]
    Eval(cmd::track::EvalCommand),
}

fn main() -> std::process::ExitCode {
    let cli = Cli::parse();
    init_logging(cli.verbose);
    match run(cli) {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(err) => {
            // Errors are reported once, here, with their whole context chain on one line,
            // each cause said once.
            eprintln!("error: {}", cmd::error_text(&err));
            std::process::ExitCode::from(cmd::EXIT_FAILURE)
        }
    }
}

fn run(cli: Cli) -> Result<()> {
    match cli.command {
        Command::Demo(args) => cmd::demo::run(&args),
        Command::Calibrate(command) => cmd::calibrate::run(command),
        Command::Camera(command) => cmd::camera::run(command),
        Command::Detect(args) => cmd::detect::run(&args),
        Command::Marker(args) => cmd::marker::run(&args),
        Command::Stereo(command) => cmd::stereo::run(command),
        Command::Sim(command) => cmd::sim::run(command),
        Command::Dock(args) => cmd::dock::run(&args),
        Command::Follow(args) => cmd::follow::run(&args),
        Command::Lander(command) => cmd::lander::run(command),
        Command::Localize(command) => cmd::localize::run(command),
        Command::Node(args) => cmd::node::run(&args),
        Command::Bus(command) => cmd::bus::run(command),
        Command::Replay(args) => cmd::replay::run(&args),
        Command::Track(args) => cmd::track::run(&args),
        Command::Eval(command) => cmd::track::run_eval(command),
    }
}

fn init_logging(verbose: u8) {
    // Zenoh's own warnings (its peer-mode caveats, e.g. about gossip being off on loopback
    // meshes) are not the user's business unless asked for: -vv shows them.
    let default = match verbose {
        0 => "warn,zenoh=error",
        1 => "info,zenoh=warn",
        2 => "debug",
        _ => "trace",
    };
    let filter = EnvFilter::try_from_default_env().unwrap_or_else(|_| EnvFilter::new(default));
    let log = tracing_subscriber::fmt::layer()
        .with_writer(std::io::stderr)
        .with_target(false)
        .with_filter(filter);
    let registry = tracing_subscriber::registry().with(log);
    // The secured bus's refusals are counted from Zenoh's access-control decisions, whatever
    // the log level (the counter's own filter enables only that target).
    #[cfg(feature = "zenoh")]
    let registry = registry.with(visnav_bus::security::RefusalCounter::layer());
    registry.init();
}
