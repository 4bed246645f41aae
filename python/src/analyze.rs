//! The analyses of `stbn analyze` on numpy arrays, with the GIL released while they run.

use numpy::{IntoPyArray, PyArray2};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use stbn_analysis::{
    ConvergenceParams, Histogram, MaskView, PlaneSpectrum, Profile, axis_spectrum, plane_spectrum,
    spectrum_profile,
};

use crate::errors::{analysis, guarded, value};
use crate::input::Input;

/// The axis index of an axis name (x, y, z, w, …) within `ndim` axes.
fn axis(name: char, ndim: usize) -> PyResult<usize> {
    stbn_core::axis_index(name)
        .filter(|&a| a < ndim)
        .ok_or_else(|| {
            let names: String = stbn_core::AXIS_NAMES[..ndim].iter().collect();
            value(format!(
                "axis '{name}' is not an axis of this {ndim}-axis mask; expected one of {names}"
            ))
        })
}

/// The two axes of a plane name such as "xy" or "xz".
fn plane(name: &str, ndim: usize) -> PyResult<[usize; 2]> {
    let c: Vec<char> = name.chars().collect();
    match c.as_slice() {
        [a, b] if a != b => Ok([axis(*a, ndim)?, axis(*b, ndim)?]),
        _ => Err(value(format!(
            "plane '{name}': expected two different axis names such as xy, xz or yz"
        ))),
    }
}

fn profile<'py>(py: Python<'py>, p: Profile, x: &str, y: &str) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item(x, p.x.into_pyarray(py))?;
    d.set_item(y, p.y.into_pyarray(py))?;
    Ok(d)
}

fn plane_of(py: Python<'_>, view: &MaskView<'_>, axes: [usize; 2]) -> PyResult<PlaneSpectrum> {
    py.detach(|| plane_spectrum(view, axes)).map_err(analysis)
}

/// Every summary score of `stbn analyze` and of the generator's report.
#[pyfunction]
pub fn scores<'py>(py: Python<'py>, mask: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyDict>> {
    guarded(|| {
        let input = Input::new(mask)?;
        let view = input.view();
        let (s, per_slice) = py.detach(|| {
            (
                stbn_analysis::scores(&view),
                stbn_analysis::xy_low_frequency_ratios(&view),
            )
        });
        let d = PyDict::new(py);
        d.set_item("xy_low_frequency_ratio", s.xy)?;
        d.set_item(
            "xy_low_frequency_ratio_per_slice",
            per_slice.map(|v| v.into_pyarray(py)),
        )?;
        d.set_item("z_low_frequency_ratio", s.z)?;
        d.set_item("temporal", s.temporal)?;
        d.set_item("mc_k4", s.mc_k4)?;
        d.set_item("mc_k16", s.mc_k16)?;
        d.set_item("ema_k64", s.ema_k64)?;
        Ok(d)
    })
}

/// A radial spectrum of a plane ("xy") or the spectrum along one axis ("z", "w", …).
#[pyfunction]
#[pyo3(signature = (mask, plane))]
pub fn spectrum<'py>(
    py: Python<'py>,
    mask: &Bound<'py, PyAny>,
    plane: &str,
) -> PyResult<Bound<'py, PyDict>> {
    guarded(|| {
        let input = Input::new(mask)?;
        let view = input.view();
        let ndim = view.dims().len();
        let p = match plane.chars().count() {
            1 => {
                let a = axis(plane.chars().next().expect("one char"), ndim)?;
                let power = py.detach(|| axis_spectrum(&view, a)).map_err(analysis)?;
                spectrum_profile(&power)
            }
            _ => plane_of(py, &view, self::plane(plane, ndim)?)?.radial(),
        };
        profile(py, p, "frequency", "power")
    })
}

