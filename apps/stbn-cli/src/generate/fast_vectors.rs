//! `stbn generate --kind fast --space vec2 …`: vector masks for a renderer's filter, by swaps
//! that lower FAST's vector loss, from the swap optimizer's initial values.

use std::fmt::Write as _;
use std::time::{Duration, Instant};

use stbn_core::swap::SwapOptimizerBuilder;
use stbn_core::vac::{PolishBudget, ValueDistance};
use stbn_core::{Event, FilterSpec, Flow, Observer, VectorMask, VoidAndClusterBuilder};
use stbn_io::Content;

use super::output::output_format;
use crate::args::GenerateArgs;
use crate::error::{CliError, output};

/// Default polish of vector masks.
const DEFAULT_POLISH: Duration = Duration::from_secs(10);

/// Collects (elapsed, proposed, accepted, ΔL) checkpoints.
struct Trace(String);

impl Observer for Trace {
    fn event(&mut self, e: Event<'_>) -> Flow {
        if let Event::Checkpoint {
            elapsed,
            swaps,
            accepted,
            energy,
        } = e
        {
            let _ = writeln!(
                self.0,
                "{:.6},{swaps},{accepted},{energy:.9e}",
                elapsed.as_secs_f64()
            );
        }
        Flow::Continue
    }
}

pub fn run(args: &GenerateArgs) -> Result<(), CliError> {
    let space = args.fast.space.expect("called for vector spaces").space();
    let dims = args.size.dims().to_vec();
    let spec = FilterSpec {
        spatial: args.fast.filter_xy,
        temporal: args.fast.filter_z,
        combine: args.fast.combine,
    };
    let config = VoidAndClusterBuilder::new(&dims)
        .filter(spec)
        .seed(args.seed)
        .build()?;
    let init = SwapOptimizerBuilder::new(&dims, space.clone())
        .seed(args.seed)
        .max_swaps(0)
        .build()?;
    let format = output_format(args, Content::Vectors(space.dim()))?;
    let budget = PolishBudget {
        swaps: args.swap.swaps,
        time: args
            .swap
            .swaps
            .is_none()
            .then(|| args.fast.polish.unwrap_or(DEFAULT_POLISH)),
        seed: args.seed,
        ..PolishBudget::default()
    };
    let start = Instant::now();
    let mask = VectorMask::new(&dims, space.dim(), init.initial_values())?;
    let distance = if space.is_unit() {
        ValueDistance::Arc
    } else {
        ValueDistance::Euclidean
    };
    let mut trace = Trace(String::from("elapsed_s,swaps,accepted,loss_change\n"));
    let out = config.polish_vectors(mask, distance, &budget, &mut trace)?;
    let secs = start.elapsed().as_secs_f64();
    outln!(
        "generated {} {} for filter {} x {} ({:?}) in {secs:.3} s: {} swaps proposed, {} accepted, ΔL {:.6e}",
        dims.iter()
            .map(ToString::to_string)
            .collect::<Vec<_>>()
            .join("x"),
        space.name(),
        spec.spatial,
        spec.temporal,
        spec.combine,
        out.proposed,
        out.accepted,
        out.loss_change
    );
    if let Some(path) = &args.swap.trace {
        stbn_io::write_bytes_atomic(path, trace.0.as_bytes()).map_err(output)?;
    }
    let what = super::vector::Written {
        space: &space,
        groups: config.groups().to_string(),
        sigma: Vec::new(),
        algorithm: format!(
            "filter-adapted swaps (FAST's vector loss, {distance:?} distance), filter {} x {} ({:?}), {} swaps proposed, {} accepted",
            spec.spatial, spec.temporal, spec.combine, out.proposed, out.accepted
        ),
        secs,
    };
    super::vector::write(args, &out.mask, format, &what)
}
