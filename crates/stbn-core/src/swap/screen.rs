//! A quick first look at a proposed swap: both windows summed in f32 over a padded copy of
//! the values (a halo of each axis's reach: no window wraps), heaviest entries first, stopping
//! once the sum reaches the cells' present energies. Most proposals are rejected here; any
//! whose quick sum does not clear its error bound is decided by the exact f64 sums, so every
//! decision is the exact path's and the runs give the same bytes.

use rayon::prelude::*;

use super::Energy;
use super::energy::with_term;
#[cfg(target_arch = "x86_64")]
use super::screen_simd::Simd;

/// Padded values and the window's flat offsets into them.
#[derive(Debug, Clone)]
pub(super) struct Screen<const D: usize> {
    padded: Vec<[f32; D]>,
    /// The cell each padded entry copies.
    cells: Vec<u32>,
    /// Flat offset of every window entry in the padded layout, and its weight.
    offsets: Vec<isize>,
    weights: Vec<f32>,
    /// The same entries heaviest first, for the quick look's early stop.
    heavy: Vec<(isize, f32)>,
    dims: Vec<usize>,
    reach: Vec<usize>,
    strides: Vec<usize>,
    /// Bit mask of each group's axes.
    group_axes: Vec<u32>,
    /// Relative rounding bound of a quick sum (≥ its f32 error over the window).
    rounding: f64,
    /// The vector loop, where the CPU and the form of the term allow it.
    #[cfg(target_arch = "x86_64")]
    simd: Option<Simd>,
    /// Bound on a quick delta's error from the vector loop's exponential (0 without it).
    approximation: f64,
}

#[cfg(test)]
impl<const D: usize> Screen<D> {
    /// The same screen on the plain Rust loop (tests reach it on any CPU).
    fn portable(mut self) -> Self {
        #[cfg(target_arch = "x86_64")]
        {
            self.simd = None;
        }
        self.approximation = 0.0;
        self
    }

    /// The same screen on the AVX2 loop where AVX-512 would run (tests reach both loops).
    fn narrow(mut self) -> Self {
        #[cfg(target_arch = "x86_64")]
        if let Some(s) = &mut self.simd {
            s.narrow();
        }
        self
    }
}

/// Largest padded size against the values' own, beyond which the exact path runs alone
/// (small masks, whose halo may be many times their size, are padded whatever it costs).
const MAX_GROWTH: usize = 4;
/// Padded cells always allowed.
const SMALL: usize = 1 << 20;
/// Window entries summed between two looks at the quick look's running total.
const BLOCK: usize = 32;

impl<const D: usize> Screen<D> {
    /// The screen for `values`, or `None` where an axis does not wrap (its windows lose
    /// entries at the edges) or the halo would more than quadruple a large mask's values.
    pub(super) fn new(energy: &Energy, values: &[[f32; D]]) -> Option<Self> {
        let (dims, reach, toroidal) = energy.layout();
        let padded_dims: Vec<usize> = dims.iter().zip(reach).map(|(n, r)| n + 2 * r).collect();
        let padded_cells: usize = padded_dims.iter().product();
        let too_big = padded_cells > MAX_GROWTH * values.len() && padded_cells > SMALL;
        if !toroidal || too_big || values.len() > u32::MAX as usize {
            return None;
        }
        let mut strides = vec![1usize; dims.len()];
        for a in 1..dims.len() {
            strides[a] = strides[a - 1] * padded_dims[a - 1];
        }
        let (offsets, weights): (Vec<isize>, Vec<f32>) = energy
            .offsets()
            .map(|(d, w)| {
                let flat = d.iter().zip(&strides).map(|(&o, &s)| o * s as isize);
                (flat.sum::<isize>(), w)
            })
            .unzip();
        let cells = cell_map(dims, reach, &padded_dims);
        let padded = cells.par_iter().map(|&i| values[i as usize]).collect();
        let n = offsets.len().max(1) as f64;
        let mut heavy: Vec<(isize, f32)> = offsets
            .iter()
            .copied()
            .zip(weights.iter().copied())
            .collect();
        heavy.sort_by(|a, b| b.1.total_cmp(&a.1).then(a.0.cmp(&b.0)));
        #[cfg(target_arch = "x86_64")]
        let simd = Simd::new(energy, &heavy, padded_cells * D);
        #[cfg(target_arch = "x86_64")]
        let approximation = simd.as_ref().map_or(0.0, |s| {
            let (_, table_error) = energy.exponential();
            let per_term = s.error_per_term(table_error, D);
            // Both windows, and the delta doubles them.
            4.0 * per_term * weights.iter().map(|&w| w as f64).sum::<f64>()
        });
        #[cfg(not(target_arch = "x86_64"))]
        let approximation = 0.0;
        Some(Self {
            padded,
            cells,
            offsets,
            weights,
            heavy,
            dims: dims.to_vec(),
            reach: reach.to_vec(),
            strides,
            group_axes: energy
                .groups()
                .iter()
                .map(|g| g.iter().fold(0u32, |m, &a| m | 1 << a))
                .collect(),
            rounding: 2.0 * n * f64::from(f32::EPSILON),
            #[cfg(target_arch = "x86_64")]
            simd,
            approximation,
        })
    }

