//! The screen's pair sum with AVX-512 (foundation), sixteen neighbours at a time: the AVX2
//! loop's terms and exponential (the same polynomial, so the same error bound,
//! [`EXP_ERROR`](super::screen_avx2::EXP_ERROR)) on twice the lanes.

#![allow(unsafe_code)]

use std::arch::x86_64::*;

use super::screen_avx2::{Form, Power};

/// u = d^e, sixteen lanes.
#[inline(always)]
unsafe fn power(p: Power, d: __m512) -> __m512 {
    unsafe {
        match p {
            Power::Half => _mm512_sqrt_ps(d),
            Power::One => d,
            Power::OneAndHalf => _mm512_mul_ps(d, _mm512_sqrt_ps(d)),
            Power::Two => _mm512_mul_ps(d, d),
        }
    }
}

/// exp(−x) for x ≥ 0, sixteen lanes (x above 87 gives e^−87).
#[inline(always)]
unsafe fn exp_neg(x: __m512) -> __m512 {
    unsafe {
        let x = _mm512_min_ps(x, _mm512_set1_ps(87.0));
        // e^−x = 2^t, t = −x·log2(e) = k + f with k an integer and |f| ≤ 1/2.
        let t = _mm512_mul_ps(x, _mm512_set1_ps(-std::f32::consts::LOG2_E));
        let k = _mm512_roundscale_ps::<{ _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC }>(t);
        let y = _mm512_mul_ps(_mm512_sub_ps(t, k), _mm512_set1_ps(std::f32::consts::LN_2));
        // e^y by Taylor to degree 6 (Horner), times 2^k.
        let mut p = _mm512_set1_ps(1.0 / 720.0);
        for c in [1.0 / 120.0, 1.0 / 24.0, 1.0 / 6.0, 0.5, 1.0, 1.0] {
            p = _mm512_fmadd_ps(p, y, _mm512_set1_ps(c));
        }
        _mm512_scalef_ps(p, k)
    }
}

/// w·f(v, v_r) for sixteen window entries at `idx` (padded cell indices times D).
#[inline(always)]
unsafe fn terms<const D: usize, const CH: bool>(
    base: *const f32,
    idx: __m512i,
    vs: &[__m512; D],
    w: __m512,
    form: Form,
) -> __m512 {
    // SAFETY: the caller's indices stay inside `padded`.
    unsafe {
        let inv = _mm512_set1_ps(form.inv_sigma2);
        let u_max = _mm512_set1_ps(form.u_max);
        let mut d2 = _mm512_setzero_ps();
        let mut ch = _mm512_setzero_ps();
        for (k, vk) in vs.iter().enumerate() {
            let r = _mm512_i32gather_ps::<4>(idx, base.add(k));
            let diff = _mm512_sub_ps(*vk, r);
            d2 = _mm512_fmadd_ps(diff, diff, d2);
            if CH {
                let u = _mm512_min_ps(power(form.power, _mm512_abs_ps(diff)), u_max);
                ch = _mm512_add_ps(ch, exp_neg(_mm512_mul_ps(u, inv)));
            }
        }
        let u = _mm512_min_ps(power(form.power, _mm512_sqrt_ps(d2)), u_max);
        let mut t = exp_neg(_mm512_mul_ps(u, inv));
        if CH {
            t = _mm512_fmadd_ps(_mm512_set1_ps(form.lambda), ch, t);
        }
        _mm512_mul_ps(w, t)
    }
}

/// [`pair_sum`](super::screen_avx2::pair_sum) on sixteen lanes: `window` padded with weight
/// 0 to a multiple of 16, `block` a multiple of 16.
///
/// # Safety
/// The CPU must have AVX-512F; every `(at + offsets[i]) · D + D − 1` must index `padded`,
/// for both indices.
#[target_feature(enable = "avx512f")]
pub(super) unsafe fn pair_sum<const D: usize, const CH: bool>(
    padded: &[f32],
    window: (&[i32], &[f32]),
    at: (i32, i32),
    v: (&[f32; D], &[f32; D]),
    form: Form,
    threshold: f64,
    block: usize,
) -> f32 {
    let base = padded.as_ptr();
    let vp: [__m512; D] = std::array::from_fn(|k| _mm512_set1_ps(v.0[k]));
    let vq: [__m512; D] = std::array::from_fn(|k| _mm512_set1_ps(v.1[k]));
    let (ap, aq) = (_mm512_set1_epi32(at.0), _mm512_set1_epi32(at.1));
    let dd = _mm512_set1_epi32(D as i32);
    let mut acc = _mm512_setzero_ps();
    for (ob, wb) in window.0.chunks(block).zip(window.1.chunks(block)) {
        for (o, w) in ob.chunks_exact(16).zip(wb.chunks_exact(16)) {
            // SAFETY: 16 readable entries each.
            let (o, w) = unsafe {
                (
                    _mm512_loadu_si512(o.as_ptr() as *const __m512i),
                    _mm512_loadu_ps(w.as_ptr()),
                )
            };
            let ip = _mm512_mullo_epi32(_mm512_add_epi32(ap, o), dd);
            let iq = _mm512_mullo_epi32(_mm512_add_epi32(aq, o), dd);
            // SAFETY: the caller's contract.
            unsafe {
                acc = _mm512_add_ps(acc, terms::<D, CH>(base, ip, &vq, w, form));
                acc = _mm512_add_ps(acc, terms::<D, CH>(base, iq, &vp, w, form));
            }
        }
        let sum = _mm512_reduce_add_ps(acc);
        if sum as f64 >= threshold {
            return sum;
        }
    }
    _mm512_reduce_add_ps(acc)
}
