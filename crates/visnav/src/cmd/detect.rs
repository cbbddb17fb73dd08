//! `visnav detect`: square fiducials (ArUco, AprilTag) in images, with single-marker pose when
//! a camera and the marker length are given (DESIGN.md, "Command-line contracts").

use anyhow::{Context, Result, bail};
use serde_json::{Value, json};
use std::path::PathBuf;
use std::time::Instant;
use visnav_detect::fiducial::{Detector, DetectorConfig, Dictionary};
use visnav_pose::marker::{MarkerPoseConfig, PlanarSolution, solve_square};

/// Arguments of `visnav detect`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Dictionary: an OpenCV name (DICT_6X6_250, DICT_APRILTAG_36h11, ...) or the path of a
    /// custom dictionary in OpenCV's YAML (nmarkers, markersize, marker_<i>).
    #[arg(long)]
    dict: String,
    /// Camera calibration (OpenCV YAML/XML or ROS camera_info); with --marker-length adds poses.
    #[arg(long)]
    camera: Option<PathBuf>,
    /// Marker side, metres (the black square's outer edge).
    #[arg(long)]
    marker_length: Option<f64>,
    /// Print one JSON object per image on stdout (the only output format).
    #[arg(long)]
    json: bool,
    /// One JSON object per line instead of a pretty-printed object per image.
    #[arg(long)]
    jsonl: bool,
    /// Images to read.
    #[arg(required = true)]
    images: Vec<PathBuf>,
}

fn dictionary(spec: &str) -> Result<Dictionary> {
    match Dictionary::predefined(spec) {
        Ok(d) => Ok(d.clone()),
        Err(predefined_err) => {
            let path = std::path::Path::new(spec);
            if !path.exists() {
                return Err(predefined_err).context("reading --dict");
            }
            let text = std::fs::read_to_string(path)
                .with_context(|| format!("reading dictionary {}", path.display()))?;
            Dictionary::from_opencv_yaml(spec, &text)
                .with_context(|| format!("parsing dictionary {}", path.display()))
        }
    }
}

fn solution_json(s: &PlanarSolution) -> Value {
    let r = s.camera_from_marker.rotation.to_rotation_matrix();
    let m = r.matrix();
    let rows: Vec<[f64; 3]> = (0..3).map(|i| [m[(i, 0)], m[(i, 1)], m[(i, 2)]]).collect();
    let t = s.camera_from_marker.translation.vector;
    json!({
        "R": rows,
        "t_m": [t.x, t.y, t.z],
        "rvec": [s.rvec.x, s.rvec.y, s.rvec.z],
        "reprojection_error_px": s.reprojection_error_px,
    })
}

/// Runs `visnav detect`: one JSON object per image on stdout, `{"file", "markers", "ms"}`, or
/// `{"file", "error"}` for an image that cannot be read or searched; the batch goes on past
/// it and fails at the end.
///
/// # Errors
/// A dictionary or camera that cannot be read; `--marker-length` without `--camera` or vice
/// versa (before any image); after the last image, how many images failed.
pub fn run(args: &Args) -> Result<()> {
    let dict = dictionary(&args.dict)?;
    let camera = match (&args.camera, args.marker_length) {
        (Some(path), Some(len)) => {
            if !(len.is_finite() && len > 0.0) {
                bail!("--marker-length must be positive metres, got {len}");
            }
            Some((path.clone(), len))
        }
        (None, None) => None,
        _ => bail!("--camera and --marker-length go together"),
    };
    let mut batch = Batch {
        camera,
        cam: None,
        detector: Detector::new(dict, DetectorConfig::default())?,
        pose_config: MarkerPoseConfig::default(),
    };
    let mut failed = 0usize;
    let mut first_failure = None;
    for path in &args.images {
        let out = match batch.detect_one(path) {
            Ok(out) => out,
            // A bad image is reported in its line and the next one goes on; a camera that
            // cannot be read fails every image, so it ends the run.
            Err(BatchError::Image(e)) => {
                failed += 1;
                let text = super::error_text(&e);
                first_failure.get_or_insert_with(|| text.clone());
                json!({ "file": path.display().to_string(), "error": text })
            }
            Err(BatchError::Fatal(e)) => return Err(e),
        };
        if args.jsonl || !args.json {
            println!("{}", serde_json::to_string(&out)?);
        } else {
            println!("{}", serde_json::to_string_pretty(&out)?);
        }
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

/// What fails one image, and what fails the whole run.
#[derive(Debug)]
enum BatchError {
    Image(anyhow::Error),
    Fatal(anyhow::Error),
}

/// The detector and the camera (read at the first image that loads: a file without an image
/// size, as many scripts write them, takes the image's size).
#[derive(Debug)]
struct Batch {
    camera: Option<(PathBuf, f64)>,
    cam: Option<visnav_geom::CameraModel>,
    detector: Detector,
    pose_config: MarkerPoseConfig,
}

impl Batch {
    fn detect_one(&mut self, path: &std::path::Path) -> Result<Value, BatchError> {
        let image = visnav_image::load_gray_u8(path)
            .with_context(|| format!("reading image {}", path.display()))
            .map_err(BatchError::Image)?;
        if let (Some((cam_path, _)), None) = (&self.camera, &self.cam) {
            let read = visnav_io::read_camera(cam_path)
                .or_else(|_| visnav_io::read_camera_with_fallback_size(cam_path, image.size()));
            self.cam = Some(
                read.with_context(|| format!("reading camera {}", cam_path.display()))
                    .map_err(BatchError::Fatal)?,
            );
        }
        if let Some(cam) = &self.cam
            && (cam.width, cam.height) != image.size()
        {
            // The intrinsics are in the calibration's pixels: poses from another size are
            // wrong, not approximate.
            return Err(BatchError::Image(anyhow::anyhow!(
                "{} is {}x{}, the camera calibration {}x{}",
                path.display(),
                image.width(),
                image.height(),
                cam.width,
                cam.height
            )));
        }
        let start = Instant::now();
        let found = self
            .detector
            .detect(&image.view())
            .with_context(|| format!("detecting markers in {}", path.display()))
            .map_err(BatchError::Image)?;
        let mut markers = Vec::with_capacity(found.len());
        for d in &found {
            let mut m = json!({
                "id": d.id,
                "corners": d.corners,
                "hamming": d.hamming,
                "confidence": d.confidence,
            });
            if let (Some((_, len)), Some(cam)) = (&self.camera, &self.cam) {
                match solve_square(cam, &d.corners, *len, &self.pose_config) {
                    Ok(pose) => {
                        let mut p = solution_json(&pose.best);
                        if let Value::Object(o) = &mut p {
                            o.insert("alternative".into(), solution_json(&pose.alternative));
                            o.insert("ambiguous".into(), Value::Bool(pose.ambiguous));
                        }
                        m["pose"] = p;
                    }
                    Err(e) => {
                        m["pose_error"] = Value::String(e.to_string());
                    }
                }
            }
            markers.push(m);
        }
        let ms = start.elapsed().as_secs_f64() * 1e3;
        Ok(json!({
            "file": path.display().to_string(),
            "markers": markers,
            "ms": ms,
        }))
    }
}
