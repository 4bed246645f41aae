//! The generator's two vector kernels, and running its hot loops with the best instruction
//! set the CPU offers.
//!
//! The loops are generic over an [`Isa`], which supplies the two operations that decide
//! their speed: adding a padded row of kernel weights to 16 energies at a time, and finding
//! the smallest of 16 keys with every position that holds it. [`dispatch`] runs a loop with
//! [`Avx2`] where the CPU has it and with [`Portable`] elsewhere. Both do the same integer
//! arithmetic, so the ranks never depend on the machine.

/// Words per vector step: one leaf block, one padded row piece.
pub(crate) const LANES: usize = 16;

/// Words per 64-byte cache line: the step between two prefetches of a long run.
pub(crate) const LINE: usize = 16;

/// The vector operations of the hot loops.
pub(crate) trait Isa: Copy {
    /// `dst[i] ± w[i]` (wrapping) over whole blocks of [`LANES`] words.
    fn add_lanes<const ADD: bool>(self, dst: &mut [u32], w: &[u32]);

    /// The smallest of `keys[i] ^ flip`, and a bit mask of the positions that hold it
    /// (`N` is a multiple of 8, at most 64).
    fn min_and_hits<const N: usize>(self, keys: &[u32; N], flip: u32) -> (u32, u64);

    /// Asks the CPU to start loading the cache line that holds `word`.
    #[inline(always)]
    fn prefetch(self, word: &u32) {
        prefetch(word)
    }
}

/// Asks the CPU to start loading the cache line that holds `word` (a hint: no effect on
/// results, and a no-op off x86-64).
#[inline(always)]
pub(crate) fn prefetch(word: &u32) {
    #[cfg(target_arch = "x86_64")]
    // SAFETY: a prefetch only hints the cache; `word` is a valid reference anyway. SSE is
    // part of every x86-64 CPU.
    #[allow(unsafe_code)]
    unsafe {
        use std::arch::x86_64::{_MM_HINT_T0, _mm_prefetch};
        _mm_prefetch::<_MM_HINT_T0>(word as *const u32 as *const i8);
    }
    #[cfg(not(target_arch = "x86_64"))]
    let _ = word;
}

/// Plain Rust, for any CPU.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Portable;

impl Isa for Portable {
    #[inline(always)]
    fn add_lanes<const ADD: bool>(self, dst: &mut [u32], w: &[u32]) {
        for (d, &k) in dst.iter_mut().zip(w) {
            *d = if ADD {
                d.wrapping_add(k)
            } else {
                d.wrapping_sub(k)
            };
        }
    }

    #[inline(always)]
    fn min_and_hits<const N: usize>(self, keys: &[u32; N], flip: u32) -> (u32, u64) {
        let best = keys.iter().fold(u32::MAX, |m, &k| m.min(k ^ flip));
        let mut hits = 0u64;
        for (i, &k) in keys.iter().enumerate() {
            hits |= (((k ^ flip) == best) as u64) << i;
        }
        (best, hits)
    }
}

/// AVX2; a value exists only on CPUs that have it.
#[cfg(target_arch = "x86_64")]
#[derive(Debug, Clone, Copy)]
pub(crate) struct Avx2(());

#[cfg(target_arch = "x86_64")]
impl Avx2 {
    fn detect() -> Option<Self> {
        crate::cpu::avx2().then_some(Avx2(()))
    }
}

#[cfg(target_arch = "x86_64")]
#[allow(unsafe_code)]
impl Isa for Avx2 {
    #[inline(always)]
    fn add_lanes<const ADD: bool>(self, dst: &mut [u32], w: &[u32]) {
        // SAFETY: `self` exists only where the CPU supports AVX2.
        unsafe { avx2::add_lanes::<ADD>(dst, w) }
    }

    #[inline(always)]
    fn min_and_hits<const N: usize>(self, keys: &[u32; N], flip: u32) -> (u32, u64) {
        // SAFETY: as above.
        unsafe { avx2::min_and_hits(keys, flip) }
    }
}

/// AVX-512 (foundation); a value exists only on CPUs that have it.
#[cfg(target_arch = "x86_64")]
#[derive(Debug, Clone, Copy)]
pub(crate) struct Avx512(());

#[cfg(target_arch = "x86_64")]
impl Avx512 {
    fn detect() -> Option<Self> {
        crate::cpu::avx512().then_some(Avx512(()))
    }
}

