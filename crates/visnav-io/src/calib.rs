//! Mono and stereo calibration files in OpenCV FileStorage (YAML or XML).

use crate::IoError;
use crate::filestorage::{self, Document, Format, Map, Mat, Node, Seq};
use nalgebra::{Matrix3, Matrix3x4, Matrix4, Vector3};
use std::path::Path;
use visnav_geom::{CameraModel, Distortion, FisheyeDistortion, FisheyeModel, Intrinsics};

/// Keys a camera matrix is found under, in order of preference: OpenCV's calibration sample
/// and ArUco tutorials, OpenCV's C++ parameter name, and the short name scripts often use.
const CAMERA_MATRIX_KEYS: [&str; 3] = ["camera_matrix", "cameraMatrix", "K"];
/// Keys distortion coefficients are found under.
const DISTORTION_KEYS: [&str; 5] = [
    "distortion_coefficients",
    "distCoeffs",
    "dist_coeffs",
    "dist_coeff",
    "D",
];

/// Reads a mono calibration (YAML or XML, by content) as a [`CameraModel`].
///
/// Accepts `camera_matrix`, `cameraMatrix` or `K` (3x3); `distortion_coefficients`,
/// `distCoeffs`, `dist_coeffs`, `dist_coeff` or `D` (1xN or Nx1, N = 4, 5, 8, 12 or 14; absent
/// means no distortion); and the image size as `image_width` + `image_height`, or as
/// `image_size` / `imageSize` (`[ w, h ]`). The first spelling present is used.
pub fn read_camera(path: impl AsRef<Path>) -> Result<CameraModel, IoError> {
    camera_from_document(&filestorage::read(path)?)
}

/// Like [`read_camera`], for files that carry no image size (many scripts save only the
/// matrix and the coefficients): `fallback_size` `(width, height)` is used then. A size in the
/// file wins.
pub fn read_camera_with_fallback_size(
    path: impl AsRef<Path>,
    fallback_size: (u32, u32),
) -> Result<CameraModel, IoError> {
    camera_from_parts(&filestorage::read(path)?, Some(fallback_size))
}

/// The [`CameraModel`] of a parsed calibration file; see [`read_camera`] for the keys.
pub fn camera_from_document(doc: &Document) -> Result<CameraModel, IoError> {
    camera_from_parts(doc, None)
}

/// Values of a `distortion_model` key that name the fisheye model (what VisNav writes, ROS's
/// name, and the Kannala-Brandt name of Kalibr and others).
const FISHEYE_NAMES: [&str; 3] = ["fisheye", "equidistant", "kannala_brandt"];

/// An error for a file that says it holds a fisheye calibration, read as the standard model.
fn refuse_fisheye(doc: &Document) -> Result<(), IoError> {
    if declares_fisheye(doc) {
        return Err(IoError::InvalidCamera {
            path: doc.path.clone(),
            key: "distortion_model".to_owned(),
            line: doc.line_of("distortion_model"),
            source: visnav_geom::GeomError::UnsupportedDistortion {
                why: "this is a fisheye calibration: read it as one (visnav_io::read_fisheye_camera, read_fisheye_stereo)",
            },
        });
    }
    Ok(())
}

/// True when the file says it holds a fisheye calibration.
fn declares_fisheye(doc: &Document) -> bool {
    doc.get("distortion_model")
        .and_then(Node::as_str)
        .is_some_and(|s| FISHEYE_NAMES.contains(&s.to_ascii_lowercase().as_str()))
}

fn camera_from_parts(
    doc: &Document,
    fallback_size: Option<(u32, u32)>,
) -> Result<CameraModel, IoError> {
    refuse_fisheye(doc)?;
    let (width, height) =
        image_size(doc)?
            .or(fallback_size)
            .ok_or_else(|| IoError::MissingKey {
                path: doc.path.clone(),
                key: "image_width or image_size or imageSize".to_owned(),
            })?;
    let (k_key, _) = doc.require_any(&CAMERA_MATRIX_KEYS)?;
    let intrinsics = intrinsics(doc, k_key)?;
    let distortion = match DISTORTION_KEYS.iter().find(|k| doc.get(k).is_some()) {
        Some(k) => distortion(doc, k)?,
        None => Distortion::default(),
    };
    Ok(CameraModel {
        width,
        height,
        intrinsics,
        distortion,
    })
}

