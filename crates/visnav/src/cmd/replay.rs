//! `visnav replay FILE`: feeds a node recording back through the node and checks that it sends
//! what it sent when it was recorded.

use anyhow::{Context, Result, bail};
use std::path::PathBuf;

/// Arguments of `visnav replay`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// A node recording (`visnav node --record DIR`, `visnav demo --record DIR`): DIR/{node}.mcap.
    pub file: PathBuf,
    /// Which node recorded it (default: the file's name, e.g. `rover` for rover.mcap).
    #[arg(long)]
    pub node: Option<String>,
    /// The scenario the node ran (JSON; default: the built-in one).
    #[arg(long)]
    pub scenario: Option<PathBuf>,
    /// The lander's source, as it ran (default: the simulator).
    #[command(flatten)]
    pub lander: super::node::LanderArgs,
}

/// Runs the replay; prints the report as JSON; fails when the outputs differ.
pub fn run(args: &Args) -> Result<()> {
    use visnav_bus::node::{Node, replay};
    use visnav_missions::lander::traverse;
    let name = match &args.node {
        Some(n) => n.clone(),
        None => args
            .file
            .file_stem()
            .and_then(|s| s.to_str())
            .unwrap_or_default()
            .to_owned(),
    };
    let scenario = super::node::scenario(args.scenario.as_deref())?;
    let mut node: Box<dyn Node> = match name.as_str() {
        "ground" => Box::new(traverse::ground(&traverse::plan(&scenario)?)),
        "lander" => Box::new(super::node::lander_node(&args.lander, &scenario)?),
        "rover" => Box::new(traverse::rover(&scenario)?),
        "vehicle" => Box::new(traverse::vehicle(&scenario)?),
        other => bail!("no node {other:?} (ground, lander, rover, vehicle); say which with --node"),
    };
    let recording = visnav_io::recording::read_recording(&args.file)
        .with_context(|| format!("reading {}", args.file.display()))?;
    let report = replay(&recording, node.as_mut())
        .with_context(|| format!("replaying {}", args.file.display()))?;
    println!(
        "{}",
        serde_json::json!({
            "file": args.file.display().to_string(),
            "node": name,
            "complete": report.complete,
            "inputs": report.inputs,
            "recorded_outputs": report.recorded_outputs,
            "replayed_outputs": report.replayed_outputs,
            "mismatches": report.mismatches,
            "identical": report.identical(),
            "first_mismatch": report.first_mismatch,
        })
    );
    if !report.identical() {
        bail!(
            "the replay differs from the recording: {}",
            report.first_mismatch.unwrap_or_default()
        );
    }
    Ok(())
}
