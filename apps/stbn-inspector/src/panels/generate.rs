//! Left panel: set up a generator, start and cancel it, watch its progress and rate, and
//! save the result in any stbn-io format.

use std::path::{Path, PathBuf};

use crossbeam_channel::{Receiver, bounded};
use eframe::egui;
use egui_plot::{Line, Plot};

use crate::ctx::{Action, ViewCtx};
use crate::generation::LiveStatus;
use crate::settings::SaveSettings;
use crate::slot::Shown;
use crate::{GenKind, GeneratorSettings};

/// Draws the panel.
pub fn show(
    g: &mut GeneratorSettings,
    save: &mut SaveSettings,
    ctx: &ViewCtx,
    can_save: bool,
    ui: &mut egui::Ui,
) -> Vec<Action> {
    let mut actions = Vec::new();
    egui::Panel::left("generate")
        .default_size(300.0)
        .show(ui, |ui| {
            egui::ScrollArea::vertical().show(ui, |ui| {
                ui.heading("Generate");
                settings(g, ctx, ui, &mut actions);
                ui.separator();
                status(ctx, ui);
                ui.separator();
                save_ui(save, ctx, can_save, ui, &mut actions);
            });
        });
    actions
}

fn settings(
    g: &mut GeneratorSettings,
    ctx: &ViewCtx,
    ui: &mut egui::Ui,
    actions: &mut Vec<Action>,
) {
    let running = ctx.generation.is_some_and(|g| g.running());
    egui::Grid::new("gen-settings")
        .num_columns(2)
        .show(ui, |ui| {
            let l = ui.label("kind");
            egui::ComboBox::from_id_salt("kind")
                .selected_text(g.kind.label())
                .show_ui(ui, |ui| {
                    for k in GenKind::ALL {
                        ui.selectable_value(&mut g.kind, k, k.label());
                    }
                })
                .response
                .labelled_by(l.id);
            ui.end_row();
            let l = ui.label("size");
            ui.text_edit_singleline(&mut g.size).labelled_by(l.id);
            ui.end_row();
            if g.kind == GenKind::Stbn {
                let l = ui.label("groups");
                ui.add(egui::TextEdit::singleline(&mut g.groups).hint_text("default"))
                    .labelled_by(l.id);
                ui.end_row();
                let l = ui.label("density");
                ui.add(
                    egui::DragValue::new(&mut g.density)
                        .range(0.001..=0.5)
                        .speed(0.005),
                )
                .labelled_by(l.id);
                ui.end_row();
            }
            if g.kind == GenKind::Fast {
                for (label, field) in [
                    ("spatial filter", &mut g.filter_xy),
                    ("temporal filter", &mut g.filter_z),
                    ("combine", &mut g.combine),
                ] {
                    let l = ui.label(label);
                    ui.text_edit_singleline(field).labelled_by(l.id);
                    ui.end_row();
                }
            }
            if g.kind == GenKind::Vec2 {
                let l = ui.label("time budget s");
                ui.add(
                    egui::DragValue::new(&mut g.time_budget)
                        .range(0.1..=3600.0)
                        .speed(0.1),
                )
                .labelled_by(l.id);
                ui.end_row();
            }
            if g.kind != GenKind::Fast {
                let l = ui.label("σ");
                ui.add(
                    egui::DragValue::new(&mut g.sigma)
                        .range(0.05..=100.0)
                        .speed(0.05),
                )
                .labelled_by(l.id);
                ui.end_row();
            }
            let l = ui.label("seed");
            ui.add(egui::DragValue::new(&mut g.seed)).labelled_by(l.id);
            ui.end_row();
        });
    ui.horizontal(|ui| {
        if ui
            .add_enabled(!running, egui::Button::new("Start"))
            .clicked()
        {
            actions.push(Action::StartGeneration);
        }
        if ui
            .add_enabled(running, egui::Button::new("Cancel"))
            .clicked()
        {
            actions.push(Action::CancelGeneration);
        }
    });
}

