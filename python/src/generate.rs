//! `generate` and `generate_vectors`: the command line's generators, configured by the same
//! builders with the same defaults, returning what `stbn generate` writes to a `.npy` file.

use std::time::Duration;

use numpy::{IntoPyArray, PyArrayDyn, PyReadonlyArray2, PyUntypedArrayMethods};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use stbn_core::baselines::BaselineKind;
use stbn_core::swap::{
    Distance, ImportanceMap, Init, SampleSpace, SwapOptimizerBuilder, SwapScope,
};
use stbn_core::{
    AxisGroups, BaselineBuilder, Combine, Filter, FilterSpec, RankDomain, Ranks, ScalarMask,
    Truncation, VoidAndClusterBuilder,
};
use stbn_io::{SampleType, Samples};

use crate::errors::{core, guarded, value};
use crate::run::observed;

/// Every scalar kind, by its command-line name.
const SCALAR_KINDS: &[&str] = &[
    "stbn",
    "fast",
    "white",
    "indep2d",
    "golden",
    "golden-naive",
    "golden-mod",
    "ign",
    "bayer",
    "bayer-offset",
];

/// The sample spaces of `generate_vectors`, by name.
fn spaces() -> [SampleSpace; 7] {
    [
        SampleSpace::Uniform(1),
        SampleSpace::Uniform(2),
        SampleSpace::Uniform(3),
        SampleSpace::Uniform(4),
        SampleSpace::Circle,
        SampleSpace::Sphere,
        SampleSpace::Hemisphere,
    ]
}

/// The names `generate` and `generate_vectors` accept: (scalar kinds, vector spaces).
#[pyfunction]
pub fn kinds() -> (Vec<&'static str>, Vec<String>) {
    (
        SCALAR_KINDS.to_vec(),
        spaces().iter().map(SampleSpace::name).collect(),
    )
}

/// What a scalar `kind` name asks for: void and cluster (filter-adapted or not) or a baseline.
enum Scalar {
    VoidAndCluster { filtered: bool },
    Baseline(BaselineKind),
}

fn scalar_kind(name: &str, period: u64) -> PyResult<Scalar> {
    use BaselineKind as B;
    Ok(match name {
        "stbn" => Scalar::VoidAndCluster { filtered: false },
        "fast" => Scalar::VoidAndCluster { filtered: true },
        "white" => Scalar::Baseline(B::White),
        "indep2d" => Scalar::Baseline(B::Independent2d),
        "golden" => Scalar::Baseline(B::Golden),
        "golden-naive" => Scalar::Baseline(B::GoldenNaive),
        "golden-mod" => Scalar::Baseline(B::GoldenMod { period }),
        "ign" => Scalar::Baseline(B::Ign),
        "bayer" => Scalar::Baseline(B::Bayer),
        "bayer-offset" => Scalar::Baseline(B::BayerOffset),
        other => {
            return Err(value(format!(
                "kind '{other}' is unknown; expected one of {} (vector kinds: generate_vectors)",
                SCALAR_KINDS.join(", ")
            )));
        }
    })
}

/// The sample type of a `dtype` name.
fn sample_type(dtype: &str) -> PyResult<SampleType> {
    Ok(match dtype {
        "u8" | "uint8" => SampleType::U8,
        "u16" | "uint16" => SampleType::U16,
        "f32" | "float32" => SampleType::F32,
        "ranks" | "u32" | "uint32" => SampleType::U32,
        other => {
            return Err(value(format!(
                "dtype '{other}' is unknown; expected u8, u16, f32 or ranks"
            )));
        }
    })
}

/// A memory limit such as "8GiB" or a number of bytes, positive.
pub fn memory_limit(limit: &Bound<'_, PyAny>) -> PyResult<u64> {
    let bytes = match limit.extract::<u64>() {
        Ok(b) => b,
        Err(_) => {
            let text: String = limit.extract()?;
            text.trim()
                .parse::<bytesize::ByteSize>()
                .map_err(|_| {
                    value(format!(
                        "memory_limit '{text}' is not a size; expected one like 8GiB, 512MiB or 1000000"
                    ))
                })?
                .as_u64()
        }
    };
    if bytes == 0 {
        return Err(value(
            "memory_limit is zero; expected a positive size like 512MiB",
        ));
    }
    Ok(bytes)
}

