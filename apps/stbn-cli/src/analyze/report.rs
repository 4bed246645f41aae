//! The typed `report.json` of `stbn analyze`: one optional section per part, written only
//! for the parts asked for.

use std::collections::BTreeMap;

use serde::Serialize;
use stbn_analysis::{ConvergenceCurves, Profile};

/// The whole report.
#[derive(Debug, Default, Serialize)]
pub struct Report {
    pub mask: MaskInfo,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub scores: Option<ScoresPart>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub spectrum: Option<SpectrumPart>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub autocorrelation: Option<Curve>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub histogram: Option<HistogramPart>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub dft: Option<BTreeMap<String, String>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mc: Option<CurvesPart>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub ema: Option<CurvesPart>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub temporal: Option<TemporalPart>,
    /// Figure files written, in order.
    pub figures: Vec<String>,
    /// Seconds per part.
    pub seconds: BTreeMap<String, f64>,
}

/// What was read.
#[derive(Debug, Default, Serialize)]
pub struct MaskInfo {
    pub path: String,
    pub dims: Vec<usize>,
    #[serde(rename = "type")]
    pub sample_type: String,
}

#[derive(Debug, Serialize)]
pub struct ScoresPart {
    pub xy_low_frequency_ratio: Option<f64>,
    pub xy_low_frequency_ratio_per_slice: Option<Vec<f64>>,
    pub z_low_frequency_ratio: Option<f64>,
}

/// A profile with named axes (`frequency`/`power`, `distance`/`correlation`).
#[derive(Debug, Serialize)]
pub struct Curve(BTreeMap<&'static str, Vec<f64>>);

impl Curve {
    pub fn new(p: &Profile, x: &'static str, y: &'static str) -> Curve {
        Curve(BTreeMap::from([(x, p.x.clone()), (y, p.y.clone())]))
    }
}

#[derive(Debug, Serialize)]
pub struct SpectrumPart {
    #[serde(skip_serializing_if = "Option::is_none")]
    pub xy_radial: Option<Curve>,
    /// Spectrum along each axis after y (or x for 1-D masks), by axis name.
    pub axes: BTreeMap<String, Curve>,
}

#[derive(Debug, Serialize)]
pub struct HistogramPart {
    pub bins: usize,
    pub volume: Vec<u64>,
    pub volume_flat: bool,
    pub slices_flat: bool,
    pub volume_max_deviation: f64,
    pub slice_max_deviation: f64,
    pub permutation: Option<bool>,
}

#[derive(Debug, Serialize)]
pub struct CurvesPart {
    pub frames: Vec<usize>,
    pub thresholds: Vec<f64>,
    pub raw: Vec<Vec<f64>>,
    pub blurred: Vec<Vec<f64>>,
    pub mean_raw: Vec<f64>,
    pub mean_blurred: Vec<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub alpha: Option<f64>,
}

impl CurvesPart {
    pub fn new(c: &ConvergenceCurves, alpha: Option<f64>) -> CurvesPart {
        CurvesPart {
            frames: c.frames.clone(),
            thresholds: c.thresholds.clone(),
            raw: c.raw.clone(),
            blurred: c.blurred.clone(),
            mean_raw: c.mean_raw(),
            mean_blurred: c.mean_blurred(),
            alpha,
        }
    }
}

#[derive(Debug, Serialize)]
pub struct TemporalPart {
    pub per_frame: Vec<f64>,
    pub last32_mean: f64,
}
