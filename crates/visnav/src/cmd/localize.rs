//! `visnav localize stereo`: LED-line fixes from on/off image sets of a calibrated stereo head.

use anyhow::{Context, Result, anyhow, bail};
use serde_json::json;
use std::path::{Path, PathBuf};
use visnav_io::source::{ConstellationSpec, OnOffSetFiles, SetsManifest};
use visnav_missions::lander::LanderLocalizer;
use visnav_missions::lander::localizer::rig_from_calibration;
use visnav_pose::constellation::{LineConstellation, LineFix};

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

/// The fix of one set as `visnav localize stereo` prints it.
pub fn fix_json(fix: &LineFix) -> serde_json::Value {
    json!({
        "position_m": fix.position_in_left_m,
        "heading": fix.heading_in_left,
        "leds_m": fix.leds_in_left_m,
        "residual_m": fix.residual_m,
        "segment_lengths_m": fix.segment_lengths_m,
        "covariance": fix.covariance,
    })
}

/// The LED line of `--constellation`, else of the sets file, else the Micro-RoSA-2 line.
pub fn constellation(
    flag: Option<&str>,
    file: Option<&ConstellationSpec>,
) -> Result<LineConstellation> {
    Ok(match (flag, file) {
        (Some(s), _) => parse_constellation(s)?,
        (None, Some(c)) if c.kind == "line" => LineConstellation::new(c.lbm_m, c.lmf_m)?,
        (None, Some(c)) => bail!(
            "unsupported constellation kind {:?} (only \"line\")",
            c.kind
        ),
        (None, None) => LineConstellation::micro_rosa_2(),
    })
}

/// The localizer for the stereo calibration file `calib` and the LED line `line`.
/// stereoCalibrate's files often carry no image size: `image_size` is asked for it then (and
/// only then; it may read an image).
pub fn localizer_for(
    calib: &Path,
    image_size: impl FnOnce() -> Result<Option<(u32, u32)>>,
    line: LineConstellation,
) -> Result<LanderLocalizer> {
    let stereo = visnav_io::read_stereo(calib)
        .with_context(|| format!("reading stereo calibration {}", calib.display()))?;
    let size = match stereo.image_size {
        Some(_) => None,
        None => image_size()?,
    };
    let rig = rig_from_calibration(&stereo, size)?;
    LanderLocalizer::new(&rig, line)
}

/// The localizer for a stereo calibration file and a sets manifest (whose first image gives
/// the image size when the calibration has none).
pub fn localizer_for_sets(
    calib: &Path,
    manifest: &SetsManifest,
    line: LineConstellation,
) -> Result<LanderLocalizer> {
    localizer_for(
        calib,
        || {
            let Some(first) = manifest.frames.first() else {
                return Ok(None);
            };
            let img = visnav_image::load_gray_u8(&first.left_on).with_context(|| {
                format!("reading {} for the image size", first.left_on.display())
            })?;
            Ok(Some(img.size()))
        },
        line,
    )
}

/// Runs `visnav localize`.
pub fn run(command: Command) -> Result<()> {
    let Command::Stereo {
        calib,
        sets,
        constellation: flag,
        jsonl: _,
    } = command;
    let manifest =
        SetsManifest::read(&sets).with_context(|| format!("reading {}", sets.display()))?;
    let line = constellation(flag.as_deref(), manifest.constellation.as_ref())?;
    let mut localizer = localizer_for_sets(&calib, &manifest, line)?;
    let total = manifest.frames.len();
    let (mut failed, mut first_failure) = (0usize, None);
    for set in OnOffSetFiles::new(manifest) {
        // A set that cannot be solved is reported in its line and the next one goes on; the
        // run then exits with EXIT_FAILURE, as every batch command does.
        let line = set
            .map_err(anyhow::Error::from)
            .and_then(|s| {
                localizer.fix_pair(
                    &s.left_on.view(),
                    &s.left_off.view(),
                    &s.right_on.view(),
                    &s.right_off.view(),
                )
            })
            .map_or_else(
                |e| {
                    failed += 1;
                    let text = super::error_text(&e);
                    first_failure.get_or_insert_with(|| text.clone());
                    json!({ "error": text })
                },
                |fix| fix_json(&fix),
            );
        println!("{line}");
    }
    if let Some(first) = first_failure {
        bail!(
            "{failed} of {total} sets failed (each has an \"error\" line on stdout); the first: \
             {first}"
        );
    }
    Ok(())
}
