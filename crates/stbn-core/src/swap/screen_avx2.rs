//! The screen's window sum with AVX2 and FMA, eight neighbours at a time: gathered values,
//! the exponential by a polynomial instead of the table. Its error against the exact terms is
//! bounded ([`EXP_ERROR`] beside the table's own), and the screen widens its margin by that
//! bound, so decisions stay the exact path's.

#![allow(unsafe_code)]

use std::arch::x86_64::*;

/// Largest absolute error of [`exp_neg`] for x ≥ 0 (Taylor remainder of degree 6 on
/// |y| ≤ ln 2 / 2 is 1.2e-7 relative; f32 rounding of the steps and of u adds a few ulps).
pub(super) const EXP_ERROR: f64 = 1e-6;

/// How the table's argument u follows from a distance d (u = d^e).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Power {
    /// e = 1/2.
    Half,
    /// e = 1.
    One,
    /// e = 3/2.
    OneAndHalf,
    /// e = 2.
    Two,
}

impl Power {
    /// The power for exponent `e`, if it is one of the four.
    pub(super) fn of(e: f32) -> Option<Self> {
        match e {
            0.5 => Some(Power::Half),
            1.0 => Some(Power::One),
            1.5 => Some(Power::OneAndHalf),
            2.0 => Some(Power::Two),
            _ => None,
        }
    }
}

/// The form of the term: σ_s⁻², the exponent, and the per-channel weight λ.
#[derive(Debug, Clone, Copy)]
pub(super) struct Form {
    pub inv_sigma2: f32,
    pub power: Power,
    pub lambda: f32,
    /// Largest u the table holds (it clamps there).
    pub u_max: f32,
}

/// u = d^e, eight lanes.
#[inline(always)]
unsafe fn power(p: Power, d: __m256) -> __m256 {
    unsafe {
        match p {
            Power::Half => _mm256_sqrt_ps(d),
            Power::One => d,
            Power::OneAndHalf => _mm256_mul_ps(d, _mm256_sqrt_ps(d)),
            Power::Two => _mm256_mul_ps(d, d),
        }
    }
}

/// exp(−x) for x ≥ 0, eight lanes (x above 87 gives e^−87).
#[inline(always)]
unsafe fn exp_neg(x: __m256) -> __m256 {
    unsafe {
        let x = _mm256_min_ps(x, _mm256_set1_ps(87.0));
        // e^−x = 2^t, t = −x·log2(e) = k + f with k an integer and |f| ≤ 1/2.
        let t = _mm256_mul_ps(x, _mm256_set1_ps(-std::f32::consts::LOG2_E));
        let k = _mm256_round_ps::<{ _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC }>(t);
        let y = _mm256_mul_ps(_mm256_sub_ps(t, k), _mm256_set1_ps(std::f32::consts::LN_2));
        // e^y by Taylor to degree 6 (Horner).
        let mut p = _mm256_set1_ps(1.0 / 720.0);
        for c in [1.0 / 120.0, 1.0 / 24.0, 1.0 / 6.0, 0.5, 1.0, 1.0] {
            p = _mm256_fmadd_ps(p, y, _mm256_set1_ps(c));
        }
        // Times 2^k through the exponent bits (k ≥ −126: a normal number).
        let bits = _mm256_slli_epi32::<23>(_mm256_cvtps_epi32(k));
        _mm256_castsi256_ps(_mm256_add_epi32(_mm256_castps_si256(p), bits))
    }
}

/// w·f(v, v_r) for eight window entries at `idx` (padded cell indices times D), eight lanes.
#[inline(always)]
unsafe fn terms<const D: usize, const CH: bool>(
    base: *const f32,
    idx: __m256i,
    vs: &[__m256; D],
    w: __m256,
    form: Form,
) -> __m256 {
    unsafe {
        let inv = _mm256_set1_ps(form.inv_sigma2);
        let u_max = _mm256_set1_ps(form.u_max);
        let abs = _mm256_castsi256_ps(_mm256_set1_epi32(i32::MAX));
        let mut d2 = _mm256_setzero_ps();
        let mut ch = _mm256_setzero_ps();
        for (k, vk) in vs.iter().enumerate() {
            let r = _mm256_i32gather_ps::<4>(base.add(k), idx);
            let diff = _mm256_sub_ps(*vk, r);
            d2 = _mm256_fmadd_ps(diff, diff, d2);
            if CH {
                let u = _mm256_min_ps(power(form.power, _mm256_and_ps(diff, abs)), u_max);
                ch = _mm256_add_ps(ch, exp_neg(_mm256_mul_ps(u, inv)));
            }
        }
        let u = _mm256_min_ps(power(form.power, _mm256_sqrt_ps(d2)), u_max);
        let mut t = exp_neg(_mm256_mul_ps(u, inv));
        if CH {
            t = _mm256_fmadd_ps(_mm256_set1_ps(form.lambda), ch, t);
        }
        _mm256_mul_ps(w, t)
    }
}

