//! The stbn inspector: an eframe app that streams generation progress over a bounded
//! channel, and shows slices, DFT projections, spectra, autocorrelation, histograms and
//! convergence of a mask. Only the views that are open are computed, always off the UI
//! thread, and below the generator's priority ([`priority`]), so watching a generation
//! costs it little.
//!
//! [`Stored`] is what persists between runs; [`Inspector`] holds it apart from the runtime
//! state (the slots A and B, jobs, the running generation). Each tile is a view in
//! `views/` that owns its caches and settings, reads a read-only `ViewCtx` and returns
//! actions.

mod app;
pub mod budget;
mod ctx;
mod dashboard;
mod generation;
mod generator;
mod jobs;
mod layout;
mod live;
mod named;
mod panels;
pub mod plane;
pub mod priority;
mod scene_player;
mod settings;
mod slot;
mod vectors;
mod views;

pub use app::Inspector;
pub use app::queries::WatchReport;

use eframe::egui;

/// DejaVu Sans (shared with stbn-analysis's figures) as a fallback after egui's own fonts, for
/// the symbols labels use (σ, α, ×, →, …).
pub fn install_fonts(ctx: &egui::Context) {
    const DEJAVU: &[u8] = stbn_analysis::DEJAVU_SANS;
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
pub use generation::{AfterCancel, LiveStatus};
pub use generator::{GenKind, GeneratorSettings};
pub use layout::{Pane, default_layout, is_visible};
pub use live::{LIVE_CELLS, LiveView};
pub use settings::{Panels, SaveSettings, Settings, Stored};
pub use views::{PlayerSettings, SliceSettings, playable_scenes};
