//! The energy of a vector mask (design notes §4, restricted to axis groups as in §2):
//!
//! E = Σ_{p ≠ q} w(p, q) · exp(−D(v_p, v_q)^e / σ_s²)
//!
//! - w(p, q) is the scalar generator's kernel: for cells that differ only along the axes of
//!   one group, w = weight_g · exp(−Σ_a Δ_a² / (2σ_a²)) (unnormalized, NVIDIA's cutoff per
//!   axis); 0 for every other pair. Stored as f32 (the fixed-point table over its scale).
//! - D is the value distance: L1, L2, L∞, or 1 − a·b for "negative dot" (0 for equal unit
//!   vectors, 2 for opposite ones; negated dot shifted to be ≥ 0 so that larger means more
//!   different on every component).
//! - e = d/2 for d-component values (Georgiev & Fajardo 2016), or 1 when turned off.
//!
//! Ordered pairs, so every unordered pair counts twice. A swap changes only the terms of its
//! two cells: [`Energy::swap_delta`] sums over their kernel windows.

use crate::kernel::Kernel;
use crate::{CoreError, Shape};

use super::form::L2Power;
pub(super) use super::form::with_term;

/// How far apart two values are.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Distance {
    /// Σ |a_i − b_i|.
    L1,
    /// Euclidean.
    L2,
    /// max |a_i − b_i|.
    LInf,
    /// 1 − a·b (for unit vectors).
    NegDot,
}

impl Distance {
    /// Name used on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Distance::L1 => "l1",
            Distance::L2 => "l2",
            Distance::LInf => "linf",
            Distance::NegDot => "negdot",
        }
    }

    /// The distance between `a` and `b` (same length).
    #[inline]
    pub fn between(self, a: &[f32], b: &[f32]) -> f32 {
        match self {
            Distance::L1 => a.iter().zip(b).map(|(x, y)| (x - y).abs()).sum(),
            Distance::L2 => a
                .iter()
                .zip(b)
                .map(|(x, y)| (x - y) * (x - y))
                .sum::<f32>()
                .sqrt(),
            Distance::LInf => a
                .iter()
                .zip(b)
                .map(|(x, y)| (x - y).abs())
                .fold(0.0, f32::max),
            Distance::NegDot => (1.0 - a.iter().zip(b).map(|(x, y)| x * y).sum::<f32>()).max(0.0),
        }
    }
}

/// One neighbour offset of a kernel window.
#[derive(Debug, Clone, Copy)]
struct Offset {
    group: u8,
    /// Offsets along the group's axes (at most 4 axes per group here).
    d: [i16; 4],
    w: f32,
}

/// The exponent e of the value term, by case.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Power {
    One,
    Half,
    OneAndHalf,
    Two,
    Other,
}

/// One offset of the half window: its index, and whether it is its own mirror (its term
/// counted once).
#[derive(Debug, Clone, Copy)]
pub(crate) struct HalfEntry {
    pub(crate) index: usize,
    pub(crate) once: bool,
}

/// Entries of the value-term table.
const TABLE: usize = 1 << 14;

/// Energy of vector values on a shape, with its kernel windows.
#[derive(Debug, Clone)]
pub struct Energy {
    /// exp(−u/σ_s²) for u = D^e in [0, max D^e], linearly interpolated: smooth in u, so the
    /// interpolation error is tiny.
    table: Box<[f32; TABLE]>,
    table_scale: f32,
    /// Flat index deltas of every offset, valid for cells whose window does not wrap.
    flat: Vec<isize>,
    /// The window as mirror pairs ([`Energy::half_window`]), found once.
    half: Option<Vec<HalfEntry>>,
    /// Per axis, the largest |offset| of any window: cells at least this far from both ends
    /// of every axis take the flat path.
    reach: Vec<usize>,
    /// Per axis, the flat index change of offset o at coordinate c:
    /// `wrap[a][c · (2·reach + 1) + o + reach]`, or `isize::MIN` off a non-toroidal edge.
    wrap: Vec<Vec<isize>>,
    dims: Vec<usize>,
    toroidal: Vec<bool>,
    groups: Vec<Vec<usize>>,
    offsets: Vec<Offset>,
    dim: usize,
    distance: Distance,
    exponent: f32,
    /// The exponent's case, matched once per term instead of compared.
    power: Power,
    inv_sigma2: f32,
    /// Weight λ of the per-channel terms (0: the joint term alone).
    channel_weight: f32,
}

