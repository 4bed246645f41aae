//! Radially averaged power spectrum and radial autocorrelation of the XY slices.

use eframe::egui;
use egui_plot::{Legend, Line, Plot};

use crate::Inspector;
use crate::jobs::{JobKind, JobResult};

pub fn show(app: &mut Inspector, ctx: &egui::Context) {
    let mut open = app.settings.panels.spectrum;
    egui::Window::new("Spectrum and autocorrelation")
        .open(&mut open)
        .show(ctx, |ui| {
            if app.shown.is_none() {
                ui.label("no mask");
                return;
            }
            let repaint = Inspector::repaint(ui.ctx());
            match app.jobs.request(JobKind::Spectrum, repaint) {
                None => super::computing(ui, "the spectrum"),
                Some(JobResult::Spectrum {
                    radial,
                    autocorrelation,
                }) => {
                    ui.label("radial power of XY slices (white noise = 1)");
                    let pts: Vec<[f64; 2]> = radial
                        .x
                        .iter()
                        .zip(&radial.y)
                        .map(|(&x, &y)| [x, y])
                        .collect();
                    Plot::new("radial-spectrum")
                        .height(180.0)
                        .width(420.0)
                        .x_axis_label("cycles per pixel")
                        .legend(Legend::default())
                        .show(ui, |p| p.line(Line::new("power", pts)));
                    ui.label("radial autocorrelation");
                    let pts: Vec<[f64; 2]> = autocorrelation
                        .x
                        .iter()
                        .zip(&autocorrelation.y)
                        .skip(1)
                        .map(|(&x, &y)| [x, y])
                        .collect();
                    Plot::new("autocorrelation")
                        .height(180.0)
                        .width(420.0)
                        .x_axis_label("pixels")
                        .show(ui, |p| p.line(Line::new("correlation", pts)));
                }
                Some(JobResult::Failed(e)) => {
                    ui.label(format!("failed: {e}"));
                }
                Some(_) => {}
            }
        });
    app.settings.panels.spectrum = open;
}
