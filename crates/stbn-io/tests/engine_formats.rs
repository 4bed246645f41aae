//! DDS and KTX2 3D textures and 2D texture arrays of 1–4 channels: the `ddsfile` / `ktx2`
//! readers see the documented format, depth or layer count and bytes (UNORM, never SNORM;
//! slices in z order, x fastest; three components padded to RGBA).

use std::path::PathBuf;

use stbn_core::{Silent, VectorMask, VoidAndClusterBuilder};
use stbn_io::{
    Container, Format, LoadOptions, SampleType, Samples, load, load_all, write_ranks, write_vectors,
};

fn temp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("stbn-engine-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn bytes(s: &Samples) -> Vec<u8> {
    match s {
        Samples::U8(v) => v.clone(),
        Samples::U16(v) => v.iter().flat_map(|x| x.to_le_bytes()).collect(),
        Samples::U32(v) => v.iter().flat_map(|x| x.to_le_bytes()).collect(),
        Samples::F32(v) => v.iter().flat_map(|x| x.to_le_bytes()).collect(),
    }
}

/// The texels a texture of `c` components stores: three are padded to RGBA.
fn stored(s: &Samples, c: usize) -> (Vec<u8>, usize) {
    if c != 3 {
        return (bytes(s), c);
    }
    let pad = |v: Vec<u8>, size: usize, one: &[u8]| -> Vec<u8> {
        v.chunks(3 * size).flat_map(|t| [t, one].concat()).collect()
    };
    match s {
        Samples::U8(_) => (pad(bytes(s), 1, &[255]), 4),
        Samples::U16(_) => (pad(bytes(s), 2, &[255, 255]), 4),
        _ => (pad(bytes(s), 4, &1f32.to_le_bytes()), 4),
    }
}

fn dxgi(sample: SampleType, c: usize) -> ddsfile::DxgiFormat {
    use ddsfile::DxgiFormat as D;
    match (sample, c) {
        (SampleType::U8, 1) => D::R8_UNorm,
        (SampleType::U8, 2) => D::R8G8_UNorm,
        (SampleType::U8, _) => D::R8G8B8A8_UNorm,
        (SampleType::U16, 1) => D::R16_UNorm,
        (SampleType::U16, 2) => D::R16G16_UNorm,
        (SampleType::U16, _) => D::R16G16B16A16_UNorm,
        (_, 1) => D::R32_Float,
        (_, 2) => D::R32G32_Float,
        _ => D::R32G32B32A32_Float,
    }
}

fn vk(sample: SampleType, c: usize) -> ktx2::Format {
    use ktx2::Format as K;
    match (sample, c) {
        (SampleType::U8, 1) => K::R8_UNORM,
        (SampleType::U8, 2) => K::R8G8_UNORM,
        (SampleType::U8, _) => K::R8G8B8A8_UNORM,
        (SampleType::U16, 1) => K::R16_UNORM,
        (SampleType::U16, 2) => K::R16G16_UNORM,
        (SampleType::U16, _) => K::R16G16B16A16_UNORM,
        (_, 1) => K::R32_SFLOAT,
        (_, 2) => K::R32G32_SFLOAT,
        _ => K::R32G32B32A32_SFLOAT,
    }
}

