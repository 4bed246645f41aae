//! Spatiotemporal blue noise masks: the mask model and the generators.
//!
//! A mask is a D-dimensional array of values tiled toroidally; its axes are split into
//! groups, and each group should look like blue noise when the other axes are held fixed
//! (the supplement's eq. 1). [`VoidAndClusterBuilder`] validates a configuration once;
//! [`VoidAndCluster::generate`] ranks every cell. [`baselines`] holds the masks the paper
//! compares against, [`sampling`] the ways renderers read masks, [`curves`] curve inversion
//! of scalar masks into 2-D vectors, [`swap`] vector-valued masks by swap optimization.
//!
//! ```
//! use stbn_core::{AxisGroups, Silent, VoidAndClusterBuilder};
//! let vac = VoidAndClusterBuilder::new(&[16, 16, 4])
//!     .groups(AxisGroups::parse("2Dx1D")?)
//!     .seed(7)
//!     .build()?;
//! let ranks = vac.generate(&mut Silent)?;
//! assert!(ranks.is_permutation());
//! let bytes = ranks.to_u8();
//! # let _ = bytes;
//! # Ok::<(), stbn_core::CoreError>(())
//! ```

pub mod baselines;
mod config;
pub mod cpu;
pub mod curves;
mod error;
pub mod filter;
mod groups;
pub mod kernel;
mod layout;
mod limits;
mod mask;
mod progress;
mod ranks;
mod resume;
pub mod rng;
pub mod sampling;
mod shape;
pub mod swap;
pub mod vac;
mod vector_mask;
mod views;

pub use baselines::{Baseline, BaselineBuilder, BaselineKind};
pub use config::{
    BYTES_PER_CELL, DEFAULT_DENSITY, DEFAULT_MEMORY_LIMIT, DEFAULT_SIGMA, VoidAndCluster,
    VoidAndClusterBuilder, default_groups,
};
pub use error::CoreError;
pub use filter::{Combine, Filter, FilterSpec};
pub use groups::AxisGroups;
pub use kernel::Truncation;
pub use layout::Layout;
pub use limits::MAX_AXES;
pub use mask::ScalarMask;
pub use progress::{Event, Flow, Observer, Phase, Silent};
pub use ranks::{F32_DISTINCT_LEVELS, RankDomain, Ranks};
pub use resume::{ResumeState, STATE_BYTES_PER_CELL, SwapState, VacState};
pub use sampling::Spread;
pub use shape::{AXIS_NAMES, MAX_CELLS, Shape, axis_index, axis_name, parse_size};
pub use vector_mask::VectorMask;

/// The README's examples, compiled and run as doc tests.
#[doc = include_str!("../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctests;
