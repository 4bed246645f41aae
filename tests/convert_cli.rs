//! `stbn convert`: between every pair of formats of one sample type the values stay exactly
//! the same; a format of another type is one clear line, exit 2, nothing written.

mod common;

use common::{stbn, temp};

fn load(p: &std::path::Path) -> stbn_io::LoadedMask {
    stbn_io::load(p, &stbn_io::LoadOptions::default()).unwrap()
}

#[test]
fn conversions_keep_every_value() {
    let dir = temp("pairs");
    for (start, formats) in [
        ("png8", &["png8", "strip", "npy-u8", "dds", "ktx2"][..]),
        (
            "png16",
            &["png16", "strip16", "npy-u16", "dds16", "ktx2-16"],
        ),
        ("npy-f32", &["npy-f32", "dds-f32", "ktx2-f32"]),
    ] {
        let src = dir.join(format!("src-{start}"));
        let o = stbn(
            &[
                "generate",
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
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let want = load(&src);
        // Every ordered pair: a → b → back, compared with the original.
        for a in formats {
            for b in formats {
                let da = dir.join(format!("{start}-{a}"));
                let db = dir.join(format!("{start}-{a}-{b}"));
                for (from, to, f) in [(&src, &da, a), (&da, &db, b)] {
                    let o = stbn(
                        &[
                            "convert",
                            from.to_str().unwrap(),
                            to.to_str().unwrap(),
                            "--format",
                            f,
                        ],
                        &dir,
                    );
                    assert!(
                        o.status.success(),
                        "{a}→{b}: {}",
                        String::from_utf8_lossy(&o.stderr)
                    );
                }
                let got = load(&db);
                assert_eq!(got.dims, want.dims, "{start}: {a} → {b}");
                assert_eq!(got.samples, want.samples, "{start}: {a} → {b}");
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
    assert!(o.status.success());
    for (args, want) in [
        (
            &["convert", "m", "never", "--format", "npy-f32"][..],
            "expected one of png8, strip, npy-u8, dds, ktx2",
        ),
        (&["convert", "m", "never", "--format", "exr"], "exr"),
        (&["convert", "m", "never", "--format", "tiff"], "tiff"),
        (&["convert", "missing", "never"], "missing"),
    ] {
        let o = stbn(args, &dir);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(want), "{args:?}: {err}");
        assert!(!dir.join("never").exists(), "{args:?} wrote output");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
