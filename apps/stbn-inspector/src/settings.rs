//! What the inspector remembers between runs (eframe storage): [`Stored`] holds the app's
//! [`Settings`] (recent files, open panels, the generator, the layout) and what the views own
//! (the slice's drawing, the scenes player's choices). Runtime state lives in
//! [`crate::Inspector`].

use std::path::PathBuf;

use serde::{Deserialize, Serialize};

use crate::generator::GeneratorSettings;
use crate::layout::Pane;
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
            layout: crate::layout::default_layout(),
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
