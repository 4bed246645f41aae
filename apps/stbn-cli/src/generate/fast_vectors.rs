//! `stbn generate --kind fast --space vec2 …`: vector masks for a renderer's filter, by swaps
//! that lower FAST's vector loss, from the swap optimizer's initial values.

use std::fmt::Write as _;
use std::time::Instant;

use stbn_core::{Event, Flow, Observer, VectorMask};

use super::plan::{FastVectors, Output};
use crate::error::{CliError, output};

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

pub fn run(job: &FastVectors, out: &Output) -> Result<(), CliError> {
    let (config, space) = (&job.config, job.init.space());
    let spec = config.filter().expect("a filter-adapted configuration");
    let dims = config.shape().dims();
    let start = Instant::now();
    let mask = VectorMask::new(dims, space.dim(), job.init.initial_values())?;
    let mut trace = Trace(String::from("elapsed_s,swaps,accepted,loss_change\n"));
    let polished = config.polish_vectors(mask, job.distance, &job.budget, &mut trace)?;
    let secs = start.elapsed().as_secs_f64();
    outln!(
        "generated {} {} for filter {} x {} ({:?}) in {secs:.3} s: {} swaps proposed, {} accepted, ΔL {:.6e}",
        config.shape().size_string(),
        space.name(),
        spec.spatial,
        spec.temporal,
        spec.combine,
        polished.proposed,
        polished.accepted,
        polished.loss_change
    );
    if let Some(path) = &out.trace {
        stbn_io::write_bytes_atomic(path, trace.0.as_bytes()).map_err(output)?;
    }
    let run = format!(
        ", {} swaps proposed, {} accepted",
        polished.proposed, polished.accepted
    );
    let groups = config.groups().to_string();
    super::vector::write(out, &polished.mask, space, &groups, &run, secs)
}
