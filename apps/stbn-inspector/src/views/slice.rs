//! The slice tile: one plane of the mask (or of the live generation: the pattern or the
//! ranks so far as grey levels), with axis choice, sliders for the other axes, fitted to the
//! tile (whole steps from 2×) or zoomed, 2×2 tiling and the point set below a threshold; with
//! a second mask open (B), its same plane beside A's.

use eframe::egui;
use serde::{Deserialize, Serialize};
use stbn_core::axis_name;

use crate::ctx::{Action, ViewCtx};
use crate::live::{LiveView, LiveWant};
use crate::plane::{Plane, extract, live_pixels, plane_cells, tile_2x2, to_rgba};

/// How the slice is drawn (persisted).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct SliceSettings {
    /// Fit the slice to its tile (else `zoom`).
    pub fit: bool,
    /// Nearest-neighbour zoom when not fitted.
    pub zoom: f32,
    /// Show the slice 2×2 tiled (seams).
    pub tile: bool,
    /// Show the point set below the threshold instead of the values.
    pub show_points: bool,
    /// Threshold of the point set.
    pub threshold: f32,
}

impl Default for SliceSettings {
    fn default() -> Self {
        Self {
            fit: true,
            zoom: 3.0,
            tile: false,
            show_points: false,
            threshold: 0.1,
        }
    }
}

/// Everything a slice image depends on.
#[derive(Debug, Clone, PartialEq)]
struct Key {
    source: u64,
    plane: Plane,
    points: Option<u32>,
    tile: bool,
    grey: bool,
}

/// The slice tile.
#[derive(Default)]
pub struct SliceView {
    /// How it is drawn.
    pub settings: SliceSettings,
    /// A's and B's images and what they show.
    textures: [Option<egui::TextureHandle>; 2],
    keys: [Option<Key>; 2],
}

impl SliceView {
    /// Draws the tile.
    pub fn ui(&mut self, ctx: &ViewCtx, ui: &mut egui::Ui) -> Vec<Action> {
        let mut actions = Vec::new();
        // The tile, before wide controls can stretch the ui.
        let tile = ui.max_rect();
        let live = ctx.live_generation();
        let (dims, source) = match (live, ctx.a()) {
            (Some(g), _) => (g.dims.clone(), u64::MAX - g.snapshot_version),
            (None, Some(s)) => (s.mask.dims().to_vec(), s.id),
            (None, None) => {
                ui.label("nothing to show yet");
                return actions;
            }
        };
        let mut plane = ctx.plane.clone();
        plane.fit(&dims);
        if live.is_some() {
            actions.push(Action::WantLive(LiveWant::Slice));
            super::widgets::live_caption(ctx, ui, &mut actions);
        }
        self.controls(&mut plane, ui, &dims);
        if plane != *ctx.plane {
            actions.push(Action::SetPlane(plane.clone()));
        }
        let grey = ctx.live_view == LiveView::Ranks;
        let key = self.key(source, &plane, live.is_some() && grey);
        if self.keys[0].as_ref() != Some(&key) {
            let px = match (live, ctx.a()) {
                (Some(g), _) => {
                    let (w, h, cells) = plane_cells(&dims, &plane);
                    let ranks = g.snapshot.as_deref().map_or(&[][..], |v| v.as_slice());
                    (ranks.len() == dims.iter().product::<usize>())
                        .then(|| (w, h, live_pixels(ranks, &cells, grey)))
                }
                (None, Some(s)) => Some(self.pixels(s.mask.dims(), s.mask.values(), &plane)),
                (None, None) => None,
            };
            if let Some(px) = px {
                self.set(0, ui, px, key);
            }
        }
        // B beside A (same plane, clamped to B's shape), when one is open and nothing is live.
        if let Some(b) = ctx.b() {
            let mut pb = plane.clone();
            pb.fit(b.mask.dims());
            let key_b = self.key(b.id, &pb, false);
            if self.keys[1].as_ref() != Some(&key_b) {
                let px = self.pixels(b.mask.dims(), b.mask.values(), &pb);
                self.set(1, ui, px, key_b);
            }
        }
        let names = [
            ctx.a().filter(|_| live.is_none()).map(|s| s.name.clone()),
            ctx.b().map(|s| s.name.clone()),
        ];
        let two = names[1].is_some();
        let shown: Vec<(egui::TextureHandle, Option<String>)> = (0..if two { 2 } else { 1 })
            .filter_map(|i| self.textures[i].clone().map(|t| (t, names[i].clone())))
            .collect();
        self.draw(ui, tile, shown, two);
        actions
    }

