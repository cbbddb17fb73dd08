//! `visnav.calib`: chessboard corners (visnav-detect's `chessboard`) and camera calibration
//! compatible with `cv2.calibrateCamera` (visnav-calib's `calibrate_mono`, what
//! `visnav calibrate mono` runs).

use crate::arrays::{Grey, ImageArg, array2, points};
use crate::camera::Camera;
use crate::errors::{failure, invalid};
use nalgebra::{Point2, Point3};
use numpy::{PyArray1, PyArrayMethods};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use std::path::PathBuf;
use visnav_calib::{
    BoardFinder, BoardSpec, BoardView, CameraOptions, DistortionModel, Lens, MonoCalibration,
    MonoOptions, OutlierPolicy, calibrate_mono,
};
use visnav_detect::chessboard::{ChessboardConfig, ChessboardDetector, PatternSize};
use visnav_image::Image;

/// `cv2.findChessboardCorners(image, (cols, rows))`: `(found, corners)`, corners an (N, 2)
/// float32 array (OpenCV 5.1's shape) of the inner corners in OpenCV's order, refined to their
/// saddle points, or `None` when the whole board is not seen. `cv2.drawChessboardCorners` and
/// `cv2.calibrateCamera` take them.
///
/// Example:
///     >>> found, corners = visnav.calib.find_chessboard_corners(grey, (9, 6))
///     >>> cv2.drawChessboardCorners(image, (9, 6), corners, found)
#[pyfunction]
fn find_chessboard_corners<'py>(
    py: Python<'py>,
    image: &Bound<'py, PyAny>,
    pattern_size: (u32, u32),
) -> PyResult<(bool, Option<Bound<'py, numpy::PyArray2<f32>>>)> {
    let pattern = PatternSize {
        cols: pattern_size.0,
        rows: pattern_size.1,
    };
    pattern.validate().map_err(invalid)?;
    let arg = ImageArg::extract(image, "image")?;
    let data = arg.data()?;
    let shape = arg.shape;
    let corners = py
        .detach(|| -> anyhow::Result<Option<Vec<Point2<f64>>>> {
            let grey = Grey::new(data, shape)?;
            let mut detector = ChessboardDetector::new(ChessboardConfig::default())?;
            Ok(detector.find(&grey.view(), pattern)?)
        })
        .map_err(failure)?;
    match corners {
        None => Ok((false, None)),
        Some(c) => {
            let flat: Vec<f32> = c.iter().flat_map(|p| [p.x as f32, p.y as f32]).collect();
            let n = c.len();
            Ok((true, Some(PyArray1::from_vec(py, flat).reshape([n, 2])?)))
        }
    }
}

/// A view's `(rvec, tvec)`.
type PoseArrays<'py> = (Bound<'py, PyArray1<f64>>, Bound<'py, PyArray1<f64>>);

/// A camera calibration's result.
///
/// Example:
///     >>> cal = visnav.calib.calibrate_images(paths, "chessboard:9x6:0.025")
///     >>> cal.rms_px, cal.std_dev["fx"], cal.per_view_rms_px
///     >>> visnav.camera.write("cam.yml", cal.camera)
#[pyclass(module = "visnav.calib", frozen)]
pub(crate) struct Calibration {
    inner: MonoCalibration,
    model: DistortionModel,
    camera: Camera,
}

#[pymethods]
impl Calibration {
    /// RMS reprojection error over every corner used, pixels (`calibrateCamera`'s return).
    #[getter]
    fn rms_px(&self) -> f64 {
        self.inner.rms_px
    }

    /// The calibrated camera.
    #[getter]
    fn camera(&self) -> Camera {
        self.camera.clone()
    }

    /// The camera matrix K, 3x3.
    #[getter]
    fn camera_matrix<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, numpy::PyArray2<f64>>> {
        array2(
            py,
            self.camera.model.intrinsics.to_matrix_rows().to_vec(),
            3,
            3,
        )
    }

