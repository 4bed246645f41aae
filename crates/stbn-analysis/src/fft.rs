//! Power spectra of 2-D slices and 1-D sequences with one planner and reused buffers.

use rustfft::num_complex::Complex32;
use rustfft::{Fft, FftPlanner};
use std::sync::Arc;

/// Plans for a W×H slice, shareable between threads.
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

    /// |DFT|² of `values` (x fastest) into `power`; `buf` and `col` are scratch.
    pub(crate) fn power(
        &self,
        values: &[f32],
        power: &mut [f32],
        buf: &mut Vec<Complex32>,
        col: &mut Vec<Complex32>,
    ) {
        let (w, h) = (self.w, self.h);
        buf.clear();
        buf.extend(values.iter().map(|&v| Complex32::new(v, 0.0)));
        self.row.process(buf);
        col.resize(h, Complex32::default());
        for x in 0..w {
            for y in 0..h {
                col[y] = buf[y * w + x];
            }
            self.col.process(col);
            for y in 0..h {
                power[y * w + x] = col[y].norm_sqr();
            }
        }
    }
}

/// Plan for sequences of length n.
pub(crate) fn plan_1d(n: usize) -> Arc<dyn Fft<f32>> {
    FftPlanner::new().plan_fft_forward(n)
}

/// Distance of frequency bin `k` of an n-point DFT from DC, in cycles per sample.
pub(crate) fn freq(k: usize, n: usize) -> f64 {
    k.min(n - k) as f64 / n as f64
}
