//! RMSE against frames (log-log), Monte Carlo and EMA, of the mask against white noise,
//! independent 2D and golden-ratio masks of the same shape.

use eframe::egui;
use egui_plot::{Legend, Line, Plot};

use crate::Inspector;
use crate::jobs::{JobKind, JobResult};

pub fn ui(app: &mut Inspector, ui: &mut egui::Ui) {
    if app.shown.is_none() {
        ui.label("no mask");
        return;
    }
    let repaint = Inspector::repaint(ui.ctx());
    // B's own curve joins A's and the baselines'.
    let b_curve: Option<(Vec<f64>, Vec<f64>, Vec<f64>)> = match app.b.is_some() {
        true => match app.b_jobs.request(JobKind::Convergence, repaint.clone()) {
            Some(JobResult::Convergence(c)) => c
                .first()
                .map(|c| (c.frames.clone(), c.mc.clone(), c.ema.clone())),
            _ => None,
        },
        false => None,
    };
    let two = app.b.is_some();
    match app.jobs.request(JobKind::Convergence, repaint) {
        None => super::computing(ui, "convergence against baselines"),
        Some(JobResult::Convergence(curves)) => {
            let h = ((ui.available_height() - 3.0 * ui.spacing().interact_size.y) / 2.0).max(60.0);
            for (title, ema) in [("Monte Carlo mean", false), ("EMA (α 0.1)", true)] {
                ui.label(format!(
                    "{title}: log10 blurred RMSE of [mask < t] against log2 frames"
                ));
                Plot::new(title)
                    .height(h)
                    .custom_x_axes(super::x_axis("log2 frames"))
                    .legend(Legend::default())
                    .show(ui, |p| {
                        let points = |frames: &[f64], ys: &[f64]| -> Vec<[f64; 2]> {
                            frames
                                .iter()
                                .zip(ys)
                                .filter(|(_, y)| **y > 0.0)
                                .map(|(&k, &y)| [k.log2(), y.log10()])
                                .collect()
                        };
                        for (i, c) in curves.iter().enumerate() {
                            let ys = if ema { &c.ema } else { &c.mc };
                            let name = match (two, i) {
                                (true, 0) => format!("A: {}", c.name),
                                _ => c.name.clone(),
                            };
                            p.line(Line::new(name, points(&c.frames, ys)));
                        }
                        if let Some((frames, mc, e)) = &b_curve {
                            let ys = if ema { e } else { mc };
                            p.line(Line::new("B: this mask", points(frames, ys)));
                        }
                    });
            }
        }
        Some(JobResult::Failed(e)) => {
            ui.label(format!("failed: {e}"));
        }
        Some(_) => {}
    }
}