    /// OpenCV's distortion vector.
    #[getter]
    fn dist_coeffs<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_vec(py, self.camera.model.distortion.to_opencv())
    }

    /// Per view as given: its RMS error, pixels, or `None` for a view without a board or
    /// rejected as uninformative.
    #[getter]
    fn per_view_rms_px(&self) -> Vec<Option<f64>> {
        self.inner.per_view_rms_px.clone()
    }

    /// Per view as given: `(rvec, tvec)` camera_from_board ((3,) radians, (3,) metres), as
    /// OpenCV's `rvecs[i]`, `tvecs[i]`, or `None`.
    #[getter]
    fn poses<'py>(&self, py: Python<'py>) -> Vec<Option<PoseArrays<'py>>> {
        self.inner
            .poses
            .iter()
            .map(|p| {
                p.map(|p| {
                    (
                        PyArray1::from_vec(py, p.rvec.iter().copied().collect()),
                        PyArray1::from_vec(py, p.tvec.iter().copied().collect()),
                    )
                })
            })
            .collect()
    }

    /// Standard deviations of the estimated parameters, by name (`fx`, `fy`, `cx`, `cy`,
    /// `k1`, ...).
    #[getter]
    fn std_dev<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for (i, name) in visnav_calib::model::parameter_names(self.model)
            .iter()
            .enumerate()
        {
            if *name == "skew" {
                continue;
            }
            if let Some(v) = self.inner.std_dev.get(i) {
                d.set_item(*name, *v)?;
            }
        }
        Ok(d)
    }

    /// Indices of the views used.
    #[getter]
    fn views_used(&self) -> Vec<usize> {
        self.inner.views_used.clone()
    }

    /// Corners used in all.
    #[getter]
    fn corners_used(&self) -> usize {
        self.inner.corners_used
    }

    /// Corners rejected as outliers: `(view, id, error_px)` each.
    #[getter]
    fn rejected_corners(&self) -> Vec<(usize, u32, f64)> {
        self.inner
            .rejected_corners
            .iter()
            .map(|c| (c.view, c.id, c.error_px))
            .collect()
    }

    fn __repr__(&self) -> String {
        format!(
            "visnav.calib.Calibration(rms_px={:.4}, views_used={}, camera={})",
            self.inner.rms_px,
            self.inner.views_used.len(),
            self.camera.__repr__()
        )
    }
}

fn distortion_model(name: &str) -> PyResult<DistortionModel> {
    match name {
        "standard" => Ok(DistortionModel::Standard),
        "rational" => Ok(DistortionModel::Rational),
        "thin_prism" => Ok(DistortionModel::ThinPrism),
        "tilted" => Ok(DistortionModel::Tilted),
        "none" => Ok(DistortionModel::None),
        other => Err(PyValueError::new_err(format!(
            "model must be \"standard\" (5 coefficients), \"rational\" (8), \"thin_prism\" \
             (12), \"tilted\" (14) or \"none\", got {other:?} (the fisheye model is not in the \
             Python package yet: use `visnav calibrate mono --fisheye`)"
        ))),
    }
}

/// The calibration options, as the CLI's flags make them.
#[derive(Clone, Copy)]
struct Options {
    model: DistortionModel,
    fix_aspect_ratio: bool,
    fix_principal_point: bool,
    zero_tangent: bool,
    fix_k3: bool,
    keep_outliers: bool,
}

impl Options {
    fn mono(&self) -> MonoOptions {
        let mut fix_radial = [false; 6];
        fix_radial[2] = self.fix_k3;
        MonoOptions {
            camera: CameraOptions {
                distortion: self.model,
                fix_principal_point: self.fix_principal_point,
                fix_aspect_ratio: self.fix_aspect_ratio,
                zero_tangent: self.zero_tangent,
                fix_radial,
                estimate_skew: false,
            },
            outliers: if self.keep_outliers {
                OutlierPolicy::KEEP_ALL
            } else {
                OutlierPolicy::default()
            },
            ..MonoOptions::default()
        }
    }
}

fn solve(views: &[BoardView], size: (u32, u32), options: Options) -> PyResult<Calibration> {
    let mono = options.mono();
    mono.validate().map_err(invalid)?;
    let inner = calibrate_mono(views, size, &mono).map_err(failure)?;
    let camera = match inner.camera {
        Lens::Standard(model) => Camera { model },
        Lens::Fisheye(_) => {
            return Err(failure(anyhow::anyhow!(
                "a fisheye result where a standard model was asked for"
            )));
        }
    };
    Ok(Calibration {
        inner,
        model: options.model,
        camera,
    })
}

