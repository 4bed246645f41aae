//! Files written by numpy itself (tests/fixtures/make_fixtures.py): numpy's default f64,
//! Fortran order, big-endian, integer ranks, bool, .npz; bad ones are refused by name.

use std::path::{Path, PathBuf};

use stbn_io::{LoadOptions, Samples, load};

fn fixture(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures")
        .join(name)
}

fn values(name: &str) -> (Vec<usize>, Vec<f32>) {
    let m = load(&fixture(name), &LoadOptions::default()).unwrap();
    let v = match &m.samples {
        Samples::F32(v) => v.clone(),
        other => panic!("{name}: {other:?} samples, expected f32"),
    };
    (m.dims, v)
}

#[test]
fn numpy_default_fortran_and_big_endian_arrays_read_the_same() {
    let (dims, c) = values("f64_c.npy");
    assert_eq!(dims, [8, 6, 4], "(z, y, x) on disk is x, y, z here");
    assert!(c.iter().all(|v| (0.0..1.0).contains(v)));
    let (fd, f) = values("f64_fortran.npy");
    assert_eq!(
        (fd, &f),
        (dims.clone(), &c),
        "Fortran order is reordered to C order"
    );
    let (bd, b) = values("f32_big_endian.npy");
    assert_eq!(bd, dims);
    assert_eq!(b, c, "f32 of the same values, big-endian");
    let (nd, n) = values("one_array.npz");
    assert_eq!((nd, &n), (dims.clone(), &c));
    let u16 = load(&fixture("u16_big_endian.npy"), &LoadOptions::default()).unwrap();
    let Samples::U16(u) = &u16.samples else {
        panic!("u16")
    };
    // numpy truncated the f64 values; ours are their f32 roundings, so one step either way.
    // A byte-order mistake would be off by thousands.
    for (i, (&q, &v)) in u.iter().zip(&c).enumerate() {
        assert!(
            (q as f64 - (v as f64 * 65536.0).floor()).abs() <= 1.0,
            "cell {i}: {q} vs {v}"
        );
    }
    let ranks = load(&fixture("i64_ranks.npy"), &LoadOptions::default()).unwrap();
    let Samples::U32(r) = &ranks.samples else {
        panic!("ranks")
    };
    let mut sorted = r.clone();
    sorted.sort_unstable();
    assert_eq!(sorted, (0..192).collect::<Vec<u32>>());
    let mask = ranks.to_scalar();
    // The rank order is the order of the f64 values.
    let mut by_value: Vec<usize> = (0..192).collect();
    by_value.sort_by(|&a, &b| c[a].total_cmp(&c[b]));
    assert!(
        by_value
            .windows(2)
            .all(|w| mask.values()[w[0]] < mask.values()[w[1]])
    );
    let (_, bits) = values("bool.npy");
    assert!(bits.iter().zip(&c).all(|(&b, &v)| b == f32::from(v < 0.25)));
    let u8s = load(&fixture("u8.npy"), &LoadOptions::default()).unwrap();
    assert!(matches!(u8s.samples, Samples::U8(_)));
}

#[test]
fn bad_numpy_files_name_what_is_wrong() {
    for (name, want) in [
        ("nan_at_5.npy", "value NaN at index 5"),
        ("negative_rank.npy", "value -1 at index 3"),
        ("two_arrays.npz", "holds 2 arrays"),
        ("complex.npy", "not supported"),
    ] {
        let e = load(&fixture(name), &LoadOptions::default())
            .unwrap_err()
            .to_string();
        assert!(e.contains(want) && e.contains(name), "{name}: {e}");
    }
}

#[test]
fn truncated_and_lying_headers_are_refused_before_allocating() {
    let dir = std::env::temp_dir().join(format!("stbn-npy-bad-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let good = std::fs::read(fixture("f64_c.npy")).unwrap();
    // A header that claims 10^12 × 10^6 cells over 1.5 KB of data.
    let text = String::from_utf8_lossy(&good[10..good.len() - 1536]).into_owned();
    let lie = text.replace("(4, 6, 8)", "(1000000000000, 1000000)");
    let mut lying = good[..8].to_vec();
    lying.extend_from_slice(&(lie.len() as u16).to_le_bytes());
    lying.extend_from_slice(lie.as_bytes());
    lying.extend_from_slice(&good[good.len() - 1536..]);
    for (name, bytes, want) in [
        (
            "truncated.npy",
            good[..good.len() - 7].to_vec(),
            "needs 1536 bytes",
        ),
        ("lying.npy", lying, "1000000000000"),
        ("magic.npy", b"\x93NUMPZ\x01\x00".to_vec(), "header"),
        ("empty.npy", Vec::new(), "header"),
    ] {
        let p = dir.join(name);
        std::fs::write(&p, bytes).unwrap();
        let e = load(&p, &LoadOptions::default()).unwrap_err().to_string();
        assert!(e.contains(want), "{name}: {e}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
