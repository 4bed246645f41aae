//! The scenes player: a scene of the supplement rendered frame by frame with two noises
//! side by side — the frame, the Monte Carlo mean and the EMA, and their error against
//! frames growing as frames are added — on a worker thread.

use eframe::egui;
use egui_plot::{Corner, Legend, Line, Plot};
use serde::{Deserialize, Serialize};
use stbn_scenes::{Noise, NoiseKind, SCENES, Scene};

use crate::budget::Wake;
use crate::ctx::{Action, ViewCtx};
use crate::layout::Pane;
use crate::scene_player::{Picture, PlayerWorker};

/// The player's choices (persisted by name).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct PlayerSettings {
    /// The scene.
    #[serde(with = "crate::named::scene")]
    pub scene: &'static dyn Scene,
    /// The two noises compared.
    #[serde(with = "crate::named::noises")]
    pub noises: [NoiseKind; 2],
    /// Image width and height.
    pub size: usize,
}

impl Default for PlayerSettings {
    fn default() -> Self {
        Self {
            scene: SCENES[0],
            noises: [NoiseKind::White, NoiseKind::Stbn],
            size: 64,
        }
    }
}

/// Scenes that play frame by frame.
pub fn playable() -> impl Iterator<Item = &'static dyn Scene> {
    SCENES.iter().copied().filter(|s| s.frame_by_frame())
}

/// The scenes player tile.
#[derive(Default)]
pub struct ScenesPlayer {
    /// Scene, noises and size.
    pub settings: PlayerSettings,
    /// The worker, once a scene is loaded.
    pub worker: Option<PlayerWorker>,
    /// Whether it plays.
    pub playing: bool,
    /// Load and play at the next frame.
    pub play_soon: bool,
    /// Textures of the latest answer (truth, then three per noise), updated in place.
    textures: Vec<Option<egui::TextureHandle>>,
}

impl ScenesPlayer {
    /// Loads the scene set up and starts the worker.
    fn load(&mut self, ui: &egui::Ui, play: bool) {
        let s = &self.settings;
        let noises = s.noises.iter().map(|&k| Noise::Kind(k)).collect();
        self.worker = Some(PlayerWorker::start(
            s.scene,
            noises,
            s.size,
            Wake::of(ui.ctx()),
        ));
        self.playing = play;
    }

    /// Draws the tile.
    pub fn ui(&mut self, ctx: &ViewCtx, ui: &mut egui::Ui) -> Vec<Action> {
        let mut actions = Vec::new();
        // The tile, before any wide row can stretch the ui.
        let tile = ui.max_rect();
        if std::mem::take(&mut self.play_soon) {
            self.load(ui, true);
            actions.push(Action::ShowPane(Pane::Scenes));
        }
        let choices = self.settings.scene.default_noises();
        self.pickers(ui, &choices);
        ui.add(egui::Label::new(self.settings.scene.description()).wrap());
        ui.horizontal(|ui| {
            if ui.button("Load scene").clicked() {
                self.load(ui, false);
            }
            let Some(p) = self.worker.as_mut() else {
                return;
            };
            if ui.button("Step").clicked() {
                p.advance(1);
            }
            if ui.button("Step 10").clicked() {
                p.advance(10);
            }
            let label = if self.playing { "Pause" } else { "Play" };
            if ui.button(label).clicked() {
                self.playing = !self.playing;
            }
            ui.label(format!("frame {}", p.frames()));
        });
        let Some(p) = self.worker.as_mut() else {
            ui.label("choose a scene and two noises, then Load scene");
            return actions;
        };
        p.poll();
        if self.playing {
            if p.idle() {
                p.advance(1);
            }
            ui.ctx().request_repaint();
        }
        let update = match &p.latest {
            None => {
                super::widgets::computing(ctx, ui, "the scene's masks and truth");
                return actions;
            }
            Some(Err(e)) => {
                ui.label(format!("cannot play: {e}"));
                return actions;
            }
            Some(Ok(u)) => u,
        };
        if std::mem::take(&mut p.fresh) {
            let mut pics: Vec<&Picture> = vec![&update.truth];
            pics.extend(update.rows.iter().flat_map(|(_, p)| p.iter()));
            self.textures.resize(pics.len(), None);
            for (k, (pic, tex)) in pics.into_iter().zip(&mut self.textures).enumerate() {
                let img = egui::ColorImage::from_rgb(pic.size, &pic.rgb);
                super::widgets::upload(tex, ui, &format!("scene-{k}"), img);
            }
        }
        let tex = |k: usize| {
            self.textures
                .get(k)
                .and_then(|t| t.as_ref())
                .map(|t| t.id())
        };
        let plot_h = (tile.height() * 0.3).max(80.0);
        let side = ((tile.width() - 90.0) / 4.0)
            .min((tile.bottom() - ui.cursor().top() - plot_h - 60.0) / 2.0)
            .max(24.0);
        egui::Grid::new("scene-grid").show(ui, |ui| {
            ui.label("");
            for h in ["frame", "Monte Carlo mean", "EMA", "truth"] {
                ui.label(h);
            }
            ui.end_row();
            for (r, (name, _)) in update.rows.iter().enumerate() {
                ui.label(name);
                let cells = (0..3).map(|k| 1 + 3 * r + k).chain((r == 0).then_some(0));
                for id in cells.filter_map(tex) {
                    ui.add(egui::Image::new((id, egui::vec2(side, side))));
                }
                ui.end_row();
            }
        });
        ui.label("RMSE against the truth (log10) against frames (log2)");
        Plot::new("scene-rmse")
            .height(plot_h)
            .width(tile.width() - 8.0)
            .custom_x_axes(super::widgets::x_axis("log2 frames"))
            .legend(Legend::default().position(Corner::LeftBottom))
            .show(ui, |plot| {
                for (name, mc, ema) in &update.curves {
                    for (what, ys) in [("MC", mc), ("EMA", ema)] {
                        let pts: Vec<[f64; 2]> = ys
                            .iter()
                            .enumerate()
                            .filter(|(_, y)| **y > 0.0)
                            .map(|(k, y)| [((k + 1) as f64).log2(), y.log10()])
                            .collect();
                        plot.line(Line::new(format!("{name} {what}"), pts));
                    }
                }
            });
        actions
    }

    /// The scene, size and noise pickers.
    fn pickers(&mut self, ui: &mut egui::Ui, choices: &[NoiseKind]) {
        let s = &mut self.settings;
        ui.horizontal_wrapped(|ui| {
            let l = ui.label("scene");
            egui::ComboBox::from_id_salt("scene")
                .selected_text(s.scene.name())
                .show_ui(ui, |ui| {
                    for x in playable() {
                        ui.selectable_value(&mut s.scene, x, x.name());
                    }
                })
                .response
                .labelled_by(l.id);
            ui.add(egui::Slider::new(&mut s.size, 16..=128).text("size"));
        });
        ui.horizontal_wrapped(|ui| {
            for (i, label) in ["noise A", "noise B"].into_iter().enumerate() {
                if !choices.contains(&s.noises[i]) {
                    s.noises[i] = choices[if i == 0 { 0 } else { choices.len() - 1 }];
                }
                let l = ui.label(label);
                egui::ComboBox::from_id_salt(label)
                    .selected_text(s.noises[i].name())
                    .show_ui(ui, |ui| {
                        for &n in choices {
                            ui.selectable_value(&mut s.noises[i], n, n.name());
                        }
                    })
                    .response
                    .labelled_by(l.id);
            }
        });
    }
}
