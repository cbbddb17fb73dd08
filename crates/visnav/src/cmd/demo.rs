//! `visnav demo`: every mission that has landed, on the built-in simulator, next to the figures
//! its paper published.

use anyhow::Result;
use serde_json::{Map, Value, json};

/// Arguments of `visnav demo`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Print `{"missions": {...}}` as JSON on stdout instead of the table.
    #[arg(long)]
    json: bool,
}

/// A mission's row in the demo table.
struct MissionRow {
    name: &'static str,
    published: &'static str,
    /// Measured figures, or `None` while the mission has not landed.
    measured: Option<Map<String, Value>>,
}

fn lander() -> Result<Map<String, Value>> {
    let bar = indicatif::ProgressBar::new(8);
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "lander: paper experiment [{bar:30}] {pos}/{len} placements",
        )
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    let e = visnav::missions::lander::evaluate(10, 1, false, false, |done, _| {
        bar.set_position(done as u64)
    })?;
    bar.finish_and_clear();
    let mut m = Map::new();
    m.insert(
        "precision_mm_at_7_5m".into(),
        json!(round2(e.precision_mm_at_7_5m)),
    );
    m.insert(
        "segment_inaccuracy_mm".into(),
        json!(round2(e.segment_inaccuracy_mm)),
    );
    m.insert(
        "max_position_error_mm".into(),
        json!(round2(e.max_accuracy_mm)),
    );
    m.insert("failed_fixes".into(), json!(e.failed_fixes));
    m.insert(
        "fixes".into(),
        json!(e.cycles * e.placements.len() - e.failed_fixes),
    );
    m.insert("fixes_per_s".into(), json!(e.fixes_per_s.round()));
    Ok(m)
}

/// The lander mission as nodes: ground plans, lander fixes, rover drives, in one process.
fn traverse(record: Option<&std::path::Path>) -> Result<Map<String, Value>> {
    use visnav::missions::traverse::{RecordTo, TraverseScenario, run_in_process};
    let scenario = TraverseScenario::default();
    let bar = indicatif::ProgressBar::new(scenario.duration_s as u64);
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "lander: traverse as nodes [{bar:30}] {pos}/{len} simulated s",
        )
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    let record = RecordTo {
        dir: record.map(|p| p.to_path_buf()),
    };
    let (r, _) = run_in_process(&scenario, &record, |t| bar.set_position(t as u64))?;
    bar.finish_and_clear();
    Ok(traverse_figures(&r))
}

fn traverse_figures(r: &visnav::missions::traverse::TraverseResult) -> Map<String, Value> {
    let mut m = Map::new();
    m.insert("arrived".into(), json!(r.arrived));
    m.insert(
        "final_distance_to_goal_m".into(),
        json!(round3(r.final_distance_to_goal_m)),
    );
    m.insert(
        "time_to_goal_s".into(),
        json!(r.time_to_goal_s.map(|t| round2(t))),
    );
    m.insert("fix_error_rms_mm".into(), json!(round2(r.fix_error_rms_mm)));
    m.insert(
        "min_hazard_clearance_m".into(),
        json!(round3(r.min_hazard_clearance_m)),
    );
    m.insert(
        "max_cross_track_m".into(),
        json!(round3(r.max_cross_track_m)),
    );
    m.insert("safe_mode_entries".into(), json!(r.safe_mode_entries));
    m.insert("traverse_fixes".into(), json!(r.fixes));
    m
}

fn round3(v: f64) -> f64 {
    (v * 1000.0).round() / 1000.0
}

fn round2(v: f64) -> f64 {
    (v * 100.0).round() / 100.0
}

fn missions() -> Result<Vec<MissionRow>> {
    Ok(vec![
        MissionRow {
            name: "lander",
            published: "4 cm accuracy, 2 cm precision at 7.5 m (Micro-RoSA-2)",
            measured: Some({
                let mut m = lander()?;
                m.extend(traverse(None)?);
                m
            }),
        },
        MissionRow {
            name: "dock",
            published: "2 mm, 0.2 deg at 5 Hz (AUDASS)",
            measured: None,
        },
        MissionRow {
            name: "follow",
            published: "under 4 cm and 3 deg (APPSTACLE rover follower)",
            measured: None,
        },
        MissionRow {
            name: "approach",
            published: "20/20 targets at 5 % steps, 19/20 at 25 % (MER VTT)",
            measured: None,
        },
    ])
}

/// Runs the demo.
pub fn run(args: &Args) -> Result<()> {
    let rows = missions()?;
    if args.json {
        let mut missions = Map::new();
        for row in &rows {
            if let Some(measured) = &row.measured {
                missions.insert(row.name.to_owned(), Value::Object(measured.clone()));
            }
        }
        println!("{}", json!({ "missions": missions }));
        return Ok(());
    }
    println!("{:<10} {:<64} published", "mission", "measured (simulator)");
    for row in &rows {
        let measured: Vec<String> = match &row.measured {
            Some(m) => m.iter().map(|(k, v)| format!("{k}={v}")).collect(),
            None => vec!["not landed yet".to_owned()],
        };
        // Two figures per line keeps the table readable in an 80-column terminal... almost.
        for (i, chunk) in measured.chunks(2).enumerate() {
            let (name, published) = if i == 0 {
                (row.name, row.published)
            } else {
                ("", "")
            };
            println!("{:<10} {:<64} {}", name, chunk.join(", "), published);
        }
    }
    Ok(())
}
