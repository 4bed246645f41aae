//! Command-line arguments, turned once into validated library configurations.

mod kinds;

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand};

use kinds::kind_parser;
pub use kinds::{KindArg, MaskKind, SpaceArg};

/// Spatiotemporal blue noise masks: generate them, measure them.
#[derive(Debug, Parser)]
#[command(name = "stbn", version, about)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Generate a mask (STBN, a baseline, or vectors), write it, and report its quality.
    Generate(Box<GenerateArgs>),
    /// Analyze one mask: report.json, PNG figures and a summary.
    Analyze(AnalyzeArgs),
    /// Print quality scores of several masks side by side.
    Compare(CompareArgs),
    /// Convert a scalar mask between formats (values kept exactly), e.g. NVIDIA's 64 PNGs to
    /// one KTX2 texture.
    Convert(ConvertArgs),
    /// The supplement's rendering experiments: `list`, `all`, or one scene.
    Experiment(Box<crate::experiment::ExperimentArgs>),
    /// Continue a `generate --checkpoint FILE` run that stopped, with its arguments and in
    /// its folder, to the bytes it would have written.
    Resume(ResumeArgs),
}

#[derive(Debug, Args)]
pub struct ResumeArgs {
    /// The run's checkpoint file.
    pub file: PathBuf,
    /// Largest checkpoint accepted, e.g. 8GiB, 512MiB or bytes.
    #[arg(long, default_value = "8GiB", value_parser = memory_size)]
    pub memory_limit: u64,
}

#[derive(Debug, Args)]
pub struct GenerateArgs {
    /// What to generate: STBN (void and cluster), filter-adapted masks, a baseline, 2-D
    /// vectors by curve inversion of an STBN mask, or vectors by swap optimization.
    #[arg(long, value_parser = kind_parser(), ignore_case = true, default_value = "stbn")]
    pub kind: KindArg,
    /// Axis sizes, x first (1 to 8 axes).
    #[arg(long, default_value = "64x64x16")]
    pub size: stbn_core::Shape,
    /// Random seed; the same seed gives the same bytes.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    #[command(flatten)]
    pub kernel: KernelArgs,
    #[command(flatten)]
    pub output: OutputArgs,
    #[command(flatten)]
    pub baseline: BaselineArgs,
    #[command(flatten)]
    pub swap: SwapArgs,
    #[command(flatten)]
    pub fast: FastArgs,
    #[command(flatten)]
    pub checkpoint: CheckpointArgs,
}

/// Saving a long run's state, to continue it with `stbn resume`.
#[derive(Debug, Args)]
#[command(next_help_heading = "Checkpoints")]
pub struct CheckpointArgs {
    /// Save the run's state to FILE as it goes (void and cluster, swap optimization);
    /// `stbn resume FILE` continues a stopped run to the same bytes. Removed on success.
    #[arg(long, value_name = "FILE")]
    pub checkpoint: Option<PathBuf>,
    /// Time between checkpoints, e.g. 100ms, 30s, 5min.
    #[arg(long, default_value = "30s", value_parser = duration, value_name = "DURATION")]
    pub checkpoint_every: std::time::Duration,
}

/// The kernel of void and cluster (and of the vector kinds' spatial term).
#[derive(Debug, Args)]
#[command(next_help_heading = "Kernel")]
pub struct KernelArgs {
    /// Axis groups: 2D, 3D, 2Dx1D, 2Dx1Dx1D, 2Dx2D, … (default: 2D, 2Dx1D or 2Dx1Dx1D by axis count).
    #[arg(long)]
    pub groups: Option<stbn_core::AxisGroups>,
    /// σ for every axis, or one per axis separated by commas.
    #[arg(long, default_value = "1.9", allow_hyphen_values = true)]
    pub sigma: Sigmas,
    /// Weight per group, separated by commas (default 1 each).
    #[arg(long, allow_hyphen_values = true)]
    pub weights: Option<Sigmas>,
    /// Fraction of cells on in the initial pattern, in (0, 0.5].
    #[arg(long, default_value_t = stbn_core::DEFAULT_DENSITY, allow_hyphen_values = true)]
    pub density: f64,
    /// Axes whose distances do not wrap (e.g. `z` or `x,y`).
    #[arg(long, value_delimiter = ',', value_parser = axis_letter)]
    pub non_toroidal: Vec<char>,
    /// Kernel cutoff per axis (NVIDIA's rule).
    #[arg(long, default_value_t = stbn_core::kernel::DEFAULT_CUTOFF, conflicts_with = "untruncated", allow_hyphen_values = true)]
    pub cutoff: f64,
    /// Use the whole Gaussian kernel (radius half the axis).
    #[arg(long)]
    pub untruncated: bool,
    /// Re-rank within each XY slice so every frame's histogram is exactly flat.
    #[arg(long)]
    pub per_slice: bool,
}

