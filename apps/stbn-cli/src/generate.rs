//! `stbn generate`: arguments → validated config → ranks → files + manifest → quality report.

use std::time::Instant;

use stbn_core::{
    AxisGroups, BaselineBuilder, BaselineKind, ScalarMask, Silent, Truncation, VoidAndCluster,
    VoidAndClusterBuilder,
};
use stbn_io::{Format, MANIFEST_NAME, Manifest};

use crate::args::GenerateArgs;
use crate::error::{CliError, output};
use crate::progress::Bar;
use crate::quality::{fmt, fmt_temporal, nvidia, scores};

pub fn run(args: &GenerateArgs) -> Result<(), CliError> {
    match crate::baseline::parse_kind(args)? {
        crate::baseline::Kind::Fast if args.space.is_some() => crate::fast_vectors::run(args),
        crate::baseline::Kind::Stbn | crate::baseline::Kind::Fast => run_stbn(args),
        other => crate::baseline::run(args, other),
    }
}

fn run_stbn(args: &GenerateArgs) -> Result<(), CliError> {
    let (config, format) = configure(args)?;
    if format == Format::Exr {
        return Err(CliError::Usage(
            "--format exr is for vector masks (--kind vec2, …); expected png8, png16, strip, strip16 or npy*".into(),
        ));
    }
    let mut bar = Bar::new(args.quiet);
    let start = Instant::now();
    let ranks = config.generate(&mut bar)?;
    bar.finish();
    let secs = start.elapsed().as_secs_f64();
    let ranks = if config.filter().is_some() && args.polish.is_some_and(|d| !d.is_zero()) {
        crate::polish::run(&config, ranks, args)?
    } else {
        ranks
    };
    let ranks = if args.per_slice {
        ranks.per_slice()
    } else {
        ranks
    };
    let shape = config.shape();
    let kernel = match config.filter() {
        Some(f) => format!("filter {} x {}, {:?}", f.spatial, f.temporal, f.combine),
        None => format!("sigma {}", join(config.sigma())),
    };
    outln!(
        "generated {} {} ({kernel}, seed {}) in {secs:.3} s ({:.2} M ranks/s)",
        shape.size_string(),
        config.groups(),
        config.seed(),
        shape.cells() as f64 / secs.max(1e-9) / 1e6
    );

    let stem = format!("stbn_scalar_{}_{}", config.groups(), shape.size_string());
    let files = stbn_io::write_ranks(&args.out, &stem, &ranks, format).map_err(output)?;
    let manifest = Manifest {
        manifest_version: 1,
        kind: "scalar".into(),
        channels: 1,
        shape: shape.dims().to_vec(),
        format: format.name().into(),
        files: files.clone(),
        values: format.value_rule().into(),
        rank_domain: if args.per_slice {
            "per-slice"
        } else {
            "global"
        }
        .into(),
        groups: config.groups().to_string(),
        sigma: config.sigma().to_vec(),
        group_weights: config.weights().to_vec(),
        toroidal: shape.toroidal().to_vec(),
        density: config.density(),
        seed: config.seed(),
        kernel_cutoff: match config.truncation() {
            Truncation::Cutoff(c) => Some(c),
            Truncation::None => None,
        },
        algorithm: match config.filter() {
            Some(_) => format!(
                "filter-adapted void-and-cluster ({kernel}; FAST's loss), fixed-point energies{}",
                match args.polish {
                    Some(d) if !d.is_zero() => format!(", swap polish {d:?}"),
                    _ => String::new(),
                }
            ),
            None => "void-and-cluster, eq. 1 unnormalized, fixed-point energies".into(),
        },
        crate_version: env!("CARGO_PKG_VERSION").into(),
        wall_time_s: secs,
    };
    manifest
        .write(&args.out.join(MANIFEST_NAME))
        .map_err(output)?;
    outln!(
        "wrote {} file{} and {MANIFEST_NAME} to {} ({})",
        files.len(),
        if files.len() == 1 { "" } else { "s" },
        args.out.display(),
        format.name()
    );

    if !args.no_report {
        report(&ScalarMask::from_u8(shape.dims(), &ranks.to_u8()));
    }
    Ok(())
}

/// Prints the scores of 8-bit values beside independent 2D blue noise and white noise of the
/// same shape (made on the fly, seed 0), and NVIDIA's published figures for its own shape.
pub fn report(mask: &ScalarMask) {
    let refs = [BaselineKind::Independent2d, BaselineKind::White]
        .into_iter()
        .filter_map(|k| {
            let m = BaselineBuilder::new(mask.dims(), k)
                .build()
                .ok()?
                .generate(&mut Silent)
                .ok()?;
            Some((
                format!("{} same shape", k.name()),
                scores(&m.quantized_u8()),
            ))
        })
        .collect::<Vec<_>>();
    print_report(mask, &refs);
}

/// The scores of one channel of a vector mask, beside NVIDIA's published scalar figures.
pub fn channel_report(mask: &ScalarMask) {
    print_report(mask, &[]);
}

