//! Command-line arguments, turned once into validated library configurations.

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand};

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
}

#[derive(Debug, Args)]
pub struct GenerateArgs {
    /// What to generate: stbn (void and cluster), the baselines white, indep2d, golden,
    /// golden-naive, golden-mod, ign, bayer, bayer-offset, or 2-D vectors by curve inversion
    /// of an STBN mask: hilbert, morton.
    #[arg(long, default_value = "stbn")]
    pub kind: String,
    /// Axis sizes, x first (1 to 8 axes).
    #[arg(long, default_value = "64x64x16")]
    pub size: String,
    /// Axis groups: 2D, 3D, 2Dx1D, 2Dx1Dx1D, 2Dx2D, … (default: 2D, 2Dx1D or 2Dx1Dx1D by axis count).
    #[arg(long)]
    pub groups: Option<String>,
    /// σ for every axis, or one per axis separated by commas.
    #[arg(long, default_value = "1.9", allow_hyphen_values = true)]
    pub sigma: String,
    /// Weight per group, separated by commas (default 1 each).
    #[arg(long, allow_hyphen_values = true)]
    pub weights: Option<String>,
    /// Fraction of cells on in the initial pattern, in (0, 0.5].
    #[arg(long, default_value_t = stbn_core::DEFAULT_DENSITY, allow_hyphen_values = true)]
    pub density: f64,
    /// Random seed; the same seed gives the same bytes.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Axes whose distances do not wrap (e.g. `z` or `x,y`).
    #[arg(long, value_delimiter = ',')]
    pub non_toroidal: Vec<String>,
    /// Kernel cutoff per axis (NVIDIA's rule).
    #[arg(long, default_value_t = stbn_core::kernel::DEFAULT_CUTOFF, conflicts_with = "untruncated", allow_hyphen_values = true)]
    pub cutoff: f64,
    /// Use the whole Gaussian kernel (radius half the axis).
    #[arg(long)]
    pub untruncated: bool,
    /// Re-rank within each XY slice so every frame's histogram is exactly flat.
    #[arg(long)]
    pub per_slice: bool,
    /// Output format: png8, png16, strip, strip16, npy (u32 ranks), npy-f32, npy-u8, npy-u16,
    /// dds, dds16, dds-f32, ktx2, ktx2-16, ktx2-f32 (one 3D texture); vector kinds: png8
    /// (RGBA), npy-f32, exr.
    #[arg(long, default_value = "png8")]
    pub format: String,
    /// Output folder.
    #[arg(long, default_value = "stbn-out")]
    pub out: PathBuf,
    /// Largest memory estimate accepted, e.g. 8GiB, 512MiB or bytes.
    #[arg(long, default_value = "8GiB")]
    pub memory_limit: String,
    /// Skip the quality report.
    #[arg(long)]
    pub no_report: bool,
    /// No progress bar.
    #[arg(long, short)]
    pub quiet: bool,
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
    /// Vector kinds: wall-time budget of the swap optimizer, e.g. 5s, 300ms.
    #[arg(long)]
    pub time_budget: Option<String>,
    /// Vector kinds: most swaps to propose (default 0.001·N² without a time budget).
    #[arg(long)]
    pub swaps: Option<u64>,
    /// Vector kinds: stop once the energy is at or below this.
    #[arg(long, allow_hyphen_values = true)]
    pub energy_target: Option<f64>,
    /// Vector kinds: write (elapsed, swaps, accepted, energy) checkpoints to this CSV.
    #[arg(long)]
    pub trace: Option<PathBuf>,
    /// Vector kinds: σ of the value term.
    #[arg(long, default_value_t = 1.0, allow_hyphen_values = true)]
    pub value_sigma: f64,
    /// Vector kinds: value distance l1, l2, linf or negdot (unit vectors).
    #[arg(long, default_value = "l2")]
    pub distance: String,
    /// Vector kinds: swap only within each slice.
    #[arg(long)]
    pub within_slice: bool,
    /// Vector kinds: stratified over time (supplement §4.3).
    #[arg(long)]
    pub stratified_time: bool,
    /// Kind image: the gray PNG whose luminance is the density of the 2-D points.
    #[arg(long)]
    pub importance: Option<PathBuf>,
    /// Kind fast: the spatial filter (x, y): gauss:SIGMA, box:W, binomial:N.
    #[arg(long, default_value = "gauss:1.3435")]
    pub filter_xy: stbn_core::Filter,
    /// Kind fast: the temporal filter (z): ema:ALPHA, ema:ALPHA:BETA, gauss:SIGMA, box:W, binomial:N.
    #[arg(long, default_value = "ema:0.1")]
    pub filter_z: stbn_core::Filter,
    /// Kind fast: product (one group, both filters applied) or separate:W (XY and Z groups
    /// weighted W and 1 − W).
    #[arg(long, default_value = "product")]
    pub combine: stbn_core::Combine,
    /// Kind fast: time of the swap polish with FAST's loss (scalars: after void and cluster,
    /// default none; vectors: from the initial values, default 10s).
    #[arg(long, value_parser = humantime::parse_duration)]
    pub polish: Option<std::time::Duration>,
    /// Kind fast: make vectors of this sample space with FAST's vector loss instead of a
    /// scalar mask.
    #[arg(long, value_enum)]
    pub space: Option<SpaceArg>,
}