/// Where and how the mask is written.
#[derive(Debug, Args)]
#[command(next_help_heading = "Output")]
pub struct OutputArgs {
    /// Output format: png8, png16, strip, strip16, npy (u32 ranks), npy-f32, npy-u8, npy-u16,
    /// exr, dds, dds16, dds-f32, ktx2, ktx2-16, ktx2-f32 (one 3D texture), dds-array*,
    /// ktx2-array* (a 2D texture array), bin, bin16, bin-u32, bin-f32 (raw + JSON sidecar);
    /// vector kinds: any but strip*, png16 and the u32 ones (docs/formats.md).
    #[arg(long, default_value = "png8")]
    pub format: stbn_io::Format,
    /// Output folder.
    #[arg(long, default_value = "stbn-out")]
    pub out: PathBuf,
    /// Largest memory estimate accepted, e.g. 8GiB, 512MiB or bytes.
    #[arg(long, default_value = "8GiB", value_parser = memory_size)]
    pub memory_limit: u64,
    /// Skip the quality report.
    #[arg(long)]
    pub no_report: bool,
    /// No progress bar.
    #[arg(long, short)]
    pub quiet: bool,
}

/// Settings of the baselines and curve kinds.
#[derive(Debug, Args)]
#[command(next_help_heading = "Baselines and curves")]
pub struct BaselineArgs {
    /// Frame index of the first slice (golden*, ign, bayer-offset), e.g. 4294967296.
    #[arg(long, default_value_t = 0)]
    pub first_frame: u64,
    /// Restart period in frames of golden-mod.
    #[arg(long, default_value_t = stbn_core::baselines::DEFAULT_GOLDEN_PERIOD)]
    pub period: u64,
    /// Bayer matrix size 2^n (default: the largest that fits the slice).
    #[arg(long)]
    pub bayer_order: Option<u32>,
    /// Curve order n of hilbert/morton (a 2^n × 2^n grid of vectors).
    #[arg(long, default_value_t = 8)]
    pub curve_order: u32,
}

/// The swap optimizer of the vector kinds.
#[derive(Debug, Args)]
#[command(next_help_heading = "Vector kinds (swap optimizer)")]
pub struct SwapArgs {
    /// Wall-time budget, e.g. 5s, 300ms, 2min.
    #[arg(long, value_parser = duration)]
    pub time_budget: Option<std::time::Duration>,
    /// Most swaps to propose (default 0.001·N² without a time budget).
    #[arg(long)]
    pub swaps: Option<u64>,
    /// Stop once the energy is at or below this.
    #[arg(long, allow_hyphen_values = true)]
    pub energy_target: Option<f64>,
    /// Write (elapsed, swaps, accepted, energy) trace points (error against run time) to this CSV.
    #[arg(long)]
    pub trace: Option<PathBuf>,
    /// σ of the value term.
    #[arg(long, default_value_t = 1.0, allow_hyphen_values = true)]
    pub value_sigma: f64,
    /// Weight λ of a per-channel term beside the joint one: keeps every channel blue while the
    /// swaps improve the joint values [default: 0.08 for vec2 to vec4, else 0; 0 is NVIDIA's
    /// energy].
    #[arg(long, allow_hyphen_values = true)]
    pub channel_weight: Option<f64>,
    /// Value distance.
    #[arg(long, value_enum, ignore_case = true, default_value = "l2")]
    pub distance: DistanceArg,
    /// Where the values start [default: stbn-channels for vecN, stbn for circle and
    /// hemisphere, else stratified]; a time budget too short for it takes a cheaper one.
    #[arg(long, value_enum, ignore_case = true)]
    pub init: Option<InitArg>,
    /// Swap only within each slice.
    #[arg(long)]
    pub within_slice: bool,
    /// Stratified over time (supplement §4.3).
    #[arg(long)]
    pub stratified_time: bool,
    /// Kind image: the gray PNG whose luminance is the density of the 2-D points.
    #[arg(long)]
    pub importance: Option<PathBuf>,
}

