//! `stbn generate`'s arguments resolved once into a [`Plan`]: the kind with its validated
//! configuration, the checked output, the checkpoint and the manifest's provenance. Everything
//! knowable before generating is refused here, naming the option (exit 2), so that a run
//! that starts can write what it makes.

use std::path::PathBuf;
use std::time::Duration;

use stbn_core::baselines::BaselineKind;
use stbn_core::curves::{Curve, invert};
use stbn_core::swap::{ImportanceMap, SampleSpace, SwapOptimizer, SwapOptimizerBuilder, SwapScope};
use stbn_core::vac::{PolishBudget, ValueDistance};
use stbn_core::{
    Baseline, BaselineBuilder, FilterSpec, RankDomain, ScalarMask, Truncation, VoidAndCluster,
    VoidAndClusterBuilder,
};
use stbn_io::{Content, Format, Manifest, SampleType};

use super::provenance;
use crate::args::{GenerateArgs, KindArg, MaskKind, Sigmas};
use crate::checkpoint::Checkpointing;
use crate::error::{CliError, input};

/// Default polish of filter-adapted vector masks.
const DEFAULT_VECTOR_POLISH: Duration = Duration::from_secs(10);

/// What one `stbn generate` will do, every part checked.
pub struct Plan {
    pub job: Job,
    pub output: Output,
    pub checkpoint: Option<Checkpointing>,
}

/// The generator to run, with its validated configuration.
pub enum Job {
    /// Void and cluster (eq. 1 or a filter's kernel), then optionally FAST's polish.
    Scalar(Scalar),
    /// A baseline of design notes §5.
    Baseline(Baseline),
    /// 2-D vectors by curve inversion of an STBN mask.
    Curve(CurveJob),
    /// Vectors by swap optimization.
    Vectors(Box<Vectors>),
    /// Vectors for a renderer's filter, by swaps that lower FAST's vector loss.
    FastVectors(Box<FastVectors>),
}

/// Scalar void and cluster.
pub struct Scalar {
    pub config: VoidAndCluster,
    pub domain: RankDomain,
    /// The swap polish with FAST's loss after void and cluster (filter-adapted masks).
    pub polish: Option<Polish>,
}

/// How long the scalar polish runs.
pub struct Polish {
    pub time: Duration,
    /// Most proposals instead of the time (`--swaps`).
    pub swaps: Option<u64>,
    pub seed: u64,
}

/// Curve inversion of an STBN mask.
pub struct CurveJob {
    pub config: VoidAndCluster,
    pub domain: RankDomain,
    pub curve: Curve,
    pub order: u32,
}

/// Swap optimization of vectors.
pub struct Vectors {
    pub opt: SwapOptimizer,
    pub stratified_time: bool,
}

/// Filter-adapted vectors: FAST's loss from the swap optimizer's initial values.
pub struct FastVectors {
    pub config: VoidAndCluster,
    pub init: SwapOptimizer,
    pub budget: PolishBudget,
    pub distance: ValueDistance,
}

/// Where and how the mask is written.
pub struct Output {
    pub format: Format,
    pub out: PathBuf,
    pub report: bool,
    pub quiet: bool,
    /// The CSV of error against run time (`--trace`).
    pub trace: Option<PathBuf>,
    /// The manifest but for its files, wall time and what only the run knows.
    pub provenance: Manifest,
}

impl Output {
    /// The manifest of the written `files`, made in `secs`; `run` is appended to the
    /// algorithm (swap counts and the like).
    pub fn manifest(&self, files: Vec<String>, secs: f64, run: &str) -> Manifest {
        Manifest {
            files,
            wall_time_s: secs,
            algorithm: format!("{}{run}", self.provenance.algorithm),
            ..self.provenance.clone()
        }
    }
}

