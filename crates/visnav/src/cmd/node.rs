//! `visnav node NAME`: one of the lander mission's nodes as its own process, over Zenoh (or
//! alone, without the `zenoh` feature); the lander on the simulator, image sets or hardware.
//! The dock mission's two nodes (`dock-sensor` with the simulated chaser, `dock-control`) talk
//! over Zenoh's UDP unicast.

use anyhow::{Context, Result, bail};
use std::path::PathBuf;
use visnav_bus::node::{Node, Transport};
use visnav_bus::{Message, NodeId, NodeState};
use visnav_io::source::{OnOffSetFiles, SetsManifest};
use visnav_missions::lander::LanderLocalizer;
use visnav_missions::lander::nodes::lander::LanderNode;
use visnav_missions::lander::source::{FrameRecordingSource, LedStereoSource, RecordedLedFrames};
use visnav_missions::lander::topics;
use visnav_missions::lander::traverse::{self, TraverseScenario};

/// The rover's well-known loopback port; ground and lander use the next two.
#[cfg(feature = "zenoh")]
const WELL_KNOWN_PORT: u16 = 7450;

/// Which node.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Which {
    /// Ground control: plans the path around the known hazards over the lander's terrain map
    /// and sends it (repeated every second).
    Ground,
    /// The lander: marker board, on/off stereo sets, LED fixes of the rover at 2 Hz.
    Lander,
    /// The rover: path following on fused fixes and odometry, safe mode; with its simulated
    /// vehicle (wheels, encoders, gyro) in the same process.
    Rover,
    /// The dock mission's vision sensor, with the simulated chaser (its camera and jets) in
    /// the same process: three-LED fixes at 10 Hz. Its --listen/--connect ports are UDP.
    DockSensor,
    /// The dock mission's controller: PD loops, thruster mapping, PWM; jets off when the
    /// fixes stop. Its --listen/--connect ports are UDP.
    DockControl,
}

impl Which {
    /// The name of the node (and of its recording, `{name}.mcap`).
    pub fn name(self) -> &'static str {
        match self {
            Which::Ground => "ground",
            Which::Lander => "lander",
            Which::Rover => "rover",
            Which::DockSensor => "dock-sensor",
            Which::DockControl => "dock-control",
        }
    }
}

/// Arguments of `visnav node`.
#[derive(Debug, clap::Args)]
#[command(
    after_help = "The lander's images: the simulator when no source is given; \
    `--calib stereo.yml --sets sets.json` replays on/off image sets (the `visnav localize stereo` \
    manifest) and stops when they run out; `--calib stereo.yml --board /dev/ttyUSB0 --left \
    /dev/video0 --right /dev/video1` drives the marker board and two V4L2 cameras (feature `v4l`)."
)]
pub struct Args {
    /// The node to run.
    pub which: Which,
    /// The traverse scenario (JSON, `visnav_missions::lander::traverse::TraverseScenario`;
    /// default: the built-in one).
    #[arg(long)]
    pub scenario: Option<PathBuf>,
    /// Where the lander's images come from.
    #[command(flatten)]
    pub lander: LanderArgs,
    /// Print every message the process's nodes send as one JSON object per line on stdout.
    #[arg(long)]
    pub jsonl: bool,
    /// Listen on this loopback TCP port (with --connect: explicit endpoints on 127.0.0.1, no
    /// multicast). Without either, each node listens on its role's well-known loopback port
    /// (rover 7450, ground 7451, lander 7452) and connects to the others', so the nodes of one
    /// machine find each other with no configuration; Zenoh's multicast scouting adds peers on
    /// the LAN where multicast works.
    #[arg(long)]
    pub listen: Option<u16>,
    /// Connect to these loopback TCP ports.
    #[arg(long, value_delimiter = ',')]
    pub connect: Vec<u16>,
    /// Connect to a Zenoh router instead (several machines), e.g. tcp/10.0.0.1:7447.
    #[arg(long, conflicts_with_all = ["listen", "connect"])]
    pub router: Option<String>,
    /// Start from this Zenoh configuration file (JSON5): the role's file of a secured bus
    /// (`visnav bus credentials`), with its credentials and access control, or any Zenoh
    /// setting. --listen, --connect and --router still choose the endpoints.
    #[arg(long, value_name = "FILE")]
    pub zenoh_config: Option<PathBuf>,
    /// Record what each node of the process receives and sends to DIR/{node}.mcap.
    #[arg(long)]
    pub record: Option<PathBuf>,
    /// Stop after this many seconds (default: run until killed, or until the lander's image
    /// sets run out).
    #[arg(long)]
    pub duration: Option<f64>,
}

