//! `stbn generate --kind …` for everything but STBN itself: the baselines of design notes §5
//! and 2-D vector masks by curve inversion of an STBN mask.

use std::time::Instant;

use stbn_core::curves::invert;
use stbn_core::{Baseline, RankDomain, ScalarMask};

use super::output::{Staging, channel_report, finish, report};
use super::plan::{CurveJob, Output};
use crate::error::{CliError, output};
use crate::progress::Bar;

pub fn run_baseline(config: &Baseline, out: &Output) -> Result<(), CliError> {
    let kind = config.kind();
    let mut bar = Bar::new(out.quiet);
    let start = Instant::now();
    let mask = config.generate(&mut bar)?;
    bar.finish();
    let secs = start.elapsed().as_secs_f64();
    let shape = config.shape();
    outln!(
        "generated {} {} (seed {}) in {secs:.3} s",
        shape.size_string(),
        kind.name(),
        config.seed()
    );
    let stem = format!("{}_{}", kind.name(), shape.size_string());
    let stage = Staging::new(&out.out)?;
    let files = stbn_io::write_values(stage.dir(), &stem, &mask, out.format).map_err(output)?;
    finish(out, &out.manifest(files, secs, ""), stage)?;
    if out.report {
        report(&mask.quantized_u8());
    }
    Ok(())
}

pub fn run_curve(job: &CurveJob, out: &Output) -> Result<(), CliError> {
    let (config, curve) = (&job.config, job.curve);
    let mut bar = Bar::new(out.quiet);
    let start = Instant::now();
    let ranks = config.generate(&mut bar)?;
    bar.finish();
    let ranks = match job.domain {
        RankDomain::PerSlice => ranks.per_slice(),
        RankDomain::Global => ranks,
    };
    let vectors = invert(&ScalarMask::from_ranks(&ranks), curve, job.order)?;
    let secs = start.elapsed().as_secs_f64();
    let shape = config.shape();
    outln!(
        "generated {} {} vectors (STBN {} through a {side}x{side} {} curve, seed {}) in {secs:.3} s",
        shape.size_string(),
        curve.name(),
        config.groups(),
        curve.name(),
        config.seed(),
        side = 1u32 << job.order
    );
    let stem = format!(
        "{}_vec2_{}_{}",
        curve.name(),
        config.groups(),
        shape.size_string()
    );
    let stage = Staging::new(&out.out)?;
    let files = stbn_io::write_vectors(stage.dir(), &stem, &vectors, out.format).map_err(output)?;
    finish(out, &out.manifest(files, secs, ""), stage)?;
    if out.report {
        for c in 0..2 {
            outln!("channel {c} ({})", ["x", "y"][c]);
            channel_report(&vectors.channel(c).quantized_u8());
        }
    }
    Ok(())
}
