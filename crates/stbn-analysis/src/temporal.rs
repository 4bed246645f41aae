//! FAST's temporal metric (Donnelly et al. 2024): how fast a thresholded, blurred,
//! EMA-accumulated mask converges, frame by frame.

use rayon::prelude::*;
use stbn_core::rng::SplitMix64;

use crate::{AnalysisError, GaussianBlur, MaskView};

/// Settings of the metric; the defaults are FAST's.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TemporalParams {
    /// Stratified random thresholds.
    pub thresholds: usize,
    /// σ of the toroidal Gaussian blur, in pixels.
    pub sigma: f64,
    /// EMA weight of the newest frame.
    pub alpha: f64,
    /// Frames to run; masks with fewer slices loop.
    pub frames: usize,
    /// Seed of the threshold jitter.
    pub seed: u64,
}

impl Default for TemporalParams {
    fn default() -> Self {
        Self {
            thresholds: 256,
            sigma: 1.3435,
            alpha: 0.1,
            frames: 64,
            seed: 0,
        }
    }
}

/// The per-frame curve and its summary.
#[derive(Debug, Clone, PartialEq)]
pub struct TemporalCurve {
    /// RMS over thresholds of the spatial standard deviation of the blurred EMA image.
    pub per_frame: Vec<f64>,
}

impl TemporalCurve {
    /// Mean of the last `k` frames (all frames if fewer).
    pub fn mean_last(&self, k: usize) -> f64 {
        let tail = &self.per_frame[self.per_frame.len().saturating_sub(k)..];
        tail.iter().sum::<f64>() / tail.len() as f64
    }

    /// FAST's summary: the mean of the last 32 frames.
    pub fn score(&self) -> f64 {
        self.mean_last(32)
    }
}

/// For each of `thresholds` stratified thresholds t: the binary slices `[v < t]`, blurred,
/// accumulated by an EMA over frames (the first frame starts the average); per frame, the
/// spatial variance, averaged over thresholds; the curve is its square root.
pub fn fast_temporal_metric<'a>(
    mask: impl Into<MaskView<'a>>,
    params: &TemporalParams,
) -> Result<TemporalCurve, AnalysisError> {
    let mask = mask.into();
    check(params)?;
    let (w, h) = (mask.dims()[0], mask.dims().get(1).copied().unwrap_or(1));
    let s = w * h;
    let slices = mask.slices();
    let ts = stratified_thresholds(params);
    let values = mask.values();
    Ok(curve(w, h, params, ts.len(), |i, f, bin| {
        let slice = &values[(f % slices) * s..][..s];
        let t = ts[i];
        for (b, &v) in bin.iter_mut().zip(slice) {
            *b = if v < t { 1.0 } else { 0.0 };
        }
    }))
}

/// Checks the metric's settings.
pub(crate) fn check(params: &TemporalParams) -> Result<(), AnalysisError> {
    if !(params.alpha > 0.0 && params.alpha <= 1.0) {
        return Err(AnalysisError::Parameter {
            name: "alpha",
            value: params.alpha,
            expected: "a number in (0, 1]",
        });
    }
    if !(params.sigma.is_finite() && params.sigma > 0.0) {
        return Err(AnalysisError::Parameter {
            name: "sigma",
            value: params.sigma,
            expected: "a finite number > 0",
        });
    }
    if params.thresholds == 0 || params.frames == 0 {
        return Err(AnalysisError::Parameter {
            name: "thresholds/frames",
            value: 0.0,
            expected: "at least 1",
        });
    }
    Ok(())
}

/// FAST's stratified thresholds: (i + u_i) / count with the metric's seed.
fn stratified_thresholds(params: &TemporalParams) -> Vec<f32> {
    let mut rng = SplitMix64::new(params.seed, 0x7E3);
    (0..params.thresholds)
        .map(|i| ((i as f64 + rng.next_f64()) / params.thresholds as f64) as f32)
        .collect()
}

