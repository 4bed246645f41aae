//! The fixed-point energy kernel of the supplement's eq. 1.
//!
//! For each group g the kernel is `w_g · exp(-Σ_{a∈g} d_a² / (2σ_a²))` over offsets that
//! change only the axes of g (unnormalized, centre 1), and the pixel's own term `exp(0) = 1`
//! counted once. Values are rounded to integers at a common scale (`2^24` unless the kernel is
//! so wide that the sum of all entries would not fit 31 bits): energies are then sums of
//! integers, exact in any order, so incremental updates never drift and the fast generator
//! matches the brute-force reference bit for bit. The scale is chosen so that the sum of all
//! entries, the largest energy a cell can reach, stays below 2^31.

use crate::{CoreError, Shape};

/// Where the per-axis Gaussian is cut off.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Truncation {
    /// NVIDIA's rule: keep offsets whose 1-D weight is at least `cutoff`, i.e. radius
    /// `floor(sqrt(-2σ² ln cutoff))`, capped at half the axis.
    Cutoff(f64),
    /// Every offset (radius = half the axis, or the whole axis if not toroidal).
    None,
}

impl Default for Truncation {
    fn default() -> Self {
        Truncation::Cutoff(DEFAULT_CUTOFF)
    }
}

/// NVIDIA's kernel cutoff.
pub const DEFAULT_CUTOFF: f64 = 0.005;

/// Preferred fixed-point scale: the energy of a weight-1 Gaussian at distance 0.
pub const PREFERRED_SCALE: u64 = 1 << 24;
/// Largest energy any cell may reach (31 bits: the generator packs a flag bit above it).
pub const MAX_ENERGY: u64 = (1 << 31) - 1;
/// Below this scale the quantized kernel would be too coarse to be useful.
pub const MIN_SCALE: u64 = 1 << 10;

/// Offsets kept along one axis: `lo..=hi`, each a distinct cell.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct AxisRange {
    /// Smallest offset.
    pub lo: i32,
    /// Largest offset.
    pub hi: i32,
}

impl AxisRange {
    /// Number of offsets.
    pub fn len(&self) -> usize {
        (self.hi - self.lo + 1) as usize
    }

    /// Always false: the range holds offset 0.
    pub fn is_empty(&self) -> bool {
        false
    }
}

/// Offsets along an axis of `size` cells for `sigma` and `truncation`.
pub fn axis_range(size: usize, toroidal: bool, sigma: f64, truncation: Truncation) -> AxisRange {
    let cap = if toroidal { size / 2 } else { size - 1 } as i64;
    let r = match truncation {
        Truncation::None => cap,
        Truncation::Cutoff(c) => {
            let r = (-2.0 * sigma * sigma * c.ln()).sqrt().floor();
            if r.is_finite() && r < cap as f64 {
                r as i64
            } else {
                cap
            }
        }
    } as i32;
    // On an even toroidal axis, offsets -size/2 and +size/2 are the same cell: keep one.
    let lo = if toroidal && size.is_multiple_of(2) && r as usize == size / 2 && r > 0 {
        -r + 1
    } else {
        -r
    };
    AxisRange { lo, hi: r }
}

/// The quantized kernel of one axis group.
#[derive(Debug, Clone)]
pub struct GroupKernel {
    /// Axes of the group.
    pub axes: Vec<usize>,
    /// Kept offsets per group axis.
    pub ranges: Vec<AxisRange>,
    /// Weight per offset over the box of `ranges`, first group axis fastest; 0 at the centre.
    pub table: Vec<u32>,
}

impl GroupKernel {
    /// Table index of per-axis offsets `d` (one per group axis), or `None` outside the box.
    pub fn index(&self, d: &[i32]) -> Option<usize> {
        let mut idx = 0usize;
        let mut stride = 1usize;
        for (r, &o) in self.ranges.iter().zip(d) {
            if o < r.lo || o > r.hi {
                return None;
            }
            idx += (o - r.lo) as usize * stride;
            stride *= r.len();
        }
        Some(idx)
    }
}

