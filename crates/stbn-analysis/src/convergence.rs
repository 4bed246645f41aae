//! Convergence of thresholded masks over frames (design notes §7): per-pixel Monte Carlo
//! means and exponential moving averages of `[mask < t]`, their RMSE against t, raw and
//! after a toroidal Gaussian blur. Frames loop past the mask's last slice; frame counts in
//! the billions cost no more than a few periods, because one period is summed (MC) or
//! applied as one affine map (EMA) in closed form.

use rayon::prelude::*;

use crate::{AnalysisError, GaussianBlur, MaskView};

/// The thresholds (stochastic transparency α) of the paper's experiments.
pub const DEFAULT_THRESHOLDS: [f64; 5] = [0.1, 0.25, 0.5, 0.75, 0.9];

/// What to measure.
#[derive(Debug, Clone, PartialEq)]
pub struct ConvergenceParams {
    /// Thresholds t in [0, 1]; each integrand is `[mask < t]` with true value t.
    pub thresholds: Vec<f64>,
    /// Frame counts at which the error is measured (≥ 1; sorted and deduplicated).
    pub frames: Vec<usize>,
    /// σ in pixels of the blur applied before the blurred RMSE.
    pub blur_sigma: f64,
}

impl Default for ConvergenceParams {
    fn default() -> Self {
        Self {
            thresholds: DEFAULT_THRESHOLDS.to_vec(),
            frames: powers_of_two(1024),
            blur_sigma: 1.0,
        }
    }
}

/// 1, 2, 4, … up to and including `max` (which is added if it is not a power of two).
pub fn powers_of_two(max: usize) -> Vec<usize> {
    let mut v: Vec<usize> = std::iter::successors(Some(1usize), |&k| k.checked_mul(2))
        .take_while(|&k| k <= max)
        .collect();
    if max > 0 && v.last() != Some(&max) {
        v.push(max);
    }
    v
}

/// RMSE curves, one per threshold.
#[derive(Debug, Clone, PartialEq)]
pub struct ConvergenceCurves {
    /// Frame counts measured.
    pub frames: Vec<usize>,
    /// Thresholds, in the order of the curves.
    pub thresholds: Vec<f64>,
    /// RMSE of the per-pixel estimate, `[threshold][checkpoint]`.
    pub raw: Vec<Vec<f64>>,
    /// RMSE after the blur, `[threshold][checkpoint]`.
    pub blurred: Vec<Vec<f64>>,
}

impl ConvergenceCurves {
    /// Mean over thresholds of the raw RMSE, per checkpoint.
    pub fn mean_raw(&self) -> Vec<f64> {
        mean_over(&self.raw)
    }

    /// Mean over thresholds of the blurred RMSE, per checkpoint.
    pub fn mean_blurred(&self) -> Vec<f64> {
        mean_over(&self.blurred)
    }

    /// The RMSE for `threshold` after `frames` frames, if both were measured.
    pub fn at(&self, threshold: f64, frames: usize, blurred: bool) -> Option<f64> {
        let t = self.thresholds.iter().position(|&t| t == threshold)?;
        let k = self.frames.iter().position(|&k| k == frames)?;
        Some(if blurred {
            self.blurred[t][k]
        } else {
            self.raw[t][k]
        })
    }
}

fn mean_over(curves: &[Vec<f64>]) -> Vec<f64> {
    let n = curves.first().map_or(0, Vec::len);
    (0..n)
        .map(|k| curves.iter().map(|c| c[k]).sum::<f64>() / curves.len() as f64)
        .collect()
}

/// Checked parameters, frames sorted.
struct Checked {
    frames: Vec<usize>,
    blur: GaussianBlur,
}

fn check(params: &ConvergenceParams) -> Result<Checked, AnalysisError> {
    if let Some(&t) = params.thresholds.iter().find(|t| !(0.0..=1.0).contains(*t)) {
        return Err(AnalysisError::Parameter {
            name: "threshold",
            value: t,
            expected: "a number in [0, 1]",
        });
    }
    if params.thresholds.is_empty() || params.frames.is_empty() || params.frames.contains(&0) {
        return Err(AnalysisError::Parameter {
            name: "thresholds/frames",
            value: 0.0,
            expected: "at least one threshold and frame counts ≥ 1",
        });
    }
    if !(params.blur_sigma.is_finite() && params.blur_sigma > 0.0) {
        return Err(AnalysisError::Parameter {
            name: "blur sigma",
            value: params.blur_sigma,
            expected: "a finite number > 0",
        });
    }
    let mut frames = params.frames.clone();
    frames.sort_unstable();
    frames.dedup();
    Ok(Checked {
        frames,
        blur: GaussianBlur::new(params.blur_sigma),
    })
}

