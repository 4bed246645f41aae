//! Radially averaged power spectrum and radial autocorrelation of the XY slices (of the
//! live pattern or ranks during a generation), filling the tile; with B open, its curves
//! overlaid on A's.

use eframe::egui;
use egui_plot::{Legend, Line, Plot};

use crate::Inspector;
use crate::jobs::{JobKind, JobResult};
use crate::live::Live;

/// One mask's curves: name, power and autocorrelation points.
type Curves = (String, Vec<[f64; 2]>, Vec<[f64; 2]>);

pub fn ui(app: &mut Inspector, ui: &mut egui::Ui) {
    let live = Live::follows(app.generation.as_ref());
    if app.shown.is_none() && !live {
        ui.label("no mask");
        return;
    }
    super::live_caption(app, ui, live);
    let repaint = Inspector::repaint(ui.ctx());
    let two = app.b.is_some() && !live;
    let a_jobs = if live {
        &mut app.live.jobs
    } else {
        &mut app.jobs
    };
    let mut sources = vec![(if two { "A" } else { "" }, a_jobs)];
    if two {
        sources.push(("B", &mut app.b_jobs));
    }
    let mut curves: Vec<Curves> = Vec::new();
    let mut waiting = false;
    for (tag, jobs) in sources {
        match jobs.request(JobKind::Spectrum, repaint.clone()) {
            None => waiting = true,
            Some(JobResult::Spectrum {
                radial,
                autocorrelation,
            }) => curves.push((
                tag.to_string(),
                radial
                    .x
                    .iter()
                    .zip(&radial.y)
                    .map(|(&x, &y)| [x, y])
                    .collect(),
                autocorrelation
                    .x
                    .iter()
                    .zip(&autocorrelation.y)
                    .skip(1)
                    .map(|(&x, &y)| [x, y])
                    .collect(),
            )),
            Some(JobResult::Failed(e)) => {
                ui.label(format!("{tag} failed: {e}"));
            }
            Some(_) => {}
        }
    }
    if waiting {
        super::computing(ui, "the spectrum");
    }
    if curves.is_empty() {
        return;
    }
    let name = |tag: &str, what: &str| {
        if tag.is_empty() {
            what.to_string()
        } else {
            format!("{tag} {what}")
        }
    };
    let h = ((ui.available_height() - 3.0 * ui.spacing().interact_size.y) / 2.0).max(60.0);
    ui.label("radial power of XY slices (white noise = 1)");
    Plot::new("radial-spectrum")
        .height(h)
        .custom_x_axes(super::x_axis("frequency, cycles per pixel"))
        .include_x(0.0)
        .include_y(0.0)
        .legend(Legend::default())
        .show(ui, |p| {
            for (tag, power, _) in &curves {
                p.line(Line::new(name(tag, "power"), power.clone()));
            }
        });
    ui.label("radial autocorrelation");
    Plot::new("autocorrelation")
        .height(h)
        .custom_x_axes(super::x_axis("distance, pixels"))
        .legend(Legend::default())
        .show(ui, |p| {
            for (tag, _, corr) in &curves {
                p.line(Line::new(name(tag, "correlation"), corr.clone()));
            }
        });
}
