//! Top bar: File (open, recent), View (which panels), and the status line with what the
//! live views cost while a generation runs.

use eframe::egui;

use crate::ctx::{Action, ViewCtx};
use crate::settings::Settings;
use crate::slot::{A, B};

/// Draws the menu and status line.
pub fn show(settings: &mut Settings, ctx: &ViewCtx, ui: &mut egui::Ui) -> Vec<Action> {
    let mut actions = Vec::new();
    egui::Panel::top("menu").show(ui, |ui| {
        egui::MenuBar::new().ui(ui, |ui| {
            ui.menu_button("File", |ui| {
                if ui.button("Open…").clicked() {
                    actions.push(Action::OpenDialog(A));
                    ui.close();
                }
                if ui.button("Open B (compare)…").clicked() {
                    actions.push(Action::OpenDialog(B));
                    ui.close();
                }
                if ctx.slots[B].shown.is_some() && ui.button("Close B").clicked() {
                    actions.push(Action::CloseB);
                    ui.close();
                }
                if !settings.recent.is_empty() {
                    ui.separator();
                    for p in &settings.recent {
                        if ui.button(p.display().to_string()).clicked() {
                            actions.push(Action::Open(A, p.clone()));
                            ui.close();
                        }
                    }
                }
            });
            ui.menu_button("View", |ui| {
                let p = &mut settings.panels;
                ui.checkbox(&mut p.generate, "Generation panel");
                ui.checkbox(&mut p.dft, "DFT");
                ui.checkbox(&mut p.spectrum, "Spectrum and autocorrelation");
                ui.checkbox(&mut p.histogram, "Histogram");
                ui.checkbox(&mut p.convergence, "Convergence");
            });
            ui.separator();
            // Quick toggles, also what the tests click.
            let p = &mut settings.panels;
            ui.toggle_value(&mut p.dft, "DFT");
            ui.toggle_value(&mut p.spectrum, "Spectrum");
            ui.toggle_value(&mut p.histogram, "Histogram");
            ui.toggle_value(&mut p.convergence, "Convergence");
        });
        ui.horizontal(|ui| status(ctx, ui, &mut actions));
    });
    actions
}

fn status(ctx: &ViewCtx, ui: &mut egui::Ui, actions: &mut Vec<Action>) {
    let size = |d: &[usize]| {
        d.iter()
            .map(|d| d.to_string())
            .collect::<Vec<_>>()
            .join("×")
    };
    if let Some((p, _)) = &ctx.slots[A].loading {
        ui.spinner();
        ui.label(format!("loading {}", p.display()));
    } else if let Some(s) = ctx.a() {
        let mut text = format!("{} — {}", s.name, size(s.mask.dims()));
        if let Some(b) = &ctx.slots[B].shown {
            text = format!("A: {text} · B: {} — {}", b.name, size(b.mask.dims()));
        }
        ui.label(text);
    } else if ctx.generation.is_none() {
        ui.label("no mask: File → Open, drop a file here, or generate one");
    }
    if let Some(g) = ctx.generation.filter(|g| g.running()) {
        let cost = ctx.live_cost.map_or("measuring".to_string(), |c| {
            format!("{:.0} % CPU", 100.0 * c)
        });
        ui.label(format!("generating {} · live views: {cost}", size(&g.dims)))
            .on_hover_text(
                "CPU time of the UI thread and the live analyses per second, over the last \
             3 s; they run below the generator's priority",
            );
    }
    if let Some(e) = ctx.error {
        ui.colored_label(egui::Color32::from_rgb(220, 60, 60), format!("error: {e}"));
        if ui.small_button("dismiss").clicked() {
            actions.push(Action::DismissError);
        }
    }
    if let Some(n) = ctx.notice {
        ui.label(n);
    }
}
