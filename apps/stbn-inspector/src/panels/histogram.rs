//! Histogram of the volume in 64 bins, with flatness over the volume and per slice.

use eframe::egui;
use egui_plot::{Bar, BarChart, Plot};

use crate::Inspector;
use crate::jobs::{JobKind, JobResult};

pub fn ui(app: &mut Inspector, ui: &mut egui::Ui) {
    if app.shown.is_none() {
        ui.label("no mask");
        return;
    }
    let repaint = Inspector::repaint(ui.ctx());
    // B's counts as a line over A's bars.
    let b_line: Option<Vec<[f64; 2]>> = match app.b.is_some() {
        true => match app.b_jobs.request(JobKind::Histogram, repaint.clone()) {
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
        },
        false => None,
    };
    match app.jobs.request(JobKind::Histogram, repaint) {
        None => super::computing(ui, "the histogram"),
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
                .custom_x_axes(super::x_axis("value"))
                .legend(egui_plot::Legend::default())
                .show(ui, |p| {
                    let a = if b_line.is_some() { "A count" } else { "count" };
                    p.bar_chart(BarChart::new(a, bars));
                    if let Some(b) = b_line {
                        p.line(egui_plot::Line::new("B count", b));
                    }
                });
        }
        Some(JobResult::Failed(e)) => {
            ui.label(format!("failed: {e}"));
        }
        Some(_) => {}
    }
}
