//! Live analysis during a generation: from the worker's snapshots, the DFT and spectrum of
//! the pattern of cells ranked so far (or of the ranks so far), recomputed off the UI thread
//! at most [`LIVE_EVERY`]; snapshots that arrive while a computation runs are dropped but the
//! newest, which is taken when it ends. The last results stay shown until new ones arrive.

use std::sync::Arc;
use std::time::{Duration, Instant};

use serde::{Deserialize, Serialize};
use stbn_core::ScalarMask;

use crate::generation::{Generation, LiveStatus};
use crate::jobs::Jobs;

/// Shortest time between two live refreshes (≤ 4 Hz).
pub const LIVE_EVERY: Duration = Duration::from_millis(250);

/// What the live views analyse.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum LiveView {
    /// 1 where a cell is ranked, 0 elsewhere: the point set at the current threshold.
    Pattern,
    /// The ranks given so far, scaled to [0, 1); unranked cells 1.
    Ranks,
}

/// The live analyses of the running generation.
#[derive(Default)]
pub struct Live {
    /// Jobs on the latest live mask taken.
    pub jobs: Jobs,
    /// Snapshot version and view the jobs are for.
    taken: Option<(u64, LiveView)>,
    last: Option<Instant>,
    /// Cells ranked in the snapshot analysed, and in all.
    pub ranked: (usize, usize),
    /// Refreshes started (for tests and the status line).
    pub refreshes: u64,
}

impl Live {
    /// Whether `g` is a generation the live views follow.
    pub fn follows(g: Option<&Generation>) -> bool {
        g.is_some_and(|g| g.status == LiveStatus::Running && g.snapshot.is_some())
    }

    /// Takes the newest snapshot of `g` if the last analyses are done and `LIVE_EVERY` has
    /// passed; never blocks (the mask is built here, the analyses on their threads).
    pub fn update(&mut self, g: &Generation, view: LiveView) {
        let Some(snapshot) = g.snapshot.as_deref() else {
            return;
        };
        let fresh = self.taken != Some((g.snapshot_version, view));
        let due = self.last.is_none_or(|t| t.elapsed() >= LIVE_EVERY);
        if !fresh || !due || self.jobs.running() > 0 {
            return;
        }
        let n = snapshot.len();
        let values: Vec<f32> = match view {
            LiveView::Pattern => snapshot
                .iter()
                .map(|&r| f32::from(u8::from(r != u32::MAX)))
                .collect(),
            LiveView::Ranks => snapshot
                .iter()
                .map(|&r| {
                    if r == u32::MAX {
                        1.0
                    } else {
                        ((r as f64 + 0.5) / n as f64) as f32
                    }
                })
                .collect(),
        };
        self.ranked = (snapshot.iter().filter(|&&r| r != u32::MAX).count(), n);
        if let Ok(mask) = ScalarMask::new(&g.dims, values) {
            self.jobs.replace_mask_keeping_results(Arc::new(mask));
            self.taken = Some((g.snapshot_version, view));
            self.last = Some(Instant::now());
            self.refreshes += 1;
        }
    }

    /// An id for textures made from the current live results.
    pub fn texture_id(&self) -> u64 {
        u64::MAX - self.refreshes
    }
}