impl Energy {
    /// The energy for `dim`-component values; `kernel` gives the position weights.
    pub fn new(
        shape: &Shape,
        groups: &[Vec<usize>],
        kernel: &Kernel,
        dim: usize,
        distance: Distance,
        value_sigma: f64,
        g_and_f_exponent: bool,
    ) -> Result<Self, CoreError> {
        if !(value_sigma.is_finite() && value_sigma > 0.0) {
            return Err(CoreError::InvalidParameter(format!(
                "value sigma {value_sigma}; expected a finite number > 0"
            )));
        }
        if groups.iter().any(|g| g.len() > 4) {
            return Err(CoreError::InvalidParameter(
                "swap optimization supports groups of at most 4 axes".into(),
            ));
        }
        let scale = kernel.scale as f32;
        let mut offsets = Vec::new();
        for (gi, gk) in kernel.groups.iter().enumerate() {
            for (i, &t) in gk.table.iter().enumerate() {
                if t == 0 {
                    continue;
                }
                let mut rest = i;
                let mut d = [0i16; 4];
                for (k, r) in gk.ranges.iter().enumerate() {
                    d[k] = (r.lo + (rest % r.len()) as i32) as i16;
                    rest /= r.len();
                }
                offsets.push(Offset {
                    group: gi as u8,
                    d,
                    w: t as f32 / scale,
                });
            }
        }
        let strides = shape.strides();
        let mut reach = vec![0usize; shape.ndim()];
        let flat: Vec<isize> = offsets
            .iter()
            .map(|o| {
                let mut f = 0isize;
                for (k, &a) in groups[o.group as usize].iter().enumerate() {
                    f += o.d[k] as isize * strides[a] as isize;
                    reach[a] = reach[a].max(o.d[k].unsigned_abs() as usize);
                }
                f
            })
            .collect();
        let wrap: Vec<Vec<isize>> = (0..shape.ndim())
            .map(|a| {
                let (n, r) = (shape.dims()[a] as isize, reach[a] as isize);
                let mut t = Vec::with_capacity((n * (2 * r + 1)) as usize);
                for c in 0..n {
                    for o in -r..=r {
                        let mut x = c + o;
                        if x < 0 || x >= n {
                            if !shape.toroidal()[a] {
                                t.push(isize::MIN);
                                continue;
                            }
                            x = x.rem_euclid(n);
                        }
                        t.push((x - c) * strides[a] as isize);
                    }
                }
                t
            })
            .collect();
        let exponent = if g_and_f_exponent {
            dim as f32 / 2.0
        } else {
            1.0
        };
        let inv_sigma2 = (1.0 / (value_sigma * value_sigma)) as f32;
        // Largest distance for values in [−1, 1]^dim (unit vectors are inside too).
        let max_d = match distance {
            Distance::L1 => 2.0 * dim as f64,
            Distance::L2 => 2.0 * (dim as f64).sqrt(),
            Distance::LInf | Distance::NegDot => 2.0,
        };
        let max_u = max_d.powf(exponent as f64);
        let table_scale = ((TABLE - 2) as f64 / max_u) as f32;
        let table: Box<[f32; TABLE]> = (0..TABLE)
            .map(|i| (-(i as f64 / table_scale as f64) * inv_sigma2 as f64).exp() as f32)
            .collect::<Vec<f32>>()
            .try_into()
            .expect("TABLE entries");
        let mut energy = Self {
            table,
            table_scale,
            flat,
            half: None,
            reach,
            wrap,
            dims: shape.dims().to_vec(),
            toroidal: shape.toroidal().to_vec(),
            groups: groups.to_vec(),
            offsets,
            dim,
            distance,
            exponent,
            power: match exponent {
                1.0 => Power::One,
                0.5 => Power::Half,
                1.5 => Power::OneAndHalf,
                2.0 => Power::Two,
                _ => Power::Other,
            },
            inv_sigma2,
            channel_weight: 0.0,
        };
        energy.half = energy.mirror_pairs();
        Ok(energy)
    }

