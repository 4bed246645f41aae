//! Top bar: File (open, recent), View (which panels), and the status line.

use eframe::egui;

use crate::Inspector;

pub fn show(app: &mut Inspector, ui: &mut egui::Ui) {
    egui::Panel::top("menu").show(ui, |ui| {
        egui::MenuBar::new().ui(ui, |ui| {
            ui.menu_button("File", |ui| {
                if ui.button("Open…").clicked() {
                    app.open_dialog = Some(String::new());
                    app.open_as_b = false;
                    ui.close();
                }
                if ui.button("Open B (compare)…").clicked() {
                    app.open_dialog = Some(String::new());
                    app.open_as_b = true;
                    ui.close();
                }
                if app.b.is_some() && ui.button("Close B").clicked() {
                    app.close_b();
                    ui.close();
                }
                let recent = app.settings.recent.clone();
                if !recent.is_empty() {
                    ui.separator();
                    for p in recent {
                        if ui.button(p.display().to_string()).clicked() {
                            app.open(&p);
                            ui.close();
                        }
                    }
                }
            });
            ui.menu_button("View", |ui| {
                let p = &mut app.settings.panels;
                ui.checkbox(&mut p.generate, "Generation panel");
                ui.checkbox(&mut p.dft, "DFT");
                ui.checkbox(&mut p.spectrum, "Spectrum and autocorrelation");
                ui.checkbox(&mut p.histogram, "Histogram");
                ui.checkbox(&mut p.convergence, "Convergence");
            });
            ui.separator();
            // Quick toggles, also what the tests click.
            ui.toggle_value(&mut app.settings.panels.dft, "DFT");
            ui.toggle_value(&mut app.settings.panels.spectrum, "Spectrum");
            ui.toggle_value(&mut app.settings.panels.histogram, "Histogram");
            ui.toggle_value(&mut app.settings.panels.convergence, "Convergence");
        });
        ui.horizontal(|ui| {
            if let Some((p, _)) = &app.loading {
                ui.spinner();
                ui.label(format!("loading {}", p.display()));
            } else if let Some(s) = &app.shown {
                let size = |d: &[usize]| {
                    d.iter()
                        .map(|d| d.to_string())
                        .collect::<Vec<_>>()
                        .join("×")
                };
                let mut text = format!("{} — {}", s.name, size(s.mask.dims()));
                if let Some(b) = &app.b {
                    text = format!("A: {text} · B: {} — {}", b.name, size(b.mask.dims()));
                }
                ui.label(text);
            } else {
                ui.label("no mask: File → Open, drop a file here, or generate one");
            }
            if let Some(e) = app.error.clone() {
                ui.colored_label(egui::Color32::from_rgb(220, 60, 60), format!("error: {e}"));
                if ui.small_button("dismiss").clicked() {
                    app.error = None;
                }
            }
            if let Some(n) = app.notice.clone() {
                ui.label(n);
            }
        });
    });
}