/// The FileStorage map of a mono calibration: `image_width`, `image_height`, `camera_matrix`
/// (3x3, `d`) and `distortion_coefficients` (1xN, `d`; 5 coefficients, 8 for a rational
/// model), the shape `cv2.calibrateCamera` returns and the ArUco tutorial files use.
pub fn camera_to_map(camera: &CameraModel) -> Map {
    Map::new()
        .with("image_width", camera.width)
        .with("image_height", camera.height)
        .with("camera_matrix", k_mat(&camera.intrinsics))
        .with("distortion_coefficients", d_mat(&camera.distortion))
}

/// Reads a fisheye calibration (`cv2.fisheye.calibrate`'s `K` and 4-coefficient `D`, under
/// the keys [`read_camera`] accepts), from a file that says `distortion_model: fisheye` (or
/// `equidistant`, `kannala_brandt`) or, without that key, holds exactly 4 coefficients.
pub fn read_fisheye_camera(path: impl AsRef<Path>) -> Result<FisheyeModel, IoError> {
    let doc = filestorage::read(path)?;
    let (width, height) = image_size(&doc)?.ok_or_else(|| IoError::MissingKey {
        path: doc.path.clone(),
        key: "image_width or image_size or imageSize".to_owned(),
    })?;
    let (k_key, _) = doc.require_any(&CAMERA_MATRIX_KEYS)?;
    let intrinsics = intrinsics(&doc, k_key)?;
    let (d_key, _) = doc.require_any(&DISTORTION_KEYS)?;
    let m = doc.mat(d_key)?;
    let invalid = |source| IoError::InvalidCamera {
        path: doc.path.clone(),
        key: d_key.to_owned(),
        line: doc.line_of(d_key),
        source,
    };
    if m.dt.channels != 1 || m.data.len() != 4 {
        return Err(shape_error(
            &doc,
            d_key,
            "4 coefficients (k1..k4), one channel".to_owned(),
            m,
        ));
    }
    let distortion = FisheyeDistortion::from_opencv(&m.data).map_err(invalid)?;
    FisheyeModel::new(width, height, intrinsics, distortion).map_err(|source| {
        IoError::InvalidCamera {
            path: doc.path.clone(),
            key: k_key.to_owned(),
            line: doc.line_of(k_key),
            source,
        }
    })
}

/// The FileStorage map of a fisheye calibration: as [`camera_to_map`] with 4 coefficients and
/// `distortion_model: fisheye`, so that no reader takes them for `k1 k2 p1 p2`.
pub fn fisheye_to_map(camera: &FisheyeModel) -> Map {
    Map::new()
        .with("image_width", camera.width)
        .with("image_height", camera.height)
        .with("distortion_model", "fisheye")
        .with("camera_matrix", k_mat(&camera.intrinsics))
        .with(
            "distortion_coefficients",
            mat_rows(1, 4, &camera.distortion.to_opencv()),
        )
}

/// Writes a fisheye calibration ([`fisheye_to_map`]); `.xml` paths get XML, others YAML.
pub fn write_fisheye_camera(path: impl AsRef<Path>, camera: &FisheyeModel) -> Result<(), IoError> {
    let path = path.as_ref();
    filestorage::write(path, &fisheye_to_map(camera), Format::from_path(path))
}

/// A stereo pair of fisheye cameras (`cv2.fisheye.stereoCalibrate`'s `K1 D1 K2 D2 R T`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FisheyeStereo {
    /// The left camera.
    pub left: FisheyeModel,
    /// The right camera (same image size).
    pub right: FisheyeModel,
    /// Rotation right_from_left (`R`).
    pub r: Matrix3<f64>,
    /// Translation right_from_left (`T`), metres.
    pub t: Vector3<f64>,
}

/// Writes a fisheye stereo calibration: `image_width image_height distortion_model K1 D1 K2
/// D2 R T`, each `D` 1x4.
pub fn write_fisheye_stereo(path: impl AsRef<Path>, calib: &FisheyeStereo) -> Result<(), IoError> {
    let path = path.as_ref();
    let map = Map::new()
        .with("image_width", calib.left.width)
        .with("image_height", calib.left.height)
        .with("distortion_model", "fisheye")
        .with("K1", k_mat(&calib.left.intrinsics))
        .with("D1", mat_rows(1, 4, &calib.left.distortion.to_opencv()))
        .with("K2", k_mat(&calib.right.intrinsics))
        .with("D2", mat_rows(1, 4, &calib.right.distortion.to_opencv()))
        .with("R", mat_rows(3, 3, calib.r.transpose().as_slice()))
        .with("T", mat_rows(3, 1, calib.t.as_slice()));
    filestorage::write(path, &map, Format::from_path(path))
}

