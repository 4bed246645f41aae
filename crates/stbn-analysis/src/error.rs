//! The one error type of stbn-analysis.

use thiserror::Error;

/// Why an analysis could not run.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum AnalysisError {
    /// A parameter is out of range.
    #[error("{name} = {value} is invalid; expected {expected}")]
    Parameter {
        /// Parameter name.
        name: &'static str,
        /// Value given.
        value: f64,
        /// What is allowed.
        expected: &'static str,
    },
    /// Axes that the mask does not have, or the same axis twice.
    #[error(
        "axes {axes:?} are invalid for a mask of {ndim} axes; expected distinct axes below {ndim}"
    )]
    Axes {
        /// Axes asked for.
        axes: Vec<usize>,
        /// Axes of the mask.
        ndim: usize,
    },
    /// Values that do not fill a valid shape.
    #[error("{0}")]
    Shape(String),
    /// A figure could not be drawn.
    #[error("plotting failed: {0}")]
    Plot(String),
}
