//! Rendering a scene's frames from a noise source, measuring them, and each noise's report.

use std::time::Instant;

use ndarray::{Array3, ArrayView3, ArrayViewMut3, Axis};
use rayon::prelude::*;
use stbn_analysis::{GaussianBlur, PlaneSpectrum};
use stbn_core::Spread;
use stbn_core::sampling::r2_offsets;

use crate::extras::Extras;
use crate::image::{gray_to_rgb, hstack, to_srgb8};
use crate::measure::Measure;
use crate::{Image, NoiseReport, Picture, Reads, SceneConfig, SceneError, Source, SpectrumProfile};

/// Draws a scene's frame from per-pixel values.
pub trait Renderer: Sync {
    /// One frame from `values`, axes (value, y, x), into `out` (the truth's shape).
    fn render(&self, values: ArrayView3<f32>, out: ArrayViewMut3<f32>);
}

/// A scene set up at one image size: the image its frames converge to, and its renderer.
pub struct Rendering {
    /// The converged image, axes (channel, y, x).
    pub truth: Image,
    /// Draws a frame.
    pub renderer: Box<dyn Renderer>,
}

impl Rendering {
    /// `renderer`, whose frames converge to `truth`.
    pub fn new(truth: Image, renderer: impl Renderer + 'static) -> Self {
        Self {
            truth,
            renderer: Box::new(renderer),
        }
    }
}

/// One scene's run, as its hooks see it.
pub struct Run<'a> {
    /// The settings.
    pub config: &'a SceneConfig,
    /// The noises' sources, in the order asked.
    pub sources: &'a [Source],
    /// The truth and the renderer.
    pub rendering: &'a Rendering,
    /// The scalars a frame reads per pixel.
    pub reads: Reads,
    /// Whether errors are also measured after the denoiser.
    pub denoised: bool,
    /// The blur before the blurred RMSE.
    pub blur: &'a GaussianBlur,
    /// Frames rendered.
    pub frames: usize,
}

/// What a scene measured: one report per noise, and its own additions.
#[derive(Debug, Default)]
pub struct Measured {
    /// One report per entry, in order.
    pub noises: Vec<NoiseReport>,
    /// The scene's own section, charts and pictures found while measuring.
    pub extras: Extras,
}

/// Every source through the scene's renderer, in parallel, measured.
pub fn measure_each(run: &Run<'_>) -> Result<Measured, SceneError> {
    let noises = run
        .sources
        .par_iter()
        .map(|s| {
            let r = render_frames(run, s)?;
            Ok(noise_report(s.name(), s.mask_seconds(), r))
        })
        .collect::<Result<Vec<_>, SceneError>>()?;
    Ok(Measured {
        noises,
        extras: Extras::default(),
    })
}

/// A noise's frames through a scene, measured.
pub struct Rendered<'a> {
    /// The measurements.
    pub(crate) measure: Measure<'a>,
    /// Seconds a frame took to read its values and render.
    pub seconds_per_frame: f64,
}

/// Fills `values` (axes value, y, x) for frame index `frame` as `reads` says, tiling the
/// source over the image: what a scene's renderer reads in that frame.
pub fn fill_values(
    source: &Source,
    reads: Reads,
    frame: u64,
    values: &mut Array3<f32>,
    buf: &mut Vec<f32>,
) {
    let Reads::Scalars { per_pixel, spread } = reads else {
        unreachable!("renderers read scalars")
    };
    let (tw, th) = source.tile();
    let (_, h, w) = values.dim();
    if let Some(pairs) = source.pairs(frame) {
        // Vector sources give their own values; scenes reading them ask for two (checked).
        for i in 0..per_pixel.min(2) {
            for y in 0..h {
                let row = &pairs[((y % th) * tw) * 2..][..tw * 2];
                for x in 0..w {
                    values[[i, y, x]] = row[(x % tw) * 2 + i];
                }
            }
        }
        return;
    }
    let spread = source.spread().unwrap_or(spread);
    let offsets = match spread {
        Spread::R2 => r2_offsets(per_pixel, tw, th),
        Spread::AdvanceZ => vec![(0, 0); per_pixel],
    };
    for (i, &(ox, oy)) in offsets.iter().enumerate() {
        let f = match spread {
            Spread::R2 => frame,
            Spread::AdvanceZ => frame.wrapping_mul(per_pixel as u64).wrapping_add(i as u64),
        };
        let slice = source.slice(f, buf);
        for y in 0..h {
            let row = &slice[((y + oy) % th) * tw..][..tw];
            for x in 0..w {
                values[[i, y, x]] = row[(x + ox) % tw];
            }
        }
    }
}

/// Renders the run's frames with `source` and measures each.
pub fn render_frames<'a>(run: &Run<'a>, source: &Source) -> Result<Rendered<'a>, SceneError> {
    let truth = &run.rendering.truth;
    let (_, h, w) = truth.dim();
    let Reads::Scalars { per_pixel, .. } = run.reads else {
        unreachable!("renderers read scalars")
    };
    let mut measure = Measure::new(
        truth.view(),
        run.blur,
        run.config.ema_alpha,
        run.denoised,
        run.frames,
    );
    let mut values = Array3::<f32>::zeros((per_pixel, h, w));
    let mut out = Array3::<f32>::zeros(truth.dim());
    let mut buf = Vec::new();
    let mut render_secs = 0.0;
    for k in 0..run.frames as u64 {
        let start = Instant::now();
        fill_values(
            source,
            run.reads,
            run.config.first_frame.wrapping_add(k),
            &mut values,
            &mut buf,
        );
        run.rendering.renderer.render(values.view(), out.view_mut());
        render_secs += start.elapsed().as_secs_f64();
        measure.push(out.view())?;
    }
    Ok(Rendered {
        measure,
        seconds_per_frame: render_secs / run.frames.max(1) as f64,
    })
}

/// One entry's report from its measured frames.
pub(crate) fn noise_report(name: &str, mask_seconds: f64, r: Rendered<'_>) -> NoiseReport {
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
fn strip(name: &str, snapshots: &[Image], spectrum: Option<&PlaneSpectrum>) -> Picture {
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

/// A view of one value plane, for renderers.
pub(crate) fn plane<'a>(values: &'a ArrayView3<'_, f32>, i: usize) -> ndarray::ArrayView2<'a, f32> {
    values.index_axis(ndarray::Axis(0), i)
}
