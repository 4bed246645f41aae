//! `stbn generate` of scalar void and cluster (eq. 1, or a filter's kernel): arguments →
//! validated config → ranks (→ polish) → files + manifest → quality report.

use std::time::Instant;

use stbn_core::{AxisGroups, ScalarMask, Truncation, VoidAndCluster, VoidAndClusterBuilder};
use stbn_io::{Format, MANIFEST_NAME, Manifest};

use super::kind::{Kind, parse_kind};
use super::output::{bytes, join, numbers, output_format, report, single_char};
use crate::args::GenerateArgs;
use crate::error::{CliError, output};
use crate::progress::Bar;

pub fn run_stbn(args: &GenerateArgs) -> Result<(), CliError> {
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
        super::polish::run(&config, ranks, args)?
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
    if matches!(parse_kind(args)?, Kind::Fast) {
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
