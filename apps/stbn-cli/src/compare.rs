//! `stbn compare`: one table of scores for several masks.

use crate::args::CompareArgs;
use crate::error::{CliError, input};
use crate::quality::{fmt, fmt_temporal, scores};

pub fn run(args: &CompareArgs) -> Result<(), CliError> {
    let opts = stbn_io::LoadOptions {
        slice_height: args.slice_height,
        normalize: args.normalize,
        ..Default::default()
    };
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
