//! Ambient occlusion (supplement §3.4) with a cosine-hemisphere vector mask, rendered on the
//! GPU, against stbn-scenes' CPU frames: the same hemisphere directions to 1e-5, the same
//! hit or miss except for a bounded few grazing rays, and the MC and EMA error curves within
//! 1e-4.

use stbn_gpu::{HEMISPHERE, NoiseChoice, Scene, WGSL, texture};
use stbn_scenes::{Noise, NoiseCache, NoiseKind, SceneConfig, cosine_hemisphere, find_scene};

const SIZE: usize = 64;
const FRAMES: usize = 24;

mod agree;
mod common;

/// Each pixel's local direction from the mask's (u1, u2), tiled and looped, three floats.
fn directions_shader() -> String {
    format!(
        "{WGSL}\n{HEMISPHERE}
@group(0) @binding(0) var stbn_mask: texture_3d<f32>;
@group(0) @binding(1) var<storage, read_write> out: array<f32>;
@compute @workgroup_size(8, 8, 1)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {{
    if (id.x >= {SIZE}u || id.y >= {SIZE}u) {{ return; }}
    let size = textureDimensions(stbn_mask, 0);
    let u = textureLoad(stbn_mask, vec3<u32>(id.xy % size.xy, id.z % size.z), 0).rg;
    let l = cosine_hemisphere(u);
    let at = ((id.z * {SIZE}u + id.y) * {SIZE}u + id.x) * 3u;
    out[at] = l.x;
    out[at + 1u] = l.y;
    out[at + 2u] = l.z;
}}"
    )
}

#[test]
fn gpu_ao_with_a_hemisphere_mask_agrees_with_the_cpu() {
    let Some(gpu) = common::gpu() else { return };
    let config = SceneConfig::builder(SIZE, SIZE)
        .depth(16)
        .frames(FRAMES)
        .vector_tile(32)
        .vector_swaps(20_000)
        .build()
        .unwrap();
    let scene = find_scene("ao").unwrap();
    let rendering = scene.rendering(&config);
    let source = NoiseCache::default()
        .source(&Noise::Kind(NoiseKind::Hemisphere(None)), &config)
        .unwrap();
    let (tw, th) = source.tile();
    let cpu = agree::cpu_frames(scene, &rendering, &source, FRAMES);
    // The GPU: the scene's vector mask as the program uploads it (an RG32Float 3D texture of
    // its (u1, u2) slices), tiled and looped on the GPU.
    let texture = texture(&NoiseChoice::Stbn, Scene::Ao, &config, false)
        .unwrap()
        .mask;
    assert_eq!(texture.format, wgpu::TextureFormat::Rg32Float);
    let pixels = SIZE * SIZE;
    let truth = rendering.truth.as_slice().unwrap();
    let alpha = config.ema_alpha as f32;
    let settings = agree::settings(SIZE, FRAMES, alpha);
    let run = agree::run(&gpu, Scene::Ao, &texture, settings, truth);
    let dirs = gpu.run(
        &texture,
        &directions_shader(),
        [SIZE as u32, SIZE as u32, FRAMES as u32],
        3 * pixels * FRAMES,
    );
    let (mut flips, mut direction_error) = (0usize, 0f32);
    for k in 0..FRAMES {
        let pairs = source.pairs(k as u64).unwrap();
        for i in 0..pixels {
            let (x, y) = (i % SIZE, i / SIZE);
            let j = ((y % th) * tw + x % tw) * 2;
            let l = cosine_hemisphere(pairs[j], pairs[j + 1]);
            for c in 0..3 {
                direction_error =
                    direction_error.max((l[c] - dirs[(k * pixels + i) * 3 + c]).abs());
            }
            flips += usize::from(run.frames[k][i] != cpu[k][i]);
        }
    }
    let all = pixels * FRAMES;
    eprintln!("{flips} of {all} hit/miss decisions differ; directions within {direction_error:e}");
    assert!(
        direction_error <= 1e-5,
        "directions differ by {direction_error}"
    );
    // Grazing rays may fall either way in another float pipeline: a few in 10 000.
    assert!(flips * 2000 <= all, "{flips} of {all} decisions differ");
    agree::same_curves(&cpu, &run, truth, alpha);
}