#[test]
fn textures_carry_the_documented_format_extent_and_bytes() {
    let textures: Vec<Format> = Format::all()
        .filter(|f| {
            matches!(
                f.container,
                Container::Dds | Container::DdsArray | Container::Ktx2 | Container::Ktx2Array
            )
        })
        .collect();
    assert_eq!(textures.len(), 12);
    for dims in [&[12usize, 10, 5][..], &[8, 6, 3, 2]] {
        let depth: usize = dims[2..].iter().product();
        let ranks = VoidAndClusterBuilder::new(dims)
            .seed(5)
            .build()
            .unwrap()
            .generate(&mut Silent)
            .unwrap();
        for &format in &textures {
            for c in 1..=4 {
                let dir = temp(&format!("{format}-{c}"));
                let (files, samples) = if c == 1 {
                    let f = write_ranks(&dir, "m", &ranks, format).unwrap();
                    (f, Samples::from_ranks(&ranks, format.sample))
                } else {
                    let n: usize = dims.iter().product::<usize>() * c;
                    let v: Vec<f32> = (0..n).map(|i| (i % 97) as f32 / 48.5 - 1.0).collect();
                    let mask = VectorMask::new(dims, c, v.clone()).unwrap();
                    let f = write_vectors(&dir, "m", &mask, format).unwrap();
                    (f, Samples::from_components(&v, format.sample))
                };
                assert_eq!(files.len(), 1, "one packed file");
                let (want, tc) = stored(&samples, c);
                let raw = std::fs::read(dir.join(&files[0])).unwrap();
                let array = matches!(format.container, Container::DdsArray | Container::Ktx2Array);
                if matches!(format.container, Container::Dds | Container::DdsArray) {
                    let dds = ddsfile::Dds::read(&raw[..]).unwrap();
                    assert_eq!(
                        dds.get_dxgi_format(),
                        Some(dxgi(format.sample, c)),
                        "{format}"
                    );
                    let h10 = dds.header10.as_ref().expect("DX10 header");
                    if array {
                        assert_eq!(
                            h10.resource_dimension,
                            ddsfile::D3D10ResourceDimension::Texture2D
                        );
                        assert_eq!(dds.get_num_array_layers(), depth as u32);
                        assert_eq!(dds.get_depth(), 1);
                    } else {
                        assert_eq!(
                            h10.resource_dimension,
                            ddsfile::D3D10ResourceDimension::Texture3D
                        );
                        assert_eq!(dds.get_depth(), depth as u32);
                        assert_eq!(dds.get_num_array_layers(), 1);
                    }
                    assert_eq!(
                        (dds.get_width(), dds.get_height()),
                        (dims[0] as u32, dims[1] as u32)
                    );
                    assert_eq!(dds.data, want, "{format} c {c}");
                } else {
                    let r = ktx2::Reader::new(&raw[..]).unwrap();
                    let h = r.header();
                    assert_eq!(h.format, Some(vk(format.sample, c)), "{format}");
                    let (d, layers) = if array {
                        (0, depth as u32)
                    } else {
                        (depth as u32, 0)
                    };
                    assert_eq!(
                        (
                            h.pixel_width,
                            h.pixel_height,
                            h.pixel_depth,
                            h.layer_count,
                            h.level_count
                        ),
                        (dims[0] as u32, dims[1] as u32, d, layers, 1)
                    );
                    let dfd = r.basic_dfd().expect("a basic data format descriptor");
                    assert_eq!(
                        dfd.sample_information.len(),
                        tc,
                        "one DFD sample per channel"
                    );
                    assert_eq!(r.levels().next().unwrap().data, &want[..], "{format} c {c}");
                }
                // Read back alone: W×H×(all slices), the stored channels.
                let alone = load_all(&dir.join(&files[0]), &LoadOptions::default()).unwrap();
                assert_eq!(alone.dims, [dims[0], dims[1], depth]);
                assert_eq!(alone.channels, tc);
                std::fs::remove_dir_all(&dir).unwrap();
            }
        }
    }
}

