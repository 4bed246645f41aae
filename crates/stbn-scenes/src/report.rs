//! What a scene run reports: typed, serializable, with the figures' pixels kept aside.

use std::any::Any;
use std::fmt;
use std::sync::Arc;

use serde::{Serialize, Serializer};

use crate::{Columns, Curve, Image};

/// One noise through one scene.
#[derive(Debug, Clone, Serialize)]
pub struct NoiseReport {
    /// The noise's name.
    pub name: String,
    /// Seconds spent making its mask (0 when read from a file or computed per frame).
    pub mask_seconds: f64,
    /// Milliseconds a frame took to read its values and render.
    pub render_ms_per_frame: f64,
    /// Error of the single frame k.
    pub frame: Curve,
    /// Error of the Monte Carlo mean of frames 1..k.
    pub mc: Curve,
    /// Error of the EMA after k frames.
    pub ema: Curve,
    /// Error after the EMA + à-trous denoiser against the denoised truth, i.e. how far the
    /// denoised image is from converged (scenes that denoise).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub denoised: Option<Curve>,
    /// Radially averaged power spectrum of the single-frame error (normalized: white = 1),
    /// averaged over the first frames.
    pub error_spectrum: SpectrumProfile,
    /// The columns (frame 1, MC short, MC long, EMA) and the error's averaged DFT, as 8-bit
    /// RGB.
    #[serde(skip)]
    pub strip: Picture,
}

/// A radial profile.
#[derive(Debug, Clone, PartialEq, Default, Serialize)]
pub struct SpectrumProfile {
    /// Cycles per pixel.
    pub frequency: Vec<f64>,
    /// Mean normalized power in each ring.
    pub power: Vec<f64>,
}

/// A line chart's data, for callers that draw.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Chart {
    /// File stem.
    pub name: String,
    /// Caption.
    pub title: String,
    /// X axis label.
    pub x_label: String,
    /// Y axis label.
    pub y_label: String,
    /// Logarithmic x.
    pub log_x: bool,
    /// Logarithmic y.
    pub log_y: bool,
    /// (label, x, y) per curve.
    pub series: Vec<(String, Vec<f64>, Vec<f64>)>,
}

/// An 8-bit RGB figure.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Picture {
    /// File stem.
    pub name: String,
    /// Width in pixels.
    pub width: usize,
    /// Height in pixels.
    pub height: usize,
    /// `width × height × 3` bytes, rows top to bottom.
    pub rgb: Vec<u8>,
}

/// Everything one scene run measured.
#[derive(Debug, Clone, Serialize)]
pub struct SceneReport {
    /// The scene's name.
    pub scene: String,
    /// What it reads per pixel per frame.
    pub reads: String,
    /// Image width and height.
    pub size: [usize; 2],
    /// Frames rendered (curves have this many entries).
    pub frames: usize,
    /// Slices of the masks stbn made.
    pub depth: usize,
    /// EMA weight of the newest frame.
    pub ema_alpha: f64,
    /// σ of the blur before the blurred RMSE.
    pub blur_sigma: f64,
    /// Seed of every mask.
    pub seed: u64,
    /// Frame index of frame 1.
    pub first_frame: u64,
    /// Frame counts of the image columns.
    pub columns: Columns,
    /// One entry per noise, in the order asked.
    pub noises: Vec<NoiseReport>,
    /// Scene-specific measurements (per-frame spectra, point sets, sparse sampling).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub extra: Option<Section>,
    /// Scene-specific charts.
    pub charts: Vec<Chart>,
    /// Scene-specific figures, and the truth.
    #[serde(skip)]
    pub pictures: Vec<Picture>,
    /// The truth image.
    #[serde(skip)]
    pub truth: Image,
}

impl SceneReport {
    /// The report of the noise named `name`.
    pub fn noise(&self, name: &str) -> Option<&NoiseReport> {
        self.noises.iter().find(|n| n.name == name)
    }

    /// The scene's own section, if it is a `T` (e.g. [`crate::StrobeReport`]).
    pub fn section<T: Any>(&self) -> Option<&T> {
        self.extra.as_ref()?.get()
    }
}

/// Data a scene can put in its report: anything serializable, debuggable and shareable.
pub trait SectionData: erased_serde::Serialize + Any + fmt::Debug + Send + Sync {}

impl<T: Serialize + Any + fmt::Debug + Send + Sync> SectionData for T {}

/// A scene's own section of the report (report.json's `extra`): serializes as the scene's
/// type does, and [`Section::get`] reads it back as that type.
#[derive(Clone)]
pub struct Section(Arc<dyn SectionData>);

impl Section {
    /// A section holding `data`.
    pub fn new<T: SectionData>(data: T) -> Self {
        Self(Arc::new(data))
    }

    /// The data, if it is a `T`.
    pub fn get<T: Any>(&self) -> Option<&T> {
        let any: &dyn Any = &*self.0;
        any.downcast_ref()
    }
}

impl fmt::Debug for Section {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.0.fmt(f)
    }
}

impl Serialize for Section {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        erased_serde::serialize(&*self.0, s)
    }
}
