//! A generation on a thread of the generator host ([`crate::priority`]): the generator's
//! observer pushes events into a bounded crossbeam channel, sends the ranks so far only when
//! the UI asked for them (into a recycled buffer), and wakes the UI for the next frame slot
//! ([`Wake::soon`]: at most one frame per [`crate::budget::FRAME_INTERVAL`]); the UI drains
//! the channel with `try_recv` under a small time budget and cancels through an atomic flag
//! the observer checks at every event.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::time::{Duration, Instant};

use crossbeam_channel::{Receiver, Sender, TrySendError, bounded};
use stbn_core::{CoreError, Event, Flow, Observer, Phase, Ranks, ScalarMask};

use crate::budget::Wake;
use crate::generator::Job;

/// What the worker reports.
enum Msg {
    Started(u64),
    Phase(Phase),
    Progress(u64, u64),
    Snapshot(Vec<u32>),
    Checkpoint(f64, f64),
    /// The result, the generator's own time, and what it did after Cancel was pressed.
    Done(
        Result<(ScalarMask, Option<Ranks>), CoreError>,
        Duration,
        Option<AfterCancel>,
    ),
}

/// What the generator did between Cancel and its stop.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct AfterCancel {
    /// Progress reports it sent once the flag was up: the one that saw it, at most (a
    /// generator that ignored the flag would send one per 1024 cells to the end).
    pub reports: u64,
    /// Units between the last report before Cancel and the last one sent. Where phase 1
    /// runs on a thread beside phase 2, its removals count too, at whatever pace the
    /// scheduler gives that thread, so this is a figure to show, not a bound.
    pub units: u64,
}

/// How the run stands, as the UI shows it.
#[derive(Debug, Clone, PartialEq)]
pub enum LiveStatus {
    /// Working.
    Running,
    /// Finished successfully.
    Finished,
    /// Stopped by the user.
    Cancelled,
    /// Failed with a message.
    Failed(String),
}

/// Flags shared between the UI and the worker's observer.
#[derive(Default)]
struct Shared {
    cancel: AtomicBool,
    /// The UI wants the ranks so far at the next report.
    want_snapshot: AtomicBool,
    /// Units done at the last progress report (read when Cancel is pressed).
    done: AtomicU64,
    /// `done` when Cancel was pressed, plus one (0: not pressed).
    cancelled_at: AtomicU64,
    /// Progress reports the observer sent with the cancel flag up.
    reports_after_cancel: AtomicU64,
}

/// A running or finished generation.
pub struct Generation {
    rx: Receiver<Msg>,
    shared: Arc<Shared>,
    /// Spent snapshot buffers, back to the observer.
    spare: Sender<Vec<u32>>,
    started: Instant,
    /// Dimensions of the mask being generated.
    pub dims: Vec<usize>,
    /// Current phase, if the generator reports phases.
    pub phase: Option<Phase>,
    /// Units done.
    pub done: u64,
    /// Units in all.
    pub total: u64,
    /// (seconds, fraction done) over time, thinned to at most [`CURVE_POINTS`].
    pub curve: Vec<[f64; 2]>,
    /// (seconds, energy) checkpoints of the swap optimizer: error against run time.
    pub energy: Vec<[f64; 2]>,
    /// Latest ranks so far (void and cluster), for the live views.
    pub snapshot: Option<Arc<Vec<u32>>>,
    /// Counts snapshots, so views know when to refresh.
    pub snapshot_version: u64,
    /// When the last snapshot arrived.
    pub snapshot_at: Option<Instant>,
    /// State of the run.
    pub status: LiveStatus,
    /// Wall time when it ended.
    pub elapsed: Option<Duration>,
    /// The generator's own time (what the command line prints), once it ended.
    pub generator_time: Option<Duration>,
    /// The result, taken by the app once.
    pub result: Option<(ScalarMask, Option<Ranks>)>,
    /// What the generator did between Cancel and its stop, once cancelled.
    pub after_cancel: Option<AfterCancel>,
}

/// Capacity of the event channel: progress beyond it is dropped, never blocks the worker.
const CHANNEL: usize = 256;
/// Points kept of the progress curve (what is drawn, not what the generator does).
pub const CURVE_POINTS: usize = 512;

struct ChannelObserver {
    tx: Sender<Msg>,
    shared: Arc<Shared>,
    spare: Receiver<Vec<u32>>,
    wake: Wake,
}

impl ChannelObserver {
    fn send(&mut self, m: Msg, must: bool) {
        if must {
            let _ = self.tx.send(m);
        } else if let Err(TrySendError::Full(_)) = self.tx.try_send(m) {
            // The UI is behind: dropping a progress report loses nothing.
        }
        self.wake.soon();
    }
}

impl Observer for ChannelObserver {
    fn event(&mut self, event: Event<'_>) -> Flow {
        let cancel = self.shared.cancel.load(Ordering::Relaxed);
        match event {
            Event::Started { total } => self.send(Msg::Started(total), true),
            Event::Phase(p) => self.send(Msg::Phase(p), true),
            Event::Progress { done, total } => {
                self.shared.done.store(done, Ordering::Relaxed);
                if cancel {
                    self.shared
                        .reports_after_cancel
                        .fetch_add(1, Ordering::Relaxed);
                }
                self.send(Msg::Progress(done, total), false);
            }
            Event::Snapshot { ranks } => {
                self.shared.want_snapshot.store(false, Ordering::Relaxed);
                let mut buf = self.spare.try_recv().unwrap_or_default();
                buf.clear();
                buf.extend_from_slice(ranks);
                self.send(Msg::Snapshot(buf), false);
            }
            Event::Checkpoint {
                elapsed, energy, ..
            } => self.send(Msg::Checkpoint(elapsed.as_secs_f64(), energy), false),
            Event::Finished { .. } | Event::State(_) => {}
        }
        if cancel { Flow::Cancel } else { Flow::Continue }
    }

