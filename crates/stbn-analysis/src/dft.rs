//! Power spectra of planes and lines of a mask, averaged over the other axes, and the
//! figures derived from them: log-magnitude images, radial profiles, autocorrelation.

use rayon::prelude::*;
use rustfft::num_complex::Complex32;

use crate::fft::{Plan1d, Plan2d, Scratch, freq};
use crate::{AnalysisError, MaskView};

/// Mean normalized power of every plane over two axes (first axis fastest). Each plane has its
/// mean removed and its power divided by (cells × variance), so white noise is ≈ 1 at every
/// non-DC frequency and the DC bin is 0.
#[derive(Debug, Clone, PartialEq)]
pub struct PlaneSpectrum {
    /// The two axes (0 = x, 1 = y, 2 = z, …).
    pub axes: [usize; 2],
    /// Sizes of the two axes.
    pub size: [usize; 2],
    /// Power per frequency bin, DC at index 0 (unshifted).
    pub power: Vec<f64>,
}

/// Averaged power spectrum of the planes over `axes` of `mask`.
pub fn plane_spectrum<'a>(
    mask: impl Into<MaskView<'a>>,
    axes: [usize; 2],
) -> Result<PlaneSpectrum, AnalysisError> {
    let mask = mask.into();
    let (sizes, data) = mask.sections(&axes)?;
    let (w, h) = (sizes[0], sizes[1]);
    let n = w * h;
    let plan = Plan2d::new(w, h);
    let power = mean_power(&data, n, |buf, scratch| plan.transform(buf, scratch));
    Ok(PlaneSpectrum {
        axes,
        size: [w, h],
        power,
    })
}

/// Mean normalized power of every line along `axis` (same normalization as
/// [`PlaneSpectrum`]); index k is k cycles per line length.
pub fn axis_spectrum<'a>(
    mask: impl Into<MaskView<'a>>,
    axis: usize,
) -> Result<Vec<f64>, AnalysisError> {
    let mask = mask.into();
    let (sizes, data) = mask.sections(&[axis])?;
    let n = sizes[0];
    let plan = Plan1d::new(n);
    Ok(mean_power(&data, n, |buf, scratch| {
        plan.process(buf, scratch)
    }))
}

/// Groups the copies of [`mean_power`] are summed in: enough to keep both cores busy, few
/// enough that their partial sums take no more memory than the mask in f64.
const SUM_GROUPS: usize = 16;

/// The mean normalized power of every copy of `n` cells in `data` (copies that are
/// constant add nothing), by the forward transform `dft`; DC is zero.
fn mean_power(
    data: &[f32],
    n: usize,
    dft: impl Fn(&mut [Complex32], &mut Scratch) + Sync,
) -> Vec<f64> {
    // Copies are summed in a fixed number of groups, in order, so that the result does not
    // depend on how rayon splits the work (the same bits in every run and on every machine).
    let copies = data.len() / n;
    let per_group = copies.div_ceil(SUM_GROUPS).max(1);
    let sum = data
        .par_chunks(n * per_group)
        .map_init(
            || (Vec::new(), Vec::new(), Scratch::default()),
            |(vals, buf, scratch), group| {
                let mut acc = vec![0f64; n];
                for copy in group.chunks(n) {
                    vals.clear();
                    vals.extend_from_slice(copy);
                    if let Some(scale) = centre(vals) {
                        buf.clear();
                        buf.extend(vals.iter().map(|&v| Complex32::new(v, 0.0)));
                        dft(buf, scratch);
                        for (a, c) in acc.iter_mut().zip(buf.iter()) {
                            *a += c.norm_sqr() as f64 * scale;
                        }
                    }
                }
                acc
            },
        )
        .collect::<Vec<_>>()
        .into_iter()
        .fold(vec![0f64; n], add);
    let copies = copies as f64;
    let mut power: Vec<f64> = sum.into_iter().map(|v| v / copies).collect();
    // The mean was removed; what is left at DC is rounding.
    power[0] = 0.0;
    power
}

/// Removes the mean; returns 1 / (cells × variance), or `None` for a constant copy.
fn centre(vals: &mut [f32]) -> Option<f64> {
    let n = vals.len() as f64;
    let mean = vals.iter().map(|&v| v as f64).sum::<f64>() / n;
    let mut var = 0f64;
    for v in vals.iter_mut() {
        let d = *v as f64 - mean;
        var += d * d;
        *v = d as f32;
    }
    (var > 0.0).then(|| 1.0 / var)
}

fn add(mut a: Vec<f64>, b: Vec<f64>) -> Vec<f64> {
    for (x, y) in a.iter_mut().zip(b) {
        *x += y;
    }
    a
}

