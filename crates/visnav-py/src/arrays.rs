//! NumPy arrays in and out: images (uint8 grey `HxW` or BGR `HxWx3`) borrowed without a copy
//! when C-contiguous, points as float64 `(N, k)` (float32, any shape ending in `k` and Python
//! sequences accepted), and results as new arrays in OpenCV's shapes.
//!
//! Every check happens here, before any computation, so that bad input is a `TypeError` or
//! `ValueError` naming the argument and what was expected, and the Rust code below only ever
//! sees images and points it accepts.

use numpy::{
    PyArray1, PyArray2, PyArrayDescrMethods, PyArrayDyn, PyArrayMethods, PyReadonlyArrayDyn,
    PyUntypedArray, PyUntypedArrayMethods,
};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use visnav_image::{Image, ImageView};

/// The size and channel count of an image argument (what crosses into code without the GIL,
/// with the pixel slice).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct ImageShape {
    /// Width, pixels.
    pub width: u32,
    /// Height, pixels.
    pub height: u32,
    /// 1 (grey) or 3 (BGR).
    pub channels: u32,
}

impl ImageShape {
    /// `(width, height)`.
    pub fn size(&self) -> (u32, u32) {
        (self.width, self.height)
    }
}

/// A uint8 image argument, borrowed from its NumPy array (no copy).
pub(crate) struct ImageArg<'py> {
    array: PyReadonlyArrayDyn<'py, u8>,
    /// Its size and channels.
    pub shape: ImageShape,
}

fn type_name(obj: &Bound<'_, PyAny>) -> String {
    obj.get_type()
        .name()
        .map(|n| n.to_string())
        .unwrap_or_else(|_| "?".to_owned())
}

fn shape_text(shape: &[usize]) -> String {
    let parts: Vec<String> = shape.iter().map(usize::to_string).collect();
    if parts.len() == 1 {
        format!("({},)", parts[0])
    } else {
        format!("({})", parts.join(", "))
    }
}

/// A dimension as `u32`, or a `ValueError` for an image too large to address.
fn dim_u32(n: usize, what: &str) -> PyResult<u32> {
    u32::try_from(n).map_err(|_| PyValueError::new_err(format!("{what}: {n} pixels is too large")))
}

impl<'py> ImageArg<'py> {
    /// Checks `obj` is a non-empty, C-contiguous uint8 array of shape `HxW`, `HxWx1` or
    /// `HxWx3` (BGR, OpenCV's channel order) and borrows it.
    pub fn extract(obj: &Bound<'py, PyAny>, what: &str) -> PyResult<Self> {
        let untyped = obj.cast::<PyUntypedArray>().map_err(|_| {
            PyTypeError::new_err(format!(
                "{what} must be a numpy.ndarray of dtype uint8, got {}",
                type_name(obj)
            ))
        })?;
        let dtype = untyped.dtype();
        if !dtype.is_equiv_to(&numpy::dtype::<u8>(obj.py())) {
            return Err(PyTypeError::new_err(format!(
                "{what} must have dtype uint8 (8-bit grey or BGR), got {}; convert with \
                 cv2.convertScaleAbs or image.astype(numpy.uint8)",
                dtype
            )));
        }
        let shape = untyped.shape().to_vec();
        let channels = match shape.as_slice() {
            [_, _] => 1,
            [_, _, 1] => 1,
            [_, _, 3] => 3,
            _ => {
                return Err(PyValueError::new_err(format!(
                    "{what} must be HxW (grey) or HxWx3 (BGR), got shape {}",
                    shape_text(&shape)
                )));
            }
        };
        if shape[0] == 0 || shape[1] == 0 {
            return Err(PyValueError::new_err(format!(
                "{what} is empty (shape {})",
                shape_text(&shape)
            )));
        }
        if !untyped.is_c_contiguous() {
            return Err(PyValueError::new_err(format!(
                "{what} must be C-contiguous (a slice with a step, a transpose or a channel \
                 view is not); pass numpy.ascontiguousarray({what})"
            )));
        }
        let array = obj.cast::<PyArrayDyn<u8>>()?.readonly();
        Ok(Self {
            array,
            shape: ImageShape {
                width: dim_u32(shape[1], what)?,
                height: dim_u32(shape[0], what)?,
                channels,
            },
        })
    }

    /// The pixels, row-major, interleaved.
    pub fn data(&self) -> PyResult<&[u8]> {
        self.array
            .as_slice()
            .map_err(|e| PyValueError::new_err(format!("image is not contiguous: {e}")))
    }
}

/// A grey image made from an [`ImageArg`]'s pixels: the array itself when it is grey, a
/// converted copy (OpenCV's `COLOR_BGR2GRAY`, bit-identical) when it is BGR.
pub(crate) enum Grey<'a> {
    /// The caller's pixels.
    Borrowed(ImageView<'a, u8>),
    /// Converted from BGR.
    Converted(Image<u8>),
}

impl<'a> Grey<'a> {
    /// The grey image of `data` (`shape`, C order). Runs without the GIL.
    pub fn new(data: &'a [u8], shape: ImageShape) -> anyhow::Result<Self> {
        let view = ImageView::new(data, shape.width, shape.height, shape.channels)?;
        if shape.channels == 1 {
            return Ok(Self::Borrowed(view));
        }
        let mut grey = Image::new(shape.width, shape.height, 1)?;
        visnav_image::gray_from_bgr(&view, &mut grey.view_mut())?;
        Ok(Self::Converted(grey))
    }

