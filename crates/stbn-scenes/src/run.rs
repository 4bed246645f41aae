//! Running a scene: the masks its noises need, its frames measured, and its report.

use crate::image::to_srgb8;
use crate::render::{Measured, Run};
use crate::{
    Noise, NoiseCache, Picture, Scene, SceneConfig, SceneError, SceneReport, Source, column_frames,
};

/// Runs `scene` with every noise: makes (or reuses) their masks, renders the frames, and
/// measures them.
pub fn run_scene(
    scene: &dyn Scene,
    config: &SceneConfig,
    noises: &[Noise],
    cache: &mut NoiseCache,
) -> Result<SceneReport, SceneError> {
    check_noises(scene, config, noises)?;
    let sources = noises
        .iter()
        .map(|n| cache.source(n, config))
        .collect::<Result<Vec<Source>, _>>()?;
    let frames = config.frames_or(scene.default_frames());
    let rendering = scene.rendering(config);
    let blur = config.blur();
    let run = Run {
        config,
        sources: &sources,
        rendering: &rendering,
        reads: scene.scalar_reads(),
        denoised: scene.denoised(),
        blur: &blur,
        frames,
    };
    let Measured { noises, extras } = scene.measure(&run)?;
    let mut extras = extras.and(scene.extras(&run, &noises)?);
    let truth = rendering.truth.clone();
    let (_, h, w) = truth.dim();
    extras.pictures.push(Picture {
        name: "truth".into(),
        width: w,
        height: h,
        rgb: to_srgb8(truth.view()),
    });
    Ok(SceneReport {
        scene: scene.name().into(),
        reads: scene
            .reads()
            .iter()
            .map(ToString::to_string)
            .collect::<Vec<_>>()
            .join("; "),
        size: [config.size.0, config.size.1],
        frames,
        depth: config.depth,
        ema_alpha: config.ema_alpha,
        blur_sigma: config.blur_sigma,
        seed: config.seed,
        first_frame: config.first_frame,
        columns: column_frames(frames),
        noises,
        extra: extras.section,
        charts: extras.charts,
        pictures: extras.pictures,
        truth,
    })
}

/// Whether every noise fits `scene` (checked again by [`run_scene`]): file masks must
/// animate, analyses of the mask itself need it at the image size, vector noises need a
/// scene reading two values per pixel.
pub fn check_noises(
    scene: &dyn Scene,
    config: &SceneConfig,
    noises: &[Noise],
) -> Result<(), SceneError> {
    noises.iter().try_for_each(|n| check_fits(scene, config, n))
}

/// File masks must animate (have frames); the analyses of the mask itself need it at the
/// image size.
fn check_fits(scene: &dyn Scene, config: &SceneConfig, noise: &Noise) -> Result<(), SceneError> {
    let (wants, _) = scene.scalars();
    let volume = scene.reads_volume();
    let gives = match noise {
        Noise::Kind(k) => k.values_per_pixel(),
        Noise::Mask { .. } => None,
    };
    if let Some(g) = gives
        && (g != wants || volume)
    {
        return Err(SceneError::Mismatch {
            name: noise.name(),
            scene: scene.name(),
            why: format!(
                "it gives {g} values per pixel and this scene reads {wants}{}; vector noises fit scenes reading 2 (ao)",
                if volume {
                    " and the whole scalar volume"
                } else {
                    ""
                }
            ),
        });
    }
    let Noise::Mask { name, mask } = noise else {
        return Ok(());
    };
    let dims = mask.dims();
    let mismatch = |why: String| SceneError::Mismatch {
        name: name.clone(),
        scene: scene.name(),
        why,
    };
    if dims.len() < 3 || mask.slices() < 2 {
        return Err(mismatch(format!(
            "it has shape {dims:?} and no frames; expected a W×H×Z mask with Z ≥ 2"
        )));
    }
    if volume && (dims[0], dims[1]) != config.size {
        return Err(mismatch(format!(
            "its slices are {}x{}; this scene analyzes the mask at the image size {}x{} (pass --size {}x{})",
            dims[0], dims[1], config.size.0, config.size.1, dims[0], dims[1]
        )));
    }
    Ok(())
}
