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
}
