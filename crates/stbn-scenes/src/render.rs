//! Rendering a scene's frames from a noise source and measuring them.

use std::time::Instant;

use ndarray::{Array3, ArrayView3, ArrayViewMut3};
use stbn_core::Spread;
use stbn_core::sampling::r2_offsets;

use crate::measure::Measure;
use crate::{Image, Reads, SceneConfig, SceneError, Source};

/// A scene that turns per-pixel values into an image.
pub trait Renderer: Sync {
    /// What it reads per pixel per frame (always [`Reads::Scalars`]).
    fn reads(&self) -> Reads;
    /// The converged image, axes (channel, y, x).
    fn truth(&self) -> &Image;
    /// One frame from `values`, axes (value, y, x), into `out` (the truth's shape).
    fn render(&self, values: ArrayView3<f32>, out: ArrayViewMut3<f32>);
    /// Whether its error is also measured after the EMA + à-trous denoiser.
    fn denoised(&self) -> bool {
        false
    }
}

/// A noise's frames through a scene, measured.
pub struct Rendered<'a> {
    /// The measurements.
    pub(crate) measure: Measure<'a>,
    /// Seconds a frame took to read its values and render.
    pub seconds_per_frame: f64,
}

/// Fills `values` (axes value, y, x) for frame index `frame` as `reads` says, tiling the
/// source over the image.
pub(crate) fn fill_values(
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

/// Renders `frames` frames of `renderer` with `source` and measures each.
pub fn render_frames<'a>(
    renderer: &'a dyn Renderer,
    source: &Source,
    config: &'a SceneConfig,
    blur: &'a stbn_analysis::GaussianBlur,
    frames: usize,
) -> Result<Rendered<'a>, SceneError> {
    let truth = renderer.truth();
    let (_, h, w) = truth.dim();
    let Reads::Scalars { per_pixel, .. } = renderer.reads() else {
        unreachable!("renderers read scalars")
    };
    let mut measure = Measure::new(
        truth.view(),
        blur,
        config.ema_alpha,
        renderer.denoised(),
        frames,
    );
    let mut values = Array3::<f32>::zeros((per_pixel, h, w));
    let mut out = Array3::<f32>::zeros(truth.dim());
    let mut buf = Vec::new();
    let mut render_secs = 0.0;
    for k in 0..frames as u64 {
        let start = Instant::now();
        fill_values(
            source,
            renderer.reads(),
            config.first_frame.wrapping_add(k),
            &mut values,
            &mut buf,
        );
        renderer.render(values.view(), out.view_mut());
        render_secs += start.elapsed().as_secs_f64();
        measure.push(out.view())?;
    }
    Ok(Rendered {
        measure,
        seconds_per_frame: render_secs / frames as f64,
    })
}

/// A view of one value plane, for renderers.
pub(crate) fn plane<'a>(values: &'a ArrayView3<'_, f32>, i: usize) -> ndarray::ArrayView2<'a, f32> {
    values.index_axis(ndarray::Axis(0), i)
}
