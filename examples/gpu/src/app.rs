//! What the `stbn-gpu` program does: render a scene's frames on the GPU and write them,
//! their accumulations and their error against frames; or time the GPU against the CPU.

use std::path::PathBuf;
use std::time::Instant;

use ndarray::Array3;
use stbn_scenes::{
    Noise, NoiseCache, NoiseKind, Reads, SceneConfig, fill_values, find_scene, to_srgb8,
};

use crate::{Gpu, GpuError, NoiseChoice, Readback, Scene, Settings, texture};

/// A checked run.
#[derive(Debug, Clone)]
pub struct Plan {
    /// The scene.
    pub scene: Scene,
    /// The noise it reads.
    pub noise: NoiseChoice,
    /// Image width and height.
    pub size: (usize, usize),
    /// Frames to render.
    pub frames: u32,
    /// Slices of the masks stbn makes.
    pub depth: usize,
    /// Seed of the masks stbn makes.
    pub seed: u64,
    /// Folder of the outputs.
    pub out: PathBuf,
    /// Frames written as PNGs, from the first.
    pub keep_frames: u32,
}

impl Plan {
    /// stbn-scenes' name of the scene.
    pub fn scene_name(&self) -> &'static str {
        match self.scene {
            Scene::Transparency(_) => "transparency",
            Scene::Ao => "ao",
        }
    }

    /// The settings of the 128 × 128 masks tiled over a large screen.
    pub fn tile_config(&self) -> Result<SceneConfig, GpuError> {
        self.config((128, 128))
    }

    fn config(&self, size: (usize, usize)) -> Result<SceneConfig, GpuError> {
        SceneConfig::builder(size.0, size.1)
            .depth(self.depth)
            .frames(self.frames as usize)
            .seed(self.seed)
            .build()
            .map_err(|e| GpuError(e.to_string()))
    }
}

/// What a run measured.
pub struct Summary {
    /// The adapter it ran on.
    pub adapter: String,
    /// Seconds the frames took on the GPU, read-backs included.
    pub seconds: f64,
    /// RMSE of the running mean and of the EMA after the last frame.
    pub last: (f64, f64),
}

/// Renders `plan` on `gpu` and writes, into `plan.out`: the first `keep_frames` frames, the
/// mean, the EMA
/// and the truth as sRGB PNGs, and `error.csv` (RMSE of the mean and of the EMA against the
/// truth after each frame).
pub fn render(gpu: &Gpu, plan: &Plan) -> Result<Summary, GpuError> {
    let config = plan.config(plan.size)?;
    let rendering = find_scene(plan.scene_name())
        .map_err(|e| GpuError(e.to_string()))?
        .rendering(&config);
    let truth = rendering
        .truth
        .as_slice()
        .expect("a standard-layout image")
        .to_vec();
    let made = texture(&plan.noise, plan.scene, &config, gpu.has_unorm16())?;
    let (w, h) = plan.size;
    let settings = Settings {
        size: (w as u32, h as u32),
        frames: plan.frames,
        ema_alpha: config.ema_alpha as f32,
        unorm_bits: made.unorm_bits,
        directions: made.directions,
    };
    std::fs::create_dir_all(&plan.out)
        .map_err(|e| GpuError(format!("--out {}: {e}", plan.out.display())))?;
    let png = |name: &str, img: &[f32]| -> Result<(), GpuError> {
        let img = Array3::from_shape_vec((1, h, w), img.to_vec()).expect("w × h values");
        let path = plan.out.join(name);
        stbn_io::write_rgb_png(&path, w, h, &to_srgb8(img.view()))
            .map_err(|e| GpuError(e.to_string()))
    };
    let rmse = |img: &[f32]| {
        (img.iter()
            .zip(&truth)
            .map(|(&a, &b)| ((a - b) as f64).powi(2))
            .sum::<f64>()
            / img.len() as f64)
            .sqrt()
    };
    let mut csv = String::from("frame,mc_rmse,ema_rmse\n");
    let mut last = (0.0, 0.0);
    let mut failed = None;
    let mut keep = |r: Readback<'_>| {
        last = (rmse(r.mean), rmse(r.ema));
        csv.push_str(&format!("{},{:.6},{:.6}\n", r.frame + 1, last.0, last.1));
        if r.frame < plan.keep_frames
            && let Err(e) = png(&format!("frame_{:04}.png", r.frame), r.image)
        {
            failed = Some(e);
        }
        if r.frame + 1 == plan.frames {
            for (name, img) in [("mean.png", r.mean), ("ema.png", r.ema)] {
                if let Err(e) = png(name, img) {
                    failed = Some(e);
                }
            }
        }
    };
    let seconds = gpu.render(plan.scene, &made.mask, settings, Some(&mut keep));
    if let Some(e) = failed {
        return Err(e);
    }
    png("truth.png", &truth)?;
    std::fs::write(plan.out.join("error.csv"), csv)
        .map_err(|e| GpuError(format!("{}: {e}", plan.out.join("error.csv").display())))?;
    Ok(Summary {
        adapter: gpu.adapter.clone(),
        seconds,
        last,
    })
}

