//! What the inspector's state says, for the binary's report and the tests.

use std::time::Duration;

use super::Inspector;
use crate::generation::{AfterCancel, LiveStatus};
use crate::slot::{A, B};

/// How a generation went while the inspector watched it.
#[derive(Debug, Clone, PartialEq)]
pub struct WatchReport {
    /// Axis sizes, as the command line writes them (`256x256x64`).
    pub size: String,
    /// The generator's own time.
    pub generator_time: Duration,
    /// The UI thread's CPU per wall second.
    pub ui_share: f64,
    /// The longest frame.
    pub worst_frame: Duration,
    /// Frames drawn, and per second.
    pub frames: (u64, f64),
    /// Live analyses finished, and their CPU time in all.
    pub live: (u64, Duration),
    /// The longest time the live views waited for new results.
    pub live_gap: Duration,
}

impl std::fmt::Display for WatchReport {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        writeln!(
            f,
            "generated {} in {:.3} s",
            self.size,
            self.generator_time.as_secs_f64()
        )?;
        write!(
            f,
            "UI thread {:.1} % CPU, worst frame {:.0} ms, {} frames ({:.1}/s), {} live analyses ({:.2} s CPU), at most {:.2} s apart",
            100.0 * self.ui_share,
            self.worst_frame.as_secs_f64() * 1e3,
            self.frames.0,
            self.frames.1,
            self.live.0,
            self.live.1.as_secs_f64(),
            self.live_gap.as_secs_f64()
        )
    }
}

impl Inspector {
    /// Axis sizes of the mask shown, if any.
    pub fn mask_dims(&self) -> Option<&[usize]> {
        self.slots[A].dims()
    }

    /// Axis sizes of B, if one is open.
    pub fn b_dims(&self) -> Option<&[usize]> {
        self.slots[B].dims()
    }

    /// The last error message, if any.
    pub fn error(&self) -> Option<&str> {
        self.error.as_deref()
    }

    /// Whether a mask is being loaded as A.
    pub fn is_loading(&self) -> bool {
        self.slots[A].loading.is_some()
    }

    /// Whether a mask (A or B) is being loaded.
    pub fn is_loading_any(&self) -> bool {
        self.slots.iter().any(|s| s.loading.is_some())
    }

    /// State of the live generation, if one was started.
    pub fn live_status(&self) -> Option<&LiveStatus> {
        self.generation.as_ref().map(|g| &g.status)
    }

    /// Units done in the generation so far (as its last report said).
    pub fn generation_done(&self) -> Option<u64> {
        self.generation.as_ref().map(|g| g.done)
    }

    /// What the generator did between Cancel and its stop, once it stopped.
    pub fn after_cancel(&self) -> Option<AfterCancel> {
        self.generation.as_ref().and_then(|g| g.after_cancel)
    }

    /// Index of the shown plane along every axis.
    pub fn slice_indices(&self) -> &[usize] {
        &self.plane.fixed
    }

    /// Analyses still running (of A and B).
    pub fn jobs_running(&self) -> usize {
        self.slots.iter().map(|s| s.jobs.running()).sum()
    }

    /// Live analyses started during the generation, and the cells ranked in the last one.
    pub fn live_refreshes(&self) -> (u64, usize) {
        (self.live.refreshes, self.live.results.ranked.0)
    }

    /// Whether a live analysis is running.
    pub fn live_busy(&self) -> bool {
        self.live.busy()
    }

    /// How the last generation went while watched, once it finished.
    pub fn watch_report(&self) -> Option<WatchReport> {
        let g = self.generation.as_ref()?;
        let f = self.frames.as_ref()?;
        Some(WatchReport {
            size: g
                .dims
                .iter()
                .map(usize::to_string)
                .collect::<Vec<_>>()
                .join("x"),
            generator_time: g.generator_time?,
            ui_share: f.ui_share(),
            worst_frame: f.worst,
            frames: (f.frames, f.rate()),
            live: (self.live.finished(), self.live.cpu.get()),
            live_gap: self.live.longest_gap,
        })
    }

    /// Whether the scenes player's worker has a request out.
    pub fn player_busy(&self) -> bool {
        self.views.scenes.worker.as_ref().is_some_and(|p| !p.idle())
    }

    /// Frames the scenes player has rendered (none before a scene is loaded).
    pub fn player_frames(&self) -> Option<u64> {
        self.views.scenes.worker.as_ref().map(|p| p.frames())
    }

    /// The channel of the vector mask the views show (none for a scalar mask).
    pub fn vector_channel(&self) -> Option<usize> {
        self.vectors.as_ref().map(|v| v.channel)
    }

    /// Components of the vector mask open as A (none for a scalar mask).
    pub fn vector_channels(&self) -> Option<usize> {
        self.vectors.as_ref().map(|v| v.mask.channels())
    }
}