/// A curve sampled at increasing abscissae.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Profile {
    /// Abscissae: cycles per pixel for spectra, pixels for autocorrelation.
    pub x: Vec<f64>,
    /// Mean value in each bin.
    pub y: Vec<f64>,
}

impl PlaneSpectrum {
    /// log10 of the magnitude, DC moved to the centre, first axis fastest (for images).
    pub fn log_magnitude_centred(&self) -> Vec<f32> {
        let [w, h] = self.size;
        let mut out = vec![0f32; w * h];
        for y in 0..h {
            for x in 0..w {
                let p = self.power[y * w + x];
                let (sx, sy) = ((x + w / 2) % w, (y + h / 2) % h);
                out[sy * w + sx] = (p.sqrt().max(1e-6)).log10() as f32;
            }
        }
        out
    }

    /// [`Self::log_magnitude_centred`] scaled to 0–255 between its smallest non-DC and its
    /// largest value, for a gray image.
    pub fn image_u8(&self) -> Vec<u8> {
        let img = self.log_magnitude_centred();
        let [w, h] = self.size;
        let dc = (h / 2) * w + w / 2;
        let (lo, hi) = img
            .iter()
            .enumerate()
            .filter(|&(i, _)| i != dc)
            .fold((f32::MAX, f32::MIN), |(lo, hi), (_, &v)| {
                (lo.min(v), hi.max(v))
            });
        let span = if hi > lo { hi - lo } else { 1.0 };
        img.iter()
            .map(|&v| ((v - lo) / span * 255.0).round().clamp(0.0, 255.0) as u8)
            .collect()
    }

    /// Radially averaged power: bins of width 1 / max(W, H) cycles per pixel, DC left out.
    pub fn radial(&self) -> Profile {
        let [w, h] = self.size;
        let step = 1.0 / w.max(h) as f64;
        let bins = ((0.5f64.hypot(0.5) / step).ceil() as usize) + 1;
        let (mut sum, mut count) = (vec![0f64; bins], vec![0usize; bins]);
        for y in 0..h {
            for x in 0..w {
                let r = freq(x, w).hypot(freq(y, h));
                let b = (r / step).round() as usize;
                if b > 0 {
                    sum[b] += self.power[y * w + x];
                    count[b] += 1;
                }
            }
        }
        collect_bins(&sum, &count, step)
    }

    /// Radially averaged autocorrelation of the planes (1 at distance 0), by toroidal distance
    /// in pixels rounded to the nearest integer, up to half the smaller axis.
    pub fn radial_autocorrelation(&self) -> Profile {
        let [w, h] = self.size;
        // The power is real and even, so its forward DFT is n × its inverse DFT.
        let mut buf: Vec<Complex32> = self
            .power
            .iter()
            .map(|&p| Complex32::new(p as f32, 0.0))
            .collect();
        Plan2d::new(w, h).transform(&mut buf, &mut Scratch::default());
        let n = (w * h) as f64;
        let bins = w.min(h) / 2 + 1;
        let (mut sum, mut count) = (vec![0f64; bins], vec![0usize; bins]);
        for y in 0..h {
            for x in 0..w {
                let dx = x.min(w - x) as f64;
                let dy = y.min(h - y) as f64;
                let b = dx.hypot(dy).round() as usize;
                if b < bins {
                    sum[b] += buf[y * w + x].re as f64 / n;
                    count[b] += 1;
                }
            }
        }
        collect_bins(&sum, &count, 1.0)
    }
}

fn collect_bins(sum: &[f64], count: &[usize], step: f64) -> Profile {
    let mut p = Profile::default();
    for (b, (&s, &c)) in sum.iter().zip(count).enumerate() {
        if c > 0 {
            p.x.push(b as f64 * step);
            p.y.push(s / c as f64);
        }
    }
    p
}

