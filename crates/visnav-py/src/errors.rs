//! Rust errors as Python exceptions: `ValueError` for arguments the library rejects before it
//! starts (settings out of range, unknown names), `visnav.VisnavError` for what fails during a
//! computation or while reading a file, each with the Rust message.

use pyo3::PyErr;
use pyo3::exceptions::PyValueError;

pyo3::create_exception!(
    visnav,
    VisnavError,
    pyo3::exceptions::PyException,
    "A VisNav computation or file read failed; the message is the Rust error's."
);

/// A computation's or a file's error, with its whole chain of causes.
pub(crate) fn failure(e: impl Into<anyhow::Error>) -> PyErr {
    VisnavError::new_err(format!("{:#}", e.into()))
}

/// An argument the library rejected (a setting out of range, an unknown name).
pub(crate) fn invalid(e: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(e.to_string())
}
