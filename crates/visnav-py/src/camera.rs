//! `visnav.camera`: the OpenCV camera model (pinhole, Brown-Conrady distortion) with
//! projection and undistortion (visnav-geom), and its files: OpenCV FileStorage YAML/XML and
//! ROS `camera_info` (visnav-io).

use crate::arrays::{Grey, ImageArg, array2, image_array, matrix3, points, points_array, vector};
use crate::errors::{failure, invalid};
use nalgebra::{Matrix3, Point2, Point3, Vector3};
use numpy::PyArray1;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use std::path::PathBuf;
use visnav_geom::{CameraModel, Distortion, Intrinsics};
use visnav_io::Format;

/// A calibrated camera: image size, intrinsics and OpenCV's distortion coefficients (k1 k2 p1
/// p2 k3, and the rational, thin-prism and tilt terms when present).
///
/// Example:
///     >>> cam = visnav.camera.Camera.from_matrix(K, dist, width=640, height=480)
///     >>> cam.project(numpy.array([[0.1, 0.0, 2.0]]))   # (N, 3) metres -> (N, 2) pixels
#[pyclass(module = "visnav.camera", frozen, from_py_object)]
#[derive(Clone)]
pub(crate) struct Camera {
    pub(crate) model: CameraModel,
}

fn format_arg(format: Option<&str>, path: &std::path::Path) -> PyResult<Format> {
    match format {
        None => Ok(Format::from_path(path)),
        Some("yaml") => Ok(Format::Yaml),
        Some("yaml1.0") => Ok(Format::YamlV1_0),
        Some("xml") => Ok(Format::Xml),
        Some(other) => Err(PyValueError::new_err(format!(
            "format must be \"yaml\" (OpenCV 5), \"yaml1.0\" (OpenCV 3/4), \"xml\" or None (by \
             the file's extension), got {other:?}"
        ))),
    }
}

fn rows3(m: &Matrix3<f64>) -> Vec<f64> {
    (0..3)
        .flat_map(|i| (0..3).map(move |j| m[(i, j)]))
        .collect()
}

#[pymethods]
impl Camera {
    /// A camera from its focal lengths and principal point (pixels), image size, OpenCV's
    /// distortion vector (length 0, 4, 5, 8, 12 or 14; default none) and skew.
    #[new]
    #[pyo3(signature = (fx, fy, cx, cy, width, height, dist_coeffs = None, skew = 0.0))]
    fn new(
        fx: f64,
        fy: f64,
        cx: f64,
        cy: f64,
        width: u32,
        height: u32,
        dist_coeffs: Option<&Bound<'_, PyAny>>,
        skew: f64,
    ) -> PyResult<Self> {
        let coeffs = match dist_coeffs {
            Some(d) => vector(d, "dist_coeffs")?,
            None => Vec::new(),
        };
        let model = CameraModel::new(
            width,
            height,
            Intrinsics {
                fx,
                fy,
                cx,
                cy,
                skew,
            },
            Distortion::from_opencv(&coeffs).map_err(invalid)?,
        )
        .map_err(invalid)?;
        Ok(Self { model })
    }

    /// A camera from OpenCV's 3x3 camera matrix and distortion vector, as `cv2.calibrateCamera`
    /// returns them.
    #[staticmethod]
    #[pyo3(signature = (camera_matrix, dist_coeffs, width, height))]
    fn from_matrix(
        camera_matrix: &Bound<'_, PyAny>,
        dist_coeffs: Option<&Bound<'_, PyAny>>,
        width: u32,
        height: u32,
    ) -> PyResult<Self> {
        let k = matrix3(camera_matrix, "camera_matrix")?;
        let coeffs = match dist_coeffs {
            Some(d) => vector(d, "dist_coeffs")?,
            None => Vec::new(),
        };
        Ok(Self {
            model: CameraModel::from_opencv(width, height, &k, &coeffs).map_err(invalid)?,
        })
    }