fn status(ctx: &ViewCtx, ui: &mut egui::Ui) {
    let Some(g) = ctx.generation else {
        ui.label("not started");
        return;
    };
    let state = match &g.status {
        LiveStatus::Running => "running".to_string(),
        LiveStatus::Finished => "finished".to_string(),
        LiveStatus::Cancelled => "cancelled".to_string(),
        LiveStatus::Failed(e) => format!("failed: {e}"),
    };
    ui.label(format!("status: {state}"));
    if let Some(p) = g.phase {
        ui.label(format!("phase: {}", p.name()));
    }
    let frac = g.done as f32 / g.total.max(1) as f32;
    ui.add(egui::ProgressBar::new(frac).text(format!("{} / {} cells", g.done, g.total)));
    ui.label(format!(
        "{:.2} M cells/s · elapsed {:.1} s{}",
        g.rate() / 1e6,
        g.seconds(),
        g.remaining()
            .map_or(String::new(), |r| format!(" · remaining {r:.1} s"))
    ));
    if let Some(t) = g.generator_time {
        ui.label(format!("generator's own time {:.3} s", t.as_secs_f64()));
    }
    if let Some(a) = g.after_cancel {
        ui.label(format!(
            "stopped {} report(s), {} cells after Cancel",
            a.reports, a.units
        ));
    }
    if !g.energy.is_empty() {
        ui.label("energy against seconds (error against run time)");
        Plot::new("energy-curve")
            .height(140.0)
            .allow_drag(false)
            .allow_zoom(false)
            .allow_scroll(false)
            .show(ui, |p| {
                p.line(Line::new("energy", g.energy.clone()));
            });
        return;
    }
    ui.label("fraction done against seconds");
    Plot::new("progress-curve")
        .height(140.0)
        .allow_drag(false)
        .allow_zoom(false)
        .allow_scroll(false)
        .include_y(0.0)
        .include_y(1.0)
        .show(ui, |p| {
            p.line(Line::new("done", g.curve.clone()));
        });
}

fn save_ui(
    save: &mut SaveSettings,
    ctx: &ViewCtx,
    can_save: bool,
    ui: &mut egui::Ui,
    actions: &mut Vec<Action>,
) {
    ui.label("Save the mask shown");
    ui.horizontal(|ui| {
        let l = ui.label("format");
        egui::ComboBox::from_id_salt("save-format")
            .selected_text(save.format.name())
            .show_ui(ui, |ui| {
                for f in stbn_io::Format::all() {
                    ui.selectable_value(&mut save.format, f, f.name());
                }
            })
            .response
            .labelled_by(l.id);
    });
    ui.horizontal(|ui| {
        let l = ui.label("folder");
        ui.text_edit_singleline(&mut save.dir).labelled_by(l.id);
    });
    let can = ctx.a().is_some() && can_save;
    if ui.add_enabled(can, egui::Button::new("Save")).clicked() {
        actions.push(Action::Save(save.format, PathBuf::from(save.dir.trim())));
    }
    if !can_save {
        ui.spinner();
    }
}

/// Writes `s` in `format` into `dir` on a worker thread.
pub(crate) fn save(
    s: &Shown,
    format: stbn_io::Format,
    dir: PathBuf,
) -> Receiver<Result<String, String>> {
    let (mask, ranks) = (s.mask.clone(), s.ranks.clone());
    let (tx, rx) = bounded(1);
    std::thread::spawn(move || {
        let _ = tx.send(write(&dir, format, &mask, ranks.as_ref()));
    });
    rx
}

fn write(
    dir: &Path,
    format: stbn_io::Format,
    mask: &stbn_core::ScalarMask,
    ranks: Option<&stbn_core::Ranks>,
) -> Result<String, String> {
    let size: Vec<String> = mask.dims().iter().map(|d| d.to_string()).collect();
    let stem = format!("stbn_{}", size.join("x"));
    let (files, content) = match ranks {
        Some(r) => (
            stbn_io::write_ranks(dir, &stem, r, format),
            stbn_io::Content::Ranks,
        ),
        None => (
            stbn_io::write_values(dir, &stem, mask, format),
            stbn_io::Content::Values,
        ),
    };
    let files = files.map_err(|e| e.to_string())?;
    let kind = if ranks.is_some() { "scalar" } else { "values" };
    let m = stbn_io::Manifest {
        algorithm: "saved by stbn-inspector".into(),
        ..stbn_io::Manifest::new(kind, mask.dims(), content, format, files.clone())
    };
    m.write(&dir.join(stbn_io::MANIFEST_NAME))
        .map_err(|e| e.to_string())?;
    Ok(format!(
        "saved {} file(s) to {}",
        files.len(),
        dir.display()
    ))
}
