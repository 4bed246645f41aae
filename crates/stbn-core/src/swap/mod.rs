//! Vector-valued masks by swap optimization (design notes §4): values drawn from a sample
//! space, then pairs of cells exchanged whenever that lowers the energy of [`Energy`].
//! Quality grows with the swaps spent, so the optimizer reports (elapsed, swaps, energy)
//! checkpoints and stops on a swap count, a time budget or an energy target.

mod arrays;
mod builder;
#[cfg(target_arch = "x86_64")]
mod energies_simd;
mod energy;
mod form;
mod init;
#[cfg(target_arch = "x86_64")]
mod lanes;
mod optimizer;
mod options;
mod propose;
mod reference;
mod screen;
#[cfg(target_arch = "x86_64")]
mod screen_simd;
mod space;
mod strata;

pub use builder::{DEFAULT_CHANNEL_WEIGHT, SwapOptimizerBuilder};
pub use energy::{Distance, Energy};
pub use optimizer::{START_SHARE, SwapOptimizer};
pub use options::{Annealing, Checkpoint, Init, Startup, SwapOutcome, SwapScope, swap_bytes};
pub use reference::reference_total;
pub use space::{ImportanceMap, SampleSpace};