    fn draw(
        &self,
        ui: &mut egui::Ui,
        tile: egui::Rect,
        shown: Vec<(egui::TextureHandle, Option<String>)>,
        two: bool,
    ) {
        let count = shown.len().max(1) as f32;
        let gap = ui.spacing().item_spacing.x;
        let label_h = if two {
            ui.spacing().interact_size.y
        } else {
            0.0
        };
        let room = egui::vec2(
            (tile.width() - gap * (count - 1.0)) / count,
            tile.bottom() - ui.cursor().top() - label_h - gap,
        );
        let (fit, zoom) = (self.settings.fit, self.settings.zoom);
        egui::ScrollArea::both().show(ui, |ui| {
            ui.horizontal_top(|ui| {
                for (i, (tex, name)) in shown.into_iter().enumerate() {
                    let size = tex.size_vec2();
                    let scale = if fit {
                        super::widgets::fit_scale(size, room)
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

    fn key(&self, source: u64, plane: &Plane, grey: bool) -> Key {
        let s = &self.settings;
        Key {
            source,
            plane: plane.clone(),
            points: s.show_points.then_some(s.threshold.to_bits()),
            tile: s.tile,
            grey,
        }
    }

    /// The plane of `values` as pixels (points below the threshold as set).
    fn pixels(
        &self,
        dims: &[usize],
        values: &[f32],
        plane: &Plane,
    ) -> (usize, usize, Vec<[u8; 4]>) {
        let (w, h, v) = extract(dims, values, plane);
        let threshold = self.settings.show_points.then_some(self.settings.threshold);
        (w, h, to_rgba(&v, threshold))
    }

    /// Puts pixels into texture `i` (2×2 tiled as set), updating it in place.
    fn set(&mut self, i: usize, ui: &egui::Ui, (w, h, px): (usize, usize, Vec<[u8; 4]>), key: Key) {
        let (w, h, px) = if self.settings.tile {
            tile_2x2(w, h, &px)
        } else {
            (w, h, px)
        };
        let bytes: Vec<u8> = px.into_iter().flatten().collect();
        let img = egui::ColorImage::from_rgba_unmultiplied([w, h], &bytes);
        super::widgets::upload(
            &mut self.textures[i],
            ui,
            if i == 0 { "slice" } else { "slice-b" },
            img,
        );
        self.keys[i] = Some(key);
    }

    fn controls(&mut self, plane: &mut Plane, ui: &mut egui::Ui, dims: &[usize]) {
        let n = dims.len();
        let s = &mut self.settings;
        ui.horizontal_wrapped(|ui| {
            if n >= 3 {
                for (i, label) in ["horizontal", "vertical"].into_iter().enumerate() {
                    let l = ui.label(label);
                    let mut a = plane.axes[i];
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
                    if a != plane.axes[i] {
                        let other = plane.axes[1 - i];
                        plane.axes[i] = a;
                        if a == other {
                            plane.axes[1 - i] = (0..n).find(|&k| k != a).unwrap_or(0);
                        }
                    }
                }
            }
            ui.checkbox(&mut s.fit, "fit");
            ui.checkbox(&mut s.tile, "tile 2×2");
            ui.checkbox(&mut s.show_points, "point set below");
        });
        // Sliders on rows of their own: a tile may be narrow.
        for axis in plane.slider_axes(n) {
            let name = axis_name(axis).to_string();
            ui.add(egui::Slider::new(&mut plane.fixed[axis], 0..=dims[axis] - 1).text(name));
        }
        if !s.fit {
            ui.add(egui::Slider::new(&mut s.zoom, 1.0..=16.0).text("zoom"));
        }
        if s.show_points {
            ui.add(egui::Slider::new(&mut s.threshold, 0.0..=1.0).text("threshold"));
        }
        ui.label(shown_label(plane, dims));
    }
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
