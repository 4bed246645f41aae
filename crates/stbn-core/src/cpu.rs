//! The SIMD paths this CPU offers, for every dispatch in the crate, and the test switch that
//! turns them off so the portable loops run (and are compared with the vector ones) on any
//! machine.

use std::sync::atomic::{AtomicBool, Ordering};

/// Set by tests to run the portable loops even where the CPU has vector units.
#[cfg_attr(not(target_arch = "x86_64"), allow(dead_code))]
pub(crate) static FORCE_PORTABLE: AtomicBool = AtomicBool::new(false);

/// Whether the vector paths may run at all.
fn allowed() -> bool {
    cfg!(target_arch = "x86_64") && !FORCE_PORTABLE.load(Ordering::Relaxed)
}

/// AVX2 (void and cluster's search loops).
#[cfg_attr(not(target_arch = "x86_64"), allow(dead_code))]
pub(crate) fn avx2() -> bool {
    #[cfg(target_arch = "x86_64")]
    return allowed() && std::arch::is_x86_feature_detected!("avx2");
    #[cfg(not(target_arch = "x86_64"))]
    false
}

/// AVX2 with FMA (the swap screen's eight-lane loop).
#[cfg_attr(not(target_arch = "x86_64"), allow(dead_code))]
pub(crate) fn avx2_fma() -> bool {
    #[cfg(target_arch = "x86_64")]
    return avx2() && std::arch::is_x86_feature_detected!("fma");
    #[cfg(not(target_arch = "x86_64"))]
    false
}

/// AVX-512F beside AVX2 (the sixteen-lane loops).
#[cfg_attr(not(target_arch = "x86_64"), allow(dead_code))]
pub(crate) fn avx512() -> bool {
    #[cfg(target_arch = "x86_64")]
    return avx2() && std::arch::is_x86_feature_detected!("avx512f");
    #[cfg(not(target_arch = "x86_64"))]
    false
}

/// The widest path the generators take here: `avx512`, `avx2` or `portable` (benches print
/// it beside their tables).
pub fn simd_path() -> &'static str {
    if avx512() {
        "avx512"
    } else if avx2() {
        "avx2"
    } else {
        "portable"
    }
}
