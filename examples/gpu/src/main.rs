//! `stbn-gpu`: the supplement's stochastic transparency and ambient occlusion scenes rendered
//! with wgpu from stbn's masks, headless; `--bench` times them against the CPU renderer.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, ValueEnum};
use stbn_gpu::{Gpu, NoiseChoice, Scene, app};

#[derive(Debug, Clone, Copy, ValueEnum)]
enum SceneArg {
    /// Stochastic transparency (§3.1): a surface of opacity 0.9 over a background.
    Transparency,
    /// Ambient occlusion (§3.4) with cosine-weighted directions.
    Ao,
}

#[derive(Debug, Parser)]
#[command(name = "stbn-gpu", version, about)]
struct Args {
    /// The scene.
    #[arg(long, value_enum, default_value = "transparency")]
    scene: SceneArg,
    /// white, stbn (the scene's STBN mask), or a scalar mask file (transparency).
    #[arg(long, default_value = "stbn", value_parser = noise)]
    noise: NoiseChoice,
    /// Image size, WxH.
    #[arg(long, default_value = "256x256", value_parser = size)]
    size: (usize, usize),
    /// Frames to render.
    #[arg(long, default_value_t = 64, value_parser = clap::value_parser!(u32).range(1..=1_000_000))]
    frames: u32,
    /// Slices of the masks stbn makes.
    #[arg(long, default_value_t = 16, value_parser = clap::value_parser!(u16).range(1..=1024))]
    depth: u16,
    /// Seed of the masks stbn makes.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Folder of the outputs.
    #[arg(long, default_value = "gpu-out")]
    out: PathBuf,
    /// Frames written as PNGs, from the first (the mean, EMA and truth always are).
    #[arg(long, default_value_t = 4)]
    keep_frames: u32,
    /// Frames per second at 1920x1080 against the CPU renderer, instead of writing frames.
    #[arg(long, conflicts_with = "window")]
    bench: bool,
    /// A window showing the scene through TAA (space: next noise; Escape closes).
    #[arg(long)]
    window: bool,
}

fn noise(text: &str) -> Result<NoiseChoice, String> {
    Ok(match text {
        "white" => NoiseChoice::White,
        "stbn" => NoiseChoice::Stbn,
        path if std::path::Path::new(path).exists() => NoiseChoice::File(path.into()),
        other => {
            return Err(format!(
                "'{other}' is neither white, stbn nor an existing mask file"
            ));
        }
    })
}

fn size(text: &str) -> Result<(usize, usize), String> {
    let bad = || format!("'{text}': expected WxH, each 1 to 8192");
    let (w, h) = text.split_once('x').ok_or_else(bad)?;
    let dim = |s: &str| s.parse::<usize>().ok().filter(|v| (1..=8192).contains(v));
    Ok((dim(w).ok_or_else(bad)?, dim(h).ok_or_else(bad)?))
}

fn main() -> ExitCode {
    let args = Args::parse();
    let plan = app::Plan {
        scene: match args.scene {
            SceneArg::Transparency => Scene::Transparency(Some(0.9)),
            SceneArg::Ao => Scene::Ao,
        },
        noise: args.noise,
        size: args.size,
        frames: args.frames,
        depth: args.depth as usize,
        seed: args.seed,
        out: args.out,
        keep_frames: args.keep_frames,
    };
    if args.window {
        return match stbn_gpu::window::run(&plan) {
            Ok(()) => ExitCode::SUCCESS,
            Err(e) => {
                eprintln!("error: {e}");
                ExitCode::FAILURE
            }
        };
    }
    let result = Gpu::new().and_then(|gpu| {
        if args.bench {
            return app::bench(&gpu, &plan);
        }
        let s = app::render(&gpu, &plan)?;
        println!(
            "{} frames of {} at {}x{} on {} in {:.3} s; RMSE after the last: MC {:.5}, EMA {:.5}",
            plan.frames,
            plan.scene_name(),
            plan.size.0,
            plan.size.1,
            s.adapter,
            s.seconds,
            s.last.0,
            s.last.1
        );
        println!(
            "wrote {} frames, mean.png, ema.png, truth.png and error.csv to {}",
            plan.keep_frames.min(plan.frames),
            plan.out.display()
        );
        Ok(())
    });
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}
