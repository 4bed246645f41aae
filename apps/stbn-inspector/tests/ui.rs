//! The inspector driven through egui_kittest: open a mask, move the slice slider, switch to
//! the DFT view, start and cancel a live generation, open a corrupt file.

mod common;

use std::time::Duration;

use common::{harness, small_mask, step_until, temp};
use eframe::egui;
use egui_kittest::kittest::Queryable;
use stbn_inspector::{GenKind, Inspector, LiveStatus, Settings};

#[test]
fn open_a_mask_move_the_slider_and_see_the_slice_change() {
    let dir = temp("slider");
    let path = small_mask(&dir);
    let mut app = Inspector::new(Settings::default());
    app.open(&path);
    let mut h = harness(app);
    step_until(&mut h, Duration::from_secs(10), |a| a.mask_dims().is_some());
    assert_eq!(h.state().mask_dims(), Some(&[16usize, 16, 4][..]));
    h.get_by_label("showing x×y at z 0");
    // Focus the z slider and press the right arrow: the next slice is shown.
    let slider = h.get_by_role_and_label(egui::accesskit::Role::Slider, "z");
    slider.focus();
    h.step();
    h.key_press(egui::Key::ArrowRight);
    h.run_steps(2);
    assert_eq!(h.state().slice_indices()[2], 1);
    h.get_by_label("showing x×y at z 1");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_dft_view_computes_off_the_ui_thread_and_shows_its_images() {
    let dir = temp("dft");
    let path = small_mask(&dir);
    let mut app = Inspector::new(Settings::default());
    app.open(&path);
    let mut h = harness(app);
    step_until(&mut h, Duration::from_secs(10), |a| a.mask_dims().is_some());
    // Every tile is open by default: the DFT planes compute on their threads and show.
    h.get_by_label("DFT XY");
    step_until(&mut h, Duration::from_secs(20), |a| a.jobs_running() == 0);
    h.get_by_label("DFT XZ");
    h.get_by_label("DFT YZ");
    assert!(h.query_by_label_contains("computing").is_none());
    // The toolbar's toggle hides the tile.
    h.get_by_role_and_label(egui::accesskit::Role::Button, "DFT")
        .click();
    h.run_steps(3);
    assert!(h.query_by_label("DFT XY").is_none());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_live_generation_starts_streams_and_stops_within_a_few_reports_of_cancel() {
    let mut settings = Settings::default();
    settings.generator.kind = GenKind::Stbn;
    settings.generator.size = "128x128x64".into();
    let mut h = harness(Inspector::new(settings));
    h.run_steps(2);
    h.get_by_label("Start").click();
    h.step();
    assert_eq!(h.state().live_status(), Some(&LiveStatus::Running));
    // Until progress has streamed in (ranks, not seconds).
    step_until(&mut h, Duration::from_secs(60), |a| {
        a.generation_done().is_some_and(|d| d > 0) || a.live_status() != Some(&LiveStatus::Running)
    });
    assert_eq!(
        h.state().live_status(),
        Some(&LiveStatus::Running),
        "finished before Cancel"
    );
    h.get_by_label("status: running");
    h.get_by_label("Cancel").click();
    step_until(&mut h, Duration::from_secs(60), |a| {
        a.live_status() != Some(&LiveStatus::Running)
    });
    assert_eq!(h.state().live_status(), Some(&LiveStatus::Cancelled));
    // The observer sees the flag at its next event, so at most the report that saw it goes
    // out; ignoring Cancel would send one per 1024 of the other ~1 M cells. (The cells
    // counted after Cancel include phase 1's removals on the thread beside, at the pace the
    // scheduler gives it, so they bound nothing.)
    let after = h.state().after_cancel().expect("counted");
    assert!(after.reports <= 1, "{after:?} after Cancel");
    h.get_by_label("status: cancelled");
    h.get_by_label_contains("cells after Cancel");
}

#[test]
fn a_small_generation_finishes_and_becomes_the_mask_shown() {
    let mut settings = Settings::default();
    settings.generator.size = "16x16x4".into();
    let mut h = harness(Inspector::new(settings));
    h.run_steps(2);
    h.get_by_label("Start").click();
    step_until(&mut h, Duration::from_secs(10), |a| a.mask_dims().is_some());
    assert_eq!(h.state().live_status(), Some(&LiveStatus::Finished));
    h.get_by_label("status: finished");
    h.get_by_label("showing x×y at z 0");
}

#[test]
fn a_corrupt_file_shows_an_error_instead_of_crashing() {
    let dir = temp("corrupt");
    let bad = dir.join("broken.png");
    std::fs::write(&bad, b"\x89PNG\r\n\x1a\nthis is not a png").unwrap();
    let mut app = Inspector::new(Settings::default());
    app.open(&bad);
    let mut h = harness(app);
    step_until(&mut h, Duration::from_secs(10), |a| !a.is_loading());
    let err = h.state().error().expect("an error").to_string();
    assert!(err.contains("broken.png"), "{err}");
    h.get_by_label_contains("error: cannot open");
    assert!(h.state().mask_dims().is_none());
    // A bad generator setting is an error message too.
    h.state_mut().settings.generator.size = "0x16".into();
    h.get_by_label("Start").click();
    h.step();
    assert!(h.state().error().unwrap().contains("size 0"));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_swap_optimizer_runs_to_its_time_budget_and_plots_its_energy() {
    let mut settings = Settings::default();
    settings.generator.kind = GenKind::Vec2;
    settings.generator.size = "16x16x4".into();
    settings.generator.time_budget = 0.3;
    let mut h = harness(Inspector::new(settings));
    h.run_steps(2);
    h.get_by_label("time budget s");
    h.get_by_label("Start").click();
    step_until(&mut h, Duration::from_secs(20), |a| a.mask_dims().is_some());
    assert_eq!(h.state().live_status(), Some(&LiveStatus::Finished));
    h.get_by_label("energy against seconds (error against run time)");
    h.get_by_label("showing x×y at z 0");
}

#[test]
fn a_filter_adapted_mask_starts_from_the_panel_and_bad_filters_are_refused() {
    let mut settings = Settings::default();
    settings.generator.kind = GenKind::Fast;
    settings.generator.size = "16x16x8".into();
    let mut h = harness(Inspector::new(settings));
    h.run_steps(2);
    h.get_by_label("spatial filter");
    h.get_by_label("combine");
    h.get_by_label("Start").click();
    step_until(&mut h, Duration::from_secs(20), |a| a.mask_dims().is_some());
    assert_eq!(h.state().live_status(), Some(&LiveStatus::Finished));
    assert_eq!(h.state().mask_dims(), Some(&[16usize, 16, 8][..]));
    h.state_mut().settings.generator.filter_z = "ema:2".into();
    h.get_by_label("Start").click();
    h.step();
    assert!(h.state().error().unwrap().contains("ema:2"));
}
