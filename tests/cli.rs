//! End-to-end tests of the `stbn` binary: defaults, determinism, and bad input.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn stbn(args: &[&str], cwd: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_stbn"))
        .args(args)
        .current_dir(cwd)
        .output()
        .expect("stbn runs")
}

fn temp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("stbn-cli-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn default_run_writes_16_pngs_and_a_manifest_and_reports_quality() {
    let dir = temp("default");
    let out = stbn(&["generate"], &dir);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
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
            assert!(out.status.success());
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
    assert!(g.status.success());
    let out = stbn(
        &["compare", "s", "s/stbn_scalar_2Dx1D_32x32x8_strip.png"],
        &dir,
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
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
    (&["--memory-limit", "lots"], "--memory-limit 'lots'"),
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
    (&["--non-toroidal", "w"], "expected one of xyz"),
    (&["--cutoff", "2"], "kernel cutoff 2"),
    (&["--weights", "1"], "group weights"),
    (&["--bogus"], "--bogus"),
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
