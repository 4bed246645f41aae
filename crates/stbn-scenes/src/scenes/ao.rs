//! Ambient occlusion (supplement §3.4, fig. 7): spheres and boxes on a ground plane, a
//! G-buffer of positions and normals traced once, and per pixel per frame one cosine-weighted
//! direction from two values in [0, 1)²; the pixel is 0 if that ray hits something within the
//! AO radius, else 1. Truth: 32×32 stratified directions per pixel.

use ndarray::{Array3, ArrayView3, ArrayViewMut3};
use rayon::prelude::*;
use serde::Serialize;

use crate::geometry::{
    Solid, V3, add, camera_ray, cosine_hemisphere, occluded, scale, tangent_frame, trace, world,
};
use crate::render::Run;
use crate::{
    Chart, Extras, Image, NoiseKind, NoiseReport, PairCorrelation, Reads, Renderer, Rendering,
    Scene, SceneConfig, SceneError, Source,
};

/// Distance within which a hit occludes.
pub const AO_RADIUS: f32 = 0.8;
/// Stratified directions per pixel of the truth, per axis.
pub const TRUTH_STRATA: usize = 32;

/// A visible surface point: position lifted off the surface, and its frame (normal last).
#[derive(Debug, Clone, Copy)]
struct Surface {
    p: V3,
    frame: [V3; 3],
}

/// Two scalars per pixel per frame at R2 offsets: a direction's (u1, u2).
pub(crate) const TWO_SCALARS: Reads = Reads::Scalars {
    per_pixel: 2,
    spread: stbn_core::Spread::R2,
};

/// Ambient occlusion, one cosine-weighted direction per pixel per frame (§3.4 fig. 7).
pub struct Ao;

impl Scene for Ao {
    fn name(&self) -> &'static str {
        "ao"
    }

    fn description(&self) -> &'static str {
        "ambient occlusion of spheres and boxes, one cosine-weighted direction per pixel per frame from two values; truth 1024 stratified (§3.4 fig. 7)"
    }

    fn reads(&self) -> &'static [Reads] {
        &[TWO_SCALARS]
    }

    fn default_noises(&self) -> Vec<NoiseKind> {
        let vectors = [
            NoiseKind::StbnAdvanceZ,
            NoiseKind::Hilbert,
            NoiseKind::Hemisphere(None),
        ];
        [&NoiseKind::BASIC[..], &vectors].concat()
    }

    fn rendering(&self, config: &SceneConfig) -> Rendering {
        let (w, h) = config.size;
        let ao = Occlusion::new(w, h);
        Rendering::new(ao.truth(w, h), ao)
    }

    fn extras(&self, run: &Run<'_>, noises: &[NoiseReport]) -> Result<Extras, SceneError> {
        Ok(extras(run, noises))
    }
}

/// The ao scene's own results.
#[derive(Debug, Clone, Serialize)]
pub struct AoReport {
    /// Correlation of the two values each pixel gets in a frame, per noise (near 0 for R2
    /// offsets of a blue-noise mask; the lag-one correlation along time for advance-z).
    pub pair_correlation: Vec<PairCorrelation>,
    /// Render error against the seconds the noise's mask took (the bake-time trade-off).
    pub bake: Vec<BakePoint>,
}

/// One noise's error for its mask time.
#[derive(Debug, Clone, Serialize)]
pub struct BakePoint {
    /// The noise.
    pub name: String,
    /// Seconds its mask took.
    pub mask_seconds: f64,
    /// Blurred RMSE of the MC mean of 16 frames.
    pub mc16_blurred: f64,
    /// Blurred RMSE of the EMA after every frame.
    pub ema_blurred: f64,
}

/// The AO renderer.
pub(crate) struct Occlusion {
    solids: Vec<Solid>,
    /// Row by row; `None` where the camera sees the sky (AO 1, no noise).
    gbuffer: Vec<Option<Surface>>,
}

impl Occlusion {
    /// The scene's G-buffer at `w`×`h`.
    pub fn new(w: usize, h: usize) -> Self {
        let solids = world();
        let gbuffer: Vec<Option<Surface>> = (0..w * h)
            .into_par_iter()
            .map(|i| {
                let (o, d) = camera_ray(i % w, i / w, w, h);
                let (t, n) = trace(&solids, o, d, 100.0)?;
                let (tx, ty) = tangent_frame(n);
                Some(Surface {
                    p: add(add(o, scale(d, t)), scale(n, 1e-3)),
                    frame: [tx, ty, n],
                })
            })
            .collect();
        Occlusion { solids, gbuffer }
    }

    /// The AO of every pixel over `TRUTH_STRATA`² stratified directions.
    pub fn truth(&self, w: usize, h: usize) -> Image {
        let n = TRUTH_STRATA;
        let truth: Vec<f32> = (0..w * h)
            .into_par_iter()
            .map(|i| {
                let Some(s) = self.gbuffer[i] else { return 1.0 };
                let mut sum = 0.0f64;
                for a in 0..n {
                    for b in 0..n {
                        let (u1, u2) = ((a as f32 + 0.5) / n as f32, (b as f32 + 0.5) / n as f32);
                        sum += f64::from(self.visibility(&s, u1, u2));
                    }
                }
                (sum / (n * n) as f64) as f32
            })
            .collect();
        Array3::from_shape_vec((1, h, w), truth).expect("one value per pixel")
    }