    /// Image width, pixels.
    #[getter]
    fn width(&self) -> u32 {
        self.model.width
    }

    /// Image height, pixels.
    #[getter]
    fn height(&self) -> u32 {
        self.model.height
    }

    /// `(width, height)`, as OpenCV's `imageSize`.
    #[getter]
    fn image_size(&self) -> (u32, u32) {
        (self.model.width, self.model.height)
    }

    /// Focal length along x, pixels.
    #[getter]
    fn fx(&self) -> f64 {
        self.model.intrinsics.fx
    }

    /// Focal length along y, pixels.
    #[getter]
    fn fy(&self) -> f64 {
        self.model.intrinsics.fy
    }

    /// Principal point x, pixels.
    #[getter]
    fn cx(&self) -> f64 {
        self.model.intrinsics.cx
    }

    /// Principal point y, pixels.
    #[getter]
    fn cy(&self) -> f64 {
        self.model.intrinsics.cy
    }

    /// The 3x3 camera matrix K, float64.
    #[getter]
    fn camera_matrix<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, numpy::PyArray2<f64>>> {
        array2(py, self.model.intrinsics.to_matrix_rows().to_vec(), 3, 3)
    }

    /// OpenCV's distortion vector (5 coefficients, or 8, 12, 14 for the longer models).
    #[getter]
    fn dist_coeffs<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_vec(py, self.model.distortion.to_opencv())
    }

    /// Pixels of points in the camera frame: (N, 3) metres -> (N, 2) float64, OpenCV's
    /// `projectPoints` model with rvec = tvec = 0. A point at or behind the camera (z <= 0)
    /// is a `ValueError`, not a meaningless pixel.
    fn project<'py>(
        &self,
        py: Python<'py>,
        points_in_camera: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, numpy::PyArray2<f64>>> {
        let pts = points::<3>(points_in_camera, "points_in_camera")?;
        let model = self.model;
        let px = py
            .detach(|| -> Result<Vec<[f64; 2]>, visnav_geom::GeomError> {
                pts.iter()
                    .map(|p| {
                        model
                            .project(&Point3::new(p[0], p[1], p[2]))
                            .map(|q| [q.x, q.y])
                    })
                    .collect()
            })
            .map_err(invalid)?;
        points_array(py, &px)
    }

    /// `cv2.projectPoints(object_points, rvec, tvec, K, dist)`: (N, 3) points of a frame whose
    /// pose camera_from_object is (rvec, tvec) -> (N, 2) pixels.
    fn project_points<'py>(
        &self,
        py: Python<'py>,
        object_points: &Bound<'py, PyAny>,
        rvec: &Bound<'py, PyAny>,
        tvec: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, numpy::PyArray2<f64>>> {
        let pts: Vec<Point3<f64>> = points::<3>(object_points, "object_points")?
            .iter()
            .map(|p| Point3::new(p[0], p[1], p[2]))
            .collect();
        let r = vector3(rvec, "rvec")?;
        let t = vector3(tvec, "tvec")?;
        let model = self.model;
        let px = py
            .detach(|| model.project_points(&pts, &r, &t))
            .map_err(invalid)?;
        let px: Vec<[f64; 2]> = px.iter().map(|p| [p.x, p.y]).collect();
        points_array(py, &px)
    }

    /// `cv2.undistortPoints(pixels, K, dist, R=R, P=P)` with a converged solver: (N, 2)
    /// distorted pixels -> (N, 2) undistorted normalized coordinates, or pixels of the camera
    /// matrix `P` (3x3, or the left 3x3 of a 3x4 projection) when given.
    #[pyo3(signature = (pixels, R = None, P = None))]
    #[allow(non_snake_case, reason = "OpenCV's argument names")]
    fn undistort_points<'py>(
        &self,
        py: Python<'py>,
        pixels: &Bound<'py, PyAny>,
        R: Option<&Bound<'py, PyAny>>,
        P: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, numpy::PyArray2<f64>>> {
        let px: Vec<Point2<f64>> = points::<2>(pixels, "pixels")?
            .iter()
            .map(|p| Point2::new(p[0], p[1]))
            .collect();
        let r = R
            .map(|m| matrix3(m, "R").map(|v| Matrix3::from_row_slice(&v)))
            .transpose()?;
        let p = P.map(|m| projection3(m)).transpose()?;
        let model = self.model;
        let out = py
            .detach(|| model.undistort_points(&px, r.as_ref(), p.as_ref()))
            .map_err(failure)?;
        let out: Vec<[f64; 2]> = out.iter().map(|q| [q.x, q.y]).collect();
        points_array(py, &out)
    }

    /// `cv2.undistort(image, K, dist)`: the image as a distortion-free camera with the same K
    /// would see it (bilinear, black outside). uint8 grey or BGR in; grey out.
    fn undistort_image<'py>(
        &self,
        py: Python<'py>,
        image: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, numpy::PyArray2<u8>>> {
        let arg = ImageArg::extract(image, "image")?;
        if arg.shape.size() != (self.model.width, self.model.height) {
            return Err(PyValueError::new_err(format!(
                "image is {}x{}, the camera {}x{}",
                arg.shape.width, arg.shape.height, self.model.width, self.model.height
            )));
        }
        let data = arg.data()?;
        let shape = arg.shape;
        let model = self.model;
        let out = py
            .detach(|| -> anyhow::Result<visnav_image::Image<u8>> {
                let grey = Grey::new(data, shape)?;
                let map = visnav_geom::init_undistort_rectify_map(
                    &model,
                    None,
                    &model.k(),
                    shape.size(),
                )?;
                let mut out = visnav_image::Image::new(map.width, map.height, 1)?;
                visnav_image::remap(
                    &grey.view(),
                    &mut out.view_mut(),
                    &map.map_x,
                    &map.map_y,
                    visnav_image::remap::Interpolation::Bilinear,
                    0,
                )?;
                Ok(out)
            })
            .map_err(failure)?;
        image_array(py, &out.view())
    }

    pub(crate) fn __repr__(&self) -> String {
        let i = &self.model.intrinsics;
        format!(
            "visnav.camera.Camera({}x{}, fx={:.3}, fy={:.3}, cx={:.3}, cy={:.3}, dist={:?})",
            self.model.width,
            self.model.height,
            i.fx,
            i.fy,
            i.cx,
            i.cy,
            self.model.distortion.to_opencv()
        )
    }

    fn __eq__(&self, other: &Self) -> bool {
        self.model == other.model
    }
}