/// The whole kernel: one table per group plus the self term.
#[derive(Debug, Clone)]
pub struct Kernel {
    /// Fixed-point value of 1.0.
    pub scale: u64,
    /// Energy of a pixel with itself (counted once).
    pub self_term: u32,
    /// One table per group.
    pub groups: Vec<GroupKernel>,
    /// Upper bound of any energy: self term plus every table entry.
    pub max_energy: u64,
}

/// Number of table entries the kernel will have, computed without allocating.
pub fn kernel_entries(
    shape: &Shape,
    groups: &[Vec<usize>],
    sigma: &[f64],
    truncation: Truncation,
) -> u64 {
    groups
        .iter()
        .map(|g| {
            g.iter()
                .map(|&a| {
                    axis_range(shape.dims()[a], shape.toroidal()[a], sigma[a], truncation).len()
                        as u64
                })
                .fold(1u64, |acc, n| acc.saturating_mul(n))
        })
        .fold(0u64, |acc, n| acc.saturating_add(n))
}

impl Kernel {
    /// Builds the quantized tables. `sigma` has one value per axis, `weights` one per group.
    pub fn build(
        shape: &Shape,
        groups: &[Vec<usize>],
        sigma: &[f64],
        weights: &[f64],
        truncation: Truncation,
    ) -> Result<Self, CoreError> {
        // Unquantized tables first, then the largest scale at which all entries sum below 2^32.
        let mut real = Vec::with_capacity(groups.len());
        let mut ranges_all = Vec::with_capacity(groups.len());
        for (g, &w) in groups.iter().zip(weights) {
            let ranges: Vec<AxisRange> = g
                .iter()
                .map(|&a| axis_range(shape.dims()[a], shape.toroidal()[a], sigma[a], truncation))
                .collect();
            let len: usize = ranges.iter().map(|r| r.len()).product();
            let mut t = vec![0f64; len];
            let mut d = vec![0i32; g.len()];
            for (i, slot) in t.iter_mut().enumerate() {
                let mut rest = i;
                let mut e = 0.0;
                for (k, r) in ranges.iter().enumerate() {
                    d[k] = r.lo + (rest % r.len()) as i32;
                    rest /= r.len();
                    let s = sigma[g[k]];
                    e -= (d[k] as f64 * d[k] as f64) / (2.0 * s * s);
                }
                if d.iter().any(|&o| o != 0) {
                    *slot = w * det_exp(e);
                }
            }
            real.push(t);
            ranges_all.push(ranges);
        }
        quantize(groups, ranges_all, real)
    }

    /// The kernel of a renderer's filter (design notes §11): per axis the self-correlation
    /// F of its filter, cut where it falls below `cutoff` of its centre, combined as one
    /// product group or as XY and Z groups weighted w and 1 − w; the self term is 1. Returns
    /// the groups too. Every axis must wrap.
    pub fn from_filter(
        shape: &Shape,
        spec: &crate::filter::FilterSpec,
        cutoff: f64,
    ) -> Result<(Self, Vec<Vec<usize>>), CoreError> {
        use crate::filter::Combine;
        let nd = shape.ndim();
        if let Some(a) = shape.toroidal().iter().position(|t| !t) {
            return Err(CoreError::InvalidParameter(format!(
                "filter-adapted masks need toroidal axes; axis {} is not",
                crate::axis_name(a)
            )));
        }
        let mut per_axis = Vec::with_capacity(nd);
        for (a, &n) in shape.dims().iter().enumerate() {
            let f = if a < 2 { spec.spatial } else { spec.temporal };
            f.check(n, crate::axis_name(a))?;
            let corr = f.self_correlation(n);
            let cap = n / 2;
            let r = (0..=cap)
                .rev()
                .find(|&d| corr[d] >= cutoff * corr[0])
                .unwrap_or(0) as i32;
            let lo = if n.is_multiple_of(2) && r as usize == cap && r > 0 {
                -r + 1
            } else {
                -r
            };
            per_axis.push((AxisRange { lo, hi: r }, corr));
        }
        let value = |a: usize, d: i32| {
            let (_, corr) = &per_axis[a];
            corr[d.rem_euclid(corr.len() as i32) as usize]
        };
        let (groups, weights): (Vec<Vec<usize>>, Vec<f64>) = match spec.combine {
            Combine::Product => (vec![(0..nd).collect()], vec![1.0]),
            Combine::Separate(w) => {
                if nd < 3 {
                    return Err(CoreError::InvalidParameter(
                        "separate filters need a time axis; expected a W×H×Z shape".into(),
                    ));
                }
                (vec![vec![0, 1], (2..nd).collect()], vec![w, 1.0 - w])
            }
        };
        // Centre of each group's table, so that the self term (their weighted sum) is 1.
        let centres: Vec<f64> = groups
            .iter()
            .map(|g| g.iter().map(|&a| value(a, 0)).product::<f64>())
            .collect();
        let norm: f64 = centres.iter().zip(&weights).map(|(c, w)| c * w).sum();
        let mut real = Vec::with_capacity(groups.len());
        let mut ranges_all = Vec::with_capacity(groups.len());
        for (g, &w) in groups.iter().zip(&weights) {
            let ranges: Vec<AxisRange> = g.iter().map(|&a| per_axis[a].0).collect();
            let len: usize = ranges.iter().map(|r| r.len()).product();
            let mut t = vec![0f64; len];
            let mut d = vec![0i32; g.len()];
            for (i, slot) in t.iter_mut().enumerate() {
                let mut rest = i;
                for (k, r) in ranges.iter().enumerate() {
                    d[k] = r.lo + (rest % r.len()) as i32;
                    rest /= r.len();
                }
                if d.iter().any(|&o| o != 0) {
                    *slot = w / norm
                        * g.iter()
                            .zip(&d)
                            .map(|(&a, &o)| value(a, o))
                            .product::<f64>();
                }
            }
            real.push(t);
            ranges_all.push(ranges);
        }
        Ok((quantize(&groups, ranges_all, real)?, groups))
    }
}

