//! Stochastic transparency (supplement §3.1) rendered on the GPU equals stbn-scenes' CPU
//! frames: the same coverage decision at every pixel of every frame (the frame index wrapped
//! over the mask's depth), the background within 1e-5, and the Monte Carlo and EMA error
//! curves of the GPU's own accumulations within 1e-4 of the CPU's.

use ndarray::{Array3, s};
use stbn_gpu::{MaskTexture, Scene, Settings};
use stbn_scenes::{Noise, NoiseCache, NoiseKind, Opacity, SceneConfig, find_scene};

const SIZE: usize = 64;
const DEPTH: usize = 16;
/// More frames than slices: the frame index wraps.
const FRAMES: usize = 24;
/// The surface's gray level in stbn-scenes' transparency scene.
const SURFACE: f32 = 0.9;

mod agree;
mod common;

#[test]
fn gpu_frames_make_the_cpu_frames_coverage_decisions() {
    let Some(gpu) = common::gpu() else { return };
    let config = SceneConfig::builder(SIZE, SIZE)
        .depth(DEPTH)
        .frames(FRAMES)
        .opacity(Opacity::Gradient)
        .build()
        .unwrap();
    let rendering = find_scene("transparency").unwrap().rendering(&config);
    let source = NoiseCache::default()
        .source(&Noise::Kind(NoiseKind::Stbn), &config)
        .unwrap();
    // The CPU: stbn-scenes' own renderer on the values its source gives each frame.
    let mut buf = Vec::new();
    let cpu: Vec<Array3<f32>> = (0..FRAMES as u64)
        .map(|k| {
            let values =
                Array3::from_shape_vec((1, SIZE, SIZE), source.slice(k, &mut buf).to_vec())
                    .unwrap();
            let mut out = Array3::<f32>::zeros(rendering.truth.dim());
            rendering.renderer.render(values.view(), out.view_mut());
            out
        })
        .collect();
    // The GPU: the mask's DEPTH slices as an R32Float 3D texture, frames wrapped on the GPU.
    let mask = source.volume(0, DEPTH);
    let texture = MaskTexture {
        size: [SIZE as u32, SIZE as u32, DEPTH as u32],
        array: false,
        format: wgpu::TextureFormat::R32Float,
        bytes: mask.values().iter().flat_map(|v| v.to_le_bytes()).collect(),
    };
    let pixels = SIZE * SIZE;
    let truth = rendering.truth.as_slice().unwrap();
    let alpha = config.ema_alpha as f32;
    let settings = Settings {
        size: (SIZE as u32, SIZE as u32),
        frames: FRAMES as u32,
        ema_alpha: alpha,
        unorm_bits: 0,
        directions: false,
    };
    let run = agree::run(&gpu, Scene::Transparency(None), &texture, settings, truth);
    let gpu_frames: Vec<Array3<f32>> = run
        .frames
        .iter()
        .map(|f| Array3::from_shape_vec((1, SIZE, SIZE), f.clone()).unwrap())
        .collect();
    let (mut covered, mut background_error) = (0usize, 0f32);
    for (k, (c, g)) in cpu.iter().zip(&gpu_frames).enumerate() {
        for (((y, x), &a), &b) in c
            .slice(s![0, .., ..])
            .indexed_iter()
            .zip(g.slice(s![0, .., ..]).iter())
        {
            assert_eq!(
                a == SURFACE,
                b == SURFACE,
                "frame {k}, pixel ({x}, {y}): CPU {a}, GPU {b}"
            );
            if a == SURFACE {
                covered += 1;
            } else {
                background_error = background_error.max((a - b).abs());
            }
        }
    }
    let all = pixels * FRAMES;
    assert!(
        covered > all / 4 && covered < 3 * all / 4,
        "{covered} of {all} covered"
    );
    assert!(
        background_error <= 1e-5,
        "background differs by {background_error}"
    );
    let cpu: Vec<Vec<f32>> = cpu
        .into_iter()
        .map(|f| f.into_raw_vec_and_offset().0)
        .collect();
    agree::same_curves(&cpu, &run, truth, alpha);
}
