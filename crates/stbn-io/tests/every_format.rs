//! Every format × every mask kind it supports (ranks, u8/u16/f32 values, vec1…vec4) writes and
//! reads back exactly — through the manifest and, for single files, alone — and every
//! combination it does not support is refused by name.

use std::path::PathBuf;

use stbn_core::{Ranks, ScalarMask, Silent, VectorMask, VoidAndClusterBuilder};
use stbn_io::{
    Container, Content, Format, LoadOptions, MANIFEST_NAME, Manifest, SampleType, Samples, load,
    load_all, load_vectors, write_ranks, write_values, write_vectors,
};

fn temp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("stbn-every-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn ranks(dims: &[usize]) -> Ranks {
    VoidAndClusterBuilder::new(dims)
        .seed(2)
        .build()
        .unwrap()
        .generate(&mut Silent)
        .unwrap()
}

/// Components in [−1, 1] covering the range, a few exactly on bin edges.
fn components(n: usize) -> Vec<f32> {
    (0..n)
        .map(|i| ((i * 37) % n) as f32 / n as f32 * 2.0 - 1.0)
        .collect()
}

fn no_temp_files(dir: &std::path::Path) {
    assert!(
        std::fs::read_dir(dir).unwrap().all(|e| !e
            .unwrap()
            .file_name()
            .to_string_lossy()
            .contains(".tmp-"))
    );
}

