//! The energy of whole masks: totals, swap deltas, windows and per-cell energies, the
//! slow and sure sums the optimizer's incremental bookkeeping is checked against.

use super::*;
use crate::swap::arrays::as_arrays;

impl Energy {
    /// Total energy of fixed-size values.
    pub fn total_of<const D: usize>(&self, values: &[[f32; D]]) -> f64 {
        self.local_energies(values).iter().sum()
    }

    /// Energy change if cells `p` and `q` exchanged their (fixed-size) values.
    #[inline]
    pub fn delta_of<const D: usize>(
        &self,
        values: &[[f32; D]],
        p: usize,
        q: usize,
        coords: &mut [usize],
    ) -> f64 {
        let (vp, vq) = (values[p], values[q]);
        let mut delta = 0f64;
        self.for_window(p, coords, |r, w| {
            if r != q {
                let vr = &values[r];
                delta += (w * self.term(&vq, vr)) as f64 - (w * self.term(&vp, vr)) as f64;
            }
        });
        self.for_window(q, coords, |r, w| {
            if r != p {
                let vr = &values[r];
                delta += (w * self.term(&vp, vr)) as f64 - (w * self.term(&vq, vr)) as f64;
            }
        });
        2.0 * delta
    }

    /// Σ w·f(v, v_r) over the window of `cell` without `skip`, in f64; each (cell, w, w·f) is
    /// pushed to `buf`. Returns the sum and the weight of `skip` if it is in the window.
    #[inline]
    pub fn window_sum<const D: usize>(
        &self,
        values: &[[f32; D]],
        cell: usize,
        v: &[f32; D],
        skip: usize,
        coords: &mut [usize],
        buf: &mut Vec<(usize, f32, f32)>,
    ) -> (f64, f32) {
        buf.clear();
        let mut sum = 0f64;
        let mut w_skip = 0f32;
        self.for_window(cell, coords, |r, w| {
            if r == skip {
                w_skip = w;
            } else {
                let t = w * self.term(v, &values[r]);
                sum += t as f64;
                buf.push((r, w, t));
            }
        });
        (sum, w_skip)
    }

    /// Each cell's own energy Σ_r w·f(v_p, v_r) (E is their sum). Where every offset of the
    /// window has its mirror (the usual kernels), summed pair by pair: each pair's term
    /// with c + o, then with c − o, in window order — the order the optimizer's screen
    /// reproduces while computing each pair's term once.
    pub fn local_energies<const D: usize>(&self, values: &[[f32; D]]) -> Vec<f64> {
        use rayon::prelude::*;
        // Each cell's sum is computed alone, in the same order: the same bytes on any number
        // of threads.
        let half = self.half_window();
        values
            .par_iter()
            .enumerate()
            .map_init(
                || vec![0usize; self.dims.len()],
                |coords, (p, vp)| match half {
                    Some(h) => self.half_sum(values, p, coords, h),
                    None => {
                        let mut s = 0f64;
                        self.for_window(p, coords, |r, w| {
                            s += (w * self.term(vp, &values[r])) as f64
                        });
                        s
                    }
                },
            )
            .collect()
    }

    /// Calls `f(neighbour, weight)` for every cell in the window of `cell`.
    #[inline]
    fn for_window(&self, cell: usize, coords: &mut [usize], mut f: impl FnMut(usize, f32)) {
        if self.locate(cell, coords) {
            for (o, &d) in self.offsets.iter().zip(&self.flat) {
                f((cell as isize + d) as usize, o.w);
            }
            return;
        }
        for (i, o) in self.offsets.iter().enumerate() {
            if let Some(r) = self.neighbour(cell, coords, false, i, 1) {
                f(r, o.w);
            }
        }
    }

    /// Total energy of `values` (cells × dim, channel fastest), in f64.
    pub fn total(&self, values: &[f32]) -> f64 {
        match self.dim {
            1 => self.total_of(&as_arrays::<1>(values)),
            2 => self.total_of(&as_arrays::<2>(values)),
            3 => self.total_of(&as_arrays::<3>(values)),
            _ => self.total_of(&as_arrays::<4>(values)),
        }
    }

    /// Energy change if the values of cells `p` and `q` were exchanged (copies the values:
    /// for tests and one-off use; the optimizer keeps fixed-size values).
    pub fn swap_delta(&self, values: &[f32], p: usize, q: usize, coords: &mut [usize]) -> f64 {
        match self.dim {
            1 => self.delta_of(&as_arrays::<1>(values), p, q, coords),
            2 => self.delta_of(&as_arrays::<2>(values), p, q, coords),
            3 => self.delta_of(&as_arrays::<3>(values), p, q, coords),
            _ => self.delta_of(&as_arrays::<4>(values), p, q, coords),
        }
    }
}
