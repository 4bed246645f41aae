//! The native module of the `stbn` Python package: generators, analyses, files and scenes of
//! the stbn crates, with numpy arrays in and out. The pure-Python layer in `stbn/` gives it
//! its keyword arguments, progress bars and docstrings; this module does the work, with the
//! GIL released while it does.

mod analyze;
mod errors;
mod files;
mod generate;
mod input;
mod run;
mod scenes;

use pyo3::prelude::*;

/// The module `stbn._stbn`.
#[pymodule]
fn _stbn(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(generate::generate, m)?)?;
    m.add_function(wrap_pyfunction!(generate::generate_vectors, m)?)?;
    m.add_function(wrap_pyfunction!(analyze::scores, m)?)?;
    m.add_function(wrap_pyfunction!(analyze::spectrum, m)?)?;
    m.add_function(wrap_pyfunction!(analyze::dft, m)?)?;
    m.add_function(wrap_pyfunction!(analyze::autocorrelation, m)?)?;
    m.add_function(wrap_pyfunction!(analyze::histogram, m)?)?;
    m.add_function(wrap_pyfunction!(analyze::convergence, m)?)?;
    m.add_function(wrap_pyfunction!(files::load, m)?)?;
    m.add_function(wrap_pyfunction!(files::save, m)?)?;
    m.add_function(wrap_pyfunction!(files::formats, m)?)?;
    m.add_function(wrap_pyfunction!(scenes::experiment, m)?)?;
    m.add_function(wrap_pyfunction!(scenes::scenes, m)?)?;
    m.add_function(wrap_pyfunction!(generate::kinds, m)?)?;
    m.add_function(wrap_pyfunction!(simd_path, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}

/// The SIMD path the generators take on this CPU (what benchmark tables print).
#[pyfunction]
fn simd_path() -> &'static str {
    stbn_core::cpu::simd_path()
}