/// Samples as a numpy array of axes (…, z, y, x) (plus `channels` last when > 1).
pub fn samples_array<'py>(
    py: Python<'py>,
    dims: &[usize],
    channels: usize,
    samples: Samples,
) -> PyResult<Bound<'py, PyAny>> {
    let mut shape: Vec<usize> = dims.iter().rev().copied().collect();
    if channels > 1 {
        shape.push(channels);
    }
    fn arr<'py, T: numpy::Element>(
        py: Python<'py>,
        shape: Vec<usize>,
        v: Vec<T>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let a = ndarray::ArrayD::from_shape_vec(shape, v)
            .map_err(|e| value(format!("internal shape mismatch: {e}")))?;
        let a: Bound<'py, PyArrayDyn<T>> = a.into_pyarray(py);
        Ok(a.into_any())
    }
    match samples {
        Samples::U8(v) => arr(py, shape, v),
        Samples::U16(v) => arr(py, shape, v),
        Samples::U32(v) => arr(py, shape, v),
        Samples::F32(v) => arr(py, shape, v),
    }
}

/// Generates a scalar mask; see `stbn.generate` for the arguments.
#[pyfunction]
#[pyo3(signature = (dims, kind, groups, sigma, seed, dtype, per_slice, density, non_toroidal,
    cutoff, filter_xy, filter_z, combine, first_frame, period, bayer_order, memory_limit,
    progress))]
#[allow(clippy::too_many_arguments)]
pub fn generate<'py>(
    py: Python<'py>,
    dims: Vec<usize>,
    kind: &str,
    groups: Option<&str>,
    sigma: Vec<f64>,
    seed: u64,
    dtype: &str,
    per_slice: bool,
    density: Option<f64>,
    non_toroidal: Vec<usize>,
    cutoff: Option<f64>,
    filter_xy: Option<&str>,
    filter_z: Option<&str>,
    combine: Option<&str>,
    first_frame: u64,
    period: Option<u64>,
    bayer_order: Option<u32>,
    memory_limit: &Bound<'py, PyAny>,
    progress: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    guarded(|| {
        stbn_core::cpu::check_env().map_err(core)?;
        let limit = self::memory_limit(memory_limit)?;
        let sample = sample_type(dtype)?;
        let period = period.unwrap_or(stbn_core::baselines::DEFAULT_GOLDEN_PERIOD);
        let (shape_dims, samples) = match scalar_kind(kind, period)? {
            Scalar::VoidAndCluster { filtered } => {
                let mut b = VoidAndClusterBuilder::new(&dims)
                    .sigma(&sigma)
                    .density(density.unwrap_or(stbn_core::DEFAULT_DENSITY))
                    .seed(seed)
                    .memory_limit(limit)
                    .truncation(Truncation::Cutoff(
                        cutoff.unwrap_or(stbn_core::kernel::DEFAULT_CUTOFF),
                    ));
                if let Some(g) = groups {
                    b = b.groups(AxisGroups::parse(g).map_err(core)?);
                }
                if filtered {
                    b = b.filter(FilterSpec {
                        spatial: parse::<Filter>("filter_xy", filter_xy.unwrap_or("gauss:1.3435"))?,
                        temporal: parse::<Filter>("filter_z", filter_z.unwrap_or("ema:0.1"))?,
                        combine: parse::<Combine>("combine", combine.unwrap_or("product"))?,
                    });
                } else if filter_xy.or(filter_z).or(combine).is_some() {
                    return Err(value(
                        "filter_xy, filter_z and combine are for kind 'fast'; expected kind='fast' or none of them",
                    ));
                }
                for &axis in &non_toroidal {
                    if axis >= dims.len() {
                        return Err(value(format!(
                            "toroidal: axis {axis} is not an axis of this {}-axis shape",
                            dims.len()
                        )));
                    }
                    b = b.non_toroidal(axis);
                }
                let config = b.build().map_err(core)?;
                if sample == SampleType::F32 {
                    let domain = if per_slice {
                        RankDomain::PerSlice
                    } else {
                        RankDomain::Global
                    };
                    domain
                        .check_f32(config.shape())
                        .map_err(|e| value(format!("dtype f32: {e}")))?;
                }
                let ranks: Ranks = observed(py, progress, |obs| config.generate(obs))?;
                let ranks = if per_slice { ranks.per_slice() } else { ranks };
                (dims.clone(), Samples::from_ranks(&ranks, sample))
            }
            Scalar::Baseline(k) => {
                let unused = [
                    ("groups", groups.is_some()),
                    ("per_slice", per_slice),
                    ("density", density.is_some()),
                    ("toroidal", !non_toroidal.is_empty()),
                    ("cutoff", cutoff.is_some()),
                    ("filter_xy", filter_xy.is_some()),
                    ("filter_z", filter_z.is_some()),
                    ("combine", combine.is_some()),
                ];
                if let Some((name, _)) = unused.iter().find(|(_, set)| *set) {
                    return Err(value(format!(
                        "{name} with kind '{kind}': baselines do not take it; expected kind 'stbn' or 'fast'"
                    )));
                }
                if sample == SampleType::U32 {
                    return Err(value(format!(
                        "dtype 'ranks' with kind '{kind}': baselines make values, not ranks; expected u8, u16 or f32"
                    )));
                }
                let sigma = match sigma.as_slice() {
                    [s] => *s,
                    _ => {
                        return Err(value(format!(
                            "sigma {sigma:?} with kind '{kind}': baselines take one sigma"
                        )));
                    }
                };
                let mut b = BaselineBuilder::new(&dims, k)
                    .seed(seed)
                    .sigma(sigma)
                    .first_frame(first_frame);
                if let Some(o) = bayer_order {
                    b = b.bayer_order(o);
                }
                let config = b.build().map_err(core)?;
                let mask: ScalarMask = observed(py, progress, |obs| config.generate(obs))?;
                (dims.clone(), Samples::from_values(mask.values(), sample))
            }
        };
        samples_array(py, &shape_dims, 1, samples)
    })
}

