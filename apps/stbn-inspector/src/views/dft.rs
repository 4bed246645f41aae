//! DFT magnitude of the XY plane and, for masks with frames, XZ and YZ (and ZW for 4-D
//! masks), averaged over the other axes, computed off the UI thread. During a generation:
//! of the live pattern or ranks so far, averaged over evenly spaced planes. Each plane is
//! drawn square (frequency from −½ to ½ cycles per cell on both axes), as large as the tile
//! allows; B's planes in a row below A's.

use std::collections::HashMap;

use eframe::egui;
use stbn_core::axis_name;

use crate::ctx::{Action, ViewCtx};
use crate::jobs::{JobKind, JobResult};
use crate::live::LiveWant;

/// The planes shown for a mask of `ndim` axes.
pub fn planes(ndim: usize) -> Vec<[usize; 2]> {
    let mut p = Vec::new();
    if ndim >= 2 {
        p.push([0, 1]);
    }
    if ndim >= 4 {
        p.push([2, 3]);
    }
    if ndim >= 3 {
        p.extend([[0, 2], [1, 2]]);
    }
    p
}

/// "XY", "ZW".
pub fn plane_name(axes: [usize; 2]) -> String {
    format!("{}{}", axis_name(axes[0]), axis_name(axes[1])).to_ascii_uppercase()
}

/// Where an image comes from: a slot's mask (its id) or the live analyses (their version).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
enum Source {
    Slot(usize, u64),
    Live(u64),
}

/// The DFT tile.
#[derive(Default)]
pub struct DftView {
    /// Images by row (0 = A or live, 1 = B) and plane, with what they show.
    textures: HashMap<(usize, [usize; 2]), (Source, Option<egui::TextureHandle>)>,
}

/// What one plane's cell shows.
enum Cell<'a> {
    Image(Source, [usize; 2], &'a [u8], Option<(usize, usize)>),
    Waiting,
    Failed(String),
}

impl DftView {
    /// Draws the tile.
    pub fn ui(&mut self, ctx: &ViewCtx, ui: &mut egui::Ui) -> Vec<Action> {
        let mut actions = Vec::new();
        let live = ctx.live_generation();
        let dims_a = match (live, ctx.a()) {
            (Some(g), _) => g.dims.clone(),
            (None, Some(s)) => s.mask.dims().to_vec(),
            _ => {
                ui.label("no mask");
                return actions;
            }
        };
        super::widgets::live_caption(ctx, ui, &mut actions);
        ui.label("log |DFT|, DC at the centre, averaged over the other axes; f from −½ to ½");
        // One row for A (or the live generation), one for B when it is open.
        let mut rows = vec![(0usize, dims_a)];
        if let Some(b) = ctx.b() {
            rows.push((1, b.mask.dims().to_vec()));
        }
        let count = rows
            .iter()
            .map(|r| planes(r.1.len()).len())
            .max()
            .unwrap_or(1);
        let gap = ui.spacing().item_spacing.x;
        let line = ui.spacing().interact_size.y;
        let side = ((ui.available_width() - gap * count as f32) / count as f32)
            .min((ui.available_height() - rows.len() as f32 * 2.5 * line) / rows.len() as f32)
            .max(24.0);
        let two = rows.len() > 1;
        for (row, dims) in rows {
            ui.horizontal_top(|ui| {
                for axes in planes(dims.len()) {
                    let name = plane_name(axes);
                    let cell = if live.is_some() && row == 0 {
                        actions.push(Action::WantLive(LiveWant::Dft(axes)));
                        match ctx.live.dft.iter().find(|d| d.axes == axes) {
                            Some(d) => Cell::Image(
                                Source::Live(ctx.live.version),
                                d.size,
                                &d.pixels,
                                Some(d.planes),
                            ),
                            None => Cell::Waiting,
                        }
                    } else {
                        let id = ctx.slots[row].shown.as_ref().map_or(0, |s| s.id);
                        match super::widgets::result(ctx, row, JobKind::Dft(axes), &mut actions) {
                            None => Cell::Waiting,
                            Some(JobResult::Dft { size, pixels }) => {
                                Cell::Image(Source::Slot(row, id), *size, pixels, None)
                            }
                            Some(JobResult::Failed(e)) => Cell::Failed(e.clone()),
                            Some(_) => Cell::Waiting,
                        }
                    };
                    ui.vertical(|ui| {
                        let tag = match (two, row) {
                            (false, _) => "",
                            (true, 0) => "A ",
                            (true, _) => "B ",
                        };
                        ui.label(format!("{tag}DFT {name}"));
                        self.cell(ctx, ui, row, axes, cell, side);
                    });
                }
            });
        }
        actions
    }

    fn cell(
        &mut self,
        ctx: &ViewCtx,
        ui: &mut egui::Ui,
        row: usize,
        axes: [usize; 2],
        cell: Cell,
        side: f32,
    ) {
        match cell {
            Cell::Waiting => {
                super::widgets::computing(ctx, ui, &format!("the {} DFT", plane_name(axes)))
            }
            Cell::Failed(e) => {
                ui.label(format!("failed: {e}"));
            }
            Cell::Image(source, size, pixels, thinned) => {
                let (shown, tex) = self.textures.entry((row, axes)).or_insert((source, None));
                if tex.is_none() || *shown != source {
                    let img = egui::ColorImage::from_gray(size, pixels);
                    let name = format!("dft-{row}-{}", plane_name(axes));
                    super::widgets::upload(tex, ui, &name, img);
                    *shown = source;
                }
                if let Some(t) = tex {
                    ui.add(egui::Image::new((t.id(), egui::vec2(side, side))));
                }
                let mut caption = format!("f{} →, f{} ↑", axis_name(axes[0]), axis_name(axes[1]));
                if let Some((used, all)) = thinned.filter(|(u, a)| u < a) {
                    caption += &format!(" · {used} of {all} planes");
                }
                ui.label(caption);
            }
        }
    }
}
