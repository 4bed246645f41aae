//! Long work on a thread of its own while the calling thread, GIL released, waits in short
//! slices: between them it lets Python run its signal handlers (Ctrl-C cancels the work at
//! the generator's next report and raises KeyboardInterrupt once the thread has stopped)
//! and calls the progress callback, at most [`CALLBACK_EVERY`] apart.

use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use crossbeam_channel::RecvTimeoutError;
use pyo3::prelude::*;
use stbn_core::{CoreError, Event, Flow, Observer, Phase};

/// How long the caller waits before looking at signals again: Ctrl-C takes effect within
/// this plus one generator report (≈ 1024 cells).
const POLL: Duration = Duration::from_millis(20);
/// Least time between two progress callbacks (≤ 10 a second).
pub const CALLBACK_EVERY: Duration = Duration::from_millis(100);

/// What the worker's observer shares with the waiting caller.
#[derive(Default)]
struct Shared {
    cancel: AtomicBool,
    done: AtomicU64,
    total: AtomicU64,
    phase: Mutex<Option<Phase>>,
}

/// The worker's observer: records progress, stops at the first event after a cancel.
struct Relay<'a> {
    shared: &'a Shared,
}

impl Observer for Relay<'_> {
    fn event(&mut self, event: Event<'_>) -> Flow {
        match event {
            Event::Started { total } => self.shared.total.store(total, Ordering::Relaxed),
            Event::Progress { done, total } => {
                self.shared.done.store(done, Ordering::Relaxed);
                self.shared.total.store(total, Ordering::Relaxed);
            }
            Event::Phase(p) => *self.shared.phase.lock().expect("not poisoned") = Some(p),
            _ => {}
        }
        if self.shared.cancel.load(Ordering::Relaxed) {
            Flow::Cancel
        } else {
            Flow::Continue
        }
    }
}

/// Runs `job` on a worker thread with an observer; the caller waits with the GIL released,
/// answering Ctrl-C and calling `progress(done, total, phase)`. A panic in `job` becomes
/// RuntimeError; a KeyboardInterrupt (or an exception from the callback) cancels the job
/// and is raised after the worker has stopped, so nothing is left running.
pub fn observed<T: Send>(
    py: Python<'_>,
    progress: Option<&Bound<'_, PyAny>>,
    job: impl FnOnce(&mut dyn Observer) -> Result<T, CoreError> + Send,
) -> PyResult<T> {
    let shared = Arc::new(Shared::default());
    let (tx, rx) = crossbeam_channel::bounded::<()>(1);
    std::thread::scope(|s| {
        let worker = {
            let shared = shared.clone();
            s.spawn(move || {
                let _tx = tx; // dropped when the job ends: wakes the caller
                let mut relay = Relay { shared: &shared };
                job(&mut relay)
            })
        };
        let mut raised: Option<PyErr> = None;
        let mut last_call: Option<Instant> = None;
        let mut told = (u64::MAX, u64::MAX);
        loop {
            let finished =
                py.detach(|| matches!(rx.recv_timeout(POLL), Err(RecvTimeoutError::Disconnected)));
            if finished {
                break;
            }
            if raised.is_some() {
                continue;
            }
            if let Err(e) = py.check_signals() {
                shared.cancel.store(true, Ordering::Relaxed);
                raised = Some(e);
                continue;
            }
            let due = last_call.is_none_or(|t| t.elapsed() >= CALLBACK_EVERY);
            let now = (
                shared.done.load(Ordering::Relaxed),
                shared.total.load(Ordering::Relaxed),
            );
            if let Some(cb) = progress.filter(|_| due && now != told) {
                let phase = shared.phase.lock().expect("not poisoned").map(|p| p.name());
                if let Err(e) = cb.call1((now.0, now.1, phase)) {
                    shared.cancel.store(true, Ordering::Relaxed);
                    raised = Some(e);
                    continue;
                }
                last_call = Some(Instant::now());
                told = now;
            }
        }
        let result = py.detach(|| worker.join());
        let result = match result {
            Ok(r) => r,
            Err(p) => return Err(crate::errors::panicked(p)),
        };
        if let Some(e) = raised {
            return Err(e);
        }
        if let Some(cb) = progress {
            let total = shared.total.load(Ordering::Relaxed);
            if result.is_ok() {
                cb.call1((total, total, "done"))?;
            }
        }
        result.map_err(crate::errors::core)
    })
}
