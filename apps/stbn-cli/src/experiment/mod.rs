//! `stbn experiment`: the supplement's rendering experiments (stbn-scenes), their tables,
//! report.json, strips and plots.

mod inputs;
mod output;

use std::path::PathBuf;
use std::time::{Duration, Instant};

use clap::Args;
use clap::builder::{PossibleValue, PossibleValuesParser, TypedValueParser};
use stbn_scenes::{
    NoiseCache, Opacity, SCENES, Scene, SceneConfig, SceneReport, find_scene, run_scene,
};

use crate::error::CliError;
use inputs::{ImageSize, ImportanceArg, NoiseArg};

/// Which scene to run: `list`, `all`, or one of the registry's scenes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SceneArg {
    /// Print every scene with what it reads and its default noises.
    List,
    /// Run every scene (each in its own folder under --out).
    All,
    /// One scene.
    One(&'static dyn Scene),
}

impl SceneArg {
    fn scenes(self) -> Vec<&'static dyn Scene> {
        match self {
            SceneArg::List | SceneArg::All => SCENES.to_vec(),
            SceneArg::One(s) => vec![s],
        }
    }
}

/// `list`, `all` and every scene's name and aliases, with its description as help.
fn scene_parser() -> impl TypedValueParser<Value = SceneArg> {
    let values = [
        PossibleValue::new("list")
            .help("print every scene with what it reads and its default noises"),
        PossibleValue::new("all").help("run every scene (each in its own folder under --out)"),
    ]
    .into_iter()
    .chain(SCENES.iter().map(|s| {
        PossibleValue::new(s.name())
            .aliases(s.aliases().iter().copied())
            .help(s.description())
    }));
    PossibleValuesParser::new(values).map(|name| match name.as_str() {
        "list" => SceneArg::List,
        "all" => SceneArg::All,
        n => SceneArg::One(find_scene(n).expect("clap accepts only the registry's names")),
    })
}

#[derive(Debug, Args)]
pub struct ExperimentArgs {
    /// The scene, `list` to print them, or `all`.
    #[arg(value_parser = scene_parser())]
    pub scene: SceneArg,
    /// Noises to compare, comma separated: white, indep2d, golden, golden-naive,
    /// golden-mod or golden-mod:N, ign, bayer-offset, stbn, stbn-per-slice, stratified, stbn-z
    /// (advance z per value), and for ao hilbert and hemisphere or hemisphere:T (a vector mask
    /// baked for T, e.g. 500ms, 10s), or a mask file or folder stbn-io reads (default: the
    /// scene's own list, see `list`).
    #[arg(long, value_delimiter = ',', value_parser = inputs::parse_noise)]
    pub noise: Vec<NoiseArg>,
    /// Image size WxH; WxHxZ also sets --depth.
    #[arg(long, default_value = "256x256", value_parser = inputs::parse_image_size)]
    pub size: ImageSize,
    /// Frames K (default 64; golden-strobe 128); MC to 1024 frames with --frames 1024.
    #[arg(long)]
    pub frames: Option<usize>,
    /// Slices of the masks stbn makes (frames loop past the last).
    #[arg(long, default_value_t = 64)]
    pub depth: usize,
    /// EMA weight of the newest frame, in (0, 1].
    #[arg(long, default_value_t = 0.1, allow_hyphen_values = true)]
    pub ema_alpha: f64,
    /// σ in pixels of the blur before the blurred RMSE.
    #[arg(long, default_value_t = 1.0, allow_hyphen_values = true)]
    pub blur_sigma: f64,
    /// Seed of every mask.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Frame index of frame 1 (animated noises), e.g. 4294967296.
    #[arg(long, default_value_t = 0)]
    pub first_frame: u64,
    /// Transparency's opacity: a number in [0, 1] or `gradient`.
    #[arg(long, default_value = "0.9", value_parser = inputs::parse_opacity, allow_hyphen_values = true)]
    pub alpha: Opacity,
    /// Sparse sampling's importance map: radial, constant:F, or a gray PNG of the image size.
    #[arg(long, default_value = "radial", value_parser = inputs::parse_importance)]
    pub importance: ImportanceArg,
    /// Swap-optimizer budget of the stratified noise, e.g. 3s or 500ms.
    #[arg(long, default_value = "3s", value_parser = humantime::parse_duration)]
    pub stratified_budget: Duration,
    /// Swap-optimizer budget of `hemisphere` without a time of its own.
    #[arg(long, default_value = "2s", value_parser = humantime::parse_duration)]
    pub vector_budget: Duration,
    /// Swaps of those vector masks (and of curves' vec2) instead of --vector-budget: the
    /// same vectors on any machine under any load.
    #[arg(long)]
    pub vector_swaps: Option<u64>,
    /// ao: bake times of its default hemisphere vector masks (the error-against-bake-time
    /// chart), e.g. 500ms,2s,10s,60s.
    #[arg(long, value_delimiter = ',', default_value = "500ms,2s,10s", value_parser = humantime::parse_duration)]
    pub bake_times: Vec<Duration>,
    /// Side of the tile hemisphere vector masks are baked at, tiled over the image.
    #[arg(long, default_value_t = 64)]
    pub vector_tile: usize,
    /// Output folder (`all`: one folder per scene inside it).
    #[arg(long, default_value = "stbn-experiment")]
    pub out: PathBuf,
}