/// The lander's source and calibration (`visnav node lander`, `visnav replay lander.mcap`).
#[derive(Debug, Clone, Default, clap::Args)]
pub struct LanderArgs {
    /// Lander: the head's stereo calibration (OpenCV YAML/XML, `K1 D1 K2 D2 R T`, T in metres).
    #[arg(long)]
    pub calib: Option<PathBuf>,
    /// Lander: on/off image sets to localize the rover in (`{"frames": [{"left_on",
    /// "left_off", "right_on", "right_off"}]}`), one set per cycle; the node stops after the
    /// last.
    #[arg(long, conflicts_with_all = ["left", "right", "board"])]
    pub sets: Option<PathBuf>,
    /// Lander: the left camera (a V4L2 device such as /dev/video0).
    #[arg(long, requires_all = ["right", "board"])]
    pub left: Option<PathBuf>,
    /// Lander: the right camera.
    #[arg(long, requires_all = ["left", "board"])]
    pub right: Option<PathBuf>,
    /// Lander: the rover's marker board (a serial device such as /dev/ttyUSB0, 2400 8N1).
    #[arg(long, requires_all = ["left", "right"])]
    pub board: Option<PathBuf>,
    /// Lander: replay the camera frames of a recording made with --record-frames (MCAP).
    #[arg(long, conflicts_with_all = ["sets", "left", "right", "board"])]
    pub frames: Option<PathBuf>,
    /// Lander: record every stereo frame its source takes, with the LEDs lit, to this MCAP
    /// file (replay it with --frames).
    #[arg(long)]
    pub record_frames: Option<PathBuf>,
    /// Lander: the LED line, `line:LBM,LMF` in metres (default: the sets file's, else the
    /// Micro-RoSA-2 line 0.10,0.30).
    #[arg(long)]
    pub constellation: Option<String>,
}

/// Reads a scenario file, or the default.
pub fn scenario(path: Option<&std::path::Path>) -> Result<TraverseScenario> {
    match path {
        None => Ok(TraverseScenario::default()),
        Some(p) => {
            let text =
                std::fs::read_to_string(p).with_context(|| format!("reading {}", p.display()))?;
            serde_json::from_str(&text).with_context(|| format!("parsing {}", p.display()))
        }
    }
}

/// The lander node of `args`: its source (the simulator, image sets, or the marker board and
/// two cameras) and its calibration.
pub fn lander_node(args: &LanderArgs, scenario: &TraverseScenario) -> Result<LanderNode> {
    let (source, localizer) = lander_source(args, scenario)?;
    let source = match &args.record_frames {
        Some(path) => Box::new(FrameRecordingSource::new(source, path)?),
        None => source,
    };
    Ok(LanderNode::new(source, localizer))
}

/// The lander's source (the simulator, image sets, recorded frames, or the marker board and
/// two cameras) and its localizer.
fn lander_source(
    args: &LanderArgs,
    scenario: &TraverseScenario,
) -> Result<(Box<dyn LedStereoSource>, LanderLocalizer)> {
    use visnav_missions::lander::source::SetFiles;
    let calib = || {
        args.calib
            .as_deref()
            .context("a lander on images needs the head's calibration: --calib stereo.yml")
    };
    let line = || super::localize::constellation(args.constellation.as_deref(), None);
    match (
        &args.sets,
        &args.frames,
        &args.left,
        &args.right,
        &args.board,
    ) {
        (None, None, None, None, None) => {
            if args.calib.is_some() {
                bail!(
                    "--calib is for a lander on images (--sets, --frames, or --left --right \
                     --board)"
                );
            }
            let (source, localizer) = LanderNode::simulated_parts(scenario.seed)?;
            Ok((Box::new(source), localizer))
        }
        (Some(sets), None, None, None, None) => {
            let manifest =
                SetsManifest::read(sets).with_context(|| format!("reading {}", sets.display()))?;
            let line = super::localize::constellation(
                args.constellation.as_deref(),
                manifest.constellation.as_ref(),
            )?;
            let localizer = super::localize::localizer_for_sets(calib()?, &manifest, line)?;
            Ok((
                Box::new(SetFiles::new(OnOffSetFiles::new(manifest))),
                localizer,
            ))
        }
        (None, Some(frames), None, None, None) => {
            let source = RecordedLedFrames::open(frames)?;
            let size = source.image_size();
            let localizer = super::localize::localizer_for(calib()?, || Ok(size), line()?)?;
            Ok((Box::new(source), localizer))
        }
        (None, None, Some(left), Some(right), Some(board)) => {
            let (source, image_size) = hardware_source(left, right, board)?;
            let localizer =
                super::localize::localizer_for(calib()?, || Ok(Some(image_size)), line()?)?;
            Ok((source, localizer))
        }
        _ => bail!("give one of --sets, --frames, or --left, --right and --board together"),
    }
}

