//! Stochastic transparency (supplement §3.1) rendered on the GPU equals stbn-scenes' CPU
//! frames: the same coverage decision at every pixel of every frame (the frame index wrapped
//! over the mask's depth), the background within 1e-5, and the Monte Carlo and EMA error
//! curves of the GPU's own accumulations within 1e-4 of the CPU's.

use stbn_gpu::{NoiseChoice, Scene, texture};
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
    let scene = find_scene("transparency").unwrap();
    let rendering = scene.rendering(&config);
    let source = NoiseCache::default()
        .source(&Noise::Kind(NoiseKind::Stbn), &config)
        .unwrap();
    let cpu = agree::cpu_frames(scene, &rendering, &source, FRAMES);
    // The GPU: the scene's STBN mask as the program uploads it (an R32Float 3D texture of
    // its DEPTH slices), frames wrapped on the GPU.
    let texture = texture(
        &NoiseChoice::Stbn,
        Scene::Transparency(None),
        &config,
        false,
    )
    .unwrap()
    .mask;
    assert_eq!(texture.size, [SIZE as u32, SIZE as u32, DEPTH as u32]);
    let pixels = SIZE * SIZE;
    let truth = rendering.truth.as_slice().unwrap();
    let alpha = config.ema_alpha as f32;
    let settings = agree::settings(SIZE, FRAMES, alpha);
    let run = agree::run(&gpu, Scene::Transparency(None), &texture, settings, truth);
    let (mut covered, mut background_error) = (0usize, 0f32);
    for (k, (c, g)) in cpu.iter().zip(&run.frames).enumerate() {
        for (i, (&a, &b)) in c.iter().zip(g).enumerate() {
            let (x, y) = (i % SIZE, i / SIZE);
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
    agree::same_curves(&cpu, &run, truth, alpha);
}
