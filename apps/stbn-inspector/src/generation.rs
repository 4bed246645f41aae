//! Generation on a worker thread: the generator's observer pushes events into a bounded
//! crossbeam channel and asks the UI to repaint; the UI drains it with `try_recv` under a
//! small time budget and cancels through an atomic flag checked at every event.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use crossbeam_channel::{Receiver, Sender, TrySendError, bounded};
use serde::{Deserialize, Serialize};
use stbn_core::baselines::BaselineKind;
use stbn_core::{
    AxisGroups, BaselineBuilder, Combine, CoreError, Event, Filter, FilterSpec, Flow, Observer,
    Phase, Ranks, ScalarMask, VoidAndClusterBuilder,
};

use crate::GeneratorSettings;

/// Generators the panel offers.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum GenKind {
    /// Spatiotemporal blue noise by void and cluster.
    Stbn,
    /// White noise.
    White,
    /// Independent 2-D blue noise per frame.
    Independent2d,
    /// 2-D blue noise animated by the golden ratio (exact).
    Golden,
    /// Interleaved gradient noise.
    Ign,
    /// Bayer matrix.
    Bayer,
    /// 2-D vectors by swap optimization (shown: channel 0).
    Vec2,
    /// Filter-adapted void and cluster (FAST's loss).
    Fast,
}

impl GenKind {
    /// Every kind, in menu order.
    pub const ALL: [GenKind; 8] = [
        GenKind::Stbn,
        GenKind::Fast,
        GenKind::White,
        GenKind::Independent2d,
        GenKind::Golden,
        GenKind::Ign,
        GenKind::Bayer,
        GenKind::Vec2,
    ];

    /// Menu text.
    pub fn label(self) -> &'static str {
        match self {
            GenKind::Stbn => "STBN (void and cluster)",
            GenKind::White => "white noise",
            GenKind::Independent2d => "independent 2D",
            GenKind::Golden => "golden ratio",
            GenKind::Ign => "interleaved gradient noise",
            GenKind::Bayer => "Bayer",
            GenKind::Vec2 => "vec2 (swap optimizer)",
            GenKind::Fast => "filter-adapted (FAST's loss)",
        }
    }

    fn baseline(self) -> Option<BaselineKind> {
        Some(match self {
            GenKind::Stbn | GenKind::Vec2 | GenKind::Fast => return None,
            GenKind::White => BaselineKind::White,
            GenKind::Independent2d => BaselineKind::Independent2d,
            GenKind::Golden => BaselineKind::Golden,
            GenKind::Ign => BaselineKind::Ign,
            GenKind::Bayer => BaselineKind::Bayer,
        })
    }
}

/// A checked request, ready to run.
pub enum Job {
    /// Void and cluster.
    Stbn(stbn_core::VoidAndCluster),
    /// A baseline.
    Baseline(stbn_core::Baseline),
    /// Swap optimization of vectors.
    Swap(Box<stbn_core::swap::SwapOptimizer>),
}

/// Turns the panel's fields into a validated job (the message names what is wrong).
pub fn configure(s: &GeneratorSettings) -> Result<Job, String> {
    let dims = stbn_core::parse_size(&s.size)?;
    if s.kind == GenKind::Vec2 {
        if !(s.time_budget > 0.0 && s.time_budget <= 3600.0) {
            return Err(format!(
                "time budget {} s; expected more than 0 and at most 3600",
                s.time_budget
            ));
        }
        return stbn_core::swap::SwapOptimizerBuilder::new(
            &dims,
            stbn_core::swap::SampleSpace::Uniform(2),
        )
        .sigma(&[s.sigma])
        .seed(s.seed)
        .time_budget(Duration::from_secs_f64(s.time_budget))
        .build()
        .map(|o| Job::Swap(Box::new(o)))
        .map_err(|e| e.to_string());
    }
    match s.kind.baseline() {
        None => {
            let mut b = VoidAndClusterBuilder::new(&dims)
                .sigma(&[s.sigma])
                .seed(s.seed)
                .density(s.density);
            if s.kind == GenKind::Fast {
                let parse = |t: &str| t.trim().parse::<Filter>().map_err(|e| e.to_string());
                b = b.filter(FilterSpec {
                    spatial: parse(&s.filter_xy)?,
                    temporal: parse(&s.filter_z)?,
                    combine: s
                        .combine
                        .trim()
                        .parse::<Combine>()
                        .map_err(|e| e.to_string())?,
                });
            } else if !s.groups.trim().is_empty() {
                b = b.groups(AxisGroups::parse(s.groups.trim()).map_err(|e| e.to_string())?);
            }
            b.build().map(Job::Stbn).map_err(|e| e.to_string())
        }
        Some(k) => BaselineBuilder::new(&dims, k)
            .seed(s.seed)
            .sigma(s.sigma)
            .build()
            .map(Job::Baseline)
            .map_err(|e| e.to_string()),
    }
}

