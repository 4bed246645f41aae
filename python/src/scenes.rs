//! `experiment` and `scenes`: the supplement's rendering experiments, with the noises named
//! as the command line names them or given as numpy arrays.

use std::sync::Arc;
use std::time::Duration;

use numpy::{IntoPyArray, PyArray3};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use stbn_scenes::{
    Noise, NoiseCache, NoiseKind, Opacity, Picture, SCENES, SceneConfig, find_scene, run_scene,
};

use crate::errors::{guarded, value};
use crate::input::Input;

/// Every scene: (name, description, default frames, default noises).
#[pyfunction]
pub fn scenes() -> Vec<(&'static str, &'static str, usize, Vec<String>)> {
    SCENES
        .iter()
        .map(|s| {
            (
                s.name(),
                s.description(),
                s.default_frames(),
                s.default_noises().iter().map(|k| k.name()).collect(),
            )
        })
        .collect()
}

/// A picture as an (h, w, 3) uint8 array.
fn picture<'py>(py: Python<'py>, p: &Picture) -> PyResult<Bound<'py, PyArray3<u8>>> {
    ndarray::Array3::from_shape_vec((p.height, p.width, 3), p.rgb.clone())
        .map(|a| a.into_pyarray(py))
        .map_err(|e| value(format!("internal picture shape: {e}")))
}

/// A noise argument: a name the command line accepts, or (name, array).
fn noise(item: &Bound<'_, PyAny>) -> PyResult<Noise> {
    if let Ok(name) = item.extract::<String>() {
        let kind: NoiseKind = name.parse().map_err(|e| value(format!("noise: {e}")))?;
        return Ok(Noise::Kind(kind));
    }
    let (name, array): (String, Bound<'_, PyAny>) = item
        .extract()
        .map_err(|_| value("noises: expected names such as 'stbn' or (name, array) pairs"))?;
    let mask = Input::new(&array)?
        .into_mask()
        .map_err(|e| value(format!("noise '{name}': {e}")))?;
    Ok(Noise::Mask {
        name,
        mask: Arc::new(mask),
    })
}

/// Runs one scene; returns (report JSON, {noise name: strip}, {picture name: picture}).
#[pyfunction]
#[pyo3(signature = (scene, noises, width, height, frames, depth, seed, ema_alpha, blur_sigma,
    first_frame, opacity, stratified_budget, vector_budget, vector_swaps))]
#[allow(clippy::too_many_arguments)]
pub fn experiment<'py>(
    py: Python<'py>,
    scene: &str,
    noises: Option<Vec<Bound<'py, PyAny>>>,
    width: usize,
    height: usize,
    frames: Option<usize>,
    depth: usize,
    seed: u64,
    ema_alpha: f64,
    blur_sigma: f64,
    first_frame: u64,
    opacity: Option<f64>,
    stratified_budget: f64,
    vector_budget: f64,
    vector_swaps: Option<u64>,
) -> PyResult<(String, Bound<'py, PyDict>, Bound<'py, PyDict>)> {
    guarded(|| {
        let scene = find_scene(scene).map_err(|e| value(e.to_string()))?;
        let secs = |name: &str, s: f64| {
            Duration::try_from_secs_f64(s)
                .map_err(|_| value(format!("{name} {s}: expected a positive number of seconds")))
        };
        let mut b = SceneConfig::builder(width, height)
            .depth(depth)
            .ema_alpha(ema_alpha)
            .blur_sigma(blur_sigma)
            .seed(seed)
            .first_frame(first_frame)
            .opacity(opacity.map_or(Opacity::Gradient, Opacity::Constant))
            .stratified_budget(secs("stratified_budget", stratified_budget)?)
            .vector_budget(secs("vector_budget", vector_budget)?);
        if let Some(k) = frames {
            b = b.frames(k);
        }
        if let Some(n) = vector_swaps {
            b = b.vector_swaps(n);
        }
        let config = b.build().map_err(|e| value(e.to_string()))?;
        let noises: Vec<Noise> = match noises {
            None => scene
                .default_noise_kinds(&config)
                .into_iter()
                .map(Noise::Kind)
                .collect(),
            Some(items) => items.iter().map(noise).collect::<PyResult<_>>()?,
        };
        stbn_scenes::check_noises(scene, &config, &noises).map_err(|e| value(e.to_string()))?;
        let report = py
            .detach(|| run_scene(scene, &config, &noises, &mut NoiseCache::default()))
            .map_err(|e| match e {
                stbn_scenes::SceneError::Analysis(_) => {
                    pyo3::exceptions::PyRuntimeError::new_err(e.to_string())
                }
                other => value(other.to_string()),
            })?;
        let json = serde_json::to_string(&report).map_err(|e| value(format!("report: {e}")))?;
        let strips = PyDict::new(py);
        for n in &report.noises {
            strips.set_item(&n.name, picture(py, &n.strip)?)?;
        }
        let pictures = PyDict::new(py);
        for p in &report.pictures {
            pictures.set_item(&p.name, picture(py, p)?)?;
        }
        Ok((json, strips, pictures))
    })
}