fn vector3(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<Vector3<f64>> {
    match vector(obj, what)?.as_slice() {
        [x, y, z] => Ok(Vector3::new(*x, *y, *z)),
        v => Err(PyValueError::new_err(format!(
            "{what} must have 3 elements, got {}",
            v.len()
        ))),
    }
}

/// The left 3x3 of a 3x3 or 3x4 matrix.
fn projection3(obj: &Bound<'_, PyAny>) -> PyResult<Matrix3<f64>> {
    if let Ok(rows) = points::<4>(obj, "P")
        && let [a, b, c] = rows.as_slice()
    {
        return Ok(Matrix3::new(
            a[0], a[1], a[2], b[0], b[1], b[2], c[0], c[1], c[2],
        ));
    }
    Ok(Matrix3::from_row_slice(&matrix3(obj, "P")?))
}

/// Reads a mono calibration: OpenCV FileStorage YAML or XML (`camera_matrix`,
/// `distortion_coefficients`, image size; the spellings of OpenCV's samples and tutorials) or
/// a ROS `camera_info` YAML, told apart by content. `fallback_size` `(width, height)` is used
/// when the file has no image size.
///
/// Example:
///     >>> cam = visnav.camera.read("tutorial_camera_params.yml", fallback_size=(640, 480))
#[pyfunction]
#[pyo3(signature = (path, fallback_size = None))]
fn read(py: Python<'_>, path: PathBuf, fallback_size: Option<(u32, u32)>) -> PyResult<Camera> {
    let model = py
        .detach(|| {
            let opencv = match fallback_size {
                None => visnav_io::read_camera(&path),
                Some(size) => visnav_io::read_camera_with_fallback_size(&path, size),
            };
            // As `visnav camera show`: OpenCV's formats first, then ROS camera_info; the
            // OpenCV error is the more informative one when neither reads.
            opencv.or_else(|e| {
                visnav_io::read_ros_camera_info(&path)
                    .map(|i| i.camera)
                    .map_err(|_| e)
            })
        })
        .map_err(|e| {
            failure(
                anyhow::Error::from(e)
                    .context(format!("reading camera calibration {}", path.display())),
            )
        })?;
    Ok(Camera { model })
}

/// Writes a mono calibration in OpenCV's FileStorage format (what `cv2.FileStorage` reads
/// back): YAML (`%YAML 1.2`, OpenCV 5), "yaml1.0" (`%YAML:1.0`, OpenCV 3/4) or XML; by default
/// XML for a `.xml` path and YAML otherwise.
///
/// Example:
///     >>> visnav.camera.write("cam.yml", cam)
#[pyfunction]
#[pyo3(signature = (path, camera, format = None))]
fn write(py: Python<'_>, path: PathBuf, camera: &Camera, format: Option<&str>) -> PyResult<()> {
    let format = format_arg(format, &path)?;
    let model = camera.model;
    py.detach(|| visnav_io::write_camera_as(&path, &model, format))
        .map_err(failure)
}

/// Reads a ROS `camera_info` YAML: `(camera, camera_name)`.
///
/// Example:
///     >>> cam, name = visnav.camera.read_ros("left.yaml")
#[pyfunction]
fn read_ros(py: Python<'_>, path: PathBuf) -> PyResult<(Camera, String)> {
    let info = py
        .detach(|| visnav_io::read_ros_camera_info(&path))
        .map_err(failure)?;
    Ok((Camera { model: info.camera }, info.camera_name))
}

/// Writes a mono camera as a ROS `camera_info` YAML (`camera_calibration_parsers`' layout;
/// identity rectification, P = [K | 0]).
///
/// Example:
///     >>> visnav.camera.write_ros("left.yaml", cam, camera_name="left")
#[pyfunction]
#[pyo3(signature = (path, camera, camera_name = "camera"))]
fn write_ros(py: Python<'_>, path: PathBuf, camera: &Camera, camera_name: &str) -> PyResult<()> {
    let info = visnav_io::RosCameraInfo::mono(camera_name, camera.model);
    py.detach(|| visnav_io::write_ros_camera_info(&path, &info))
        .map_err(failure)
}

/// A stereo calibration as `cv2.stereoCalibrate` users save it: `K1 D1 K2 D2 R T`, where
/// `R`, `T` take a point from the left camera frame to the right one (right_from_left; T in
/// metres).
///
/// Example:
///     >>> stereo = visnav.camera.read_stereo("stereo.yml")
///     >>> stereo.left.camera_matrix, stereo.T
#[pyclass(module = "visnav.camera", frozen, from_py_object)]
#[derive(Clone)]
pub(crate) struct StereoCalibration {
    pub(crate) inner: visnav_io::StereoCalibration,
}

#[pymethods]
impl StereoCalibration {
    /// A stereo calibration from its two cameras (one image size) and right_from_left (R 3x3,
    /// T 3 metres).
    #[new]
    #[allow(non_snake_case, reason = "OpenCV's names")]
    fn new(
        left: &Camera,
        right: &Camera,
        R: &Bound<'_, PyAny>,
        T: &Bound<'_, PyAny>,
    ) -> PyResult<Self> {
        if (left.model.width, left.model.height) != (right.model.width, right.model.height) {
            return Err(PyValueError::new_err(
                "left and right cameras must have the same image size",
            ));
        }
        let r = Matrix3::from_row_slice(&matrix3(R, "R")?);
        let t = vector3(T, "T")?;
        // Checked as the localizer will use it (a rotation, a non-zero baseline).
        visnav_geom::StereoRig::from_r_t(left.model, right.model, &r, &t).map_err(invalid)?;
        Ok(Self {
            inner: visnav_io::StereoCalibration {
                image_size: Some((left.model.width, left.model.height)),
                k1: left.model.intrinsics,
                d1: left.model.distortion,
                k2: right.model.intrinsics,
                d2: right.model.distortion,
                r,
                t,
                rectification: None,
            },
        })
    }

    /// The left camera (`None` when the file has no image size).
    #[getter]
    fn left(&self) -> Option<Camera> {
        self.inner.left().map(|model| Camera { model })
    }

    /// The right camera (`None` when the file has no image size).
    #[getter]
    fn right(&self) -> Option<Camera> {
        self.inner.right().map(|model| Camera { model })
    }

    /// `(width, height)`, or `None` when the file has none.
    #[getter]
    fn image_size(&self) -> Option<(u32, u32)> {
        self.inner.image_size
    }

    /// Rotation right_from_left, 3x3.
    #[getter(R)]
    fn r<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, numpy::PyArray2<f64>>> {
        array2(py, rows3(&self.inner.r), 3, 3)
    }

    /// Translation right_from_left, (3,) metres.
    #[getter(T)]
    fn t<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let t = self.inner.t;
        PyArray1::from_vec(py, vec![t.x, t.y, t.z])
    }

    /// Distance between the camera centres, metres.
    #[getter]
    fn baseline_m(&self) -> f64 {
        self.inner.baseline_m()
    }

    fn __repr__(&self) -> String {
        format!(
            "visnav.camera.StereoCalibration(image_size={:?}, baseline_m={:.4})",
            self.inner.image_size,
            self.inner.baseline_m()
        )
    }
}

