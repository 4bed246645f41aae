//! The dashboard: the layout persists across a restart, the live views are served during a
//! generation one analysis at a time, any plane of a 4-D mask can be chosen, an idle window
//! asks for no repaint, A/B, vector masks and the scenes player.

mod common;

use std::time::{Duration, Instant};

use common::{harness, mask_of, step_until, temp};
use eframe::egui;
use egui_kittest::kittest::Queryable;
use stbn_inspector::{Inspector, LiveStatus, Pane, Settings, Stored, is_visible};

#[test]
fn the_layout_and_hidden_tiles_persist_across_a_restart() {
    let mut h = harness(Inspector::new(Settings::default()));
    h.run_steps(2);
    for p in Pane::ALL {
        assert!(is_visible(&h.state().settings.layout, p), "{p:?} hidden");
    }
    // Hide the histogram from the toolbar, then "restart": what eframe stores, read back.
    h.get_by_role_and_label(egui::accesskit::Role::Button, "Histogram")
        .click();
    h.run_steps(2);
    assert!(!is_visible(&h.state().settings.layout, Pane::Histogram));
    h.state_mut().show_error("unrelated".into());
    let stored = serde_json::to_string(&h.state().stored()).unwrap();
    let restored: Stored = serde_json::from_str(&stored).unwrap();
    assert_eq!(restored, h.state().stored());
    assert_eq!(restored.settings.layout, h.state().settings.layout);
    let mut h2 = harness(Inspector::restore(restored));
    h2.run_steps(2);
    assert!(!is_visible(&h2.state().settings.layout, Pane::Histogram));
    assert!(is_visible(&h2.state().settings.layout, Pane::Spectrum));
    h2.get_by_label("Spectrum and autocorrelation");
    assert!(h2.query_by_label("Histogram of values").is_none());
}

#[test]
fn the_live_views_are_served_during_a_generation_one_analysis_at_a_time() {
    let mut settings = Settings::default();
    settings.generator.size = "256x256x32".into();
    let mut h = harness(Inspector::new(settings));
    h.run_steps(2);
    h.get_by_label("Start").click();
    h.step();
    assert_eq!(h.state().live_status(), Some(&LiveStatus::Running));
    let start = Instant::now();
    let (mut served_while_running, mut dft_while_running) = (false, false);
    while h.state().live_status() == Some(&LiveStatus::Running) {
        assert!(start.elapsed() < Duration::from_secs(120), "timed out");
        h.step();
        let (refreshes, ranked) = h.state().live_refreshes();
        let running = h.state().live_status() == Some(&LiveStatus::Running);
        if refreshes >= 2
            && ranked > 0
            && running
            && h.query_by_label("radial power of XY slices (white noise = 1)")
                .is_some()
            && h.query_all_by_label_contains("cells ranked")
                .next()
                .is_some()
        {
            served_while_running = true;
        }
        // The XY DFT of thinned planes: 2 of the 32 slices of 256x256.
        if running && h.query_by_label_contains("2 of 32 planes").is_some() {
            dft_while_running = true;
        }
        std::thread::sleep(Duration::from_millis(10));
    }
    assert!(served_while_running, "no live spectrum while generating");
    assert!(dft_while_running, "no thinned live DFT while generating");
    // The finished mask's own analyses replace the live ones.
    step_until(&mut h, Duration::from_secs(60), |a| a.jobs_running() == 0);
    assert!(h.query_by_label_contains("planes").is_none());
}

