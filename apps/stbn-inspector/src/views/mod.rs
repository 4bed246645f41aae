//! The dashboard's tiles: each a struct in its own file that owns its caches and settings,
//! drawn by `ui(&mut self, &ViewCtx, ui) -> Vec<Action>`.

mod convergence;
mod dft;
mod histogram;
mod scenes;
mod slice;
mod spectrum;
mod vectors;
mod widgets;

pub use convergence::ConvergenceView;
pub use dft::DftView;
pub use histogram::HistogramView;
pub use scenes::{PlayerSettings, ScenesPlayer, playable as playable_scenes};
pub use slice::{SliceSettings, SliceView};
pub use spectrum::SpectrumView;
pub use vectors::VectorsView;

/// Every tile's view.
#[derive(Default)]
pub struct Views {
    /// The plane of the mask or of the live generation.
    pub slice: SliceView,
    /// DFT magnitude images.
    pub dft: DftView,
    /// Radial power spectrum and autocorrelation.
    pub spectrum: SpectrumView,
    /// Histogram of values.
    pub histogram: HistogramView,
    /// RMSE against frames.
    pub convergence: ConvergenceView,
    /// A vector mask as vectors.
    pub vectors: VectorsView,
    /// The scenes player.
    pub scenes: ScenesPlayer,
}