/// What the worker reports.
enum Msg {
    Started(u64),
    Phase(Phase),
    Progress(u64, u64),
    Snapshot(Vec<u32>),
    Checkpoint(f64, f64),
    /// The result, and how long after Cancel the worker stopped (if it was cancelled).
    Done(
        Result<(ScalarMask, Option<Ranks>), CoreError>,
        Option<Duration>,
    ),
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

/// A running or finished generation.
pub struct Generation {
    rx: Receiver<Msg>,
    cancel: Arc<AtomicBool>,
    thread: Option<JoinHandle<()>>,
    started: Instant,
    /// Dimensions of the mask being generated.
    pub dims: Vec<usize>,
    /// Current phase, if the generator reports phases.
    pub phase: Option<Phase>,
    /// Units done and in all (cells).
    pub done: u64,
    /// Units in all.
    pub total: u64,
    /// (seconds, fraction done) over time.
    pub curve: Vec<[f64; 2]>,
    /// (seconds, energy) checkpoints of the swap optimizer: error against run time.
    pub energy: Vec<[f64; 2]>,
    /// Latest ranks so far (void and cluster), for the live image.
    pub snapshot: Option<Vec<u32>>,
    /// Counts snapshots, so views know when to refresh.
    pub snapshot_version: u64,
    /// State of the run.
    pub status: LiveStatus,
    /// Wall time when it ended.
    pub elapsed: Option<Duration>,
    /// The result, taken by the app once.
    pub result: Option<(ScalarMask, Option<Ranks>)>,
    /// When the cancel button was pressed (shared with the worker, which measures how long
    /// it took to stop).
    cancel_requested: Arc<std::sync::Mutex<Option<Instant>>>,
    /// How long cancelling took, once it did.
    pub cancel_latency: Option<Duration>,
}

/// Capacity of the event channel: progress beyond it is dropped, never blocks the worker.
const CHANNEL: usize = 256;
/// Snapshots at most this often.
const SNAPSHOT_EVERY: Duration = Duration::from_millis(150);

struct ChannelObserver {
    tx: Sender<Msg>,
    cancel: Arc<AtomicBool>,
    repaint: Arc<dyn Fn() + Send + Sync>,
    last_snapshot: Instant,
    last_repaint: Instant,
}

impl ChannelObserver {
    fn send(&mut self, m: Msg, must: bool) {
        if must {
            let _ = self.tx.send(m);
        } else if let Err(TrySendError::Full(_)) = self.tx.try_send(m) {
            // The UI is behind: dropping a progress report loses nothing.
        }
        if must || self.last_repaint.elapsed() > Duration::from_millis(30) {
            (self.repaint)();
            self.last_repaint = Instant::now();
        }
    }
}

impl Observer for ChannelObserver {
    fn event(&mut self, event: Event<'_>) -> Flow {
        match event {
            Event::Started { total } => self.send(Msg::Started(total), true),
            Event::Phase(p) => self.send(Msg::Phase(p), true),
            Event::Progress { done, total } => self.send(Msg::Progress(done, total), false),
            Event::Snapshot { ranks } => {
                self.last_snapshot = Instant::now();
                self.send(Msg::Snapshot(ranks.to_vec()), false);
            }
            Event::Checkpoint {
                elapsed, energy, ..
            } => self.send(Msg::Checkpoint(elapsed.as_secs_f64(), energy), false),
            Event::Finished { .. } | Event::State(_) => {}
        }
        if self.cancel.load(Ordering::Relaxed) {
            Flow::Cancel
        } else {
            Flow::Continue
        }
    }

