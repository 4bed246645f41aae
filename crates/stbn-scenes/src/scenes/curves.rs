//! Vector masks by curve inversion (supplement §4.5, fig. 15): one scalar STBN mask read as
//! positions along a Hilbert or a Morton curve becomes a 2-D vector mask in no time, against
//! the swap optimizer's vec2 mask of the same tile. Each is judged by FAST's half-space
//! metric and low-frequency ratios, shown by its channels' DFTs, and used as the ao scene's
//! integrand (one cosine-weighted direction per pixel per frame from its two values), beside
//! the noises asked for read at R2 offsets.

use std::time::Instant;

use serde::Serialize;
use stbn_analysis::{
    ScalarMask, TemporalParams, halfspace_low_frequency_ratios, halfspace_temporal_metric,
    plane_spectrum,
};
use stbn_core::curves::{Curve, invert};
use stbn_core::swap::{SampleSpace, SwapOptimizerBuilder};
use stbn_core::{Silent, VectorMask, VoidAndClusterBuilder};

use super::ao::{Ao, TWO_SCALARS};
use crate::image::{gray_to_rgb, hstack, vstack};
use crate::render::{Measured, Run, measure_each};
use crate::{
    Chart, Extras, NoiseKind, Picture, Reads, Rendering, Scene, SceneConfig, SceneError,
    SceneReport, Source,
};

/// Curve order of the inversion: a 256 × 256 grid of directions.
pub const CURVE_ORDER: u32 = 8;
/// Half-spaces averaged for the low-frequency ratios.
const HALF_SPACES: usize = 64;

/// Vector masks by Hilbert and Morton curve inversion against swap-optimized vec2 (§4.5
/// fig. 15).
pub struct Curves;

impl Scene for Curves {
    fn name(&self) -> &'static str {
        "curves"
    }

    fn description(&self) -> &'static str {
        "one STBN mask through Hilbert and Morton curves as vec2 against the swap optimizer's vec2 (vector tile, vector budget): half-space metric, DFTs, error in the ao integrand (§4.5 fig. 15)"
    }

    fn reads(&self) -> &'static [Reads] {
        &[TWO_SCALARS]
    }

    fn default_noises(&self) -> Vec<NoiseKind> {
        vec![NoiseKind::White, NoiseKind::Stbn]
    }

    fn rendering(&self, config: &SceneConfig) -> Rendering {
        Ao.rendering(config)
    }

    fn measure(&self, run: &Run<'_>) -> Result<Measured, SceneError> {
        let masks = vector_masks(run.config)?;
        let mut sources: Vec<Source> = run.sources.to_vec();
        for m in &masks {
            sources.push(Source::from_vectors(
                m.name.clone(),
                &to_unit(&m.mask)?,
                m.seconds,
            )?);
        }
        let all = Run {
            sources: &sources,
            ..*run
        };
        let noises = measure_each(&all)?.noises;
        Ok(Measured {
            noises,
            extras: extras(&masks)?,
        })
    }

    fn summary(&self, report: &SceneReport) -> Vec<String> {
        let Some(c) = report.section::<CurvesReport>() else {
            return Vec::new();
        };
        let f = |v: Option<f64>| v.map_or("-".into(), |v| format!("{v:.4}"));
        let mut lines = vec![format!(
            "vector masks {}x{}x{}: seconds | half-space temporal metric (FAST, last 32 of 64 frames) | half-space XY / Z LF:",
            c.tile[0], c.tile[1], c.tile[2]
        )];
        for e in &c.masks {
            lines.push(format!(
                "  {}: {:.3} s | {} | {} / {}",
                e.name,
                e.seconds,
                f(e.halfspace_temporal),
                f(e.halfspace_xy_low_frequency),
                f(e.halfspace_z_low_frequency)
            ));
        }
        lines
    }
}

/// One vector mask's scores.
#[derive(Debug, Clone, Serialize)]
pub struct CurveMask {
    /// `hilbert`, `morton` or `vec2`.
    pub name: String,
    /// Seconds it took (the curves include their scalar STBN mask).
    pub seconds: f64,
    /// FAST's temporal metric on half-space indicators (lower is better).
    pub halfspace_temporal: Option<f64>,
    /// XY low-frequency ratio of the half-space indicators (1 = white).
    pub halfspace_xy_low_frequency: Option<f64>,
    /// Z low-frequency ratio of the half-space indicators.
    pub halfspace_z_low_frequency: Option<f64>,
}

