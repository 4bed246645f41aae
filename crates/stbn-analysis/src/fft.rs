//! DFTs of 2-D planes and 1-D sequences with one planner per size and reused buffers.

use rustfft::num_complex::Complex32;
use rustfft::{Fft, FftPlanner};
use std::sync::Arc;

/// Forward plans for a W×H plane (x fastest), shareable between threads.
#[derive(Clone)]
pub(crate) struct Plan2d {
    w: usize,
    h: usize,
    row: Arc<dyn Fft<f32>>,
    col: Arc<dyn Fft<f32>>,
}

impl Plan2d {
    pub(crate) fn new(w: usize, h: usize) -> Self {
        let mut p = FftPlanner::new();
        Self {
            w,
            h,
            row: p.plan_fft_forward(w),
            col: p.plan_fft_forward(h),
        }
    }

    /// Forward 2-D DFT of `buf` (W×H, x fastest) in place.
    pub(crate) fn transform(&self, buf: &mut [Complex32], s: &mut Scratch) {
        let (w, h) = (self.w, self.h);
        s.fft.resize(
            self.row
                .get_inplace_scratch_len()
                .max(self.col.get_inplace_scratch_len()),
            Complex32::default(),
        );
        self.row
            .process_with_scratch(buf, &mut s.fft[..self.row.get_inplace_scratch_len()]);
        s.col.resize(h, Complex32::default());
        for x in 0..w {
            for y in 0..h {
                s.col[y] = buf[y * w + x];
            }
            self.col
                .process_with_scratch(&mut s.col, &mut s.fft[..self.col.get_inplace_scratch_len()]);
            for y in 0..h {
                buf[y * w + x] = s.col[y];
            }
        }
    }

    /// |DFT|² of `values` (x fastest) into `power`; `buf` is scratch.
    pub(crate) fn power(
        &self,
        values: &[f32],
        power: &mut [f32],
        buf: &mut Vec<Complex32>,
        s: &mut Scratch,
    ) {
        buf.clear();
        buf.extend(values.iter().map(|&v| Complex32::new(v, 0.0)));
        self.transform(buf, s);
        for (p, c) in power.iter_mut().zip(buf.iter()) {
            *p = c.norm_sqr();
        }
    }
}

/// Scratch buffers of one thread, reused across transforms.
#[derive(Default)]
pub(crate) struct Scratch {
    col: Vec<Complex32>,
    fft: Vec<Complex32>,
}

/// Forward plan for sequences of length n.
#[derive(Clone)]
pub(crate) struct Plan1d(Arc<dyn Fft<f32>>);

impl Plan1d {
    pub(crate) fn new(n: usize) -> Self {
        Self(FftPlanner::new().plan_fft_forward(n))
    }

    /// Forward DFT of `buf` in place.
    pub(crate) fn process(&self, buf: &mut [Complex32], s: &mut Scratch) {
        s.fft
            .resize(self.0.get_inplace_scratch_len(), Complex32::default());
        self.0.process_with_scratch(buf, &mut s.fft);
    }
}

/// Distance of frequency bin `k` of an n-point DFT from DC, in cycles per sample.
pub(crate) fn freq(k: usize, n: usize) -> f64 {
    k.min(n - k) as f64 / n as f64
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The textbook O(n²) 2-D DFT in f64.
    fn naive_dft(values: &[f32], w: usize, h: usize) -> Vec<(f64, f64)> {
        let mut out = Vec::with_capacity(w * h);
        for v in 0..h {
            for u in 0..w {
                let (mut re, mut im) = (0f64, 0f64);
                for y in 0..h {
                    for x in 0..w {
                        let a = -2.0
                            * std::f64::consts::PI
                            * ((u * x) as f64 / w as f64 + (v * y) as f64 / h as f64);
                        re += values[y * w + x] as f64 * a.cos();
                        im += values[y * w + x] as f64 * a.sin();
                    }
                }
                out.push((re, im));
            }
        }
        out
    }

    #[test]
    fn rustfft_plane_matches_the_naive_dft() {
        for (w, h) in [(8, 8), (5, 3), (12, 7), (1, 6), (16, 1)] {
            let values: Vec<f32> = (0..w * h)
                .map(|i| ((i * 7919 + 13) % 101) as f32 / 101.0)
                .collect();
            let plan = Plan2d::new(w, h);
            let mut buf: Vec<Complex32> = values.iter().map(|&v| Complex32::new(v, 0.0)).collect();
            plan.transform(&mut buf, &mut Scratch::default());
            let want = naive_dft(&values, w, h);
            for (i, (c, (re, im))) in buf.iter().zip(&want).enumerate() {
                assert!(
                    (c.re as f64 - re).abs() < 1e-4 && (c.im as f64 - im).abs() < 1e-4,
                    "{w}x{h} bin {i}: {c} vs {re}+{im}i"
                );
            }
            let mut power = vec![0f32; w * h];
            plan.power(
                &values,
                &mut power,
                &mut Vec::new(),
                &mut Scratch::default(),
            );
            for (p, (re, im)) in power.iter().zip(&want) {
                assert!((*p as f64 - (re * re + im * im)).abs() < 1e-3);
            }
        }
    }

    #[test]
    fn frequencies_fold_at_nyquist() {
        assert_eq!(freq(0, 8), 0.0);
        assert_eq!(freq(1, 8), 0.125);
        assert_eq!(freq(7, 8), 0.125);
        assert_eq!(freq(4, 8), 0.5);
        assert_eq!(freq(2, 5), 0.4);
        assert_eq!(freq(3, 5), 0.4);
    }
}
