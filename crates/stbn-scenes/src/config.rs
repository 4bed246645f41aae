//! A scene run's settings, checked once.

use std::time::Duration;

use stbn_analysis::GaussianBlur;
use stbn_core::swap::SwapOptimizerBuilder;

use crate::SceneError;

/// Opacity of the transparent surface.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Opacity {
    /// The same α everywhere (the supplement's 0.9).
    Constant(f64),
    /// α from 0 at the left edge to 1 at the right (every threshold at once).
    Gradient,
}

/// Validated settings shared by every scene of a run.
#[derive(Debug, Clone, PartialEq)]
pub struct SceneConfig {
    /// Image width and height.
    pub size: (usize, usize),
    /// Frames K; curves have one entry per frame count 1..=K (`None`: the scene's default).
    pub frames: Option<usize>,
    /// Slices of the masks stbn makes (frames loop past the last one).
    pub depth: usize,
    /// EMA weight of the newest frame, in (0, 1].
    pub ema_alpha: f64,
    /// σ in pixels of the blur before the blurred RMSE.
    pub blur_sigma: f64,
    /// Seed of every mask.
    pub seed: u64,
    /// Frame index of frame 1 (e.g. 2³² to look far ahead with the animated kinds).
    pub first_frame: u64,
    /// Transparency's surface opacity.
    pub opacity: Opacity,
    /// Sparse sampling's importance map (W×H values in [0, 1]; `None`: radial).
    pub importance: Option<Vec<f32>>,
    /// Swap-optimizer budget of the stratified-over-time noise.
    pub stratified_budget: Duration,
    /// Swaps proposed for the stratified-over-time noise instead of its budget: the same
    /// mask on any machine under any load. `None`: the budget.
    pub stratified_swaps: Option<u64>,
    /// Swap-optimizer budget of vector noises that name none (`hemisphere`).
    pub vector_budget: Duration,
    /// Swaps proposed for those noises instead of the budget: the same vectors on any
    /// machine under any load (tests, reports to reproduce). `None`: the budget.
    pub vector_swaps: Option<u64>,
    /// Side of the tile vector masks are baked at (at most the image's), tiled over the
    /// image as engines tile NVIDIA's 128×128 masks: a 256×256×64 vector mask would spend
    /// every budget below a minute on its initial energies.
    pub vector_tile: usize,
    /// Bake times of the `ao` scene's default hemisphere masks (its error-against-bake-time
    /// chart).
    pub bake_times: Vec<Duration>,
}

/// `builder` stopped after `swaps` swaps if given, else after `budget`.
fn stop(
    builder: SwapOptimizerBuilder,
    swaps: Option<u64>,
    budget: Duration,
) -> SwapOptimizerBuilder {
    match swaps {
        Some(n) => builder.max_swaps(n),
        None => builder.time_budget(budget),
    }
}

/// Most frames a run renders.
pub const MAX_FRAMES: usize = 1 << 16;
/// Largest image side.
pub const MAX_SIDE: usize = 4096;

impl SceneConfig {
    /// `builder` stopped as the stratified-over-time noise stops: after
    /// [`Self::stratified_swaps`] swaps if set, else after [`Self::stratified_budget`].
    pub fn stop_stratified(&self, builder: SwapOptimizerBuilder) -> SwapOptimizerBuilder {
        stop(builder, self.stratified_swaps, self.stratified_budget)
    }

    /// `builder` stopped as vector noises that name no time stop: after
    /// [`Self::vector_swaps`] swaps if set, else after [`Self::vector_budget`].
    pub fn stop_vectors(&self, builder: SwapOptimizerBuilder) -> SwapOptimizerBuilder {
        stop(builder, self.vector_swaps, self.vector_budget)
    }

    /// Settings for a `width`×`height` image, every other value at its default.
    pub fn builder(width: usize, height: usize) -> SceneConfigBuilder {
        SceneConfigBuilder(SceneConfig {
            size: (width, height),
            frames: None,
            depth: 64,
            ema_alpha: 0.1,
            blur_sigma: 1.0,
            seed: 0,
            first_frame: 0,
            opacity: Opacity::Constant(0.9),
            importance: None,
            stratified_budget: Duration::from_secs(3),
            stratified_swaps: None,
            vector_budget: Duration::from_secs(2),
            vector_swaps: None,
            vector_tile: 64,
            bake_times: vec![
                Duration::from_millis(500),
                Duration::from_secs(2),
                Duration::from_secs(10),
            ],
        })
    }

    /// Frames to render for a scene whose default is `default`.
    pub fn frames_or(&self, default: usize) -> usize {
        self.frames.unwrap_or(default)
    }

    /// The blur behind every blurred RMSE.
    pub fn blur(&self) -> GaussianBlur {
        GaussianBlur::new(self.blur_sigma)
    }
}

/// Collects settings; [`SceneConfigBuilder::build`] checks them.
#[derive(Debug, Clone)]
pub struct SceneConfigBuilder(SceneConfig);

impl SceneConfigBuilder {
    /// Frames K (1 to 65536).
    pub fn frames(mut self, k: usize) -> Self {
        self.0.frames = Some(k);
        self
    }

    /// Slices of generated masks.
    pub fn depth(mut self, d: usize) -> Self {
        self.0.depth = d;
        self
    }

    /// EMA weight of the newest frame.
    pub fn ema_alpha(mut self, a: f64) -> Self {
        self.0.ema_alpha = a;
        self
    }

    /// σ of the blur before the blurred RMSE.
    pub fn blur_sigma(mut self, s: f64) -> Self {
        self.0.blur_sigma = s;
        self
    }

    /// Seed of every mask.
    pub fn seed(mut self, seed: u64) -> Self {
        self.0.seed = seed;
        self
    }

