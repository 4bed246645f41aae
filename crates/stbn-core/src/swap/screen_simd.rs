//! The screen's pair sum on vector lanes — eight with AVX2 and FMA, sixteen with AVX-512F
//! ([`Lanes`]): gathered values, the exponential by a polynomial instead of the table. Its
//! error against the exact terms is bounded ([`EXP_ERROR`] beside the table's own), and the
//! screen widens its margin by that bound, so decisions stay the exact path's.

#![allow(unsafe_code)]

use std::arch::x86_64::{__m256, __m512};

use super::lanes::Lanes;
use super::{Distance, Energy};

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

/// u = d^e.
#[inline(always)]
unsafe fn power<L: Lanes>(p: Power, d: L) -> L {
    unsafe {
        match p {
            Power::Half => d.sqrt(),
            Power::One => d,
            Power::OneAndHalf => d.mul(d.sqrt()),
            Power::Two => d.mul(d),
        }
    }
}

/// exp(−x) for x ≥ 0 (x above 87 gives e^−87).
#[inline(always)]
unsafe fn exp_neg<L: Lanes>(x: L) -> L {
    unsafe {
        let x = x.min(L::splat(87.0));
        // e^−x = 2^t, t = −x·log2(e) = k + f with k an integer and |f| ≤ 1/2.
        let t = x.mul(L::splat(-std::f32::consts::LOG2_E));
        let k = t.round();
        let y = t.sub(k).mul(L::splat(std::f32::consts::LN_2));
        // e^y by Taylor to degree 6 (Horner), times 2^k.
        let mut p = L::splat(1.0 / 720.0);
        for c in [1.0 / 120.0, 1.0 / 24.0, 1.0 / 6.0, 0.5, 1.0, 1.0] {
            p = p.fmadd(y, L::splat(c));
        }
        p.times_pow2(k)
    }
}

/// w·f(v, v_r) for one vector of window entries at `idx` (padded cell indices times D).
#[inline(always)]
unsafe fn terms<L: Lanes, const D: usize, const CH: bool>(
    base: *const f32,
    idx: L::I,
    vs: &[L; D],
    w: L,
    form: Form,
) -> L {
    // SAFETY: the caller's indices stay inside the padded values.
    unsafe {
        let (inv, u_max) = (L::splat(form.inv_sigma2), L::splat(form.u_max));
        let (mut d2, mut ch) = (L::splat(0.0), L::splat(0.0));
        for (k, vk) in vs.iter().enumerate() {
            let diff = vk.sub(L::gather(base.add(k), idx));
            d2 = diff.fmadd(diff, d2);
            if CH {
                let u = power(form.power, diff.abs()).min(u_max);
                ch = ch.add(exp_neg(u.mul(inv)));
            }
        }
        let u = power(form.power, d2.sqrt()).min(u_max);
        let mut t = exp_neg(u.mul(inv));
        if CH {
            t = L::splat(form.lambda).fmadd(ch, t);
        }
        w.mul(t)
    }
}

