//! The budget for watching a generation: repaints paced to [`FRAME_INTERVAL`], live
//! analyses paced to [`LIVE_SHARE`] of one core, and what the inspector's own threads cost,
//! for the status line and `--exit-when-done`'s report.

use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::{Duration, Instant};

/// Shortest time between two repaints asked for by workers while generating (5 Hz): each
/// frame is drawn by the GL driver, in software on machines without a GPU (~20 ms of CPU at
/// 1280×800), and the bench measured 10 Hz costing the generator 1.36×, 5 Hz 1.02×.
pub const FRAME_INTERVAL: Duration = Duration::from_millis(200);

/// Share of one core the live analyses may take on average.
pub const LIVE_SHARE: f64 = 0.15;

/// Shortest time between two live analyses, however cheap they are (≤ 4 Hz).
pub const LIVE_MIN_INTERVAL: Duration = Duration::from_millis(250);

/// The delay of a wake-up that asks for a frame now.
const WAKE_DELAY: Duration = Duration::from_millis(1);

/// Wakes the UI from a worker thread.
#[derive(Clone)]
pub struct Wake(Arc<dyn Fn(Duration) + Send + Sync>);

impl Wake {
    /// Wakes `ctx`'s window.
    pub fn of(ctx: &eframe::egui::Context) -> Self {
        let ctx = ctx.clone();
        Self(Arc::new(move |d| ctx.request_repaint_after(d)))
    }

    /// Asks for a frame now. A delay, however short: egui answers an immediate request
    /// with two frames, a delayed one with one.
    pub fn now(&self) {
        (self.0)(WAKE_DELAY);
    }

    /// Asks for a frame at the next frame slot: every request within one
    /// [`FRAME_INTERVAL`] after a frame becomes the same one repaint (egui keeps the
    /// shortest delay asked for since the last frame), so workers reporting often cost at
    /// most one frame per interval.
    pub fn soon(&self) {
        (self.0)(FRAME_INTERVAL);
    }
}

/// When the next live analysis may start, after one that took `cost` of CPU time and
/// ended at `ended`: late enough that analyses average at most [`LIVE_SHARE`] of a core,
/// never sooner than [`LIVE_MIN_INTERVAL`].
pub fn next_live_start(ended: Instant, cost: Duration) -> Instant {
    let wait = cost.div_f64(LIVE_SHARE).saturating_sub(cost);
    ended + wait.max(LIVE_MIN_INTERVAL)
}

/// CPU time of one thread, cheap to read (the OS's per-thread clock).
pub fn thread_cpu() -> Duration {
    cpu_time::ThreadTime::try_now()
        .map(|t| t.as_duration())
        .unwrap_or_default()
}

/// CPU time summed from several threads (each adds its own).
#[derive(Debug, Default, Clone)]
pub struct CpuTotal(Arc<AtomicU64>);

impl CpuTotal {
    /// Adds `d` of CPU time.
    pub fn add(&self, d: Duration) {
        self.0
            .fetch_add(d.as_nanos().min(u64::MAX as u128) as u64, Ordering::Relaxed);
    }

    /// Everything added so far.
    pub fn get(&self) -> Duration {
        Duration::from_nanos(self.0.load(Ordering::Relaxed))
    }
}

/// A share of a core over a sliding window: (CPU time, wall time) sampled now and then.
#[derive(Debug, Clone, Default)]
pub struct Share {
    samples: Vec<(Instant, Duration)>,
}

/// How far back [`Share`] looks.
const SHARE_WINDOW: Duration = Duration::from_secs(3);

impl Share {
    /// Records that `cpu` had been used in all by `now`.
    pub fn sample(&mut self, now: Instant, cpu: Duration) {
        self.samples.push((now, cpu));
        let keep = self
            .samples
            .iter()
            .position(|(t, _)| now.saturating_duration_since(*t) <= SHARE_WINDOW)
            .unwrap_or(self.samples.len() - 1);
        // Keep one sample older than the window as its left edge.
        self.samples.drain(..keep.saturating_sub(1));
    }

    /// CPU per wall second over the window (0.25 = a quarter of one core).
    pub fn fraction(&self) -> Option<f64> {
        let (t0, c0) = self.samples.first()?;
        let (t1, c1) = self.samples.last()?;
        let wall = t1.saturating_duration_since(*t0).as_secs_f64();
        (wall > 0.2).then(|| c1.saturating_sub(*c0).as_secs_f64() / wall)
    }
}

/// Frames drawn while a generation runs: how many, the worst, and the UI thread's CPU.
#[derive(Debug, Clone)]
pub struct FrameStats {
    started: Instant,
    cpu_at_start: Duration,
    /// Frames drawn.
    pub frames: u64,
    /// Longest frame (the app's work plus tessellation and painting, as eframe measures it
    /// where it does; the app's own work elsewhere).
    pub worst: Duration,
    /// Wall time and UI-thread CPU time at the end, once it ended.
    ended: Option<(Duration, Duration)>,
}