/// The largest fixed-point scale (at most 2^24 for 1.0) at which every entry, rounded, plus
/// the self term sums below 2^31. Weights so large that no scale fits (e.g. group weights
/// 1e-6 and 1e6) are divided by the largest entry first: the self term is the same for every
/// cell, so only the ratios between groups decide the ranks.
fn quantize(
    groups: &[Vec<usize>],
    ranges_all: Vec<Vec<AxisRange>>,
    real: Vec<Vec<f64>>,
) -> Result<Kernel, CoreError> {
    match quantize_at(groups, ranges_all.clone(), &real) {
        Err(CoreError::KernelTooLarge { .. }) => {
            let biggest = real.iter().flatten().fold(0f64, |a, &v| a.max(v));
            if biggest <= 1.0 {
                return quantize_at(groups, ranges_all, &real);
            }
            let scaled: Vec<Vec<f64>> = real
                .iter()
                .map(|t| t.iter().map(|v| v / biggest).collect())
                .collect();
            quantize_at(groups, ranges_all, &scaled)
        }
        other => other,
    }
}

fn quantize_at(
    groups: &[Vec<usize>],
    ranges_all: Vec<Vec<AxisRange>>,
    real: &[Vec<f64>],
) -> Result<Kernel, CoreError> {
    let entries: u64 = real.iter().map(|t| t.len() as u64).sum();
    let total: f64 = 1.0 + real.iter().flatten().sum::<f64>();
    let limit = MAX_ENERGY as f64;
    let mut scale = PREFERRED_SCALE.min(((limit - entries as f64) / total).max(0.0).floor() as u64);
    loop {
        if scale < MIN_SCALE {
            return Err(CoreError::KernelTooLarge { entries });
        }
        let quant = |v: f64| (v * scale as f64).round() as u64;
        let sum: u64 = scale + real.iter().flatten().map(|&v| quant(v)).sum::<u64>();
        if sum <= MAX_ENERGY {
            let groups = groups
                .iter()
                .zip(ranges_all)
                .zip(real)
                .map(|((g, ranges), t)| GroupKernel {
                    axes: g.clone(),
                    ranges,
                    table: t.iter().map(|&v| quant(v) as u32).collect(),
                })
                .collect();
            return Ok(Kernel {
                scale,
                self_term: scale as u32,
                groups,
                max_energy: sum,
            });
        }
        scale = scale * 99 / 100;
    }
}