/// Reads what [`write_fisheye_stereo`] writes.
pub fn read_fisheye_stereo(path: impl AsRef<Path>) -> Result<FisheyeStereo, IoError> {
    let doc = filestorage::read(path)?;
    let (width, height) = image_size(&doc)?.ok_or_else(|| IoError::MissingKey {
        path: doc.path.clone(),
        key: "image_width or image_size or imageSize".to_owned(),
    })?;
    let camera = |k_key: &str, d_key: &str| -> Result<FisheyeModel, IoError> {
        doc.require(k_key)?;
        doc.require(d_key)?;
        let intrinsics = intrinsics(&doc, k_key)?;
        let m = doc.mat(d_key)?;
        if m.dt.channels != 1 || m.data.len() != 4 {
            return Err(shape_error(
                &doc,
                d_key,
                "4 coefficients (k1..k4), one channel".to_owned(),
                m,
            ));
        }
        let invalid = |source| IoError::InvalidCamera {
            path: doc.path.clone(),
            key: d_key.to_owned(),
            line: doc.line_of(d_key),
            source,
        };
        let distortion = FisheyeDistortion::from_opencv(&m.data).map_err(invalid)?;
        FisheyeModel::new(width, height, intrinsics, distortion).map_err(invalid)
    };
    let left = camera("K1", "D1")?;
    let right = camera("K2", "D2")?;
    Ok(FisheyeStereo {
        left,
        right,
        r: Matrix3::from_row_slice(&fixed(&doc, "R", 3, 3, false)?),
        t: Vector3::from_row_slice(&fixed(&doc, "T", 3, 1, true)?),
    })
}

/// Writes a mono calibration; `.xml` paths get XML, others YAML (`%YAML 1.2`, as OpenCV 5).
///
/// To add keys (`avg_reprojection_error`, `calibration_time`, ...), extend [`camera_to_map`]
/// and call [`filestorage::write`].
pub fn write_camera(path: impl AsRef<Path>, camera: &CameraModel) -> Result<(), IoError> {
    let path = path.as_ref();
    write_camera_as(path, camera, Format::from_path(path))
}

/// Writes a mono calibration in `format` (e.g. [`Format::YamlV1_0`] for OpenCV 3/4 readers).
pub fn write_camera_as(
    path: impl AsRef<Path>,
    camera: &CameraModel,
    format: Format,
) -> Result<(), IoError> {
    filestorage::write(path, &camera_to_map(camera), format)
}

/// Stereo rectification as `cv2.stereoRectify` returns it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rectification {
    /// Rotation of the left camera into the rectified left frame (`R1`).
    pub r1: Matrix3<f64>,
    /// Rotation of the right camera into the rectified right frame (`R2`).
    pub r2: Matrix3<f64>,
    /// Projection of the rectified left camera (`P1`), pixels.
    pub p1: Matrix3x4<f64>,
    /// Projection of the rectified right camera (`P2`), pixels; `P2[0][3] = -fx * baseline`.
    pub p2: Matrix3x4<f64>,
    /// Disparity-to-depth matrix (`Q`).
    pub q: Matrix4<f64>,
}

/// A stereo calibration under the keys `cv2.stereoCalibrate` users save: `K1 D1 K2 D2 R T`,
/// and `R1 R2 P1 P2 Q` when rectified.
///
/// `r` and `t` keep OpenCV's meaning and names: they take a point from the left camera frame
/// to the right one, `point_in_right = r * point_in_left + t` (so `r`, `t` are
/// right_from_left). `t` is in the unit of the calibration board's square size, metres in
/// VisNav files.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StereoCalibration {
    /// `(width, height)` in pixels of both cameras' images; `None` when the file has none
    /// (OpenCV's `stereo_calib.cpp` writes no image size).
    pub image_size: Option<(u32, u32)>,
    /// Left intrinsics (`K1`, or `M1`).
    pub k1: Intrinsics,
    /// Left distortion (`D1`).
    pub d1: Distortion,
    /// Right intrinsics (`K2`, or `M2`).
    pub k2: Intrinsics,
    /// Right distortion (`D2`).
    pub d2: Distortion,
    /// Rotation right_from_left (`R`).
    pub r: Matrix3<f64>,
    /// Translation right_from_left (`T`), metres.
    pub t: Vector3<f64>,
    /// Rectification, when the file has all of `R1 R2 P1 P2 Q`.
    pub rectification: Option<Rectification>,
}

impl StereoCalibration {
    /// The left camera, when the image size is known.
    pub fn left(&self) -> Option<CameraModel> {
        self.image_size.map(|(width, height)| CameraModel {
            width,
            height,
            intrinsics: self.k1,
            distortion: self.d1,
        })
    }

