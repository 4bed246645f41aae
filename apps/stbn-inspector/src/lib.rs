//! The stbn inspector: an eframe app that streams generation progress over a bounded
//! channel, and shows slices, DFT projections, spectra, autocorrelation, histograms and
//! convergence of a mask. Only the views that are open are computed, always off the UI thread.
//!
//! [`Settings`] is what persists between runs; [`Inspector`] holds it apart from the runtime
//! state (the mask, jobs, the running generation).

mod app;
mod dashboard;
mod generation;
mod jobs;
mod live;
mod panels;
mod scene_player;
mod settings;
mod vectors;
pub mod view;

pub use app::Inspector;

use eframe::egui;

/// DejaVu Sans (shared with stbn-analysis's figures) as a fallback after egui's own fonts, for
/// the symbols labels use (σ, α, ×, →, …).
pub fn install_fonts(ctx: &egui::Context) {
    const DEJAVU: &[u8] = include_bytes!("../../../crates/stbn-analysis/assets/DejaVuSans.ttf");
    let mut fonts = egui::FontDefinitions::default();
    fonts.font_data.insert(
        "dejavu".into(),
        std::sync::Arc::new(egui::FontData::from_static(DEJAVU)),
    );
    for family in [egui::FontFamily::Proportional, egui::FontFamily::Monospace] {
        fonts
            .families
            .entry(family)
            .or_default()
            .push("dejavu".into());
    }
    ctx.set_fonts(fonts);
}
pub use dashboard::{Pane, default_layout, is_visible};
pub use generation::{GenKind, LiveStatus};
pub use live::{LIVE_EVERY, LiveView};
pub use settings::{GeneratorSettings, Panels, PlayerSettings, Settings};
