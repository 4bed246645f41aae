//! The scenes: what each reads, its renderer, and the run that measures every noise.

pub mod ao;
mod dither;
pub mod heitz_belcour;
pub mod points;
pub mod strobe;
mod transparency;
pub mod volume;

use ndarray::Axis;
use rayon::prelude::*;
use stbn_analysis::PlaneSpectrum;

use crate::extras::Extra;
use crate::image::{gray_to_rgb, hstack, to_srgb8};
use crate::render::render_frames;
use crate::{
    Noise, NoiseCache, NoiseKind, NoiseReport, Opacity, Picture, Reads, Renderer, SceneConfig,
    SceneError, SceneReport, Source, SpectrumProfile, column_frames,
};

use ao::Ao;
pub(crate) use dither::Quantize;
pub(crate) use points::Threshold;
pub(crate) use transparency::Transparency;
pub use volume::Volume;

/// The built-in scenes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum SceneName {
    /// Stochastic transparency (§3.1, figs 3–4).
    Transparency,
    /// RGB dithering to 1 bit per channel (§2.2 fig. 2, §3.2 fig. 5).
    Dither,
    /// G-buffer albedo at 2 bits per channel through a denoiser (§3.5 fig. 8).
    Albedo,
    /// Golden-ratio animation against STBN over time (§3.5 fig. 9, fig. 4's restart).
    GoldenStrobe,
    /// Stratified over time against STBN under MC (§4.3 fig. 12).
    Stratified,
    /// Thresholded point sets and sparse sampling (§4.4 figs 14, 16).
    Points,
    /// Ambient occlusion, one cosine-weighted direction per pixel per frame (§3.4 fig. 7).
    Ao,
    /// Volumetric single scattering, a jittered ray-march start per pixel (§3.3 fig. 6).
    Volume,
    /// Heitz & Belcour's seed sorting and retargeting on ao at 1 spp (appendix A, figs 17-18).
    HeitzBelcour,
}

impl SceneName {
    /// Every scene, in the order `all` runs them.
    pub const ALL: [SceneName; 9] = [
        SceneName::Transparency,
        SceneName::Dither,
        SceneName::Albedo,
        SceneName::GoldenStrobe,
        SceneName::Stratified,
        SceneName::Points,
        SceneName::Ao,
        SceneName::Volume,
        SceneName::HeitzBelcour,
    ];