/// `text` parsed as a `T`, or ValueError naming the argument.
fn parse<T: std::str::FromStr>(name: &str, text: &str) -> PyResult<T>
where
    T::Err: std::fmt::Display,
{
    text.parse()
        .map_err(|e: T::Err| value(format!("{name} '{text}': {e}")))
}

/// The swap optimizer's start named as `stbn generate --init` names it.
fn start(name: &str) -> PyResult<Init> {
    Ok(match name {
        "stratified" => Init::Stratified,
        "stbn" => Init::Stbn,
        "stbn-channels" => Init::StbnChannels,
        "stbn-shifted" => Init::StbnShifted,
        _ => {
            return Err(value(format!(
                "init '{name}' is unknown; expected stratified, stbn, stbn-channels or stbn-shifted"
            )));
        }
    })
}

/// Generates a vector mask by swap optimization; returns (values, trace).
#[pyfunction]
#[pyo3(signature = (dims, space, groups, sigma, value_sigma, seed, time_budget, swaps,
    energy_target, distance, within_slice, stratified_time, channel_weight, memory_limit,
    progress, importance, init))]
#[allow(clippy::too_many_arguments)]
pub fn generate_vectors<'py>(
    py: Python<'py>,
    dims: Vec<usize>,
    space: &str,
    groups: Option<&str>,
    sigma: Vec<f64>,
    value_sigma: f64,
    seed: u64,
    time_budget: Option<f64>,
    swaps: Option<u64>,
    energy_target: Option<f64>,
    distance: &str,
    within_slice: bool,
    stratified_time: bool,
    channel_weight: Option<f64>,
    memory_limit: &Bound<'py, PyAny>,
    progress: Option<&Bound<'py, PyAny>>,
    importance: Option<PyReadonlyArray2<'py, f32>>,
    init: Option<&str>,
) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyDict>)> {
    guarded(|| {
        stbn_core::cpu::check_env().map_err(core)?;
        let limit = self::memory_limit(memory_limit)?;
        let space = match (space, importance) {
            ("image", Some(lum)) => {
                let [h, w] = [lum.shape()[0], lum.shape()[1]];
                let lum = lum.as_array().iter().copied().collect::<Vec<f32>>();
                SampleSpace::Image(
                    ImportanceMap::new(w, h, &lum)
                        .map_err(|e| value(format!("importance: {e}")))?,
                )
            }
            ("image", None) => {
                return Err(value(
                    "space 'image' needs importance= (a 2-D array of luminance, rows y)",
                ));
            }
            (_, Some(_)) => {
                return Err(value(format!(
                    "importance with space '{space}': only space 'image' reads it"
                )));
            }
            (name, None) => {
                let all = spaces();
                all.iter()
                    .find(|s| s.name() == name)
                    .cloned()
                    .ok_or_else(|| {
                        let names: Vec<String> = all.iter().map(SampleSpace::name).collect();
                        value(format!(
                            "space '{name}' is unknown; expected one of {}, image",
                            names.join(", ")
                        ))
                    })?
            }
        };
        let distance = [Distance::L1, Distance::L2, Distance::LInf, Distance::NegDot]
            .into_iter()
            .find(|d| d.name() == distance)
            .ok_or_else(|| {
                value(format!(
                    "distance '{distance}' is unknown; expected l1, l2, linf or negdot"
                ))
            })?;
        let mut b = SwapOptimizerBuilder::new(&dims, space)
            .sigma(&sigma)
            .value_sigma(value_sigma)
            .memory_limit(limit)
            .distance(distance)
            .seed(seed)
            .stratified_time(stratified_time)
            .scope(if within_slice {
                SwapScope::WithinSlice
            } else {
                SwapScope::Anywhere
            });
        if let Some(g) = groups {
            b = b.groups(AxisGroups::parse(g).map_err(core)?);
        }
        if let Some(w) = channel_weight {
            b = b.channel_weight(w);
        }
        if let Some(name) = init {
            b = b.init(start(name)?);
        }
        if let Some(t) = time_budget {
            let t = Duration::try_from_secs_f64(t).map_err(|_| {
                value(format!(
                    "time_budget {t}: expected a positive number of seconds"
                ))
            })?;
            b = b.time_budget(t);
        }
        if let Some(n) = swaps {
            b = b.max_swaps(n);
        }
        if let Some(e) = energy_target {
            b = b.energy_target(e);
        }
        let opt = b.build().map_err(core)?;
        let out = observed(py, progress, |obs| opt.optimize(obs))?;
        let mask = out.mask;
        let trace = PyDict::new(py);
        let col = |f: fn(&stbn_core::swap::Checkpoint) -> f64| -> Vec<f64> {
            out.trace.iter().map(f).collect()
        };
        trace.set_item("elapsed", col(|c| c.elapsed.as_secs_f64()).into_pyarray(py))?;
        trace.set_item(
            "swaps",
            out.trace
                .iter()
                .map(|c| c.proposed)
                .collect::<Vec<u64>>()
                .into_pyarray(py),
        )?;
        trace.set_item(
            "accepted",
            out.trace
                .iter()
                .map(|c| c.accepted)
                .collect::<Vec<u64>>()
                .into_pyarray(py),
        )?;
        trace.set_item("energy", col(|c| c.energy).into_pyarray(py))?;
        // Where the values started and how long the start took (values, then energies).
        let s = out.startup;
        trace.set_item("start", s.init.map(|i| i.name()))?;
        trace.set_item("startup_values", s.values.as_secs_f64())?;
        trace.set_item("startup_energies", s.energies.as_secs_f64())?;
        let values = samples_array(
            py,
            mask.dims(),
            mask.channels(),
            Samples::F32(mask.values().to_vec()),
        )?;
        Ok((values, trace))
    })
}
