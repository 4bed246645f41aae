//! `stbn generate`: one module per kind — scalar void and cluster (eq. 1 or a filter's
//! kernel), the baselines and curve-inverted vectors, vector swap optimization, filter-adapted
//! vectors — over shared output helpers; dependencies point one way (kind and output are
//! leaves).

mod baseline;
mod fast_vectors;
mod kind;
mod output;
mod polish;
mod scalar;
mod vector;

use crate::args::GenerateArgs;
use crate::checkpoint::Start;
use crate::error::CliError;
use kind::{Kind, parse_kind};

pub fn run(args: &GenerateArgs, start: Start) -> Result<(), CliError> {
    let kind = parse_kind(args)?;
    let long = match kind {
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
    match kind {
        Kind::Fast if args.fast.space.is_some() => fast_vectors::run(args),
        Kind::Stbn | Kind::Fast => scalar::run_stbn(args, start),
        Kind::Baseline(k) => baseline::run_baseline(args, k),
        Kind::Curve(c) => baseline::run_curve(args, c),
        Kind::Vector(space) => vector::run(args, space, start),
    }
}
