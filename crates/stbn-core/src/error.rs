//! The one error type of stbn-core.

use thiserror::Error;

/// Everything that can go wrong when building a configuration or running a generator.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum CoreError {
    /// The shape has no axes or more than [`crate::MAX_AXES`].
    #[error("shape has {0} axes; expected 1 to {max}", max = crate::MAX_AXES)]
    AxisCount(usize),
    /// An axis has size 0.
    #[error("axis {axis} has size 0; every axis needs size >= 1")]
    ZeroAxis {
        /// Axis name (x, y, z, w, …).
        axis: char,
    },
    /// The total cell count does not fit the generator's index type.
    #[error("shape has {cells} cells; at most {max} are supported")]
    TooManyCells {
        /// Cells requested.
        cells: u128,
        /// Largest supported count.
        max: u64,
    },
    /// A mask's value count differs from its shape's cell count.
    #[error("{values} values given for a shape of {cells} cells")]
    ValueCount {
        /// Values given.
        values: usize,
        /// Cells of the shape.
        cells: usize,
    },
    /// Ranks with so many levels that their f32 values would not be distinct.
    #[error(
        "a mask of {0} levels has no distinct f32 values (rank + 0.5)/N (2^24 = 16777216 levels or more); expected fewer levels (a smaller mask or per-slice ranks) or exact u32 ranks (npy, bin-u32)"
    )]
    F32Levels(usize),
    /// A saved state does not belong to this configuration or is damaged.
    #[error("the checkpoint cannot continue this run: {0}")]
    Resume(String),
    /// The memory estimate is above the configured limit.
    #[error("generating this shape needs about {needed} bytes, above the limit of {limit} bytes")]
    MemoryLimit {
        /// Estimated bytes.
        needed: u64,
        /// Configured limit.
        limit: u64,
    },
    /// A group layout string could not be parsed.
    #[error("unknown axis groups '{0}'; expected a layout like 2D, 3D, 2Dx1D, 2Dx1Dx1D, 2Dx2D")]
    UnknownGroups(String),
    /// The group layout covers a different number of axes than the shape has.
    #[error("axis groups '{groups}' cover {covered} axes but the shape has {axes}")]
    GroupAxisMismatch {
        /// Layout as written.
        groups: String,
        /// Axes the groups cover.
        covered: usize,
        /// Axes of the shape.
        axes: usize,
    },
    /// σ is not a finite positive number.
    #[error("sigma {value} for axis {axis} is invalid; expected a finite number > 0")]
    InvalidSigma {
        /// Axis name.
        axis: char,
        /// Value given.
        value: f64,
    },
    /// Wrong number of σ values.
    #[error("{given} sigma values given for {axes} axes; give one value or one per axis")]
    SigmaCount {
        /// Values given.
        given: usize,
        /// Axes of the shape.
        axes: usize,
    },
    /// A group weight is not a finite positive number, or the count is wrong.
    #[error("group weights {0}; expected one finite weight > 0 per group")]
    InvalidWeights(String),
    /// The initial density is outside (0, 0.5].
    #[error("density {0} is invalid; expected a number in (0, 0.5]")]
    InvalidDensity(f64),
    /// The kernel cutoff is outside (0, 1).
    #[error("kernel cutoff {0} is invalid; expected a number in (0, 1)")]
    InvalidCutoff(f64),
    /// The kernel is so wide that fixed-point energies would lose their precision.
    #[error(
        "the energy kernel has {entries} entries, too many for exact fixed-point energies; use a smaller sigma or a cutoff"
    )]
    KernelTooLarge {
        /// Kernel entries over all groups.
        entries: u64,
    },
    /// A generator setting is out of range (the message names it and what is allowed).
    #[error("{0}")]
    InvalidParameter(String),
    /// The observer asked to stop.
    #[error("generation cancelled")]
    Cancelled,
}