impl FrameStats {
    /// Starts counting now, on the UI thread.
    pub fn start() -> Self {
        Self {
            started: Instant::now(),
            cpu_at_start: thread_cpu(),
            frames: 0,
            worst: Duration::ZERO,
            ended: None,
        }
    }

    /// One frame that took `took`.
    pub fn frame(&mut self, took: Duration) {
        if self.ended.is_none() {
            self.frames += 1;
            self.worst = self.worst.max(took);
        }
    }

    /// Stops counting (on the UI thread).
    pub fn end(&mut self) {
        if self.ended.is_none() {
            self.ended = Some((self.started.elapsed(), thread_cpu()));
        }
    }

    /// The UI thread's CPU per wall second from the start to the end (or now).
    pub fn ui_share(&self) -> f64 {
        let (wall, cpu) = self
            .ended
            .unwrap_or_else(|| (self.started.elapsed(), thread_cpu()));
        cpu.saturating_sub(self.cpu_at_start).as_secs_f64() / wall.as_secs_f64().max(1e-9)
    }

    /// Frames per wall second.
    pub fn rate(&self) -> f64 {
        let wall = self
            .ended
            .map_or_else(|| self.started.elapsed(), |(w, _)| w);
        self.frames as f64 / wall.as_secs_f64().max(1e-9)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_busy_worker_gets_one_frame_per_interval_and_an_idle_ui_none() {
        use std::sync::Mutex;

        use eframe::egui;
        // One frame, its texture uploads dropped (no painter here).
        let pass = |ctx: &egui::Context| {
            let mut out = ctx.run_ui(egui::RawInput::default(), |_| {});
            out.textures_delta.clear();
        };
        let ctx = egui::Context::default();
        let asked = Arc::new(Mutex::new(Vec::<Duration>::new()));
        let a = asked.clone();
        ctx.set_request_repaint_callback(move |info| a.lock().unwrap().push(info.delay));
        let wake = Wake::of(&ctx);
        // Three simulated seconds of progress every 0.7 ms (a 256x256x64 run reports ~1400
        // times a second); a frame is drawn when the shortest delay egui asked for has passed.
        let step = Duration::from_micros(700);
        let (mut t, mut next, mut frames) = (Duration::ZERO, Some(Duration::ZERO), 0u32);
        while t < Duration::from_secs(3) {
            if next.is_some_and(|n| t >= n) {
                next = None;
                pass(&ctx);
                frames += 1;
            }
            wake.soon();
            if let Some(d) = asked.lock().unwrap().drain(..).min() {
                next = Some(next.map_or(t + d, |n| n.min(t + d)));
            }
            t += step;
        }
        let most = 3 * (1000 / FRAME_INTERVAL.as_millis() as u32) + 2;
        assert!(
            (most - 4..=most).contains(&frames),
            "{frames} frames in 3 s"
        );
        // Nothing arriving: after egui's own settling frames, nothing is asked for.
        for _ in 0..3 {
            pass(&ctx);
        }
        asked.lock().unwrap().clear();
        pass(&ctx);
        assert!(asked.lock().unwrap().is_empty());
        assert!(!ctx.has_requested_repaint());
    }

    #[test]
    fn live_analyses_wait_long_enough_to_stay_within_their_share() {
        let t0 = Instant::now();
        for cost_ms in [1u64, 20, 60, 150, 400] {
            let cost = Duration::from_millis(cost_ms);
            let next = next_live_start(t0, cost);
            let period = next - t0 + cost;
            let share = cost.as_secs_f64() / period.as_secs_f64();
            assert!(share <= LIVE_SHARE + 1e-9, "{cost_ms} ms: {share}");
            assert!(next - t0 >= LIVE_MIN_INTERVAL);
        }
        // A cheap analysis refreshes at the fastest cadence.
        assert_eq!(next_live_start(t0, Duration::ZERO) - t0, LIVE_MIN_INTERVAL);
    }

    #[test]
    fn a_share_is_cpu_over_wall_within_its_window() {
        let t0 = Instant::now();
        let mut s = Share::default();
        assert_eq!(s.fraction(), None);
        for k in 0..=10u64 {
            // 60 ms of CPU per wall second.
            s.sample(t0 + Duration::from_secs(k), Duration::from_millis(60 * k));
        }
        let f = s.fraction().unwrap();
        assert!((f - 0.06).abs() < 1e-9, "{f}");
        assert!(s.samples.len() <= 5, "the window keeps {}", s.samples.len());
    }
}
