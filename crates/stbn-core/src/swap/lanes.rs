//! The f32 vector operations the screen's loop needs, on eight lanes (AVX2 and FMA) or
//! sixteen (AVX-512F), so that one generic loop serves both widths.
//!
//! Every method is an intrinsic of its width: callers must run on a CPU with it, inside a
//! function compiled for it (`#[target_feature]`), where these inline.

#![allow(unsafe_code)]

use std::arch::x86_64::*;

/// Lanes of f32 and their i32 indices.
pub(super) trait Lanes: Copy {
    /// Number of lanes.
    const N: usize;
    /// The index vector.
    type I: Copy;
    unsafe fn splat(x: f32) -> Self;
    unsafe fn load(p: *const f32) -> Self;
    /// `(at + offsets[0..N]) · d`.
    unsafe fn indices(at: i32, offsets: *const i32, d: i32) -> Self::I;
    /// `base[idx[k]]` for every lane.
    unsafe fn gather(base: *const f32, idx: Self::I) -> Self;
    unsafe fn add(self, b: Self) -> Self;
    unsafe fn sub(self, b: Self) -> Self;
    unsafe fn mul(self, b: Self) -> Self;
    /// `self · b + c`.
    unsafe fn fmadd(self, b: Self, c: Self) -> Self;
    unsafe fn min(self, b: Self) -> Self;
    unsafe fn sqrt(self) -> Self;
    unsafe fn abs(self) -> Self;
    /// Rounded to the nearest integer.
    unsafe fn round(self) -> Self;
    /// `self · 2^k` for integral `k` ≥ −126 (a normal result).
    unsafe fn times_pow2(self, k: Self) -> Self;
    /// The sum of the lanes.
    unsafe fn sum(self) -> f32;
}

impl Lanes for __m256 {
    const N: usize = 8;
    type I = __m256i;

    #[inline(always)]
    unsafe fn splat(x: f32) -> Self {
        unsafe { _mm256_set1_ps(x) }
    }
    #[inline(always)]
    unsafe fn load(p: *const f32) -> Self {
        unsafe { _mm256_loadu_ps(p) }
    }
    #[inline(always)]
    unsafe fn indices(at: i32, offsets: *const i32, d: i32) -> Self::I {
        unsafe {
            let o = _mm256_loadu_si256(offsets as *const __m256i);
            _mm256_mullo_epi32(
                _mm256_add_epi32(_mm256_set1_epi32(at), o),
                _mm256_set1_epi32(d),
            )
        }
    }
    #[inline(always)]
    unsafe fn gather(base: *const f32, idx: Self::I) -> Self {
        unsafe { _mm256_i32gather_ps::<4>(base, idx) }
    }
    #[inline(always)]
    unsafe fn add(self, b: Self) -> Self {
        unsafe { _mm256_add_ps(self, b) }
    }
    #[inline(always)]
    unsafe fn sub(self, b: Self) -> Self {
        unsafe { _mm256_sub_ps(self, b) }
    }
    #[inline(always)]
    unsafe fn mul(self, b: Self) -> Self {
        unsafe { _mm256_mul_ps(self, b) }
    }
    #[inline(always)]
    unsafe fn fmadd(self, b: Self, c: Self) -> Self {
        unsafe { _mm256_fmadd_ps(self, b, c) }
    }
    #[inline(always)]
    unsafe fn min(self, b: Self) -> Self {
        unsafe { _mm256_min_ps(self, b) }
    }
    #[inline(always)]
    unsafe fn sqrt(self) -> Self {
        unsafe { _mm256_sqrt_ps(self) }
    }
    #[inline(always)]
    unsafe fn abs(self) -> Self {
        unsafe { _mm256_and_ps(self, _mm256_castsi256_ps(_mm256_set1_epi32(i32::MAX))) }
    }
    #[inline(always)]
    unsafe fn round(self) -> Self {
        unsafe { _mm256_round_ps::<{ _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC }>(self) }
    }
    #[inline(always)]
    unsafe fn times_pow2(self, k: Self) -> Self {
        // k added to the exponent bits.
        unsafe {
            let bits = _mm256_slli_epi32::<23>(_mm256_cvtps_epi32(k));
            _mm256_castsi256_ps(_mm256_add_epi32(_mm256_castps_si256(self), bits))
        }
    }
    #[inline(always)]
    unsafe fn sum(self) -> f32 {
        let mut l = [0f32; 8];
        unsafe { _mm256_storeu_ps(l.as_mut_ptr(), self) };
        ((l[0] + l[1]) + (l[2] + l[3])) + ((l[4] + l[5]) + (l[6] + l[7]))
    }
}

impl Lanes for __m512 {
    const N: usize = 16;
    type I = __m512i;

    #[inline(always)]
    unsafe fn splat(x: f32) -> Self {
        unsafe { _mm512_set1_ps(x) }
    }
    #[inline(always)]
    unsafe fn load(p: *const f32) -> Self {
        unsafe { _mm512_loadu_ps(p) }
    }
    #[inline(always)]
    unsafe fn indices(at: i32, offsets: *const i32, d: i32) -> Self::I {
        unsafe {
            let o = _mm512_loadu_si512(offsets as *const __m512i);
            _mm512_mullo_epi32(
                _mm512_add_epi32(_mm512_set1_epi32(at), o),
                _mm512_set1_epi32(d),
            )
        }
    }
    #[inline(always)]
    unsafe fn gather(base: *const f32, idx: Self::I) -> Self {
        unsafe { _mm512_i32gather_ps::<4>(idx, base) }
    }
    #[inline(always)]
    unsafe fn add(self, b: Self) -> Self {
        unsafe { _mm512_add_ps(self, b) }
    }
    #[inline(always)]
    unsafe fn sub(self, b: Self) -> Self {
        unsafe { _mm512_sub_ps(self, b) }
    }
    #[inline(always)]
    unsafe fn mul(self, b: Self) -> Self {
        unsafe { _mm512_mul_ps(self, b) }
    }
    #[inline(always)]
    unsafe fn fmadd(self, b: Self, c: Self) -> Self {
        unsafe { _mm512_fmadd_ps(self, b, c) }
    }
    #[inline(always)]
    unsafe fn min(self, b: Self) -> Self {
        unsafe { _mm512_min_ps(self, b) }
    }
    #[inline(always)]
    unsafe fn sqrt(self) -> Self {
        unsafe { _mm512_sqrt_ps(self) }
    }
    #[inline(always)]
    unsafe fn abs(self) -> Self {
        unsafe { _mm512_abs_ps(self) }
    }
    #[inline(always)]
    unsafe fn round(self) -> Self {
        unsafe { _mm512_roundscale_ps::<{ _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC }>(self) }
    }
    #[inline(always)]
    unsafe fn times_pow2(self, k: Self) -> Self {
        unsafe { _mm512_scalef_ps(self, k) }
    }
    #[inline(always)]
    unsafe fn sum(self) -> f32 {
        unsafe { _mm512_reduce_add_ps(self) }
    }
}
