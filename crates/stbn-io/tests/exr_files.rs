//! OpenEXR files written by the reference OpenEXR library (tests/fixtures/
//! make_exr_fixtures.py): ZIP float, PIZ half and tiled images read back to their values.

use std::path::{Path, PathBuf};

use stbn_io::{LoadOptions, Samples, load_all, read_exr};

fn fixture(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures")
        .join(name)
}

/// The values the fixtures hold: channel planes of 10×6.
fn planes() -> Vec<Vec<f32>> {
    let m = load_all(&fixture("exr_values.npy"), &LoadOptions::default()).unwrap();
    assert_eq!(m.dims, [10, 6, 3]);
    let Samples::F32(v) = m.samples else {
        panic!("f32")
    };
    v.chunks(60).map(<[f32]>::to_vec).collect()
}

#[test]
fn exr_files_from_another_tool_read_back() {
    let want = planes();
    for (name, channels, tolerance) in [
        ("zip_rg_float.exr", 2, 0.0),
        ("piz_rgb_half.exr", 3, 1e-3),
        ("tiled_r_float.exr", 1, 0.0),
    ] {
        let (w, h, c, px) = read_exr(&fixture(name)).unwrap();
        assert_eq!((w, h, c), (10, 6, channels), "{name}");
        for k in 0..c {
            for p in 0..60 {
                let (got, exp) = (px[p * c + k], want[k][p]);
                assert!(
                    (got - exp).abs() <= tolerance * exp.abs().max(1.0),
                    "{name} channel {k} pixel {p}: {got} vs {exp}"
                );
            }
        }
    }
}

#[test]
fn lying_and_broken_exr_files_are_refused() {
    let dir = std::env::temp_dir().join(format!("stbn-exr-bad-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let good = std::fs::read(fixture("zip_rg_float.exr")).unwrap();
    for (name, bytes) in [
        ("truncated.exr", good[..good.len() / 2].to_vec()),
        ("magic.exr", [b"XXXX".as_slice(), &good[4..]].concat()),
        ("empty.exr", Vec::new()),
    ] {
        let p = dir.join(name);
        std::fs::write(&p, bytes).unwrap();
        let e = read_exr(&p).unwrap_err().to_string();
        assert!(e.contains(name), "{name}: {e}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