/// The averaged power spectrum of the planes over `plane`'s axes, DC centred, as a 2-D array
/// (second axis as rows).
#[pyfunction]
pub fn dft<'py>(
    py: Python<'py>,
    mask: &Bound<'py, PyAny>,
    plane: &str,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    guarded(|| {
        let input = Input::new(mask)?;
        let view = input.view();
        let s = plane_of(py, &view, self::plane(plane, view.dims().len())?)?;
        let [w, h] = s.size;
        let centred = ndarray::Array2::from_shape_fn((h, w), |(y, x)| {
            s.power[((y + h - h / 2) % h) * w + (x + w - w / 2) % w]
        });
        Ok(centred.into_pyarray(py))
    })
}

/// The radial autocorrelation of the planes over `plane`'s axes.
#[pyfunction]
pub fn autocorrelation<'py>(
    py: Python<'py>,
    mask: &Bound<'py, PyAny>,
    plane: &str,
) -> PyResult<Bound<'py, PyDict>> {
    guarded(|| {
        let input = Input::new(mask)?;
        let view = input.view();
        let s = plane_of(py, &view, self::plane(plane, view.dims().len())?)?;
        profile(py, s.radial_autocorrelation(), "distance", "correlation")
    })
}

/// Counts of values in `bins` equal bins over [0, 1), for the volume and per slice.
#[pyfunction]
pub fn histogram<'py>(
    py: Python<'py>,
    mask: &Bound<'py, PyAny>,
    bins: usize,
) -> PyResult<Bound<'py, PyDict>> {
    guarded(|| {
        let input = Input::new(mask)?;
        let view = input.view();
        let h = py
            .detach(|| Histogram::new(&view, bins))
            .map_err(analysis)?;
        let d = PyDict::new(py);
        d.set_item("volume_flat", h.volume_flat())?;
        d.set_item("slices_flat", h.slices_flat())?;
        d.set_item("volume_max_deviation", h.volume_max_deviation())?;
        d.set_item("slice_max_deviation", h.slice_max_deviation())?;
        let rows = h.per_slice.len();
        let per_slice: Vec<u64> = h.per_slice.concat();
        d.set_item("volume", h.volume.into_pyarray(py))?;
        d.set_item(
            "per_slice",
            ndarray::Array2::from_shape_vec((rows, bins), per_slice)
                .map_err(|e| value(format!("internal histogram shape: {e}")))?
                .into_pyarray(py),
        )?;
        Ok(d)
    })
}

/// RMSE of thresholded integrands against frames, raw and blurred: Monte Carlo means, or an
/// exponential moving average with `alpha`.
#[pyfunction]
#[pyo3(signature = (mask, frames, thresholds, alpha, blur_sigma))]
pub fn convergence<'py>(
    py: Python<'py>,
    mask: &Bound<'py, PyAny>,
    frames: Vec<usize>,
    thresholds: Vec<f64>,
    alpha: Option<f64>,
    blur_sigma: f64,
) -> PyResult<Bound<'py, PyDict>> {
    guarded(|| {
        let input = Input::new(mask)?;
        let view = input.view();
        let p = ConvergenceParams {
            thresholds,
            frames,
            blur_sigma,
        };
        let c = py
            .detach(|| match alpha {
                None => stbn_analysis::monte_carlo(&view, &p),
                Some(a) => stbn_analysis::ema(&view, &p, a),
            })
            .map_err(analysis)?;
        let grid = |rows: &[Vec<f64>]| {
            ndarray::Array2::from_shape_vec((rows.len(), c.frames.len()), rows.concat())
                .map_err(|e| value(format!("internal curve shape: {e}")))
        };
        let d = PyDict::new(py);
        d.set_item("raw", grid(&c.raw)?.into_pyarray(py))?;
        d.set_item("blurred", grid(&c.blurred)?.into_pyarray(py))?;
        d.set_item("mean_raw", c.mean_raw().into_pyarray(py))?;
        d.set_item("mean_blurred", c.mean_blurred().into_pyarray(py))?;
        d.set_item(
            "frames",
            c.frames
                .iter()
                .map(|&f| f as u64)
                .collect::<Vec<_>>()
                .into_pyarray(py),
        )?;
        d.set_item("thresholds", c.thresholds.clone().into_pyarray(py))?;
        d.set_item("alpha", alpha)?;
        Ok(d)
    })
}
