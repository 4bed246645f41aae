//! The scenes player: a scene of the supplement rendered frame by frame with two noises
//! side by side — the frame, the Monte Carlo mean and the EMA, and their error against
//! frames growing as frames are added — on a worker thread.

use eframe::egui;
use egui_plot::{Legend, Line, Plot};
use stbn_scenes::{Noise, SceneName};

use crate::Inspector;
use crate::scene_player::ScenePlayer;

/// Scenes that play frame by frame.
fn scenes() -> impl Iterator<Item = SceneName> {
    SceneName::ALL
        .into_iter()
        .filter(|s| *s != SceneName::HeitzBelcour)
}

pub fn ui(app: &mut Inspector, ui: &mut egui::Ui) {
    // The tile, before any wide row can stretch the ui.
    let tile = ui.max_rect();
    let s = &mut app.settings.player;
    let scene = scenes()
        .find(|x| x.name() == s.scene)
        .unwrap_or(SceneName::Transparency);
    let noises = scene.default_noises();
    ui.horizontal_wrapped(|ui| {
        let l = ui.label("scene");
        egui::ComboBox::from_id_salt("scene")
            .selected_text(scene.name())
            .show_ui(ui, |ui| {
                for x in scenes() {
                    ui.selectable_value(&mut s.scene, x.name().to_string(), x.name());
                }
            })
            .response
            .labelled_by(l.id);
        ui.add(egui::Slider::new(&mut s.size, 16..=128).text("size"));
    });
    ui.horizontal_wrapped(|ui| {
        for (i, label) in ["noise A", "noise B"].into_iter().enumerate() {
            if !noises.contains(&s.noises[i].as_str()) {
                s.noises[i] = noises[if i == 0 { 0 } else { noises.len() - 1 }].to_string();
            }
            let l = ui.label(label);
            egui::ComboBox::from_id_salt(label)
                .selected_text(s.noises[i].clone())
                .show_ui(ui, |ui| {
                    for &n in noises {
                        ui.selectable_value(&mut s.noises[i], n.to_string(), n);
                    }
                })
                .response
                .labelled_by(l.id);
        }
    });
    ui.add(egui::Label::new(scene.description()).wrap());
    ui.horizontal(|ui| {
        if ui.button("Load scene").clicked() {
            let noises: Vec<Noise> = s
                .noises
                .iter()
                .filter_map(|n| n.parse().ok().map(Noise::Kind))
                .collect();
            app.player = Some(ScenePlayer::start(
                scene,
                noises,
                s.size,
                Inspector::repaint(ui.ctx()),
            ));
            app.playing = false;
        }
        let Some(p) = app.player.as_mut() else {
            return;
        };
        if ui.button("Step").clicked() {
            p.advance(1);
        }
        if ui.button("Step 10").clicked() {
            p.advance(10);
        }
        let label = if app.playing { "Pause" } else { "Play" };
        if ui.button(label).clicked() {
            app.playing = !app.playing;
        }
        ui.label(format!("frame {}", p.frames()));
    });
    let Some(p) = app.player.as_mut() else {
        ui.label("choose a scene and two noises, then Load scene");
        return;
    };
    p.poll();
    if app.playing {
        if p.idle() {
            p.advance(1);
        }
        ui.ctx().request_repaint();
    }
    let update = match &p.latest {
        None => {
            super::computing(ui, "the scene's masks and truth");
            return;
        }
        Some(Err(e)) => {
            ui.label(format!("cannot play: {e}"));
            return;
        }
        Some(Ok(u)) => u,
    };
    if !p.textures_fresh {
        let ctx = ui.ctx();
        let tex = |name: String, pic: &crate::scene_player::Picture| {
            let img = egui::ColorImage::from_rgb(pic.size, &pic.rgb);
            ctx.load_texture(name, img, egui::TextureOptions::NEAREST)
        };
        let mut t = vec![tex("truth".into(), &update.truth)];
        for (r, (_, pics)) in update.rows.iter().enumerate() {
            for (k, pic) in pics.iter().enumerate() {
                t.push(tex(format!("scene-{r}-{k}"), pic));
            }
        }
        p.textures = t;
        p.textures_fresh = true;
    }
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
            for k in 0..3 {
                if let Some(t) = p.textures.get(1 + 3 * r + k) {
                    ui.add(egui::Image::new((t.id(), egui::vec2(side, side))));
                }
            }
            if r == 0 {
                ui.add(egui::Image::new((
                    p.textures[0].id(),
                    egui::vec2(side, side),
                )));
            }
            ui.end_row();
        }
    });
    ui.label("RMSE against the truth (log10) against frames (log2)");
    Plot::new("scene-rmse")
        .height(plot_h)
        .width(tile.width() - 8.0)
        .custom_x_axes(super::x_axis("log2 frames"))
        .legend(Legend::default())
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
}
