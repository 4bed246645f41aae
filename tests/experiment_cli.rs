//! End-to-end tests of `stbn experiment`: every scene writes its files and table; bad input
//! is one line, exit 2, nothing written.

mod common;

use common::{assert_refused, ok, stbn, temp};
use std::path::Path;

fn is_png(path: &Path) -> bool {
    std::fs::read(path).is_ok_and(|b| b.starts_with(b"\x89PNG"))
}

#[test]
fn list_names_every_scene_with_what_it_reads() {
    let dir = temp("list");
    let text = ok(&stbn(&["experiment", "list"], &dir));
    for s in [
        "transparency",
        "dither",
        "albedo",
        "golden-strobe",
        "stratified",
        "points",
        "pointsets",
        "curves",
    ] {
        assert!(text.contains(&format!("| {s} |")), "{text}");
    }
    assert!(text.contains("3 scalars per pixel per frame, one mask read at R2 offsets"));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_scene_writes_report_strips_plots_and_prints_its_table() {
    let dir = temp("scene");
    // A mask file as a noise source: ours, written by generate.
    ok(&stbn(
        &[
            "generate",
            "--size",
            "16x16x8",
            "--out",
            "m",
            "--no-report",
            "-q",
        ],
        &dir,
    ));
    let text = ok(&stbn(
        &[
            "experiment",
            "transparency",
            "--noise",
            "white,stbn,golden-mod:4,m",
            "--size",
            "32x32x8",
            "--frames",
            "20",
            "--out",
            "t",
        ],
        &dir,
    ));
    for n in ["white", "stbn", "golden-mod:4", "m"] {
        assert!(text.contains(&format!("| {n} |")), "{text}");
    }
    assert!(
        text.contains("| frame 1 | MC 4 | MC 16 | MC 20 | EMA 20 |"),
        "{text}"
    );
    let j: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.join("t/report.json")).unwrap()).unwrap();
    assert_eq!(j["scene"], "transparency");
    assert_eq!(j["size"], serde_json::json!([32, 32]));
    assert_eq!(j["frames"], 20);
    let noises = j["noises"].as_array().unwrap();
    assert_eq!(noises.len(), 4);
    for n in noises {
        assert!(n["mask_seconds"].as_f64().unwrap() >= 0.0);
        for part in ["mc", "ema"] {
            for c in ["rmse", "rmse_blurred"] {
                assert_eq!(n[part][c].as_array().unwrap().len(), 20, "{n}");
            }
        }
    }
    // MC of white noise falls; blurred error is below raw error.
    let w = &noises[0]["mc"];
    assert!(w["rmse"][19].as_f64() < w["rmse"][0].as_f64());
    assert!(w["rmse_blurred"][0].as_f64() < w["rmse"][0].as_f64());
    for f in [
        "white_strip.png",
        "stbn_strip.png",
        "golden-mod_4_strip.png",
        "m_strip.png",
        "truth.png",
        "rmse.png",
        "error_spectra.png",
    ] {
        assert!(is_png(&dir.join("t").join(f)), "{f}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn all_runs_every_scene_into_its_own_folder() {
    let dir = temp("all");
    let text = ok(&stbn(
        &[
            "experiment",
            "all",
            "--size",
            "24x24x8",
            "--frames",
            "12",
            "--stratified-budget",
            "200ms",
            "--bake-times",
            "50ms,150ms",
            "--out",
            "a",
        ],
        &dir,
    ));
    assert!(text.contains("11 scene(s)"), "{text}");
    for (scene, extra) in [
        ("transparency", "truth.png"),
        ("dither", "fig2_white_vs_blue.png"),
        ("albedo", "rmse.png"),
        ("golden-strobe", "dft_over_time.png"),
        ("stratified", "stratified_strip.png"),
        ("points", "sparse_coverage.png"),
        ("pointsets", "pointset_spectra.png"),
        ("ao", "bake_mc16.png"),
        ("curves", "vector_dfts.png"),
        ("volume", "truth.png"),
        ("heitz-belcour", "sort_stylized_strip.png"),
    ] {
        let d = dir.join("a").join(scene);
        assert!(d.join("report.json").exists(), "{scene}");
        assert!(is_png(&d.join(extra)), "{scene}/{extra}");
    }
    let j: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.join("a/albedo/report.json")).unwrap()).unwrap();
    assert!(j["noises"][0]["denoised"]["rmse"].is_array());
    let p: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.join("a/points/report.json")).unwrap()).unwrap();
    assert_eq!(
        p["extra"]["sparse"][0]["coverage"]
            .as_array()
            .unwrap()
            .len(),
        12
    );
    // The old name of the sparse-sampling experiment still works.
    ok(&stbn(
        &[
            "experiment",
            "sparse",
            "--size",
            "16x16x4",
            "--frames",
            "4",
            "--out",
            "s",
        ],
        &dir,
    ));
    assert!(is_png(&dir.join("s/sparse_coverage.png")));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn bad_input_is_one_clear_line_exit_2_and_nothing_written() {
    let dir = temp("bad");
    ok(&stbn(
        &[
            "generate",
            "--size",
            "16x16",
            "--out",
            "flat",
            "--no-report",
            "-q",
        ],
        &dir,
    ));
    ok(&stbn(
        &[
            "generate",
            "--kind",
            "vec2",
            "--size",
            "16x16x4",
            "--swaps",
            "10",
            "--out",
            "vec",
            "--no-report",
            "-q",
        ],
        &dir,
    ));
    std::fs::write(dir.join("junk.npy"), b"not a numpy file").unwrap();
    for (args, want) in [
        (&["experiment", "teapot"][..], "teapot"),
        (&["experiment", "transparency", "--noise", "pink"], "pink"),
        (&["experiment", "dither", "--frames", "0"], "--frames 0"),
        (&["experiment", "dither", "--size", "4x4"], "--size 4x4"),
        (&["experiment", "dither", "--size", "0x64"], "--size 0x64"),
        (
            &["experiment", "dither", "--ema-alpha", "1.5"],
            "--ema-alpha 1.5",
        ),
        (
            &["experiment", "dither", "--blur-sigma", "NaN"],
            "--blur-sigma NaN",
        ),
        (&["experiment", "transparency", "--alpha", "2"], "'2'"),
        (
            &["experiment", "ao", "--noise", "hemisphere:0s"],
            "hemisphere bake time",
        ),
        (&["experiment", "ao", "--bake-times", "0s"], "--bake-times"),
        (&["experiment", "ao", "--bake-times", "soon"], "soon"),
        (
            &["experiment", "ao", "--vector-tile", "2"],
            "--vector-tile 2",
        ),
        (
            &["experiment", "transparency", "--noise", "hilbert"],
            "gives 2 values per pixel",
        ),
        (
            &["experiment", "volume", "--noise", "hemisphere:1s"],
            "reads 1",
        ),
        (
            &["experiment", "points", "--importance", "constant:2"],
            "constant:2",
        ),
        (
            &["experiment", "points", "--importance", "nope.png"],
            "nope.png",
        ),
        (
            &["experiment", "transparency", "--noise", "flat"],
            "no frames",
        ),
        (&["experiment", "transparency", "--noise", "vec"], "vectors"),
        (
            &["experiment", "transparency", "--noise", "junk.npy"],
            "junk.npy",
        ),
        (
            &["experiment", "transparency", "--noise", "missing/mask.npy"],
            "missing",
        ),
    ] {
        let mut full = args.to_vec();
        full.extend_from_slice(&["--out", "never"]);
        if !args.contains(&"--size") {
            full.extend_from_slice(&["--size", "16x16x4"]);
        }
        assert_refused(&full, want, &dir);
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