/// The arguments as a plan, or the first argument that cannot work.
pub fn resolve(args: &GenerateArgs) -> Result<Plan, CliError> {
    let kind = kind(args)?;
    let long = match &kind {
        Kind::Fast => args.fast.space.is_none(),
        Kind::Stbn | Kind::Vector(_) => true,
        Kind::Baseline(_) | Kind::Curve(_) => false,
    };
    if args.checkpoint.checkpoint.is_some() && !long {
        return Err(CliError::Usage(format!(
            "--checkpoint with --kind {}: only void and cluster (stbn, scalar fast) and swap \
             optimization (vec1-vec4, circle, sphere, hemisphere, image) save a state",
            args.kind.name()
        )));
    }
    let (job, format, provenance) = match kind {
        Kind::Fast if args.fast.space.is_some() => fast_vectors(args)?,
        Kind::Stbn | Kind::Fast => scalar(args)?,
        Kind::Baseline(k) => baseline(args, k)?,
        Kind::Curve(c) => curve(args, c)?,
        Kind::Vector(space) => vectors(args, space)?,
    };
    Ok(Plan {
        job,
        output: Output {
            format,
            out: args.output.out.clone(),
            report: !args.output.no_report,
            quiet: args.output.quiet,
            trace: args.swap.trace.clone(),
            provenance,
        },
        checkpoint: args
            .checkpoint
            .checkpoint
            .clone()
            .map(|path| Checkpointing {
                path,
                every: args.checkpoint.checkpoint_every,
            }),
    })
}

/// What `--kind` asks for.
enum Kind {
    Stbn,
    Fast,
    Baseline(BaselineKind),
    Curve(Curve),
    Vector(SampleSpace),
}

fn kind(args: &GenerateArgs) -> Result<Kind, CliError> {
    use MaskKind as K;
    let kind = match args.kind {
        KindArg::Space(space) => return Ok(Kind::Vector(space.space())),
        KindArg::Mask(kind) => kind,
    };
    Ok(match kind {
        K::Stbn => Kind::Stbn,
        K::Fast => Kind::Fast,
        K::White => Kind::Baseline(BaselineKind::White),
        K::Indep2d => Kind::Baseline(BaselineKind::Independent2d),
        K::Golden => Kind::Baseline(BaselineKind::Golden),
        K::GoldenNaive => Kind::Baseline(BaselineKind::GoldenNaive),
        K::GoldenMod => Kind::Baseline(BaselineKind::GoldenMod {
            period: args.baseline.period,
        }),
        K::Ign => Kind::Baseline(BaselineKind::Ign),
        K::Bayer => Kind::Baseline(BaselineKind::Bayer),
        K::BayerOffset => Kind::Baseline(BaselineKind::BayerOffset),
        K::Hilbert => Kind::Curve(Curve::Hilbert),
        K::Morton => Kind::Curve(Curve::Morton),
        K::Image => Kind::Vector(image_space(args)?),
    })
}

/// The density for `--kind image`, from `--importance`.
fn image_space(args: &GenerateArgs) -> Result<SampleSpace, CliError> {
    let path = args.swap.importance.as_ref().ok_or_else(|| {
        CliError::Usage(
            "--kind image needs --importance IMAGE.png (its luminance is the density)".into(),
        )
    })?;
    let (w, h, samples) = stbn_io::read_gray_png(path).map_err(input)?;
    let lum: Vec<f32> = match samples {
        stbn_io::Samples::U8(v) => v.iter().map(|&b| b as f32).collect(),
        stbn_io::Samples::U16(v) => v.iter().map(|&b| b as f32).collect(),
        _ => unreachable!("PNG samples are u8 or u16"),
    };
    let map = ImportanceMap::new(w, h, &lum)
        .map_err(|e| CliError::Usage(format!("--importance {}: {e}", path.display())))?;
    Ok(SampleSpace::Image(map))
}

type Resolved = (Job, Format, Manifest);

fn domain(args: &GenerateArgs) -> RankDomain {
    if args.kernel.per_slice {
        RankDomain::PerSlice
    } else {
        RankDomain::Global
    }
}

fn filter(args: &GenerateArgs) -> FilterSpec {
    FilterSpec {
        spatial: args.fast.filter_xy,
        temporal: args.fast.filter_z,
        combine: args.fast.combine,
    }
}

fn scalar(args: &GenerateArgs) -> Result<Resolved, CliError> {
    let (config, format) = void_and_cluster(args, Content::Ranks)?;
    let polish = (config.filter().is_some())
        .then_some(args.fast.polish)
        .flatten()
        .filter(|d| !d.is_zero())
        .map(|time| Polish {
            time,
            swaps: args.swap.swaps,
            seed: args.seed,
        });
    let base = Manifest::new(
        "scalar",
        config.shape().dims(),
        Content::Ranks,
        format,
        vec![],
    );
    let manifest = provenance::scalar(base, &config, domain(args), polish.as_ref().map(|p| p.time));
    let job = Scalar {
        config,
        domain: domain(args),
        polish,
    };
    Ok((Job::Scalar(job), format, manifest))
}

