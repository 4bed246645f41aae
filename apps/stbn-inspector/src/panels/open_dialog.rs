//! File → Open: a path field (folders, strip PNGs, .npy, manifest.json) and the recent list.

use std::path::PathBuf;

use eframe::egui;

use crate::ctx::Action;
use crate::slot::B;

/// The open dialog, for one slot.
pub struct OpenDialog {
    text: String,
    slot: usize,
}

impl OpenDialog {
    /// An empty dialog opening into `slot`.
    pub fn new(slot: usize) -> Self {
        Self {
            text: String::new(),
            slot,
        }
    }

    /// Draws it; returns whether it stays open and the file chosen.
    pub fn show(&mut self, recent: &[PathBuf], ctx: &egui::Context) -> (bool, Option<Action>) {
        let mut open = true;
        let mut chosen: Option<PathBuf> = None;
        let title = if self.slot == B {
            "Open mask B (compare)"
        } else {
            "Open mask"
        };
        egui::Window::new(title).open(&mut open).show(ctx, |ui| {
            let l = ui.label("A folder of slices, a strip PNG, a .npy file or a manifest.json:");
            let r = ui
                .add(
                    egui::TextEdit::singleline(&mut self.text)
                        .hint_text("path")
                        .desired_width(400.0),
                )
                .labelled_by(l.id);
            let enter = r.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter));
            if ui.button("Open").clicked() || enter {
                chosen = Some(PathBuf::from(self.text.trim()));
            }
            if !recent.is_empty() {
                ui.separator();
                ui.label("Recent:");
                for p in recent {
                    if ui.link(p.display().to_string()).clicked() {
                        chosen = Some(p.clone());
                    }
                }
            }
        });
        match chosen {
            Some(p) => (false, Some(Action::Open(self.slot, p))),
            None => (open, None),
        }
    }
}
