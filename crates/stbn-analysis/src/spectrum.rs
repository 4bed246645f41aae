//! Low-frequency power ratios of XY slices and of sequences along z.

use rayon::prelude::*;
use rustfft::num_complex::Complex32;

use crate::MaskView;
use crate::fft::{Plan1d, Plan2d, Scratch, freq};

/// Radial frequency (cycles/pixel) below which XY power counts as low.
pub const XY_LOW_CUTOFF: f64 = 0.1;
/// Frequency (cycles/frame) up to which z power counts as low: the lowest quarter.
pub const Z_LOW_CUTOFF: f64 = 0.125;

/// (Fraction of non-DC power of each XY slice below 0.1 cycles/pixel, averaged over slices)
/// ÷ (the area fraction of those frequencies). `None` if the slice has no such frequency.
pub fn xy_low_frequency_ratio<'a>(mask: impl Into<MaskView<'a>>) -> Option<f64> {
    slices_mean(&xy_low_frequency_ratios(mask)?)
}

/// The mean of per-slice ratios over the slices that have one (constant slices give NaN and
/// are left out); `None` if none has.
pub fn slices_mean(ratios: &[f64]) -> Option<f64> {
    let finite: Vec<f64> = ratios.iter().copied().filter(|v| v.is_finite()).collect();
    (!finite.is_empty()).then(|| finite.iter().sum::<f64>() / finite.len() as f64)
}

/// The XY low-frequency ratio of each slice on its own (how the spectrum changes over frames);
/// NaN for a constant slice, which has no power to divide.
pub fn xy_low_frequency_ratios<'a>(mask: impl Into<MaskView<'a>>) -> Option<Vec<f64>> {
    let mask = mask.into();
    let (w, h) = (mask.dims()[0], mask.dims().get(1).copied().unwrap_or(1));
    let low: Vec<bool> = (0..w * h)
        .map(|i| {
            let (fx, fy) = (freq(i % w, w), freq(i / w, h));
            i != 0 && (fx * fx + fy * fy).sqrt() < XY_LOW_CUTOFF
        })
        .collect();
    let n_low = low.iter().filter(|&&l| l).count();
    if n_low == 0 {
        return None;
    }
    let white = n_low as f64 / (w * h - 1) as f64;
    let plan = Plan2d::new(w, h);
    let s = w * h;
    let fractions: Vec<Option<f64>> = mask
        .values()
        .par_chunks(s)
        .map_init(
            || (vec![0f32; s], Vec::new(), Scratch::default()),
            |(p, b, c), slice| {
                plan.power(slice, p, b, c);
                let total: f64 = p[1..].iter().map(|&v| v as f64).sum();
                let lowp: f64 = p
                    .iter()
                    .zip(&low)
                    .filter(|(_, l)| **l)
                    .map(|(&v, _)| v as f64)
                    .sum();
                (total > 0.0).then(|| lowp / total)
            },
        )
        .collect();
    Some(
        fractions
            .into_iter()
            .map(|f| f.map_or(f64::NAN, |f| f / white))
            .collect(),
    )
}

/// (Fraction of non-DC power of each pixel's sequence along z in the lowest quarter of
/// frequencies, averaged) ÷ (its white-noise value). `None` without a z axis of length ≥ 8.
pub fn z_low_frequency_ratio<'a>(mask: impl Into<MaskView<'a>>) -> Option<f64> {
    let mask = mask.into();
    let dims = mask.dims();
    if dims.len() < 3 {
        return None;
    }
    let z = dims[2];
    let s = dims[0] * dims[1];
    let low: Vec<bool> = (0..z)
        .map(|k| k != 0 && freq(k, z) <= Z_LOW_CUTOFF + 1e-12)
        .collect();
    let n_low = low.iter().filter(|&&l| l).count();
    if n_low == 0 {
        return None;
    }
    let white = n_low as f64 / (z - 1) as f64;
    let plan = Plan1d::new(z);
    let blocks = mask.values().len() / (s * z);
    let values = mask.values();
    // Constant sequences have no non-DC power; they are left out of the mean. The fractions
    // are collected in order and summed in order: the same bits however rayon splits.
    let fractions: Vec<Option<f64>> = (0..blocks * s)
        .into_par_iter()
        .map_init(
            || (vec![Complex32::default(); z], Scratch::default()),
            |(buf, scratch), i| {
                let (block, pix) = (i / s, i % s);
                for (k, b) in buf.iter_mut().enumerate() {
                    *b = Complex32::new(values[block * s * z + k * s + pix], 0.0);
                }
                plan.process(buf, scratch);
                let total: f64 = buf[1..].iter().map(|c| c.norm_sqr() as f64).sum();
                let lowp: f64 = buf
                    .iter()
                    .zip(&low)
                    .filter(|(_, l)| **l)
                    .map(|(c, _)| c.norm_sqr() as f64)
                    .sum();
                (total > 0.0).then(|| lowp / total)
            },
        )
        .collect();
    let (sum, count) = fractions
        .into_iter()
        .flatten()
        .fold((0f64, 0usize), |(s, n), v| (s + v, n + 1));
    (count > 0).then(|| sum / count as f64 / white)
}
