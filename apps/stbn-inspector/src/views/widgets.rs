//! What several tiles draw the same way: the live caption, an analysis' result or its
//! progress, plot axes, image scaling and texture uploads.

use eframe::egui;

use crate::ctx::{Action, ViewCtx};
use crate::jobs::{JobKind, JobResult};
use crate::live::LiveView;

/// During a generation, what the live views show and a switch between the pattern and
/// the ranks so far.
pub(crate) fn live_caption(ctx: &ViewCtx, ui: &mut egui::Ui, actions: &mut Vec<Action>) {
    if !ctx.is_live() {
        return;
    }
    ui.horizontal_wrapped(|ui| {
        let (k, n) = ctx.live.ranked;
        if n > 0 {
            ui.label(format!("live: {k} of {n} cells ranked"));
        } else {
            ui.label("live: waiting for the first analysis");
        }
        let mut v = ctx.live_view;
        ui.radio_value(&mut v, LiveView::Pattern, "pattern so far");
        ui.radio_value(&mut v, LiveView::Ranks, "ranks so far");
        if v != ctx.live_view {
            actions.push(Action::SetLiveView(v));
        }
    });
}

/// The result of `kind` for slot `slot`, asking for it (an action) while there is none.
pub(crate) fn result<'a>(
    ctx: &'a ViewCtx,
    slot: usize,
    kind: JobKind,
    actions: &mut Vec<Action>,
) -> Option<&'a JobResult> {
    let r = ctx.slots[slot].jobs.get(kind);
    if r.is_none() && ctx.slots[slot].shown.is_some() {
        actions.push(Action::Request(slot, kind));
    }
    r
}

/// An x axis titled `label` whose tick labels show from 18 points apart (egui_plot's
/// default, 60, leaves a tile-sized plot with one label).
pub(crate) fn x_axis(label: &str) -> Vec<egui_plot::AxisHints<'static>> {
    vec![
        egui_plot::AxisHints::new_x()
            .label(label.to_string())
            .label_spacing(18.0..=30.0),
    ]
}

/// The scale that fits an image of `size` into `room`: whole steps from 2× up (sharp
/// cells), any factor below.
pub(crate) fn fit_scale(size: egui::Vec2, room: egui::Vec2) -> f32 {
    let s = (room.x / size.x).min(room.y / size.y);
    if s >= 2.0 { s.floor() } else { s.max(0.05) }
}

/// A caption shown while a worker computes: a spinner, except during a generation (a
/// spinner repaints every frame, which the generator would pay for).
pub(crate) fn computing(ctx: &ViewCtx, ui: &mut egui::Ui, what: &str) {
    ui.horizontal(|ui| {
        if ctx.generation.is_none_or(|g| !g.running()) {
            ui.spinner();
        }
        ui.label(format!("computing {what}…"));
    });
}

/// A texture holding `image`, updated in place when it exists (no new texture per change).
pub(crate) fn upload(
    slot: &mut Option<egui::TextureHandle>,
    ui: &egui::Ui,
    name: &str,
    image: egui::ColorImage,
) {
    match slot {
        Some(t) if t.size() == image.size => t.set(image, egui::TextureOptions::NEAREST),
        _ => {
            *slot = Some(
                ui.ctx()
                    .load_texture(name, image, egui::TextureOptions::NEAREST),
            );
        }
    }
}
