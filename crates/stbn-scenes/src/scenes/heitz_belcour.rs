//! Heitz & Belcour 2019 on the ao scene at 1 spp (supplement appendix A, figs 17–18): white
//! per-pixel seeds, permuted within 8×8 tiles so that the order of the pixels' results follows
//! the order of a target pattern — a blue-noise mask's slice (indep2d, or STBN's slice of the
//! frame), or a stylized pattern — which then shows in the error.
//!
//! - `sort:T` (seed sorting, a posteriori): render with the frame's white seeds, sort each
//!   tile's seeds by their result, give the k-th to the pixel of k-th smallest target, render
//!   again (two renders per frame).
//! - `retarget:T` (retargeting): seeds persist and advance by a shared R2 rotation per frame;
//!   the permutation found on frame t − 1's results is applied to frame t (one render per
//!   frame, relying on a seed's result changing little between frames).
//! - `none`: the white seeds as they are.

use ndarray::{Array3, ArrayView3};
use serde::Serialize;
use stbn_core::rng::SplitMix64;

use super::ao::{Ao, TWO_SCALARS};
use crate::measure::Measure;
use crate::render::{Measured, Rendered, Run, noise_report};
use crate::{
    Extras, Image, NoiseKind, PairCorrelation, Reads, Rendering, Scene, SceneConfig, SceneError,
    Source,
};

/// Heitz & Belcour's seed sorting and retargeting on ao at 1 spp (appendix A, figs 17-18).
pub struct HeitzBelcour;

impl Scene for HeitzBelcour {
    fn name(&self) -> &'static str {
        "heitz-belcour"
    }

    fn description(&self) -> &'static str {
        "ao at 1 spp with white seeds permuted in 8x8 tiles toward a target (each noise's slice, or rings): sort and retarget (appendix A, figs 17-18)"
    }

    fn reads(&self) -> &'static [Reads] {
        &[TWO_SCALARS]
    }

    fn default_noises(&self) -> Vec<NoiseKind> {
        vec![NoiseKind::Independent2d, NoiseKind::Stbn]
    }

    fn frame_by_frame(&self) -> bool {
        false
    }

    fn rendering(&self, config: &SceneConfig) -> Rendering {
        Ao.rendering(config)
    }

    fn measure(&self, run: &Run<'_>) -> Result<Measured, SceneError> {
        let entries = entries(run)?;
        let stylized_correlation = entries
            .iter()
            .map(|e| PairCorrelation {
                name: e.name.clone(),
                r: e.stylized_correlation,
            })
            .collect();
        Ok(Measured {
            noises: entries
                .into_iter()
                .map(|e| noise_report(&e.name, e.mask_seconds, e.rendered))
                .collect(),
            extras: Extras::new(
                HeitzBelcourReport {
                    tile: TILE,
                    stylized_correlation,
                },
                Vec::new(),
                Vec::new(),
            ),
        })
    }
}

/// The heitz-belcour scene's own results.
#[derive(Debug, Clone, Serialize)]
pub struct HeitzBelcourReport {
    /// Side of the tiles seeds are permuted within.
    pub tile: usize,
    /// Correlation of each entry's frame error with the stylized rings pattern, averaged over
    /// frames: high for `sort:stylized` (the target shows in the error), near 0 otherwise.
    pub stylized_correlation: Vec<PairCorrelation>,
}

/// Side of the tiles seeds are permuted within.
pub const TILE: usize = 8;
/// The R2 sequence's steps: the shared rotation of persistent seeds per frame.
const R2: [f64; 2] = [0.754_877_666_246_692_7, 0.569_840_290_998_053_3];

/// For each pixel, the pixel whose seed it gets: within each `tile`×`tile` block, the pixel
/// with the k-th smallest `target` gets the seed of the pixel with the k-th smallest `value`
/// (ties by pixel order). A permutation within every tile.
pub fn retarget(values: &[f32], target: &[f32], w: usize, h: usize, tile: usize) -> Vec<usize> {
    let mut from = vec![0usize; w * h];
    let mut by_value = Vec::with_capacity(tile * tile);
    let mut by_target = Vec::with_capacity(tile * tile);
    for ty in (0..h).step_by(tile) {
        for tx in (0..w).step_by(tile) {
            by_value.clear();
            for y in ty..(ty + tile).min(h) {
                by_value.extend((tx..(tx + tile).min(w)).map(|x| y * w + x));
            }
            by_target.clone_from(&by_value);
            by_value.sort_by(|&a, &b| values[a].total_cmp(&values[b]));
            by_target.sort_by(|&a, &b| target[a].total_cmp(&target[b]));
            for (&dst, &src) in by_target.iter().zip(&by_value) {
                from[dst] = src;
            }
        }
    }
    from
}

/// Fig. 17's stylized target: concentric rings 8 pixels apart.
pub fn rings(w: usize, h: usize) -> Vec<f32> {
    let (cx, cy) = (w as f32 / 2.0, h as f32 / 2.0);
    (0..w * h)
        .map(|i| {
            let r = ((i % w) as f32 - cx).hypot((i / w) as f32 - cy);
            (r / 8.0).fract()
        })
        .collect()
}

/// How seeds are permuted.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Mode {
    None,
    Sort,
    Retarget,
}

/// What a run's entry permutes toward.
enum Target<'a> {
    Pattern(Vec<f32>),
    Noise(&'a Source),
}

impl Target<'_> {
    /// The target over the image at `frame`.
    fn at(&self, frame: u64, (w, h): (usize, usize), buf: &mut Vec<f32>) -> Vec<f32> {
        match self {
            Target::Pattern(p) => p.clone(),
            Target::Noise(s) => {
                let (tw, th) = s.tile();
                let slice = s.slice(frame, buf);
                (0..w * h)
                    .map(|i| slice[((i / w) % th) * tw + (i % w) % tw])
                    .collect()
            }
        }
    }
}

