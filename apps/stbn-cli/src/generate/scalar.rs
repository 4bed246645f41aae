//! `stbn generate` of scalar void and cluster (eq. 1, or a filter's kernel): validated config
//! → ranks (→ polish) → files + manifest → quality report.

use std::time::Instant;

use stbn_core::{RankDomain, ResumeState, ScalarMask};

use super::output::{Staging, finish, report};
use super::plan::{Output, Scalar};
use super::provenance::kernel;
use crate::checkpoint::{Checkpointing, Saver, Start, mismatched};
use crate::error::{CliError, output};

pub fn run(
    job: &Scalar,
    out: &Output,
    checkpoint: Option<&Checkpointing>,
    start: Start,
) -> Result<(), CliError> {
    let config = &job.config;
    let mut saver = Saver::new(checkpoint, out.quiet, start)?;
    let start = Instant::now();
    let ranks = match saver.take_state() {
        None => config.generate(&mut saver),
        Some(ResumeState::VoidAndCluster(s)) => config.resume(s, &mut saver),
        Some(ResumeState::Swap(_)) => return Err(mismatched()),
    };
    let ranks = saver.result(ranks)?;
    let secs = start.elapsed().as_secs_f64();
    let ranks = match &job.polish {
        Some(polish) => super::polish::run(config, ranks, polish, out.trace.as_deref())?,
        None => ranks,
    };
    let ranks = match job.domain {
        RankDomain::PerSlice => ranks.per_slice(),
        RankDomain::Global => ranks,
    };
    let shape = config.shape();
    outln!(
        "generated {} {} ({}, seed {}) in {secs:.3} s ({:.2} M ranks/s)",
        shape.size_string(),
        config.groups(),
        kernel(config),
        config.seed(),
        shape.cells() as f64 / secs.max(1e-9) / 1e6
    );

    let stem = format!("stbn_scalar_{}_{}", config.groups(), shape.size_string());
    let stage = Staging::new(&out.out)?;
    let files = stbn_io::write_ranks(stage.dir(), &stem, &ranks, out.format).map_err(output)?;
    finish(out, &out.manifest(files, secs, ""), stage)?;
    saver.done();

    if out.report {
        report(&ScalarMask::from_u8(shape.dims(), &ranks.to_u8()));
    }
    Ok(())
}