    /// The right camera, when the image size is known.
    pub fn right(&self) -> Option<CameraModel> {
        self.image_size.map(|(width, height)| CameraModel {
            width,
            height,
            intrinsics: self.k2,
            distortion: self.d2,
        })
    }

    /// Distance between the camera centres, `|T|`, metres.
    pub fn baseline_m(&self) -> f64 {
        self.t.norm()
    }
}

/// Reads a stereo calibration from one file (YAML or XML).
pub fn read_stereo(path: impl AsRef<Path>) -> Result<StereoCalibration, IoError> {
    stereo_from_document(&filestorage::read(path)?)
}

/// Reads a stereo calibration split as OpenCV's `stereo_calib.cpp` writes it:
/// `intrinsics.yml` (`M1 D1 M2 D2`) and `extrinsics.yml` (`R T R1 R2 P1 P2 Q`).
pub fn read_stereo_pair(
    intrinsics_path: impl AsRef<Path>,
    extrinsics_path: impl AsRef<Path>,
) -> Result<StereoCalibration, IoError> {
    let intr = filestorage::read(intrinsics_path)?;
    let extr = filestorage::read(extrinsics_path)?;
    let mut calib = stereo_parts(&intr, &extr)?;
    if calib.image_size.is_none() {
        calib.image_size = image_size(&extr)?;
    }
    Ok(calib)
}

/// The [`StereoCalibration`] of a parsed file.
pub fn stereo_from_document(doc: &Document) -> Result<StereoCalibration, IoError> {
    stereo_parts(doc, doc)
}

fn stereo_parts(intr: &Document, extr: &Document) -> Result<StereoCalibration, IoError> {
    refuse_fisheye(intr)?;
    let image_size = image_size(intr)?;
    let (k1_key, _) = intr.require_any(&["K1", "M1"])?;
    let (k2_key, _) = intr.require_any(&["K2", "M2"])?;
    let k1 = intrinsics(intr, k1_key)?;
    let k2 = intrinsics(intr, k2_key)?;
    intr.require("D1")?;
    intr.require("D2")?;
    let d1 = distortion(intr, "D1")?;
    let d2 = distortion(intr, "D2")?;
    let r = Matrix3::from_row_slice(&fixed(extr, "R", 3, 3, false)?);
    let t = Vector3::from_row_slice(&fixed(extr, "T", 3, 1, true)?);
    let rect_keys = ["R1", "R2", "P1", "P2", "Q"];
    let rectification = if rect_keys.iter().any(|k| extr.get(k).is_some()) {
        Some(Rectification {
            r1: Matrix3::from_row_slice(&fixed(extr, "R1", 3, 3, false)?),
            r2: Matrix3::from_row_slice(&fixed(extr, "R2", 3, 3, false)?),
            p1: Matrix3x4::from_row_slice(&fixed(extr, "P1", 3, 4, false)?),
            p2: Matrix3x4::from_row_slice(&fixed(extr, "P2", 3, 4, false)?),
            q: Matrix4::from_row_slice(&fixed(extr, "Q", 4, 4, false)?),
        })
    } else {
        None
    };
    Ok(StereoCalibration {
        image_size,
        k1,
        d1,
        k2,
        d2,
        r,
        t,
        rectification,
    })
}

/// The FileStorage map of a stereo calibration, in the order `image_width image_height K1 D1
/// K2 D2 R T R1 R2 P1 P2 Q` (image size and rectification only when present).
pub fn stereo_to_map(calib: &StereoCalibration) -> Map {
    let mut map = Map::new();
    if let Some((w, h)) = calib.image_size {
        map.insert("image_width", w);
        map.insert("image_height", h);
    }
    map.insert("K1", k_mat(&calib.k1));
    map.insert("D1", d_mat(&calib.d1));
    map.insert("K2", k_mat(&calib.k2));
    map.insert("D2", d_mat(&calib.d2));
    map.insert("R", mat_rows(3, 3, calib.r.transpose().as_slice()));
    map.insert("T", mat_rows(3, 1, calib.t.as_slice()));
    if let Some(rect) = &calib.rectification {
        map.insert("R1", mat_rows(3, 3, rect.r1.transpose().as_slice()));
        map.insert("R2", mat_rows(3, 3, rect.r2.transpose().as_slice()));
        map.insert("P1", mat_rows(3, 4, rect.p1.transpose().as_slice()));
        map.insert("P2", mat_rows(3, 4, rect.p2.transpose().as_slice()));
        map.insert("Q", mat_rows(4, 4, rect.q.transpose().as_slice()));
    }
    map
}

/// Writes a stereo calibration; `.xml` paths get XML, others YAML.
pub fn write_stereo(path: impl AsRef<Path>, calib: &StereoCalibration) -> Result<(), IoError> {
    let path = path.as_ref();
    write_stereo_as(path, calib, Format::from_path(path))
}