/// `cv2.calibrateCamera(object_points, image_points, image_size)`: one (N, 3) array of board
/// points (metres, z = 0) and one (N, 2) array of their pixels per view. Corners beyond 4
/// sigma and views adding under 0.2 nats are rejected and the problem solved again, unless
/// `keep_outliers` (OpenCV keeps everything).
///
/// Example:
///     >>> cal = visnav.calib.calibrate_camera(objpoints, imgpoints, (640, 480))
///     >>> cal.rms_px, cal.camera_matrix, cal.dist_coeffs
#[pyfunction]
#[pyo3(signature = (object_points, image_points, image_size, *, model = "standard",
    fix_aspect_ratio = false, fix_principal_point = false, zero_tangent = false, fix_k3 = false,
    keep_outliers = false))]
fn calibrate_camera(
    py: Python<'_>,
    object_points: &Bound<'_, PyAny>,
    image_points: &Bound<'_, PyAny>,
    image_size: (u32, u32),
    model: &str,
    fix_aspect_ratio: bool,
    fix_principal_point: bool,
    zero_tangent: bool,
    fix_k3: bool,
    keep_outliers: bool,
) -> PyResult<Calibration> {
    let options = Options {
        model: distortion_model(model)?,
        fix_aspect_ratio,
        fix_principal_point,
        zero_tangent,
        fix_k3,
        keep_outliers,
    };
    let objects: Vec<Bound<'_, PyAny>> = object_points.try_iter()?.collect::<PyResult<_>>()?;
    let images: Vec<Bound<'_, PyAny>> = image_points.try_iter()?.collect::<PyResult<_>>()?;
    if objects.len() != images.len() {
        return Err(PyValueError::new_err(format!(
            "object_points has {} views and image_points {}",
            objects.len(),
            images.len()
        )));
    }
    let mut views = Vec::with_capacity(objects.len());
    for (i, (o, p)) in objects.iter().zip(&images).enumerate() {
        let board: Vec<Point3<f64>> = points::<3>(o, &format!("object_points[{i}]"))?
            .iter()
            .map(|q| Point3::new(q[0], q[1], q[2]))
            .collect();
        let px: Vec<Point2<f64>> = points::<2>(p, &format!("image_points[{i}]"))?
            .iter()
            .map(|q| Point2::new(q[0], q[1]))
            .collect();
        if board.len() != px.len() {
            return Err(PyValueError::new_err(format!(
                "view {i}: {} object points but {} image points",
                board.len(),
                px.len()
            )));
        }
        views.push(BoardView::from_points(&board, &px).map_err(invalid)?);
    }
    py.detach(|| solve(&views, image_size, options))
}

/// An image argument: a uint8 array, or a path read as the CLI reads it (grey, the `image`
/// crate's decoders).
enum ImageSource {
    Pixels(Image<u8>),
    Path(PathBuf),
}

/// Copies the pixels of one image argument (the board search runs over all of them without
/// the GIL).
fn image_source(obj: &Bound<'_, PyAny>, i: usize) -> PyResult<ImageSource> {
    if let Ok(path) = obj.extract::<PathBuf>() {
        return Ok(ImageSource::Path(path));
    }
    let what = format!("images[{i}]");
    let arg = ImageArg::extract(obj, &what)?;
    let grey = Grey::new(arg.data()?, arg.shape).map_err(failure)?;
    Ok(ImageSource::Pixels(visnav_image::Image::from_view(
        &grey.view(),
    )))
}

/// `visnav calibrate mono`: finds the board `board` ("chessboard:COLSxROWS:SQUARE_M", inner
/// corners and square in metres, or "charuco:SXxSY:SQUARE_M:MARKER_M:DICT") in each image (a
/// uint8 array or a path) and calibrates. Images without the board get `None` in the
/// per-view results.
///
/// Example:
///     >>> cal = visnav.calib.calibrate_images(sorted(glob.glob("left*.jpg")), "chessboard:9x6:0.025")
///     >>> visnav.camera.write("left.yml", cal.camera)
#[pyfunction]
#[pyo3(signature = (images, board, *, model = "standard", fix_aspect_ratio = false,
    fix_principal_point = false, zero_tangent = false, fix_k3 = false, keep_outliers = false))]
