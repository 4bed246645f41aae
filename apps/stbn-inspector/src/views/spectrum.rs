//! Radially averaged power spectrum and radial autocorrelation of the XY slices (of the
//! live pattern or ranks during a generation), filling the tile; with B open, its curves
//! overlaid on A's.

use eframe::egui;
use egui_plot::{Corner, Legend, Line, Plot};
use stbn_analysis::Profile;

use crate::ctx::{Action, ViewCtx};
use crate::jobs::{JobKind, JobResult};
use crate::live::LiveWant;
use crate::slot::{A, B};

/// One mask's curves: tag, power and autocorrelation points.
type Curves = (&'static str, Vec<[f64; 2]>, Vec<[f64; 2]>);

/// The spectrum tile.
#[derive(Default)]
pub struct SpectrumView {
    /// Curves drawn, and the sources (mask ids or live version) they were made from.
    cache: Option<(Vec<u64>, Vec<Curves>)>,
}

fn points(p: &Profile, skip: usize) -> Vec<[f64; 2]> {
    p.x.iter()
        .zip(&p.y)
        .skip(skip)
        .map(|(&x, &y)| [x, y])
        .collect()
}

impl SpectrumView {
    /// Draws the tile.
    pub fn ui(&mut self, ctx: &ViewCtx, ui: &mut egui::Ui) -> Vec<Action> {
        let mut actions = Vec::new();
        let live = ctx.is_live();
        if ctx.a().is_none() && !live {
            ui.label("no mask");
            return actions;
        }
        super::widgets::live_caption(ctx, ui, &mut actions);
        let two = ctx.b().is_some();
        // (tag, source id, power, autocorrelation) of each curve set available.
        let mut found: Vec<(&'static str, u64, &Profile, &Profile)> = Vec::new();
        let mut waiting = false;
        if live {
            actions.push(Action::WantLive(LiveWant::Spectrum));
            match &ctx.live.spectrum {
                Some((p, c)) => found.push(("", u64::MAX - ctx.live.version, p, c)),
                None => waiting = true,
            }
        } else {
            for (slot, tag) in [(A, if two { "A" } else { "" }), (B, "B")] {
                let Some(s) = ctx.slots[slot].shown.as_ref().filter(|_| slot == A || two) else {
                    continue;
                };
                match super::widgets::result(ctx, slot, JobKind::Spectrum, &mut actions) {
                    None => waiting = true,
                    Some(JobResult::Spectrum {
                        radial,
                        autocorrelation,
                    }) => found.push((tag, s.id, radial, autocorrelation)),
                    Some(JobResult::Failed(e)) => {
                        ui.label(format!("{tag} failed: {e}"));
                    }
                    Some(_) => {}
                }
            }
        }
        if waiting {
            super::widgets::computing(ctx, ui, "the spectrum");
        }
        let ids: Vec<u64> = found.iter().map(|f| f.1).collect();
        if self.cache.as_ref().is_none_or(|(k, _)| *k != ids) {
            let curves = found
                .iter()
                .map(|(tag, _, p, c)| (*tag, points(p, 0), points(c, 1)))
                .collect();
            self.cache = Some((ids, curves));
        }
        let Some((_, curves)) = self.cache.as_ref().filter(|(_, c)| !c.is_empty()) else {
            return actions;
        };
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
            .custom_x_axes(super::widgets::x_axis("frequency, cycles per pixel"))
            .include_x(0.0)
            .include_y(0.0)
            .legend(Legend::default().position(Corner::RightBottom))
            .show(ui, |p| {
                for (tag, power, _) in curves {
                    p.line(Line::new(name(tag, "power"), power.clone()));
                }
            });
        ui.label("radial autocorrelation");
        Plot::new("autocorrelation")
            .height(h)
            .custom_x_axes(super::widgets::x_axis("distance, pixels"))
            .legend(Legend::default())
            .show(ui, |p| {
                for (tag, _, corr) in curves {
                    p.line(Line::new(name(tag, "correlation"), corr.clone()));
                }
            });
        actions
    }
}