#[test]
fn ranks_round_trip_in_every_format() {
    let dims = [12, 10, 5];
    let r = ranks(&dims);
    for format in Format::all() {
        let dir = temp(&format!("ranks-{format}"));
        let files = write_ranks(&dir, "m", &r, format).unwrap();
        Manifest::new("scalar", &dims, Content::Ranks, format, files.clone())
            .write(&dir.join(MANIFEST_NAME))
            .unwrap();
        let want = Samples::from_ranks(&r, format.sample);
        let back = load(&dir, &LoadOptions::default()).unwrap();
        assert_eq!(
            (back.dims.as_slice(), back.channels),
            (&dims[..], 1),
            "{format}"
        );
        assert_eq!(back.samples, want, "{format}");
        // The first file alone: packed formats hold the whole mask.
        if !format.per_slice() {
            let alone = load(
                &dir.join(&files[0]),
                &LoadOptions {
                    slice_height: Some(10),
                    ..LoadOptions::default()
                },
            )
            .unwrap();
            assert_eq!(alone.samples, want, "{format} alone");
            assert_eq!(alone.dims.iter().product::<usize>(), 600, "{format} alone");
        }
        no_temp_files(&dir);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}

#[test]
fn values_round_trip_at_their_precision() {
    let dims = [6, 4, 3];
    let values: Vec<f32> = (0..72).map(|i| ((i * 37) % 72) as f32 / 72.0).collect();
    let mask = ScalarMask::new(&dims, values.clone()).unwrap();
    for format in Format::all() {
        let dir = temp(&format!("values-{format}"));
        if format.sample == SampleType::U32 {
            let e = write_values(&dir, "m", &mask, format)
                .unwrap_err()
                .to_string();
            assert!(e.contains("npy-f32"), "{format}: {e}");
            continue;
        }
        let files = write_values(&dir, "m", &mask, format).unwrap();
        Manifest::new("values", &dims, Content::Values, format, files)
            .write(&dir.join(MANIFEST_NAME))
            .unwrap();
        let back = load(&dir, &LoadOptions::default()).unwrap();
        assert_eq!(
            back.samples,
            Samples::from_values(&values, format.sample),
            "{format}"
        );
        let step = match format.sample {
            SampleType::U8 => 1.0 / 256.0,
            SampleType::U16 => 1.0 / 65536.0,
            _ => 0.0,
        };
        for (a, b) in back.to_scalar().values().iter().zip(&values) {
            // Stored ⌊v·levels⌋ reads back as the bin centre.
            assert!((a - b).abs() <= step * 0.5 + 1e-7, "{format}: {a} vs {b}");
        }
        std::fs::remove_dir_all(&dir).unwrap();
    }
}

#[test]
fn vectors_round_trip_in_every_format_that_holds_them() {
    let dims = [5, 3, 4];
    let mut held = 0;
    for c in 1..=4 {
        let vals = components(60 * c);
        let mask = VectorMask::new(&dims, c, vals.clone()).unwrap();
        for format in Format::all() {
            let dir = temp(&format!("vec{c}-{format}"));
            if let Err(why) = format.supports(Content::Vectors(c)) {
                let e = write_vectors(&dir, "v", &mask, format)
                    .unwrap_err()
                    .to_string();
                assert!(e.contains(&why), "{format}: {e}");
                std::fs::remove_dir_all(&dir).unwrap();
                continue;
            }
            held += 1;
            let files = write_vectors(&dir, "v", &mask, format).unwrap();
            Manifest::new(
                format!("vec{c}"),
                &dims,
                Content::Vectors(c),
                format,
                files.clone(),
            )
            .write(&dir.join(MANIFEST_NAME))
            .unwrap();
            // The stored samples are exactly the encoding of the components.
            let raw = load_all(&dir, &LoadOptions::default()).unwrap();
            assert_eq!(
                (raw.dims.as_slice(), raw.channels),
                (&dims[..], c),
                "{format}"
            );
            assert_eq!(
                raw.samples,
                Samples::from_components(&vals, format.sample),
                "{format}"
            );
            // Decoded components within half a bin.
            let tol = match format.sample {
                SampleType::U8 => 1.0 / 256.0 + 1e-6,
                SampleType::U16 => 1.0 / 65536.0 + 1e-6,
                _ => 0.0,
            };
            let back = load_vectors(&dir).unwrap();
            assert_eq!(back.channels(), c);
            for (a, b) in back.values().iter().zip(&vals) {
                assert!((a - b).abs() <= tol, "{format} vec{c}: {a} vs {b}");
            }
            // Any channel reads as a scalar mask in [0, 1); one past the last is refused.
            let last = load(
                &dir,
                &LoadOptions {
                    channel: c - 1,
                    ..LoadOptions::default()
                },
            )
            .unwrap();
            for (i, v) in last.to_scalar().values().iter().enumerate() {
                let want = (vals[c * i + c - 1] + 1.0) / 2.0;
                assert!(
                    (v - want).abs() <= tol / 2.0 + 1e-6,
                    "{format}: {v} vs {want}"
                );
            }
            let over = LoadOptions {
                channel: c,
                ..LoadOptions::default()
            };
            if c > 1 {
                let e = load(&dir, &over).unwrap_err().to_string();
                assert!(e.contains(&format!("channel {c}")), "{format}: {e}");
            }
            // Textures and .bin carry their channel count: they read alone as vectors.
            if matches!(
                format.container,
                Container::Dds
                    | Container::DdsArray
                    | Container::Ktx2
                    | Container::Ktx2Array
                    | Container::Bin
            ) && c > 1
            {
                let alone = load_vectors(&dir.join(&files[0])).unwrap();
                let stored = if c == 3 { 4 } else { c };
                let want = if format.container == Container::Bin {
                    c
                } else {
                    stored
                };
                assert_eq!(alone.channels(), want, "{format} alone");
            }
            std::fs::remove_dir_all(&dir).unwrap();
        }
    }
    // png8, exr, npy ×3, dds ×3, dds-array ×3, ktx2 ×3, ktx2-array ×3, bin ×3 for each c.
    assert_eq!(held, 4 * 20);
}

/// Writes `mask` in `format` with its manifest and reads it back whole.
fn through(
    dir: &std::path::Path,
    mask: &stbn_io::LoadedMask,
    format: Format,
) -> stbn_io::LoadedMask {
    let files = stbn_io::write_loaded(dir, "m", mask, format).unwrap();
    let content = stbn_io::content_of(mask);
    Manifest::new("any", &mask.dims, content, format, files)
        .write(&dir.join(MANIFEST_NAME))
        .unwrap();
    load_all(dir, &LoadOptions::default()).unwrap()
}

#[test]
fn every_ordered_pair_of_formats_keeps_the_samples() {
    let dims = [6, 5, 4];
    let r = ranks(&dims);
    let mut pairs = 0;
    for content in [Content::Ranks, Content::Vectors(2), Content::Vectors(3)] {
        for sample in [
            SampleType::U8,
            SampleType::U16,
            SampleType::U32,
            SampleType::F32,
        ] {
            let start = match content {
                Content::Vectors(c) => stbn_io::LoadedMask {
                    dims: dims.to_vec(),
                    channels: c,
                    samples: Samples::from_components(&components(120 * c), sample),
                },
                _ => stbn_io::LoadedMask::scalar(dims.to_vec(), Samples::from_ranks(&r, sample)),
            };
            let formats = Format::storing(sample, content);
            for &a in &formats {
                let dir = temp(&format!("pair-{a}-{}", start.channels));
                let in_a = through(&dir.join("a"), &start, a);
                for &b in &formats {
                    let in_b = through(&dir.join(format!("b-{b}")), &in_a, b);
                    assert_eq!(in_b, start, "{a} → {b}, {} channel(s)", start.channels);
                    pairs += 1;
                }
                // Another sample type is refused by name.
                let other = Format::all()
                    .find(|f| f.sample != sample && f.holds(content))
                    .unwrap();
                let e = stbn_io::write_loaded(&dir.join("x"), "m", &in_a, other)
                    .unwrap_err()
                    .to_string();
                assert!(
                    e.contains(&format!("stores {} samples", other.sample.name())),
                    "{e}"
                );
                std::fs::remove_dir_all(&dir).unwrap();
            }
        }
    }
    // Scalars: 8 u8, 8 u16, 2 u32, 7 f32 formats; vectors: 7 u8, 6 u16, 7 f32 (each for c = 2, 3).
    assert_eq!(pairs, 64 + 64 + 4 + 49 + 2 * (49 + 36 + 49));
}

#[test]
fn ranks_of_2_to_the_25_cells_stay_distinct_as_f64_and_u32_and_f32_is_refused() {
    // 8192×4096 = 2^25 cells, ranks in order: the largest mask the supplement's 64⁴ row
    // exceeds, built directly (no generation needed to test the encodings).
    let n = 1usize << 25;
    let shape = stbn_core::Shape::new(&[8192, 4096]).unwrap();
    let r = Ranks::new(
        shape,
        (0..n as u32).collect(),
        stbn_core::RankDomain::Global,
    );
    assert!(!r.f32_distinct());
    // f32 merges neighbours in [0.5, 1) and rounds the top rank up to 1.0, outside [0, 1)
    // (what the check prevents)...
    let f = r.to_f32();
    assert!(
        f.windows(2).any(|w| w[0] == w[1]),
        "f32 values all distinct"
    );
    assert_eq!(f[n - 1], 1.0);
    drop(f);
    // ... f64 keeps every rank apart.
    let d = r.to_f64();
    assert!(d.windows(2).all(|w| w[0] < w[1]));
    drop(d);
    let dir = temp("big-ranks");
    let e = write_ranks(&dir, "m", &r, Format::NPY_F32)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("33554432 levels") && e.contains("bin-u32"),
        "{e}"
    );
    // The u32 path keeps them exactly.
    let files = write_ranks(&dir, "m", &r, Format::NPY_RANKS).unwrap();
    let back = load_all(&dir.join(&files[0]), &LoadOptions::default()).unwrap();
    assert_eq!(back.samples, Samples::U32(r.as_slice().to_vec()));
    std::fs::remove_dir_all(&dir).unwrap();
    // Just below 2^24 levels f32 is still distinct.
    let m = (1usize << 24) - 1;
    let s = stbn_core::Shape::new(&[m]).unwrap();
    let small = Ranks::new(s, (0..m as u32).collect(), stbn_core::RankDomain::Global);
    assert!(small.f32_distinct());
    assert!(small.to_f32().windows(2).all(|w| w[0] < w[1]));
}