fn print_report(mask: &ScalarMask, refs: &[(String, stbn_analysis::Scores)]) {
    let s = scores(mask);
    let nv = mask.dims() == [128, 128, 64] || refs.is_empty();
    let mut head = format!("{:<34}{:>10}", "quality of the 8-bit values", "this mask");
    for (name, _) in refs {
        head += &format!("   {name:>20}");
    }
    if nv {
        head += "   NVIDIA 128x128x64 (published)";
    }
    outln!("{head}");
    type Pick = fn(&stbn_analysis::Scores) -> Option<f64>;
    let rows: [(&str, Pick, Option<f64>, bool); 5] = [
        (
            "FAST temporal metric (last 32)",
            |s| s.temporal,
            Some(nvidia::TEMPORAL),
            true,
        ),
        (
            "MC RMSE, blurred, t 0.5, k 4",
            |s| s.mc_k4,
            Some(nvidia::MC_K4),
            false,
        ),
        (
            "MC RMSE, blurred, t 0.5, k 16",
            |s| s.mc_k16,
            Some(nvidia::MC_K16),
            false,
        ),
        ("XY low-frequency ratio", |s| s.xy, Some(nvidia::XY), false),
        ("Z low-frequency ratio", |s| s.z, Some(nvidia::Z), false),
    ];
    for (label, pick, published, temporal) in rows {
        let f = |v: Option<f64>| if temporal { fmt_temporal(v) } else { fmt(v) };
        let mut line = format!("  {label:<32}{:>10}", f(pick(&s)));
        for (_, r) in refs {
            line += &format!("   {:>20}", f(pick(r)));
        }
        if nv {
            line += &format!("   {}", f(published));
        }
        outln!("{line}");
    }
}

fn join(v: &[f64]) -> String {
    let first = v[0];
    if v.iter().all(|&s| s == first) {
        return first.to_string();
    }
    v.iter()
        .map(|s| s.to_string())
        .collect::<Vec<_>>()
        .join(",")
}

/// Every argument checked, before anything is computed or written.
pub fn configure(args: &GenerateArgs) -> Result<(VoidAndCluster, Format), CliError> {
    let dims = stbn_core::parse_size(&args.size).map_err(CliError::Usage)?;
    let mut b = VoidAndClusterBuilder::new(&dims)
        .sigma(&numbers("sigma", &args.sigma)?)
        .density(args.density)
        .seed(args.seed)
        .memory_limit(bytes(&args.memory_limit)?)
        .truncation(if args.untruncated {
            Truncation::None
        } else {
            Truncation::Cutoff(args.cutoff)
        });
    if let Some(g) = &args.groups {
        b = b.groups(AxisGroups::parse(g)?);
    }
    if matches!(
        crate::baseline::parse_kind(args)?,
        crate::baseline::Kind::Fast
    ) {
        b = b.filter(stbn_core::FilterSpec {
            spatial: args.filter_xy,
            temporal: args.filter_z,
            combine: args.combine,
        });
    }
    if let Some(w) = &args.weights {
        b = b.weights(&numbers("weights", w)?);
    }
    for name in &args.non_toroidal {
        let axis = single_char(name)
            .and_then(stbn_core::axis_index)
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
    let format = output_format(args)?;
    Ok((b.build()?, format))
}

/// The `--format` and `--out` arguments, checked.
pub fn output_format(args: &GenerateArgs) -> Result<Format, CliError> {
    let format: Format = args
        .format
        .parse()
        .map_err(|e: String| CliError::Usage(format!("--format: {e}")))?;
    if args.out.exists() && !args.out.is_dir() {
        return Err(CliError::Usage(format!(
            "--out {} is a file; expected a folder (new or existing)",
            args.out.display()
        )));
    }
    Ok(format)
}

fn single_char(s: &str) -> Option<char> {
    let mut it = s.trim().chars();
    let c = it.next()?;
    it.next().is_none().then_some(c)
}

pub fn numbers(name: &str, text: &str) -> Result<Vec<f64>, CliError> {
    text.split(',')
        .map(|p| {
            p.trim().parse::<f64>().map_err(|_| {
                CliError::Usage(format!(
                    "--{name} '{text}': '{p}' is not a number; expected one value or one per axis, like 1.9 or 1.9,1.9,1.5"
                ))
            })
        })
        .collect()
}

fn bytes(text: &str) -> Result<u64, CliError> {
    let t = text.trim();
    let (num, mult) = [
        ("GiB", 1u64 << 30),
        ("MiB", 1 << 20),
        ("KiB", 1 << 10),
        ("B", 1),
    ]
    .iter()
    .find_map(|(suffix, m)| t.strip_suffix(suffix).map(|n| (n, *m)))
    .unwrap_or((t, 1));
    num.trim()
        .parse::<f64>()
        .ok()
        .filter(|v| v.is_finite() && *v > 0.0)
        .map(|v| (v * mult as f64) as u64)
        .ok_or_else(|| {
            CliError::Usage(format!(
                "--memory-limit '{text}' is invalid; expected a size like 8GiB, 512MiB or 1000000"
            ))
        })
}