fn curve(args: &GenerateArgs, curve: Curve) -> Result<Resolved, CliError> {
    let (config, format) = void_and_cluster(args, Content::Vectors(2))?;
    let order = args.baseline.curve_order;
    // The order's own check, before the scalar mask is generated.
    invert(&ScalarMask::new(&[1], vec![0.0])?, curve, order)?;
    let base = Manifest::new(
        curve.name(),
        config.shape().dims(),
        Content::Vectors(2),
        format,
        vec![],
    );
    let manifest = provenance::curve(base, &config, domain(args), curve, order);
    let job = CurveJob {
        config,
        domain: domain(args),
        curve,
        order,
    };
    Ok((Job::Curve(job), format, manifest))
}

fn baseline(args: &GenerateArgs, kind: BaselineKind) -> Result<Resolved, CliError> {
    let dims = args.size.dims().to_vec();
    let sigma = single_sigma(&args.kernel.sigma)?;
    let mut b = BaselineBuilder::new(&dims, kind)
        .seed(args.seed)
        .sigma(sigma)
        .first_frame(args.baseline.first_frame);
    if let Some(o) = args.baseline.bayer_order {
        b = b.bayer_order(o);
    }
    let config = b.build()?;
    let format = checked_format(args, Content::Values)?;
    let base = Manifest::new(kind.name(), &dims, Content::Values, format, vec![]);
    let manifest = provenance::baseline(base, &config, sigma, args.baseline.first_frame);
    Ok((Job::Baseline(config), format, manifest))
}

fn vectors(args: &GenerateArgs, space: SampleSpace) -> Result<Resolved, CliError> {
    let dims = args.size.dims().to_vec();
    let mut b = SwapOptimizerBuilder::new(&dims, space)
        .sigma(&args.kernel.sigma.0)
        .value_sigma(args.swap.value_sigma)
        .memory_limit(args.output.memory_limit)
        .distance(args.swap.distance.distance())
        .seed(args.seed)
        .stratified_time(args.swap.stratified_time)
        .scope(if args.swap.within_slice {
            SwapScope::WithinSlice
        } else {
            SwapScope::Anywhere
        });
    if let Some(g) = &args.kernel.groups {
        b = b.groups(g.clone());
    }
    if let Some(w) = args.swap.channel_weight {
        b = b.channel_weight(w);
    }
    if let Some(i) = args.swap.init {
        b = b.init(i.init());
    }
    if let Some(t) = &args.swap.time_budget {
        b = b.time_budget(*t);
    }
    if let Some(n) = args.swap.swaps {
        b = b.max_swaps(n);
    }
    if let Some(e) = args.swap.energy_target {
        b = b.energy_target(e);
    }
    let opt = b.build()?;
    let content = Content::Vectors(opt.space().dim());
    let format = checked_format(args, content)?;
    let base = Manifest::new(opt.space().name(), &dims, content, format, vec![]);
    let manifest = provenance::vectors(base, &opt);
    let job = Vectors {
        opt,
        stratified_time: args.swap.stratified_time,
    };
    Ok((Job::Vectors(Box::new(job)), format, manifest))
}

fn fast_vectors(args: &GenerateArgs) -> Result<Resolved, CliError> {
    let space = args.fast.space.expect("called for vector spaces").space();
    let dims = args.size.dims().to_vec();
    let config = VoidAndClusterBuilder::new(&dims)
        .filter(filter(args))
        .seed(args.seed)
        .build()?;
    let init = SwapOptimizerBuilder::new(&dims, space)
        .seed(args.seed)
        .max_swaps(0)
        .build()?;
    let content = Content::Vectors(init.space().dim());
    let format = checked_format(args, content)?;
    let budget = PolishBudget {
        swaps: args.swap.swaps,
        time: args
            .swap
            .swaps
            .is_none()
            .then(|| args.fast.polish.unwrap_or(DEFAULT_VECTOR_POLISH)),
        seed: args.seed,
        ..PolishBudget::default()
    };
    let distance = if init.space().is_unit() {
        ValueDistance::Arc
    } else {
        ValueDistance::Euclidean
    };
    let base = Manifest::new(init.space().name(), &dims, content, format, vec![]);
    let manifest = provenance::fast_vectors(base, &config, distance);
    let job = FastVectors {
        config,
        init,
        budget,
        distance,
    };
    Ok((Job::FastVectors(Box::new(job)), format, manifest))
}

