//! The start-up energies' terms on eight lanes (AVX2): one window offset's terms for eight
//! neighbouring cells along x at once. Each term is the scalar term's own operations on
//! lanes — no fused multiply-adds, the table interpolated lane by lane — so every term, and
//! every energy summed from them, has the scalar loop's bits.

#![allow(unsafe_code)]

use std::arch::x86_64::*;

use super::form::{PowHalf, PowOne, PowOneAndHalf, PowTwo};
use super::screen_simd::{Form, Power};

/// The value-term table as (t_i, t_{i+1} − t_i) pairs: one 8-byte load per lane gives an
/// interpolation's both operands, the difference rounded as the scalar lookup rounds it.
pub(super) struct Table {
    pairs: Vec<[f32; 2]>,
    /// Entries per unit of u.
    scale: f32,
}

impl Table {
    /// The pairs of `values` (exp(−u/σ_s²) at u = i / `scale`).
    pub(super) fn new(values: &[f32], scale: f32) -> Self {
        let pairs = values.windows(2).map(|t| [t[0], t[1] - t[0]]).collect();
        Self { pairs, scale }
    }
}

/// u = d^e on lanes, for each exponent's type.
trait LanesPower {
    unsafe fn pow(d: __m256) -> __m256;
}

impl LanesPower for PowHalf {
    #[inline(always)]
    unsafe fn pow(d: __m256) -> __m256 {
        unsafe { _mm256_sqrt_ps(d) }
    }
}

impl LanesPower for PowOne {
    #[inline(always)]
    unsafe fn pow(d: __m256) -> __m256 {
        d
    }
}

impl LanesPower for PowOneAndHalf {
    #[inline(always)]
    unsafe fn pow(d: __m256) -> __m256 {
        unsafe { _mm256_mul_ps(d, _mm256_sqrt_ps(d)) }
    }
}

impl LanesPower for PowTwo {
    #[inline(always)]
    unsafe fn pow(d: __m256) -> __m256 {
        unsafe { _mm256_mul_ps(d, d) }
    }
}

/// The table at u, linearly interpolated and clamped at its end, as `Energy::lookup`.
#[inline(always)]
unsafe fn lookup(table: &Table, u: __m256) -> __m256 {
    unsafe {
        let x = _mm256_mul_ps(u, _mm256_set1_ps(table.scale));
        // The truncation saturates past i32 as the scalar cast does; 2^30 is past the end.
        let clamped = _mm256_min_ps(x, _mm256_set1_ps((1u32 << 30) as f32));
        let last = _mm256_set1_epi32(table.pairs.len() as i32 - 1);
        let i = _mm256_min_epi32(_mm256_cvttps_epi32(clamped), last);
        let f = _mm256_min_ps(_mm256_sub_ps(x, _mm256_cvtepi32_ps(i)), _mm256_set1_ps(1.0));
        // Eight pairs by plain loads (gathers are slower on some CPUs), then split.
        let mut idx = [0i32; 8];
        _mm256_storeu_si256(idx.as_mut_ptr() as *mut __m256i, i);
        let p = table.pairs.as_ptr() as *const f64;
        let two = |a: i32, b: i32| _mm_loadh_pd(_mm_load_sd(p.add(a as usize)), p.add(b as usize));
        let lo = _mm256_setr_m128d(two(idx[0], idx[1]), two(idx[4], idx[5]));
        let hi = _mm256_setr_m128d(two(idx[2], idx[3]), two(idx[6], idx[7]));
        let (lo, hi) = (_mm256_castpd_ps(lo), _mm256_castpd_ps(hi));
        let t = _mm256_shuffle_ps::<0b10_00_10_00>(lo, hi);
        let dt = _mm256_shuffle_ps::<0b11_01_11_01>(lo, hi);
        _mm256_add_ps(t, _mm256_mul_ps(f, dt))
    }
}

/// The terms w·f(v_c, v_{c+off}) of the cells c from `at`, eight at a time, into `dst`
/// (`D` planes of `plane` floats, one per component), on the loop compiled for the term's
/// form; returns how many it wrote: all of them from eight on (the last eight are
/// recomputed over the end, with the same bits), none below.
///
/// # Safety
/// The CPU must have AVX2; `at + dst.len() ≤ plane`, `at + off ≥ 0` and
/// `at + off + dst.len() ≤ plane`.
#[inline]
pub(super) unsafe fn row<const D: usize>(
    planes: &[f32],
    plane: usize,
    (at, off, w): (usize, isize, f32),
    table: &Table,
    form: Form,
    dst: &mut [f32],
) -> usize {
    let a = (planes, plane, at, off, w, table, form.lambda);
    // SAFETY: the caller's contract.
    unsafe {
        match (form.power, form.lambda > 0.0) {
            (Power::Half, false) => lanes::<D, PowHalf, false>(a, dst),
            (Power::Half, true) => lanes::<D, PowHalf, true>(a, dst),
            (Power::One, false) => lanes::<D, PowOne, false>(a, dst),
            (Power::One, true) => lanes::<D, PowOne, true>(a, dst),
            (Power::OneAndHalf, false) => lanes::<D, PowOneAndHalf, false>(a, dst),
            (Power::OneAndHalf, true) => lanes::<D, PowOneAndHalf, true>(a, dst),
            (Power::Two, false) => lanes::<D, PowTwo, false>(a, dst),
            (Power::Two, true) => lanes::<D, PowTwo, true>(a, dst),
        }
    }
}

/// [`row`] for one exponent and channel flag; `a` holds the planes, their length, `at`,
/// the offset, its weight, the table and λ.
#[target_feature(enable = "avx2")]
unsafe fn lanes<const D: usize, P: LanesPower, const CH: bool>(
    a: (&[f32], usize, usize, isize, f32, &Table, f32),
    dst: &mut [f32],
) -> usize {
    let (planes, plane, at, off, w, table, lambda) = a;
    let len = dst.len();
    if len < 8 {
        return 0;
    }
    // SAFETY: [`row`]'s contract.
    unsafe {
        let base = planes.as_ptr();
        let (w, lambda) = (_mm256_set1_ps(w), _mm256_set1_ps(lambda));
        let abs = _mm256_castsi256_ps(_mm256_set1_epi32(i32::MAX));
        let mut k = 0;
        loop {
            let i = at + k;
            let j = (i as isize + off) as usize;
            let (mut d2, mut ch) = (_mm256_setzero_ps(), _mm256_setzero_ps());
            let mut diffs = [_mm256_setzero_ps(); D];
            for (c, diff) in diffs.iter_mut().enumerate() {
                let v = _mm256_loadu_ps(base.add(c * plane + i));
                *diff = _mm256_sub_ps(v, _mm256_loadu_ps(base.add(c * plane + j)));
                d2 = _mm256_add_ps(d2, _mm256_mul_ps(*diff, *diff));
            }
            let mut t = lookup(table, P::pow(_mm256_sqrt_ps(d2)));
            if CH {
                for diff in diffs {
                    ch = _mm256_add_ps(ch, lookup(table, P::pow(_mm256_and_ps(diff, abs))));
                }
                t = _mm256_add_ps(t, _mm256_mul_ps(lambda, ch));
            }
            _mm256_storeu_ps(dst.as_mut_ptr().add(k), _mm256_mul_ps(w, t));
            if k + 8 == len {
                return len;
            }
            k = (k + 8).min(len - 8);
        }
    }
}
