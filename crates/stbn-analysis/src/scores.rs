//! The summary scores of a scalar mask, one call for the CLI, the tests and the benchmarks:
//! FAST's temporal metric, blurred MC and EMA errors, low-frequency ratios.

use crate::{
    ConvergenceParams, MaskView, TemporalParams, ema, fast_temporal_metric, monte_carlo,
    xy_low_frequency_ratio, z_low_frequency_ratio,
};

/// Published scores of NVIDIA's 128×128×64 STBN mask (design notes §7).
pub mod nvidia {
    /// FAST's temporal metric.
    pub const TEMPORAL: f64 = 0.00510;
    /// XY low-frequency ratio.
    pub const XY: f64 = 0.0155;
    /// Z low-frequency ratio.
    pub const Z: f64 = 0.040;
    /// Blurred MC RMSE at t 0.5 after 4 frames.
    pub const MC_K4: f64 = 0.0212;
    /// Blurred MC RMSE at t 0.5 after 16 frames.
    pub const MC_K16: f64 = 0.0090;
}

/// EMA weight used by the summary score.
pub const EMA_ALPHA: f64 = 0.1;

/// Scores of one mask.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scores {
    /// XY low-frequency ratio (1 = white).
    pub xy: Option<f64>,
    /// Z low-frequency ratio (masks with a z axis of 8 or more).
    pub z: Option<f64>,
    /// FAST's temporal metric (masks with frames).
    pub temporal: Option<f64>,
    /// Blurred MC RMSE for threshold 0.5 after 4 and 16 frames.
    pub mc_k4: Option<f64>,
    /// Blurred MC RMSE for threshold 0.5 after 16 frames.
    pub mc_k16: Option<f64>,
    /// Blurred EMA (α 0.1) RMSE after 64 frames, mean over the five thresholds.
    pub ema_k64: Option<f64>,
}

/// Every summary score of `mask` (those its shape allows).
pub fn scores<'a>(mask: impl Into<MaskView<'a>>) -> Scores {
    let view = mask.into();
    let mask = &view;
    let animated = mask.dims().len() >= 3;
    let temporal = animated
        .then(|| fast_temporal_metric(mask, &TemporalParams::default()).ok())
        .flatten()
        .map(|c| c.score());
    let mc = animated
        .then(|| {
            monte_carlo(
                mask,
                &ConvergenceParams {
                    thresholds: vec![0.5],
                    frames: vec![4, 16],
                    ..ConvergenceParams::default()
                },
            )
            .ok()
        })
        .flatten();
    let ema64 = animated
        .then(|| {
            ema(
                mask,
                &ConvergenceParams {
                    frames: vec![64],
                    ..ConvergenceParams::default()
                },
                EMA_ALPHA,
            )
            .ok()
        })
        .flatten();
    Scores {
        xy: xy_low_frequency_ratio(mask),
        z: z_low_frequency_ratio(mask),
        temporal,
        mc_k4: mc.as_ref().map(|c| c.blurred[0][0]),
        mc_k16: mc.as_ref().map(|c| c.blurred[0][1]),
        ema_k64: ema64.map(|c| c.mean_blurred()[0]),
    }
}
