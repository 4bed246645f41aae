//! `stbn generate` of scalar void and cluster (eq. 1, or a filter's kernel): arguments →
//! validated config → ranks (→ polish) → files + manifest → quality report.

use std::time::Instant;

use stbn_core::{ResumeState, ScalarMask, Truncation, VoidAndCluster, VoidAndClusterBuilder};
use stbn_io::{Content, Format, Manifest};

use super::output::{Staging, finish, join, output_format, report};
use crate::args::{GenerateArgs, KindArg, MaskKind};
use crate::checkpoint::{Saver, Start, mismatched};
use crate::error::{CliError, output};

pub fn run_stbn(args: &GenerateArgs, start: Start) -> Result<(), CliError> {
    let (config, format) = configure(args, Content::Ranks)?;
    let mut saver = Saver::new(args, start)?;
    let start = Instant::now();
    let ranks = match saver.take_state() {
        None => config.generate(&mut saver),
        Some(ResumeState::VoidAndCluster(s)) => config.resume(s, &mut saver),
        Some(ResumeState::Swap(_)) => return Err(mismatched()),
    };
    let ranks = saver.result(ranks)?;
    let secs = start.elapsed().as_secs_f64();
    let ranks = if config.filter().is_some() && args.fast.polish.is_some_and(|d| !d.is_zero()) {
        super::polish::run(&config, ranks, args)?
    } else {
        ranks
    };
    let ranks = if args.kernel.per_slice {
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
    let stage = Staging::new(&args.output.out)?;
    let files = stbn_io::write_ranks(stage.dir(), &stem, &ranks, format).map_err(output)?;
    let base = Manifest::new("scalar", shape.dims(), Content::Ranks, format, files);
    let manifest = Manifest {
        algorithm: match config.filter() {
            Some(_) => format!(
                "filter-adapted void-and-cluster ({kernel}; FAST's loss), fixed-point energies{}",
                match args.fast.polish {
                    Some(d) if !d.is_zero() => format!(", swap polish {d:?}"),
                    _ => String::new(),
                }
            ),
            None => "void-and-cluster, eq. 1 unnormalized, fixed-point energies".into(),
        },
        wall_time_s: secs,
        ..vac_provenance(base, &config, args.kernel.per_slice)
    };
    finish(args, &manifest, stage)?;
    saver.done();

    if !args.output.no_report {
        report(&ScalarMask::from_u8(shape.dims(), &ranks.to_u8()));
    }
    Ok(())
}

/// `base` with how void and cluster made the ranks: rank domain, groups, σ and weights,
/// toroidal axes, density, seed and kernel cutoff.
pub fn vac_provenance(base: Manifest, config: &VoidAndCluster, per_slice: bool) -> Manifest {
    Manifest {
        rank_domain: if per_slice { "per-slice" } else { "global" }.into(),
        groups: config.groups().to_string(),
        sigma: config.sigma().to_vec(),
        group_weights: config.weights().to_vec(),
        toroidal: config.shape().toroidal().to_vec(),
        density: config.density(),
        seed: config.seed(),
        kernel_cutoff: match config.truncation() {
            Truncation::Cutoff(c) => Some(c),
            Truncation::None => None,
        },
        ..base
    }
}

/// Every argument checked, before anything is computed or written.
pub fn configure(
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
        b = b.filter(stbn_core::FilterSpec {
            spatial: args.fast.filter_xy,
            temporal: args.fast.filter_z,
            combine: args.fast.combine,
        });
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
    let format = output_format(args, content)?;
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
