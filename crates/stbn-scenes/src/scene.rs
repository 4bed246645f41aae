//! What a scene is: the [`Scene`] trait every file of `scenes/` implements.

use std::fmt;
use std::hash::{Hash, Hasher};

use stbn_core::Spread;

use crate::extras::Extras;
use crate::render::{Measured, Rendering, Run, measure_each};
use crate::{NoiseKind, NoiseReport, Reads, SceneConfig, SceneError, SceneReport};

/// One experiment of the supplement: what it reads, the noises it compares, how it renders a
/// frame, and what it adds to the report.
pub trait Scene: Sync {
    /// The name on the command line.
    fn name(&self) -> &'static str;
    /// Other names the command line accepts.
    fn aliases(&self) -> &'static [&'static str] {
        &[]
    }
    /// One line on what it shows, with the supplement's section and figures.
    fn description(&self) -> &'static str;
    /// What it reads per pixel per frame: one [`Reads::Scalars`], and [`Reads::Volume`] when
    /// it also analyzes the mask itself.
    fn reads(&self) -> &'static [Reads];
    /// The noises it compares when none are named (`hemisphere` without a time: one vector
    /// mask per bake time of the config).
    fn default_noises(&self) -> Vec<NoiseKind>;
    /// Frames rendered when none are asked for.
    fn default_frames(&self) -> usize {
        64
    }
    /// Whether its error is also measured after the EMA + à-trous denoiser.
    fn denoised(&self) -> bool {
        false
    }
    /// Whether it renders frame by frame from a noise (viewers can play it).
    fn frame_by_frame(&self) -> bool {
        true
    }
    /// The truth and the renderer at `config`'s image size.
    fn rendering(&self, config: &SceneConfig) -> Rendering;
    /// Renders every source's frames and measures them (scenes that render otherwise
    /// override it).
    fn measure(&self, run: &Run<'_>) -> Result<Measured, SceneError> {
        measure_each(run)
    }
    /// Its own results, from the run and the noises' reports.
    fn extras(&self, run: &Run<'_>, noises: &[NoiseReport]) -> Result<Extras, SceneError> {
        let _ = (run, noises);
        Ok(Extras::default())
    }
    /// Lines that sum up its own section, printed after the error table.
    fn summary(&self, report: &SceneReport) -> Vec<String> {
        let _ = report;
        Vec::new()
    }
}

impl dyn Scene + '_ {
    /// Values per pixel per frame and where they come from.
    pub fn scalars(&self) -> (usize, Spread) {
        match self.scalar_reads() {
            Reads::Scalars { per_pixel, spread } => (per_pixel, spread),
            Reads::Volume => unreachable!("scalar_reads is a Reads::Scalars"),
        }
    }

    /// Its [`Reads::Scalars`] (one value at R2 offsets if it declares none).
    pub fn scalar_reads(&self) -> Reads {
        self.reads()
            .iter()
            .copied()
            .find(|r| matches!(r, Reads::Scalars { .. }))
            .unwrap_or(ONE_SCALAR)
    }

    /// Whether it analyzes the whole mask volume too.
    pub fn reads_volume(&self) -> bool {
        self.reads().contains(&Reads::Volume)
    }

    /// The noises it compares when none are named, for `config`.
    pub fn default_noise_kinds(&self, config: &SceneConfig) -> Vec<NoiseKind> {
        self.default_noises()
            .into_iter()
            .flat_map(|k| match k {
                NoiseKind::Hemisphere(None) => config
                    .bake_times
                    .iter()
                    .map(|t| NoiseKind::Hemisphere(Some(t.as_millis().max(1) as u64)))
                    .collect(),
                k => vec![k],
            })
            .collect()
    }
}

impl fmt::Debug for dyn Scene + '_ {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl PartialEq for dyn Scene + '_ {
    fn eq(&self, other: &Self) -> bool {
        self.name() == other.name()
    }
}

impl Eq for dyn Scene + '_ {}

impl Hash for dyn Scene + '_ {
    fn hash<H: Hasher>(&self, state: &mut H) {
        self.name().hash(state);
    }
}

/// The scalar reads most scenes use: one value per pixel at R2 offsets.
pub(crate) const ONE_SCALAR: Reads = Reads::Scalars {
    per_pixel: 1,
    spread: Spread::R2,
};