    /// The name on the command line.
    pub fn name(self) -> &'static str {
        match self {
            SceneName::Transparency => "transparency",
            SceneName::Dither => "dither",
            SceneName::Albedo => "albedo",
            SceneName::GoldenStrobe => "golden-strobe",
            SceneName::Stratified => "stratified",
            SceneName::Points => "points",
            SceneName::Ao => "ao",
            SceneName::Volume => "volume",
            SceneName::HeitzBelcour => "heitz-belcour",
        }
    }

    /// One line on what it shows.
    pub fn description(self) -> &'static str {
        match self {
            SceneName::Transparency => {
                "stochastic transparency: keep the surface where value < α (0.9); truth the alpha blend (§3.1, figs 3-4)"
            }
            SceneName::Dither => {
                "a colour picture dithered to 1 bit per channel; truth the picture (§2.2 fig. 2, §3.2 fig. 5)"
            }
            SceneName::Albedo => {
                "G-buffer albedo dithered to 2 bits per channel, error after an EMA + 3x3 a-trous denoiser (§3.5 fig. 8)"
            }
            SceneName::GoldenStrobe => {
                "per-frame XY spectra and low-frequency ratios of golden-ratio noise vs STBN, and the EMA spike of a restart (§3.5 fig. 9, fig. 4)"
            }
            SceneName::Stratified => {
                "stratified-over-time noise vs STBN under MC on transparency with an α gradient (§4.3 fig. 12)"
            }
            SceneName::Points => {
                "thresholded masks t = 1/8, 1/16, 1/32 as point sets (XY, YZ spectra) and sparse sampling (§4.4 figs 14, 16)"
            }
            SceneName::Ao => {
                "ambient occlusion of spheres and boxes, one cosine-weighted direction per pixel per frame from two values; truth 1024 stratified (§3.4 fig. 7)"
            }
            SceneName::Volume => {
                "single scattering through a procedural cloud, 12 ray-march steps from a jittered start; truth the march over 256 stratified starts (§3.3 fig. 6)"
            }
            SceneName::HeitzBelcour => {
                "ao at 1 spp with white seeds permuted in 8x8 tiles toward a target (each noise's slice, or rings): sort and retarget (appendix A, figs 17-18)"
            }
        }
    }

    /// What it reads per pixel per frame.
    pub fn reads(self) -> Vec<Reads> {
        let one = Reads::Scalars {
            per_pixel: 1,
            spread: stbn_core::Spread::R2,
        };
        match self {
            SceneName::Dither | SceneName::Albedo => vec![Reads::Scalars {
                per_pixel: 3,
                spread: stbn_core::Spread::R2,
            }],
            SceneName::GoldenStrobe | SceneName::Points => vec![one, Reads::Volume],
            SceneName::Ao => vec![Reads::Scalars {
                per_pixel: 2,
                spread: stbn_core::Spread::R2,
            }],
            _ => vec![one],
        }
    }

    /// The noises it compares when none are named.
    pub fn default_noises(self) -> &'static [&'static str] {
        match self {
            SceneName::Transparency | SceneName::Dither => &[
                "white",
                "indep2d",
                "golden",
                "golden-mod",
                "ign",
                "bayer-offset",
                "stbn",
            ],
            SceneName::Albedo => &["white", "indep2d", "golden", "stbn"],
            SceneName::GoldenStrobe => &["golden", "golden-mod", "stbn"],
            SceneName::Stratified => &["white", "indep2d", "stratified", "stbn"],
            SceneName::Points => &["white", "indep2d", "golden", "stbn"],
            SceneName::Ao => &[
                "white",
                "indep2d",
                "golden",
                "stbn",
                "stbn-z",
                "hilbert",
                "hemisphere",
            ],
            SceneName::Volume => &["white", "indep2d", "golden", "ign", "stbn"],
            SceneName::HeitzBelcour => &["indep2d", "stbn"],
        }
    }

    /// The noises it compares when none are named, for `config`: ao's `hemisphere` becomes
    /// one vector mask per bake time.
    pub fn default_noise_kinds(self, config: &SceneConfig) -> Vec<NoiseKind> {
        self.default_noises()
            .iter()
            .flat_map(
                |n| match n.parse::<NoiseKind>().expect("built-in names parse") {
                    NoiseKind::Hemisphere(None) if self == SceneName::Ao => config
                        .bake_times
                        .iter()
                        .map(|t| NoiseKind::Hemisphere(Some(t.as_millis().max(1) as u64)))
                        .collect(),
                    k => vec![k],
                },
            )
            .collect()
    }

    /// Frames rendered when none are asked for.
    pub fn default_frames(self) -> usize {
        match self {
            SceneName::GoldenStrobe => 128,
            _ => 64,
        }
    }
}

/// The renderer behind a scene.
pub fn scene_renderer(scene: SceneName, config: &SceneConfig) -> Box<dyn Renderer> {
    let (w, h) = config.size;
    match scene {
        SceneName::Transparency => Box::new(Transparency::new(w, h, config.opacity)),
        SceneName::GoldenStrobe => Box::new(Transparency::new(w, h, Opacity::Constant(0.9))),
        SceneName::Stratified => Box::new(Transparency::new(w, h, Opacity::Gradient)),
        SceneName::Dither => Box::new(Quantize::dither(w, h)),
        SceneName::Albedo => Box::new(Quantize::albedo(w, h)),
        SceneName::Points => Box::new(Threshold::new(w, h, 1.0 / 8.0)),
        SceneName::Ao | SceneName::HeitzBelcour => Box::new(Ao::new(w, h)),
        SceneName::Volume => Box::new(Volume::new(w, h)),
    }
}

/// Runs `scene` with every noise: makes (or reuses) their masks, renders the frames, and
/// measures them.
pub fn run_scene(
    scene: SceneName,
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
    let renderer = scene_renderer(scene, config);
    let blur = config.blur();
    let (noise_reports, hb) = if scene == SceneName::HeitzBelcour {
        let entries = heitz_belcour::run(renderer.as_ref(), &sources, config, &blur, frames)?;
        let corr = entries
            .iter()
            .map(|e| crate::PairCorrelation {
                name: e.name.clone(),
                r: e.stylized_correlation,
            })
            .collect();
        let reports = entries
            .into_iter()
            .map(|e| noise_report(&e.name, e.mask_seconds, e.rendered))
            .collect();
        (reports, Some(corr))
    } else {
        let reports = sources
            .par_iter()
            .map(|s| {
                let r = render_frames(renderer.as_ref(), s, config, &blur, frames)?;
                Ok(noise_report(s.name(), s.mask_seconds(), r))
            })
            .collect::<Result<Vec<_>, SceneError>>()?;
        (reports, None)
    };
    let (extra, charts, mut pictures) = match scene {
        SceneName::GoldenStrobe => {
            let (r, c, p) = strobe::extras(&sources, &noise_reports, config, frames)?;
            (Some(Extra::Strobe(r)), c, p)
        }
        SceneName::Points => {
            let (r, c, p) = points::extras(&sources, config, frames)?;
            (Some(Extra::Points(r)), c, p)
        }
        SceneName::Ao => {
            let (r, c) = ao::extras(&sources, &noise_reports, config, frames);
            (Some(Extra::Ao(r)), c, Vec::new())
        }
        SceneName::HeitzBelcour => (
            Some(Extra::HeitzBelcour(crate::HeitzBelcourReport {
                tile: heitz_belcour::TILE,
                stylized_correlation: hb.unwrap_or_default(),
            })),
            Vec::new(),
            Vec::new(),
        ),
        _ => (None, Vec::new(), Vec::new()),
    };
    let truth = renderer.truth().clone();
    let (_, h, w) = truth.dim();
    pictures.push(Picture {
        name: "truth".into(),
        width: w,
        height: h,
        rgb: to_srgb8(truth.view()),
    });
    if scene == SceneName::Dither {
        pictures.extend(dither::blurred_comparison(&sources, config, &blur)?);
    }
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
        noises: noise_reports,
        extra,
        charts,
        pictures,
        truth,
    })
}

