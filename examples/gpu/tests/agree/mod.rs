//! What the agreement tests share: the error curves, accumulated on the CPU and on the GPU.

use ndarray::Array3;
use stbn_gpu::{Gpu, Settings};
use stbn_scenes::{Rendering, Scene, Source, fill_values};

/// RMSE of `img` against `truth`.
pub fn rmse(img: &[f32], truth: &[f32]) -> f64 {
    (img.iter()
        .zip(truth)
        .map(|(&a, &b)| ((a - b) as f64).powi(2))
        .sum::<f64>()
        / img.len() as f64)
        .sqrt()
}

/// RMSE of the running mean (Monte Carlo) and of the EMA after each of `frames`, against
/// `truth`, accumulated on the CPU.
pub fn curves(frames: &[Vec<f32>], truth: &[f32], ema_alpha: f32) -> (Vec<f64>, Vec<f64>) {
    let mut sum = vec![0f32; truth.len()];
    let mut ema = frames[0].clone();
    let (mut mc, mut em) = (Vec::new(), Vec::new());
    for (k, f) in frames.iter().enumerate() {
        sum.iter_mut().zip(f).for_each(|(s, &v)| *s += v);
        let mean: Vec<f32> = sum.iter().map(|s| s / (k + 1) as f32).collect();
        mc.push(rmse(&mean, truth));
        if k > 0 {
            ema.iter_mut()
                .zip(f)
                .for_each(|(e, &v)| *e = *e * (1.0 - ema_alpha) + v * ema_alpha);
        }
        em.push(rmse(&ema, truth));
    }
    (mc, em)
}

/// The GPU's frames and its own mean and EMA curves.
pub struct GpuRun {
    pub frames: Vec<Vec<f32>>,
    pub mc: Vec<f64>,
    pub ema: Vec<f64>,
}

/// Runs `scene` on the GPU, keeping every frame and the RMSE of its accumulations.
pub fn run(
    gpu: &Gpu,
    scene: stbn_gpu::Scene,
    mask: &stbn_gpu::MaskTexture,
    settings: stbn_gpu::Settings,
    truth: &[f32],
) -> GpuRun {
    let mut out = GpuRun {
        frames: Vec::new(),
        mc: Vec::new(),
        ema: Vec::new(),
    };
    gpu.render(
        scene,
        mask,
        settings,
        Some(&mut |r: stbn_gpu::Readback<'_>| {
            out.frames.push(r.image.to_vec());
            out.mc.push(rmse(r.mean, truth));
            out.ema.push(rmse(r.ema, truth));
        }),
    );
    out
}

/// The CPU's and the GPU's curves agree to 1e-4 after every frame.
pub fn same_curves(cpu: &[Vec<f32>], gpu: &GpuRun, truth: &[f32], ema_alpha: f32) {
    let (mc, ema) = curves(cpu, truth, ema_alpha);
    for k in 0..cpu.len() {
        assert!(
            (mc[k] - gpu.mc[k]).abs() <= 1e-4,
            "MC after {} frames: {} {}",
            k + 1,
            mc[k],
            gpu.mc[k]
        );
        assert!(
            (ema[k] - gpu.ema[k]).abs() <= 1e-4,
            "EMA after {} frames: {} {}",
            k + 1,
            ema[k],
            gpu.ema[k]
        );
    }
    assert!(mc[cpu.len() - 1] < 0.6 * mc[0], "no convergence: {mc:?}");
}

/// stbn-scenes' CPU frames of `scene`: its renderer on the values `fill_values` gives it
/// from `source` in each of `frames` frames, row by row.
pub fn cpu_frames(
    scene: &dyn Scene,
    rendering: &Rendering,
    source: &Source,
    frames: usize,
) -> Vec<Vec<f32>> {
    let reads = scene.reads()[0];
    let stbn_scenes::Reads::Scalars { per_pixel, .. } = reads else {
        panic!("a scene reading scalars per pixel")
    };
    let (_, h, w) = rendering.truth.dim();
    let mut values = Array3::<f32>::zeros((per_pixel, h, w));
    let mut buf = Vec::new();
    (0..frames as u64)
        .map(|k| {
            fill_values(source, reads, k, &mut values, &mut buf);
            let mut out = Array3::<f32>::zeros(rendering.truth.dim());
            rendering.renderer.render(values.view(), out.view_mut());
            out.into_raw_vec_and_offset().0
        })
        .collect()
}

/// GPU settings for `frames` frames of a `size`×`size` image from float texels.
pub fn settings(size: usize, frames: usize, ema_alpha: f32) -> Settings {
    Settings {
        size: (size as u32, size as u32),
        frames: frames as u32,
        ema_alpha,
        unorm_bits: 0,
        directions: false,
    }
}
