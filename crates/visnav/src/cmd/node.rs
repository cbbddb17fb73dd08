//! `visnav node NAME`: one of the lander mission's nodes as its own process, over Zenoh.

#[cfg(not(feature = "zenoh"))]
use anyhow::bail;
use anyhow::{Context, Result};
use std::path::PathBuf;
#[cfg(feature = "zenoh")]
use visnav_missions::lander::traverse;
use visnav_missions::lander::traverse::TraverseScenario;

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
}

#[cfg(feature = "zenoh")]
impl Which {
    /// The name of the node (and of its recording, `{name}.mcap`).
    pub fn name(self) -> &'static str {
        match self {
            Which::Ground => "ground",
            Which::Lander => "lander",
            Which::Rover => "rover",
        }
    }
}

/// Arguments of `visnav node`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The node to run.
    pub which: Which,
    /// The traverse scenario (JSON, `missions::traverse::TraverseScenario`; default: the
    /// built-in one).
    #[arg(long)]
    pub scenario: Option<PathBuf>,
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
    /// Record what each node of the process receives and sends to DIR/{node}.mcap.
    #[arg(long)]
    pub record: Option<PathBuf>,
    /// Stop after this many seconds (default: run until killed).
    #[arg(long)]
    pub duration: Option<f64>,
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

/// The nodes of process `which`.
#[cfg(feature = "zenoh")]
pub fn nodes(
    which: Which,
    scenario: &TraverseScenario,
) -> Result<Vec<Box<dyn visnav_bus::node::Node>>> {
    Ok(match which {
        Which::Ground => vec![Box::new(traverse::ground(&traverse::plan(scenario)?))],
        Which::Lander => vec![Box::new(traverse::lander(scenario)?)],
        Which::Rover => vec![
            Box::new(traverse::vehicle(scenario)?),
            Box::new(traverse::rover(scenario)?),
        ],
    })
}

#[cfg(not(feature = "zenoh"))]
pub fn run(_args: &Args) -> Result<()> {
    bail!(
        "this visnav was built without the Zenoh transport; rebuild with \
         `cargo build --release -p visnav --features zenoh`"
    )
}

#[cfg(feature = "zenoh")]
pub fn run(args: &Args) -> Result<()> {
    use std::sync::atomic::AtomicBool;
    use visnav_bus::node::{Clock, Runtime, SystemClock};
    use visnav_bus::transport::{Bus, BusConfig, ZenohTransport};
    let scenario = scenario(args.scenario.as_deref())?;
    let nodes = nodes(args.which, &scenario)?;
    let config = match (&args.router, args.listen, args.connect.is_empty()) {
        (Some(r), _, _) => BusConfig::client(r),
        (None, None, true) => {
            let port = |w: Which| match w {
                Which::Rover => WELL_KNOWN_PORT,
                Which::Ground => WELL_KNOWN_PORT + 1,
                Which::Lander => WELL_KNOWN_PORT + 2,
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
    let id = nodes.last().map_or(visnav_bus::NodeId(0), |n| n.id());
    let bus = Bus::open(&config, id).context("joining the bus")?;
    let mut runtime = Runtime::with_transport(Box::new(ZenohTransport::new(bus, 64)));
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
    let stats = runtime.run_realtime(&clock, end, &AtomicBool::new(false), |_, _, _| {})?;
    // The counters, as one JSON line on stdout (DESIGN.md: results on stdout).
    println!(
        "{}",
        serde_json::json!({
            "node": args.which.name(),
            "inputs": stats.inputs,
            "sent": stats.sent,
            "received": stats.received,
            "rejected": stats.rejected,
            "missed": stats.missed,
            "node_errors": stats.node_errors,
            "record_errors": stats.record_errors,
            "transport_errors": stats.transport_errors,
        })
    );
    Ok(())
}
