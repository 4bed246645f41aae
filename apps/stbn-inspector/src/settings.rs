//! What the inspector remembers between runs (eframe storage): [`Stored`] holds the app's
//! [`Settings`] (recent files, open panels, the generator, the layout) and what the views own
//! (the slice's drawing, the scenes player's choices). Runtime state lives in
//! [`crate::Inspector`].

use std::path::PathBuf;

use serde::{Deserialize, Serialize};

use crate::GenKind;
use crate::dashboard::Pane;
use crate::live::LiveView;
use crate::views::{PlayerSettings, SliceSettings};

/// Everything that persists: the app's settings and the views' own.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(default)]
pub struct Stored {
    /// The app's settings.
    pub settings: Settings,
    /// How the slice tile draws.
    pub slice: SliceSettings,
    /// The scenes player's scene, noises and size.
    pub player: PlayerSettings,
}

/// Where and how "Save" writes.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct SaveSettings {
    /// Output format.
    pub format: stbn_io::Format,
    /// Output folder.
    pub dir: String,
}

impl Default for SaveSettings {
    fn default() -> Self {
        Self {
            format: stbn_io::Format::PNG8,
            dir: "stbn-out".into(),
        }
    }
}

/// The app's persisted settings.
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
    /// What the live views analyse during a generation.
    pub live_view: LiveView,
    /// Where and how "Save" writes.
    pub save: SaveSettings,
}

impl Default for Settings {
    fn default() -> Self {
        Self {
            recent: Vec::new(),
            panels: Panels::default(),
            generator: GeneratorSettings::default(),
            layout: crate::dashboard::default_layout(),
            live_view: LiveView::Pattern,
            save: SaveSettings::default(),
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
