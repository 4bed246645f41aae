//! DFT magnitude of the XY plane and, for masks with frames, XZ and YZ (and ZW for 4-D
//! masks), averaged over the other axes, computed off the UI thread. During a generation:
//! of the live pattern or ranks so far. Each plane is drawn square (frequency from −½ to ½
//! cycles per cell on both axes), as large as the tile allows; B's planes in a row below A's.

use eframe::egui;
use stbn_core::axis_name;

use crate::Inspector;
use crate::jobs::{JobKind, JobResult};
use crate::live::Live;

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

pub fn ui(app: &mut Inspector, ui: &mut egui::Ui) {
    let live = Live::follows(app.generation.as_ref());
    let (dims, id) = match (&app.generation, &app.shown) {
        (Some(g), _) if live => (g.dims.clone(), app.live.texture_id()),
        (_, Some(s)) => (s.mask.dims().to_vec(), s.id),
        _ => {
            ui.label("no mask");
            return;
        }
    };
    super::live_caption(app, ui, live);
    ui.label("log |DFT|, DC at the centre, averaged over the other axes; f from −½ to ½");
    // One row for A, one for B when it is open (and nothing is live).
    let mut rows = vec![(0u8, dims, id)];
    if let Some(b) = app.b.as_ref().filter(|_| !live) {
        rows.push((1, b.mask.dims().to_vec(), b.id));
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
    let repaint = Inspector::repaint(ui.ctx());
    let two = rows.len() > 1;
    for (slot, dims, id) in rows {
        ui.horizontal_top(|ui| {
            for axes in planes(dims.len()) {
                let name = plane_name(axes);
                ui.vertical(|ui| {
                    let tag = match (two, slot) {
                        (false, _) => String::new(),
                        (true, 0) => "A ".into(),
                        (true, _) => "B ".into(),
                    };
                    ui.label(format!("{tag}DFT {name}"));
                    let jobs = match slot {
                        1 => &mut app.b_jobs,
                        _ if live => &mut app.live.jobs,
                        _ => &mut app.jobs,
                    };
                    match jobs.request(JobKind::Dft(axes), repaint.clone()) {
                        None => super::computing(ui, &format!("the {name} DFT")),
                        Some(JobResult::Dft { size, pixels }) => {
                            let cached = app
                                .dft_textures
                                .iter()
                                .find(|(a, i, s, _)| *a == axes && *i == id && *s == slot)
                                .map(|(_, _, _, t)| t.clone());
                            let tex = cached.unwrap_or_else(|| {
                                let img = egui::ColorImage::from_gray(*size, pixels);
                                let t = ui.ctx().load_texture(
                                    format!("dft-{slot}-{name}"),
                                    img,
                                    egui::TextureOptions::NEAREST,
                                );
                                app.dft_textures
                                    .retain(|(a, _, s, _)| *a != axes || *s != slot);
                                app.dft_textures.push((axes, id, slot, t.clone()));
                                t
                            });
                            ui.add(egui::Image::new((tex.id(), egui::vec2(side, side))));
                            ui.label(format!(
                                "f{} →, f{} ↑",
                                axis_name(axes[0]),
                                axis_name(axes[1])
                            ));
                        }
                        Some(JobResult::Failed(e)) => {
                            ui.label(format!("failed: {e}"));
                        }
                        Some(_) => {}
                    }
                });
            }
        });
    }
}
