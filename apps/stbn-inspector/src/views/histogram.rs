//! Histogram of the volume in 64 bins, with flatness over the volume and per slice; with B
//! open, B's counts as a line over A's bars.

use eframe::egui;
use egui_plot::{Bar, BarChart, Legend, Line, Plot};

use crate::ctx::{Action, ViewCtx};
use crate::jobs::{JobKind, JobResult};
use crate::slot::{A, B};

/// The histogram tile.
#[derive(Default)]
pub struct HistogramView;

impl HistogramView {
    /// Draws the tile.
    pub fn ui(&mut self, ctx: &ViewCtx, ui: &mut egui::Ui) -> Vec<Action> {
        let mut actions = Vec::new();
        if ctx.a().is_none() {
            ui.label("no mask");
            return actions;
        }
        let b_line: Option<Vec<[f64; 2]>> = ctx.b().and_then(|_| {
            match super::widgets::result(ctx, B, JobKind::Histogram, &mut actions) {
                Some(JobResult::Histogram(h)) => {
                    let n = h.volume.len() as f64;
                    Some(
                        h.volume
                            .iter()
                            .enumerate()
                            .map(|(i, &c)| [(i as f64 + 0.5) / n, c as f64])
                            .collect(),
                    )
                }
                _ => None,
            }
        });
        match super::widgets::result(ctx, A, JobKind::Histogram, &mut actions) {
            None => super::widgets::computing(ctx, ui, "the histogram"),
            Some(JobResult::Histogram(h)) => {
                ui.label(format!(
                    "volume flat: {} · every slice flat: {} · largest slice deviation {:.1} %",
                    h.volume_flat(),
                    h.slices_flat(),
                    100.0 * h.slice_max_deviation()
                ));
                let n = h.volume.len() as f64;
                let bars: Vec<Bar> = h
                    .volume
                    .iter()
                    .enumerate()
                    .map(|(i, &c)| Bar::new((i as f64 + 0.5) / n, c as f64).width(1.0 / n))
                    .collect();
                Plot::new("histogram")
                    .height((ui.available_height() - 4.0).max(60.0))
                    .custom_x_axes(super::widgets::x_axis("value"))
                    .legend(Legend::default())
                    .show(ui, |p| {
                        let a = if b_line.is_some() { "A count" } else { "count" };
                        p.bar_chart(BarChart::new(a, bars));
                        if let Some(b) = b_line {
                            p.line(Line::new("B count", b));
                        }
                    });
            }
            Some(JobResult::Failed(e)) => {
                ui.label(format!("failed: {e}"));
            }
            Some(_) => {}
        }
        actions
    }
}