/// Σ_p w·f(v_q, ·) + Σ_q w·f(v_p, ·), the two windows summed together entry by entry
/// (`window`'s offsets and weights, padded with weight 0 to a multiple of the lanes, at
/// `at + offset` in `padded`, `D` components per cell; `at` holds p's and q's padded indices,
/// `v` the values moved there), up to `threshold`. The terms are ≥ 0, so a partial sum that
/// reaches it decides: the loop looks every `block` entries (a multiple of the lanes) and
/// returns the partial sum there.
#[inline(always)]
unsafe fn pair_sum<L: Lanes, const D: usize, const CH: bool>(
    padded: &[f32],
    window: (&[i32], &[f32]),
    at: (i32, i32),
    v: (&[f32; D], &[f32; D]),
    form: Form,
    threshold: f64,
    block: usize,
) -> f32 {
    // SAFETY: the caller's contract; every chunk holds `L::N` entries.
    unsafe {
        let base = padded.as_ptr();
        let (mut vp, mut vq) = ([L::splat(0.0); D], [L::splat(0.0); D]);
        for k in 0..D {
            (vp[k], vq[k]) = (L::splat(v.0[k]), L::splat(v.1[k]));
        }
        let mut acc = L::splat(0.0);
        let blocks = window.0.chunks(block).zip(window.1.chunks(block));
        for (ob, wb) in blocks {
            for (o, w) in ob.chunks_exact(L::N).zip(wb.chunks_exact(L::N)) {
                let w = L::load(w.as_ptr());
                let ip = L::indices(at.0, o.as_ptr(), D as i32);
                let iq = L::indices(at.1, o.as_ptr(), D as i32);
                acc = acc.add(terms::<L, D, CH>(base, ip, &vq, w, form));
                acc = acc.add(terms::<L, D, CH>(base, iq, &vp, w, form));
            }
            let sum = acc.sum();
            if sum as f64 >= threshold {
                return sum;
            }
        }
        acc.sum()
    }
}

/// [`pair_sum`] on eight lanes.
///
/// # Safety
/// The CPU must have AVX2 and FMA; every `(at + offsets[i]) · D + D − 1` must index
/// `padded`, for both indices; `window` padded to a multiple of 8, `block` a multiple of 8.
#[target_feature(enable = "avx2,fma")]
pub(super) unsafe fn pair_sum_avx2<const D: usize, const CH: bool>(
    padded: &[f32],
    window: (&[i32], &[f32]),
    at: (i32, i32),
    v: (&[f32; D], &[f32; D]),
    form: Form,
    threshold: f64,
    block: usize,
) -> f32 {
    unsafe { pair_sum::<__m256, D, CH>(padded, window, at, v, form, threshold, block) }
}

/// [`pair_sum`] on sixteen lanes.
///
/// # Safety
/// As [`pair_sum_avx2`], with AVX-512F, and multiples of 16.
#[target_feature(enable = "avx512f")]
pub(super) unsafe fn pair_sum_avx512<const D: usize, const CH: bool>(
    padded: &[f32],
    window: (&[i32], &[f32]),
    at: (i32, i32),
    v: (&[f32; D], &[f32; D]),
    form: Form,
    threshold: f64,
    block: usize,
) -> f32 {
    unsafe { pair_sum::<__m512, D, CH>(padded, window, at, v, form, threshold, block) }
}

/// The vector loop's window: offsets and weights padded to a multiple of 16 (weight 0).
#[derive(Debug, Clone)]
pub(super) struct Simd {
    offsets: Vec<i32>,
    weights: Vec<f32>,
    form: Form,
    /// Sixteen lanes (AVX-512F), else eight.
    wide: bool,
}

impl Simd {
    /// The largest error of one pair term on this loop against the exact one: the table's
    /// and the polynomial exponential's, over the joint and `d` channel terms.
    pub(super) fn error_per_term(&self, table_error: f64, d: usize) -> f64 {
        (table_error + EXP_ERROR) * (1.0 + self.form.lambda as f64 * d as f64)
    }

    /// The term's form.
    pub(super) fn form(&self) -> Form {
        self.form
    }

    /// The eight-lane loop even where sixteen would run (tests reach both).
    #[cfg(test)]
    pub(super) fn narrow(&mut self) {
        self.wide = false;
    }

    /// The vector loop over window `entries` (offset, weight) for an L2 distance with one of
    /// the four exponents, on a CPU with AVX2 and FMA, where `len` padded floats index with i32.
    pub(super) fn new(energy: &Energy, entries: &[(isize, f32)], len: usize) -> Option<Self> {
        let (distance, e, lambda) = energy.form();
        let power = Power::of(e)?;
        let ok = distance == Distance::L2 && len < i32::MAX as usize && crate::cpu::avx2_fma();
        if !ok {
            return None;
        }
        let (inv_sigma2, _) = energy.exponential();
        let padded = entries.len().div_ceil(16) * 16;
        let mut o: Vec<i32> = entries.iter().map(|&(x, _)| x as i32).collect();
        let mut w: Vec<f32> = entries.iter().map(|&(_, w)| w).collect();
        o.resize(padded, 0);
        w.resize(padded, 0.0);
        Some(Self {
            offsets: o,
            weights: w,
            form: Form {
                inv_sigma2,
                power,
                lambda,
                u_max: energy.table_end(),
            },
            wide: crate::cpu::avx512(),
        })
    }

