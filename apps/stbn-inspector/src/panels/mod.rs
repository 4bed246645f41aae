//! One module per panel; each draws from and into [`crate::Inspector`].

pub mod convergence;
pub mod dft;
pub mod generate;
pub mod histogram;
pub mod menu;
pub mod open_dialog;
pub mod slice;
pub mod spectrum;

use eframe::egui;

/// A spinner with a caption, shown while a worker computes.
pub(crate) fn computing(ui: &mut egui::Ui, what: &str) {
    ui.horizontal(|ui| {
        ui.spinner();
        ui.label(format!("computing {what}…"));
    });
}
