//! End-to-end tests of filter-adapted masks: `stbn generate --kind fast`.

mod common;

use common::{assert_refused, ok, stbn, temp};

#[test]
fn fast_kind_writes_a_mask_its_manifest_and_the_polish_trace() {
    let dir = temp("run");
    let out = stbn(
        &[
            "generate", "--kind", "fast", "--size", "32x32x16", "--polish", "300ms", "--trace",
            "t.csv", "--out", "f",
        ],
        &dir,
    );
    let text = String::from_utf8_lossy(&out.stdout);
    ok(&out);
    assert!(text.contains("gauss:1.3435 x ema:0.1, Product"), "{text}");
    assert!(text.contains("FAST temporal metric"), "{text}");
    let m: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.join("f/manifest.json")).unwrap()).unwrap();
    assert!(
        m["algorithm"].as_str().unwrap().contains("filter-adapted"),
        "{m}"
    );
    assert_eq!(m["groups"], "3D");
    let trace = std::fs::read_to_string(dir.join("t.csv")).unwrap();
    let lines: Vec<&str> = trace.lines().collect();
    assert_eq!(lines[0], "elapsed_s,swaps,accepted,loss_change,fast_metric");
    assert_eq!(lines.len(), 8, "{trace}");
    // The loss never rises: every ΔL ≤ 0.
    for l in &lines[1..] {
        let change: i64 = l.split(',').nth(3).unwrap().parse().unwrap();
        assert!(change <= 0, "{l}");
    }
    // Separate and weighted EMA, box and binomial filters run too.
    for extra in [
        &["--combine", "separate:0.5"][..],
        &["--filter-z", "ema:0.1:0.1"],
        &["--filter-xy", "box:3"],
        &["--filter-xy", "binomial:2", "--filter-z", "gauss:2"],
    ] {
        let mut args = vec![
            "generate",
            "--kind",
            "fast",
            "--size",
            "16x16x8",
            "--no-report",
            "-q",
            "--out",
            "g",
        ];
        args.extend_from_slice(extra);
        let o = stbn(&args, &dir);
        assert!(
            o.status.success(),
            "{extra:?}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
    }
    // Vectors with FAST's vector loss.
    let o = stbn(
        &[
            "generate", "--kind", "fast", "--space", "circle", "--size", "16x16x4", "--swaps",
            "2000", "--format", "npy-f32", "--out", "v", "-q",
        ],
        &dir,
    );
    let text = String::from_utf8_lossy(&o.stdout);
    ok(&o);
    assert!(
        text.contains("circle for filter gauss:1.3435 x ema:0.1"),
        "{text}"
    );
    assert!(text.contains("half-space integrands"), "{text}");
    let m: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.join("v/manifest.json")).unwrap()).unwrap();
    assert_eq!(m["channels"], 2);
    assert!(
        m["algorithm"].as_str().unwrap().contains("Arc distance"),
        "{m}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn bad_filters_are_one_line_exit_2_and_write_nothing() {
    let dir = temp("bad");
    for (args, want) in [
        (&["--filter-xy", "tent:3"][..], "unknown filter"),
        (&["--filter-xy", "gauss:0"], "σ 0"),
        (&["--filter-xy", "gauss:-2"], "σ -2"),
        (&["--filter-z", "ema:0"], "α 0"),
        (&["--filter-z", "ema:1.5"], "α 1.5"),
        (&["--filter-z", "ema:0.1:-1"], "β -1"),
        (&["--filter-z", "ema:0.1:2"], "β 2"),
        (&["--filter-xy", "box:40"], "wider than axis x"),
        (&["--combine", "separate:1.5"], "separate:1.5"),
        (&["--combine", "sum"], "'sum'"),
        (
            &["--size", "16x16", "--combine", "separate:0.5"],
            "time axis",
        ),
        (&["--polish", "soon"], "soon"),
        (&["--space", "torus"], "torus"),
        (
            &["--space", "vec2", "--format", "png16"],
            "format png16 cannot store vectors of 2 components",
        ),
    ] {
        let mut full = vec!["generate", "--kind", "fast", "--out", "never"];
        if !args.contains(&"--size") {
            full.extend_from_slice(&["--size", "32x32x8"]);
        }
        full.extend_from_slice(args);
        assert_refused(&full, want, &dir);
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
