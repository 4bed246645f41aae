//! `stbn generate --kind fast --polish 30s`: the swap polish with FAST's loss after void and
//! cluster, in segments so that FAST's metric is measured along the way (error against run
//! time), optionally written to `--trace`.

use std::fmt::Write as _;
use std::path::Path;
use std::time::Instant;

use stbn_analysis::{ScalarMask, TemporalParams, fast_temporal_metric};
use stbn_core::vac::PolishBudget;
use stbn_core::{Ranks, Silent, VoidAndCluster};

use super::plan::Polish;
use crate::error::{CliError, output};

/// Segments the polish is measured at.
const SEGMENTS: u32 = 6;

fn metric(ranks: &Ranks) -> Option<f64> {
    let mask = ScalarMask::from_u8(ranks.shape().dims(), &ranks.to_u8());
    (ranks.shape().ndim() >= 3)
        .then(|| fast_temporal_metric(&mask, &TemporalParams::default()).ok())
        .flatten()
        .map(|c| c.score())
}

/// Polishes `ranks` for `polish.time` (or `polish.swaps` proposals), printing and tracing
/// (seconds, proposals, accepted, ΔL, FAST metric) after each segment.
pub fn run(
    config: &VoidAndCluster,
    ranks: Ranks,
    polish: &Polish,
    trace: Option<&Path>,
) -> Result<Ranks, CliError> {
    let total = polish.time;
    let start = Instant::now();
    let mut ranks = ranks;
    let mut csv = String::from("elapsed_s,swaps,accepted,loss_change,fast_metric\n");
    let first = metric(&ranks);
    let _ = writeln!(
        csv,
        "0,0,0,0,{}",
        first.map_or(String::new(), |m| format!("{m:.6}"))
    );
    outln!(
        "polish with FAST's loss: {:.0?} s, FAST metric {} before",
        total.as_secs_f64(),
        first.map_or("-".into(), |m| format!("{m:.5}"))
    );
    let (mut swaps, mut accepted, mut change) = (0u64, 0u64, 0i64);
    for k in 0..SEGMENTS {
        let budget = PolishBudget {
            swaps: polish.swaps.map(|s| s / u64::from(SEGMENTS)),
            time: polish.swaps.is_none().then(|| total / SEGMENTS),
            seed: polish.seed.wrapping_add(u64::from(k)),
            ..PolishBudget::default()
        };
        let out = config.polish(ranks, &budget, &mut Silent)?;
        ranks = out.ranks;
        swaps += out.proposed;
        accepted += out.accepted;
        change += out.loss_change;
        let m = metric(&ranks);
        let secs = start.elapsed().as_secs_f64();
        let _ = writeln!(
            csv,
            "{secs:.3},{swaps},{accepted},{change},{}",
            m.map_or(String::new(), |m| format!("{m:.6}"))
        );
        outln!(
            "  {secs:>6.1} s  {swaps:>9} proposed  {accepted:>7} accepted  ΔL {change:>14}  FAST {}",
            m.map_or("-".into(), |m| format!("{m:.5}"))
        );
    }
    if let Some(path) = trace {
        stbn_io::write_bytes_atomic(path, csv.as_bytes()).map_err(output)?;
        outln!("wrote the polish trace to {}", path.display());
    }
    Ok(ranks)
}
