//! The quality scores printed after generating and by `stbn compare`.

use stbn_analysis::{
    ScalarMask, TemporalParams, fast_temporal_metric, xy_low_frequency_ratio, z_low_frequency_ratio,
};

/// Scores of one mask.
pub struct Scores {
    pub xy: Option<f64>,
    pub z: Option<f64>,
    pub temporal: Option<f64>,
}

pub fn scores(mask: &ScalarMask) -> Scores {
    let temporal = (mask.dims().len() >= 3)
        .then(|| fast_temporal_metric(mask, &TemporalParams::default()).ok())
        .flatten()
        .map(|c| c.score());
    Scores {
        xy: xy_low_frequency_ratio(mask),
        z: z_low_frequency_ratio(mask),
        temporal,
    }
}

pub fn fmt(v: Option<f64>) -> String {
    v.map_or_else(|| "-".to_string(), |v| format!("{v:.4}"))
}

pub fn fmt_temporal(v: Option<f64>) -> String {
    v.map_or_else(|| "-".to_string(), |v| format!("{v:.5}"))
}