/// The marker board and two V4L2 cameras, and the image size they were opened at.
#[cfg(feature = "v4l")]
fn hardware_source(
    left: &std::path::Path,
    right: &std::path::Path,
    board: &std::path::Path,
) -> Result<(Box<dyn LedStereoSource>, (u32, u32))> {
    use visnav_io::markerboard::{MarkerBoard, MarkerBoardConfig};
    use visnav_io::source::{CameraConfig, StereoPairConfig, V4l2StereoPair};
    use visnav_missions::lander::source::BoardAndCameras;
    // The board first: a serial device that is not there is said before the cameras start.
    let board = MarkerBoard::open(MarkerBoardConfig::new(board.to_string_lossy()))
        .with_context(|| format!("opening the marker board {}", board.display()))?;
    let camera = CameraConfig::default();
    let cameras = V4l2StereoPair::open(left, right, camera, StereoPairConfig::default())
        .context("opening the cameras")?;
    Ok((
        Box::new(BoardAndCameras::new(board, Box::new(cameras))),
        (camera.width, camera.height),
    ))
}

#[cfg(not(feature = "v4l"))]
fn hardware_source(
    _left: &std::path::Path,
    _right: &std::path::Path,
    _board: &std::path::Path,
) -> Result<(Box<dyn LedStereoSource>, (u32, u32))> {
    bail!(
        "this visnav was built without V4L2 cameras; rebuild with \
         `cargo build --release -p visnav --features v4l`"
    )
}

/// The nodes of process `which`.
pub fn nodes(args: &Args, scenario: &TraverseScenario) -> Result<Vec<Box<dyn Node>>> {
    Ok(match args.which {
        Which::Ground => vec![Box::new(traverse::ground(&traverse::plan(scenario)?))],
        Which::Lander => vec![Box::new(lander_node(&args.lander, scenario)?)],
        Which::Rover => vec![
            Box::new(traverse::vehicle(scenario)?),
            Box::new(traverse::rover(scenario)?),
        ],
        Which::DockSensor => {
            use visnav_missions::dock::{Design, Experiment, RunConfig, simulated_chaser};
            let config = RunConfig {
                duration_s: args.duration.unwrap_or(3600.0).clamp(1.0, 86_400.0) + 1.0,
                seed: 7,
            };
            let (vehicle, sensor, _) =
                simulated_chaser(Experiment::XRegulation, Design::Ours, &config)?;
            vec![Box::new(vehicle), Box::new(sensor)]
        }
        Which::DockControl => {
            use visnav_missions::dock::nodes::DockControlNode;
            use visnav_missions::dock::{Design, Experiment, controller};
            vec![Box::new(DockControlNode::new(controller(
                Experiment::XRegulation,
                Design::Ours,
            )?))]
        }
    })
}

/// The transport of the process: Zenoh (feature `zenoh`) with the endpoints `args` give.
#[cfg(feature = "zenoh")]
fn transport(args: &Args, id: NodeId) -> Result<Option<Box<dyn Transport>>> {
    use visnav_bus::transport::{Bus, BusConfig, ZenohTransport};
    let dock = matches!(args.which, Which::DockSensor | Which::DockControl);
    let config = match (&args.router, args.listen, args.connect.is_empty()) {
        (Some(r), _, _) => BusConfig::client(r),
        // The dock's two computers talked over UDP (AUDASS): Zenoh's UDP unicast on loopback.
        (None, listen, _) if dock => {
            let udp = |p: u16| format!("udp/127.0.0.1:{p}");
            BusConfig {
                mode: "peer",
                listen: listen.map(udp).into_iter().collect(),
                connect: args.connect.iter().map(|p| udp(*p)).collect(),
                multicast_scouting: false,
                zenoh_config: None,
            }
        }
        (None, None, true) => {
            let port = |w: Which| match w {
                Which::Rover => WELL_KNOWN_PORT,
                Which::Ground => WELL_KNOWN_PORT + 1,
                Which::Lander => WELL_KNOWN_PORT + 2,
                Which::DockSensor => WELL_KNOWN_PORT + 3,
                Which::DockControl => WELL_KNOWN_PORT + 4,
            };
            let others: Vec<u16> = [Which::Rover, Which::Ground, Which::Lander]
                .into_iter()
                .filter(|w| *w != args.which)
                .map(port)
                .collect();
            BusConfig {
                multicast_scouting: true,
                ..BusConfig::loopback(port(args.which), &others)
            }
        }
        (None, listen, _) => BusConfig::loopback(listen.unwrap_or(0), &args.connect),
    };
    let config = match &args.zenoh_config {
        Some(file) => {
            if !file.is_file() {
                bail!("no Zenoh configuration file {}", file.display());
            }
            config.with_zenoh_config(file)
        }
        None => config,
    };
    let bus = Bus::open(&config, id).context("joining the bus")?;
    Ok(Some(Box::new(ZenohTransport::new(bus, 64))))
}