/// Starts of the swap optimizer's values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum InitArg {
    /// Stratified per slice, in random order (NVIDIA's start).
    Stratified,
    /// One scalar STBN mask through the sample space's curve.
    Stbn,
    /// One scalar STBN mask per component (vecN).
    StbnChannels,
    /// One scalar STBN mask, moved around the torus for each further component (vecN).
    StbnShifted,
}

impl InitArg {
    /// The optimizer's start.
    pub fn init(self) -> stbn_core::swap::Init {
        use stbn_core::swap::Init;
        match self {
            InitArg::Stratified => Init::Stratified,
            InitArg::Stbn => Init::Stbn,
            InitArg::StbnChannels => Init::StbnChannels,
            InitArg::StbnShifted => Init::StbnShifted,
        }
    }
}

/// Value distances of the swap optimizer.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum DistanceArg {
    /// Sum of absolute differences.
    L1,
    /// Euclidean.
    L2,
    /// Largest absolute difference.
    Linf,
    /// Negative dot product (unit vectors).
    Negdot,
}

impl DistanceArg {
    /// The optimizer's distance.
    pub fn distance(self) -> stbn_core::swap::Distance {
        use stbn_core::swap::Distance;
        match self {
            DistanceArg::L1 => Distance::L1,
            DistanceArg::L2 => Distance::L2,
            DistanceArg::Linf => Distance::LInf,
            DistanceArg::Negdot => Distance::NegDot,
        }
    }
}

/// Filter-adapted masks (`--kind fast`).
#[derive(Debug, Args)]
#[command(next_help_heading = "Kind fast")]
pub struct FastArgs {
    /// The spatial filter (x, y): gauss:SIGMA, box:W, binomial:N.
    #[arg(long, default_value = "gauss:1.3435")]
    pub filter_xy: stbn_core::Filter,
    /// The temporal filter (z): ema:ALPHA, ema:ALPHA:BETA, gauss:SIGMA, box:W, binomial:N.
    #[arg(long, default_value = "ema:0.1")]
    pub filter_z: stbn_core::Filter,
    /// Product (one group, both filters applied) or separate:W (XY and Z groups weighted W
    /// and 1 − W).
    #[arg(long, default_value = "product")]
    pub combine: stbn_core::Combine,
    /// Time of the swap polish with FAST's loss (scalars: after void and cluster, default
    /// none; vectors: from the initial values, default 10s).
    #[arg(long, value_parser = duration)]
    pub polish: Option<std::time::Duration>,
    /// Make vectors of this sample space with FAST's vector loss instead of a scalar mask.
    #[arg(long, value_enum)]
    pub space: Option<SpaceArg>,
}

/// A comma-separated list of numbers (σ per axis, group weights).
#[derive(Debug, Clone, PartialEq)]
pub struct Sigmas(pub Vec<f64>);

impl std::str::FromStr for Sigmas {
    type Err = String;
    fn from_str(text: &str) -> Result<Self, String> {
        text.split(',')
            .map(|p| {
                p.trim().parse::<f64>().map_err(|_| {
                    format!(
                        "'{p}' is not a number; expected one value or one per axis, like 1.9 or 1.9,1.9,1.5"
                    )
                })
            })
            .collect::<Result<_, _>>()
            .map(Sigmas)
    }
}

/// One axis letter (x, y, z, w, …).
fn axis_letter(text: &str) -> Result<char, String> {
    let mut it = text.trim().chars();
    match (it.next(), it.next()) {
        (Some(c), None) => Ok(c),
        _ => Err(format!(
            "'{text}' is not one axis name; expected a letter like z, or x,y"
        )),
    }
}

/// A positive byte count: `8GiB`, `512MiB`, `1.5GB`, `1000000`.
fn memory_size(text: &str) -> Result<u64, String> {
    let b: bytesize::ByteSize = text.trim().parse().map_err(|_| {
        format!("'{text}' is not a size; expected one like 8GiB, 512MiB or 1000000")
    })?;
    if b.as_u64() == 0 {
        return Err(format!(
            "'{text}' is zero; expected a positive size like 512MiB"
        ));
    }
    Ok(b.as_u64())
}

