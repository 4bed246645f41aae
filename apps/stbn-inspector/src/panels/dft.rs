//! DFT magnitude of XY and, for masks with frames, XZ and YZ (averaged over the other axes),
//! computed off the UI thread.

use eframe::egui;

use crate::Inspector;
use crate::jobs::{JobKind, JobResult};

pub fn show(app: &mut Inspector, ctx: &egui::Context) {
    let mut open = app.settings.panels.dft;
    egui::Window::new("DFT magnitude")
        .open(&mut open)
        .show(ctx, |ui| {
            let Some((dims, id)) = app.shown.as_ref().map(|s| (s.mask.dims().to_vec(), s.id))
            else {
                ui.label("no mask");
                return;
            };
            let mut planes = vec![];
            if dims.len() >= 2 {
                planes.push([0, 1]);
            }
            if dims.len() >= 3 {
                planes.extend([[0, 2], [1, 2]]);
            }
            ui.label("log |DFT|, DC at the centre, averaged over the other axes");
            ui.horizontal_wrapped(|ui| {
                for axes in planes {
                    let name = format!(
                        "{}{}",
                        stbn_core::axis_name(axes[0]).to_ascii_uppercase(),
                        stbn_core::axis_name(axes[1]).to_ascii_uppercase()
                    );
                    ui.vertical(|ui| {
                        ui.label(format!("DFT {name}"));
                        let repaint = Inspector::repaint(ui.ctx());
                        match app.jobs.request(JobKind::Dft(axes), repaint) {
                            None => super::computing(ui, &format!("the {name} DFT")),
                            Some(JobResult::Dft { size, pixels }) => {
                                let cached = app
                                    .dft_textures
                                    .iter()
                                    .find(|(a, i, _)| *a == axes && *i == id)
                                    .map(|(_, _, t)| t.clone());
                                let tex = cached.unwrap_or_else(|| {
                                    let img = egui::ColorImage::from_gray(*size, pixels);
                                    let t = ui.ctx().load_texture(
                                        format!("dft-{name}"),
                                        img,
                                        egui::TextureOptions::NEAREST,
                                    );
                                    app.dft_textures.retain(|(a, _, _)| *a != axes);
                                    app.dft_textures.push((axes, id, t.clone()));
                                    t
                                });
                                let scale = (256.0 / size[0].max(size[1]) as f32).max(1.0);
                                ui.add(egui::Image::new((tex.id(), tex.size_vec2() * scale)));
                            }
                            Some(JobResult::Failed(e)) => {
                                ui.label(format!("failed: {e}"));
                            }
                            Some(_) => {}
                        }
                    });
                }
            });
        });
    app.settings.panels.dft = open;
}