#[test]
fn corrupt_textures_are_clear_errors() {
    let dir = temp("bad");
    let ranks = VoidAndClusterBuilder::new(&[8, 8, 4])
        .build()
        .unwrap()
        .generate(&mut Silent)
        .unwrap();
    for format in ["dds".parse::<Format>().unwrap(), "ktx2".parse().unwrap()] {
        let files = write_ranks(&dir, "m", &ranks, format).unwrap();
        let raw = std::fs::read(dir.join(&files[0])).unwrap();
        let ext = format.extension();
        for (name, data) in [
            (format!("truncated.{ext}"), raw[..raw.len() - 10].to_vec()),
            (
                format!("magic.{ext}"),
                [b"XXXX".as_slice(), &raw[4..]].concat(),
            ),
            (format!("empty.{ext}"), Vec::new()),
        ] {
            let p = dir.join(&name);
            std::fs::write(&p, data).unwrap();
            let e = load(&p, &LoadOptions::default()).unwrap_err().to_string();
            assert!(e.contains(&name), "{name}: {e}");
        }
    }
    // u32 ranks have no texture format.
    let ranks32 = stbn_io::LoadedMask::scalar(vec![2, 2], Samples::U32(vec![0; 4]));
    let e = stbn_io::write_dds(&dir.join("r.dds"), &ranks32, stbn_io::Layout::Volume).unwrap_err();
    assert!(e.to_string().contains("no texture format"), "{e}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn lying_texture_headers_and_bin_sidecars_are_refused_before_allocating() {
    let dir = temp("lying");
    let ranks = VoidAndClusterBuilder::new(&[8, 8, 4])
        .build()
        .unwrap()
        .generate(&mut Silent)
        .unwrap();
    // A DDS header declaring 65536³ texels over 256 bytes of data.
    let files = write_ranks(&dir, "m", &ranks, "dds".parse().unwrap()).unwrap();
    let mut dds = ddsfile::Dds::read(&std::fs::read(dir.join(&files[0])).unwrap()[..]).unwrap();
    dds.header.width = 65536;
    dds.header.height = 65536;
    dds.header.depth = Some(65536);
    let mut raw = Vec::new();
    dds.write(&mut raw).unwrap();
    let p = dir.join("huge.dds");
    std::fs::write(&p, raw).unwrap();
    let e = load(&p, &LoadOptions::default()).unwrap_err().to_string();
    assert!(e.contains("huge.dds") && e.contains("65536"), "{e}");
    // A KTX2 whose level index points past the end of the file.
    let files = write_ranks(&dir, "k", &ranks, "ktx2".parse().unwrap()).unwrap();
    let mut raw = std::fs::read(dir.join(&files[0])).unwrap();
    let level = ktx2::Header::LENGTH;
    raw[level + 8..level + 16].copy_from_slice(&(1u64 << 40).to_le_bytes());
    let p = dir.join("past.ktx2");
    std::fs::write(&p, raw).unwrap();
    let e = load(&p, &LoadOptions::default()).unwrap_err().to_string();
    assert!(e.contains("past.ktx2"), "{e}");
    // .bin: a sidecar that lies about the shape, names an unknown sample type, or is missing;
    // a truncated .bin; a NaN in a float .bin.
    let files = write_ranks(&dir, "b", &ranks, "bin-f32".parse().unwrap()).unwrap();
    let (bin, side) = (dir.join(&files[0]), dir.join(&files[1]));
    let good = std::fs::read_to_string(&side).unwrap();
    let cases = [
        (
            good.replace("\"shape\": [\n    8,", "\"shape\": [\n    800000000,"),
            "at most",
        ),
        (good.replace("\"f32\"", "\"f64\""), "sample 'f64'"),
        (good.replace("\"little\"", "\"big\""), "byte_order 'big'"),
        (
            good.replace("\"channels\": 1", "\"channels\": 9"),
            "channels 9",
        ),
        ("{".to_string(), "not a valid .bin sidecar"),
    ];
    for (text, want) in cases {
        std::fs::write(&side, &text).unwrap();
        let e = load(&bin, &LoadOptions::default()).unwrap_err().to_string();
        assert!(e.contains(want) && e.contains("b.bin.json"), "{want}: {e}");
    }
    std::fs::write(&side, &good).unwrap();
    let data = std::fs::read(&bin).unwrap();
    std::fs::write(&bin, &data[..data.len() - 4]).unwrap();
    let e = load(&bin, &LoadOptions::default()).unwrap_err().to_string();
    assert!(
        e.contains("holds 1020 bytes") && e.contains("needs 1024"),
        "{e}"
    );
    let mut nan = data.clone();
    nan[40..44].copy_from_slice(&f32::NAN.to_le_bytes());
    std::fs::write(&bin, &nan).unwrap();
    let e = load(&bin, &LoadOptions::default()).unwrap_err().to_string();
    assert!(e.contains("index 10 is not finite"), "{e}");
    std::fs::remove_file(&side).unwrap();
    let e = load(&bin, &LoadOptions::default()).unwrap_err().to_string();
    assert!(e.contains("b.bin.json"), "{e}");
    std::fs::remove_dir_all(&dir).unwrap();
}