/// Measures an error image `e` (estimate − truth): (raw RMSE, blurred RMSE).
struct Meter<'a> {
    blur: &'a GaussianBlur,
    w: usize,
    h: usize,
    err: Vec<f32>,
    out: Vec<f32>,
    tmp: Vec<f32>,
}

impl<'a> Meter<'a> {
    fn new(blur: &'a GaussianBlur, w: usize, h: usize) -> Self {
        Self {
            blur,
            w,
            h,
            err: vec![0.0; w * h],
            out: vec![0.0; w * h],
            tmp: Vec::new(),
        }
    }

    fn measure(&mut self, estimate: impl Iterator<Item = f64>, truth: f64) -> (f64, f64) {
        let mut raw = 0f64;
        for (e, m) in self.err.iter_mut().zip(estimate) {
            let d = m - truth;
            raw += d * d;
            *e = d as f32;
        }
        self.blur
            .apply(&self.err, &mut self.out, self.w, self.h, &mut self.tmp);
        let blurred: f64 = self.out.iter().map(|&v| (v as f64).powi(2)).sum();
        let n = self.err.len() as f64;
        ((raw / n).sqrt(), (blurred / n).sqrt())
    }
}

fn geometry(mask: &MaskView<'_>) -> (usize, usize, usize) {
    let w = mask.dims()[0];
    let h = mask.dims().get(1).copied().unwrap_or(1);
    (w, h, mask.slices())
}

/// Per-pixel Monte Carlo mean of `[mask < t]` over the first k frames, against t.
pub fn monte_carlo<'a>(
    mask: impl Into<MaskView<'a>>,
    params: &ConvergenceParams,
) -> Result<ConvergenceCurves, AnalysisError> {
    let mask = mask.into();
    let c = check(params)?;
    let (w, h, z) = geometry(&mask);
    let s = w * h;
    let values = mask.values();
    let per_threshold: Vec<(Vec<f64>, Vec<f64>)> = params
        .thresholds
        .par_iter()
        .map(|&t| {
            let tf = t as f32;
            let mut full = vec![0u32; s];
            for slice in values.chunks(s) {
                for (c, &v) in full.iter_mut().zip(slice) {
                    *c += u32::from(v < tf);
                }
            }
            let mut raw = vec![0f64; c.frames.len()];
            let mut blurred = vec![0f64; c.frames.len()];
            let mut meter = Meter::new(&c.blur, w, h);
            let mut partial = vec![0u32; s];
            for r in 0..z {
                for (i, &k) in c.frames.iter().enumerate() {
                    if k % z != r {
                        continue;
                    }
                    let q = (k / z) as u64;
                    let est = full
                        .iter()
                        .zip(&partial)
                        .map(|(&f, &p)| (q * f as u64 + p as u64) as f64 / k as f64);
                    (raw[i], blurred[i]) = meter.measure(est, t);
                }
                for (p, &v) in partial.iter_mut().zip(&values[r * s..(r + 1) * s]) {
                    *p += u32::from(v < tf);
                }
            }
            (raw, blurred)
        })
        .collect();
    Ok(collect(c.frames, params, per_threshold))
}

