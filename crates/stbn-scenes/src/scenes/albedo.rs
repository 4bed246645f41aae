//! G-buffer albedo dithered to 2 bits per channel (supplement §3.5, fig. 8), its error also
//! measured after an EMA and a 3×3 à-trous denoiser.

use super::dither::{Quantize, THREE_SCALARS};
use crate::{NoiseKind, Reads, Rendering, Scene, SceneConfig};

/// G-buffer albedo at 2 bits per channel through a denoiser (§3.5 fig. 8).
pub struct Albedo;

impl Scene for Albedo {
    fn name(&self) -> &'static str {
        "albedo"
    }

    fn description(&self) -> &'static str {
        "G-buffer albedo dithered to 2 bits per channel, error after an EMA + 3x3 a-trous denoiser (§3.5 fig. 8)"
    }

    fn reads(&self) -> &'static [Reads] {
        &[THREE_SCALARS]
    }

    fn default_noises(&self) -> Vec<NoiseKind> {
        NoiseKind::BASIC.to_vec()
    }

    fn denoised(&self) -> bool {
        true
    }

    fn rendering(&self, config: &SceneConfig) -> Rendering {
        Quantize::albedo(config.size.0, config.size.1)
    }
}
