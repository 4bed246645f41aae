//! A quick first look at a proposed swap: both window sums in f32 over a padded copy of the
//! values (a halo of each axis's reach, so no window wraps), without the exact path's f64
//! sums, wrap tables and neighbour lists. Most proposals raise the energy and are rejected
//! here; any proposal whose quick delta lies within its rounding bound of zero is decided by
//! the exact sums, so every decision is the exact path's and the runs give the same bytes.

use super::energy::with_term;
#[cfg(target_arch = "x86_64")]
use super::screen_avx2 as avx2;
use super::{Distance, Energy};

/// Padded values and the window's flat offsets into them.
#[derive(Debug, Clone)]
pub(super) struct Screen<const D: usize> {
    padded: Vec<[f32; D]>,
    /// The cell each padded entry copies.
    cells: Vec<u32>,
    /// Flat offset of every window entry in the padded layout, and its weight.
    offsets: Vec<isize>,
    weights: Vec<f32>,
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
}

/// The vector loop's window: offsets and weights padded to a multiple of 8 (weight 0).
#[cfg(target_arch = "x86_64")]
#[derive(Debug, Clone)]
struct Simd {
    offsets: Vec<i32>,
    weights: Vec<f32>,
    form: avx2::Form,
}

/// Largest padded size against the values' own, beyond which the exact path runs alone
/// (small masks, whose halo may be many times their size, are padded whatever it costs).
const MAX_GROWTH: usize = 4;
/// Padded cells always allowed.
const SMALL: usize = 1 << 20;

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
        let mut c = vec![0usize; dims.len()];
        let cells: Vec<u32> = (0..padded_cells)
            .map(|i| {
                let mut rest = i;
                for a in 0..dims.len() {
                    let pc = rest % padded_dims[a];
                    rest /= padded_dims[a];
                    c[a] = (pc + dims[a] * reach[a] - reach[a]) % dims[a];
                }
                flat(&c, dims) as u32
            })
            .collect();
        let padded = cells.iter().map(|&i| values[i as usize]).collect();
        let n = offsets.len().max(1) as f64;
        #[cfg(target_arch = "x86_64")]
        let simd = Simd::new(energy, &offsets, &weights, padded_cells * D);
        #[cfg(target_arch = "x86_64")]
        let approximation = simd.as_ref().map_or(0.0, |s| {
            let (_, table_error) = energy.exponential();
            let per_term =
                (table_error + avx2::EXP_ERROR) * (1.0 + s.form.lambda as f64 * D as f64);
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

    /// Σ w·f(v, v_r) over the window of the cell at padded index `at`, in f32: with AVX2 the
    /// vector loop, else each term the exact path's own (only the order of the sum differs).
    #[inline]
    pub(super) fn sum(&self, energy: &Energy, at: usize, v: &[f32; D]) -> f32 {
        #[cfg(target_arch = "x86_64")]
        if let Some(s) = &self.simd {
            let flat = self.padded.as_flattened();
            // SAFETY: `Simd::new` checked AVX2 and FMA, and that every padded index times D
            // fits an i32; `at` is a padded cell's index and each offset stays in the halo.
            #[allow(unsafe_code)]
            return unsafe {
                if s.form.lambda > 0.0 {
                    avx2::window_sum::<D, true>(flat, &s.offsets, &s.weights, at as i32, v, s.form)
                } else {
                    avx2::window_sum::<D, false>(flat, &s.offsets, &s.weights, at as i32, v, s.form)
                }
            };
        }
        let p = &self.padded;
        with_term!(energy, D, term, {
            // Four independent sums, so the terms' latencies overlap.
            let mut acc = [0f32; 4];
            let offs = self.offsets.chunks_exact(4);
            let ws = self.weights.chunks_exact(4);
            let (rest_o, rest_w) = (offs.remainder(), ws.remainder());
            for (o, w) in offs.zip(ws) {
                for k in 0..4 {
                    acc[k] += w[k] * term(v, &p[(at as isize + o[k]) as usize]);
                }
            }
            for (&o, &w) in rest_o.iter().zip(rest_w) {
                acc[0] += w * term(v, &p[(at as isize + o) as usize]);
            }
            (acc[0] + acc[1]) + (acc[2] + acc[3])
        })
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

    /// [`Energy::local_energies`] over the padded copy (the same sums, in parallel).
    pub(super) fn local_energies(&self, energy: &Energy) -> Vec<f64> {
        use rayon::prelude::*;
        let n: usize = self.dims.iter().product();
        (0..n)
            .into_par_iter()
            .map_init(
                || vec![0usize; self.dims.len()],
                |c, cell| {
                    let mut rest = cell;
                    for (a, &d) in self.dims.iter().enumerate() {
                        c[a] = rest % d;
                        rest /= d;
                    }
                    self.index(c)
                },
            )
            .map(|at| {
                let v = &self.padded[at];
                let mut s = 0f64;
                with_term!(energy, D, term, {
                    for (&o, &w) in self.offsets.iter().zip(&self.weights) {
                        s += (w * term(v, &self.padded[(at as isize + o) as usize])) as f64;
                    }
                });
                s
            })
            .collect()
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
        let a = self.sum(e, self.index(c.0), v.1) as f64;
        let b = self.sum(e, self.index(c.1), v.0) as f64;
        let quick = 2.0 * ((a - local.0) + (b - local.1));
        quick >= self.margin(a, b, local.0 + local.1)
    }

    /// Margin that the quick delta of two sums `a` and `b` must clear for the exact delta to
    /// have the same sign (the local energies add only f64 rounding).
    #[inline]
    fn margin(&self, a: f64, b: f64, local: f64) -> f64 {
        2.0 * self.rounding * (a + b) + self.approximation + 1e-12 * local.abs() + f64::MIN_POSITIVE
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

#[cfg(target_arch = "x86_64")]
impl Simd {
    /// The vector loop for an L2 distance with one of the four exponents, on a CPU with AVX2
    /// and FMA, where `len` padded floats index with i32.
    fn new(energy: &Energy, offsets: &[isize], weights: &[f32], len: usize) -> Option<Self> {
        let (distance, e, lambda) = energy.form();
        let power = avx2::Power::of(e)?;
        let ok = distance == Distance::L2
            && len < i32::MAX as usize
            && !crate::vac::simd::FORCE_PORTABLE.load(std::sync::atomic::Ordering::Relaxed)
            && std::arch::is_x86_feature_detected!("avx2")
            && std::arch::is_x86_feature_detected!("fma");
        if !ok {
            return None;
        }
        let (inv_sigma2, _) = energy.exponential();
        let padded = offsets.len().div_ceil(8) * 8;
        let mut o: Vec<i32> = offsets.iter().map(|&x| x as i32).collect();
        let mut w = weights.to_vec();
        o.resize(padded, 0);
        w.resize(padded, 0.0);
        Some(Self {
            offsets: o,
            weights: w,
            form: avx2::Form {
                inv_sigma2,
                power,
                lambda,
                u_max: energy.table_end(),
            },
        })
    }
}

/// Flat index of `c` in a shape of `dims` (first axis fastest).
fn flat(c: &[usize], dims: &[usize]) -> usize {
    c.iter()
        .zip(dims)
        .rev()
        .fold(0, |acc, (&x, &n)| acc * n + x)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::SplitMix64;
    use crate::swap::{Distance, SampleSpace, SwapOptimizerBuilder, SwapScope};
    use crate::{AxisGroups, Silent};

    fn builder(dims: &[usize], space: SampleSpace) -> SwapOptimizerBuilder {
        SwapOptimizerBuilder::new(dims, space)
            .seed(7)
            .max_swaps(6000)
    }

    /// Every quick sum lies within its stated bound of the exact sum, and the padded copy
    /// follows the values through swaps.
    fn bounds<const D: usize>(b: SwapOptimizerBuilder) {
        let opt = b.build().unwrap();
        let e = &opt.energy;
        let mut values = super::super::energy::as_arrays::<D>(&opt.initial_values());
        let fresh = Screen::new(e, &values).expect("toroidal");
        let mut plain = fresh.clone().portable();
        let mut sc = fresh;
        let n = values.len();
        let mut rng = SplitMix64::new(3, 0);
        let (mut c, mut c2) = (vec![0; opt.shape.ndim()], vec![0; opt.shape.ndim()]);
        let mut buf = Vec::new();
        for _ in 0..300 {
            let (p, q) = (rng.below(n as u64) as usize, rng.below(n as u64) as usize);
            opt.shape.coords(p, &mut c);
            let v = values[q];
            let (exact, _) = e.window_sum(&values, p, &v, usize::MAX, &mut c2, &mut buf);
            for s in [&sc, &plain] {
                let quick = s.sum(e, s.index(&c), &v) as f64;
                let bound = s.rounding * exact + s.approximation / 4.0;
                assert!(
                    (quick - exact).abs() <= bound,
                    "{:?}: quick {quick} exact {exact} bound {bound}",
                    opt.shape.dims()
                );
            }
            // Swap and follow.
            values.swap(p, q);
            opt.shape.coords(q, &mut c2);
            for s in [&mut sc, &mut plain] {
                s.set(&c, values[p]);
                s.set(&c2, values[q]);
            }
        }
        let fresh = Screen::new(e, &values).unwrap();
        assert!(sc.padded == fresh.padded, "padded copy drifted");
    }

    #[test]
    fn quick_sums_stay_within_their_bound() {
        bounds::<2>(builder(&[16, 16, 8], SampleSpace::Uniform(2)));
        bounds::<2>(builder(&[16, 16, 8], SampleSpace::Uniform(2)).channel_weight(0.3));
        bounds::<1>(builder(&[16, 16, 8], SampleSpace::Uniform(1)).channel_weight(0.1));
        bounds::<3>(builder(&[12, 10, 6], SampleSpace::Uniform(3)).channel_weight(0.1));
        bounds::<4>(builder(&[8, 8, 4], SampleSpace::Uniform(4)).channel_weight(0.1));
        bounds::<2>(builder(&[16, 16, 8], SampleSpace::Uniform(2)).exponent(false));
        bounds::<3>(builder(&[16, 16, 4], SampleSpace::Sphere));
        // Stiff value σ (table steps coarse, terms underflow) and huge σ (all terms ≈ 1).
        bounds::<2>(builder(&[16, 16, 8], SampleSpace::Uniform(2)).value_sigma(0.05));
        bounds::<2>(builder(&[16, 16, 8], SampleSpace::Uniform(2)).value_sigma(100.0));
        // Axes of 2 and 1 (windows wrap onto the same cell), and a 4-D grouping.
        bounds::<2>(builder(&[2, 16, 1], SampleSpace::Uniform(2)).sigma(&[3.0]));
        let g = AxisGroups::parse("2Dx1Dx1D").unwrap();
        bounds::<2>(builder(&[8, 8, 4, 4], SampleSpace::Uniform(2)).groups(g));
        // Other distances take the scalar quick loop.
        bounds::<2>(builder(&[16, 16, 8], SampleSpace::Uniform(2)).distance(Distance::L1));
        bounds::<2>(builder(&[16, 16, 4], SampleSpace::Circle).distance(Distance::NegDot));
    }

    /// The optimizer gives the same bytes, trace and energy with and without the screen.
    fn same_run(b: SwapOptimizerBuilder) {
        let mut opt = b.build().unwrap();
        let with = opt.optimize(&mut Silent).unwrap();
        opt.screen = false;
        let without = opt.optimize(&mut Silent).unwrap();
        assert_eq!(
            with.mask.values(),
            without.mask.values(),
            "{:?}",
            opt.shape.dims()
        );
        let (a, b) = (with.trace.last().unwrap(), without.trace.last().unwrap());
        assert_eq!((a.proposed, a.accepted), (b.proposed, b.accepted));
        assert_eq!(a.energy.to_bits(), b.energy.to_bits());
        assert!(a.accepted > 0);
    }

    #[test]
    fn screened_runs_give_the_exact_runs_bytes() {
        same_run(builder(&[16, 16, 8], SampleSpace::Uniform(2)).max_swaps(20_000));
        same_run(builder(&[16, 16, 8], SampleSpace::Uniform(2)).channel_weight(0.08));
        same_run(builder(&[16, 16, 8], SampleSpace::Uniform(1)));
        same_run(builder(&[12, 10, 6], SampleSpace::Uniform(3)).value_sigma(0.1));
        same_run(builder(&[16, 16, 4], SampleSpace::Circle).scope(SwapScope::WithinSlice));
        same_run(builder(&[16, 16, 8], SampleSpace::Uniform(2)).stratified_time(true));
        same_run(builder(&[2, 16, 1], SampleSpace::Uniform(2)).sigma(&[3.0]));
        let g = AxisGroups::parse("2Dx2D").unwrap();
        same_run(builder(&[8, 8, 4, 4], SampleSpace::Uniform(2)).groups(g));
    }
}