/// Per-pixel EMA of `[mask < t]` (the first frame starts the average, then
/// e ← e + alpha·(b − e)), against t, after k frames.
pub fn ema<'a>(
    mask: impl Into<MaskView<'a>>,
    params: &ConvergenceParams,
    alpha: f64,
) -> Result<ConvergenceCurves, AnalysisError> {
    let mask = mask.into();
    if !(alpha > 0.0 && alpha <= 1.0) {
        return Err(AnalysisError::Parameter {
            name: "EMA alpha",
            value: alpha,
            expected: "a number in (0, 1]",
        });
    }
    let c = check(params)?;
    let (w, h, z) = geometry(&mask);
    let s = w * h;
    let values = mask.values();
    // One period as an affine map e ↦ A·e + resp, A = (1 − alpha)^Z.
    let log_keep = (-alpha).ln_1p();
    let per_threshold: Vec<(Vec<f64>, Vec<f64>)> = params
        .thresholds
        .par_iter()
        .map(|&t| {
            let tf = t as f32;
            let bit = |f: usize, p: usize| f64::from(u8::from(values[f * s + p] < tf));
            let step = |e: &mut [f64], f: usize| {
                for (p, e) in e.iter_mut().enumerate() {
                    *e += alpha * (bit(f, p) - *e);
                }
            };
            let mut resp = vec![0f64; s];
            for f in 0..z {
                step(&mut resp, f);
            }
            let mut e: Vec<f64> = (0..s).map(|p| bit(0, p)).collect();
            let mut pos = 1usize;
            let mut raw = vec![0f64; c.frames.len()];
            let mut blurred = vec![0f64; c.frames.len()];
            let mut meter = Meter::new(&c.blur, w, h);
            for (i, &k) in c.frames.iter().enumerate() {
                let mut m = k - pos;
                while m > 0 && !pos.is_multiple_of(z) {
                    step(&mut e, pos % z);
                    pos += 1;
                    m -= 1;
                }
                let periods = m / z;
                if periods > 0 {
                    let x = periods as f64 * z as f64 * log_keep;
                    let keep = x.exp();
                    // (1 − A^n) / (1 − A), stable for alpha near 0 and exact for alpha = 1.
                    let gain = x.exp_m1() / (z as f64 * log_keep).exp_m1();
                    for (e, &r) in e.iter_mut().zip(&resp) {
                        *e = keep * *e + gain * r;
                    }
                    pos += periods * z;
                    m -= periods * z;
                }
                for _ in 0..m {
                    step(&mut e, pos % z);
                    pos += 1;
                }
                (raw[i], blurred[i]) = meter.measure(e.iter().copied(), t);
            }
            (raw, blurred)
        })
        .collect();
    Ok(collect(c.frames, params, per_threshold))
}

