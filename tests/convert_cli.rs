//! `stbn convert`: between every pair of formats of one sample type the values stay exactly
//! the same; a format of another type is one clear line, exit 2, nothing written.

mod common;

use common::{ok, stbn, temp};

fn convert(dir: &std::path::Path, from: &std::path::Path, to: &std::path::Path, f: &str) {
    let o = stbn(
        &[
            "convert",
            from.to_str().unwrap(),
            to.to_str().unwrap(),
            "--format",
            f,
        ],
        dir,
    );
    assert!(
        o.status.success(),
        "→ {f}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
}

/// Every format of the source's sample type as a target and as a source: src → a → next(a),
/// compared with the original (all ordered pairs in-process: stbn-io's every_format test).
#[test]
fn conversions_keep_every_value() {
    let dir = temp("pairs");
    for (start, kind) in [
        ("png8", "stbn"),
        ("png16", "stbn"),
        ("npy", "stbn"),
        ("npy-f32", "stbn"),
        ("png8", "vec2"),
        ("npy-u16", "vec3"),
        ("exr", "vec4"),
    ] {
        let src = dir.join(format!("src-{start}-{kind}"));
        let o = stbn(
            &[
                "generate",
                "--kind",
                kind,
                "--swaps",
                "200",
                "--size",
                "16x12x6",
                "--format",
                start,
                "--no-report",
                "-q",
                "--out",
                src.to_str().unwrap(),
            ],
            &dir,
        );
        ok(&o);
        let want = stbn_io::load_all(&src, &Default::default()).unwrap();
        let format: stbn_io::Format = start.parse().unwrap();
        let content = if want.channels > 1 {
            stbn_io::Content::Vectors(want.channels)
        } else {
            stbn_io::content_of(&want)
        };
        let formats = stbn_io::Format::storing(format.sample, content);
        assert!(formats.len() >= 2, "{start}");
        for (i, a) in formats.iter().enumerate() {
            let b = formats[(i + 1) % formats.len()];
            let da = dir.join(format!("{start}-{kind}-{a}"));
            let db = dir.join(format!("{start}-{kind}-{a}-{b}"));
            convert(&dir, &src, &da, a.name());
            convert(&dir, &da, &db, b.name());
            let got = stbn_io::load_all(&db, &Default::default()).unwrap();
            assert_eq!(got, want, "{kind} {start}: {a} → {b}");
            let m = stbn_io::Manifest::read(&db.join("manifest.json")).unwrap();
            assert_eq!((m.format, m.channels), (b, want.channels));
            if kind != "stbn" {
                assert_eq!(m.kind, kind, "the source's manifest is kept");
            }
        }
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_format_of_another_sample_type_is_refused() {
    let dir = temp("bad");
    let o = stbn(
        &[
            "generate",
            "--size",
            "8x8x4",
            "--no-report",
            "-q",
            "--out",
            "m",
        ],
        &dir,
    );
    ok(&o);
    // A .bin whose sidecar declares 10^12 cells, and a DDS cut short.
    std::fs::write(dir.join("lying.bin"), [0u8; 64]).unwrap();
    std::fs::write(
        dir.join("lying.bin.json"),
        r#"{"shape":[1000000,1000000],"channels":1,"sample":"u8","byte_order":"little","order":"","bytes":64,"values":""}"#,
    )
    .unwrap();
    let o = stbn(&["convert", "m", "dds", "--format", "dds"], &dir);
    ok(&o);
    let dds = std::fs::read(dir.join("dds/stbn_8x8x4.dds")).unwrap();
    std::fs::write(dir.join("short.dds"), &dds[..dds.len() - 7]).unwrap();
    for (args, want) in [
        (
            &["convert", "m", "never", "--format", "npy-f32"][..],
            "expected one of png8, strip, npy-u8, dds, dds-array, ktx2, ktx2-array, bin",
        ),
        (&["convert", "m", "never", "--format", "exr"], "exr"),
        (&["convert", "m", "never", "--format", "bin-u32"], "bin-u32"),
        (&["convert", "m", "never", "--format", "tiff"], "tiff"),
        (&["convert", "missing", "never"], "missing"),
        (&["convert", "lying.bin", "never"], "lying.bin.json"),
        (&["convert", "short.dds", "never"], "short.dds"),
        (
            &["convert", "m", "never", "--format", "ktx2-u32"],
            "ktx2-u32",
        ),
    ] {
        let o = stbn(args, &dir);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(want), "{args:?}: {err}");
        assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
        assert!(!dir.join("never").exists(), "{args:?} wrote output");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// `--normalize` (shared with analyze and compare) maps a float mask of another convention
/// onto [0, 1) before converting (without it the samples are kept as stored); a vector mask
/// is refused, not silently cut to one channel.
#[test]
fn normalize_maps_floats_of_another_range_and_refuses_vectors() {
    let dir = temp("normalize");
    let values: Vec<f32> = (0..64).map(|i| i as f32 * 2.0 - 1.0).collect(); // −1 … 125
    stbn_io::write_npy(
        &dir.join("wide.npy"),
        &[4, 4, 4],
        &stbn_io::Samples::F32(values),
    )
    .unwrap();
    // Without it, convert keeps the samples as stored.
    ok(&stbn(
        &["convert", "wide.npy", "plain", "--format", "npy-f32"],
        &dir,
    ));
    let plain = stbn_io::read_npy(&dir.join("plain/stbn_4x4x4.npy")).unwrap();
    assert!(matches!(&plain.samples, stbn_io::Samples::F32(v) if v[0] == -1.0 && v[63] == 125.0));
    let o = stbn(
        &[
            "convert",
            "wide.npy",
            "norm",
            "--format",
            "npy-f32",
            "--normalize",
        ],
        &dir,
    );
    ok(&o);
    let back = stbn_io::read_npy(&dir.join("norm/stbn_4x4x4.npy")).unwrap();
    let stbn_io::Samples::F32(v) = back.samples else {
        panic!("f32 samples")
    };
    assert_eq!(v[0], 0.0);
    assert!(v[63] < 1.0 && v[63] > 0.999, "{}", v[63]);
    assert!(v.windows(2).all(|w| w[0] < w[1]));
    let g = stbn(
        &[
            "generate", "--kind", "vec2", "--size", "8x8x2", "--swaps", "10", "--format",
            "npy-f32", "--out", "v", "-q",
        ],
        &dir,
    );
    ok(&g);
    let o = stbn(&["convert", "v", "never", "--normalize"], &dir);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(
        err.contains("--normalize") && err.contains("vector mask"),
        "{err}"
    );
    assert!(!dir.join("never").exists());
    std::fs::remove_dir_all(&dir).unwrap();
}
