//! What the inspector remembers between runs (eframe storage): recent files, open panels,
//! generator and view settings. Runtime state lives in [`crate::Inspector`].

use std::path::PathBuf;

use serde::{Deserialize, Serialize};

use crate::GenKind;
use crate::dashboard::Pane;
use crate::live::LiveView;

/// Persisted settings.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Settings {
    /// Most recently opened masks, newest first.
    pub recent: Vec<PathBuf>,
    /// Which panels are open.
    pub panels: Panels,
    /// The generation panel's fields.
    pub generator: GeneratorSettings,
    /// The dashboard's tiles and their arrangement.
    pub layout: egui_tiles::Tree<Pane>,
    /// Fit the slice to its tile (else `zoom`).
    pub fit: bool,
    /// Nearest-neighbour zoom of the slice view when not fitted.
    pub zoom: f32,
    /// What the live views analyse during a generation.
    pub live_view: LiveView,
    /// The scenes player's scene, noises and size.
    pub player: PlayerSettings,
    /// Show the slice 2×2 tiled (seams).
    pub tile: bool,
    /// Show the point set below the threshold instead of the values.
    pub show_points: bool,
    /// Threshold of the point set.
    pub threshold: f32,
    /// Output format for "Save".
    pub save_format: String,
    /// Output folder for "Save".
    pub save_dir: String,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            recent: Vec::new(),
            panels: Panels::default(),
            generator: GeneratorSettings::default(),
            layout: crate::dashboard::default_layout(),
            fit: true,
            zoom: 3.0,
            live_view: LiveView::Pattern,
            player: PlayerSettings::default(),
            tile: false,
            show_points: false,
            threshold: 0.1,
            save_format: "png8".into(),
            save_dir: "stbn-out".into(),
        }
    }
}

impl Settings {
    /// Puts `path` first in the recent list (at most 10).
    pub fn remember(&mut self, path: PathBuf) {
        self.recent.retain(|p| p != &path);
        self.recent.insert(0, path);
        self.recent.truncate(10);
    }
}

/// Which panels are shown (the tiles of the dashboard, and the generation side panel).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Panels {
    /// Generation panel (left).
    pub generate: bool,
    /// DFT magnitude images.
    pub dft: bool,
    /// Radial power spectrum and autocorrelation.
    pub spectrum: bool,
    /// Histogram.
    pub histogram: bool,
    /// RMSE against frames, MC and EMA, with baselines.
    pub convergence: bool,
}

impl Default for Panels {
    fn default() -> Self {
        Self {
            generate: true,
            dft: true,
            spectrum: true,
            histogram: true,
            convergence: true,
        }
    }
}

/// Fields of the generation panel.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct GeneratorSettings {
    /// What to generate.
    pub kind: GenKind,
    /// Axis sizes, e.g. `64x64x16`.
    pub size: String,
    /// Axis groups (STBN), empty for the default.
    pub groups: String,
    /// σ of every axis.
    pub sigma: f64,
    /// Seed.
    pub seed: u64,
    /// Initial pattern density (STBN).
    pub density: f64,
    /// Wall-time budget of the swap optimizer, seconds.
    pub time_budget: f64,
    /// Filter-adapted masks: the spatial filter, e.g. `gauss:1.3435`.
    pub filter_xy: String,
    /// Filter-adapted masks: the temporal filter, e.g. `ema:0.1`.
    pub filter_z: String,
    /// Filter-adapted masks: `product` or `separate:W`.
    pub combine: String,
}

impl Default for GeneratorSettings {
    fn default() -> Self {
        Self {
            kind: GenKind::Stbn,
            size: "64x64x16".into(),
            groups: String::new(),
            sigma: stbn_core::DEFAULT_SIGMA,
            seed: 0,
            density: stbn_core::DEFAULT_DENSITY,
            time_budget: 2.0,
            filter_xy: "gauss:1.3435".into(),
            filter_z: "ema:0.1".into(),
            combine: "product".into(),
        }
    }
}

/// The scenes player's choices.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct PlayerSettings {
    /// Scene name, as the command line names it.
    pub scene: String,
    /// The two noises compared.
    pub noises: [String; 2],
    /// Image width and height.
    pub size: usize,
}

impl Default for PlayerSettings {
    fn default() -> Self {
        Self {
            scene: "transparency".into(),
            noises: ["white".into(), "stbn".into()],
            size: 64,
        }
    }
}
