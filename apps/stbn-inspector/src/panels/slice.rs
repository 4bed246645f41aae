//! The slice tile: one plane of the mask (or of the live generation), with axis choice,
//! sliders for the other axes, fitted to the tile (integer steps from 1×) or zoomed, 2×2
//! tiling and the point set below a threshold.

use eframe::egui;
use stbn_core::axis_name;

use crate::Inspector;
use crate::app::SliceKey;
use crate::generation::LiveStatus;
use crate::view::{Plane, extract, ranks_to_values, tile_2x2, to_rgba};

pub fn ui(app: &mut Inspector, ui: &mut egui::Ui) {
    {
        // The live snapshot while a generation runs, else the mask shown.
        let live = app
            .generation
            .as_ref()
            .filter(|g| g.status == LiveStatus::Running && g.snapshot.is_some());
        let is_live = live.is_some();
        let (dims, source): (Vec<usize>, u64) = match (live, &app.shown) {
            (Some(g), _) => (g.dims.clone(), u64::MAX - g.snapshot_version),
            (None, Some(s)) => (s.mask.dims().to_vec(), s.id),
            (None, None) => {
                ui.label("nothing to show yet");
                return;
            }
        };
        if is_live {
            ui.label("live: ranks so far (dark blue = not yet ranked)");
        }
        app.plane.fit(&dims);
        controls(app, ui, &dims);
        let key = SliceKey {
            source,
            plane: app.plane.clone(),
            points: app
                .settings
                .show_points
                .then_some(app.settings.threshold.to_bits()),
            tile: app.settings.tile,
        };
        let stale = app.slice_texture.as_ref().is_none_or(|(k, _)| k != &key);
        if stale {
            let values = match app.generation.as_ref().filter(|_| is_live) {
                Some(g) => ranks_to_values(g.snapshot.as_deref().unwrap_or(&[])),
                None => app
                    .shown
                    .as_ref()
                    .map(|s| s.mask.values().to_vec())
                    .unwrap_or_default(),
            };
            if values.len() == dims.iter().product::<usize>() {
                let (w, h, v) = extract(&dims, &values, &app.plane);
                let threshold = app.settings.show_points.then_some(app.settings.threshold);
                let px = to_rgba(&v, threshold);
                let (w, h, px) = if app.settings.tile {
                    tile_2x2(w, h, &px)
                } else {
                    (w, h, px)
                };
                let bytes: Vec<u8> = px.into_iter().flatten().collect();
                let img = egui::ColorImage::from_rgba_unmultiplied([w, h], &bytes);
                let tex = ui
                    .ctx()
                    .load_texture("slice", img, egui::TextureOptions::NEAREST);
                app.slice_texture = Some((key, tex));
            }
        }
        if let Some((_, tex)) = &app.slice_texture {
            let size = tex.size_vec2();
            let room = ui.available_size();
            let scale = if app.settings.fit {
                let s = (room.x / size.x).min(room.y / size.y);
                if s >= 1.0 { s.floor() } else { s.max(0.05) }
            } else {
                app.settings.zoom
            };
            egui::ScrollArea::both().show(ui, |ui| {
                ui.add(egui::Image::new((tex.id(), size * scale)));
            });
        }
    }
}

fn controls(app: &mut Inspector, ui: &mut egui::Ui, dims: &[usize]) {
    let n = dims.len();
    ui.horizontal_wrapped(|ui| {
        if n >= 3 {
            for (i, label) in ["horizontal", "vertical"].into_iter().enumerate() {
                let l = ui.label(label);
                let mut a = app.plane.axes[i];
                egui::ComboBox::from_id_salt(label)
                    .selected_text(axis_name(a).to_string())
                    .width(40.0)
                    .show_ui(ui, |ui| {
                        for k in 0..n {
                            ui.selectable_value(&mut a, k, axis_name(k).to_string());
                        }
                    })
                    .response
                    .labelled_by(l.id);
                if a != app.plane.axes[i] {
                    let other = app.plane.axes[1 - i];
                    app.plane.axes[i] = a;
                    if a == other {
                        app.plane.axes[1 - i] = (0..n).find(|&k| k != a).unwrap_or(0);
                    }
                }
            }
        }
        for axis in app.plane.slider_axes(n) {
            let name = axis_name(axis).to_string();
            ui.add(egui::Slider::new(&mut app.plane.fixed[axis], 0..=dims[axis] - 1).text(name));
        }
    });
    ui.horizontal_wrapped(|ui| {
        ui.checkbox(&mut app.settings.fit, "fit");
        ui.add_enabled(
            !app.settings.fit,
            egui::Slider::new(&mut app.settings.zoom, 1.0..=16.0).text("zoom"),
        );
        ui.checkbox(&mut app.settings.tile, "tile 2×2");
        ui.checkbox(&mut app.settings.show_points, "point set below");
        ui.add_enabled(
            app.settings.show_points,
            egui::Slider::new(&mut app.settings.threshold, 0.0..=1.0).text("threshold"),
        );
    });
    ui.label(shown_label(&app.plane, dims));
}

/// "showing x×y at z 3, w 0": what the image is.
fn shown_label(plane: &Plane, dims: &[usize]) -> String {
    let [a, b] = plane.axes;
    let mut s = format!("showing {}×{}", axis_name(a), axis_name(b));
    let others: Vec<String> = plane
        .slider_axes(dims.len())
        .into_iter()
        .map(|k| format!("{} {}", axis_name(k), plane.fixed[k]))
        .collect();
    if !others.is_empty() {
        s += &format!(" at {}", others.join(", "));
    }
    s
}