/// A positive duration: `5s`, `300ms`, `2min`, `1h 30min`.
pub fn duration(text: &str) -> Result<std::time::Duration, String> {
    let d = humantime::parse_duration(text.trim())
        .map_err(|e| format!("'{text}': {e}; expected a duration like 5s, 300ms or 2min"))?;
    Ok(d)
}

/// How analyze, compare and convert read masks.
#[derive(Debug, Args)]
pub struct InputArgs {
    /// Slice height of strip PNGs (default: from the manifest, else the strip's width).
    #[arg(long)]
    pub slice_height: Option<usize>,
    /// Map float values from their range onto [0, 1) instead of refusing values outside
    /// [0, 1] (e.g. an array of another convention).
    #[arg(long)]
    pub normalize: bool,
    /// Largest memory estimate accepted (from the input's headers, before reading it), e.g.
    /// 8GiB or 512MiB.
    #[arg(long, default_value = "8GiB", value_parser = memory_size)]
    pub memory_limit: u64,
}

impl InputArgs {
    /// The reader's options.
    pub fn load_options(&self) -> stbn_io::LoadOptions {
        stbn_io::LoadOptions {
            slice_height: self.slice_height,
            normalize: self.normalize,
            ..Default::default()
        }
    }
}

#[derive(Debug, Args)]
pub struct ConvertArgs {
    /// The mask to read: a folder, strip PNG, .npy, .npz, .dds or .ktx2 file.
    pub input: PathBuf,
    /// The folder to write (with a manifest).
    pub out: PathBuf,
    /// Output format (default: the PNG slices or .npy of the input's sample type); it must
    /// store the input's sample type (u8, u16, u32 ranks or f32).
    #[arg(long)]
    pub format: Option<stbn_io::Format>,
    #[command(flatten)]
    pub read: InputArgs,
}

#[derive(Debug, Args)]
pub struct CompareArgs {
    /// Masks to compare: folders, strip PNGs, .npy files.
    #[arg(required = true)]
    pub masks: Vec<PathBuf>,
    #[command(flatten)]
    pub read: InputArgs,
}

#[derive(Debug, Args)]
pub struct AnalyzeArgs {
    /// Mask to analyze: a folder, strip PNG or .npy file.
    pub mask: PathBuf,
    /// Folder for report.json and the figures.
    #[arg(long, default_value = "stbn-analysis")]
    pub out: PathBuf,
    /// Parts to compute, comma separated (default: all).
    #[arg(long, value_enum, value_delimiter = ',', ignore_case = true)]
    pub only: Vec<Part>,
    /// Largest frame count of the MC and EMA curves (measured at 1, 2, 4, … and this).
    #[arg(long, default_value_t = 1024)]
    pub frames: usize,
    /// EMA weight of the newest frame, in (0, 1].
    #[arg(long, default_value_t = 0.1, allow_hyphen_values = true)]
    pub ema_alpha: f64,
    /// σ in pixels of the blur before the blurred RMSE.
    #[arg(long, default_value_t = 1.0, allow_hyphen_values = true)]
    pub blur_sigma: f64,
    #[command(flatten)]
    pub read: InputArgs,
}

/// Which analysis, in report order (`--only` values).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, clap::ValueEnum)]
pub enum Part {
    /// XY and Z low-frequency ratios.
    Scores,
    /// Radial XY spectrum and spectra along the other axes.
    Spectrum,
    /// Radial autocorrelation of the XY slices.
    Autocorrelation,
    /// Histogram of values, flatness per volume and slice.
    Histogram,
    /// DFT magnitude images of the XY, XZ and YZ planes.
    Dft,
    /// Monte Carlo convergence of thresholded frames.
    Mc,
    /// EMA convergence of thresholded frames.
    Ema,
    /// FAST's temporal metric.
    Temporal,
}

impl Part {
    /// The report key.
    pub fn key(self) -> &'static str {
        match self {
            Part::Scores => "scores",
            Part::Spectrum => "spectrum",
            Part::Autocorrelation => "autocorrelation",
            Part::Histogram => "histogram",
            Part::Dft => "dft",
            Part::Mc => "mc",
            Part::Ema => "ema",
            Part::Temporal => "temporal",
        }
    }
}