/// The sum of the eight lanes, in a fixed order.
#[inline(always)]
unsafe fn lanes_sum(acc: __m256) -> f32 {
    let mut lanes = [0f32; 8];
    unsafe { _mm256_storeu_ps(lanes.as_mut_ptr(), acc) };
    ((lanes[0] + lanes[1]) + (lanes[2] + lanes[3]))
        + ((lanes[4] + lanes[5]) + (lanes[6] + lanes[7]))
}

/// Σ_p w·f(v_q, ·) + Σ_q w·f(v_p, ·), the two windows summed together entry by entry
/// (`window`'s offsets and weights, padded with weight 0 to a multiple of 8, at `at + offset`
/// in `padded`, `D` components per cell; `at` holds p's and q's padded indices, `v` the
/// values moved there), up to
/// `threshold`. The terms are ≥ 0, so a partial sum that reaches it decides: the loop looks
/// every `block` entries (a multiple of 8) and returns the partial sum there.
///
/// # Safety
/// The CPU must have AVX2 and FMA; every `(at + offsets[i]) · D + D − 1` must index
/// `padded`, for both indices.
#[target_feature(enable = "avx2,fma")]
pub(super) unsafe fn pair_sum<const D: usize, const CH: bool>(
    padded: &[f32],
    window: (&[i32], &[f32]),
    at: (i32, i32),
    v: (&[f32; D], &[f32; D]),
    form: Form,
    threshold: f64,
    block: usize,
) -> f32 {
    unsafe {
        let base = padded.as_ptr();
        let vp: [__m256; D] = std::array::from_fn(|k| _mm256_set1_ps(v.0[k]));
        let vq: [__m256; D] = std::array::from_fn(|k| _mm256_set1_ps(v.1[k]));
        let (ap, aq) = (_mm256_set1_epi32(at.0), _mm256_set1_epi32(at.1));
        let dd = _mm256_set1_epi32(D as i32);
        let mut acc = _mm256_setzero_ps();
        let blocks = window.0.chunks(block).zip(window.1.chunks(block));
        for (ob, wb) in blocks {
            for (o, w) in ob.chunks_exact(8).zip(wb.chunks_exact(8)) {
                let o = _mm256_loadu_si256(o.as_ptr() as *const __m256i);
                let w = _mm256_loadu_ps(w.as_ptr());
                let ip = _mm256_mullo_epi32(_mm256_add_epi32(ap, o), dd);
                let iq = _mm256_mullo_epi32(_mm256_add_epi32(aq, o), dd);
                acc = _mm256_add_ps(acc, terms::<D, CH>(base, ip, &vq, w, form));
                acc = _mm256_add_ps(acc, terms::<D, CH>(base, iq, &vp, w, form));
            }
            let sum = lanes_sum(acc);
            if sum as f64 >= threshold {
                return sum;
            }
        }
        lanes_sum(acc)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_exponential_is_within_its_error() {
        if !(is_x86_feature_detected!("avx2") && is_x86_feature_detected!("fma")) {
            return;
        }
        #[target_feature(enable = "avx2,fma")]
        unsafe fn exp8(x: &[f32; 8]) -> [f32; 8] {
            let mut out = [0f32; 8];
            // SAFETY: AVX2 and FMA checked by the caller; arrays of 8 floats.
            unsafe { _mm256_storeu_ps(out.as_mut_ptr(), exp_neg(_mm256_loadu_ps(x.as_ptr()))) };
            out
        }
        let mut worst = 0f64;
        for i in 0..200_000 {
            let x0 = i as f32 * 4.5e-4;
            let x: [f32; 8] = std::array::from_fn(|k| x0 + k as f32 * 5.6e-5);
            // SAFETY: checked above.
            let y = unsafe { exp8(&x) };
            for k in 0..8 {
                let exact = (-(x[k] as f64)).exp();
                worst = worst.max((y[k] as f64 - exact).abs());
                // Relative too: the polynomial's 1.2e-7, and the rounding of t = −x·log2 e,
                // which grows with x (half an ulp of t).
                let rel = ((y[k] as f64 - exact) / exact).abs();
                assert!(
                    x[k] >= 87.0 || rel < 3e-7 + x[k] as f64 * 1e-7,
                    "x {} relative {rel}",
                    x[k]
                );
            }
        }
        assert!(worst < EXP_ERROR / 4.0, "worst {worst}");
    }
}