/// The metric's pipeline for any family of binary integrands: `fill(i, frame, out)` writes
/// integrand i's indicator image of `frame`; each is blurred, EMA-accumulated, and the
/// per-frame spatial variances are averaged over the family.
pub(crate) fn curve(
    w: usize,
    h: usize,
    params: &TemporalParams,
    count: usize,
    fill: impl Fn(usize, usize, &mut [f32]) + Sync,
) -> TemporalCurve {
    let s = w * h;
    let blur = GaussianBlur::new(params.sigma);
    let alpha = params.alpha as f32;
    let frames = params.frames;
    let per_integrand: Vec<Vec<f64>> = (0..count)
        .into_par_iter()
        .map_init(
            || (vec![0f32; s], vec![0f32; s], vec![0f32; s], Vec::new()),
            |(bin, blurred, ema, tmp), i| {
                let mut var = Vec::with_capacity(frames);
                for f in 0..frames {
                    fill(i, f, bin);
                    blur.apply(bin, blurred, w, h, tmp);
                    if f == 0 {
                        ema.copy_from_slice(blurred);
                    } else {
                        for (e, &b) in ema.iter_mut().zip(blurred.iter()) {
                            *e += alpha * (b - *e);
                        }
                    }
                    let mean = ema.iter().map(|&v| v as f64).sum::<f64>() / s as f64;
                    let v = ema
                        .iter()
                        .map(|&v| (v as f64 - mean) * (v as f64 - mean))
                        .sum::<f64>()
                        / s as f64;
                    var.push(v);
                }
                var
            },
        )
        .collect();
    let per_frame = (0..frames)
        .map(|f| (per_integrand.iter().map(|v| v[f]).sum::<f64>() / count as f64).sqrt())
        .collect();
    TemporalCurve { per_frame }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ScalarMask;

    /// The metric as a plain loop: same thresholds, direct 2-D convolution, f64 throughout.
    fn direct(mask: &ScalarMask, p: &TemporalParams) -> Vec<f64> {
        let (w, h) = (mask.dims()[0], mask.dims()[1]);
        let s = w * h;
        let blur = GaussianBlur::new(p.sigma);
        let taps = blur.taps();
        let r = blur.radius() as isize;
        let mut rng = SplitMix64::new(p.seed, 0x7E3);
        let ts: Vec<f32> = (0..p.thresholds)
            .map(|i| ((i as f64 + rng.next_f64()) / p.thresholds as f64) as f32)
            .collect();
        let mut var = vec![0f64; p.frames];
        for &t in &ts {
            let mut ema = vec![0f64; s];
            for (f, v) in var.iter_mut().enumerate() {
                let slice = &mask.values()[(f % mask.slices()) * s..][..s];
                for y in 0..h as isize {
                    for x in 0..w as isize {
                        let mut b = 0f64;
                        for dy in -r..=r {
                            for dx in -r..=r {
                                let sx = (x + dx).rem_euclid(w as isize) as usize;
                                let sy = (y + dy).rem_euclid(h as isize) as usize;
                                let on = f64::from(u8::from(slice[sy * w + sx] < t));
                                b += taps[(dx + r) as usize] as f64
                                    * taps[(dy + r) as usize] as f64
                                    * on;
                            }
                        }
                        let e = &mut ema[y as usize * w + x as usize];
                        *e = if f == 0 { b } else { *e + p.alpha * (b - *e) };
                    }
                }
                let mean = ema.iter().sum::<f64>() / s as f64;
                *v += ema.iter().map(|e| (e - mean).powi(2)).sum::<f64>() / s as f64;
            }
        }
        var.iter()
            .map(|v| (v / p.thresholds as f64).sqrt())
            .collect()
    }

    #[test]
    fn matches_a_direct_loop_on_a_tiny_mask() {
        let mut rng = SplitMix64::new(9, 1);
        let dims = [7, 6, 3];
        let values = (0..7 * 6 * 3).map(|_| rng.next_f64() as f32).collect();
        let mask = ScalarMask::new(&dims, values).unwrap();
        let p = TemporalParams {
            thresholds: 16,
            frames: 10,
            ..TemporalParams::default()
        };
        let got = fast_temporal_metric(&mask, &p).unwrap();
        let want = direct(&mask, &p);
        for (f, (a, b)) in got.per_frame.iter().zip(&want).enumerate() {
            assert!((a - b).abs() < 1e-5 * b, "frame {f}: {a} vs {b}");
        }
        assert!(fast_temporal_metric(&mask, &TemporalParams { alpha: 0.0, ..p }).is_err());
    }
}
