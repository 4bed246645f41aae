//! Quality measures for scalar masks (design notes §7).
//!
//! - [`xy_low_frequency_ratio`] and [`z_low_frequency_ratio`]: share of non-DC power at low
//!   frequencies, relative to white noise (1 = white, good blue noise ≪ 1).
//! - [`fast_temporal_metric`]: FAST's thresholded, blurred, EMA-accumulated error curve.

mod blur;
mod error;
mod fft;
mod spectrum;
mod temporal;

pub use blur::GaussianBlur;
pub use error::AnalysisError;
pub use spectrum::{xy_low_frequency_ratio, z_low_frequency_ratio};
pub use temporal::{TemporalCurve, TemporalParams, fast_temporal_metric};

pub use stbn_core::ScalarMask;