#[cfg(target_arch = "x86_64")]
#[allow(unsafe_code)]
impl Isa for Avx512 {
    #[inline(always)]
    fn add_lanes<const ADD: bool>(self, dst: &mut [u32], w: &[u32]) {
        // SAFETY: `self` exists only where the CPU supports AVX-512F.
        unsafe { avx512::add_lanes::<ADD>(dst, w) }
    }

    #[inline(always)]
    fn min_and_hits<const N: usize>(self, keys: &[u32; N], flip: u32) -> (u32, u64) {
        if !N.is_multiple_of(16) {
            // SAFETY: AVX-512F CPUs have AVX2.
            return unsafe { avx2::min_and_hits(keys, flip) };
        }
        // SAFETY: as above.
        unsafe { avx512::min_and_hits(keys, flip) }
    }
}

#[cfg(target_arch = "x86_64")]
#[allow(unsafe_code)]
mod avx512 {
    use std::arch::x86_64::*;

    use super::LANES;

    /// # Safety
    /// The CPU must support AVX-512F.
    #[target_feature(enable = "avx512f")]
    #[inline]
    pub(super) unsafe fn add_lanes<const ADD: bool>(dst: &mut [u32], w: &[u32]) {
        let n = dst.len().min(w.len()) / LANES * LANES;
        let (d, w) = (dst[..n].as_mut_ptr(), w[..n].as_ptr());
        let mut i = 0;
        while i < n {
            // SAFETY: i + 16 ≤ n ≤ both lengths; unaligned loads and stores.
            unsafe {
                let p = d.add(i) as *mut __m512i;
                let a = _mm512_loadu_si512(p);
                let b = _mm512_loadu_si512(w.add(i) as *const __m512i);
                let r = if ADD {
                    _mm512_add_epi32(a, b)
                } else {
                    _mm512_sub_epi32(a, b)
                };
                _mm512_storeu_si512(p, r);
            }
            i += LANES;
        }
    }

    /// # Safety
    /// The CPU must support AVX-512F; `N` is a multiple of 16, at most 64.
    #[target_feature(enable = "avx512f")]
    #[inline]
    pub(super) unsafe fn min_and_hits<const N: usize>(keys: &[u32; N], flip: u32) -> (u32, u64) {
        let f = _mm512_set1_epi32(flip as i32);
        let p = keys.as_ptr() as *const __m512i;
        // SAFETY: N words, N/16 vectors, are readable at `keys`.
        let load = |i: usize| _mm512_xor_si512(unsafe { _mm512_loadu_si512(p.add(i)) }, f);
        let mut m = load(0);
        for i in 1..N / 16 {
            m = _mm512_min_epu32(m, load(i));
        }
        let best = _mm512_reduce_min_epu32(m);
        let b = _mm512_set1_epi32(best as i32);
        let mut hits = 0u64;
        for i in 0..N / 16 {
            hits |= (_mm512_cmpeq_epi32_mask(load(i), b) as u64) << (16 * i);
        }
        (best, hits)
    }
}

#[cfg(target_arch = "x86_64")]
#[allow(unsafe_code)]
mod avx2 {
    use std::arch::x86_64::*;

    use super::LANES;

    /// # Safety
    /// The CPU must support AVX2.
    #[target_feature(enable = "avx2")]
    #[inline]
    pub(super) unsafe fn add_lanes<const ADD: bool>(dst: &mut [u32], w: &[u32]) {
        let n = dst.len().min(w.len()) / LANES * LANES;
        let (d, w) = (dst[..n].as_mut_ptr(), w[..n].as_ptr());
        let mut i = 0;
        while i < n {
            // SAFETY: i + 16 ≤ n ≤ both lengths; unaligned loads and stores.
            unsafe {
                for half in [0, 8] {
                    let p = d.add(i + half) as *mut __m256i;
                    let a = _mm256_loadu_si256(p);
                    let b = _mm256_loadu_si256(w.add(i + half) as *const __m256i);
                    let r = if ADD {
                        _mm256_add_epi32(a, b)
                    } else {
                        _mm256_sub_epi32(a, b)
                    };
                    _mm256_storeu_si256(p, r);
                }
            }
            i += LANES;
        }
    }

