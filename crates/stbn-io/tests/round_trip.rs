//! NVIDIA-style slices, the vector PNG encoding, and corrupt or mismatched inputs as clear
//! errors (every format × mask kind round trip: tests/every_format.rs).

use std::path::PathBuf;

use stbn_core::{Silent, VectorMask, VoidAndClusterBuilder};
use stbn_io::{
    Format, IoError, LoadOptions, Samples, load, write_ranks, write_values, write_vectors,
};

fn temp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("stbn-io-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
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
    let files = write_ranks(&dir, "m", &ranks, Format::STRIP8).unwrap();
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
    let files = write_ranks(&dir, "n", &ranks, Format::NPY_RANKS).unwrap();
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
fn vector_pngs_carry_nvidias_encoding() {
    let dims = [5, 3, 2];
    let vals: Vec<f32> = (0..60)
        .map(|i| ((i * 7) % 60) as f32 / 30.0 - 1.0)
        .collect();
    let mask = VectorMask::new(&dims, 2, vals.clone()).unwrap();
    // The RGBA slices carry NVIDIA's encoding, alpha 255.
    let dir = temp("vec-encoding");
    let files = write_vectors(&dir, "v", &mask, Format::PNG8).unwrap();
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
    let e = write_vectors(&dir, "v", &mask, Format::PNG16).unwrap_err();
    assert!(e.to_string().contains("png8"), "{e}");
    assert!(write_values(&dir, "m", &mask.channel(0), Format::NPY_RANKS).is_err());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn sample_estimates_bound_what_loading_decodes() {
    let dir = temp("estimate");
    let ranks = VoidAndClusterBuilder::new(&[16, 8, 4])
        .build()
        .unwrap()
        .generate(&mut Silent)
        .unwrap();
    for (name, format) in [
        ("png", Format::PNG8),
        ("strip", Format::STRIP8),
        ("npy", Format::NPY_RANKS),
        ("exr", Format::EXR),
        ("dds", "dds16".parse().unwrap()),
    ] {
        let d = dir.join(name);
        let files = write_ranks(&d, "m", &ranks, format).unwrap();
        // The first file alone (slice folders: the folder of numbered PNGs) and with a manifest.
        let alone = if format.per_slice() && format != Format::EXR {
            d.clone()
        } else {
            d.join(&files[0])
        };
        let est = stbn_io::estimate_samples(&alone).unwrap();
        let loaded = stbn_io::load_all(&alone, &LoadOptions::default()).unwrap();
        assert!(
            est >= loaded.samples.len() as u64,
            "{name}: {est} < {}",
            loaded.samples.len()
        );
        assert!(
            est <= 16 * 512 + 4096,
            "{name}: {est} is far above the 512 samples"
        );
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_png_given_the_wrong_number_of_samples_is_refused_and_not_written() {
    let dir = temp("png-count");
    let path = dir.join("wrong.png");
    // Three bytes per pixel for a gray image: one clear error, not the encoder's panic.
    let err = stbn_io::write_gray_png(&path, 4, 4, &Samples::U8(vec![0; 48])).unwrap_err();
    assert!(
        err.to_string()
            .contains("48 samples for a 4×4 image; expected 16"),
        "{err}"
    );
    let err = stbn_io::write_gray_png(&path, 4, 4, &Samples::U8(vec![0; 15])).unwrap_err();
    assert!(err.to_string().contains("expected 16"), "{err}");
    let err = stbn_io::write_rgb_png(&path, 4, 4, &[0; 16]).unwrap_err();
    assert!(err.to_string().contains("expected 48"), "{err}");
    assert!(!path.exists());
    stbn_io::write_gray_png(&path, 4, 4, &Samples::U8(vec![7; 16])).unwrap();
    assert!(path.exists());
}

#[test]
fn texture_files_say_whether_they_are_volumes_or_arrays() {
    let dir = temp("layouts");
    let mask = stbn_io::LoadedMask::scalar(vec![4, 4, 3], Samples::U8((0..48).collect()));
    for layout in [stbn_io::Layout::Volume, stbn_io::Layout::Array] {
        let k = dir.join(format!("{layout:?}.ktx2"));
        stbn_io::write_ktx2(&k, &mask, layout).unwrap();
        assert_eq!(stbn_io::ktx2_layout(&k).unwrap(), layout);
        let d = dir.join(format!("{layout:?}.dds"));
        stbn_io::write_dds(&d, &mask, layout).unwrap();
        assert_eq!(stbn_io::dds_layout(&d).unwrap(), layout);
    }
    let junk = dir.join("junk.ktx2");
    std::fs::write(&junk, b"not a texture").unwrap();
    assert!(stbn_io::ktx2_layout(&junk).is_err());
    assert!(stbn_io::dds_layout(&junk).is_err());
}