    /// The grey view.
    pub fn view(&self) -> ImageView<'_, u8> {
        match self {
            Self::Borrowed(v) => *v,
            Self::Converted(i) => i.view(),
        }
    }
}

/// Points as `f64` rows of `k` coordinates: a float64 or float32 array whose last dimension is
/// `k` (`(N, k)`, `(N, 1, k)`, `(1, N, k)`, as OpenCV's functions take them; read in C order,
/// any strides) or a sequence that `numpy.asarray` makes into one.
pub(crate) fn points<const K: usize>(
    obj: &Bound<'_, PyAny>,
    what: &str,
) -> PyResult<Vec<[f64; K]>> {
    let py = obj.py();
    let owned;
    let array: &Bound<'_, PyAny> = if obj.cast::<PyUntypedArray>().is_ok() {
        obj
    } else {
        let np = py.import("numpy")?;
        owned = np.call_method1("asarray", (obj,)).map_err(|_| {
            PyTypeError::new_err(format!(
                "{what} must be a float64 array of shape (N, {K}), got {}",
                type_name(obj)
            ))
        })?;
        &owned
    };
    let untyped = array.cast::<PyUntypedArray>()?;
    let shape = untyped.shape().to_vec();
    if shape.last() != Some(&K) {
        return Err(PyValueError::new_err(format!(
            "{what} must have shape (N, {K}) (or (N, 1, {K})), got {}",
            shape_text(&shape)
        )));
    }
    let flat: Vec<f64> = if let Ok(a) = array.cast::<PyArrayDyn<f64>>() {
        let ro = a.readonly();
        match ro.as_slice() {
            Ok(s) => s.to_vec(),
            Err(_) => ro.as_array().iter().copied().collect(),
        }
    } else if let Ok(a) = array.cast::<PyArrayDyn<f32>>() {
        a.readonly()
            .as_array()
            .iter()
            .map(|&v| f64::from(v))
            .collect()
    } else if let Ok(a) = array.cast::<PyArrayDyn<i64>>() {
        a.readonly().as_array().iter().map(|&v| v as f64).collect()
    } else if let Ok(a) = array.cast::<PyArrayDyn<i32>>() {
        a.readonly()
            .as_array()
            .iter()
            .map(|&v| f64::from(v))
            .collect()
    } else {
        return Err(PyTypeError::new_err(format!(
            "{what} must be float64 (or float32), got dtype {}",
            untyped.dtype()
        )));
    };
    if flat.iter().any(|v| !v.is_finite()) {
        return Err(PyValueError::new_err(format!(
            "{what} has a NaN or infinite coordinate"
        )));
    }
    Ok(flat
        .chunks_exact(K)
        .map(|c| {
            let mut p = [0.0; K];
            p.copy_from_slice(c);
            p
        })
        .collect())
}

/// A 3x3 matrix from a float array of shape (3, 3) (or a nested sequence of that shape).
pub(crate) fn matrix3(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<[f64; 9]> {
    let bad = |shape: String| {
        PyValueError::new_err(format!("{what} must be a 3x3 matrix, got shape {shape}"))
    };
    let rows = points::<3>(obj, what).map_err(|e| {
        let shape = obj
            .getattr("shape")
            .and_then(|s| s.str().map(|s| s.to_string()))
            .unwrap_or_else(|_| e.to_string());
        bad(shape)
    })?;
    match rows.as_slice() {
        [a, b, c] => Ok([a[0], a[1], a[2], b[0], b[1], b[2], c[0], c[1], c[2]]),
        _ => Err(bad(format!("({}, 3)", rows.len()))),
    }
}

/// A float64 vector of any length (an array of any shape, read in C order, or a sequence).
pub(crate) fn vector(obj: &Bound<'_, PyAny>, what: &str) -> PyResult<Vec<f64>> {
    let np = obj.py().import("numpy")?;
    let column = np
        .call_method1("asarray", (obj,))
        .and_then(|a| a.call_method1("reshape", (-1, 1)))
        .map_err(|_| {
            PyTypeError::new_err(format!(
                "{what} must be a sequence of numbers, got {}",
                type_name(obj)
            ))
        })?;
    Ok(points::<1>(&column, what)?
        .into_iter()
        .map(|p| p[0])
        .collect())
}

/// A new `(rows, cols)` float64 array from row-major values.
pub(crate) fn array2<'py>(
    py: Python<'py>,
    values: Vec<f64>,
    rows: usize,
    cols: usize,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    PyArray1::from_vec(py, values).reshape([rows, cols])
}

/// A new `(N, K)` float64 array from points.
pub(crate) fn points_array<'py, const K: usize>(
    py: Python<'py>,
    pts: &[[f64; K]],
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    array2(py, pts.iter().flatten().copied().collect(), pts.len(), K)
}

/// A new `HxW` uint8 array holding a grey image's pixels.
pub(crate) fn image_array<'py>(
    py: Python<'py>,
    image: &ImageView<'_, u8>,
) -> PyResult<Bound<'py, PyArray2<u8>>> {
    let (w, h) = (image.width() as usize, image.height() as usize);
    let mut data = Vec::with_capacity(w * h);
    for row in image.rows() {
        data.extend_from_slice(row);
    }
    PyArray1::from_vec(py, data).reshape([h, w])
}
