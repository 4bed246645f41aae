//! The supplement's rendering experiments (§3, §4.3, §4.4): scenes that turn per-pixel
//! random values into images, and how their error converges over frames.
//!
//! Every scene implements [`Scene`] in its own file of [`scenes`], listed once in
//! [`SCENES`]. A scene declares what it reads ([`Reads`]: how many scalars per pixel per frame, and
//! whether they come from advancing z or from R2 offsets); [`NoiseCache`] makes only the
//! masks the requested scenes and noises need, each once per (kind, shape, seed);
//! [`run_scene`] renders the frames and measures, for every noise, the single frame, the
//! Monte Carlo mean and an EMA against the scene's truth (RMSE raw and after a toroidal
//! Gaussian blur, and the error's power spectrum). Images are `ndarray` arrays of linear
//! f32 values, axes (channel, y, x). No I/O and no GUI: callers write files.
//!
//! ```
//! use stbn_scenes::{Noise, NoiseCache, NoiseKind, SceneConfig, find_scene, run_scene};
//! let config = SceneConfig::builder(32, 32).frames(8).build()?;
//! let noises = [Noise::Kind(NoiseKind::White), Noise::Kind(NoiseKind::Stbn)];
//! let scene = find_scene("transparency")?;
//! let report = run_scene(scene, &config, &noises, &mut NoiseCache::default())?;
//! assert_eq!(report.noises[0].mc.rmse.len(), 8);
//! # Ok::<(), stbn_scenes::SceneError>(())
//! ```

mod config;
mod error;
mod extras;
mod geometry;
mod image;
mod measure;
mod noise;
mod player;
mod render;
mod report;
mod run;
mod scene;
pub mod scenes;
mod source;

pub use config::{Opacity, SceneConfig, SceneConfigBuilder};
pub use error::SceneError;
pub use extras::{Extras, PairCorrelation};
pub use geometry::{cosine_hemisphere, cosine_hemisphere_inverse};
pub use image::{Image, atrous3x3, to_srgb8};
pub use measure::{Columns, Curve, column_frames, log_log_slope};
pub use noise::{Noise, NoiseKind, Reads};
pub use player::Player;
pub use render::{
    Measured, Rendered, Renderer, Rendering, Run, file_stem, fill_values, measure_each,
    render_frames,
};
pub use report::{Chart, NoiseReport, Picture, SceneReport, Section, SectionData, SpectrumProfile};
pub use run::{check_noises, run_scene};
pub use scene::Scene;
pub use scenes::ao::{AoReport, BakePoint};
pub use scenes::golden_strobe::{StrobeNoise, StrobeReport};
pub use scenes::heitz_belcour::{HeitzBelcourReport, retarget, rings};
pub use scenes::points::{PointSets, PointsReport, Sparse, radial_importance};
pub use scenes::volume::Cloud;
pub use scenes::{SCENES, find_scene};
pub use source::{NoiseCache, Source};

/// The README's examples, compiled and run as doc tests.
#[doc = include_str!("../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctests;
