//! Stratified over time against STBN under Monte Carlo (supplement §4.3, fig. 12):
//! transparency with an α gradient across the image, so every coverage level is measured.

use super::transparency::coverage;
use crate::scene::ONE_SCALAR;
use crate::{NoiseKind, Opacity, Reads, Rendering, Scene, SceneConfig};

/// Stratified over time against STBN under MC (§4.3 fig. 12).
pub struct Stratified;

impl Scene for Stratified {
    fn name(&self) -> &'static str {
        "stratified"
    }

    fn description(&self) -> &'static str {
        "stratified-over-time noise vs STBN under MC on transparency with an α gradient (§4.3 fig. 12)"
    }

    fn reads(&self) -> &'static [Reads] {
        &[ONE_SCALAR]
    }

    fn default_noises(&self) -> Vec<NoiseKind> {
        vec![
            NoiseKind::White,
            NoiseKind::Independent2d,
            NoiseKind::Stratified,
            NoiseKind::Stbn,
        ]
    }

    fn rendering(&self, config: &SceneConfig) -> Rendering {
        coverage(config.size, Opacity::Gradient)
    }
}