    /// The pair sum on this CPU's widest loop, for the form's channel flag.
    ///
    /// # Safety
    /// As the loops': every `(at + offset) · D + D − 1` indexes `padded`.
    #[allow(unsafe_code)]
    #[inline]
    pub(super) unsafe fn pair_sum<const D: usize>(
        &self,
        padded: &[f32],
        at: (i32, i32),
        v: (&[f32; D], &[f32; D]),
        threshold: f64,
        block: usize,
    ) -> f32 {
        let w = (&self.offsets[..], &self.weights[..]);
        let (f, t) = (self.form, threshold);
        // SAFETY: `new` checked AVX2 and FMA, and AVX-512F for `wide`; the caller the rest.
        unsafe {
            match (self.wide, f.lambda > 0.0) {
                (true, true) => pair_sum_avx512::<D, true>(padded, w, at, v, f, t, block),
                (true, false) => pair_sum_avx512::<D, false>(padded, w, at, v, f, t, block),
                (false, true) => pair_sum_avx2::<D, true>(padded, w, at, v, f, t, block),
                (false, false) => pair_sum_avx2::<D, false>(padded, w, at, v, f, t, block),
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[target_feature(enable = "avx2,fma")]
    unsafe fn exp8(x: &[f32]) -> Vec<f32> {
        let mut out = vec![0f32; 8];
        // SAFETY: AVX2 and FMA checked by the caller; 8 floats.
        unsafe {
            let y = exp_neg(__m256::load(x.as_ptr()));
            std::arch::x86_64::_mm256_storeu_ps(out.as_mut_ptr(), y);
        }
        out
    }

    #[target_feature(enable = "avx512f")]
    unsafe fn exp16(x: &[f32]) -> Vec<f32> {
        let mut out = vec![0f32; 16];
        // SAFETY: AVX-512F checked by the caller; 16 floats.
        unsafe {
            let y = exp_neg(__m512::load(x.as_ptr()));
            std::arch::x86_64::_mm512_storeu_ps(out.as_mut_ptr(), y);
        }
        out
    }

    /// Both widths' exponential, where the CPU has them, against f64's.
    #[test]
    fn the_exponential_is_within_its_error() {
        let avx2 = is_x86_feature_detected!("avx2") && is_x86_feature_detected!("fma");
        let avx512 = is_x86_feature_detected!("avx512f");
        let mut worst = 0f64;
        for i in 0..200_000 {
            let x0 = i as f32 * 4.5e-4;
            let x: Vec<f32> = (0..16).map(|k| x0 + k as f32 * 2.8e-5).collect();
            let mut ys = Vec::new();
            // SAFETY: checked above.
            if avx2 {
                ys.push(unsafe { exp8(&x[..8]) });
            }
            if avx512 {
                ys.push(unsafe { exp16(&x) });
            }
            for y in &ys {
                for (k, &y) in y.iter().enumerate() {
                    let exact = (-(x[k] as f64)).exp();
                    worst = worst.max((y as f64 - exact).abs());
                    // Relative too: the polynomial's 1.2e-7, and the rounding of
                    // t = −x·log2 e, which grows with x (half an ulp of t).
                    let rel = ((y as f64 - exact) / exact).abs();
                    assert!(
                        x[k] >= 87.0 || rel < 3e-7 + x[k] as f64 * 1e-7,
                        "x {} relative {rel}",
                        x[k]
                    );
                }
            }
        }
        assert!(worst < EXP_ERROR / 4.0, "worst {worst}");
    }
}
