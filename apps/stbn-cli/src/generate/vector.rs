//! `stbn generate --kind vec1…vec4|circle|sphere|hemisphere|image`: vector masks by swap
//! optimization, with an error-against-run-time trace and half-space quality scores.

use std::time::Instant;

use stbn_analysis::{
    TemporalParams, halfspace_low_frequency_ratios, halfspace_monte_carlo,
    halfspace_temporal_metric,
};
use stbn_core::swap::SampleSpace;
use stbn_core::{ResumeState, VectorMask};

use super::output::{Staging, channel_report, finish};
use super::plan::{Output, Vectors};
use crate::checkpoint::{Checkpointing, Saver, Start, mismatched};
use crate::error::{CliError, output};
use crate::quality::{fmt, fmt_temporal};

/// NVIDIA's vec2 2Dx1D 64×64×16 result, run over 64 frames.
mod nvidia_vec2 {
    pub const HALFSPACE_TEMPORAL: f64 = 0.0103;
}

pub fn run(
    job: &Vectors,
    out: &Output,
    checkpoint: Option<&Checkpointing>,
    start: Start,
) -> Result<(), CliError> {
    let opt = &job.opt;
    let mut saver = Saver::new(checkpoint, out.quiet, start)?;
    let start = Instant::now();
    let outcome = match saver.take_state() {
        None => opt.optimize(&mut saver),
        Some(ResumeState::Swap(s)) => opt.resume(s, &mut saver),
        Some(ResumeState::VoidAndCluster(_)) => return Err(mismatched()),
    };
    let outcome = saver.result(outcome)?;
    let secs = start.elapsed().as_secs_f64();
    let last = *outcome.trace.last().expect("at least the final checkpoint");
    let shape = opt.shape();
    outln!(
        "generated {} {} {} by swap optimization in {secs:.3} s: {} swaps proposed, {} accepted, energy {:.6e} → {:.6e}",
        shape.size_string(),
        opt.space().name(),
        opt.groups(),
        last.proposed,
        last.accepted,
        outcome.trace[0].energy,
        last.energy
    );
    if let Some(path) = &out.trace {
        let mut csv = String::from("elapsed_s,swaps,accepted,energy\n");
        for c in &outcome.trace {
            csv += &format!(
                "{:.6},{},{},{:.9e}\n",
                c.elapsed.as_secs_f64(),
                c.proposed,
                c.accepted,
                c.energy
            );
        }
        stbn_io::write_bytes_atomic(path, csv.as_bytes()).map_err(output)?;
        outln!(
            "wrote {} checkpoints to {}",
            outcome.trace.len(),
            path.display()
        );
    }
    let startup = outcome.startup;
    let run = format!(
        ", {} swaps proposed, {} accepted{}{}",
        last.proposed,
        last.accepted,
        startup
            .init
            .map_or(String::new(), |i| format!(", {} start", i.name())),
        if job.stratified_time {
            ", stratified over time"
        } else {
            ""
        }
    );
    let writing = Instant::now();
    let (mask, space) = (&outcome.mask, opt.space());
    save(out, mask, space, &opt.groups().to_string(), &run, secs)?;
    let swaps = last
        .elapsed
        .saturating_sub(startup.values + startup.energies);
    outln!(
        "time: start-up {:.3} s (initial values {:.3} s{}, energies {:.3} s), swaps {:.3} s, write {:.3} s",
        (startup.values + startup.energies).as_secs_f64(),
        startup.values.as_secs_f64(),
        startup
            .init
            .map_or(String::new(), |i| format!(" from the {} start", i.name())),
        startup.energies.as_secs_f64(),
        swaps.as_secs_f64(),
        writing.elapsed().as_secs_f64()
    );
    let took = startup.values + startup.energies;
    if let Some(budget) = opt.time_budget().filter(|&b| took > b) {
        outln!(
            "note: the start-up alone took {:.3} s, over the --time-budget of {:.3} s (its values and every cell's energy come before the first swap, whatever the budget)",
            took.as_secs_f64(),
            budget.as_secs_f64()
        );
    }
    if out.report {
        vector_report(mask, space);
    }
    saver.done();
    Ok(())
}

/// Writes a vector mask and its manifest ([`save`]), then prints its half-space report.
pub fn write(
    out: &Output,
    mask: &VectorMask,
    space: &SampleSpace,
    groups: &str,
    run: &str,
    secs: f64,
) -> Result<(), CliError> {
    save(out, mask, space, groups, run, secs)?;
    if out.report {
        vector_report(mask, space);
    }
    Ok(())
}

/// Writes a vector mask (RGBA PNGs carry the pdf as alpha) and its manifest, `run` appended
/// to its algorithm.
fn save(
    out: &Output,
    mask: &VectorMask,
    space: &SampleSpace,
    groups: &str,
    run: &str,
    secs: f64,
) -> Result<(), CliError> {
    let size: Vec<String> = mask.dims().iter().map(ToString::to_string).collect();
    let alpha: Vec<u8> = mask
        .values()
        .chunks(space.dim())
        .map(|v| (space.normalized_pdf(v) * 255.0).round().clamp(0.0, 255.0) as u8)
        .collect();
    let stem = format!("stbn_{}_{groups}_{}", space.name(), size.join("x"));
    let stage = Staging::new(&out.out)?;
    let files =
        stbn_io::write_vectors_with_alpha(stage.dir(), &stem, mask, out.format, Some(&alpha))
            .map_err(output)?;
    finish(out, &out.manifest(files, secs, run), stage)
}

/// Half-space scores (FAST's way of judging vector noise) and each channel's scalar scores.
pub fn vector_report(mask: &VectorMask, space: &SampleSpace) {
    let unit = space.is_unit();
    let t = halfspace_temporal_metric(mask, unit, &TemporalParams::default())
        .ok()
        .map(|c| c.score());
    let (xy, z) = halfspace_low_frequency_ratios(mask, unit, 64, 0);
    let mc = halfspace_monte_carlo(mask, unit, 64, &[4, 16], 1.0, 0).ok();
    outln!("half-space integrands                   this mask   NVIDIA vec2 64x64x16");
    outln!(
        "  FAST temporal metric (256, last 32)   {:>9}   {:.4}",
        fmt_temporal(t),
        nvidia_vec2::HALFSPACE_TEMPORAL
    );
    outln!(
        "  MC RMSE, blurred, k 4 / k 16         {:>9} / {}",
        fmt(mc.as_ref().map(|m| m[0])),
        fmt(mc.as_ref().map(|m| m[1]))
    );
    outln!(
        "  XY / Z low-frequency ratio           {:>9} / {}",
        fmt(xy),
        fmt(z)
    );
    for c in 0..mask.channels() {
        outln!("channel {c} on its own");
        channel_report(&mask.channel(c).quantized_u8());
    }
}
