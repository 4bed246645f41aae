//! What a GPU reads from our texture files through the WGSL snippets equals what the CPU
//! reads from the same files: 3D textures and 2D arrays, tiled over a screen larger than
//! the mask, frame indices past the depth, the layers of a 4-D mask, RG8 vectors. Each
//! classic loader bug (an SNORM view, a depth of D − 1, rows flipped, the + 0.5 dropped,
//! w-minor layers, vectors decoded without the half bin) makes the comparison fail.

use stbn_core::{AxisGroups, Silent, VoidAndClusterBuilder};
use stbn_gpu::{Gpu, MaskTexture, WGSL};
use stbn_io::{LoadedMask, Samples};

/// The GPU, or `None` outside CI when there is none (said on stderr); under `CI=true` no
/// adapter fails the test.
fn gpu() -> Option<Gpu> {
    match Gpu::new() {
        Ok(g) => {
            eprintln!("adapter: {}", g.adapter);
            Some(g)
        }
        Err(e) if std::env::var("CI").is_ok_and(|v| v == "true") => panic!("{e}"),
        Err(e) => {
            eprintln!("skipped: {e}");
            None
        }
    }
}

/// An 8-bit STBN mask of `dims` written as a KTX2 file and read back as stbn-io reads it.
fn mask_file(dims: &[usize], groups: &str, array: bool) -> LoadedMask {
    let ranks = VoidAndClusterBuilder::new(dims)
        .groups(AxisGroups::parse(groups).unwrap())
        .seed(3)
        .build()
        .unwrap()
        .generate(&mut Silent)
        .unwrap();
    let mask = LoadedMask::scalar(dims.to_vec(), Samples::U8(ranks.to_u8()));
    let dir = std::env::temp_dir().join(format!("stbn-gpu-readback-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(format!("{}-{array}.ktx2", dims.len()));
    let layout = if array {
        stbn_io::Layout::Array
    } else {
        stbn_io::Layout::Volume
    };
    stbn_io::write_ktx2(&path, &mask, layout).unwrap();
    stbn_io::read_ktx2(&path).unwrap()
}

/// A screen wider and taller than the mask, not a multiple of it.
const W: u32 = 37;
const H: u32 = 21;

/// A compute entry point over W × H pixels and `frames` frames that stores `read`, an
/// expression of `pixel` (vec2<u32>) and `frame` (u32), per pixel and frame.
fn reads(texture: &str, read: &str) -> String {
    format!(
        "@group(0) @binding(0) var stbn_mask: {texture};
@group(0) @binding(1) var<storage, read_write> out: array<f32>;
@compute @workgroup_size(8, 8, 1)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {{
    if (id.x >= {W}u || id.y >= {H}u) {{ return; }}
    let pixel = id.xy;
    let frame = id.z;
    out[(frame * {H}u + id.y) * {W}u + id.x] = {read};
}}"
    )
}

/// Pixels and frames (of `frames`) where the GPU's value is not `expected(x, y, frame)`.
fn mismatches(got: &[f32], frames: u32, expected: impl Fn(u32, u32, u32) -> f32) -> usize {
    let mut bad = 0;
    for f in 0..frames {
        for y in 0..H {
            for x in 0..W {
                let g = got[((f * H + y) * W + x) as usize];
                if (g - expected(x, y, f)).abs() > 1e-6 {
                    bad += 1;
                }
            }
        }
    }
    bad
}

/// The CPU's value of an 8-bit mask: (v + 0.5) / 256 of the tiled pixel on slice `slice`.
fn cpu_value(mask: &LoadedMask, x: u32, y: u32, slice: usize) -> f32 {
    let Samples::U8(v) = &mask.samples else {
        panic!("an 8-bit mask")
    };
    let (w, h) = (mask.dims[0], mask.dims[1]);
    let i = (slice * h + y as usize % h) * w + x as usize % w;
    (v[i] as f32 + 0.5) / 256.0
}

#[test]
fn a_3d_texture_and_a_2d_array_read_as_the_cpu_reads_them() {
    let Some(gpu) = gpu() else { return };
    let dims = [16, 16, 8];
    let depth = 8u32;
    let frames = 2 * depth + 3;
    let len = (W * H * frames) as usize;
    let expected = |m: &LoadedMask| {
        let m = m.clone();
        move |x, y, f| cpu_value(&m, x, y, (f % depth) as usize)
    };
    let volume = mask_file(&dims, "2Dx1D", false);
    let tex = MaskTexture::from_loaded(&volume, false).unwrap();
    assert_eq!(tex.format, wgpu::TextureFormat::R8Unorm);
    let source = format!(
        "{WGSL}\n{}",
        reads("texture_3d<f32>", "stbn_value(stbn_mask, pixel, frame)")
    );
    let got = gpu.run(&tex, &source, [W, H, frames], len);
    assert_eq!(mismatches(&got, frames, expected(&volume)), 0);

    let array = mask_file(&dims, "2Dx1D", true);
    let tex_array = MaskTexture::from_loaded(&array, true).unwrap();
    let source_array = format!(
        "{WGSL}\n{}",
        reads(
            "texture_2d_array<f32>",
            "stbn_value_array(stbn_mask, pixel, frame)"
        )
    );
    let got = gpu.run(&tex_array, &source_array, [W, H, frames], len);
    assert_eq!(mismatches(&got, frames, expected(&array)), 0);

    // Each classic bug is caught. An SNORM view folds the upper half onto negative values.
    let snorm = MaskTexture {
        format: wgpu::TextureFormat::R8Snorm,
        ..MaskTexture::from_loaded(&volume, false).unwrap()
    };
    let got = gpu.run(&snorm, &source, [W, H, frames], len);
    assert!(
        mismatches(&got, frames, expected(&volume)) > 0,
        "SNORM view not caught"
    );
    // A depth of D − 1: the last slice dropped, the frame index wrapping one slice early.
    let mut short = MaskTexture::from_loaded(&volume, false).unwrap();
    short.size[2] -= 1;
    short.bytes.truncate((16 * 16 * (depth - 1)) as usize);
    let got = gpu.run(&short, &source, [W, H, frames], len);
    assert!(
        mismatches(&got, frames, expected(&volume)) > 0,
        "depth D − 1 not caught"
    );
    // Rows flipped (bottom to top, as some loaders store images).
    let mut flipped = MaskTexture::from_loaded(&volume, false).unwrap();
    for slice in flipped.bytes.chunks_exact_mut(16 * 16) {
        let rows: Vec<Vec<u8>> = slice.chunks_exact(16).rev().map(|r| r.to_vec()).collect();
        slice.copy_from_slice(&rows.concat());
    }
    let got = gpu.run(&flipped, &source, [W, H, frames], len);
    assert!(
        mismatches(&got, frames, expected(&volume)) > 0,
        "flipped rows not caught"
    );
    // The + 0.5 of the published convention dropped.
    let no_half = source.replace("(t * 255.0 + 0.5) / 256.0", "(t * 255.0) / 256.0");
    assert_ne!(no_half, source);
    let got = gpu.run(&tex, &no_half, [W, H, frames], len);
    assert!(
        mismatches(&got, frames, expected(&volume)) > 0,
        "missing + 0.5 not caught"
    );
}

#[test]
fn a_4d_masks_layers_are_w_major() {
    let Some(gpu) = gpu() else { return };
    let (z, w) = (4u32, 3u32);
    let dims = [16, 16, z as usize, w as usize];
    let mask = mask_file(&dims, "2Dx2D", true);
    let tex = MaskTexture::from_loaded(&mask, true).unwrap();
    assert_eq!(tex.size, [16, 16, z * w]);
    // Grid z runs over every (z, w): z fastest.
    let frames = z * w;
    let len = (W * H * frames) as usize;
    let read = |layer: &str| {
        format!(
            "{WGSL}\n{}",
            reads(
                "texture_2d_array<f32>",
                &format!("stbn_unorm8(textureLoad(stbn_mask, pixel % 16u, {layer}, 0).r)")
            )
        )
    };
    // The CPU's value at (x, y, z, w) of the 4-D array (x fastest, w slowest): its slice
    // w·Z + z.
    let expected = |x, y, f: u32| {
        let (zi, wi) = (f % z, f / z);
        cpu_value(&mask, x, y, (wi * z + zi) as usize)
    };
    let good = read(&format!("stbn_layer(frame % {z}u, frame / {z}u, {z}u)"));
    let got = gpu.run(&tex, &good, [W, H, frames], len);
    assert_eq!(mismatches(&got, frames, expected), 0);
    let w_minor = read(&format!("(frame % {z}u) * {w}u + frame / {z}u"));
    let got = gpu.run(&tex, &w_minor, [W, H, frames], len);
    assert!(
        mismatches(&got, frames, expected) > 0,
        "w-minor layers not caught"
    );
}

#[test]
fn rg8_vectors_decode_to_the_centre_of_their_bin() {
    let Some(gpu) = gpu() else { return };
    // Every pair of bytes once: a 256 × 256 RG8 texture of one slice.
    let bytes: Vec<u8> = (0..256 * 256)
        .flat_map(|i| [(i % 256) as u8, (i / 256) as u8])
        .collect();
    let mask = LoadedMask {
        dims: vec![256, 256],
        channels: 2,
        samples: Samples::U8(bytes.clone()),
    };
    let tex = MaskTexture::from_loaded(&mask, false).unwrap();
    assert_eq!(tex.format, wgpu::TextureFormat::Rg8Unorm);
    let run = |decode: &str| {
        let source = format!(
            "{WGSL}
@group(0) @binding(0) var stbn_mask: texture_3d<f32>;
@group(0) @binding(1) var<storage, read_write> out: array<f32>;
@compute @workgroup_size(8, 8, 1)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {{
    let v = {decode};
    out[2u * (id.y * 256u + id.x)] = v.x;
    out[2u * (id.y * 256u + id.x) + 1u] = v.y;
}}"
        );
        gpu.run(&tex, &source, [256, 256, 1], 2 * 256 * 256)
    };
    let wrong = |got: &[f32]| {
        got.iter()
            .zip(&bytes)
            .filter(|&(&g, &b)| (g - stbn_io::decode_unorm8(b)).abs() > 1e-6)
            .count()
    };
    let load = "textureLoad(stbn_mask, vec3<u32>(id.xy, 0u), 0).rg";
    assert_eq!(wrong(&run(&format!("stbn_vec2({load})"))), 0);
    // Decoded without the bin's scale and half, most values are off by up to 1/256.
    let naive = run(&format!("{load} * 2.0 - 1.0"));
    assert!(wrong(&naive) > 256 * 256, "the missing half bin not caught");
}

#[test]
fn a_16_bit_mask_reads_in_its_own_convention() {
    let Some(gpu) = gpu() else { return };
    if !gpu.has_unorm16() {
        return eprintln!("skipped: {} has no 16-bit UNORM textures", gpu.adapter);
    }
    let dims = [16usize, 16, 8];
    let ranks = VoidAndClusterBuilder::new(&dims)
        .seed(5)
        .build()
        .unwrap()
        .generate(&mut Silent)
        .unwrap();
    let mask = LoadedMask::scalar(dims.to_vec(), Samples::U16(ranks.to_u16()));
    let dir = std::env::temp_dir().join(format!("stbn-gpu-readback16-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("m16.ktx2");
    stbn_io::write_ktx2(&path, &mask, stbn_io::Layout::Volume).unwrap();
    let read = stbn_io::read_ktx2(&path).unwrap();
    let tex = MaskTexture::from_loaded(&read, false).unwrap();
    assert_eq!(tex.format, wgpu::TextureFormat::R16Unorm);
    let Samples::U16(v) = &read.samples else {
        panic!("16-bit samples")
    };
    let frames = 11;
    let run = |convert: &str| {
        let read =
            format!("{convert}(textureLoad(stbn_mask, vec3<u32>(pixel % 16u, frame % 8u), 0).r)");
        let source = format!("{WGSL}\n{}", reads("texture_3d<f32>", &read));
        gpu.run(&tex, &source, [W, H, frames], (W * H * frames) as usize)
    };
    let expected = |x: u32, y: u32, f: u32| {
        let i = ((f % 8) as usize * 16 + y as usize % 16) * 16 + x as usize % 16;
        (v[i] as f32 + 0.5) / 65536.0
    };
    assert_eq!(mismatches(&run("stbn_unorm16"), frames, expected), 0);
    // Read with the 8-bit convention, the values are off.
    assert!(mismatches(&run("stbn_unorm8"), frames, expected) > 0);
}
