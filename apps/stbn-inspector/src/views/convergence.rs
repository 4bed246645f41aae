//! RMSE against frames (log-log), Monte Carlo and EMA, of the mask against white noise,
//! independent 2D and golden-ratio masks of the same shape. One legend row above both
//! plots, in the curves' colours: in a tile-sized plot an overlaid legend of five names
//! covers the curves.

use eframe::egui;
use egui_plot::{Line, Plot};

use crate::ctx::{Action, ViewCtx};
use crate::jobs::{JobKind, JobResult};
use crate::slot::{A, B};

/// (name, MC points, EMA points) of one curve, in log2 frames and log10 RMSE.
type Curve = (String, Vec<[f64; 2]>, Vec<[f64; 2]>);

/// The mask ids (A, and B when its curve is in) curves were made from.
type Sources = (u64, Option<u64>);

/// The convergence tile.
#[derive(Default)]
pub struct ConvergenceView {
    /// Curves drawn, and what they were made from.
    cache: Option<(Sources, Vec<Curve>)>,
}

/// Curve colours, in legend order.
const COLOURS: [egui::Color32; 6] = [
    egui::Color32::from_rgb(230, 90, 80),
    egui::Color32::from_rgb(110, 150, 240),
    egui::Color32::from_rgb(200, 200, 90),
    egui::Color32::from_rgb(200, 110, 220),
    egui::Color32::from_rgb(90, 200, 180),
    egui::Color32::from_rgb(240, 160, 60),
];

fn points(frames: &[f64], ys: &[f64]) -> Vec<[f64; 2]> {
    frames
        .iter()
        .zip(ys)
        .filter(|(_, y)| **y > 0.0)
        .map(|(&k, &y)| [k.log2(), y.log10()])
        .collect()
}

impl ConvergenceView {
    /// Draws the tile.
    pub fn ui(&mut self, ctx: &ViewCtx, ui: &mut egui::Ui) -> Vec<Action> {
        let mut actions = Vec::new();
        let Some(a) = ctx.a() else {
            ui.label("no mask");
            return actions;
        };
        let b = ctx.b().map(|b| b.id);
        let b_curve = b.and_then(|_| {
            match super::widgets::result(ctx, B, JobKind::Convergence, &mut actions) {
                Some(JobResult::Convergence(c)) => c.first().map(|c| {
                    let name = "B: this mask".to_string();
                    (name, points(&c.frames, &c.mc), points(&c.frames, &c.ema))
                }),
                _ => None,
            }
        });
        let curves = match super::widgets::result(ctx, A, JobKind::Convergence, &mut actions) {
            None => {
                super::widgets::computing(ctx, ui, "convergence against baselines");
                return actions;
            }
            Some(JobResult::Failed(e)) => {
                ui.label(format!("failed: {e}"));
                return actions;
            }
            Some(JobResult::Convergence(c)) => c,
            Some(_) => return actions,
        };
        let key = (a.id, b_curve.as_ref().and(b));
        if self.cache.as_ref().is_none_or(|(k, _)| *k != key) {
            let mut all: Vec<Curve> = curves
                .iter()
                .enumerate()
                .map(|(i, c)| {
                    let name = match (b.is_some(), i) {
                        (true, 0) => format!("A: {}", c.name),
                        _ => c.name.clone(),
                    };
                    (name, points(&c.frames, &c.mc), points(&c.frames, &c.ema))
                })
                .collect();
            all.extend(b_curve);
            self.cache = Some((key, all));
        }
        let Some((_, all)) = &self.cache else {
            return actions;
        };
        ui.horizontal_wrapped(|ui| {
            for (i, (name, _, _)) in all.iter().enumerate() {
                ui.colored_label(COLOURS[i % COLOURS.len()], format!("■ {name}"));
            }
        });
        let h = ((ui.available_height() - 3.0 * ui.spacing().interact_size.y) / 2.0).max(60.0);
        for (title, ema) in [("Monte Carlo mean", false), ("EMA α 0.1", true)] {
            ui.label(format!("{title}: log10 blurred RMSE"))
                .on_hover_text("RMSE of [mask < t] against its truth, blurred (σ 1), log10, mean over thresholds t");
            Plot::new(title)
                .height(h)
                .custom_x_axes(super::widgets::x_axis("log2 frames"))
                .show(ui, |p| {
                    for (i, (name, mc, e)) in all.iter().enumerate() {
                        let pts = if ema { e } else { mc };
                        p.line(
                            Line::new(name.clone(), pts.clone()).color(COLOURS[i % COLOURS.len()]),
                        );
                    }
                });
        }
        actions
    }
}
