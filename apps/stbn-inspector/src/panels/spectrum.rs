//! Radially averaged power spectrum and radial autocorrelation of the XY slices (of the
//! live pattern or ranks during a generation), filling the tile.

use eframe::egui;
use egui_plot::{Legend, Line, Plot};

use crate::Inspector;
use crate::jobs::{JobKind, JobResult};
use crate::live::Live;

pub fn ui(app: &mut Inspector, ui: &mut egui::Ui) {
    let live = Live::follows(app.generation.as_ref());
    if app.shown.is_none() && !live {
        ui.label("no mask");
        return;
    }
    super::live_caption(app, ui, live);
    let repaint = Inspector::repaint(ui.ctx());
    let jobs = if live {
        &mut app.live.jobs
    } else {
        &mut app.jobs
    };
    match jobs.request(JobKind::Spectrum, repaint) {
        None => super::computing(ui, "the spectrum"),
        Some(JobResult::Spectrum {
            radial,
            autocorrelation,
        }) => {
            let h = ((ui.available_height() - 3.0 * ui.spacing().interact_size.y) / 2.0).max(60.0);
            ui.label("radial power of XY slices (white noise = 1)");
            let pts: Vec<[f64; 2]> = radial
                .x
                .iter()
                .zip(&radial.y)
                .map(|(&x, &y)| [x, y])
                .collect();
            Plot::new("radial-spectrum")
                .height(h)
                .custom_x_axes(super::x_axis("frequency, cycles per pixel"))
                .include_x(0.0)
                .include_y(0.0)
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
                .height(h)
                .custom_x_axes(super::x_axis("distance, pixels"))
                .show(ui, |p| p.line(Line::new("correlation", pts)));
        }
        Some(JobResult::Failed(e)) => {
            ui.label(format!("failed: {e}"));
        }
        Some(_) => {}
    }
}
