//! Every format writes and reads back exactly; corrupt and mismatched inputs are clear errors.

use std::path::PathBuf;

use stbn_core::{ScalarMask, Silent, VectorMask, VoidAndClusterBuilder};
use stbn_io::{
    Format, IoError, LoadOptions, MANIFEST_NAME, Manifest, Samples, load, load_vectors,
    write_ranks, write_values, write_vectors,
};

fn temp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("stbn-io-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn manifest(dims: &[usize], format: Format, files: Vec<String>) -> Manifest {
    Manifest {
        manifest_version: 1,
        kind: "scalar".into(),
        shape: dims.to_vec(),
        format: format.name().into(),
        files,
        ..Manifest::default()
    }
}

#[test]
fn every_format_round_trips() {
    let dims = [12, 10, 5];
    let ranks = VoidAndClusterBuilder::new(&dims)
        .seed(2)
        .build()
        .unwrap()
        .generate(&mut Silent)
        .unwrap();
    for format in [
        Format::Png8,
        Format::Png16,
        Format::Strip8,
        Format::Strip16,
        Format::NpyRanks,
        Format::NpyF32,
        Format::NpyU8,
        Format::NpyU16,
    ] {
        let dir = temp(format.name());
        let files = write_ranks(&dir, "m", &ranks, format).unwrap();
        manifest(&dims, format, files.clone())
            .write(&dir.join(MANIFEST_NAME))
            .unwrap();
        let back = load(&dir, &LoadOptions::default()).unwrap();
        assert_eq!(back.dims, dims, "{format:?}");
        let want = match format {
            Format::Png8 | Format::Strip8 | Format::NpyU8 => Samples::U8(ranks.to_u8()),
            Format::Png16 | Format::Strip16 | Format::NpyU16 => Samples::U16(ranks.to_u16()),
            Format::NpyRanks => Samples::U32(ranks.as_slice().to_vec()),
            Format::NpyF32 => Samples::F32(ranks.to_f32()),
            _ => unreachable!("not in this list (textures: tests/engine_formats.rs)"),
        };
        assert_eq!(back.samples, want, "{format:?}");
        // The files alone (no manifest) also load.
        std::fs::remove_file(dir.join(MANIFEST_NAME)).unwrap();
        let alone = match format {
            Format::Png8 | Format::Png16 => load(&dir, &LoadOptions::default()).unwrap(),
            _ => load(
                &dir.join(&files[0]),
                &LoadOptions {
                    slice_height: Some(10),
                    ..LoadOptions::default()
                },
            )
            .unwrap(),
        };
        assert_eq!(alone.samples, want, "{format:?} without manifest");
        assert_eq!(alone.dims, dims);
        // No temporary files left behind.
        assert!(
            std::fs::read_dir(&dir).unwrap().all(|e| !e
                .unwrap()
                .file_name()
                .to_string_lossy()
                .contains(".tmp-"))
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }
}

#[test]
fn nvidia_style_slices_sort_by_number_not_text() {
    let dir = temp("nvidia");
    for i in 0..12u8 {
        let name = format!("stbn_scalar_2Dx1Dx1D_4x4x12x1_{i}.png");
        stbn_io::write_gray_png(&dir.join(name), 4, 4, &Samples::U8(vec![i; 16])).unwrap();
    }
    let m = load(&dir, &LoadOptions::default()).unwrap();
    assert_eq!(m.dims, vec![4, 4, 12, 1]);
    let Samples::U8(v) = m.samples else { panic!() };
    for i in 0..12 {
        assert_eq!(v[i * 16], i as u8);
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn bad_inputs_are_named_errors() {
    let dir = temp("bad");
    // Truncated PNG
    let ranks = VoidAndClusterBuilder::new(&[8, 8, 2])
        .build()
        .unwrap()
        .generate(&mut Silent)
        .unwrap();
    let files = write_ranks(&dir, "m", &ranks, Format::Strip8).unwrap();
    let strip = dir.join(&files[0]);
    let bytes = std::fs::read(&strip).unwrap();
    std::fs::write(&strip, &bytes[..bytes.len() / 2]).unwrap();
    let e = load(&strip, &LoadOptions::default()).unwrap_err();
    assert!(matches!(e, IoError::Format { .. }), "{e}");
    // Wrong strip geometry: 8x16 strip with slice height 5
    std::fs::write(&strip, &bytes).unwrap();
    let e = load(
        &strip,
        &LoadOptions {
            slice_height: Some(5),
            ..LoadOptions::default()
        },
    )
    .unwrap_err();
    assert!(
        e.to_string().contains("multiple of the slice height 5"),
        "{e}"
    );
    // Truncated npy
    let files = write_ranks(&dir, "n", &ranks, Format::NpyRanks).unwrap();
    let npy = dir.join(&files[0]);
    let bytes = std::fs::read(&npy).unwrap();
    std::fs::write(&npy, &bytes[..bytes.len() - 3]).unwrap();
    let e = load(&npy, &LoadOptions::default()).unwrap_err();
    assert!(e.to_string().contains("needs"), "{e}");
    // Not an npy at all
    std::fs::write(&npy, b"hello").unwrap();
    assert!(load(&npy, &LoadOptions::default()).is_err());
    // Missing path
    let e = load(&dir.join("nope.npy"), &LoadOptions::default()).unwrap_err();
    assert!(matches!(e, IoError::Io { .. }));
    // Folder with nothing to read
    let empty = dir.join("empty");
    std::fs::create_dir_all(&empty).unwrap();
    assert!(load(&empty, &LoadOptions::default()).is_err());
    // Slices of different sizes
    let mixed = dir.join("mixed");
    std::fs::create_dir_all(&mixed).unwrap();
    stbn_io::write_gray_png(&mixed.join("a_0.png"), 4, 4, &Samples::U8(vec![0; 16])).unwrap();
    stbn_io::write_gray_png(&mixed.join("a_1.png"), 4, 2, &Samples::U8(vec![0; 8])).unwrap();
    let e = load(&mixed, &LoadOptions::default()).unwrap_err();
    assert!(e.to_string().contains("first slice is 4x4"), "{e}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn value_masks_round_trip_at_their_precision() {
    let dims = [6, 4, 3];
    let values: Vec<f32> = (0..72).map(|i| ((i * 37) % 72) as f32 / 72.0).collect();
    let mask = ScalarMask::new(&dims, values.clone()).unwrap();
    for (format, step) in [
        (Format::Png8, 1.0 / 256.0),
        (Format::Png16, 1.0 / 65536.0),
        (Format::Strip8, 1.0 / 256.0),
        (Format::NpyU16, 1.0 / 65536.0),
        (Format::NpyF32, 0.0),
    ] {
        let dir = temp(&format!("values-{}", format.name()));
        let files = write_values(&dir, "m", &mask, format).unwrap();
        manifest(&dims, format, files)
            .write(&dir.join(MANIFEST_NAME))
            .unwrap();
        let back = load(&dir, &LoadOptions::default()).unwrap();
        assert_eq!(back.dims, dims);
        let got = back.to_scalar();
        for (a, b) in got.values().iter().zip(&values) {
            // Stored ⌊v·levels⌋ reads back as the bin centre.
            assert!(
                (a - b).abs() <= step as f32 * 0.5 + 1e-7,
                "{}: {a} vs {b}",
                format.name()
            );
        }
        std::fs::remove_dir_all(&dir).unwrap();
    }
    let dir = temp("values-npy");
    assert!(write_values(&dir, "m", &mask, Format::NpyRanks).is_err());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn vector_masks_round_trip_as_rgba_png_and_float_npy() {
    let dims = [5, 3, 2];
    let vals: Vec<f32> = (0..60)
        .map(|i| ((i * 7) % 60) as f32 / 30.0 - 1.0)
        .collect();
    let mask = VectorMask::new(&dims, 2, vals.clone()).unwrap();
    for format in [Format::Png8, Format::NpyF32, Format::Exr] {
        let dir = temp(&format!("vec-{}", format.name()));
        let files = write_vectors(&dir, "v", &mask, format).unwrap();
        let mut m = manifest(&dims, format, files);
        m.kind = "vec2".into();
        m.channels = 2;
        m.write(&dir.join(MANIFEST_NAME)).unwrap();
        let back = load_vectors(&dir).unwrap();
        assert_eq!((back.dims(), back.channels()), (&dims[..], 2));
        let tol = if format == Format::Png8 {
            1.0 / 256.0 + 1e-6
        } else {
            0.0
        };
        for (a, b) in back.values().iter().zip(&vals) {
            assert!((a - b).abs() <= tol, "{}: {a} vs {b}", format.name());
        }
        // Any one channel reads as a scalar mask in [0, 1).
        let ch1 = load(
            &dir,
            &LoadOptions {
                channel: 1,
                ..LoadOptions::default()
            },
        )
        .unwrap();
        assert_eq!(ch1.dims, dims);
        let s = ch1.to_scalar();
        for (i, v) in s.values().iter().enumerate() {
            assert!((v - (vals[2 * i + 1] + 1.0) / 2.0).abs() <= 0.5 / 256.0 + 1e-6);
        }
        let bad = load(
            &dir,
            &LoadOptions {
                channel: 2,
                ..LoadOptions::default()
            },
        );
        assert!(bad.unwrap_err().to_string().contains("channel 2"));
        std::fs::remove_dir_all(&dir).unwrap();
    }
    // The RGBA slices carry NVIDIA's encoding, alpha 255.
    let dir = temp("vec-encoding");
    let files = write_vectors(&dir, "v", &mask, Format::Png8).unwrap();
    let (_, _, a) = stbn_io::read_png_channel(&dir.join(&files[0]), 3).unwrap();
    assert_eq!(a, Samples::U8(vec![255; 15]));
    let (_, _, r) = stbn_io::read_png_channel(&dir.join(&files[0]), 0).unwrap();
    let want: Vec<u8> = (0..15)
        .map(|p| stbn_io::encode_unorm8(vals[2 * p]))
        .collect();
    assert_eq!(r, Samples::U8(want));
    assert_eq!(stbn_io::encode_unorm8(-1.0), 0);
    assert_eq!(stbn_io::encode_unorm8(1.0), 255);
    assert_eq!(stbn_io::encode_unorm8(0.0), 128);
    assert!(write_vectors(&dir, "v", &mask, Format::Png16).is_err());
    std::fs::remove_dir_all(&dir).unwrap();
}