    fn wants_snapshot(&self) -> bool {
        self.shared.want_snapshot.load(Ordering::Relaxed)
    }
}

impl Generation {
    /// Starts `job` on the generator host; `wake` wakes the UI.
    pub fn start(job: Job, wake: Wake) -> Self {
        let (tx, rx) = bounded(CHANNEL);
        let (spare, spares) = bounded(2);
        let shared = Arc::new(Shared::default());
        let dims = job.dims().to_vec();
        let mut obs = ChannelObserver {
            tx: tx.clone(),
            shared: shared.clone(),
            spare: spares,
            wake: wake.clone(),
        };
        let flags = shared.clone();
        crate::priority::run_on_generator_host(move || {
            let t = Instant::now();
            let result = match job {
                Job::Stbn(c) => c
                    .generate(&mut obs)
                    .map(|r| (ScalarMask::from_ranks(&r), Some(r))),
                Job::Baseline(b) => b.generate(&mut obs).map(|m| (m, None)),
                Job::Swap(o) => o.optimize(&mut obs).map(|r| (r.mask.channel(0), None)),
            };
            let took = t.elapsed();
            let after = match flags.cancelled_at.load(Ordering::Relaxed) {
                0 => None,
                at => Some(AfterCancel {
                    reports: flags.reports_after_cancel.load(Ordering::Relaxed),
                    units: flags.done.load(Ordering::Relaxed).saturating_sub(at - 1),
                }),
            };
            let _ = tx.send(Msg::Done(result, took, after));
            wake.soon();
        });
        Self {
            rx,
            shared,
            spare,
            started: Instant::now(),
            dims,
            phase: None,
            done: 0,
            total: 0,
            curve: vec![[0.0, 0.0]],
            energy: Vec::new(),
            snapshot: None,
            snapshot_version: 0,
            snapshot_at: None,
            status: LiveStatus::Running,
            elapsed: None,
            generator_time: None,
            result: None,
            after_cancel: None,
        }
    }

    /// Whether it is still running.
    pub fn running(&self) -> bool {
        self.status == LiveStatus::Running
    }

    /// Asks the worker to stop at its next event.
    pub fn cancel(&mut self) {
        if self.running() {
            let done = self.shared.done.load(Ordering::Relaxed);
            let _ = self.shared.cancelled_at.compare_exchange(
                0,
                done + 1,
                Ordering::Relaxed,
                Ordering::Relaxed,
            );
            self.shared.cancel.store(true, Ordering::Relaxed);
        }
    }

    /// Asks for the ranks so far at the generator's next report.
    pub fn want_snapshot(&self) {
        if self.running() {
            self.shared.want_snapshot.store(true, Ordering::Relaxed);
        }
    }

    /// Seconds since the start (or until the end).
    pub fn seconds(&self) -> f64 {
        self.elapsed
            .unwrap_or_else(|| self.started.elapsed())
            .as_secs_f64()
    }

    /// Units per second so far.
    pub fn rate(&self) -> f64 {
        self.done as f64 / self.seconds().max(1e-9)
    }

    /// Estimated seconds left, once there is progress to go by.
    pub fn remaining(&self) -> Option<f64> {
        (self.done > 0 && self.running())
            .then(|| (self.total - self.done.min(self.total)) as f64 / self.rate())
    }

    /// Applies waiting messages for at most `budget`; never blocks. Returns whether
    /// anything arrived.
    pub fn drain(&mut self, budget: Duration) -> bool {
        let until = Instant::now() + budget;
        let mut any = false;
        while Instant::now() < until {
            let Ok(msg) = self.rx.try_recv() else { break };
            any = true;
            match msg {
                Msg::Started(total) => self.total = total,
                Msg::Phase(p) => self.phase = Some(p),
                Msg::Progress(done, total) => {
                    self.done = done;
                    self.total = total;
                    let f = done as f64 / total.max(1) as f64;
                    self.push_curve([self.started.elapsed().as_secs_f64(), f]);
                }
                Msg::Checkpoint(t, e) => self.energy.push([t, e]),
                Msg::Snapshot(r) => {
                    if let Some(old) = self.snapshot.replace(Arc::new(r))
                        && let Ok(buf) = Arc::try_unwrap(old)
                    {
                        let _ = self.spare.try_send(buf);
                    }
                    self.snapshot_version += 1;
                    self.snapshot_at = Some(Instant::now());
                }
                Msg::Done(r, took, after) => self.finish(r, took, after),
            }
        }
        any
    }

    fn finish(
        &mut self,
        r: Result<(ScalarMask, Option<Ranks>), CoreError>,
        took: Duration,
        after: Option<AfterCancel>,
    ) {
        self.elapsed = Some(self.started.elapsed());
        self.generator_time = Some(took);
        self.status = match r {
            Ok(res) => {
                self.done = self.total;
                self.push_curve([self.seconds(), 1.0]);
                self.result = Some(res);
                LiveStatus::Finished
            }
            Err(CoreError::Cancelled) => {
                self.after_cancel = after;
                LiveStatus::Cancelled
            }
            Err(e) => LiveStatus::Failed(e.to_string()),
        };
    }

    /// Adds a point to the curve, halving it when it is full (every other point kept).
    fn push_curve(&mut self, p: [f64; 2]) {
        if self.curve.len() >= CURVE_POINTS {
            let mut k = 0;
            self.curve.retain(|_| {
                k += 1;
                k % 2 == 1
            });
        }
        self.curve.push(p);
    }
}

impl Drop for Generation {
    fn drop(&mut self) {
        self.shared.cancel.store(true, Ordering::Relaxed);
    }
}
