//! What `stbn` promises about its outputs: float inputs range-checked (or normalized), the
//! same bytes on any number of threads and on every SIMD path, and no partial output when a
//! run is interrupted.

mod common;

use std::path::Path;

use common::{listing, ok, outputs, stbn, temp};

fn report(dir: &Path) -> serde_json::Value {
    serde_json::from_slice(&std::fs::read(dir.join("report.json")).unwrap()).unwrap()
}

#[test]
fn float_values_outside_the_unit_range_are_refused_unless_normalized() {
    let dir = temp("range");
    // A 16x16x4 float array spanning [-2, 3): another convention, not an STBN mask's [0, 1).
    let values: Vec<f32> = (0..1024)
        .map(|i| ((i * 389) % 1024) as f32 / 1024.0 * 5.0 - 2.0)
        .collect();
    stbn_io::write_npy(
        &dir.join("m.npy"),
        &[16, 16, 4],
        &stbn_io::Samples::F32(values.clone()),
    )
    .unwrap();
    let o = stbn(
        &["analyze", "m.npy", "--only", "histogram", "--out", "never"],
        &dir,
    );
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    let first = values
        .iter()
        .position(|v| !(0.0..=1.0).contains(v))
        .unwrap();
    assert!(
        err.contains(&format!("at index {first} is outside [0, 1]")) && err.contains("--normalize"),
        "{err}"
    );
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    assert!(!dir.join("never").exists());
    // With --normalize the range maps onto [0, 1): the histogram is flat, as the values are.
    let o = stbn(
        &[
            "analyze",
            "m.npy",
            "--only",
            "histogram",
            "--normalize",
            "--out",
            "a",
        ],
        &dir,
    );
    ok(&o);
    let r = report(&dir.join("a"));
    assert_eq!(r["histogram"]["volume_flat"], true, "{r}");
    let o = stbn(&["compare", "m.npy", "--normalize"], &dir);
    ok(&o);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_same_bytes_for_1_2_and_8_threads() {
    let dir = temp("threads");
    for (kind, extra) in [
        ("stbn", &["--size", "48x40x8"][..]),
        ("vec2", &["--size", "32x32x4", "--swaps", "3000"]),
        ("fast", &["--size", "24x24x8"]),
        (
            "hemisphere",
            &["--size", "16x16x4", "--swaps", "500", "--format", "npy-f32"],
        ),
    ] {
        let mut first = None;
        for threads in ["1", "2", "8"] {
            let out = dir.join(format!("{kind}-{threads}"));
            let o = std::process::Command::new(env!("CARGO_BIN_EXE_stbn"))
                .args(["generate", "--kind", kind, "--no-report", "-q", "--out"])
                .arg(&out)
                .args(extra)
                .env("RAYON_NUM_THREADS", threads)
                .output()
                .unwrap();
            assert!(
                o.status.success(),
                "{kind}: {}",
                String::from_utf8_lossy(&o.stderr)
            );
            let files = outputs(&out);
            assert!(!files.is_empty());
            match &first {
                None => first = Some(files),
                Some(f) => assert!(*f == files, "{kind}: {threads} threads gave other bytes"),
            }
        }
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Starts `stbn args` in `dir`, sends SIGINT after `after`, and returns its exit code.
#[cfg(unix)]
fn interrupted(dir: &Path, args: &[&str], after: std::time::Duration) -> Option<i32> {
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_stbn"))
        .args(args)
        .current_dir(dir)
        .stderr(std::process::Stdio::null())
        .stdout(std::process::Stdio::null())
        .spawn()
        .unwrap();
    std::thread::sleep(after);
    let pid = child.id().to_string();
    let sent = std::process::Command::new("kill")
        .args(["-INT", &pid])
        .status()
        .unwrap();
    assert!(sent.success());
    child.wait().unwrap().code()
}

#[cfg(unix)]
#[test]
fn an_interrupted_generate_or_convert_leaves_nothing_behind() {
    let dir = temp("sigint");
    // A generation of a few seconds, stopped while it runs: no new folder, no staging folder.
    let big = [
        "generate",
        "--size",
        "256x256x64",
        "-q",
        "--no-report",
        "--out",
        "new/sub",
    ];
    assert_eq!(
        interrupted(&dir, &big, std::time::Duration::from_millis(800)),
        Some(130)
    );
    assert_eq!(listing(&dir), Vec::<String>::new(), "left behind");
    // Into an existing output folder: what was there stays, nothing is added.
    std::fs::create_dir_all(dir.join("existing")).unwrap();
    std::fs::write(dir.join("existing/keep.txt"), b"mine").unwrap();
    let into = [
        "generate",
        "--size",
        "256x256x64",
        "-q",
        "--no-report",
        "--out",
        "existing",
    ];
    assert_eq!(
        interrupted(&dir, &into, std::time::Duration::from_millis(800)),
        Some(130)
    );
    assert_eq!(listing(&dir), ["existing", "existing/keep.txt"]);
    // A finished run moves its files in beside what was there.
    let o = stbn(
        &[
            "generate",
            "--size",
            "16x16x2",
            "-q",
            "--no-report",
            "--out",
            "existing",
        ],
        &dir,
    );
    ok(&o);
    let after = listing(&dir);
    assert!(
        after.contains(&"existing/keep.txt".to_string())
            && after.contains(&"existing/manifest.json".to_string()),
        "{after:?}"
    );
    assert!(
        after.iter().all(|f| !f.contains("stbn-partial")),
        "{after:?}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn every_simd_path_gives_the_same_bytes_and_an_unknown_one_is_refused() {
    let dir = temp("simd");
    let run = |simd: &str, kind: &str, out: &str| {
        let format = if kind == "stbn" { "npy" } else { "npy-f32" };
        std::process::Command::new(env!("CARGO_BIN_EXE_stbn"))
            .args([
                "generate", "--kind", kind, "--size", "24x16x4", "--swaps", "4000",
            ])
            .args(["--format", format, "--no-report", "--out", out])
            .env("STBN_SIMD", simd)
            .current_dir(&dir)
            .output()
            .expect("stbn runs")
    };
    for kind in ["stbn", "vec2", "hemisphere"] {
        let text = ok(&run("portable", kind, "portable"));
        ok(&run("avx2", kind, "avx2"));
        ok(&run("avx512", kind, "widest"));
        let files = outputs(&dir.join("portable"));
        for other in ["avx2", "widest"] {
            let theirs = outputs(&dir.join(other));
            assert!(files == theirs, "{kind}: portable against {other}");
        }
        if kind != "stbn" {
            // The vector kinds say how their time went, and which start they took.
            assert!(text.contains("time: start-up"), "{text}");
            assert!(text.contains("start, energies"), "{text}");
        }
        for d in ["portable", "avx2", "widest"] {
            std::fs::remove_dir_all(dir.join(d)).unwrap();
        }
    }
    let o = run("sse9", "stbn", "never");
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("STBN_SIMD=\"sse9\"; expected portable, avx2 or avx512"),
        "{err}"
    );
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    assert!(!dir.join("never").exists());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_constant_slice_is_left_out_of_the_xy_mean_as_the_library_leaves_it() {
    let dir = temp("constant-slice");
    // 16x16x3: slices 0 and 2 vary, slice 1 is constant and has no power to divide.
    let values: Vec<f32> = (0..768)
        .map(|i| {
            if (256..512).contains(&i) {
                0.5
            } else {
                ((i * 389) % 256) as f32 / 256.0
            }
        })
        .collect();
    stbn_io::write_npy(
        &dir.join("m.npy"),
        &[16, 16, 3],
        &stbn_io::Samples::F32(values.clone()),
    )
    .unwrap();
    let o = stbn(
        &["analyze", "m.npy", "--only", "scores", "--out", "a"],
        &dir,
    );
    ok(&o);
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(out.contains("(1 constant slices left out)"), "{out}");
    let r = report(&dir.join("a"));
    let per = r["scores"]["xy_low_frequency_ratio_per_slice"]
        .as_array()
        .unwrap()
        .clone();
    assert!(per[1].is_null(), "{r}");
    let (a, b) = (per[0].as_f64().unwrap(), per[2].as_f64().unwrap());
    let mean = r["scores"]["xy_low_frequency_ratio"].as_f64().unwrap();
    assert!((mean - (a + b) / 2.0).abs() < 1e-12, "{mean} {a} {b}");
    let mask = stbn_core::ScalarMask::new(&[16, 16, 3], values).unwrap();
    let lib = stbn_analysis::xy_low_frequency_ratio(&mask).unwrap();
    assert!(
        (mean - lib).abs() < 1e-12,
        "{mean} against the library's {lib}"
    );
}

#[test]
fn a_time_budget_the_start_up_cannot_fit_is_said_to_be_overrun() {
    let dir = temp("overrun");
    // Every cell's energy of a 128x128x16 vec2 mask takes milliseconds; 1 ms cannot hold it.
    let args = [
        "generate",
        "--kind",
        "vec2",
        "--size",
        "128x128x16",
        "--init",
        "stratified",
    ];
    let tight = ok(&stbn(
        &[
            &args[..],
            &["--time-budget", "1ms", "--no-report", "--out", "a"],
        ]
        .concat(),
        &dir,
    ));
    let note = tight
        .lines()
        .find(|l| l.starts_with("note: the start-up alone took"))
        .unwrap_or_else(|| panic!("no overrun note in:\n{tight}"));
    assert!(note.contains("over the --time-budget of 0.001 s"), "{note}");
    // A swap count sets no time budget: nothing to overrun.
    let counted = ok(&stbn(
        &[&args[..], &["--swaps", "100", "--no-report", "--out", "b"]].concat(),
        &dir,
    ));
    assert!(!counted.contains("note: the start-up"), "{counted}");
    std::fs::remove_dir_all(&dir).unwrap();
}