    fn wants_snapshot(&self) -> bool {
        self.last_snapshot.elapsed() >= SNAPSHOT_EVERY
    }
}

impl Generation {
    /// Starts `job` on a worker thread; `repaint` wakes the UI.
    pub fn start(job: Job, repaint: Arc<dyn Fn() + Send + Sync>) -> Self {
        let (tx, rx) = bounded(CHANNEL);
        let cancel = Arc::new(AtomicBool::new(false));
        let dims = match &job {
            Job::Stbn(c) => c.shape().dims().to_vec(),
            Job::Baseline(b) => b.shape().dims().to_vec(),
            Job::Swap(o) => o.shape().dims().to_vec(),
        };
        let mut obs = ChannelObserver {
            tx: tx.clone(),
            cancel: cancel.clone(),
            repaint: repaint.clone(),
            last_snapshot: Instant::now() - SNAPSHOT_EVERY,
            last_repaint: Instant::now(),
        };
        let cancel_requested = Arc::new(std::sync::Mutex::new(None::<Instant>));
        let requested = cancel_requested.clone();
        let thread = std::thread::Builder::new()
            .name("stbn-generate".into())
            .spawn(move || {
                let result = match job {
                    Job::Stbn(c) => c
                        .generate(&mut obs)
                        .map(|r| (ScalarMask::from_ranks(&r), Some(r))),
                    Job::Baseline(b) => b.generate(&mut obs).map(|m| (m, None)),
                    Job::Swap(o) => o.optimize(&mut obs).map(|r| (r.mask.channel(0), None)),
                };
                let latency = requested.lock().ok().and_then(|t| t.map(|t| t.elapsed()));
                let _ = tx.send(Msg::Done(result, latency));
                repaint();
            })
            .expect("spawning a thread");
        Self {
            rx,
            cancel,
            thread: Some(thread),
            started: Instant::now(),
            dims,
            phase: None,
            done: 0,
            total: 0,
            curve: vec![[0.0, 0.0]],
            energy: Vec::new(),
            snapshot: None,
            snapshot_version: 0,
            status: LiveStatus::Running,
            elapsed: None,
            result: None,
            cancel_requested,
            cancel_latency: None,
        }
    }

    /// Asks the worker to stop at its next event.
    pub fn cancel(&mut self) {
        if self.status == LiveStatus::Running {
            if let Ok(mut t) = self.cancel_requested.lock() {
                *t = Some(Instant::now());
            }
            self.cancel.store(true, Ordering::Relaxed);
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
        (self.done > 0 && self.status == LiveStatus::Running)
            .then(|| (self.total - self.done.min(self.total)) as f64 / self.rate())
    }

    /// Applies waiting messages for at most `budget`; never blocks.
    pub fn drain(&mut self, budget: Duration) {
        let until = Instant::now() + budget;
        while Instant::now() < until {
            let Ok(msg) = self.rx.try_recv() else { break };
            match msg {
                Msg::Started(total) => self.total = total,
                Msg::Phase(p) => self.phase = Some(p),
                Msg::Progress(done, total) => {
                    self.done = done;
                    self.total = total;
                    let f = done as f64 / total.max(1) as f64;
                    self.curve.push([self.started.elapsed().as_secs_f64(), f]);
                }
                Msg::Checkpoint(t, e) => self.energy.push([t, e]),
                Msg::Snapshot(r) => {
                    self.snapshot = Some(r);
                    self.snapshot_version += 1;
                }
                Msg::Done(r, latency) => {
                    self.elapsed = Some(self.started.elapsed());
                    self.status = match r {
                        Ok(res) => {
                            self.done = self.total;
                            self.curve.push([self.seconds(), 1.0]);
                            self.result = Some(res);
                            LiveStatus::Finished
                        }
                        Err(CoreError::Cancelled) => {
                            self.cancel_latency = latency;
                            LiveStatus::Cancelled
                        }
                        Err(e) => LiveStatus::Failed(e.to_string()),
                    };
                    if let Some(t) = self.thread.take() {
                        let _ = t.join();
                    }
                }
            }
        }
    }
}

impl Drop for Generation {
    fn drop(&mut self) {
        self.cancel.store(true, Ordering::Relaxed);
    }
}
