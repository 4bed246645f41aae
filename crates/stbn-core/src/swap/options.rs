//! The swap optimizer's plain settings (where swaps are proposed, where values start,
//! annealing) and what a run returns (its trace and the mask).

use std::time::Duration;

use crate::VectorMask;

/// Which pairs are proposed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SwapScope {
    /// Any two cells of the volume (NVIDIA's generator).
    Anywhere,
    /// Two cells of the same XY slice: every slice keeps its initial values (and their
    /// stratification).
    WithinSlice,
}

/// Where the values start.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Init {
    /// Stratified per slice, in random order (NVIDIA's start).
    Stratified,
    /// From a scalar STBN mask of the same shape: the rank picks the value, through the
    /// sample space's one parameter or a Hilbert curve over its two (supplement §4.5), with
    /// a seeded jitter. Already blue in space and time, so swaps start from good quality.
    /// Spaces of more than two parameters fall back to `Stratified`.
    Stbn,
    /// For vecN: each component from its own scalar STBN mask (seeds derived from the seed),
    /// so every channel is scalar STBN on its own; the swaps then work on the joint values.
    StbnChannels,
    /// For vecN: channel 0 from a scalar STBN mask, every other channel the same mask moved
    /// around the torus by a different offset: every channel is scalar STBN on its own, from
    /// one void-and-cluster run instead of one per channel (the start a time budget too short
    /// for `StbnChannels` takes).
    StbnShifted,
}

impl Init {
    /// A short name for reports and manifests.
    pub fn name(self) -> &'static str {
        match self {
            Init::Stratified => "stratified",
            Init::Stbn => "STBN-through-a-curve",
            Init::StbnChannels => "STBN-per-channel",
            Init::StbnShifted => "STBN-shifted-channels",
        }
    }
}

/// Simulated annealing: accept a worse swap with probability exp(−ΔE / T), T falling
/// geometrically from `start` by `decay` per swap.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Annealing {
    /// Initial temperature, in energy units.
    pub start: f64,
    /// Factor per proposed swap (e.g. 0.999999).
    pub decay: f64,
}

/// One point of the error-against-run-time trace.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Checkpoint {
    /// Time since the optimization started (initial values and energy included).
    pub elapsed: Duration,
    /// Swaps proposed so far.
    pub proposed: u64,
    /// Swaps accepted so far.
    pub accepted: u64,
    /// Energy now.
    pub energy: f64,
}

/// What an optimization returns.
#[derive(Debug, Clone)]
pub struct SwapOutcome {
    /// The optimized values.
    pub mask: VectorMask,
    /// Checkpoints from the start to the end.
    pub trace: Vec<Checkpoint>,
    /// How the time before the first swap was spent.
    pub startup: Startup,
}

/// The time a run spent before its first swap (zero for what a resumed run did not redo).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Startup {
    /// Initial values (void and cluster behind an STBN start).
    pub values: Duration,
    /// Every cell's energy (and the quick look's padded copy).
    pub energies: Duration,
    /// The start the values took: the configured one, or a cheaper one where a time budget
    /// left no room for it; `None` for a resumed run (its values came from the state).
    pub init: Option<Init>,
}

/// Upper bound on a swap optimization's memory for `cells` cells of `d` components: the
/// values twice (the state's and the working copy), each cell's energy, the quick look's
/// padded copy and its cell map (at most 4× the cells past 2^20 padded cells) and, while the
/// energies are summed, that copy again one component per plane; the void-and-cluster run
/// behind the initial values and the ranks of every channel.
pub fn swap_bytes(cells: usize, d: usize) -> u64 {
    let d = d as u64;
    let padded = (4 * d + 4) + 4 * d;
    let per_cell = 2 * 4 * d + 8 + 4 * padded + 4 * d + crate::BYTES_PER_CELL;
    (cells as u64)
        .saturating_mul(per_cell)
        .saturating_add((1 << 20) * padded)
}