/// Reads a stereo calibration (YAML or XML): `K1 D1 K2 D2 R T` (or `M1 M2`), with
/// `R1 R2 P1 P2 Q` when rectified.
///
/// Example:
///     >>> stereo = visnav.camera.read_stereo("stereo.yml")
///     >>> stereo.baseline_m
#[pyfunction]
fn read_stereo(py: Python<'_>, path: PathBuf) -> PyResult<StereoCalibration> {
    let inner = py
        .detach(|| visnav_io::read_stereo(&path))
        .map_err(failure)?;
    Ok(StereoCalibration { inner })
}

/// Writes a stereo calibration (`K1 D1 K2 D2 R T`); format as `write`.
///
/// Example:
///     >>> visnav.camera.write_stereo("stereo.yml", visnav.camera.StereoCalibration(left, right, R, T))
#[pyfunction]
#[pyo3(signature = (path, stereo, format = None))]
fn write_stereo(
    py: Python<'_>,
    path: PathBuf,
    stereo: &StereoCalibration,
    format: Option<&str>,
) -> PyResult<()> {
    let format = format_arg(format, &path)?;
    let inner = stereo.inner;
    py.detach(|| visnav_io::write_stereo_as(&path, &inner, format))
        .map_err(failure)
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Camera>()?;
    m.add_class::<StereoCalibration>()?;
    m.add_function(wrap_pyfunction!(read, m)?)?;
    m.add_function(wrap_pyfunction!(write, m)?)?;
    m.add_function(wrap_pyfunction!(read_ros, m)?)?;
    m.add_function(wrap_pyfunction!(write_ros, m)?)?;
    m.add_function(wrap_pyfunction!(read_stereo, m)?)?;
    m.add_function(wrap_pyfunction!(write_stereo, m)?)?;
    Ok(())
}
