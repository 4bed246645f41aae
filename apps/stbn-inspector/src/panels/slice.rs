//! The slice tile: one plane of the mask (or of the live generation), with axis choice,
//! sliders for the other axes, fitted to the tile (whole steps from 2×) or zoomed, 2×2
//! tiling and the point set below a threshold; with a second mask open (B), its same plane
//! beside A's.

use eframe::egui;
use stbn_core::axis_name;

use crate::Inspector;
use crate::app::SliceKey;
use crate::generation::LiveStatus;
use crate::view::{Plane, extract, ranks_to_values, tile_2x2, to_rgba};

pub fn ui(app: &mut Inspector, ui: &mut egui::Ui) {
    // The tile, before wide controls can stretch the ui.
    let tile = ui.max_rect();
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
    let key_a = key(app, source, &app.plane);
    if app.slice_texture.as_ref().is_none_or(|(k, _)| k != &key_a) {
        let values = match app.generation.as_ref().filter(|_| is_live) {
            Some(g) => ranks_to_values(g.snapshot.as_deref().unwrap_or(&[])),
            None => app
                .shown
                .as_ref()
                .map(|s| s.mask.values().to_vec())
                .unwrap_or_default(),
        };
        if let Some(tex) = texture(app, ui.ctx(), &dims, &values, &app.plane, "slice") {
            app.slice_texture = Some((key_a, tex));
        }
    }
    // B beside A (same plane, clamped to B's shape), when one is open and nothing is live.
    let b = app.b.as_ref().filter(|_| !is_live).map(|b| {
        let mut plane = app.plane.clone();
        plane.fit(b.mask.dims());
        (b.id, b.mask.clone(), plane, b.name.clone())
    });
    if let Some((id, mask, plane, _)) = &b {
        let key_b = key(app, *id, plane);
        if app
            .slice_texture_b
            .as_ref()
            .is_none_or(|(k, _)| k != &key_b)
        {
            let t = texture(app, ui.ctx(), mask.dims(), mask.values(), plane, "slice-b");
            app.slice_texture_b = t.map(|t| (key_b, t));
        }
    }
    let mut shown = vec![];
    if let Some((_, t)) = &app.slice_texture {
        let name = app
            .shown
            .as_ref()
            .filter(|_| !is_live)
            .map(|s| s.name.clone());
        shown.push((t.clone(), name));
    }
    if let (Some((_, _, _, name)), Some((_, t))) = (&b, &app.slice_texture_b) {
        shown.push((t.clone(), Some(name.clone())));
    }
    let count = shown.len().max(1) as f32;
    let gap = ui.spacing().item_spacing.x;
    let label_h = if b.is_some() {
        ui.spacing().interact_size.y
    } else {
        0.0
    };
    let room = egui::vec2(
        (tile.width() - gap * (count - 1.0)) / count,
        tile.bottom() - ui.cursor().top() - label_h - gap,
    );
    let fit = app.settings.fit;
    let zoom = app.settings.zoom;
    let two = b.is_some();
    egui::ScrollArea::both().show(ui, |ui| {
        ui.horizontal_top(|ui| {
            for (i, (tex, name)) in shown.into_iter().enumerate() {
                let size = tex.size_vec2();
                let scale = if fit {
                    super::fit_scale(size, room)
                } else {
                    zoom
                };
                ui.vertical(|ui| {
                    if two {
                        let tag = if i == 0 { "A" } else { "B" };
                        let full = name.unwrap_or_default();
                        let short = std::path::Path::new(&full)
                            .file_name()
                            .map_or(full.clone(), |f| f.to_string_lossy().into_owned());
                        ui.label(format!("{tag}: {short}")).on_hover_text(full);
                    }
                    ui.add(egui::Image::new((tex.id(), size * scale)));
                });
            }
        });
    });
}

/// Everything the slice image of `source` depends on.
fn key(app: &Inspector, source: u64, plane: &Plane) -> SliceKey {
    SliceKey {
        source,
        plane: plane.clone(),
        points: app
            .settings
            .show_points
            .then_some(app.settings.threshold.to_bits()),
        tile: app.settings.tile,
    }
}

/// The plane of `values` as a texture (points below the threshold, 2×2 tiling as set).
fn texture(
    app: &Inspector,
    ctx: &egui::Context,
    dims: &[usize],
    values: &[f32],
    plane: &Plane,
    name: &str,
) -> Option<egui::TextureHandle> {
    if values.len() != dims.iter().product::<usize>() {
        return None;
    }
    let (w, h, v) = extract(dims, values, plane);
    let threshold = app.settings.show_points.then_some(app.settings.threshold);
    let px = to_rgba(&v, threshold);
    let (w, h, px) = if app.settings.tile {
        tile_2x2(w, h, &px)
    } else {
        (w, h, px)
    };
    let bytes: Vec<u8> = px.into_iter().flatten().collect();
    let img = egui::ColorImage::from_rgba_unmultiplied([w, h], &bytes);
    Some(ctx.load_texture(name, img, egui::TextureOptions::NEAREST))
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
        ui.checkbox(&mut app.settings.fit, "fit");
        ui.checkbox(&mut app.settings.tile, "tile 2×2");
        ui.checkbox(&mut app.settings.show_points, "point set below");
    });
    // Sliders on rows of their own: a tile may be narrow.
    for axis in app.plane.slider_axes(n) {
        let name = axis_name(axis).to_string();
        ui.add(egui::Slider::new(&mut app.plane.fixed[axis], 0..=dims[axis] - 1).text(name));
    }
    if !app.settings.fit {
        ui.add(egui::Slider::new(&mut app.settings.zoom, 1.0..=16.0).text("zoom"));
    }
    if app.settings.show_points {
        ui.add(egui::Slider::new(&mut app.settings.threshold, 0.0..=1.0).text("threshold"));
    }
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