/// `exp(x)` for `x ≤ 0` from IEEE-exact operations only, so kernel tables are the same on
/// every platform (libm's `exp` may differ in the last bit between systems).
pub fn det_exp(x: f64) -> f64 {
    if x.is_nan() {
        return f64::NAN;
    }
    if x < -745.0 {
        return 0.0;
    }
    // fdlibm's split of ln 2: the high part has trailing zero bits, so k·LN2_HI is exact.
    const LN2_HI: f64 = f64::from_bits(0x3fe6_2e42_fee0_0000);
    const LN2_LO: f64 = f64::from_bits(0x3dea_39ef_3579_3c76);
    let k = (x / std::f64::consts::LN_2).round();
    let r = (x - k * LN2_HI) - k * LN2_LO;
    // Taylor series on |r| ≤ ln2/2: 20 terms are far past f64 precision.
    let mut term = 1.0;
    let mut sum = 1.0;
    for i in 1..=20 {
        term = term * r / i as f64;
        sum += term;
    }
    let mut k = k as i32;
    let mut out = sum;
    while k < -1000 {
        out *= f64::from_bits(((1023 - 1000) as u64) << 52);
        k += 1000;
    }
    while k > 1000 {
        out *= f64::from_bits(((1023 + 1000) as u64) << 52);
        k -= 1000;
    }
    out * f64::from_bits(((1023 + k) as u64) << 52)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn det_exp_matches_std() {
        for i in 0..2000 {
            let x = -(i as f64) * 0.37;
            let a = det_exp(x);
            let b = x.exp();
            assert!((a - b).abs() <= b * 1e-14 + 1e-300, "{x}: {a} vs {b}");
        }
        assert_eq!(det_exp(-800.0), 0.0);
    }

    #[test]
    fn nvidia_radius_for_sigma_1_9_is_6() {
        let r = axis_range(128, true, 1.9, Truncation::default());
        assert_eq!((r.lo, r.hi), (-6, 6));
        // capped at half the axis, one cell for ±size/2 on an even axis
        let r = axis_range(8, true, 1.9, Truncation::default());
        assert_eq!((r.lo, r.hi), (-3, 4));
        let r = axis_range(2, true, 1.9, Truncation::default());
        assert_eq!((r.lo, r.hi), (0, 1));
        let r = axis_range(5, false, 1.9, Truncation::None);
        assert_eq!((r.lo, r.hi), (-4, 4));
        let r = axis_range(1, true, 1.9, Truncation::None);
        assert_eq!((r.lo, r.hi), (0, 0));
    }

    #[test]
    fn tables_are_the_rounded_gaussian() {
        let shape = Shape::new(&[16, 16, 8]).unwrap();
        let g = vec![vec![0, 1], vec![2]];
        let k = Kernel::build(
            &shape,
            &g,
            &[1.9, 1.9, 1.5],
            &[1.0, 2.0],
            Truncation::default(),
        )
        .unwrap();
        assert_eq!(k.scale, PREFERRED_SCALE);
        let s = k.scale as f64;
        let i = k.groups[0].index(&[2, -1]).unwrap();
        let want = (s * (-(4.0f64 + 1.0) / (2.0 * 1.9 * 1.9)).exp()).round();
        assert!((k.groups[0].table[i] as f64 - want).abs() <= 1.0);
        let i = k.groups[1].index(&[1]).unwrap();
        let want = (2.0 * s * (-1.0f64 / (2.0 * 1.5 * 1.5)).exp()).round();
        assert!((k.groups[1].table[i] as f64 - want).abs() <= 1.0);
        assert_eq!(k.groups[0].table[k.groups[0].index(&[0, 0]).unwrap()], 0);
        assert!(k.max_energy <= MAX_ENERGY);
    }

    #[test]
    fn huge_kernels_shrink_the_scale_but_fit() {
        let shape = Shape::new(&[64, 64, 64]).unwrap();
        let k = Kernel::build(
            &shape,
            &[vec![0, 1, 2]],
            &[1000.0; 3],
            &[1.0],
            Truncation::None,
        )
        .unwrap();
        assert!(k.scale < PREFERRED_SCALE);
        assert!(k.max_energy <= MAX_ENERGY);
    }
}
