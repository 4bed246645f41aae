//! Void and cluster in D dimensions with axis groups (supplement §4.2, design notes §3).
//!
//! Both implementations here make the same choices, so they return identical ranks:
//! - energies are the fixed-point integers of [`crate::kernel`];
//! - ties are broken by a seeded random permutation of the cells (`tie`): among equal
//!   energies the cell with the smallest tie key is the largest void, the one with the
//!   largest tie key the tightest cluster — no spatial bias;
//! - the initial pattern is the first `ones` cells of a second seeded permutation, relaxed
//!   by moving the tightest cluster to the largest void until the move would undo itself;
//! - phase 1 removes tightest clusters (ranks ones−1 … 0), phase 2 adds largest voids
//!   (ranks ones … N/2−1), phase 3 adds the tightest cluster of off cells (ranks N/2 … N−1).
//!
//! [`VoidAndCluster::generate`](crate::VoidAndCluster::generate) is the fast one;
//! [`reference::generate`] recomputes every energy from scratch at every step, for tests.

mod batch;
mod incremental;
mod keys;
mod neighbours;
mod parts;
mod polish;
pub mod reference;
mod relabel;
mod search;
mod shared;
pub(crate) mod simd;
mod split;
mod tree;
mod vector_polish;
mod window;
mod words;
mod wrap;

pub use incremental::incremental_energy;
pub(crate) use keys::{
    Taken, cluster_key, initial_cells, relax_limit, tie_and_pattern, tie_keys, void_key,
};
pub use polish::{PolishBudget, PolishOutcome, fast_loss, swap_delta};
pub(crate) use tree::LEAF;
pub use vector_polish::{ValueDistance, VectorPolishOutcome, vector_fast_loss, vector_swap_delta};