#[test]
fn an_idle_window_with_a_mask_open_asks_for_no_repaint() {
    let dir = temp("idle");
    let path = mask_of(&dir, &[16, 16, 4], "2Dx1D");
    let mut app = Inspector::new(Settings::default());
    app.open(&path);
    let mut h = harness(app);
    step_until(&mut h, Duration::from_secs(10), |a| a.mask_dims().is_some());
    step_until(&mut h, Duration::from_secs(30), |a| a.jobs_running() == 0);
    // egui's own settling frames (a layout change asks for one more).
    h.run_steps(4);
    assert!(h.query_by_label_contains("computing").is_none());
    assert!(!h.ctx.has_requested_repaint(), "an idle window repaints");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn any_plane_of_a_4d_mask_can_be_shown_and_its_zw_dft_is_drawn() {
    let dir = temp("plane4d");
    let path = mask_of(&dir, &[8, 8, 6, 5], "2Dx2D");
    let mut app = Inspector::new(Settings::default());
    app.open(&path);
    let mut h = harness(app);
    step_until(&mut h, Duration::from_secs(10), |a| a.mask_dims().is_some());
    h.get_by_label("showing x×y at z 0, w 0");
    h.get_by_label("DFT ZW");
    // Choose z across and w up: the x and y sliders appear.
    h.get_by_role_and_label(egui::accesskit::Role::ComboBox, "horizontal")
        .click();
    h.run_steps(2);
    // The open combo box's entry (a button; the slider of the same name is not).
    h.get_by_role_and_label(egui::accesskit::Role::Button, "z")
        .click();
    h.run_steps(2);
    h.get_by_role_and_label(egui::accesskit::Role::ComboBox, "vertical")
        .click();
    h.run_steps(2);
    h.get_by_role_and_label(egui::accesskit::Role::Button, "w")
        .click();
    h.run_steps(3);
    h.get_by_label("showing z×w at x 0, y 0");
    step_until(&mut h, Duration::from_secs(20), |a| a.jobs_running() == 0);
    assert!(h.query_by_label_contains("computing").is_none());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_second_mask_opens_beside_the_first_with_the_same_plane_and_views() {
    let dir = temp("ab");
    let a = mask_of(&dir.join("a"), &[16, 16, 4], "2Dx1D");
    let b = mask_of(&dir.join("b"), &[16, 16, 4], "3D");
    let mut app = Inspector::new(Settings::default());
    app.open(&a);
    let mut h = harness(app);
    step_until(&mut h, Duration::from_secs(10), |a| a.mask_dims().is_some());
    // File → Open B (compare)…, type the path, Open.
    h.get_by_label("File").click();
    h.run_steps(2);
    h.get_by_label("Open B (compare)…").click();
    h.run_steps(2);
    h.get_by_label("Open mask B (compare)");
    const FIELD: &str = "A folder of slices, a strip PNG, a .npy file or a manifest.json:";
    h.get_by_role_and_label(egui::accesskit::Role::TextInput, FIELD)
        .focus();
    h.step();
    h.get_by_role_and_label(egui::accesskit::Role::TextInput, FIELD)
        .type_text(&b.display().to_string());
    h.run_steps(2);
    h.get_by_label("Open").click();
    step_until(&mut h, Duration::from_secs(10), |a| a.b_dims().is_some());
    step_until(&mut h, Duration::from_secs(30), |a| a.jobs_running() == 0);
    h.run_steps(2);
    h.get_by_label("A: mask");
    h.get_by_label("B: mask");
    for plane in ["XY", "XZ", "YZ"] {
        h.get_by_label(&format!("A DFT {plane}"));
        h.get_by_label(&format!("B DFT {plane}"));
    }
    h.get_by_label_contains("· B: ");
    assert!(h.query_by_label_contains("computing").is_none());
    // One slider moves both: the plane is shared.
    let slider = h.get_by_role_and_label(egui::accesskit::Role::Slider, "z");
    slider.focus();
    h.step();
    h.key_press(egui::Key::ArrowRight);
    h.run_steps(3);
    h.get_by_label("showing x×y at z 1");
    assert_eq!(h.state().slice_indices()[2], 1);
    h.state_mut().close_b();
    h.run_steps(2);
    assert!(h.query_by_label("B DFT XY").is_none());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_vector_mask_is_shown_as_vectors_with_its_half_space_scores() {
    let dir = temp("vectors");
    let out = stbn_core::swap::SwapOptimizerBuilder::new(
        &[16, 16, 4],
        stbn_core::swap::SampleSpace::Uniform(2),
    )
    .max_swaps(2000)
    .build()
    .unwrap()
    .optimize(&mut stbn_core::Silent)
    .unwrap();
    let path = dir.join("vec2");
    let format: stbn_io::Format = "npy-f32".parse().unwrap();
    let files = stbn_io::write_vectors(&path, "v", &out.mask, format).unwrap();
    stbn_io::Manifest::new(
        "vec2",
        &[16, 16, 4],
        stbn_io::Content::Vectors(2),
        format,
        files,
    )
    .write(&path.join(stbn_io::MANIFEST_NAME))
    .unwrap();
    let mut app = Inspector::new(Settings::default());
    app.open(&path);
    let mut h = harness(app);
    step_until(&mut h, Duration::from_secs(10), |a| a.mask_dims().is_some());
    assert_eq!(h.state().vector_channels(), Some(2));
    h.get_by_label("Vectors").click();
    h.run_steps(2);
    h.get_by_label("direction: hue = angle of components 0 and 1, brightness = length");
    let start = Instant::now();
    while h
        .query_by_label_contains("half-space FAST temporal metric")
        .is_none()
    {
        assert!(start.elapsed() < Duration::from_secs(30), "no scores");
        h.step();
        std::thread::sleep(Duration::from_millis(10));
    }
    // The other views follow the channel chosen here.
    h.get_by_role_and_label(egui::accesskit::Role::RadioButton, "1")
        .click();
    h.run_steps(3);
    assert_eq!(h.state().vector_channel(), Some(1));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_scenes_player_loads_a_scene_steps_and_plots_its_error() {
    let mut stored = Stored::default();
    stored.player.size = 32;
    let mut h = harness(Inspector::restore(stored));
    h.run_steps(2);
    h.get_by_label("Scenes player").click();
    h.run_steps(2);
    h.get_by_label("Load scene").click();
    h.run_steps(2);
    step_until(&mut h, Duration::from_secs(60), |a| {
        a.player_frames() == Some(0) && !a.player_busy()
    });
    for _ in 0..3 {
        let want = h.state().player_frames().unwrap() + 1;
        h.get_by_label("Step").click();
        step_until(&mut h, Duration::from_secs(10), |a| {
            a.player_frames() == Some(want) && !a.player_busy()
        });
    }
    h.get_by_label("Step 10").click();
    step_until(&mut h, Duration::from_secs(20), |a| {
        a.player_frames() == Some(13)
    });
    h.run_steps(2);
    h.get_by_label("frame 13");
    h.get_by_label("Monte Carlo mean");
    h.get_by_label("RMSE against the truth (log10) against frames (log2)");
    // Play advances on its own until paused.
    h.get_by_label("Play").click();
    step_until(&mut h, Duration::from_secs(20), |a| {
        a.player_frames().is_some_and(|f| f >= 20)
    });
    h.get_by_label("Pause").click();
    h.run_steps(3);
}
