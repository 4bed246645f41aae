//! Noise sources as a renderer reads them: a slice of values per frame. Animated baselines
//! are computed per frame from a 2-D base (as shaders do), so they never restart unless they
//! say so and allocate one slice; the others are masks looped over their slices. Every mask
//! is made once per (kind, shape, seed) in a [`NoiseCache`].

use std::collections::HashMap;
use std::sync::Arc;
use std::time::{Duration, Instant};

use stbn_core::baselines::{self, golden};
use stbn_core::curves::{Curve, invert};
use stbn_core::rng::SplitMix64;
use stbn_core::swap::{SampleSpace, SwapOptimizerBuilder};
use stbn_core::{BaselineBuilder, BaselineKind, ScalarMask, Silent, VoidAndClusterBuilder};

use crate::geometry::cosine_hemisphere_inverse;
use crate::{Noise, NoiseKind, SceneConfig, SceneError};

#[derive(Debug, Clone)]
enum Data {
    Volume(Arc<ScalarMask>),
    Golden {
        base: Arc<Vec<f32>>,
        form: Form,
    },
    White {
        seed: u64,
    },
    Ign,
    BayerOffset {
        base: Arc<Vec<f32>>,
    },
    /// Two values in [0, 1) per cell, interleaved, looped over its slices.
    Pairs {
        values: Arc<Vec<f32>>,
        slices: usize,
    },
}

#[derive(Debug, Clone, Copy)]
enum Form {
    Exact,
    Naive,
    Mod(u64),
}

/// One noise, ready to give the values of any frame.
#[derive(Debug, Clone)]
pub struct Source {
    name: String,
    tile: (usize, usize),
    mask_seconds: f64,
    data: Data,
    /// How several values per pixel are read, when the noise fixes it (`stbn-z`).
    spread: Option<stbn_core::Spread>,
}

impl Source {
    /// A vector source from a W×H×… mask of two channels in [0, 1] (scenes that make vector
    /// masks of their own); values of 1 are read as the largest value below 1.
    pub fn from_vectors(
        name: impl Into<String>,
        mask: &stbn_core::VectorMask,
        mask_seconds: f64,
    ) -> Result<Source, SceneError> {
        let dims = mask.dims();
        let name = name.into();
        if mask.channels() != 2 || dims.len() < 3 {
            return Err(SceneError::parameter(
                "vector mask",
                format!(
                    "'{name}' of {} channels and shape {dims:?}",
                    mask.channels()
                ),
                "two channels over W×H×Z",
            ));
        }
        if let Some(i) = mask.values().iter().position(|v| !(0.0..=1.0).contains(v)) {
            return Err(SceneError::parameter(
                "vector mask",
                format!("'{name}' value {} at index {i}", mask.values()[i]),
                "values in [0, 1]",
            ));
        }
        Ok(Source {
            name,
            tile: (dims[0], dims[1]),
            mask_seconds,
            data: Data::Pairs {
                values: Arc::new(mask.values().iter().map(|&v| unit(v)).collect()),
                slices: dims[2..].iter().product(),
            },
            spread: None,
        })
    }

    /// The name in reports.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Width and height of the tile the values repeat over.
    pub fn tile(&self) -> (usize, usize) {
        self.tile
    }

    /// Seconds spent making what this source reads (its mask, or its 2-D base).
    pub fn mask_seconds(&self) -> f64 {
        self.mask_seconds
    }

    /// Slices the source loops over (`None`: a new slice every frame).
    pub fn period(&self) -> Option<usize> {
        match &self.data {
            Data::Volume(m) => Some(m.slices()),
            Data::Pairs { slices, .. } => Some(*slices),
            _ => None,
        }
    }

    /// How it reads several values per pixel, if the noise says (else the scene's way).
    pub fn spread(&self) -> Option<stbn_core::Spread> {
        self.spread
    }

    /// The two interleaved values per pixel of `frame`'s slice (vector sources only).
    pub fn pairs(&self, frame: u64) -> Option<&[f32]> {
        let Data::Pairs { values, slices } = &self.data else {
            return None;
        };
        let s = 2 * self.tile.0 * self.tile.1;
        let z = (frame % *slices as u64) as usize;
        Some(&values[z * s..(z + 1) * s])
    }

    /// Frames after which the values repeat (a looped mask's depth, golden-mod's period).
    pub fn restart_period(&self) -> Option<u64> {
        match &self.data {
            Data::Volume(m) => Some(m.slices() as u64),
            Data::Pairs { slices, .. } => Some(*slices as u64),
            Data::Golden {
                form: Form::Mod(p), ..
            } => Some(*p),
            _ => None,
        }
    }