pub fn run(args: &ExperimentArgs) -> Result<(), CliError> {
    if args.scene == SceneArg::List {
        output::print_list();
        return Ok(());
    }
    let ImageSize {
        width,
        height,
        depth,
    } = args.size;
    let mut builder = SceneConfig::builder(width, height)
        .depth(depth.unwrap_or(args.depth))
        .ema_alpha(args.ema_alpha)
        .blur_sigma(args.blur_sigma)
        .seed(args.seed)
        .first_frame(args.first_frame)
        .opacity(args.alpha)
        .stratified_budget(args.stratified_budget)
        .vector_budget(args.vector_budget)
        .vector_tile(args.vector_tile)
        .bake_times(args.bake_times.clone());
    if let Some(k) = args.frames {
        builder = builder.frames(k);
    }
    if let Some(n) = args.vector_swaps {
        builder = builder.vector_swaps(n);
    }
    if let Some(map) = inputs::importance_map(&args.importance, width, height)? {
        builder = builder.importance(map);
    }
    let config = builder
        .build()
        .map_err(|e| CliError::Usage(e.to_string()))?;
    if args.out.is_file() {
        return Err(CliError::Usage(format!(
            "--out {} is a file; expected a folder",
            args.out.display()
        )));
    }
    let files = inputs::load_noises(&args.noise)?;
    let scenes = args.scene.scenes();
    let mut cache = NoiseCache::default();
    let mut reports: Vec<SceneReport> = Vec::new();
    // Every scene's noises checked before anything runs or prints.
    let mut plan = Vec::with_capacity(scenes.len());
    for &scene in &scenes {
        let noises = inputs::noises_for(scene, &config, &args.noise, &files)?;
        stbn_scenes::check_noises(scene, &config, &noises)
            .map_err(|e| CliError::Usage(e.to_string()))?;
        plan.push((scene, noises));
    }
    let start = Instant::now();
    for (scene, noises) in plan {
        eprintln!(
            "running {} ({} noises, {} frames)…",
            scene.name(),
            noises.len(),
            config.frames_or(scene.default_frames())
        );
        let report = run_scene(scene, &config, &noises, &mut cache).map_err(|e| match e {
            stbn_scenes::SceneError::Analysis(_) => CliError::Failed(e.to_string()),
            other => CliError::Usage(other.to_string()),
        })?;
        output::print_table(&report);
        reports.push(report);
    }
    let nested = args.scene == SceneArg::All;
    for r in &reports {
        let dir = if nested {
            args.out.join(&r.scene)
        } else {
            args.out.clone()
        };
        output::write_report(r, &dir)?;
    }
    outln!(
        "{} scene(s) in {:.1} s; wrote {}",
        reports.len(),
        start.elapsed().as_secs_f64(),
        args.out.display()
    );
    Ok(())
}