fn collect(
    frames: Vec<usize>,
    params: &ConvergenceParams,
    per_threshold: Vec<(Vec<f64>, Vec<f64>)>,
) -> ConvergenceCurves {
    let (raw, blurred) = per_threshold.into_iter().unzip();
    ConvergenceCurves {
        frames,
        thresholds: params.thresholds.clone(),
        raw,
        blurred,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ScalarMask;
    use stbn_core::rng::SplitMix64;

    fn random_mask(dims: &[usize], seed: u64) -> ScalarMask {
        let mut rng = SplitMix64::new(seed, 0);
        let n = dims.iter().product();
        ScalarMask::new(dims, (0..n).map(|_| rng.next_f64() as f32).collect()).unwrap()
    }

    /// Frame by frame, in f64, with a direct 2-D convolution for the blur.
    fn direct(mask: &ScalarMask, t: f64, frames: usize, alpha: Option<f64>) -> Vec<(f64, f64)> {
        let (w, h, z) = geometry(&mask.into());
        let s = w * h;
        let blur = GaussianBlur::new(1.0);
        let taps = blur.taps();
        let r = blur.radius() as isize;
        let mut acc = vec![0f64; s];
        let mut out = Vec::new();
        for f in 0..frames {
            for (p, a) in acc.iter_mut().enumerate() {
                let b = f64::from(u8::from(mask.values()[(f % z) * s + p] < t as f32));
                match alpha {
                    None => *a += b,
                    Some(_) if f == 0 => *a = b,
                    Some(al) => *a += al * (b - *a),
                }
            }
            let est: Vec<f64> = acc
                .iter()
                .map(|&a| if alpha.is_some() { a } else { a / (f + 1) as f64 } - t)
                .collect();
            let raw = (est.iter().map(|e| e * e).sum::<f64>() / s as f64).sqrt();
            let mut bl = 0f64;
            for y in 0..h as isize {
                for x in 0..w as isize {
                    let mut v = 0f64;
                    for dy in -r..=r {
                        for dx in -r..=r {
                            let sx = (x + dx).rem_euclid(w as isize) as usize;
                            let sy = (y + dy).rem_euclid(h as isize) as usize;
                            v += taps[(dx + r) as usize] as f64
                                * taps[(dy + r) as usize] as f64
                                * est[sy * w + sx];
                        }
                    }
                    bl += v * v;
                }
            }
            out.push((raw, (bl / s as f64).sqrt()));
        }
        out
    }

    fn close(a: f64, b: f64, what: &str) {
        assert!(
            (a - b).abs() <= 1e-5 * b.abs().max(1e-3),
            "{what}: {a} vs {b}"
        );
    }

    #[test]
    fn monte_carlo_matches_the_frame_by_frame_loop() {
        let mask = random_mask(&[7, 5, 3], 2);
        let params = ConvergenceParams {
            thresholds: vec![0.25, 0.5, 0.9],
            frames: vec![1, 2, 3, 4, 5, 7, 11, 12, 20],
            blur_sigma: 1.0,
        };
        let got = monte_carlo(&mask, &params).unwrap();
        for (ti, &t) in params.thresholds.iter().enumerate() {
            let want = direct(&mask, t, 20, None);
            for (ki, &k) in got.frames.iter().enumerate() {
                close(
                    got.raw[ti][ki],
                    want[k - 1].0,
                    &format!("MC raw t {t} k {k}"),
                );
                close(
                    got.blurred[ti][ki],
                    want[k - 1].1,
                    &format!("MC blur t {t} k {k}"),
                );
            }
        }
    }

    #[test]
    fn ema_matches_the_frame_by_frame_loop_for_stiff_alphas() {
        let mask = random_mask(&[6, 4, 5], 3);
        let params = ConvergenceParams {
            thresholds: vec![0.1, 0.5],
            frames: vec![1, 2, 5, 6, 9, 10, 16, 23, 40],
            blur_sigma: 1.0,
        };
        for alpha in [0.1, 1e-9, 0.5, 0.999_999, 1.0] {
            let got = ema(&mask, &params, alpha).unwrap();
            for (ti, &t) in params.thresholds.iter().enumerate() {
                let want = direct(&mask, t, 40, Some(alpha));
                for (ki, &k) in got.frames.iter().enumerate() {
                    let what = format!("EMA alpha {alpha} t {t} k {k}");
                    close(got.raw[ti][ki], want[k - 1].0, &what);
                    close(got.blurred[ti][ki], want[k - 1].1, &what);
                }
            }
        }
    }

    #[test]
    fn billions_of_frames_reach_the_periodic_limit() {
        let mask = random_mask(&[8, 8, 4], 4);
        let billions = 3_000_000_004usize;
        let params = ConvergenceParams {
            thresholds: vec![0.5],
            frames: vec![1000, billions],
            blur_sigma: 1.0,
        };
        // MC: a whole number of periods is each pixel's mean over the slices.
        let mc = monte_carlo(&mask, &params).unwrap();
        let once = monte_carlo(
            &mask,
            &ConvergenceParams {
                frames: vec![4],
                ..params.clone()
            },
        )
        .unwrap();
        close(mc.raw[0][1], once.raw[0][0], "MC after 3e9 frames");
        assert!(mc.raw[0][1].is_finite() && mc.blurred[0][1].is_finite());
        // EMA: 1000 frames with alpha 0.1 is already periodic; 3e9 + 4 has the same phase.
        let e = ema(&mask, &params, 0.1).unwrap();
        close(e.raw[0][1], e.raw[0][0], "EMA after 3e9 frames");
        close(
            e.blurred[0][1],
            e.blurred[0][0],
            "EMA blurred after 3e9 frames",
        );
        // With alpha 1e-12 the first frame still holds 99.7 % of the weight after 3e9 frames.
        let slow = ema(
            &mask,
            &ConvergenceParams {
                frames: vec![1, billions],
                ..params.clone()
            },
            1e-12,
        )
        .unwrap();
        let (first, last) = (slow.raw[0][0], slow.raw[0][1]);
        assert!(last < first && last > 0.99 * first, "{first} then {last}");
    }

    #[test]
    fn parameters_are_checked() {
        let mask = random_mask(&[4, 4, 2], 5);
        let mut p = ConvergenceParams::default();
        assert_eq!(p.frames.len(), 11);
        p.thresholds = vec![1.5];
        assert!(monte_carlo(&mask, &p).is_err());
        p.thresholds = vec![0.5];
        p.frames = vec![0];
        assert!(monte_carlo(&mask, &p).is_err());
        p.frames = vec![1];
        p.blur_sigma = f64::NAN;
        assert!(ema(&mask, &p, 0.1).is_err());
        p.blur_sigma = 1.0;
        assert!(ema(&mask, &p, 0.0).is_err());
        assert!(ema(&mask, &p, 1.5).is_err());
        assert_eq!(powers_of_two(6), vec![1, 2, 4, 6]);
        assert_eq!(powers_of_two(1), vec![1]);
    }
}