/// Without the `zenoh` feature a node runs alone: useful with `--jsonl` (a lander on image
/// sets), nothing else to talk to.
#[cfg(not(feature = "zenoh"))]
fn transport(args: &Args, _id: NodeId) -> Result<Option<Box<dyn Transport>>> {
    if args.router.is_some()
        || args.listen.is_some()
        || !args.connect.is_empty()
        || args.zenoh_config.is_some()
    {
        bail!(
            "this visnav was built without the Zenoh transport; rebuild with \
             `cargo build --release -p visnav --features zenoh`"
        );
    }
    if !args.jsonl {
        tracing::warn!(
            "built without the Zenoh transport: the node talks to no one (add --jsonl to see \
             what it sends, or rebuild with --features zenoh)"
        );
    }
    Ok(None)
}

/// One message as `--jsonl` prints it.
fn message_json(now_ns: u64, topic: &str, message: &Message) -> serde_json::Value {
    let body = match message {
        Message::PoseFix(f) => serde_json::json!({
            "position_m": f.position_in_reference_m,
            "orientation": format!("{:?}", f.orientation),
            "residual_m": f.residual_m,
        }),
        Message::Health(h) => serde_json::json!({
            "state": format!("{:?}", h.state),
            "reason": format!("{:?}", h.reason),
            "packets_sent": h.packets_sent,
            "packets_received": h.packets_received,
            "packets_rejected": h.packets_rejected,
            "packets_unauthorized": h.packets_unauthorized,
            "detail": h.detail,
        }),
        Message::Odometry(o) => serde_json::json!({
            "position_in_odometry_m": o.position_in_odometry_m,
            "yaw_in_odometry": o.yaw_in_odometry,
            "distance_m": o.distance_m,
        }),
        Message::ActuatorCommand(c) => serde_json::json!({
            "issued_ns": c.issued_ns,
            "expires_ns": c.expires_ns,
            "actuation": match c.actuation {
                visnav_bus::Actuation::Stop => "stop",
                visnav_bus::Actuation::Drive { .. } => "drive",
                visnav_bus::Actuation::Jets { .. } => "jets",
                visnav_bus::Actuation::Mast { .. } => "mast",
            },
            "debug": format!("{:?}", c.actuation),
        }),
        other => serde_json::json!({ "debug": format!("{other:?}") }),
    };
    serde_json::json!({
        "time_ns": now_ns,
        "topic": topic,
        "kind": message.kind().name(),
        "message": body,
    })
}

/// Runs `visnav node`.
pub fn run(args: &Args) -> Result<()> {
    use std::sync::atomic::{AtomicBool, Ordering};
    use visnav_bus::node::{Clock, Runtime, SystemClock};
    let scenario = scenario(args.scenario.as_deref())?;
    let nodes = nodes(args, &scenario)?;
    let id = nodes.last().map_or(NodeId(0), |n| n.id());
    let mut runtime = match transport(args, id)? {
        Some(t) => Runtime::with_transport(t),
        None => Runtime::new(),
    };
    if let Some(dir) = &args.record {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    }
    for node in nodes {
        let recorder = match &args.record {
            Some(dir) => Some(traverse::recorder(dir, node.name(), node.id())?),
            None => None,
        };
        runtime.add(node, recorder)?;
    }
    let clock = SystemClock;
    let end = args
        .duration
        .map(|s| clock.now_ns() + (s.max(0.0) * 1e9) as u64);
    tracing::info!("{}: running", args.which.name());
    let stop = AtomicBool::new(false);
    let stats = runtime.run_realtime(&clock, end, &stop, |now_ns, topic, message| {
        if args.jsonl {
            println!("{}", message_json(now_ns, topic, message));
        }
        // A lander on image sets is done when they run out.
        if let Message::Health(h) = message
            && topic == topics::LANDER_HEALTH
            && h.state == NodeState::Stopping
        {
            stop.store(true, Ordering::Relaxed);
        }
    })?;
    // The counters, as one JSON line on stdout (DESIGN.md: results on stdout).
    println!(
        "{}",
        serde_json::json!({
            "node": args.which.name(),
            "inputs": stats.inputs,
            "sent": stats.sent,
            "received": stats.received,
            "rejected": stats.rejected,
            "refused": stats.refused,
            "missed": stats.missed,
            "unauthorized": stats.unauthorized,
            "node_errors": stats.node_errors,
            "record_errors": stats.record_errors,
            "transport_errors": stats.transport_errors,
        })
    );
    Ok(())
}