    /// The tile's values at `frame`, x fastest; `buf` holds computed slices.
    pub fn slice<'a>(&'a self, frame: u64, buf: &'a mut Vec<f32>) -> &'a [f32] {
        let (w, h) = self.tile;
        let s = w * h;
        match &self.data {
            Data::Volume(m) => {
                let z = (frame % m.slices() as u64) as usize;
                return &m.values()[z * s..(z + 1) * s];
            }
            Data::Pairs { .. } => {
                let pairs = self.pairs(frame).expect("a pair source");
                buf.clear();
                buf.extend(pairs.iter().step_by(2));
            }
            Data::Golden { base, form } => {
                buf.clear();
                buf.extend(base.iter().map(|&v| match *form {
                    Form::Exact => golden::exact(v, frame),
                    Form::Naive => golden::naive(v, frame),
                    Form::Mod(p) => golden::modulo(v, frame, p),
                }));
            }
            Data::White { seed } => {
                let mut rng = SplitMix64::new(*seed, 0x5CE7_0000_0000 ^ frame);
                buf.clear();
                buf.extend((0..s).map(|_| (rng.next_u64() >> 40) as f32 / (1u32 << 24) as f32));
            }
            Data::Ign => {
                buf.clear();
                buf.extend((0..s).map(|i| baselines::ign(i % w, i / w, frame)));
            }
            Data::BayerOffset { base } => {
                buf.clear();
                buf.extend(base.iter().map(|&v| {
                    golden::fixed_to_f32(golden::exact_fixed(golden::to_fixed(v as f64), frame))
                }));
            }
        }
        buf
    }

    /// Frames `first .. first + frames` as one W×H×frames mask (for analyses of the noise
    /// itself).
    pub fn volume(&self, first: u64, frames: usize) -> ScalarMask {
        let (w, h) = self.tile;
        let mut values = Vec::with_capacity(w * h * frames);
        let mut buf = Vec::new();
        for k in 0..frames as u64 {
            values.extend_from_slice(self.slice(first.wrapping_add(k), &mut buf));
        }
        ScalarMask::new(&[w, h, frames], values).expect("tile × frames values")
    }
}

type Key = (NoiseKind, usize, usize, usize, u64);
/// Interleaved value pairs of a vector source and the seconds they took.
type PairCache = HashMap<Key, (Arc<Vec<f32>>, f64)>;
/// STBN ranks of (width, height, depth, seed) and the seconds they took.
type StbnCache = HashMap<(usize, usize, usize, u64), (Arc<stbn_core::Ranks>, f64)>;

/// Masks made so far in a run, with the seconds each took.
#[derive(Debug, Default)]
pub struct NoiseCache {
    made: HashMap<Key, (Arc<ScalarMask>, f64)>,
    stbn: StbnCache,
    pairs: PairCache,
}

impl NoiseCache {
    /// The source of `noise` for `config`'s image size, mask depth and seed: made now, or
    /// taken from an earlier scene of the run.
    pub fn source(&mut self, noise: &Noise, config: &SceneConfig) -> Result<Source, SceneError> {
        let (w, h) = config.size;
        let (d, seed) = (config.depth, config.seed);
        let kind = match noise {
            Noise::Mask { name, mask } => {
                return Ok(Source {
                    name: name.clone(),
                    tile: (mask.dims()[0], mask.dims().get(1).copied().unwrap_or(1)),
                    mask_seconds: 0.0,
                    data: Data::Volume(mask.clone()),
                    spread: None,
                });
            }
            Noise::Kind(k) => *k,
        };
        let mut tile = (w, h);
        let (data, secs) = match kind {
            NoiseKind::White => (Data::White { seed }, 0.0),
            NoiseKind::Ign => (Data::Ign, 0.0),
            NoiseKind::Golden | NoiseKind::GoldenNaive | NoiseKind::GoldenMod(_) => {
                let (base, secs) = self.made(NoiseKind::Golden, w, h, 1, seed, || {
                    baseline(&[w, h], BaselineKind::Independent2d, seed)
                })?;
                let form = match kind {
                    NoiseKind::Golden => Form::Exact,
                    NoiseKind::GoldenNaive => Form::Naive,
                    NoiseKind::GoldenMod(p) => Form::Mod(p.unwrap_or(d as u64)),
                    _ => unreachable!("golden kinds only"),
                };
                let base = Arc::new(base.values().to_vec());
                (Data::Golden { base, form }, secs)
            }
            NoiseKind::BayerOffset => {
                let (base, secs) = self.made(kind, w, h, 1, seed, || {
                    baseline(&[w, h], BaselineKind::Bayer, seed)
                })?;
                let base = Arc::new(base.values().to_vec());
                (Data::BayerOffset { base }, secs)
            }
            NoiseKind::Independent2d => {
                let (m, secs) = self.made(kind, w, h, d, seed, || {
                    baseline(&[w, h, d], BaselineKind::Independent2d, seed)
                })?;
                (Data::Volume(m), secs)
            }
            NoiseKind::Stbn | NoiseKind::StbnPerSlice | NoiseKind::StbnAdvanceZ => {
                let (ranks, stbn_secs) = self.stbn_ranks(w, h, d, seed)?;
                let per_slice = kind == NoiseKind::StbnPerSlice;
                let stored = if per_slice { kind } else { NoiseKind::Stbn };
                let (m, secs) = self.made(stored, w, h, d, seed, || {
                    Ok(if per_slice {
                        ScalarMask::from_ranks(&ranks.per_slice())
                    } else {
                        ScalarMask::from_ranks(&ranks)
                    })
                })?;
                (Data::Volume(m), stbn_secs + secs)
            }
            NoiseKind::Hilbert => {
                let (ranks, stbn_secs) = self.stbn_ranks(w, h, d, seed)?;
                let (values, secs) = self.made_pairs(kind, (w, h, d, seed), || {
                    let v = invert(&ScalarMask::from_ranks(&ranks), Curve::Hilbert, 8)?;
                    Ok(v.values().iter().map(|&c| unit(c * 0.5 + 0.5)).collect())
                })?;
                (Data::Pairs { values, slices: d }, stbn_secs + secs)
            }
            NoiseKind::Hemisphere(ms) => {
                let (tw, th) = (config.vector_tile.min(w), config.vector_tile.min(h));
                tile = (tw, th);
                let (values, secs) = self.made_pairs(kind, (tw, th, d, seed), || {
                    let b =
                        SwapOptimizerBuilder::new(&[tw, th, d], SampleSpace::Hemisphere).seed(seed);
                    let out = match ms {
                        Some(ms) => b.time_budget(Duration::from_millis(ms)),
                        None => config.stop_vectors(b),
                    }
                    .build()?
                    .optimize(&mut Silent)?;
                    Ok(out
                        .mask
                        .values()
                        .chunks_exact(3)
                        .flat_map(|v| {
                            let (u1, u2) = cosine_hemisphere_inverse([v[0], v[1], v[2]]);
                            [u1, u2]
                        })
                        .collect())
                })?;
                (Data::Pairs { values, slices: d }, secs)
            }
            NoiseKind::Stratified => {
                let (m, secs) = self.made(kind, w, h, d, seed, || {
                    let builder = SwapOptimizerBuilder::new(&[w, h, d], SampleSpace::Uniform(1))
                        .stratified_time(true)
                        .seed(seed);
                    let out = config
                        .stop_stratified(builder)
                        .build()?
                        .optimize(&mut Silent)?;
                    Ok(out.mask.channel(0))
                })?;
                (Data::Volume(m), secs)
            }
        };
        Ok(Source {
            name: kind.name(),
            tile,
            mask_seconds: secs,
            data,
            spread: (kind == NoiseKind::StbnAdvanceZ).then_some(stbn_core::Spread::AdvanceZ),
        })
    }

