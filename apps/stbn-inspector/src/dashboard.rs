//! The dashboard: every view as a tile (egui_tiles), all visible at once, rearranged by
//! dragging a tab; the layout is part of the persisted [`crate::Settings`].

use eframe::egui;
use egui_tiles::{SimplificationOptions, TileId, Tiles, Tree, UiResponse};
use serde::{Deserialize, Serialize};

use crate::Inspector;
use crate::panels;

/// A view of the dashboard.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Pane {
    /// The plane of the mask (or of the live generation).
    Slice,
    /// DFT magnitude images.
    Dft,
    /// Radial power spectrum and autocorrelation.
    Spectrum,
    /// Histogram.
    Histogram,
    /// RMSE against frames.
    Convergence,
    /// A vector mask as vectors: channel, directions, half-space scores.
    Vectors,
    /// The scenes player.
    Scenes,
}

impl Pane {
    /// Every pane.
    pub const ALL: [Pane; 7] = [
        Pane::Slice,
        Pane::Dft,
        Pane::Spectrum,
        Pane::Histogram,
        Pane::Convergence,
        Pane::Vectors,
        Pane::Scenes,
    ];

    /// Tab title.
    pub fn title(self) -> &'static str {
        match self {
            Pane::Slice => "Slice",
            Pane::Dft => "DFT magnitude",
            Pane::Spectrum => "Spectrum and autocorrelation",
            Pane::Histogram => "Histogram of values",
            Pane::Convergence => "Convergence (RMSE)",
            Pane::Vectors => "Vectors",
            Pane::Scenes => "Scenes player",
        }
    }
}

/// The default layout, for 1280×800 and up: the slice on the left half (the vectors view and
/// the scenes player tabs beside it); on the right the DFT planes above the spectrum, the histogram and
/// convergence side by side below.
pub fn default_layout() -> Tree<Pane> {
    let mut tiles = Tiles::default();
    let [
        slice,
        dft,
        spectrum,
        histogram,
        convergence,
        vectors,
        scenes,
    ] = Pane::ALL.map(|p| tiles.insert_pane(p));
    let left = tiles.insert_tab_tile(vec![slice, vectors, scenes]);
    let below = tiles.insert_horizontal_tile(vec![histogram, convergence]);
    let right = tiles.insert_vertical_tile(vec![dft, spectrum, below]);
    let root = tiles.insert_horizontal_tile(vec![left, right]);
    Tree::new(egui::Id::unique("stbn-dashboard"), root, tiles)
}

/// Shows or hides the tile of `pane`.
pub fn set_visible(tree: &mut Tree<Pane>, pane: Pane, visible: bool) {
    if let Some(id) = tree.tiles.find_pane(&pane)
        && tree.tiles.is_visible(id) != visible
    {
        tree.tiles.set_visible(id, visible);
    }
}

/// Whether the tile of `pane` is shown.
pub fn is_visible(tree: &Tree<Pane>, pane: Pane) -> bool {
    tree.tiles
        .find_pane(&pane)
        .is_some_and(|id| tree.tiles.is_visible(id))
}

/// Draws the tree with every pane drawing from the app.
pub fn show(app: &mut Inspector, ui: &mut egui::Ui) {
    let mut tree = std::mem::replace(
        &mut app.settings.layout,
        Tree::empty(egui::Id::unique("stbn-dashboard-taken")),
    );
    // A layout saved by an older version may lack a pane: start again from the default.
    if Pane::ALL.iter().any(|p| tree.tiles.find_pane(p).is_none()) {
        tree = default_layout();
    }
    let p = &app.settings.panels;
    for (pane, on) in [
        (Pane::Dft, p.dft),
        (Pane::Spectrum, p.spectrum),
        (Pane::Histogram, p.histogram),
        (Pane::Convergence, p.convergence),
    ] {
        set_visible(&mut tree, pane, on);
    }
    tree.ui(&mut Dash { app }, ui);
    app.settings.layout = tree;
}

struct Dash<'a> {
    app: &'a mut Inspector,
}

impl egui_tiles::Behavior<Pane> for Dash<'_> {
    fn pane_ui(&mut self, ui: &mut egui::Ui, _tile: TileId, pane: &mut Pane) -> UiResponse {
        egui::Frame::new()
            .inner_margin(4.0)
            .show(ui, |ui| match pane {
                Pane::Slice => panels::slice::ui(self.app, ui),
                Pane::Dft => panels::dft::ui(self.app, ui),
                Pane::Spectrum => panels::spectrum::ui(self.app, ui),
                Pane::Histogram => panels::histogram::ui(self.app, ui),
                Pane::Convergence => panels::convergence::ui(self.app, ui),
                Pane::Vectors => panels::vectors::ui(self.app, ui),
                Pane::Scenes => panels::scenes::ui(self.app, ui),
            });
        UiResponse::None
    }

    fn tab_title_for_pane(&mut self, pane: &Pane) -> egui::WidgetText {
        pane.title().into()
    }

    fn simplification_options(&self) -> SimplificationOptions {
        // Every pane keeps a tab: its handle for dragging.
        SimplificationOptions {
            all_panes_must_have_tabs: true,
            ..SimplificationOptions::default()
        }
    }
}
