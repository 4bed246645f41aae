//! `stbn generate --kind vec1…vec4|circle|sphere|hemisphere|image`: vector masks by swap
//! optimization, with an error-against-run-time trace and half-space quality scores.

use std::time::Instant;

use stbn_analysis::{
    TemporalParams, halfspace_low_frequency_ratios, halfspace_monte_carlo,
    halfspace_temporal_metric,
};
use stbn_core::swap::{ImportanceMap, SampleSpace, SwapOptimizerBuilder, SwapScope};
use stbn_core::{ResumeState, VectorMask};
use stbn_io::{Content, Format, Manifest};

use super::output::{Staging, channel_report, finish, output_format};
use crate::args::GenerateArgs;
use crate::checkpoint::{Saver, Start, mismatched};
use crate::error::{CliError, input, output};
use crate::quality::{fmt, fmt_temporal};

/// NVIDIA's vec2 2Dx1D 64×64×16 result, run over 64 frames.
mod nvidia_vec2 {
    pub const HALFSPACE_TEMPORAL: f64 = 0.0103;
}

/// The density for `--kind image`, from `--importance`.
pub fn image_space(args: &GenerateArgs) -> Result<SampleSpace, CliError> {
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

/// "5s", "300ms", "2.5" (seconds).
pub fn run(args: &GenerateArgs, space: SampleSpace, start: Start) -> Result<(), CliError> {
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
    let format = output_format(args, Content::Vectors(opt.space().dim()))?;
    let mut saver = Saver::new(args, start)?;
    let start = Instant::now();
    let out = match saver.take_state() {
        None => opt.optimize(&mut saver),
        Some(ResumeState::Swap(s)) => opt.resume(s, &mut saver),
        Some(ResumeState::VoidAndCluster(_)) => return Err(mismatched()),
    };
    let out = saver.result(out)?;
    let secs = start.elapsed().as_secs_f64();
    let last = *out.trace.last().expect("at least the final checkpoint");
    let space = opt.space();
    let shape = opt.shape();
    outln!(
        "generated {} {} {} by swap optimization in {secs:.3} s: {} swaps proposed, {} accepted, energy {:.6e} → {:.6e}",
        shape.size_string(),
        space.name(),
        opt.groups(),
        last.proposed,
        last.accepted,
        out.trace[0].energy,
        last.energy
    );
    if let Some(path) = &args.swap.trace {
        let mut csv = String::from("elapsed_s,swaps,accepted,energy\n");
        for c in &out.trace {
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
            out.trace.len(),
            path.display()
        );
    }
    let algorithm = format!(
        "swap optimization: value sigma {}, distance {}{}, {} swaps proposed, {} accepted{}",
        opt.value_sigma(),
        opt.distance().name(),
        match opt.channel_weight() {
            0.0 => String::new(),
            w => format!(", channel weight {w}"),
        },
        last.proposed,
        last.accepted,
        if args.swap.stratified_time {
            ", stratified over time"
        } else {
            ""
        }
    );
    let what = Written {
        space,
        groups: opt.groups().to_string(),
        sigma: opt.sigma().to_vec(),
        algorithm,
        secs,
    };
    write(args, &out.mask, format, &what)?;
    saver.done();
    Ok(())
}

/// How a vector mask was made, for its file names and manifest.
pub struct Written<'a> {
    pub space: &'a SampleSpace,
    pub groups: String,
    pub sigma: Vec<f64>,
    pub algorithm: String,
    pub secs: f64,
}

/// Writes a vector mask (RGBA PNGs carry the pdf as alpha) and its manifest,
/// then prints its half-space report.
pub fn write(
    args: &GenerateArgs,
    mask: &VectorMask,
    format: Format,
    what: &Written<'_>,
) -> Result<(), CliError> {
    let space = what.space;
    let dims = mask.dims();
    let size: Vec<String> = dims.iter().map(ToString::to_string).collect();
    let alpha: Vec<u8> = mask
        .values()
        .chunks(space.dim())
        .map(|v| (space.normalized_pdf(v) * 255.0).round().clamp(0.0, 255.0) as u8)
        .collect();
    let stem = format!("stbn_{}_{}_{}", space.name(), what.groups, size.join("x"));
    let stage = Staging::new(&args.output.out)?;
    let files = stbn_io::write_vectors_with_alpha(stage.dir(), &stem, mask, format, Some(&alpha))
        .map_err(output)?;
    let content = Content::Vectors(space.dim());
    let manifest = Manifest {
        groups: what.groups.clone(),
        sigma: what.sigma.clone(),
        toroidal: vec![true; dims.len()],
        seed: args.seed,
        algorithm: what.algorithm.clone(),
        wall_time_s: what.secs,
        ..Manifest::new(space.name(), dims, content, format, files)
    };
    finish(args, &manifest, stage)?;
    if !args.output.no_report {
        vector_report(mask, space);
    }
    Ok(())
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
