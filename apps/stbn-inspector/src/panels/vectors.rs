//! The vectors tile: for a vector mask, the channel the other views analyse, the direction
//! image of the slice's plane, and the half-space scores.

use eframe::egui;

use crate::Inspector;
use crate::view::plane_cells;

pub fn ui(app: &mut Inspector, ui: &mut egui::Ui) {
    let Some(v) = app.vectors.as_mut() else {
        ui.label(
            "the mask shown is scalar; open a vector mask (vec2, circle, sphere, hemisphere…) \
             to see it as vectors",
        );
        return;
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
    match v.scores() {
        None => super::computing(ui, "the half-space scores"),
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
    let mut plane = app.plane.clone();
    plane.fit(&dims);
    let key = (app.shown.as_ref().map_or(0, |s| s.id), plane.clone());
    if app.vector_texture.as_ref().is_none_or(|(k, _)| *k != key) {
        let (w, h, cells) = plane_cells(&dims, &plane);
        let px = crate::vectors::direction_pixels(&v.mask, &cells);
        let img = egui::ColorImage::from_rgba_unmultiplied([w, h], &px);
        let tex = ui
            .ctx()
            .load_texture("directions", img, egui::TextureOptions::NEAREST);
        app.vector_texture = Some((key, tex));
    }
    if let Some((_, tex)) = &app.vector_texture {
        let size = tex.size_vec2();
        let room = egui::vec2(tile.width(), tile.bottom() - ui.cursor().top() - 8.0);
        ui.add(egui::Image::new((
            tex.id(),
            size * super::fit_scale(size, room),
        )));
    }
    if channel != app.vectors.as_ref().map_or(0, |v| v.channel) {
        app.show_channel(channel);
    }
}
