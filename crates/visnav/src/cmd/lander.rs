//! `visnav lander`: the lander mission's experiment on the simulator.

use anyhow::{Context, Result};
use std::path::PathBuf;
use visnav_missions::common::plot::{Series, line_plot};
use visnav_missions::lander::{Calibration, Evaluation, ExperimentConfig, SensorNoise, evaluate};

/// Subcommands of `visnav lander`.
#[derive(Debug, clap::Subcommand)]
pub enum Command {
    /// The Micro-RoSA-2 paper's experiment in the simulator: 8 placements of the LED plate
    /// from 3 to 8 m, N cycles each, through the marker board on a pseudo-terminal, with a
    /// realistic calibration error. Prints the table (or JSON) and can write a plot.
    Evaluate {
        /// Measurement cycles per placement (the paper: 10).
        #[arg(long, default_value_t = 10)]
        cycles: usize,
        /// Seed of the noise and of the calibration error.
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Use the true calibration instead of one with a realistic error.
        #[arg(long)]
        perfect_calibration: bool,
        /// Render without sensor noise.
        #[arg(long)]
        noise_free: bool,
        /// Print the evaluation as one JSON object.
        #[arg(long)]
        json: bool,
        /// Write `lander_precision.svg` (precision and errors against distance) here.
        #[arg(long)]
        report: Option<PathBuf>,
    },
    /// Continuous tracking: the rover drives away on an arc in the lander scenario; each cycle
    /// the lander sets the LED brightness from the last fix, acquires, detects, fits and prints
    /// the fix as one JSON line (with the error against the simulator's truth).
    Track {
        /// Cycles (2 s of rover driving each).
        #[arg(long, default_value_t = 20)]
        cycles: usize,
        /// Seed.
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// JSON lines (the only output format; accepted for scripts).
        #[arg(long)]
        jsonl: bool,
        /// Closed-loop brightness (hold the spots' peak and size) instead of the paper's law.
        #[arg(long)]
        closed_loop: bool,
    },
}

/// Prints the table of an evaluation.
pub fn print_table(e: &Evaluation) {
    println!(
        "{:>7} {:>6} {:>6} {:>6} {:>5} {:>13} {:>12} {:>15} {:>15} {:>12} {:>12}",
        "range_m",
        "fixes",
        "failed",
        "merged",
        "seq",
        "precision_mm",
        "heading_deg",
        "segment_err_mm",
        "merged_seg_mm",
        "accuracy_mm",
        "head_err_deg"
    );
    for r in &e.placements {
        println!(
            "{:>7.2} {:>6} {:>6} {:>6} {:>5} {:>13.2} {:>12.3} {:>15} {:>15} {:>12.1} {:>12.2}",
            r.placement.range_m,
            r.fixes,
            r.failed,
            r.merged,
            r.sequential,
            r.precision_mm,
            r.heading_precision_deg,
            segments(r.segment_error_mm),
            segments(r.merged_segment_error_mm),
            r.accuracy_mm,
            r.heading_error_deg
        );
    }
    println!(
        "precision at 7.5 m: {:.2} mm (paper 20 mm, goal 5 mm); segment inaccuracy: {:.2} mm (paper 40 mm, goal 10 mm), of the merged-LED fits {:.2} mm; failed fixes: {} of {}; {:.0} fixes/s",
        e.precision_mm_at_7_5m,
        e.segment_inaccuracy_mm,
        e.merged_segment_inaccuracy_mm,
        e.failed_fixes,
        e.cycles * e.placements.len(),
        e.fixes_per_s
    );
}

/// Back-middle / middle-front errors, or `-` where none were measured.
fn segments(mm: [f64; 2]) -> String {
    if mm.iter().all(|v| v.is_finite()) {
        format!("{:.2}/{:.2}", mm[0], mm[1])
    } else {
        "-".to_owned()
    }
}

/// The SVG plot of an evaluation.
pub fn plot(e: &Evaluation) -> String {
    let pts = |f: &dyn Fn(&visnav_missions::lander::PlacementResult) -> f64| {
        let mut v: Vec<(f64, f64)> = e
            .placements
            .iter()
            .map(|r| (r.placement.range_m, f(r)))
            .filter(|p| p.1.is_finite())
            .collect();
        v.sort_by(|a, b| a.0.total_cmp(&b.0));
        v
    };
    line_plot(
        "Lander: LED-line fix against distance (simulated Micro-RoSA-2 experiment)",
        "distance from the stereo head, m",
        "mm",
        &[
            Series {
                name: "precision (RMS about the mean)".into(),
                points: pts(&|r| r.precision_mm),
            },
            Series {
                name: "segment-length inaccuracy (mean of both)".into(),
                points: pts(&|r| 0.5 * (r.segment_error_mm[0] + r.segment_error_mm[1])),
            },
            Series {
                name: "true position error of the mean fix".into(),
                points: pts(&|r| r.accuracy_mm),
            },
        ],
    )
}

/// Runs `visnav lander`.
pub fn run(command: Command) -> Result<()> {
    let (cycles, seed, perfect_calibration, noise_free, json, report) = match command {
        Command::Evaluate {
            cycles,
            seed,
            perfect_calibration,
            noise_free,
            json,
            report,
        } => (cycles, seed, perfect_calibration, noise_free, json, report),
        Command::Track {
            cycles,
            seed,
            jsonl: _,
            closed_loop,
        } => {
            let mut failed = None;
            let fixes = visnav_missions::lander::track(cycles, seed, closed_loop, |record| {
                match serde_json::to_string(record) {
                    Ok(line) => println!("{line}"),
                    Err(e) => failed = Some(e),
                }
            })?;
            if let Some(e) = failed {
                return Err(e.into());
            }
            tracing::info!("{fixes} fixes in {cycles} cycles");
            return Ok(());
        }
    };
    let bar = indicatif::ProgressBar::new(8);
    bar.set_style(
        indicatif::ProgressStyle::with_template(
            "lander experiment [{bar:30}] {pos}/{len} placements",
        )
        .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    let config = ExperimentConfig {
        cycles,
        seed,
        calibration: if perfect_calibration {
            Calibration::Perfect
        } else {
            Calibration::WithError
        },
        noise: if noise_free {
            SensorNoise::Off
        } else {
            SensorNoise::On
        },
    };
    let e = evaluate(&config, |done, _| bar.set_position(done as u64))?;
    bar.finish_and_clear();
    if let Some(dir) = report {
        std::fs::create_dir_all(&dir).with_context(|| format!("creating {}", dir.display()))?;
        let path = dir.join("lander_precision.svg");
        std::fs::write(&path, plot(&e)).with_context(|| format!("writing {}", path.display()))?;
    }
    if json {
        println!("{}", serde_json::to_string(&e)?);
    } else {
        print_table(&e);
    }
    Ok(())
}