    /// # Safety
    /// The CPU must support AVX2.
    #[target_feature(enable = "avx2")]
    #[inline]
    pub(super) unsafe fn min_and_hits<const N: usize>(keys: &[u32; N], flip: u32) -> (u32, u64) {
        const { assert!(N.is_multiple_of(8) && N <= 64) };
        let f = _mm256_set1_epi32(flip as i32);
        let p = keys.as_ptr() as *const __m256i;
        // SAFETY: N words, N/8 vectors, are readable at `keys`.
        let load = |i: usize| _mm256_xor_si256(unsafe { _mm256_loadu_si256(p.add(i)) }, f);
        let mut m = load(0);
        for i in 1..N / 8 {
            m = _mm256_min_epu32(m, load(i));
        }
        let m = _mm256_min_epu32(m, _mm256_permute2x128_si256::<1>(m, m));
        let m = _mm256_min_epu32(m, _mm256_shuffle_epi32::<0b01_00_11_10>(m));
        let m = _mm256_min_epu32(m, _mm256_shuffle_epi32::<0b10_11_00_01>(m));
        let mut hits = 0u64;
        for i in 0..N / 8 {
            let eq = _mm256_cmpeq_epi32(load(i), m);
            hits |= (_mm256_movemask_ps(_mm256_castsi256_ps(eq)) as u32 as u64) << (8 * i);
        }
        (_mm256_cvtsi256_si32(m) as u32, hits)
    }
}

/// A hot loop, generic over the instruction set. `run` and everything it calls that
/// should use the instruction set are `#[inline(always)]`, so that each copy [`dispatch`]
/// makes is compiled with it.
pub(crate) trait Job {
    /// What the loop returns.
    type Out;
    /// Runs the loop with `isa`.
    fn run<I: Isa>(self, isa: I) -> Self::Out;
}

/// Runs `job` with AVX-512 or AVX2 if the CPU supports them, portably otherwise.
pub(crate) fn dispatch<J: Job>(job: J) -> J::Out {
    #[cfg(target_arch = "x86_64")]
    if let Some(isa) = Avx512::detect() {
        // SAFETY: `isa` exists, so the CPU supports AVX-512F and AVX2.
        #[allow(unsafe_code)]
        return unsafe { run_avx512(job, isa) };
    }
    #[cfg(target_arch = "x86_64")]
    if let Some(isa) = Avx2::detect() {
        // SAFETY: `isa` exists, so the CPU supports AVX2.
        #[allow(unsafe_code)]
        return unsafe { run_avx2(job, isa) };
    }
    job.run(Portable)
}

/// # Safety
/// The CPU must support AVX2 (witnessed by `isa`).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
#[allow(unsafe_code)]
unsafe fn run_avx2<J: Job>(job: J, isa: Avx2) -> J::Out {
    job.run(isa)
}

/// # Safety
/// The CPU must support AVX-512F and AVX2 (witnessed by `isa`).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,avx2")]
#[allow(unsafe_code)]
unsafe fn run_avx512<J: Job>(job: J, isa: Avx512) -> J::Out {
    job.run(isa)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::SplitMix64;

    #[test]
    fn vector_kernels_match_the_portable_ones() {
        #[cfg(target_arch = "x86_64")]
        {
            if let Some(isa) = Avx2::detect() {
                agrees_with_portable(isa);
            }
            if let Some(isa) = Avx512::detect() {
                agrees_with_portable(isa);
            }
        }
        agrees_with_portable(Portable);
    }

    fn agrees_with_portable(fast: impl Isa) {
        let mut rng = SplitMix64::new(3, 0);
        for round in 0..500 {
            // Few distinct values so that the smallest is often held several times.
            let keys: [u32; 64] =
                std::array::from_fn(|_| rng.below(4) as u32 | ((rng.below(2) as u32) << 31));
            let flip = if round % 2 == 0 { 0 } else { u32::MAX };
            assert_eq!(
                fast.min_and_hits(&keys, flip),
                Portable.min_and_hits(&keys, flip)
            );
            let short: &[u32; 16] = keys[..16].try_into().unwrap();
            assert_eq!(
                fast.min_and_hits(short, flip),
                Portable.min_and_hits(short, flip)
            );
            let w: Vec<u32> = (0..48).map(|_| rng.next_u64() as u32).collect();
            let d: Vec<u32> = (0..48).map(|_| rng.next_u64() as u32).collect();
            let (mut a, mut b) = (d.clone(), d.clone());
            fast.add_lanes::<true>(&mut a, &w);
            Portable.add_lanes::<true>(&mut b, &w);
            assert_eq!(a, b);
            fast.add_lanes::<false>(&mut a, &w);
            assert_eq!(a, d);
        }
    }
}
