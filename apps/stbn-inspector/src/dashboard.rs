//! The dashboard: every view as a tile (egui_tiles), all visible at once, rearranged by
//! dragging a tab; the layout is part of the persisted [`crate::Settings`].

use eframe::egui;
use egui_tiles::{SimplificationOptions, TileId, Tiles, Tree, UiResponse};
use serde::{Deserialize, Serialize};

use crate::ctx::{Action, ViewCtx};
use crate::settings::Panels;
use crate::views::Views;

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
/// the scenes player tabs beside it); on the right the DFT planes above the spectrum, the
/// histogram and convergence side by side below.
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

/// Draws the tree, every pane by its view; returns what the views ask for.
pub fn show(
    layout: &mut Tree<Pane>,
    panels: &Panels,
    views: &mut Views,
    ctx: &ViewCtx,
    ui: &mut egui::Ui,
) -> Vec<Action> {
    // A layout saved by an older version may lack a pane: start again from the default.
    if Pane::ALL
        .iter()
        .any(|p| layout.tiles.find_pane(p).is_none())
    {
        *layout = default_layout();
    }
    for (pane, on) in [
        (Pane::Dft, panels.dft),
        (Pane::Spectrum, panels.spectrum),
        (Pane::Histogram, panels.histogram),
        (Pane::Convergence, panels.convergence),
    ] {
        set_visible(layout, pane, on);
    }
    let mut dash = Dash {
        views,
        ctx,
        actions: Vec::new(),
    };
    layout.ui(&mut dash, ui);
    dash.actions
}

struct Dash<'a, 'c> {
    views: &'a mut Views,
    ctx: &'a ViewCtx<'c>,
    actions: Vec<Action>,
}

impl egui_tiles::Behavior<Pane> for Dash<'_, '_> {
    fn pane_ui(&mut self, ui: &mut egui::Ui, _tile: TileId, pane: &mut Pane) -> UiResponse {
        let (v, ctx) = (&mut *self.views, self.ctx);
        let actions = egui::Frame::new()
            .inner_margin(4.0)
            .show(ui, |ui| match pane {
                Pane::Slice => v.slice.ui(ctx, ui),
                Pane::Dft => v.dft.ui(ctx, ui),
                Pane::Spectrum => v.spectrum.ui(ctx, ui),
                Pane::Histogram => v.histogram.ui(ctx, ui),
                Pane::Convergence => v.convergence.ui(ctx, ui),
                Pane::Vectors => v.vectors.ui(ctx, ui),
                Pane::Scenes => v.scenes.ui(ctx, ui),
            })
            .inner;
        self.actions.extend(actions);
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