/// A 1-D spectrum from [`axis_spectrum`] as a profile over 0 < f ≤ 0.5 cycles per sample.
pub fn spectrum_profile(power: &[f64]) -> Profile {
    let n = power.len();
    let mut p = Profile::default();
    for k in 1..=n / 2 {
        p.x.push(k as f64 / n as f64);
        // Fold the negative frequency onto the positive one.
        let v = if 2 * k == n {
            power[k]
        } else {
            0.5 * (power[k] + power[n - k])
        };
        p.y.push(v);
    }
    p
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ScalarMask;
    use stbn_core::rng::SplitMix64;

    fn white(dims: &[usize], seed: u64) -> ScalarMask {
        let mut rng = SplitMix64::new(seed, 0);
        let n = dims.iter().product();
        ScalarMask::new(dims, (0..n).map(|_| rng.next_f64() as f32).collect()).unwrap()
    }

    #[test]
    fn white_noise_is_flat_and_uncorrelated() {
        let mask = white(&[64, 64, 16], 1);
        let s = plane_spectrum(&mask, [0, 1]).unwrap();
        assert_eq!(s.power[0], 0.0);
        let mean = s.power[1..].iter().sum::<f64>() / (s.power.len() - 1) as f64;
        // Parseval: the normalized non-DC power sums to the cell count.
        assert!(
            (mean - 4096.0 / 4095.0).abs() < 1e-5,
            "mean normalized power {mean}"
        );
        let r = s.radial();
        assert!(r.y.iter().all(|&v| (0.7..1.3).contains(&v)), "{:?}", r.y);
        let a = s.radial_autocorrelation();
        assert_eq!(a.x[0], 0.0);
        assert!((a.y[0] - 1.0).abs() < 1e-4, "r(0) = {}", a.y[0]);
        assert!(a.y[1..].iter().all(|v| v.abs() < 0.05), "{:?}", a.y);
        let z = axis_spectrum(&mask, 2).unwrap();
        let zm = z[1..].iter().sum::<f64>() / 15.0;
        assert!((zm - 16.0 / 15.0).abs() < 1e-5, "{zm}");
    }

    #[test]
    fn autocorrelation_matches_direct_correlation() {
        let (w, h) = (9, 6);
        let mask = white(&[w, h], 5);
        let a = plane_spectrum(&mask, [0, 1])
            .unwrap()
            .radial_autocorrelation();
        let v: Vec<f64> = mask.values().iter().map(|&v| v as f64).collect();
        let mean = v.iter().sum::<f64>() / v.len() as f64;
        let var = v.iter().map(|x| (x - mean).powi(2)).sum::<f64>();
        let mut sum = [0f64; 4];
        let mut count = [0usize; 4];
        for dy in 0..h {
            for dx in 0..w {
                let d = (dx.min(w - dx) as f64).hypot(dy.min(h - dy) as f64).round() as usize;
                if d >= 4 {
                    continue;
                }
                let mut c = 0f64;
                for y in 0..h {
                    for x in 0..w {
                        c += (v[y * w + x] - mean) * (v[(y + dy) % h * w + (x + dx) % w] - mean);
                    }
                }
                sum[d] += c / var;
                count[d] += 1;
            }
        }
        for d in 0..4 {
            let want = sum[d] / count[d] as f64;
            assert!((a.y[d] - want).abs() < 1e-4, "d {d}: {} vs {want}", a.y[d]);
        }
    }

    #[test]
    fn a_pure_tone_lands_in_its_bin() {
        // cos(2π·3x/16) along x: power only at ±3 cycles.
        let (w, h) = (16, 8);
        let vals: Vec<f32> = (0..w * h)
            .map(|i| (2.0 * std::f32::consts::PI * 3.0 * (i % w) as f32 / w as f32).cos())
            .collect();
        let mask = ScalarMask::new(&[w, h], vals).unwrap();
        let s = plane_spectrum(&mask, [0, 1]).unwrap();
        let total: f64 = s.power.iter().sum();
        assert!((s.power[3] + s.power[13]) / total > 0.999);
        let img = s.log_magnitude_centred();
        let peak = img
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.total_cmp(b.1))
            .unwrap()
            .0;
        assert!(
            peak == 4 * w + 8 - 3 || peak == 4 * w + 8 + 3,
            "peak at {peak}"
        );
        let gray = s.image_u8();
        assert_eq!((gray[peak], gray[4 * w + 8]), (255, 0));
        let line = axis_spectrum(&mask, 0).unwrap();
        let p = spectrum_profile(&line);
        assert_eq!(p.x[2], 3.0 / 16.0);
        assert!(p.y[2] > 0.99 * p.y.iter().sum::<f64>());
    }

    #[test]
    fn constant_and_tiny_masks_do_not_produce_nan() {
        let mask = ScalarMask::new(&[4, 1, 3], vec![0.5; 12]).unwrap();
        let s = plane_spectrum(&mask, [0, 2]).unwrap();
        assert!(s.power.iter().all(|v| *v == 0.0));
        assert!(s.log_magnitude_centred().iter().all(|v| v.is_finite()));
        assert!(s.radial_autocorrelation().y.iter().all(|v| v.is_finite()));
        let one = ScalarMask::new(&[1, 1], vec![0.5]).unwrap();
        let s = plane_spectrum(&one, [0, 1]).unwrap();
        assert!(s.radial().y.is_empty());
        assert!(plane_spectrum(&one, [0, 2]).is_err());
    }
}
