//! Golden-ratio animation of a 2-D mask, v_k = frac(v_0 + k·φ⁻¹), in the three forms engines
//! use: exact (64-bit fixed point), naive f32, and "k mod period" (with its restart).

/// frac(φ⁻¹) = φ − 1 as a 64-bit binary fraction (rounded down).
pub const PHI_FRAC_U64: u64 = 0x9E37_79B9_7F4A_7C15;
/// φ⁻¹ as engines write it in f32 shaders.
pub const PHI_INV_F32: f32 = 0.618_034;

/// A value in [0, 1) as a 64-bit fixed-point fraction.
pub fn to_fixed(v: f64) -> u64 {
    let v = v.clamp(0.0, 1.0 - f64::EPSILON);
    (v * 2f64.powi(64)) as u64
}

/// The 24 leading bits of a fixed-point fraction as an f32 in [0, 1) (exact, never 1.0).
pub fn fixed_to_f32(v: u64) -> f32 {
    (v >> 40) as f32 / (1u32 << 24) as f32
}

/// frac(v0 + k·φ⁻¹) exactly in fixed point: arithmetic modulo 1 is wrapping arithmetic on
/// fractions, so the only error is φ⁻¹'s own rounding, below k·2⁻⁶⁴ (2⁻³¹ at k = 2³³).
pub fn exact_fixed(v0: u64, k: u64) -> u64 {
    v0.wrapping_add(k.wrapping_mul(PHI_FRAC_U64))
}

/// [`exact_fixed`] as an f32.
pub fn exact(v0: f32, k: u64) -> f32 {
    fixed_to_f32(exact_fixed(to_fixed(v0 as f64), k))
}

/// `frac(v0 + float(k) * 0.618034)` computed in f32, as a shader does.
pub fn naive(v0: f32, k: u64) -> f32 {
    let x = v0 + (k as f32) * PHI_INV_F32;
    let f = x - x.floor();
    // f32 rounding can give exactly 1.0.
    if f >= 1.0 { 0.0 } else { f }
}

/// The "k mod period" variant: precise, but it jumps back to v0 every `period` frames.
pub fn modulo(v0: f32, k: u64, period: u64) -> f32 {
    naive(v0, k % period.max(1))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// frac(φ⁻¹) to 128 bits.
    const PHI_FRAC_U128: u128 = 0x9E37_79B9_7F4A_7C15_F39C_C060_5CED_C834;

    fn reference(v0: u64, k: u64) -> u64 {
        let x = ((v0 as u128) << 64).wrapping_add((k as u128).wrapping_mul(PHI_FRAC_U128));
        (x >> 64) as u64
    }

    fn circular(a: f64, b: f64) -> f64 {
        let d = (a - b).rem_euclid(1.0);
        d.min(1.0 - d)
    }

    #[test]
    fn constants_are_the_golden_ratio() {
        let phi = (1.0 + 5f64.sqrt()) / 2.0;
        assert!((PHI_FRAC_U64 as f64 / 2f64.powi(64) - (phi - 1.0)).abs() < 1e-15);
        assert!(((PHI_FRAC_U128 >> 64) as u64) == PHI_FRAC_U64);
        assert!((PHI_INV_F32 as f64 - (phi - 1.0)).abs() < 1e-7);
    }

    #[test]
    fn exact_form_matches_128_bit_arithmetic_far_past_2_pow_32() {
        for v0 in [0.0, 0.1234, 0.5, 0.999_999] {
            let v = to_fixed(v0);
            for k in [
                0u64,
                1,
                2,
                1000,
                1 << 24,
                (1 << 32) - 1,
                1 << 32,
                (1 << 32) + 7,
                1 << 40,
                u64::MAX / 3,
            ] {
                let got = exact_fixed(v, k);
                let want = reference(v, k);
                let err = got.wrapping_sub(want).min(want.wrapping_sub(got));
                // φ⁻¹ is rounded at 2⁻⁶⁴, so the error is below k·2⁻⁶⁴ (+1 for the truncation).
                assert!(err as u128 <= k as u128 + 1, "v0 {v0} k {k}: off by {err}");
                if k <= 1 << 40 {
                    assert!(err < 1 << 41, "k {k}");
                    assert!(
                        circular(fixed_to_f32(got) as f64, fixed_to_f32(want) as f64)
                            <= 2f64.powi(-24)
                    );
                }
            }
        }
    }

    #[test]
    fn naive_f32_drifts_and_the_exact_form_does_not() {
        // The first frame where the shader formula is off by more than one 8-bit level.
        let v0 = 0.5f32;
        let first_bad = (0..1u64 << 20)
            .find(|&k| {
                let want = reference(to_fixed(v0 as f64), k) as f64 / 2f64.powi(64);
                circular(naive(v0, k) as f64, want) > 1.0 / 256.0
            })
            .expect("the naive form drifts before 2^20 frames");
        println!("naive f32 golden ratio first off by > 1/256 at frame {first_bad}");
        // Below float(k)·φ⁻¹ = 2¹⁴ the two f32 roundings (≤ 2⁻¹⁰ together) and the
        // constant's own error (1.6e-8 per frame) stay under 1/256; by 2¹⁷ the spacing of f32
        // there (2⁻⁶) makes it fail.
        let product = first_bad as f32 * PHI_INV_F32;
        assert!(
            (16384.0..131072.0).contains(&product),
            "frame {first_bad}, product {product}"
        );
        // The exact form stays within 2⁻²³ (its f32 rounding) at every frame checked, including 2³² + k.
        for k in (0..1u64 << 20)
            .step_by(997)
            .chain((1u64 << 32)..(1u64 << 32) + 5000)
        {
            let want = reference(to_fixed(v0 as f64), k) as f64 / 2f64.powi(64);
            assert!(
                circular(exact(v0, k) as f64, want) <= 2f64.powi(-23),
                "k {k}"
            );
        }
    }

    #[test]
    fn modulo_form_restarts() {
        assert_eq!(modulo(0.25, 64, 64), 0.25);
        assert_eq!(modulo(0.25, 65, 64), modulo(0.25, 1, 64));
        assert!((modulo(0.25, 1, 64) - exact(0.25, 1)).abs() < 1e-6);
    }
}
