//! File → Open: a path field (folders, strip PNGs, .npy, manifest.json) and the recent list.

use std::path::PathBuf;

use eframe::egui;

use crate::Inspector;

pub fn show(app: &mut Inspector, ctx: &egui::Context) {
    let Some(mut text) = app.open_dialog.take() else {
        return;
    };
    let mut open = true;
    let mut chosen: Option<PathBuf> = None;
    let title = if app.open_as_b {
        "Open mask B (compare)"
    } else {
        "Open mask"
    };
    egui::Window::new(title).open(&mut open).show(ctx, |ui| {
        let l = ui.label("A folder of slices, a strip PNG, a .npy file or a manifest.json:");
        let r = ui
            .add(
                egui::TextEdit::singleline(&mut text)
                    .hint_text("path")
                    .desired_width(400.0),
            )
            .labelled_by(l.id);
        let enter = r.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter));
        if ui.button("Open").clicked() || enter {
            chosen = Some(PathBuf::from(text.trim()));
        }
        if !app.settings.recent.is_empty() {
            ui.separator();
            ui.label("Recent:");
            for p in &app.settings.recent {
                if ui.link(p.display().to_string()).clicked() {
                    chosen = Some(p.clone());
                }
            }
        }
    });
    match chosen {
        Some(p) if app.open_as_b => app.open_b(&p),
        Some(p) => app.open(&p),
        None if open => app.open_dialog = Some(text),
        None => {}
    }
}
