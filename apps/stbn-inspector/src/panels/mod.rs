//! One module per panel; each draws from and into [`crate::Inspector`].

pub mod convergence;
pub mod dft;
pub mod generate;
pub mod histogram;
pub mod menu;
pub mod open_dialog;
pub mod scenes;
pub mod slice;
pub mod spectrum;
pub mod vectors;

use eframe::egui;

/// During a generation, what the live views show and a switch between the pattern and
/// the ranks so far.
pub(crate) fn live_caption(app: &mut crate::Inspector, ui: &mut egui::Ui, live: bool) {
    if !live {
        return;
    }
    use crate::live::LiveView;
    ui.horizontal_wrapped(|ui| {
        let (k, n) = app.live.ranked;
        ui.label(format!("live: {k} of {n} cells ranked"));
        ui.radio_value(
            &mut app.settings.live_view,
            LiveView::Pattern,
            "pattern so far",
        );
        ui.radio_value(&mut app.settings.live_view, LiveView::Ranks, "ranks so far");
    });
}

/// An x axis titled `label` whose tick labels show from 18 points apart (egui_plot's
/// default, 60, leaves a tile-sized plot with one label).
pub(crate) fn x_axis(label: &str) -> Vec<egui_plot::AxisHints<'static>> {
    vec![
        egui_plot::AxisHints::new_x()
            .label(label.to_string())
            .label_spacing(18.0..=30.0),
    ]
}

/// The scale that fits an image of `size` into `room`: whole steps from 2× up (sharp
/// cells), any factor below.
pub(crate) fn fit_scale(size: egui::Vec2, room: egui::Vec2) -> f32 {
    let s = (room.x / size.x).min(room.y / size.y);
    if s >= 2.0 { s.floor() } else { s.max(0.05) }
}

/// A spinner with a caption, shown while a worker computes.
pub(crate) fn computing(ui: &mut egui::Ui, what: &str) {
    ui.horizontal(|ui| {
        ui.spinner();
        ui.label(format!("computing {what}…"));
    });
}
