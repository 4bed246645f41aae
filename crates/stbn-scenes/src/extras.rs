//! The results only one scene reports (golden-strobe's per-frame spectra, points' point sets
//! and sparse coverage): plain serde data, so the report and the scenes both depend on this
//! module and not on each other.

use serde::Serialize;

/// One noise's behaviour over time.
#[derive(Debug, Clone, Serialize)]
pub struct StrobeNoise {
    /// The noise.
    pub name: String,
    /// XY low-frequency ratio of every frame (1 = white; lower is bluer).
    pub xy_low_frequency: Vec<f64>,
    /// The ratio at the shown frames.
    pub at_shown_frames: Vec<f64>,
    /// Smallest, largest and mean ratio over the frames.
    pub min: f64,
    /// Largest ratio.
    pub max: f64,
    /// Mean ratio.
    pub mean: f64,
    /// Frame count after which the noise repeats (its loop or restart; the mask depth for
    /// noises that never repeat).
    pub seam: usize,
    /// Peak blurred EMA error in the 2·8 frames after the seam ÷ the mean over the 8 frames
    /// before it (`None` when the run is too short): a restart shows as a spike above 1.
    pub ema_spike: Option<f64>,
}

/// The golden-strobe scene's own results.
#[derive(Debug, Clone, Serialize)]
pub struct StrobeReport {
    /// Frames shown in the figure.
    pub shown_frames: Vec<usize>,
    /// Per noise.
    pub noises: Vec<StrobeNoise>,
}

/// Point-set spectra of one noise.
#[derive(Debug, Clone, Serialize)]
pub struct PointSets {
    /// The noise.
    pub name: String,
    /// XY low-frequency ratio of `[mask < t]` per threshold (1 = white).
    pub xy_low_frequency: Vec<Option<f64>>,
    /// Z low-frequency ratio of `[mask < t]` per threshold.
    pub z_low_frequency: Vec<Option<f64>>,
}

/// Sparse sampling of one noise.
#[derive(Debug, Clone, Serialize)]
pub struct Sparse {
    /// The noise.
    pub name: String,
    /// Fraction of pixels sampled at least once after 1, 2, … frames.
    pub coverage: Vec<f64>,
    /// Pixels sampled in each frame.
    pub per_frame: Vec<u64>,
}

/// The points scene's own results.
#[derive(Debug, Clone, Serialize)]
pub struct PointsReport {
    /// Thresholds t of the point sets.
    pub thresholds: Vec<f64>,
    /// Spectra of the point sets, per noise.
    pub point_sets: Vec<PointSets>,
    /// Mean of the importance map.
    pub importance_mean: f64,
    /// Sparse sampling, per noise.
    pub sparse: Vec<Sparse>,
}

/// Scene-specific results.
#[derive(Debug, Clone, Serialize)]
#[serde(untagged)]
pub enum Extra {
    /// golden-strobe.
    Strobe(StrobeReport),
    /// points.
    Points(PointsReport),
    /// ao.
    Ao(AoReport),
    /// heitz-belcour.
    HeitzBelcour(HeitzBelcourReport),
}

/// The heitz-belcour scene's own results.
#[derive(Debug, Clone, Serialize)]
pub struct HeitzBelcourReport {
    /// Side of the tiles seeds are permuted within.
    pub tile: usize,
    /// Correlation of each entry's frame error with the stylized rings pattern, averaged over
    /// frames: high for `sort:stylized` (the target shows in the error), near 0 otherwise.
    pub stylized_correlation: Vec<PairCorrelation>,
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

/// One noise's pair correlation.
#[derive(Debug, Clone, Serialize)]
pub struct PairCorrelation {
    /// The noise.
    pub name: String,
    /// Pearson correlation over every pixel of the first frames.
    pub r: f64,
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
