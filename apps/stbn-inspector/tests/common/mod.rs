//! Helpers shared by the inspector's egui_kittest tests.

#![allow(dead_code)]

use std::path::PathBuf;
use std::time::{Duration, Instant};

use egui_kittest::Harness;
use stbn_inspector::Inspector;

pub fn temp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("stbn-inspector-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A 16×16×4 STBN mask written as PNG slices with a manifest.
pub fn small_mask(dir: &std::path::Path) -> PathBuf {
    mask_of(dir, &[16, 16, 4], "2Dx1D")
}

/// An STBN mask of `dims` and `groups` written as PNG slices with a manifest.
pub fn mask_of(dir: &std::path::Path, dims: &[usize], groups: &str) -> PathBuf {
    let ranks = stbn_core::VoidAndClusterBuilder::new(dims)
        .groups(stbn_core::AxisGroups::parse(groups).unwrap())
        .build()
        .unwrap()
        .generate(&mut stbn_core::Silent)
        .unwrap();
    let out = dir.join("mask");
    let format = stbn_io::Format::PNG8;
    let files = stbn_io::write_ranks(&out, "m", &ranks, format).unwrap();
    stbn_io::Manifest::new("scalar", dims, stbn_io::Content::Ranks, format, files)
        .write(&out.join(stbn_io::MANIFEST_NAME))
        .unwrap();
    out
}

pub fn harness(app: Inspector) -> Harness<'static, Inspector> {
    Harness::builder()
        .with_size([1280.0, 800.0])
        .with_context_setup(stbn_inspector::install_fonts)
        .build_ui_state(|ui, app: &mut Inspector| app.show(ui), app)
}

/// Steps until `done` holds (workers finish on their own threads), at most `limit`.
pub fn step_until(
    h: &mut Harness<'_, Inspector>,
    limit: Duration,
    done: impl Fn(&Inspector) -> bool,
) {
    let start = Instant::now();
    while !done(h.state()) {
        assert!(start.elapsed() < limit, "timed out");
        h.step();
        std::thread::sleep(Duration::from_millis(5));
    }
    h.step();
}