    /// Neighbours in one window.
    pub fn window_len(&self) -> usize {
        self.offsets.len()
    }

    /// Components per value.
    pub fn dim(&self) -> usize {
        self.dim
    }

    /// Adds λ·Σ_c exp(−|a_c − b_c|^e / σ_s²) to every value term (the joint term's form on
    /// each channel alone): each channel's own blue-noise energy beside the joint one, as
    /// FAST keeps a loss per channel. Keeps the channels blue while the swaps improve the joint
    /// values. λ must be finite and ≥ 0.
    pub fn with_channel_weight(mut self, weight: f64) -> Result<Self, CoreError> {
        if !(weight.is_finite() && weight >= 0.0) {
            return Err(CoreError::InvalidParameter(format!(
                "channel weight {weight}; expected a finite number >= 0"
            )));
        }
        self.channel_weight = weight as f32;
        Ok(self)
    }

    /// The distance, the exponent e and the per-channel weight λ (for loops compiled for one
    /// form of the term).
    pub(super) fn form(&self) -> (Distance, f32, f32) {
        (self.distance, self.exponent, self.channel_weight)
    }

    /// exp(−|d|^e / σ_s²) for one channel's difference `d`, from the table.
    #[inline(always)]
    pub(super) fn channel_term(&self, d: f32) -> f32 {
        self.term_of_distance(d.abs())
    }

    /// The value-term table and its entries per unit of u (for loops that interpolate it
    /// themselves, as [`Self::lookup`] does).
    pub(super) fn table(&self) -> (&[f32], f32) {
        (&self.table[..], self.table_scale)
    }

    /// The largest u the table holds (lookups clamp there).
    pub(super) fn table_end(&self) -> f32 {
        (TABLE - 1) as f32 / self.table_scale
    }

    /// σ_s⁻², and the table's largest error against the exponential it samples (linear
    /// interpolation: step² / 8 in units of u / σ_s², where the exponential's curvature ≤ 1).
    pub(super) fn exponential(&self) -> (f32, f64) {
        let step = self.inv_sigma2 as f64 / self.table_scale as f64;
        (self.inv_sigma2, step * step / 8.0)
    }

    /// The value term exp(−D^e / σ_s²), with the exponential from a table of 16384 samples
    /// (linear interpolation, error below 1e-6 at σ_s = 1); the same function everywhere, so
    /// energies and swap deltas agree.
    #[inline]
    pub fn value_term(&self, a: &[f32], b: &[f32]) -> f32 {
        let mut t = self.term_of_distance(self.distance.between(a, b));
        if self.channel_weight > 0.0 {
            let c: f32 = a.iter().zip(b).map(|(x, y)| self.channel_term(x - y)).sum();
            t += self.channel_weight * c;
        }
        t
    }

    /// exp(−d^e / σ_s²) for a value distance `d`, from the table.
    #[inline(always)]
    fn term_of_distance(&self, d: f32) -> f32 {
        let u = match self.power {
            Power::One => d,
            Power::Half => d.sqrt(),
            Power::OneAndHalf => d * d.sqrt(),
            Power::Two => d * d,
            Power::Other => d.powf(self.exponent),
        };
        self.lookup(u)
    }

    /// exp(−u / σ_s²), linearly interpolated in the table (clamped at its end).
    #[inline(always)]
    pub(super) fn lookup(&self, u: f32) -> f32 {
        let x = u * self.table_scale;
        // Through i32 (u ≥ 0, so the same index as a usize cast): fewer instructions.
        let i = (x as i32).min(TABLE as i32 - 2) as usize;
        let f = (x - i as f32).min(1.0);
        let t = &self.table;
        t[i & (TABLE - 1)] + f * (t[(i + 1) & (TABLE - 1)] - t[i & (TABLE - 1)])
    }

