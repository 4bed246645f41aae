//! Library errors as Python exceptions, each with the command line's one-line message, and
//! panics caught before they reach Python.

use std::panic::{AssertUnwindSafe, catch_unwind};

use pyo3::PyErr;
use pyo3::exceptions::{PyKeyboardInterrupt, PyOSError, PyRuntimeError, PyValueError};
use stbn_core::CoreError;
use stbn_io::IoError;

/// A generator's or builder's error: a bad argument (ValueError), or a cancelled run.
pub fn core(e: CoreError) -> PyErr {
    match e {
        CoreError::Cancelled => PyKeyboardInterrupt::new_err("generation cancelled"),
        e => PyValueError::new_err(e.to_string()),
    }
}

/// A file's error: OSError when the system refused (missing file, permissions), ValueError
/// when the file's content is wrong.
pub fn io(e: IoError) -> PyErr {
    match &e {
        IoError::Io { .. } => PyOSError::new_err(e.to_string()),
        _ => PyValueError::new_err(e.to_string()),
    }
}

/// An analysis's error (a shape it cannot measure, a bad parameter).
pub fn analysis(e: stbn_analysis::AnalysisError) -> PyErr {
    PyValueError::new_err(e.to_string())
}

/// A bad argument, named.
pub fn value(message: impl Into<String>) -> PyErr {
    PyValueError::new_err(message.into())
}

/// Runs `f`, turning a panic into RuntimeError so that none crosses into Python.
pub fn guarded<T>(f: impl FnOnce() -> Result<T, PyErr>) -> Result<T, PyErr> {
    catch_unwind(AssertUnwindSafe(f)).unwrap_or_else(|p| Err(panicked(p)))
}

/// RuntimeError for a caught panic's payload.
pub fn panicked(payload: Box<dyn std::any::Any + Send>) -> PyErr {
    let what = payload
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| payload.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic".into());
    PyRuntimeError::new_err(format!("internal error in stbn: {what}"))
}
