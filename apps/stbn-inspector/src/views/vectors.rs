//! The vectors tile: for a vector mask, the channel the other views analyse, the direction
//! image of the slice's plane, and the half-space scores.

use eframe::egui;

use crate::ctx::{Action, ViewCtx};
use crate::plane::{Plane, plane_cells};

/// The vectors tile.
#[derive(Default)]
pub struct VectorsView {
    /// The direction image and what it shows (mask id, plane).
    texture: Option<egui::TextureHandle>,
    key: Option<(u64, Plane)>,
}

impl VectorsView {
    /// Draws the tile.
    pub fn ui(&mut self, ctx: &ViewCtx, ui: &mut egui::Ui) -> Vec<Action> {
        let mut actions = Vec::new();
        let Some(v) = ctx.vectors else {
            ui.label(
                "the mask shown is scalar; open a vector mask (vec2, circle, sphere, hemisphere…) \
                 to see it as vectors",
            );
            return actions;
        };
        let tile = ui.max_rect();
        let c = v.mask.channels();
        let mut channel = v.channel;
        ui.horizontal_wrapped(|ui| {
            ui.label(format!("{c} components; the other views show channel"));
            for k in 0..c {
                ui.radio_value(&mut channel, k, k.to_string());
            }
        });
        if channel != v.channel {
            actions.push(Action::ShowChannel(channel));
        }
        match v.scores() {
            None => super::widgets::computing(ctx, ui, "the half-space scores"),
            Some(Ok(s)) => {
                let f = |x: Option<f64>| x.map_or("-".into(), |x| format!("{x:.4}"));
                ui.label(format!(
                    "half-space FAST temporal metric {:.5} (NVIDIA's vec2 64×64×16: 0.0103) · \
                     XY / Z low-frequency ratio {} / {}",
                    s.temporal,
                    f(s.xy),
                    f(s.z)
                ));
            }
            Some(Err(e)) => {
                ui.label(format!("half-space scores failed: {e}"));
            }
        }
        ui.label("direction: hue = angle of components 0 and 1, brightness = length");
        let dims = v.mask.dims().to_vec();
        let mut plane = ctx.plane.clone();
        plane.fit(&dims);
        let key = (ctx.a().map_or(0, |s| s.id), plane.clone());
        if self.key.as_ref() != Some(&key) {
            let (w, h, cells) = plane_cells(&dims, &plane);
            let px = crate::vectors::direction_pixels(&v.mask, &cells);
            let img = egui::ColorImage::from_rgba_unmultiplied([w, h], &px);
            super::widgets::upload(&mut self.texture, ui, "directions", img);
            self.key = Some(key);
        }
        if let Some(tex) = &self.texture {
            let size = tex.size_vec2();
            let room = egui::vec2(tile.width(), tile.bottom() - ui.cursor().top() - 8.0);
            ui.add(egui::Image::new((
                tex.id(),
                size * super::widgets::fit_scale(size, room),
            )));
        }
        actions
    }
}