    /// 1 if the cosine direction of (u1, u2) escapes, 0 if it hits within the radius.
    fn visibility(&self, s: &Surface, u1: f32, u2: f32) -> f32 {
        let l = cosine_hemisphere(u1, u2);
        let [t, b, n] = s.frame;
        let d = add(add(scale(t, l[0]), scale(b, l[1])), scale(n, l[2]));
        if occluded(&self.solids, s.p, d, AO_RADIUS) {
            0.0
        } else {
            1.0
        }
    }
}

impl Renderer for Occlusion {
    fn render(&self, values: ArrayView3<f32>, mut out: ArrayViewMut3<f32>) {
        let (_, h, w) = values.dim();
        for y in 0..h {
            for x in 0..w {
                out[[0, y, x]] = match &self.gbuffer[y * w + x] {
                    None => 1.0,
                    Some(s) => self.visibility(s, values[[0, y, x]], values[[1, y, x]]),
                };
            }
        }
    }
}

/// Pearson correlation of the two values each pixel gets, over `frames` frames.
pub(crate) fn pair_correlation(
    source: &Source,
    reads: Reads,
    first: u64,
    frames: usize,
    (w, h): (usize, usize),
) -> f64 {
    let mut values = Array3::<f32>::zeros((2, h, w));
    let mut buf = Vec::new();
    let (mut sa, mut sb, mut saa, mut sbb, mut sab, mut n) = (0f64, 0f64, 0f64, 0f64, 0f64, 0f64);
    for k in 0..frames as u64 {
        crate::render::fill_values(source, reads, first.wrapping_add(k), &mut values, &mut buf);
        for (a, b) in values
            .index_axis(ndarray::Axis(0), 0)
            .iter()
            .zip(values.index_axis(ndarray::Axis(0), 1).iter())
        {
            let (a, b) = (f64::from(*a), f64::from(*b));
            sa += a;
            sb += b;
            saa += a * a;
            sbb += b * b;
            sab += a * b;
            n += 1.0;
        }
    }
    let cov = sab / n - sa / n * sb / n;
    let va = saa / n - (sa / n).powi(2);
    let vb = sbb / n - (sb / n).powi(2);
    cov / (va * vb).sqrt()
}

/// Frames over which the pair correlation is measured.
const CORRELATION_FRAMES: usize = 16;

/// The pair correlations and the error-against-bake-time charts.
fn extras(run: &Run<'_>, reports: &[NoiseReport]) -> Extras {
    let (config, frames) = (run.config, run.frames);
    let pair_correlation = run
        .sources
        .iter()
        .map(|s| PairCorrelation {
            name: s.name().to_string(),
            r: pair_correlation(
                s,
                TWO_SCALARS,
                config.first_frame,
                CORRELATION_FRAMES.min(frames),
                config.size,
            ),
        })
        .collect();
    let k16 = 16.min(frames);
    let bake: Vec<BakePoint> = reports
        .iter()
        .map(|r| BakePoint {
            name: r.name.clone(),
            mask_seconds: r.mask_seconds,
            mc16_blurred: r.mc.at(k16).1,
            ema_blurred: r.ema.at(frames).1,
        })
        .collect();
    let chart = |name: &str, what: &str, pick: fn(&BakePoint) -> f64| {
        let (vec, other): (Vec<&BakePoint>, Vec<&BakePoint>) =
            bake.iter().partition(|b| b.name.starts_with("hemisphere"));
        let mut vec = vec;
        vec.sort_by(|a, b| a.mask_seconds.total_cmp(&b.mask_seconds));
        // Masks made in no measurable time sit at 1 ms on the log axis.
        let x = |b: &BakePoint| b.mask_seconds.max(1e-3);
        let mut series = vec![(
            "hemisphere vector masks (swap optimizer)".to_string(),
            vec.iter().map(|b| x(b)).collect(),
            vec.iter().map(|b| pick(b)).collect(),
        )];
        series.extend(
            other
                .iter()
                .map(|b| (b.name.clone(), vec![x(b)], vec![pick(b)])),
        );
        Chart {
            name: name.into(),
            title: format!("AO: {what} against mask seconds"),
            x_label: "seconds to make the mask (log)".into(),
            y_label: "blurred RMSE".into(),
            log_x: true,
            log_y: true,
            series,
        }
    };
    let charts = vec![
        chart("bake_mc16", &format!("MC {k16}"), |b| b.mc16_blurred),
        chart("bake_ema", &format!("EMA {frames}"), |b| b.ema_blurred),
    ];
    Extras::new(
        AoReport {
            pair_correlation,
            bake,
        },
        charts,
        Vec::new(),
    )
}
