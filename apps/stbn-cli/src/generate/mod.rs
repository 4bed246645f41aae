//! `stbn generate`: the arguments resolved once into a plan (kind, validated config, output,
//! provenance), then one module per kind runs it — scalar void and cluster (eq. 1 or a
//! filter's kernel), the baselines and curve-inverted vectors, vector swap optimization,
//! filter-adapted vectors — over shared output helpers. Dependencies point one way (plan,
//! provenance and output are leaves).

mod baseline;
mod fast_vectors;
mod output;
mod plan;
mod polish;
mod provenance;
mod scalar;
mod vector;

use crate::args::GenerateArgs;
use crate::checkpoint::Start;
use crate::error::CliError;
use plan::Job;

/// Resolves the arguments, then generates, writes and reports.
pub fn run(args: &GenerateArgs, start: Start) -> Result<(), CliError> {
    let plan = plan::resolve(args)?;
    let (out, ck) = (&plan.output, plan.checkpoint.as_ref());
    match &plan.job {
        Job::Scalar(job) => scalar::run(job, out, ck, start),
        Job::Baseline(config) => baseline::run_baseline(config, out),
        Job::Curve(job) => baseline::run_curve(job, out),
        Job::Vectors(job) => vector::run(job, out, ck, start),
        Job::FastVectors(job) => fast_vectors::run(job, out),
    }
}
