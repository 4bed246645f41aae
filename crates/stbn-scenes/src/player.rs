//! Frame-by-frame playback of one scene with one noise, for viewers: each step renders the
//! next frame and updates the Monte Carlo mean and the EMA, with their RMSE against the
//! truth after every frame (the same accumulations [`crate::run_scene`] measures).

use ndarray::Array3;

use crate::render::fill_values;
use crate::{
    Image, Noise, NoiseCache, Reads, Rendering, Scene, SceneConfig, SceneError, Source,
    check_noises,
};

/// One scene and one noise, advanced a frame at a time.
pub struct Player {
    rendering: Rendering,
    reads: Reads,
    source: Source,
    first_frame: u64,
    alpha: f64,
    values: Array3<f32>,
    buf: Vec<f32>,
    frame: Image,
    sum: Array3<f64>,
    ema: Array3<f64>,
    frames: u64,
    /// RMSE of the Monte Carlo mean against the truth after each frame.
    pub mc_rmse: Vec<f64>,
    /// RMSE of the EMA against the truth after each frame.
    pub ema_rmse: Vec<f64>,
}

impl Player {
    /// A player of `scene` with `noise` (its mask made or taken from `cache`). Heitz and
    /// Belcour's scene sorts seeds over whole runs and has no frame-by-frame form.
    pub fn new(
        scene: &dyn Scene,
        config: &SceneConfig,
        noise: &Noise,
        cache: &mut NoiseCache,
    ) -> Result<Self, SceneError> {
        if !scene.frame_by_frame() {
            return Err(SceneError::Parameter {
                name: "scene",
                value: scene.name().into(),
                expected: "a scene rendered frame by frame".into(),
            });
        }
        check_noises(scene, config, std::slice::from_ref(noise))?;
        let source = cache.source(noise, config)?;
        let rendering = scene.rendering(config);
        let dim = rendering.truth.dim();
        let (per_pixel, _) = scene.scalars();
        Ok(Self {
            values: Array3::zeros((per_pixel, dim.1, dim.2)),
            rendering,
            reads: scene.scalar_reads(),
            source,
            first_frame: config.first_frame,
            alpha: config.ema_alpha,
            buf: Vec::new(),
            frame: Image::zeros(dim),
            sum: Array3::zeros(dim),
            ema: Array3::zeros(dim),
            frames: 0,
            mc_rmse: Vec::new(),
            ema_rmse: Vec::new(),
        })
    }

    /// Renders the next frame and updates the accumulations and the curves.
    pub fn step(&mut self) {
        let f = self.first_frame.wrapping_add(self.frames);
        fill_values(&self.source, self.reads, f, &mut self.values, &mut self.buf);
        self.rendering
            .renderer
            .render(self.values.view(), self.frame.view_mut());
        self.frames += 1;
        let a = self.alpha;
        let first = self.frames == 1;
        self.ema.zip_mut_with(&self.frame, |e, &x| {
            *e = if first {
                x as f64
            } else {
                *e + a * (x as f64 - *e)
            }
        });
        self.sum.zip_mut_with(&self.frame, |s, &x| *s += x as f64);
        let truth = &self.rendering.truth;
        let k = self.frames as f64;
        let rmse = |img: &Array3<f64>, scale: f64| {
            let n = truth.len() as f64;
            let se: f64 = img
                .iter()
                .zip(truth.iter())
                .map(|(&v, &t)| (v * scale - t as f64).powi(2))
                .sum();
            (se / n).sqrt()
        };
        self.mc_rmse.push(rmse(&self.sum, 1.0 / k));
        self.ema_rmse.push(rmse(&self.ema, 1.0));
    }

    /// Frames rendered so far.
    pub fn frames(&self) -> u64 {
        self.frames
    }

    /// The noise's name.
    pub fn name(&self) -> &str {
        self.source.name()
    }

    /// The last frame, axes (channel, y, x).
    pub fn frame(&self) -> &Image {
        &self.frame
    }

    /// The Monte Carlo mean of the frames so far.
    pub fn mean(&self) -> Image {
        let k = self.frames.max(1) as f64;
        self.sum.mapv(|s| (s / k) as f32)
    }

    /// The exponential moving average of the frames so far.
    pub fn ema(&self) -> Image {
        self.ema.mapv(|e| e as f32)
    }

    /// The converged image.
    pub fn truth(&self) -> &Image {
        &self.rendering.truth
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{NoiseKind, find_scene, run_scene};

    /// Stepping reproduces run_scene's Monte Carlo and EMA errors (raw RMSE), frame by frame.
    #[test]
    fn stepping_gives_run_scenes_curves() {
        let config = SceneConfig::builder(32, 32).frames(16).build().unwrap();
        let noise = Noise::Kind(NoiseKind::Stbn);
        let mut cache = NoiseCache::default();
        let transparency = find_scene("transparency").unwrap();
        let report = run_scene(
            transparency,
            &config,
            std::slice::from_ref(&noise),
            &mut cache,
        )
        .unwrap();
        let mut p = Player::new(transparency, &config, &noise, &mut cache).unwrap();
        for _ in 0..16 {
            p.step();
        }
        let want = &report.noises[0];
        for (k, (&ours, &theirs)) in p.mc_rmse.iter().zip(&want.mc.rmse).enumerate() {
            assert!(
                (ours - theirs).abs() <= 1e-6 * theirs.max(1e-3),
                "MC frame {k}"
            );
        }
        for (k, (&ours, &theirs)) in p.ema_rmse.iter().zip(&want.ema.rmse).enumerate() {
            assert!(
                (ours - theirs).abs() <= 1e-6 * theirs.max(1e-3),
                "EMA frame {k}"
            );
        }
        assert!(
            Player::new(
                find_scene("heitz-belcour").unwrap(),
                &config,
                &noise,
                &mut cache
            )
            .is_err()
        );
    }
}