/// Sample spaces of filter-adapted vector masks.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum SpaceArg {
    /// Uniform in [−1, 1].
    Vec1,
    /// Uniform in [−1, 1]².
    Vec2,
    /// Uniform in [−1, 1]³.
    Vec3,
    /// Uniform in [−1, 1]⁴.
    Vec4,
    /// Unit vectors in 2-D.
    Circle,
    /// Unit vectors in 3-D.
    Sphere,
    /// Cosine-weighted unit vectors, z ≥ 0.
    Hemisphere,
}

impl SpaceArg {
    /// The sample space.
    pub fn space(self) -> stbn_core::swap::SampleSpace {
        use stbn_core::swap::SampleSpace;
        match self {
            SpaceArg::Vec1 => SampleSpace::Uniform(1),
            SpaceArg::Vec2 => SampleSpace::Uniform(2),
            SpaceArg::Vec3 => SampleSpace::Uniform(3),
            SpaceArg::Vec4 => SampleSpace::Uniform(4),
            SpaceArg::Circle => SampleSpace::Circle,
            SpaceArg::Sphere => SampleSpace::Sphere,
            SpaceArg::Hemisphere => SampleSpace::Hemisphere,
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
    /// Slice height of strip PNGs (default: from the manifest, else the strip's width).
    #[arg(long)]
    pub slice_height: Option<usize>,
}

#[derive(Debug, Args)]
pub struct CompareArgs {
    /// Masks to compare: folders, strip PNGs, .npy files.
    #[arg(required = true)]
    pub masks: Vec<PathBuf>,
    /// Slice height of strip PNGs (default: from the manifest, else the strip's width).
    #[arg(long)]
    pub slice_height: Option<usize>,
}

#[derive(Debug, Args)]
pub struct AnalyzeArgs {
    /// Mask to analyze: a folder, strip PNG or .npy file.
    pub mask: PathBuf,
    /// Folder for report.json and the figures.
    #[arg(long, default_value = "stbn-analysis")]
    pub out: PathBuf,
    /// Parts to compute, comma separated: scores, spectrum, autocorrelation, histogram, dft,
    /// mc, ema, temporal (default: all).
    #[arg(long, value_delimiter = ',')]
    pub only: Vec<String>,
    /// Largest frame count of the MC and EMA curves (measured at 1, 2, 4, … and this).
    #[arg(long, default_value_t = 1024)]
    pub frames: usize,
    /// EMA weight of the newest frame, in (0, 1].
    #[arg(long, default_value_t = 0.1, allow_hyphen_values = true)]
    pub ema_alpha: f64,
    /// σ in pixels of the blur before the blurred RMSE.
    #[arg(long, default_value_t = 1.0, allow_hyphen_values = true)]
    pub blur_sigma: f64,
    /// Slice height of strip PNGs (default: from the manifest, else the strip's width).
    #[arg(long)]
    pub slice_height: Option<usize>,
}
