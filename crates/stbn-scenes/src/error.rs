//! The one error type of stbn-scenes.

use thiserror::Error;

/// Why a scene could not run.
#[derive(Debug, Error)]
pub enum SceneError {
    /// A setting is out of range.
    #[error("{name} {value} is invalid; expected {expected}")]
    Parameter {
        /// The setting, as the command line names it.
        name: &'static str,
        /// The value given.
        value: String,
        /// What is allowed.
        expected: String,
    },
    /// A noise name that is not known.
    #[error(
        "unknown noise '{0}'; expected white, indep2d, golden, golden-naive, golden-mod[:N], ign, bayer-offset, stbn, stbn-per-slice, stratified or a mask file"
    )]
    UnknownNoise(String),
    /// A mask that does not fit the scene.
    #[error("mask '{name}' does not fit scene {scene}: {why}")]
    Mismatch {
        /// The noise's name.
        name: String,
        /// The scene.
        scene: &'static str,
        /// What is wrong.
        why: String,
    },
    /// Generating a mask failed.
    #[error(transparent)]
    Core(#[from] stbn_core::CoreError),
    /// An analysis failed.
    #[error(transparent)]
    Analysis(#[from] stbn_analysis::AnalysisError),
}

impl SceneError {
    pub(crate) fn parameter(
        name: &'static str,
        value: impl ToString,
        expected: impl Into<String>,
    ) -> Self {
        SceneError::Parameter {
            name,
            value: value.to_string(),
            expected: expected.into(),
        }
    }
}