fn calibrate_images(
    py: Python<'_>,
    images: &Bound<'_, PyAny>,
    board: &str,
    model: &str,
    fix_aspect_ratio: bool,
    fix_principal_point: bool,
    zero_tangent: bool,
    fix_k3: bool,
    keep_outliers: bool,
) -> PyResult<Calibration> {
    let options = Options {
        model: distortion_model(model)?,
        fix_aspect_ratio,
        fix_principal_point,
        zero_tangent,
        fix_k3,
        keep_outliers,
    };
    let spec = BoardSpec::parse(board).map_err(invalid)?;
    if !images.is_instance_of::<PyList>() && images.extract::<String>().is_ok() {
        return Err(PyTypeError::new_err(
            "images must be a list of arrays or paths, not one string",
        ));
    }
    let sources: Vec<ImageSource> = images
        .try_iter()?
        .enumerate()
        .map(|(i, obj)| image_source(&obj?, i))
        .collect::<PyResult<_>>()?;
    py.detach(|| -> PyResult<Calibration> {
        let mut finder = BoardFinder::new(&spec).map_err(invalid)?;
        let mut views = Vec::with_capacity(sources.len());
        let mut size: Option<(u32, u32)> = None;
        for (i, source) in sources.iter().enumerate() {
            let loaded;
            let image = match source {
                ImageSource::Pixels(p) => p,
                ImageSource::Path(path) => {
                    loaded = visnav_image::load_gray_u8(path).map_err(|e| {
                        failure(
                            anyhow::Error::from(e).context(format!("reading {}", path.display())),
                        )
                    })?;
                    &loaded
                }
            };
            match size {
                None => size = Some(image.size()),
                Some(s) if s != image.size() => {
                    return Err(PyValueError::new_err(format!(
                        "images[{i}] is {}x{} but images[0] is {}x{}: calibrate one camera at \
                         one resolution",
                        image.width(),
                        image.height(),
                        s.0,
                        s.1
                    )));
                }
                Some(_) => {}
            }
            let found = finder.find(&image.view()).map_err(failure)?;
            views.push(found.map(|f| f.view));
        }
        let size = size.ok_or_else(|| PyValueError::new_err("images is empty"))?;
        // Only views with a board go to the solver; results are re-indexed to all images.
        let index: Vec<usize> = (0..views.len()).filter(|&i| views[i].is_some()).collect();
        let usable: Vec<BoardView> = views.iter().flatten().cloned().collect();
        let mut cal = solve(&usable, size, options)?;
        reindex(&mut cal.inner, &index, views.len());
        Ok(cal)
    })
}

/// Re-indexes a calibration's per-view lists from the views with a board to all images (as
/// the CLI reports them).
fn reindex(cal: &mut MonoCalibration, index: &[usize], total: usize) {
    let mut rms = vec![None; total];
    let mut poses = vec![None; total];
    for (k, &i) in index.iter().enumerate() {
        if let (Some(r), Some(p)) = (rms.get_mut(i), poses.get_mut(i)) {
            *r = cal.per_view_rms_px.get(k).copied().flatten();
            *p = cal.poses.get(k).copied().flatten();
        }
    }
    cal.per_view_rms_px = rms;
    cal.poses = poses;
    let at = |v: usize| index.get(v).copied().unwrap_or(v);
    for v in &mut cal.views_used {
        *v = at(*v);
    }
    for c in &mut cal.rejected_corners {
        c.view = at(c.view);
    }
    for v in &mut cal.rejected_views {
        v.view = at(v.view);
    }
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Calibration>()?;
    m.add_function(wrap_pyfunction!(find_chessboard_corners, m)?)?;
    m.add_function(wrap_pyfunction!(calibrate_camera, m)?)?;
    m.add_function(wrap_pyfunction!(calibrate_images, m)?)?;
    Ok(())
}