    /// [`Self::value_term`] on fixed-size values (the hot path).
    #[inline(always)]
    pub(crate) fn term<const D: usize>(&self, a: &[f32; D], b: &[f32; D]) -> f32 {
        with_term!(self, D, t, t(a, b))
    }

    /// [`Self::term`] for any form.
    #[inline(always)]
    pub(crate) fn general_term<const D: usize>(&self, a: &[f32; D], b: &[f32; D]) -> f32 {
        let mut d = 0f32;
        match self.distance {
            Distance::L1 => {
                for k in 0..D {
                    d += (a[k] - b[k]).abs();
                }
            }
            Distance::L2 => {
                for k in 0..D {
                    d += (a[k] - b[k]) * (a[k] - b[k]);
                }
                d = d.sqrt();
            }
            Distance::LInf => {
                for k in 0..D {
                    d = d.max((a[k] - b[k]).abs());
                }
            }
            Distance::NegDot => {
                let mut dot = 0f32;
                for k in 0..D {
                    dot += a[k] * b[k];
                }
                d = (1.0 - dot).max(0.0);
            }
        }
        let mut t = self.term_of_distance(d);
        if self.channel_weight > 0.0 {
            let mut c = 0f32;
            for k in 0..D {
                c += self.channel_term(a[k] - b[k]);
            }
            t += self.channel_weight * c;
        }
        t
    }

    /// The L2 term for one power `P` with or without the channel terms (`CH`):
    /// [`Self::term`]'s own arithmetic, without its branches, for loops that pick their form
    /// once ([`with_term`]).
    #[inline(always)]
    pub(crate) fn term_l2<const D: usize, P: L2Power, const CH: bool>(
        &self,
        a: &[f32; D],
        b: &[f32; D],
    ) -> f32 {
        let mut d = 0f32;
        for k in 0..D {
            d += (a[k] - b[k]) * (a[k] - b[k]);
        }
        let mut t = self.lookup(P::pow(d.sqrt()));
        if CH {
            let mut c = 0f32;
            for k in 0..D {
                c += self.lookup(P::pow((a[k] - b[k]).abs()));
            }
            t += self.channel_weight * c;
        }
        t
    }

    /// The power and channel flag of [`Self::term_l2`] where the term has that form (an L2
    /// distance with e = 1/2, 1, 3/2 or 2).
    #[inline(always)]
    pub(crate) fn l2_form(&self) -> Option<(Power, bool)> {
        (self.distance == Distance::L2 && self.power != Power::Other)
            .then_some((self.power, self.channel_weight > 0.0))
    }

    /// Axis sizes, per axis the reach of the windows, and whether every axis wraps.
    pub(super) fn layout(&self) -> (&[usize], &[usize], bool) {
        (&self.dims, &self.reach, self.toroidal.iter().all(|&t| t))
    }

    /// The axes of each group (a window entry differs from its cell along one group only).
    pub(super) fn groups(&self) -> &[Vec<usize>] {
        &self.groups
    }

    /// Every window offset as (offset along each axis, weight), in window order.
    pub(super) fn offsets(&self) -> impl Iterator<Item = (Vec<isize>, f32)> + '_ {
        self.offsets.iter().map(|o| {
            let mut d = vec![0isize; self.dims.len()];
            for (k, &a) in self.groups[o.group as usize].iter().enumerate() {
                d[a] = o.d[k] as isize;
            }
            (d, o.w)
        })
    }

    /// The value term computed directly (the table's reference).
    pub fn value_term_exact(&self, a: &[f32], b: &[f32]) -> f64 {
        let d = self.distance.between(a, b) as f64;
        let joint = (-(d.powf(self.exponent as f64)) * self.inv_sigma2 as f64).exp();
        let e = self.exponent as f64;
        let channels: f64 = a
            .iter()
            .zip(b)
            .map(|(x, y)| (-((x - y).abs() as f64).powf(e) * self.inv_sigma2 as f64).exp())
            .sum();
        joint + self.channel_weight as f64 * channels
    }
}

mod half;
mod totals;