/// Whether every noise fits `scene` (checked again by [`run_scene`]): file masks must
/// animate, analyses of the mask itself need it at the image size, vector noises need a
/// scene reading two values per pixel.
pub fn check_noises(
    scene: SceneName,
    config: &SceneConfig,
    noises: &[Noise],
) -> Result<(), SceneError> {
    noises.iter().try_for_each(|n| check_fits(scene, config, n))
}

/// File masks must animate (have frames); the analyses of the mask itself need it at the
/// image size.
fn check_fits(scene: SceneName, config: &SceneConfig, noise: &Noise) -> Result<(), SceneError> {
    let wants = scene.reads().iter().find_map(|r| match r {
        Reads::Scalars { per_pixel, .. } => Some(*per_pixel),
        Reads::Volume => None,
    });
    let gives = match noise {
        Noise::Kind(k) => k.values_per_pixel(),
        Noise::Mask { .. } => None,
    };
    if let (Some(g), Some(w)) = (gives, wants)
        && (g != w || scene.reads().contains(&Reads::Volume))
    {
        return Err(SceneError::Mismatch {
            name: noise.name(),
            scene: scene.name(),
            why: format!(
                "it gives {g} values per pixel and this scene reads {w}{}; vector noises fit scenes reading 2 (ao)",
                if scene.reads().contains(&Reads::Volume) {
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
    if scene.reads().contains(&Reads::Volume) && (dims[0], dims[1]) != config.size {
        return Err(mismatch(format!(
            "its slices are {}x{}; this scene analyzes the mask at the image size {}x{} (pass --size {}x{})",
            dims[0], dims[1], config.size.0, config.size.1, dims[0], dims[1]
        )));
    }
    Ok(())
}

fn noise_report(name: &str, mask_seconds: f64, r: crate::render::Rendered<'_>) -> NoiseReport {
    let m = r.measure;
    let spectrum = m.spectrum();
    let profile = spectrum
        .as_ref()
        .map(PlaneSpectrum::radial)
        .unwrap_or_default();
    let strip = strip(name, &m.snapshots, spectrum.as_ref());
    NoiseReport {
        name: name.to_string(),
        mask_seconds,
        render_ms_per_frame: r.seconds_per_frame * 1e3,
        frame: m.frame,
        mc: m.mc,
        ema: m.ema_curve,
        denoised: m.denoised,
        error_spectrum: SpectrumProfile {
            frequency: profile.x,
            power: profile.y,
        },
        strip,
    }
}

/// The supplement's columns side by side, then the error's averaged DFT.
fn strip(name: &str, snapshots: &[crate::Image], spectrum: Option<&PlaneSpectrum>) -> Picture {
    let mut tiles: Vec<(usize, usize, Vec<u8>)> = snapshots
        .iter()
        .map(|img| {
            (
                img.len_of(Axis(2)),
                img.len_of(Axis(1)),
                to_srgb8(img.view()),
            )
        })
        .collect();
    if let Some(s) = spectrum {
        tiles.push((s.size[0], s.size[1], gray_to_rgb(&s.image_u8())));
    }
    let (width, height, rgb) = hstack(&tiles, 4);
    Picture {
        name: format!("{}_strip", file_stem(name)),
        width,
        height,
        rgb,
    }
}

/// A noise name as a file stem (letters, digits, '-' and '_').
pub fn file_stem(name: &str) -> String {
    name.chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect()
}