/// The curves scene's own results.
#[derive(Debug, Clone, Serialize)]
pub struct CurvesReport {
    /// Width, height and depth of the vector masks.
    pub tile: [usize; 3],
    /// Curve order of the inversion.
    pub curve_order: u32,
    /// Per mask.
    pub masks: Vec<CurveMask>,
}

/// A vector mask the scene made, values in [−1, 1]².
struct Made {
    name: String,
    mask: VectorMask,
    seconds: f64,
}

/// Hilbert and Morton inversions of one STBN mask, and the swap optimizer's vec2, at the
/// vector tile.
fn vector_masks(config: &SceneConfig) -> Result<Vec<Made>, SceneError> {
    let (w, h) = config.size;
    let dims = [
        config.vector_tile.min(w),
        config.vector_tile.min(h),
        config.depth,
    ];
    let start = Instant::now();
    let ranks = VoidAndClusterBuilder::new(&dims)
        .seed(config.seed)
        .build()?
        .generate(&mut Silent)?;
    let scalar = stbn_core::ScalarMask::from_ranks(&ranks);
    let stbn_seconds = start.elapsed().as_secs_f64();
    let mut out = Vec::new();
    for curve in [Curve::Hilbert, Curve::Morton] {
        let start = Instant::now();
        let mask = invert(&scalar, curve, CURVE_ORDER)?;
        out.push(Made {
            name: curve.name().into(),
            mask,
            seconds: stbn_seconds + start.elapsed().as_secs_f64(),
        });
    }
    let start = Instant::now();
    let swapped = config
        .stop_vectors(SwapOptimizerBuilder::new(&dims, SampleSpace::Uniform(2)).seed(config.seed))
        .build()?
        .optimize(&mut Silent)?;
    out.push(Made {
        name: "vec2".into(),
        mask: swapped.mask,
        seconds: start.elapsed().as_secs_f64(),
    });
    Ok(out)
}

/// [−1, 1]² to [0, 1]².
fn to_unit(mask: &VectorMask) -> Result<VectorMask, SceneError> {
    let v = mask.values().iter().map(|&c| (c * 0.5 + 0.5).clamp(0.0, 1.0));
    Ok(VectorMask::new(mask.dims(), 2, v.collect())?)
}

/// Half-space scores, the channels' DFTs and the metric's curves.
fn extras(masks: &[Made]) -> Result<Extras, SceneError> {
    let params = TemporalParams::default();
    let mut rows = Vec::new();
    let mut series = Vec::new();
    let mut scored = Vec::new();
    for m in masks {
        let curve = halfspace_temporal_metric(&m.mask, false, &params)?;
        let (xy, z) = halfspace_low_frequency_ratios(&m.mask, false, HALF_SPACES, 0);
        let d = m.mask.dims();
        let mut tiles = Vec::new();
        for c in 0..2 {
            let ch: ScalarMask = m.mask.channel(c);
            let xy_dft = plane_spectrum(&ch, [0, 1])?;
            tiles.push((d[0], d[1], gray_to_rgb(&xy_dft.image_u8())));
            let xz_dft = plane_spectrum(&ch, [0, 2])?;
            tiles.push((d[0], d[2], gray_to_rgb(&xz_dft.image_u8())));
        }
        rows.push(hstack(&tiles, 4));
        let x = (1..=curve.per_frame.len()).map(|k| k as f64).collect();
        series.push((m.name.clone(), x, curve.per_frame.clone()));
        scored.push(CurveMask {
            name: m.name.clone(),
            seconds: m.seconds,
            halfspace_temporal: Some(curve.score()),
            halfspace_xy_low_frequency: xy,
            halfspace_z_low_frequency: z,
        });
    }
    let (width, height, rgb) = vstack(&rows, 8);
    let d = masks[0].mask.dims();
    Ok(Extras::new(
        CurvesReport {
            tile: [d[0], d[1], d[2]],
            curve_order: CURVE_ORDER,
            masks: scored,
        },
        vec![Chart {
            name: "halfspace_temporal".into(),
            title: "FAST's temporal metric on half-space indicators (lower is better)".into(),
            x_label: "frames".into(),
            y_label: "spatial std of the blurred EMA".into(),
            log_x: false,
            log_y: true,
            series,
        }],
        vec![Picture {
            name: "vector_dfts".into(),
            width,
            height,
            rgb,
        }],
    ))
}
