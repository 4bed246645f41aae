//! `stbn compare`: one table of scores for several masks.

use crate::args::CompareArgs;
use crate::error::{CliError, input};
use crate::quality::{fmt, fmt_temporal, scores};

/// Bytes a compared sample costs at most: the stored sample, its f32 value and the scores'
/// buffers.
const COMPARE_BYTES_PER_SAMPLE: u64 = 32;

pub fn run(args: &CompareArgs) -> Result<(), CliError> {
    let opts = args.read.load_options();
    // All masks are held at once: their estimates add up against the limit.
    let mut need = 0u64;
    for p in &args.masks {
        need = need.saturating_add(stbn_io::estimate_samples(p).map_err(input)?);
    }
    if need.saturating_mul(COMPARE_BYTES_PER_SAMPLE) > args.read.memory_limit {
        return Err(CliError::Usage(format!(
            "{} masks would need about {} ({need} samples × {COMPARE_BYTES_PER_SAMPLE} bytes), above the limit of {}; expected fewer or smaller masks or a larger --memory-limit",
            args.masks.len(),
            bytesize::ByteSize(need.saturating_mul(COMPARE_BYTES_PER_SAMPLE)),
            bytesize::ByteSize(args.read.memory_limit)
        )));
    }
    let masks = args
        .masks
        .iter()
        .map(|p| stbn_io::load(p, &opts).map_err(input).map(|m| (p, m)))
        .collect::<Result<Vec<_>, _>>()?;
    outln!(
        "| mask | shape | type | FAST temporal (last 32) | MC blur t0.5 k4 | MC blur t0.5 k16 | EMA blur k64 | XY LF ratio | Z LF ratio |"
    );
    outln!("|---|---|---|---|---|---|---|---|---|");
    for (path, m) in masks {
        let s = scores(&m.to_scalar());
        let shape: Vec<String> = m.dims.iter().map(|d| d.to_string()).collect();
        outln!(
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} |",
            path.display(),
            shape.join("x"),
            m.samples.type_name(),
            fmt_temporal(s.temporal),
            fmt(s.mc_k4),
            fmt(s.mc_k16),
            fmt(s.ema_k64),
            fmt(s.xy),
            fmt(s.z)
        );
    }
    Ok(())
}