    /// Padded index of the cell at `coords`.
    #[inline]
    pub(super) fn index(&self, coords: &[usize]) -> usize {
        coords
            .iter()
            .zip(&self.reach)
            .zip(&self.strides)
            .map(|((c, r), s)| (c + r) * s)
            .sum()
    }

    /// Whether `q` is `p` or may lie in a window of `p`: it differs along the axes of one
    /// group only, within reach on each (around the torus). Such pairs take the exact path,
    /// which leaves their own term out.
    #[inline]
    pub(super) fn near(&self, cp: &[usize], cq: &[usize]) -> bool {
        let mut differ = 0u32;
        for (a, ((&x, &y), (&n, &r))) in cp
            .iter()
            .zip(cq)
            .zip(self.dims.iter().zip(&self.reach))
            .enumerate()
        {
            let d = x.abs_diff(y);
            if d.min(n - d) > r {
                return false;
            }
            differ |= ((d != 0) as u32) << a;
        }
        differ == 0 || self.group_axes.iter().any(|&g| differ & !g == 0)
    }

    /// [`Energy::window_sum`] over the padded copy: the same terms in the same order, so the
    /// same f64 sum, without wrapping.
    #[inline]
    pub(super) fn exact_sum(
        &self,
        energy: &Energy,
        at: usize,
        v: &[f32; D],
        skip: usize,
        buf: &mut Vec<(usize, f32, f32)>,
    ) -> (f64, f32) {
        buf.clear();
        let (mut sum, mut w_skip) = (0f64, 0f32);
        with_term!(energy, D, term, {
            for (&o, &w) in self.offsets.iter().zip(&self.weights) {
                let i = (at as isize + o) as usize;
                let r = self.cells[i] as usize;
                if r == skip {
                    w_skip = w;
                } else {
                    let t = w * term(v, &self.padded[i]);
                    sum += t as f64;
                    buf.push((r, w, t));
                }
            }
        });
        (sum, w_skip)
    }

    /// The padded values one component per plane (the vector loop loads eight cells at once).
    #[cfg(target_arch = "x86_64")]
    pub(super) fn planes(&self) -> Vec<f32> {
        let len = self.padded.len();
        let mut planes = vec![0f32; len * D];
        for (i, v) in self.padded.iter().enumerate() {
            for (k, &x) in v.iter().enumerate() {
                planes[k * len + i] = x;
            }
        }
        planes
    }

    /// Whether the quick look rejects swapping the cells at `c.0` and `c.1` (values `v`,
    /// energies `local`): the exact delta would then be ≥ 0. Pairs within reach of each
    /// other are never rejected here (the exact path leaves their own term out).
    #[inline]
    pub(super) fn rejects(
        &self,
        e: &Energy,
        c: (&[usize], &[usize]),
        v: (&[f32; D], &[f32; D]),
        local: (f64, f64),
    ) -> bool {
        if self.near(c.0, c.1) {
            return false;
        }
        // The quick delta 2(s − L) of the two windows' sum s must clear the rounding of s
        // (over both windows' entries: twice one window's bound), the exponential's
        // approximation, and the local energies' f64 rounding.
        let l = local.0 + local.1;
        let keep = 2.0 - 4.0 * self.rounding;
        if keep <= 0.0 {
            return false;
        }
        let threshold = (2.0 * l + self.approximation + 1e-12 * l.abs() + f64::MIN_POSITIVE) / keep;
        self.pair_sum(e, (self.index(c.0), self.index(c.1)), v, threshold) as f64 >= threshold
    }

