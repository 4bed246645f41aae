//! The SIMD paths this CPU offers, for every dispatch in the crate; the `STBN_SIMD`
//! environment variable that caps them (`portable` or `avx2`: to compare the paths on one
//! machine); and the test switch that turns them off so the portable loops run (and are
//! compared with the vector ones) on any machine.

use std::sync::OnceLock;
use std::sync::atomic::{AtomicBool, Ordering};

/// The environment variable that caps the SIMD paths.
pub const SIMD_ENV: &str = "STBN_SIMD";

/// The widest path `STBN_SIMD` allows: 0 portable, 1 AVX2, 2 AVX-512 (also unset, or an
/// unknown value, which [`check_env`] reports).
fn cap() -> u8 {
    static CAP: OnceLock<u8> = OnceLock::new();
    *CAP.get_or_init(|| parse_env().unwrap_or(2))
}

fn parse_env() -> Result<u8, String> {
    match std::env::var(SIMD_ENV) {
        Err(_) => Ok(2),
        Ok(v) => match v.to_ascii_lowercase().as_str() {
            "portable" => Ok(0),
            "avx2" => Ok(1),
            "avx512" | "" => Ok(2),
            _ => Err(v),
        },
    }
}

/// Whether `STBN_SIMD` holds a value this crate knows; the error names it and the
/// values expected (a binary refuses it rather than run on the path it did not ask for).
pub fn check_env() -> Result<(), crate::CoreError> {
    parse_env().map(|_| ()).map_err(|v| {
        crate::CoreError::InvalidParameter(format!(
            "{SIMD_ENV}={v:?}; expected portable, avx2 or avx512"
        ))
    })
}

/// Set by tests to run the portable loops even where the CPU has vector units.
#[cfg_attr(not(target_arch = "x86_64"), allow(dead_code))]
pub(crate) static FORCE_PORTABLE: AtomicBool = AtomicBool::new(false);

/// Whether the vector paths may run at all.
fn allowed() -> bool {
    cfg!(target_arch = "x86_64") && !FORCE_PORTABLE.load(Ordering::Relaxed) && cap() > 0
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
    return avx2() && cap() > 1 && std::arch::is_x86_feature_detected!("avx512f");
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