/// Writes a stereo calibration in `format`.
pub fn write_stereo_as(
    path: impl AsRef<Path>,
    calib: &StereoCalibration,
    format: Format,
) -> Result<(), IoError> {
    filestorage::write(path, &stereo_to_map(calib), format)
}

fn mat_rows(rows: usize, cols: usize, data: &[f64]) -> Mat {
    Mat {
        rows,
        cols,
        dt: filestorage::MatType::F64,
        data: data.to_vec(),
    }
}

fn k_mat(k: &Intrinsics) -> Mat {
    mat_rows(3, 3, &k.to_matrix_rows())
}

fn d_mat(d: &Distortion) -> Mat {
    let v = d.to_opencv();
    mat_rows(1, v.len(), &v)
}

fn shape_error(doc: &Document, key: &str, expected: String, m: &Mat) -> IoError {
    IoError::WrongShape {
        path: doc.path.clone(),
        key: key.to_owned(),
        line: doc.line_of(key),
        expected,
        got: format!("{} x {} x {} channel(s)", m.rows, m.cols, m.dt.channels),
    }
}

/// The row-major data of a single-channel `rows x cols` matrix under `key`; with
/// `either_orientation` a vector may also be stored transposed (`1 x 3` for `3 x 1`).
fn fixed(
    doc: &Document,
    key: &str,
    rows: usize,
    cols: usize,
    either_orientation: bool,
) -> Result<Vec<f64>, IoError> {
    let m = doc.mat(key)?;
    let ok = m.dt.channels == 1
        && ((m.rows == rows && m.cols == cols)
            || (either_orientation && m.rows == cols && m.cols == rows));
    if !ok {
        return Err(shape_error(
            doc,
            key,
            format!("{rows} x {cols}, one channel"),
            m,
        ));
    }
    Ok(m.data.clone())
}

fn intrinsics(doc: &Document, key: &str) -> Result<Intrinsics, IoError> {
    let data = fixed(doc, key, 3, 3, false)?;
    let mut k = [0.0; 9];
    k.copy_from_slice(data.get(..9).unwrap_or(&[0.0; 9]));
    Intrinsics::from_matrix_rows(&k).map_err(|source| IoError::InvalidCamera {
        path: doc.path.clone(),
        key: key.to_owned(),
        line: doc.line_of(key),
        source,
    })
}

fn distortion(doc: &Document, key: &str) -> Result<Distortion, IoError> {
    let m = doc.mat(key)?;
    if m.dt.channels != 1 || (m.rows > 1 && m.cols > 1) {
        return Err(shape_error(
            doc,
            key,
            "1 x N or N x 1, one channel".to_owned(),
            m,
        ));
    }
    Distortion::from_opencv(&m.data).map_err(|source| IoError::InvalidCamera {
        path: doc.path.clone(),
        key: key.to_owned(),
        line: doc.line_of(key),
        source,
    })
}

fn pixels(doc: &Document, key: &str, v: Option<f64>) -> Result<u32, IoError> {
    match v {
        Some(v) if v.fract() == 0.0 && v >= 1.0 && v <= f64::from(u32::MAX) => Ok(v as u32),
        _ => Err(doc.wrong_type(key, "a positive integer number of pixels")),
    }
}

/// `(width, height)` from `image_width`/`image_height` or `image_size`/`imageSize`.
fn image_size(doc: &Document) -> Result<Option<(u32, u32)>, IoError> {
    if doc.get("image_width").is_some() || doc.get("image_height").is_some() {
        let w = pixels(
            doc,
            "image_width",
            doc.require("image_width")?.as_i64().map(|v| v as f64),
        )?;
        let h = pixels(
            doc,
            "image_height",
            doc.require("image_height")?.as_i64().map(|v| v as f64),
        )?;
        return Ok(Some((w, h)));
    }
    for key in ["image_size", "imageSize"] {
        let Some(node) = doc.get(key) else { continue };
        let values: Option<Vec<f64>> = match node {
            Node::Seq(Seq { items, .. }) => items.iter().map(Node::as_f64).collect(),
            Node::Mat(m) if m.dt.channels == 1 || m.dt.channels == 2 => Some(m.data.clone()),
            _ => None,
        };
        return match values.as_deref() {
            Some(&[w, h]) => Ok(Some((
                pixels(doc, key, Some(w))?,
                pixels(doc, key, Some(h))?,
            ))),
            _ => Err(doc.wrong_type(key, "[ width, height ]")),
        };
    }
    Ok(None)
}
