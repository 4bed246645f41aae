//! Push-model progress reporting with cancellation.

use std::time::Duration;

/// Stages of a generator run.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    /// Choosing and relaxing the initial binary pattern.
    InitialPattern,
    /// Phases 1 and 2: removing tightest clusters from the initial pattern and filling the
    /// largest voids up to half the cells. Phase 1 runs alongside on a second thread (a
    /// split search takes over both threads once it ends); progress counts both.
    FillVoids,
    /// Phase 3: the second half, with the roles of on and off cells swapped.
    SecondHalf,
}

impl Phase {
    /// A short human-readable name.
    pub fn name(self) -> &'static str {
        match self {
            Phase::InitialPattern => "initial pattern",
            Phase::FillVoids => "phases 1-2",
            Phase::SecondHalf => "phase 3",
        }
    }
}

/// What a generator tells its observer.
#[derive(Debug)]
pub enum Event<'a> {
    /// The run started; `total` units of work follow (ranks for void and cluster).
    Started {
        /// Units of work.
        total: u64,
    },
    /// A new stage began.
    Phase(Phase),
    /// `done` of `total` units are finished.
    Progress {
        /// Units finished.
        done: u64,
        /// Units in all.
        total: u64,
    },
    /// The ranks so far (`u32::MAX` where not yet ranked); sent when the observer asks.
    Snapshot {
        /// One entry per cell.
        ranks: &'a [u32],
    },
    /// An optimizer's error-against-run-time point (swap optimization).
    Checkpoint {
        /// Time since the start.
        elapsed: Duration,
        /// Swaps proposed so far.
        swaps: u64,
        /// Swaps accepted so far.
        accepted: u64,
        /// Energy now.
        energy: f64,
    },
    /// Where the run stands, sent when the observer [wants it](Observer::wants_state): enough
    /// to continue it later to the same bytes.
    State(crate::ResumeState),
    /// The run ended successfully.
    Finished {
        /// Wall time of the run.
        elapsed: Duration,
    },
}

/// What the observer wants next.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Flow {
    /// Keep going.
    Continue,
    /// Stop as soon as possible; the generator returns [`crate::CoreError::Cancelled`].
    Cancel,
}

/// Receives events as they happen, on the generator's thread.
pub trait Observer {
    /// Handles one event; returning [`Flow::Cancel`] stops the run.
    fn event(&mut self, event: Event<'_>) -> Flow;

    /// Whether the next progress report should come with a snapshot of the ranks.
    fn wants_snapshot(&self) -> bool {
        false
    }

    /// Whether the generator should send its [state](crate::ResumeState) at its next safe
    /// point (void and cluster: every 1024 ranks once phase 1 is complete; swaps: every 256
    /// proposals).
    fn wants_state(&self) -> bool {
        false
    }
}

/// Turns the observer's answer into an early return.
#[inline]
pub(crate) fn proceed(flow: Flow) -> Result<(), crate::CoreError> {
    match flow {
        Flow::Continue => Ok(()),
        Flow::Cancel => Err(crate::CoreError::Cancelled),
    }
}

/// An observer that ignores everything.
#[derive(Debug, Default, Clone, Copy)]
pub struct Silent;

impl Observer for Silent {
    fn event(&mut self, _: Event<'_>) -> Flow {
        Flow::Continue
    }
}

impl<F: FnMut(Event<'_>) -> Flow> Observer for F {
    fn event(&mut self, event: Event<'_>) -> Flow {
        self(event)
    }
}
