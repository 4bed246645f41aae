//! Quality measures for scalar masks (design notes §7).
//!
//! - Spectra: [`plane_spectrum`] (XY, XZ, YZ, … planes averaged over the other axes) with
//!   log-magnitude images, radial profiles and radial autocorrelation; [`axis_spectrum`]
//!   along any one axis.
//! - [`xy_low_frequency_ratio`] and [`z_low_frequency_ratio`]: share of non-DC power at low
//!   frequencies, relative to white noise (1 = white, good blue noise ≪ 1).
//! - [`Histogram`] per slice and over the volume, flatness and permutation checks.
//! - Convergence: [`monte_carlo`] and [`ema`] RMSE of thresholded masks over frames.
//! - [`fast_temporal_metric`]: FAST's thresholded, blurred, EMA-accumulated error curve.
//! - Vector masks: the same measures on random half-space indicators
//!   ([`halfspace_temporal_metric`], [`halfspace_low_frequency_ratios`], [`halfspace_monte_carlo`]).
//! - With the `plot` feature, [`plot`] renders figures into RGB buffers.
//!
//! Every analysis takes a [`MaskView`]: a [`ScalarMask`] or any `f32` ndarray view of axes
//! (…, z, y, x), borrowed when in standard layout. Every analysis is its own function, so a caller computes (and allocates) only what it asks for.
//!
//! ```
//! use stbn_analysis::{ScalarMask, plane_spectrum, xy_low_frequency_ratio, z_low_frequency_ratio};
//! use stbn_core::{Silent, VoidAndClusterBuilder};
//! let ranks = VoidAndClusterBuilder::new(&[32, 32, 8]).seed(3).build()?.generate(&mut Silent)?;
//! let mask = ScalarMask::from_ranks(&ranks);
//! // Blue in space and in time: far less low-frequency power than white noise (1).
//! assert!(xy_low_frequency_ratio(&mask).unwrap() < 0.1);
//! assert!(z_low_frequency_ratio(&mask).unwrap() < 0.5);
//! let xz = plane_spectrum(&mask, [0, 2])?; // the XZ DFT, averaged over y
//! assert_eq!(xz.size, [32, 8]);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod blur;
mod convergence;
mod dft;
mod error;
mod fft;
mod histogram;
mod input;
#[cfg(feature = "plot")]
pub mod plot;
pub mod scores;
mod spectrum;
mod temporal;
mod vector;

pub use blur::GaussianBlur;
pub use convergence::{
    ConvergenceCurves, ConvergenceParams, DEFAULT_THRESHOLDS, ema, monte_carlo, powers_of_two,
};
pub use dft::{PlaneSpectrum, Profile, axis_spectrum, plane_spectrum, spectrum_profile};
pub use error::AnalysisError;
pub use histogram::{Histogram, is_flat, is_permutation};
pub use input::MaskView;
pub use scores::{Scores, scores};
pub use spectrum::{
    slices_mean, xy_low_frequency_ratio, xy_low_frequency_ratios, z_low_frequency_ratio,
};
pub use temporal::{TemporalCurve, TemporalParams, fast_temporal_metric};
pub use vector::{
    HalfSpaces, halfspace_low_frequency_ratios, halfspace_monte_carlo, halfspace_temporal_metric,
};

pub use stbn_core::ScalarMask;

/// DejaVu Sans (its license is in `assets/`), the font of the figures; viewers can share it
/// for the symbols labels use (σ, α, ×, →, …). Costs nothing where unused.
pub const DEJAVU_SANS: &[u8] = include_bytes!("../assets/DejaVuSans.ttf");

/// The README's examples, compiled and run as doc tests.
#[doc = include_str!("../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctests;
