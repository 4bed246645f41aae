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
use crate::error::CliError;
use kind::{Kind, parse_kind};

pub fn run(args: &GenerateArgs) -> Result<(), CliError> {
    match parse_kind(args)? {
        Kind::Fast if args.fast.space.is_some() => fast_vectors::run(args),
        Kind::Stbn | Kind::Fast => scalar::run_stbn(args),
        Kind::Baseline(k) => baseline::run_baseline(args, k),
        Kind::Curve(c) => baseline::run_curve(args, c),
        Kind::Vector(space) => vector::run(args, space),
    }
}
