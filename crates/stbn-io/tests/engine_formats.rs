//! DDS and KTX2 3D textures: they round-trip, and the `ddsfile` / `ktx2` readers see the
//! documented format, depth and bytes (UNORM, never SNORM; slices in z order, x fastest).

use std::path::PathBuf;

use stbn_core::{Silent, VoidAndClusterBuilder};
use stbn_io::{Format, LoadOptions, MANIFEST_NAME, Manifest, Samples, load, write_ranks};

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

#[test]
fn textures_round_trip_and_carry_the_documented_format() {
    for dims in [&[12usize, 10, 5][..], &[8, 6, 3, 2]] {
        let ranks = VoidAndClusterBuilder::new(dims)
            .seed(5)
            .build()
            .unwrap()
            .generate(&mut Silent)
            .unwrap();
        let depth: usize = dims[2..].iter().product();
        for (format, dxgi, vk) in [
            (Format::Dds8, Some(ddsfile::DxgiFormat::R8_UNorm), None),
            (Format::Dds16, Some(ddsfile::DxgiFormat::R16_UNorm), None),
            (Format::DdsF32, Some(ddsfile::DxgiFormat::R32_Float), None),
            (Format::Ktx2U8, None, Some(ktx2::Format::R8_UNORM)),
            (Format::Ktx2U16, None, Some(ktx2::Format::R16_UNORM)),
            (Format::Ktx2F32, None, Some(ktx2::Format::R32_SFLOAT)),
        ] {
            let dir = temp(format.name());
            let files = write_ranks(&dir, "m", &ranks, format).unwrap();
            assert_eq!(files.len(), 1, "one packed file");
            Manifest {
                manifest_version: 1,
                kind: "scalar".into(),
                shape: dims.to_vec(),
                format: format.name().into(),
                files: files.clone(),
                ..Manifest::default()
            }
            .write(&dir.join(MANIFEST_NAME))
            .unwrap();
            let want = match format {
                Format::Dds8 | Format::Ktx2U8 => Samples::U8(ranks.to_u8()),
                Format::Dds16 | Format::Ktx2U16 => Samples::U16(ranks.to_u16()),
                _ => Samples::F32(ranks.to_f32()),
            };
            let back = load(&dir, &LoadOptions::default()).unwrap();
            assert_eq!(back.dims, dims, "{format:?}");
            assert_eq!(back.samples, want, "{format:?}");
            // The file alone: W×H×(all slices).
            let alone = load(&dir.join(&files[0]), &LoadOptions::default()).unwrap();
            assert_eq!(alone.dims, [dims[0], dims[1], depth]);
            let raw = std::fs::read(dir.join(&files[0])).unwrap();
            if let Some(f) = dxgi {
                let dds = ddsfile::Dds::read(&raw[..]).unwrap();
                assert_eq!(dds.get_dxgi_format(), Some(f));
                assert_eq!(
                    (dds.get_width(), dds.get_height(), dds.get_depth()),
                    (dims[0] as u32, dims[1] as u32, depth as u32)
                );
                let h10 = dds.header10.as_ref().expect("DX10 header");
                assert_eq!(
                    h10.resource_dimension,
                    ddsfile::D3D10ResourceDimension::Texture3D
                );
                assert_eq!(dds.data, bytes(&want));
            }
            if let Some(f) = vk {
                let r = ktx2::Reader::new(&raw[..]).unwrap();
                let h = r.header();
                assert_eq!(h.format, Some(f));
                assert_eq!(
                    (
                        h.pixel_width,
                        h.pixel_height,
                        h.pixel_depth,
                        h.layer_count,
                        h.level_count
                    ),
                    (dims[0] as u32, dims[1] as u32, depth as u32, 0, 1)
                );
                assert!(r.basic_dfd().is_some(), "a basic data format descriptor");
                assert_eq!(r.levels().next().unwrap().data, &bytes(&want)[..]);
            }
            std::fs::remove_dir_all(&dir).unwrap();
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
    for format in [Format::Dds8, Format::Ktx2U8] {
        let files = write_ranks(&dir, "m", &ranks, format).unwrap();
        let raw = std::fs::read(dir.join(&files[0])).unwrap();
        let ext = if format == Format::Dds8 {
            "dds"
        } else {
            "ktx2"
        };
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
    assert!(stbn_io::write_dds(&dir.join("r.dds"), &[2, 2], &Samples::U32(vec![0; 4])).is_err());
    std::fs::remove_dir_all(&dir).unwrap();
}
