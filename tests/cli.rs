//! End-to-end tests of the `stbn` binary: defaults, determinism, and bad input.

mod common;

use common::{ok, stbn, temp};
use std::path::{Path, PathBuf};

#[test]
fn default_run_writes_16_pngs_and_a_manifest_and_reports_quality() {
    let dir = temp("default");
    let out = stbn(&["generate"], &dir);
    ok(&out);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(stdout.contains("generated 64x64x16 2Dx1D"), "{stdout}");
    assert!(stdout.contains("FAST temporal metric"), "{stdout}");
    let names: Vec<String> = std::fs::read_dir(dir.join("stbn-out"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(names.iter().filter(|n| n.ends_with(".png")).count(), 16);
    assert!(names.iter().any(|n| n == "manifest.json"));
    // Piped: no progress bar drawn on stderr.
    assert!(
        out.stderr.is_empty(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn same_seed_gives_identical_bytes() {
    let dir = temp("determinism");
    for (i, fmt) in ["png16", "npy"].iter().enumerate() {
        let a = format!("a{i}");
        let b = format!("b{i}");
        for o in [&a, &b] {
            let out = stbn(
                &[
                    "generate",
                    "--size",
                    "24x20x6",
                    "--seed",
                    "9",
                    "--format",
                    fmt,
                    "--out",
                    o,
                    "--no-report",
                ],
                &dir,
            );
            ok(&out);
        }
        let files: Vec<_> = std::fs::read_dir(dir.join(&a)).unwrap().collect();
        for e in files {
            let name = e.unwrap().file_name();
            if name == "manifest.json" {
                continue;
            }
            let x = std::fs::read(dir.join(&a).join(&name)).unwrap();
            let y = std::fs::read(dir.join(&b).join(&name)).unwrap();
            assert_eq!(x, y, "{name:?} differs");
        }
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn compare_prints_one_row_per_mask() {
    let dir = temp("compare");
    let g = stbn(
        &[
            "generate",
            "--size",
            "32x32x8",
            "--format",
            "strip",
            "--out",
            "s",
            "--no-report",
        ],
        &dir,
    );
    ok(&g);
    let out = stbn(
        &["compare", "s", "s/stbn_scalar_2Dx1D_32x32x8_strip.png"],
        &dir,
    );
    ok(&out);
    let text = String::from_utf8_lossy(&out.stdout);
    assert_eq!(
        text.lines().filter(|l| l.contains("32x32x8")).count(),
        2,
        "{text}"
    );
    let bad = stbn(&["compare", "missing-folder"], &dir);
    assert_eq!(bad.status.code(), Some(2));
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Each case: arguments after `generate`, and a piece of the expected message.
const BAD: &[(&[&str], &str)] = &[
    (&["--size", "0x64"], "axis x has size 0"),
    (&["--size", "64xabc"], "'abc' is not a whole number"),
    (&["--size", "2x2x2x2x2x2x2x2x2"], "expected 1 to 8"),
    (&["--size", "100000x100000x100"], "cells"),
    (
        &["--size", "4096x4096x64", "--memory-limit", "1MiB"],
        "above the limit",
    ),
    (&["--memory-limit", "lots"], "'lots' is not a size"),
    (&["--sigma", "0"], "sigma 0 for axis x"),
    (&["--sigma", "-1.5"], "sigma -1.5"),
    (&["--sigma", "nan"], "sigma NaN"),
    (&["--sigma", "abc"], "'abc' is not a number"),
    (&["--sigma", "1.9,1.9"], "2 sigma values given for 3 axes"),
    (&["--groups", "2Dx2D"], "cover 4 axes but the shape has 3"),
    (&["--groups", "blue"], "unknown axis groups 'blue'"),
    (&["--density", "0.9"], "density 0.9"),
    (&["--density", "0"], "density 0"),
    (&["--format", "jpeg"], "unknown format 'jpeg'"),
    (&["--non-toroidal", "q"], "--non-toroidal 'q'"),
    (&["--non-toroidal", "xy"], "'xy' is not one axis name"),
    (&["--memory-limit", "0"], "'0' is zero"),
    (
        &["--kind", "vec2", "--time-budget", "5q"],
        "unknown time unit",
    ),
    (
        &["--kind", "vec2", "--distance", "l3"],
        "[possible values: l1, l2, linf, negdot]",
    ),
    (
        &["--kind", "vec2", "--init", "sobol"],
        "[possible values: stratified, stbn, stbn-channels, stbn-shifted]",
    ),
    (
        &["--kind", "vec2", "--format", "bin-u32"],
        "format bin-u32 cannot store vectors",
    ),
    (&["--non-toroidal", "w"], "expected one of xyz"),
    (&["--cutoff", "2"], "kernel cutoff 2"),
    (
        &["--size", "4096x4096x2", "--format", "npy-f32"],
        "--format npy-f32: a mask of 33554432 levels has no distinct f32 values",
    ),
    (&["--weights", "1"], "group weights"),
    (&["--bogus"], "--bogus"),
    (&["--kind", "pink"], "invalid value 'pink' for '--kind"),
    (&["--kind", "golden-mod", "--period", "0"], "period 0"),
    (
        &["--kind", "bayer", "--bayer-order", "13"],
        "Bayer order 13",
    ),
    (
        &["--kind", "white", "--format", "npy"],
        "format npy cannot store scalar values without ranks; expected one of png8",
    ),
    (&["--kind", "white", "--size", "0x4"], "axis x has size 0"),
    (&["--kind", "golden", "--sigma", "-2"], "sigma -2"),
    (&["--kind", "indep2d", "--sigma", "1,2"], "single value"),
    (
        &["--kind", "hilbert", "--curve-order", "0"],
        "curve order 0",
    ),
    (
        &["--kind", "morton", "--format", "png16"],
        "format png16 cannot store vectors of 2 components",
    ),
];

#[test]
fn bad_input_is_one_line_exit_2_and_writes_nothing() {
    let dir = temp("bad");
    for (args, want) in BAD {
        let mut full = vec!["generate"];
        full.extend_from_slice(args);
        full.extend_from_slice(&["--out", "never"]);
        let out = stbn(&full, &dir);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(want), "{args:?}: expected '{want}' in: {err}");
        assert!(!err.contains("panicked"), "{args:?}: {err}");
        if !args.contains(&"--bogus") {
            assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
        }
        assert!(!dir.join("never").exists(), "{args:?} wrote output");
    }
    // --out naming an existing file
    std::fs::write(dir.join("file"), b"x").unwrap();
    let out = stbn(&["generate", "--out", "file"], &dir);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("is a file"));
    assert_eq!(std::fs::read(dir.join("file")).unwrap(), b"x");
    std::fs::remove_dir_all(&dir).unwrap();
}

const ALL_FIGURES: [&str; 9] = [
    "spectrum.png",
    "autocorrelation.png",
    "histogram.png",
    "dft_xy.png",
    "dft_xz.png",
    "dft_yz.png",
    "mc_rmse.png",
    "ema_rmse.png",
    "temporal.png",
];

fn report(dir: &Path) -> serde_json::Value {
    serde_json::from_slice(&std::fs::read(dir.join("report.json")).unwrap()).unwrap()
}

fn assert_full_analysis(dir: &Path, mask: &str, out: &str) {
    let o = stbn(&["analyze", mask, "--out", out], dir);
    let text = String::from_utf8_lossy(&o.stdout);
    ok(&o);
    assert!(text.contains("FAST temporal metric"), "{text}");
    let r = report(&dir.join(out));
    for key in [
        "scores",
        "spectrum",
        "autocorrelation",
        "histogram",
        "dft",
        "mc",
        "ema",
        "temporal",
    ] {
        assert!(r.get(key).is_some(), "report lacks {key}");
    }
    for f in ALL_FIGURES {
        let bytes = std::fs::read(dir.join(out).join(f)).unwrap_or_else(|_| panic!("{f}"));
        assert!(bytes.starts_with(b"\x89PNG"), "{f} is not a PNG");
    }
    let frames = r["mc"]["frames"].as_array().unwrap();
    assert_eq!(frames.len(), 11);
    assert_eq!(r["temporal"]["per_frame"].as_array().unwrap().len(), 64);
}

#[test]
fn analyze_writes_the_report_and_every_figure() {
    let dir = temp("analyze");
    let g = stbn(
        &[
            "generate",
            "--size",
            "32x32x8",
            "--out",
            "m",
            "--no-report",
            "--format",
            "npy",
        ],
        &dir,
    );
    ok(&g);
    assert_full_analysis(&dir, "m", "a");
    let r = report(&dir.join("a"));
    assert_eq!(r["histogram"]["permutation"], serde_json::json!(true));
    assert_eq!(r["mask"]["dims"], serde_json::json!([32, 32, 8]));
    if let Some(refdir) = std::env::var_os("STBN_REFERENCE_DIR") {
        let strip = PathBuf::from(refdir).join("nvidia_stbn_128x128x64_strip.png");
        assert_full_analysis(&dir, strip.to_str().unwrap(), "nv");
        let r = report(&dir.join("nv"));
        let t = r["temporal"]["last32_mean"].as_f64().unwrap();
        assert!((t - 0.0051).abs() < 5e-5, "NVIDIA temporal {t}");
    } else {
        assert!(
            !std::env::var("CI").is_ok_and(|v| v == "true"),
            "CI=true but STBN_REFERENCE_DIR is not set: this test needs NVIDIA's mask (shared/reference)"
        );
        println!("NVIDIA strip part skipped: STBN_REFERENCE_DIR is not set");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn analyze_only_computes_the_parts_asked_for() {
    let dir = temp("analyze-only");
    let g = stbn(
        &["generate", "--size", "16x16x4", "--out", "m", "--no-report"],
        &dir,
    );
    ok(&g);
    let o = stbn(
        &[
            "analyze",
            "m",
            "--out",
            "a",
            "--only",
            "histogram,mc",
            "--frames",
            "3000000000",
        ],
        &dir,
    );
    ok(&o);
    let r = report(&dir.join("a"));
    let keys: Vec<&str> = r.as_object().unwrap().keys().map(|k| k.as_str()).collect();
    assert_eq!(keys, ["figures", "histogram", "mask", "mc", "seconds"]);
    let mut files: Vec<String> = std::fs::read_dir(dir.join("a"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    files.sort();
    assert_eq!(files, ["histogram.png", "mc_rmse.png", "report.json"]);
    // Billions of frames: measured in closed form, finite.
    let last = r["mc"]["mean_blurred"]
        .as_array()
        .unwrap()
        .last()
        .unwrap()
        .as_f64();
    assert!(last.is_some_and(f64::is_finite));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn analyze_bad_input_is_one_line_exit_2_and_writes_nothing() {
    let dir = temp("analyze-bad");
    std::fs::write(dir.join("corrupt.png"), b"\x89PNG\r\n\x1a\nnot really").unwrap();
    std::fs::write(dir.join("short.npy"), b"\x93NUMPY\x01\x00").unwrap();
    let g = stbn(
        &["generate", "--size", "8x8x2", "--out", "m", "--no-report"],
        &dir,
    );
    ok(&g);
    let cases: &[(&[&str], &str)] = &[
        (&["missing"], "missing"),
        (&["corrupt.png"], "corrupt.png"),
        (&["short.npy"], "short.npy"),
        (
            &["m", "--only", "spectra"],
            "invalid value 'spectra' for '--only",
        ),
        (&["m", "--ema-alpha", "0"], "--ema-alpha 0"),
        (&["m", "--ema-alpha", "1.5"], "--ema-alpha 1.5"),
        (&["m", "--blur-sigma", "-1"], "--blur-sigma -1"),
        (&["m", "--frames", "0"], "--frames 0"),
    ];
    for (args, want) in cases {
        let mut full = vec!["analyze"];
        full.extend_from_slice(args);
        full.extend_from_slice(&["--out", "never"]);
        let out = stbn(&full, &dir);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(want), "{args:?}: expected '{want}' in: {err}");
        assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
        assert!(!dir.join("never").exists(), "{args:?} wrote output");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

const KINDS: [&str; 10] = [
    "white",
    "indep2d",
    "golden",
    "golden-naive",
    "golden-mod",
    "ign",
    "bayer",
    "bayer-offset",
    "hilbert",
    "morton",
];

#[test]
fn every_kind_works_with_defaults_and_round_trips_through_stbn_io() {
    let dir = temp("kinds");
    for kind in KINDS {
        let out = stbn(&["generate", "--kind", kind, "--out", kind], &dir);
        assert!(
            out.status.success(),
            "{kind}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let text = String::from_utf8_lossy(&out.stdout);
        assert!(text.contains("FAST temporal metric"), "{kind}: {text}");
        let loaded = stbn_io::load(&dir.join(kind), &stbn_io::LoadOptions::default()).unwrap();
        assert_eq!(loaded.dims, [64, 64, 16], "{kind}");
        let m = stbn_io::Manifest::read(&dir.join(kind).join("manifest.json")).unwrap();
        assert_eq!(m.kind, kind);
        if kind == "hilbert" || kind == "morton" {
            let v = stbn_io::load_vectors(&dir.join(kind)).unwrap();
            assert_eq!((v.dims(), v.channels()), (&[64usize, 64, 16][..], 2));
            assert!(v.values().iter().all(|x| x.abs() < 1.0));
        }
        // Analyzable like any mask.
        let a = stbn(
            &[
                "analyze",
                kind,
                "--only",
                "scores,histogram",
                "--out",
                &format!("{kind}-a"),
            ],
            &dir,
        );
        assert!(
            a.status.success(),
            "{kind}: {}",
            String::from_utf8_lossy(&a.stderr)
        );
    }
    // The float format keeps the values themselves.
    let out = stbn(
        &[
            "generate",
            "--kind",
            "golden",
            "--size",
            "8x8x3",
            "--format",
            "npy-f32",
            "--out",
            "gf",
            "--first-frame",
            "4294967296",
            "--no-report",
        ],
        &dir,
    );
    ok(&out);
    let g = stbn_io::load(&dir.join("gf"), &stbn_io::LoadOptions::default()).unwrap();
    let direct = stbn_core::BaselineBuilder::new(&[8, 8, 3], stbn_core::BaselineKind::Golden)
        .first_frame(1 << 32)
        .build()
        .unwrap()
        .generate(&mut stbn_core::Silent)
        .unwrap();
    assert_eq!(g.samples, stbn_io::Samples::F32(direct.values().to_vec()));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn vector_kinds_write_png_npy_manifest_and_trace() {
    let dir = temp("vectors");
    for (kind, fmt) in [
        ("vec2", "png8"),
        ("vec3", "npy-f32"),
        ("circle", "png8"),
        ("hemisphere", "npy-f32"),
        ("vec1", "png8"),
        ("sphere", "exr"),
    ] {
        let out = stbn(
            &[
                "generate",
                "--kind",
                kind,
                "--size",
                "16x16x4",
                "--swaps",
                "3000",
                "--format",
                fmt,
                "--out",
                kind,
                "--trace",
                &format!("{kind}.csv"),
            ],
            &dir,
        );
        assert!(
            out.status.success(),
            "{kind}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let text = String::from_utf8_lossy(&out.stdout);
        assert!(text.contains("3000 swaps proposed"), "{text}");
        assert!(text.contains("half-space integrands"), "{text}");
        let v = stbn_io::load_vectors(&dir.join(kind)).unwrap();
        assert_eq!(v.dims(), [16, 16, 4]);
        let want = match kind {
            "vec1" => 1,
            "vec2" | "circle" => 2,
            _ => 3,
        };
        assert_eq!(v.channels(), want, "{kind}");
        let csv = std::fs::read_to_string(dir.join(format!("{kind}.csv"))).unwrap();
        let rows: Vec<&str> = csv.lines().collect();
        assert_eq!(rows[0], "elapsed_s,swaps,accepted,energy");
        assert!(rows.len() >= 3, "{csv}");
        assert!(rows.last().unwrap().split(',').nth(1) == Some("3000"));
    }
    // Same seed and swap count: the same bytes.
    for o in ["a", "b"] {
        let r = stbn(
            &[
                "generate",
                "--kind",
                "vec2",
                "--size",
                "16x16x4",
                "--swaps",
                "2000",
                "--format",
                "npy-f32",
                "--out",
                o,
                "--no-report",
            ],
            &dir,
        );
        ok(&r);
    }
    let name = "stbn_vec2_2Dx1D_16x16x4.npy";
    assert_eq!(
        std::fs::read(dir.join("a").join(name)).unwrap(),
        std::fs::read(dir.join("b").join(name)).unwrap()
    );
    // Importance sampling from an image.
    let lum: Vec<u8> = (0..64).map(|i| (i * 4) as u8).collect();
    stbn_io::write_gray_png(&dir.join("lum.png"), 8, 8, &stbn_io::Samples::U8(lum)).unwrap();
    let r = stbn(
        &[
            "generate",
            "--kind",
            "image",
            "--importance",
            "lum.png",
            "--size",
            "16x16x2",
            "--swaps",
            "500",
            "--out",
            "img",
            "--no-report",
        ],
        &dir,
    );
    ok(&r);
    let (_, _, alpha) =
        stbn_io::read_png_channel(&dir.join("img/stbn_image_2Dx1D_16x16x2_0.png"), 3).unwrap();
    let stbn_io::Samples::U8(a) = alpha else {
        panic!()
    };
    assert!(a.iter().any(|&x| x < 255), "alpha holds the normalized pdf");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn an_unwritable_output_folder_fails_before_generating_and_leaves_nothing() {
    let dir = temp("unwritable");
    let o = stbn(
        &["generate", "--size", "64x64x16", "--out", "/proc/stbn-x"],
        &dir,
    );
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("/proc/stbn-x") && err.contains("cannot write"),
        "{err}"
    );
    assert!(
        !String::from_utf8_lossy(&o.stdout).contains("generated"),
        "no generation ran"
    );
    // A writable new folder (and its new parents) is probed and removed when the run fails
    // later for another reason, and kept when it succeeds.
    let o = stbn(
        &[
            "generate", "--size", "8x8", "--format", "npy", "--kind", "white", "--out", "a/b",
        ],
        &dir,
    );
    assert_eq!(o.status.code(), Some(2));
    assert!(!dir.join("a").exists(), "nothing left behind");
    let o = stbn(
        &[
            "generate",
            "--size",
            "8x8x2",
            "--no-report",
            "-q",
            "--out",
            "a/b",
        ],
        &dir,
    );
    ok(&o);
    assert!(dir.join("a/b/manifest.json").exists());
    std::fs::remove_dir_all(&dir).unwrap();
}
