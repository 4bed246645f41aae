//! Every cell's energy on eight lanes (AVX2): eight neighbouring cells along x at once, each
//! lane summing its own window in window order in f64. Each term is the scalar term's own
//! operations on lanes — no fused multiply-adds, the table interpolated lane by lane — so every
//! cell's energy has the scalar loop's bits.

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

/// The window: flat offsets into one component's plane, and their weights, in window order.
pub(super) struct Window<'a> {
    pub offsets: &'a [isize],
    pub weights: &'a [f32],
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

/// The energies of the eight cells at `at..at + 8` of the planes (`D` planes of `plane`
/// floats, one per component) into `out`, on the loop compiled for the term's form.
///
/// # Safety
/// The CPU must have AVX2; `at + offset + 8 ≤ plane` and `at + offset ≥ 0` for every offset.
#[inline]
pub(super) unsafe fn eight<const D: usize>(
    planes: &[f32],
    plane: usize,
    at: usize,
    window: &Window,
    table: &Table,
    form: Form,
    out: &mut [f64; 8],
) {
    let a = (planes, plane, at, window, table, form.lambda);
    // SAFETY: the caller's contract.
    unsafe {
        match (form.power, form.lambda > 0.0) {
            (Power::Half, false) => lanes::<D, PowHalf, false>(a, out),
            (Power::Half, true) => lanes::<D, PowHalf, true>(a, out),
            (Power::One, false) => lanes::<D, PowOne, false>(a, out),
            (Power::One, true) => lanes::<D, PowOne, true>(a, out),
            (Power::OneAndHalf, false) => lanes::<D, PowOneAndHalf, false>(a, out),
            (Power::OneAndHalf, true) => lanes::<D, PowOneAndHalf, true>(a, out),
            (Power::Two, false) => lanes::<D, PowTwo, false>(a, out),
            (Power::Two, true) => lanes::<D, PowTwo, true>(a, out),
        }
    }
}

/// [`eight`] for one exponent and channel flag; `a` holds the planes, their length, `at`,
/// the window, the table and λ.
#[target_feature(enable = "avx2")]
unsafe fn lanes<const D: usize, P: LanesPower, const CH: bool>(
    a: (&[f32], usize, usize, &Window, &Table, f32),
    out: &mut [f64; 8],
) {
    let (planes, plane, at, window, table, lambda) = a;
    // SAFETY: [`eight`]'s contract.
    unsafe {
        let base = planes.as_ptr();
        let mut v = [_mm256_setzero_ps(); D];
        for (k, v) in v.iter_mut().enumerate() {
            *v = _mm256_loadu_ps(base.add(k * plane + at));
        }
        let (mut lo, mut hi) = (_mm256_setzero_pd(), _mm256_setzero_pd());
        let lambda = _mm256_set1_ps(lambda);
        for (&o, &w) in window.offsets.iter().zip(window.weights) {
            let j = (at as isize + o) as usize;
            let (mut d2, mut ch) = (_mm256_setzero_ps(), _mm256_setzero_ps());
            let mut diffs = [_mm256_setzero_ps(); D];
            for k in 0..D {
                let diff = _mm256_sub_ps(v[k], _mm256_loadu_ps(base.add(k * plane + j)));
                d2 = _mm256_add_ps(d2, _mm256_mul_ps(diff, diff));
                diffs[k] = diff;
            }
            let mut t = lookup(table, P::pow(_mm256_sqrt_ps(d2)));
            if CH {
                let abs = _mm256_castsi256_ps(_mm256_set1_epi32(i32::MAX));
                for diff in diffs {
                    ch = _mm256_add_ps(ch, lookup(table, P::pow(_mm256_and_ps(diff, abs))));
                }
                t = _mm256_add_ps(t, _mm256_mul_ps(lambda, ch));
            }
            let wt = _mm256_mul_ps(_mm256_set1_ps(w), t);
            lo = _mm256_add_pd(lo, _mm256_cvtps_pd(_mm256_castps256_ps128(wt)));
            hi = _mm256_add_pd(hi, _mm256_cvtps_pd(_mm256_extractf128_ps::<1>(wt)));
        }
        _mm256_storeu_pd(out.as_mut_ptr(), lo);
        _mm256_storeu_pd(out.as_mut_ptr().add(4), hi);
    }
}
