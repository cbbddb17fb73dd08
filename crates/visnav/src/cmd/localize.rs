//! `visnav localize stereo`: LED-line fixes from on/off image sets of a calibrated stereo head.

use anyhow::{Context, Result, anyhow, bail};
use serde::Deserialize;
use serde_json::json;
use std::path::{Path, PathBuf};
use visnav_geom::StereoRig;
use visnav_missions::lander::LanderLocalizer;
use visnav_pose::constellation::LineConstellation;

/// Subcommands of `visnav localize`.
#[derive(Debug, clap::Subcommand)]
pub enum Command {
    /// Localize an LED line (the Micro-RoSA-2 rover's three LEDs) from on/off stereo sets.
    /// Prints one JSON object per set: the middle LED's position, the unit heading (back to
    /// front) and the three LEDs in the left camera frame, or `{"error": ...}`.
    Stereo {
        /// Stereo calibration as cv2.stereoCalibrate users save it (K1 D1 K2 D2 R T, T in
        /// metres; OpenCV YAML or XML).
        #[arg(long)]
        calib: PathBuf,
        /// `{"frames": [{"left_on", "left_off", "right_on", "right_off"}], "constellation"?:
        /// {"kind": "line", "lbm_m", "lmf_m"}}`; image paths relative to this file.
        #[arg(long)]
        sets: PathBuf,
        /// The constellation, `line:LBM,LMF` in metres (back-middle, middle-front); overrides
        /// the sets file; default the Micro-RoSA-2 line 0.10,0.30.
        #[arg(long)]
        constellation: Option<String>,
        /// One JSON object per line (the default and only output format; accepted for
        /// scripts that pass it).
        #[arg(long)]
        jsonl: bool,
    },
}

#[derive(Debug, Deserialize)]
struct SetsFile {
    frames: Vec<FrameSet>,
    #[serde(default)]
    constellation: Option<ConstellationSpec>,
}

#[derive(Debug, Deserialize)]
struct FrameSet {
    left_on: PathBuf,
    left_off: PathBuf,
    right_on: PathBuf,
    right_off: PathBuf,
}

#[derive(Debug, Deserialize)]
struct ConstellationSpec {
    kind: String,
    lbm_m: f64,
    lmf_m: f64,
}

fn parse_constellation(s: &str) -> Result<LineConstellation> {
    let rest = s
        .strip_prefix("line:")
        .ok_or_else(|| anyhow!("expected line:LBM,LMF, got {s:?}"))?;
    let (a, b) = rest
        .split_once(',')
        .ok_or_else(|| anyhow!("expected line:LBM,LMF, got {s:?}"))?;
    let (a, b): (f64, f64) = (
        a.trim().parse().context("LBM")?,
        b.trim().parse().context("LMF")?,
    );
    Ok(LineConstellation::new(a, b)?)
}

fn one_set(
    localizer: &mut LanderLocalizer,
    base: &Path,
    set: &FrameSet,
) -> Result<serde_json::Value> {
    let load = |p: &Path| {
        let path = base.join(p);
        visnav_image::load_gray_u8(&path).with_context(|| format!("reading {}", path.display()))
    };
    let (lon, loff, ron, roff) = (
        load(&set.left_on)?,
        load(&set.left_off)?,
        load(&set.right_on)?,
        load(&set.right_off)?,
    );
    let fix = localizer.fix_pair(&lon.view(), &loff.view(), &ron.view(), &roff.view())?;
    Ok(json!({
        "position_m": fix.position_m,
        "heading": fix.heading,
        "leds_m": fix.leds_m,
        "residual_m": fix.residual_m,
        "segment_lengths_m": fix.segment_lengths_m,
        "covariance": fix.covariance,
    }))
}

/// Runs `visnav localize`.
pub fn run(command: Command) -> Result<()> {
    let Command::Stereo {
        calib,
        sets,
        constellation,
        jsonl: _,
    } = command;
    let mut stereo = visnav_io::read_stereo(&calib)
        .with_context(|| format!("reading stereo calibration {}", calib.display()))?;
    let text =
        std::fs::read_to_string(&sets).with_context(|| format!("reading {}", sets.display()))?;
    let file: SetsFile =
        serde_json::from_str(&text).with_context(|| format!("parsing {}", sets.display()))?;
    let base = sets.parent().unwrap_or(Path::new("."));
    let line = match (&constellation, &file.constellation) {
        (Some(s), _) => parse_constellation(s)?,
        (None, Some(c)) if c.kind == "line" => LineConstellation::new(c.lbm_m, c.lmf_m)?,
        (None, Some(c)) => bail!(
            "unsupported constellation kind {:?} (only \"line\")",
            c.kind
        ),
        (None, None) => LineConstellation::micro_rosa_2(),
    };
    if stereo.image_size.is_none() {
        // stereoCalibrate's files often carry no size: take it from the first image.
        if let Some(first) = file.frames.first() {
            let img = visnav_image::load_gray_u8(base.join(&first.left_on)).with_context(|| {
                format!("reading {} for the image size", first.left_on.display())
            })?;
            stereo.image_size = Some(img.size());
        }
    }
    let (left, right) = stereo
        .left()
        .zip(stereo.right())
        .ok_or_else(|| anyhow!("no image size in the calibration or the sets"))?;
    let rig = StereoRig::from_r_t(left, right, &stereo.r, &stereo.t)
        .context("building the stereo rig")?;
    let mut localizer = LanderLocalizer::new(&rig, line)?;
    for set in &file.frames {
        // A set that cannot be solved is reported and the next one goes on.
        let line = match one_set(&mut localizer, base, set) {
            Ok(v) => v,
            Err(e) => json!({ "error": format!("{e:#}") }),
        };
        println!("{line}");
    }
    Ok(())
}
