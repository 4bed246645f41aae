//! Which pair of cells the optimizer proposes next.

use super::SwapOptimizer;
use super::options::SwapScope;
use crate::rng::SplitMix64;

impl SwapOptimizer {
    /// The next proposed pair (p, q), from `rng`.
    pub(super) fn draw(&self, rng: &mut SplitMix64) -> (usize, usize) {
        let n = self.shape.cells();
        let s = self.shape.slice_cells();
        let slices = (n / s) as u64;
        let p = rng.below(n as u64) as usize;
        let q = match (self.scope, self.stratified_time) {
            // Stratified over time: another slice, any pixel (the histograms decide).
            (_, true) if slices > 1 => {
                let z = rng.below(slices) as usize;
                z * s + rng.below(s as u64) as usize
            }
            (SwapScope::WithinSlice, _) => (p / s) * s + rng.below(s as u64) as usize,
            _ => rng.below(n as u64) as usize,
        };
        (p, q)
    }
}