/// One entry of the run: its name, frames measured, and how its error follows the stylized
/// pattern.
struct Entry<'a> {
    name: String,
    rendered: Rendered<'a>,
    mask_seconds: f64,
    stylized_correlation: f64,
}

/// Every entry: `none`, `sort:stylized`, and sort / retarget toward each noise of the run.
fn entries<'a>(run: &Run<'a>) -> Result<Vec<Entry<'a>>, SceneError> {
    let (sources, config, frames) = (run.sources, run.config, run.frames);
    let (w, h) = config.size;
    let style = rings(w, h);
    let mut plan: Vec<(String, Mode, Target, f64)> = vec![
        (
            "none".into(),
            Mode::None,
            Target::Pattern(style.clone()),
            0.0,
        ),
        (
            "sort:stylized".into(),
            Mode::Sort,
            Target::Pattern(style.clone()),
            0.0,
        ),
    ];
    for s in sources {
        for (mode, tag) in [(Mode::Sort, "sort"), (Mode::Retarget, "retarget")] {
            plan.push((
                format!("{tag}:{}", s.name()),
                mode,
                Target::Noise(s),
                s.mask_seconds(),
            ));
        }
    }
    use rayon::prelude::*;
    plan.into_par_iter()
        .map(|(name, mode, target, mask_seconds)| {
            let start = std::time::Instant::now();
            let (measure, corr) = frames_of(run, mode, &target, &style)?;
            Ok(Entry {
                name,
                rendered: Rendered {
                    measure,
                    seconds_per_frame: start.elapsed().as_secs_f64() / frames as f64,
                },
                mask_seconds,
                stylized_correlation: corr,
            })
        })
        .collect()
}

/// The per-pixel (u1, u2) of `seeds` at rotation step `t`.
fn samples(seeds: &[[f64; 2]], t: u64, (w, h): (usize, usize)) -> Array3<f32> {
    let mut v = Array3::<f32>::zeros((2, h, w));
    for (i, s) in seeds.iter().enumerate() {
        for c in 0..2 {
            let u = (s[c] + R2[c] * t as f64).fract();
            v[[c, i / w, i % w]] = u.min(1.0 - f64::from(f32::EPSILON)) as f32;
        }
    }
    v
}

fn white_seeds(rng: &mut SplitMix64, n: usize) -> Vec<[f64; 2]> {
    (0..n).map(|_| [rng.next_f64(), rng.next_f64()]).collect()
}

fn frames_of<'a>(
    run: &Run<'a>,
    mode: Mode,
    target: &Target<'_>,
    style: &[f32],
) -> Result<(Measure<'a>, f64), SceneError> {
    let (config, frames) = (run.config, run.frames);
    let (w, h) = config.size;
    let truth = &run.rendering.truth;
    let ao = run.rendering.renderer.as_ref();
    let mut measure = Measure::new(truth.view(), run.blur, config.ema_alpha, false, frames);
    let mut rng = SplitMix64::new(config.seed, 0x4B3E_1700);
    let mut seeds = white_seeds(&mut rng, w * h);
    let mut out = Image::zeros((1, h, w));
    let mut first = Image::zeros((1, h, w));
    let mut buf = Vec::new();
    let mut corr_sum = 0.0;
    for k in 0..frames as u64 {
        let frame = config.first_frame.wrapping_add(k);
        match mode {
            Mode::None => {
                seeds = white_seeds(&mut rng, w * h);
                ao.render(samples(&seeds, 0, (w, h)).view(), out.view_mut());
            }
            Mode::Sort => {
                seeds = white_seeds(&mut rng, w * h);
                ao.render(samples(&seeds, 0, (w, h)).view(), first.view_mut());
                let from = retarget(
                    first.as_slice().expect("standard"),
                    &target.at(frame, (w, h), &mut buf),
                    w,
                    h,
                    TILE,
                );
                let permuted: Vec<[f64; 2]> = from.iter().map(|&p| seeds[p]).collect();
                ao.render(samples(&permuted, 0, (w, h)).view(), out.view_mut());
            }
            Mode::Retarget => {
                ao.render(samples(&seeds, k, (w, h)).view(), out.view_mut());
                // The next frame's seeds, ordered by this frame's results toward its target.
                let from = retarget(
                    out.as_slice().expect("standard"),
                    &target.at(frame.wrapping_add(1), (w, h), &mut buf),
                    w,
                    h,
                    TILE,
                );
                seeds = from.iter().map(|&p| seeds[p]).collect();
            }
        }
        corr_sum += correlation(out.view(), truth.view(), style);
        measure.push(out.view())?;
    }
    Ok((measure, corr_sum / frames as f64))
}

/// Pearson correlation of a frame's error with `pattern`.
fn correlation(frame: ArrayView3<f32>, truth: ArrayView3<f32>, pattern: &[f32]) -> f64 {
    let err: Vec<f64> = frame
        .iter()
        .zip(truth.iter())
        .map(|(f, t)| f64::from(f - t))
        .collect();
    let n = err.len() as f64;
    let (me, mp) = (
        err.iter().sum::<f64>() / n,
        pattern.iter().map(|&p| f64::from(p)).sum::<f64>() / n,
    );
    let (mut c, mut ve, mut vp) = (0.0, 0.0, 0.0);
    for (e, &p) in err.iter().zip(pattern) {
        let (de, dp) = (e - me, f64::from(p) - mp);
        c += de * dp;
        ve += de * de;
        vp += dp * dp;
    }
    if ve > 0.0 && vp > 0.0 {
        c / (ve * vp).sqrt()
    } else {
        0.0
    }
}
