//! Stochastic transparency (supplement §3.1) rendered on the GPU equals stbn-scenes' CPU
//! frames: the same coverage decision at every pixel of every frame (the frame index wrapped
//! over the mask's depth), the background within 1e-5, and the Monte Carlo and EMA error
//! curves within 1e-4.

use ndarray::{Array3, s};
use stbn_gpu::{Gpu, MaskTexture};
use stbn_scenes::{Noise, NoiseCache, NoiseKind, Opacity, SceneConfig, find_scene};

const SIZE: usize = 64;
const DEPTH: usize = 16;
/// More frames than slices: the frame index wraps.
const FRAMES: usize = 24;
/// The surface's gray level in stbn-scenes' transparency scene.
const SURFACE: f32 = 0.9;

/// The scene on the GPU: the mask's value against the opacity (a gradient over x), the
/// surface where it is below, else the background, computed as stbn-scenes computes it.
const SHADER: &str = "
@group(0) @binding(0) var stbn_mask: texture_3d<f32>;
@group(0) @binding(1) var<storage, read_write> out: array<f32>;

fn smooth_step(e0: f32, e1: f32, x: f32) -> f32 {
    let t = clamp((x - e0) / (e1 - e0), 0.0, 1.0);
    return t * t * (3.0 - 2.0 * t);
}

fn background(x: u32, y: u32, w: u32, h: u32) -> f32 {
    let u = f32(x) / f32(w);
    let v = f32(y) / f32(h);
    let cell = 8.0;
    let cx = sin(u * cell * 3.14159265358979);
    let cy = sin(v * cell * 3.14159265358979);
    let check = smooth_step(-0.2, 0.2, cx * cy);
    return 0.05 + 0.35 * check + 0.2 * (u + v) * 0.5;
}

@compute @workgroup_size(8, 8, 1)
fn main(@builtin(global_invocation_id) id: vec3<u32>) {
    let w = 64u;
    let h = 64u;
    if (id.x >= w || id.y >= h) { return; }
    let size = textureDimensions(stbn_mask, 0);
    let v = textureLoad(stbn_mask, vec3<u32>(id.xy % size.xy, id.z % size.z), 0).r;
    let alpha = (f32(id.x) + 0.5) / f32(w);
    out[(id.z * h + id.y) * w + id.x] = select(background(id.x, id.y, w, h), 0.9, v < alpha);
}
";

/// RMSE of the running mean (Monte Carlo) and of the EMA after each frame, against `truth`.
fn curves(frames: &[Array3<f32>], truth: &Array3<f32>, ema_alpha: f32) -> (Vec<f64>, Vec<f64>) {
    let rmse = |img: &Array3<f32>| {
        let n = img.len() as f64;
        (img.iter()
            .zip(truth)
            .map(|(&a, &b)| ((a - b) as f64).powi(2))
            .sum::<f64>()
            / n)
            .sqrt()
    };
    let (mut sum, mut ema) = (Array3::<f32>::zeros(truth.dim()), frames[0].clone());
    let (mut mc, mut em) = (Vec::new(), Vec::new());
    for (k, f) in frames.iter().enumerate() {
        sum += f;
        mc.push(rmse(&(&sum / (k + 1) as f32)));
        if k > 0 {
            ema = &ema * (1.0 - ema_alpha) + f * ema_alpha;
        }
        em.push(rmse(&ema));
    }
    (mc, em)
}

#[test]
fn gpu_frames_make_the_cpu_frames_coverage_decisions() {
    let gpu = match Gpu::new() {
        Ok(g) => g,
        Err(e) if std::env::var("CI").is_ok_and(|v| v == "true") => panic!("{e}"),
        Err(e) => return eprintln!("skipped: {e}"),
    };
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
    let got = gpu.run(
        &texture,
        SHADER,
        [SIZE as u32, SIZE as u32, FRAMES as u32],
        pixels * FRAMES,
    );
    let gpu_frames: Vec<Array3<f32>> = got
        .chunks_exact(pixels)
        .map(|f| Array3::from_shape_vec((1, SIZE, SIZE), f.to_vec()).unwrap())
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
    let truth = &rendering.truth;
    let alpha = config.ema_alpha as f32;
    let (mc_cpu, ema_cpu) = curves(&cpu, truth, alpha);
    let (mc_gpu, ema_gpu) = curves(&gpu_frames, truth, alpha);
    for k in 0..FRAMES {
        assert!(
            (mc_cpu[k] - mc_gpu[k]).abs() <= 1e-4,
            "MC after {} frames",
            k + 1
        );
        assert!(
            (ema_cpu[k] - ema_gpu[k]).abs() <= 1e-4,
            "EMA after {} frames",
            k + 1
        );
    }
    // STBN converges: the error after all frames is well below a single frame's.
    assert!(mc_cpu[FRAMES - 1] < 0.5 * mc_cpu[0], "{mc_cpu:?}");
}