    fn made_pairs(
        &mut self,
        kind: NoiseKind,
        (w, h, d, seed): (usize, usize, usize, u64),
        make: impl FnOnce() -> Result<Vec<f32>, SceneError>,
    ) -> Result<(Arc<Vec<f32>>, f64), SceneError> {
        memo(&mut self.pairs, (kind, w, h, d, seed), make)
    }

    fn made(
        &mut self,
        kind: NoiseKind,
        w: usize,
        h: usize,
        d: usize,
        seed: u64,
        make: impl FnOnce() -> Result<ScalarMask, SceneError>,
    ) -> Result<(Arc<ScalarMask>, f64), SceneError> {
        memo(&mut self.made, (kind, w, h, d, seed), make)
    }

    fn stbn_ranks(
        &mut self,
        w: usize,
        h: usize,
        d: usize,
        seed: u64,
    ) -> Result<(Arc<stbn_core::Ranks>, f64), SceneError> {
        memo(&mut self.stbn, (w, h, d, seed), || {
            Ok(VoidAndClusterBuilder::new(&[w, h, d])
                .seed(seed)
                .build()?
                .generate(&mut Silent)?)
        })
    }

    /// Masks made so far (kind and shape), for reports and tests.
    pub fn made_count(&self) -> usize {
        self.made.len() + self.stbn.len() + self.pairs.len()
    }
}

/// A value in [0, 1].
/// The value of `key` in `cache`, made by `make` (and timed) the first time it is asked for.
fn memo<K: std::hash::Hash + Eq, T>(
    cache: &mut HashMap<K, (Arc<T>, f64)>,
    key: K,
    make: impl FnOnce() -> Result<T, SceneError>,
) -> Result<(Arc<T>, f64), SceneError> {
    if let Some((v, secs)) = cache.get(&key) {
        return Ok((v.clone(), *secs));
    }
    let start = Instant::now();
    let v = Arc::new(make()?);
    let secs = start.elapsed().as_secs_f64();
    cache.insert(key, (v.clone(), secs));
    Ok((v, secs))
}

fn unit(v: f32) -> f32 {
    v.clamp(0.0, 1.0 - f32::EPSILON / 2.0)
}

fn baseline(dims: &[usize], kind: BaselineKind, seed: u64) -> Result<ScalarMask, SceneError> {
    Ok(BaselineBuilder::new(dims, kind)
        .seed(seed)
        .build()?
        .generate(&mut Silent)?)
}

#[cfg(test)]
mod tests;