/// Frames per second of the scene at 1920 × 1080 on the GPU (no read-back) and with
/// stbn-scenes' CPU renderer, measured in the same run, from a 128 × 128 mask tiled over
/// the screen; printed as a table. The CPU renders AO at 480 × 270 (its truth, 1 024 rays
/// per pixel, would take minutes at full size) and its rate is scaled by the pixel count.
pub fn bench(gpu: &Gpu, plan: &Plan) -> Result<(), GpuError> {
    let size = (1920, 1080);
    let tile = plan.tile_config()?;
    let made = texture(&plan.noise, plan.scene, &tile, gpu.has_unorm16())?;
    let settings = Settings {
        size: (size.0 as u32, size.1 as u32),
        frames: plan.frames,
        ema_alpha: tile.ema_alpha as f32,
        unorm_bits: made.unorm_bits,
        directions: made.directions,
    };
    // One frame first: pipeline creation and upload are not frames.
    gpu.render(
        plan.scene,
        &made.mask,
        Settings {
            frames: 1,
            ..settings
        },
        None,
    );
    let gpu_fps = plan.frames as f64 / gpu.render(plan.scene, &made.mask, settings, None);
    // The CPU: stbn-scenes' renderer on its own source's values, a few frames.
    let cpu_size = if plan.scene == Scene::Ao {
        (480, 270)
    } else {
        size
    };
    let config = plan.config(cpu_size)?;
    let scene = find_scene(plan.scene_name()).map_err(|e| GpuError(e.to_string()))?;
    let rendering = scene.rendering(&config);
    let kind = match (plan.scene, &plan.noise) {
        (_, NoiseChoice::White) => NoiseKind::White,
        (Scene::Ao, _) => NoiseKind::Hemisphere(None),
        _ => NoiseKind::Stbn,
    };
    let source = NoiseCache::default()
        .source(&Noise::Kind(kind), &tile)
        .map_err(|e| GpuError(e.to_string()))?;
    let reads = scene.reads()[0];
    let Reads::Scalars { per_pixel, .. } = reads else {
        unreachable!("the GPU scenes read scalars per pixel")
    };
    let cpu_frames = plan.frames.min(4);
    let mut values = Array3::<f32>::zeros((per_pixel, cpu_size.1, cpu_size.0));
    let mut out = Array3::<f32>::zeros(rendering.truth.dim());
    let mut buf = Vec::new();
    let start = Instant::now();
    for k in 0..cpu_frames as u64 {
        fill_values(&source, reads, k, &mut values, &mut buf);
        rendering.renderer.render(values.view(), out.view_mut());
    }
    let scale = (cpu_size.0 * cpu_size.1) as f64 / (size.0 * size.1) as f64;
    let cpu_fps = cpu_frames as f64 / start.elapsed().as_secs_f64() * scale;
    println!(
        "{} at 1920x1080, noise {:?} (a 128x128 tile); GPU: {}; CPU: {} threads",
        plan.scene_name(),
        plan.noise,
        gpu.adapter,
        std::thread::available_parallelism().map_or(1, |n| n.get())
    );
    println!();
    println!("| renderer | frames | fps at 1920x1080 | ratio |");
    println!("|---|---|---|---|");
    println!(
        "| wgpu compute ({}) | {} | {gpu_fps:.2} | {:.1}× |",
        gpu.adapter,
        plan.frames,
        gpu_fps / cpu_fps
    );
    let note = if scale < 1.0 {
        format!(" (at {}x{}, scaled)", cpu_size.0, cpu_size.1)
    } else {
        String::new()
    };
    println!("| stbn-scenes CPU{note} | {cpu_frames} | {cpu_fps:.2} | 1.0× |");
    Ok(())
}
