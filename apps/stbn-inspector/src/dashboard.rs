//! The dashboard: every view as a tile (egui_tiles), all visible at once, rearranged by
//! dragging a tab; the layout is part of the persisted [`crate::Settings`].

use eframe::egui;
use egui_tiles::{SimplificationOptions, TileId, Tree, UiResponse};

use crate::ctx::{Action, ViewCtx};
use crate::layout::{Pane, default_layout, set_visible};
use crate::settings::Panels;
use crate::views::Views;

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