    /// Frame index of frame 1.
    pub fn first_frame(mut self, f: u64) -> Self {
        self.0.first_frame = f;
        self
    }

    /// Transparency's opacity.
    pub fn opacity(mut self, o: Opacity) -> Self {
        self.0.opacity = o;
        self
    }

    /// Sparse sampling's importance map, W×H values in [0, 1].
    pub fn importance(mut self, map: Vec<f32>) -> Self {
        self.0.importance = Some(map);
        self
    }

    /// Budget of the stratified-over-time noise's swap optimizer.
    pub fn stratified_budget(mut self, t: Duration) -> Self {
        self.0.stratified_budget = t;
        self
    }

    /// Swaps of the stratified-over-time noise, instead of its budget.
    pub fn stratified_swaps(mut self, n: u64) -> Self {
        self.0.stratified_swaps = Some(n);
        self
    }

    /// Budget of vector noises that name none.
    pub fn vector_budget(mut self, t: Duration) -> Self {
        self.0.vector_budget = t;
        self
    }

    /// Swaps of vector noises that name no time, instead of the budget.
    pub fn vector_swaps(mut self, n: u64) -> Self {
        self.0.vector_swaps = Some(n);
        self
    }

    /// Side of the tile vector masks are baked at.
    pub fn vector_tile(mut self, side: usize) -> Self {
        self.0.vector_tile = side;
        self
    }

    /// Bake times of the default hemisphere masks.
    pub fn bake_times(mut self, t: Vec<Duration>) -> Self {
        self.0.bake_times = t;
        self
    }

    /// Checks every setting.
    pub fn build(self) -> Result<SceneConfig, SceneError> {
        let c = self.0;
        let (w, h) = c.size;
        let radius = GaussianBlur::new(if c.blur_sigma.is_finite() && c.blur_sigma > 0.0 {
            c.blur_sigma
        } else {
            1.0
        })
        .radius();
        if !(c.blur_sigma.is_finite() && c.blur_sigma > 0.0 && c.blur_sigma <= 64.0) {
            return Err(SceneError::parameter(
                "--blur-sigma",
                c.blur_sigma,
                "a number of pixels in (0, 64]",
            ));
        }
        let min = 2 * radius + 1;
        if w < min || h < min || w > MAX_SIDE || h > MAX_SIDE {
            return Err(SceneError::parameter(
                "--size",
                format!("{w}x{h}"),
                format!(
                    "sides from {min} (the blur kernel's width at σ {}) to {MAX_SIDE}",
                    c.blur_sigma
                ),
            ));
        }
        if let Some(k) = c.frames
            && !(1..=MAX_FRAMES).contains(&k)
        {
            return Err(SceneError::parameter(
                "--frames",
                k,
                format!("1 to {MAX_FRAMES}"),
            ));
        }
        if let Some(t) = c
            .bake_times
            .iter()
            .find(|t| !(Duration::from_millis(1)..=Duration::from_secs(3600)).contains(t))
        {
            return Err(SceneError::parameter(
                "--bake-times",
                format!("{t:?}"),
                "durations from 1ms to 3600s",
            ));
        }
        if !(4..=MAX_SIDE).contains(&c.vector_tile) {
            return Err(SceneError::parameter(
                "--vector-tile",
                c.vector_tile,
                format!("a side from 4 to {MAX_SIDE}"),
            ));
        }
        if !(1..=4096).contains(&c.depth) {
            return Err(SceneError::parameter(
                "--depth",
                c.depth,
                "1 to 4096 slices",
            ));
        }
        if !(c.ema_alpha > 0.0 && c.ema_alpha <= 1.0) {
            return Err(SceneError::parameter(
                "--ema-alpha",
                c.ema_alpha,
                "a number in (0, 1]",
            ));
        }
        if let Opacity::Constant(a) = c.opacity
            && !(0.0..=1.0).contains(&a)
        {
            return Err(SceneError::parameter(
                "--alpha",
                a,
                "an opacity in [0, 1] or 'gradient'",
            ));
        }
        if let Some(m) = &c.importance {
            if m.len() != w * h {
                return Err(SceneError::parameter(
                    "--importance",
                    format!("{} values", m.len()),
                    format!("one per pixel of the {w}x{h} image"),
                ));
            }
            if let Some(i) = m.iter().position(|v| !(0.0..=1.0).contains(v)) {
                return Err(SceneError::parameter(
                    "--importance",
                    format!("value {} at pixel {i}", m[i]),
                    "values in [0, 1]",
                ));
            }
        }
        Ok(c)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_settings_name_the_value() {
        let e = |b: SceneConfigBuilder| b.build().unwrap_err().to_string();
        assert!(e(SceneConfig::builder(4, 64)).contains("--size 4x64"));
        assert!(e(SceneConfig::builder(64, 64).frames(0)).contains("--frames 0"));
        assert!(e(SceneConfig::builder(64, 64).ema_alpha(0.0)).contains("--ema-alpha 0"));
        assert!(e(SceneConfig::builder(64, 64).ema_alpha(f64::NAN)).contains("NaN"));
        assert!(e(SceneConfig::builder(64, 64).blur_sigma(-1.0)).contains("--blur-sigma -1"));
        assert!(e(SceneConfig::builder(64, 64).opacity(Opacity::Constant(1.5))).contains("1.5"));
        assert!(e(SceneConfig::builder(16, 16).importance(vec![0.5; 3])).contains("3 values"));
        assert!(SceneConfig::builder(9, 9).frames(1).build().is_ok());
        assert!(SceneConfig::builder(64, 64).ema_alpha(1.0).build().is_ok());
    }
}