    /// p's window with q's value plus q's window with p's value (padded indices `at`), in
    /// f32, up to `threshold`: every term is ≥ 0, so the sum, heaviest entries first, stops
    /// once it gets there. With AVX-512 or AVX2 the vector loop, else the exact path's terms.
    #[inline]
    fn pair_sum(
        &self,
        energy: &Energy,
        at: (usize, usize),
        v: (&[f32; D], &[f32; D]),
        threshold: f64,
    ) -> f32 {
        #[cfg(target_arch = "x86_64")]
        if let Some(s) = &self.simd {
            let flat = self.padded.as_flattened();
            // SAFETY: `Simd::new` checked the CPU, and that every padded index times D fits
            // an i32; `at` holds padded cells' indices and each offset stays in the halo.
            #[allow(unsafe_code)]
            return unsafe { s.pair_sum(flat, (at.0 as i32, at.1 as i32), v, threshold, BLOCK) };
        }
        let p = &self.padded;
        let (ap, aq) = (at.0 as isize, at.1 as isize);
        with_term!(energy, D, term, {
            let (mut a, mut b) = (0f32, 0f32);
            for block in self.heavy.chunks(BLOCK) {
                for &(o, w) in block {
                    a += w * term(v.1, &p[(ap + o) as usize]);
                    b += w * term(v.0, &p[(aq + o) as usize]);
                }
                if (a + b) as f64 >= threshold {
                    return a + b;
                }
            }
            a + b
        })
    }

    /// Writes `v` to every image of the cell at `coords`.
    pub(super) fn set(&mut self, coords: &[usize], v: [f32; D]) {
        // Per axis, the padded coordinates c + r + k·n inside [0, n + 2r).
        let images: Vec<Vec<usize>> = coords
            .iter()
            .zip(self.dims.iter().zip(&self.reach))
            .map(|(&c, (&n, &r))| {
                let mut out = Vec::with_capacity(3);
                let mut p = (c + r) % n;
                while p < n + 2 * r {
                    out.push(p);
                    p += n;
                }
                out
            })
            .collect();
        let mut pick = vec![0usize; images.len()];
        loop {
            let at: usize = pick
                .iter()
                .zip(&images)
                .zip(&self.strides)
                .map(|((&k, im), &s)| im[k] * s)
                .sum();
            self.padded[at] = v;
            let mut a = 0;
            loop {
                if a == pick.len() {
                    return;
                }
                pick[a] += 1;
                if pick[a] < images[a].len() {
                    break;
                }
                pick[a] = 0;
                a += 1;
            }
        }
    }
}

/// The cell each padded entry copies (axis sizes `dims`, a halo of `reach` on each side), by
/// rows along x in parallel.
fn cell_map(dims: &[usize], reach: &[usize], padded_dims: &[usize]) -> Vec<u32> {
    // Per axis, each padded coordinate's flat contribution in the values' own layout.
    let mut stride = 1;
    let maps: Vec<Vec<u32>> = dims
        .iter()
        .zip(reach)
        .zip(padded_dims)
        .map(|((&n, &r), &pn)| {
            let m = (0..pn)
                .map(|pc| (((pc + n * r - r) % n) * stride) as u32)
                .collect();
            stride *= n;
            m
        })
        .collect();
    let mut cells = vec![0u32; padded_dims.iter().product()];
    cells
        .par_chunks_mut(padded_dims[0])
        .enumerate()
        .for_each(|(row, out)| {
            let (mut rest, mut base) = (row, 0u32);
            for (m, &pn) in maps.iter().zip(padded_dims).skip(1) {
                base += m[rest % pn];
                rest /= pn;
            }
            for (o, &x) in out.iter_mut().zip(&maps[0]) {
                *o = base + x;
            }
        });
    cells
}

mod local;
#[cfg(test)]
mod tests;