/// Void and cluster's configuration and the output format, every argument checked.
fn void_and_cluster(
    args: &GenerateArgs,
    content: Content,
) -> Result<(VoidAndCluster, Format), CliError> {
    let dims = args.size.dims().to_vec();
    let mut b = VoidAndClusterBuilder::new(&dims)
        .sigma(&args.kernel.sigma.0)
        .density(args.kernel.density)
        .seed(args.seed)
        .memory_limit(args.output.memory_limit)
        .truncation(if args.kernel.untruncated {
            Truncation::None
        } else {
            Truncation::Cutoff(args.kernel.cutoff)
        });
    if let Some(g) = &args.kernel.groups {
        b = b.groups(g.clone());
    }
    if args.kind == KindArg::Mask(MaskKind::Fast) {
        b = b.filter(filter(args));
    }
    if let Some(w) = &args.kernel.weights {
        b = b.weights(&w.0);
    }
    for &name in &args.kernel.non_toroidal {
        let axis = stbn_core::axis_index(name)
            .filter(|&a| a < dims.len())
            .ok_or_else(|| {
                let names: String = stbn_core::AXIS_NAMES[..dims.len()].iter().collect();
                CliError::Usage(format!(
                    "--non-toroidal '{name}' is not an axis of this {}-axis shape; expected one of {names}",
                    dims.len()
                ))
            })?;
        b = b.non_toroidal(axis);
    }
    let format = checked_format(args, content)?;
    let config = b.build()?;
    if args.checkpoint.checkpoint.is_some() {
        let per_cell = stbn_core::BYTES_PER_CELL + stbn_core::STATE_BYTES_PER_CELL;
        let needed = (config.shape().cells() as u64).saturating_mul(per_cell);
        if needed > args.output.memory_limit {
            return Err(CliError::Usage(format!(
                "generating this shape with --checkpoint needs about {} ({per_cell} bytes per cell), above the limit of {}",
                bytesize::ByteSize(needed),
                bytesize::ByteSize(args.output.memory_limit)
            )));
        }
    }
    Ok((config, format))
}

/// `--format` for `content` (f32 ranks only while they stay distinct) and `--out`, checked.
fn checked_format(args: &GenerateArgs, content: Content) -> Result<Format, CliError> {
    let format = args.output.format;
    format
        .supports(content)
        .map_err(|e| CliError::Usage(format!("--format: {e}")))?;
    if content == Content::Ranks && format.sample == SampleType::F32 {
        domain(args)
            .check_f32(&args.size)
            .map_err(|e| CliError::Usage(format!("--format {format}: {e}")))?;
    }
    if args.output.out.exists() && !args.output.out.is_dir() {
        return Err(CliError::Usage(format!(
            "--out {} is a file; expected a folder (new or existing)",
            args.output.out.display()
        )));
    }
    check_writable(&args.output.out)?;
    Ok(format)
}

/// Fails now, before minutes of generation, if files cannot be written in `dir`: creates it
/// if needed, writes and removes a probe file, and removes the folder again if it made it.
fn check_writable(dir: &std::path::Path) -> Result<(), CliError> {
    // The outermost folder this check creates, removed again afterwards.
    let mut first_new = None;
    let mut d = Some(dir);
    while let Some(p) = d.filter(|p| !p.as_os_str().is_empty() && !p.exists()) {
        first_new = Some(p.to_path_buf());
        d = p.parent();
    }
    let probe = dir.join(format!(".stbn-probe-{}", std::process::id()));
    let result = std::fs::create_dir_all(dir)
        .and_then(|()| std::fs::write(&probe, b""))
        .and_then(|()| std::fs::remove_file(&probe));
    if let Some(p) = first_new {
        let _ = std::fs::remove_dir_all(p);
    }
    result.map_err(|e| {
        CliError::Usage(format!(
            "--out {}: cannot write there ({e}); expected a writable folder",
            dir.display()
        ))
    })
}

fn single_sigma(sigma: &Sigmas) -> Result<f64, CliError> {
    let v = &sigma.0;
    if v.iter().any(|&s| s != v[0]) {
        return Err(CliError::Usage(format!(
            "--sigma {v:?}: baselines use one σ for their 2-D masks; expected a single value"
        )));
    }
    Ok(v[0])
}
