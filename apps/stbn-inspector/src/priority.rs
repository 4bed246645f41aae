//! Who gets the cores while a mask is generated: the generator's threads keep the priority
//! the process started with; the inspector's own work (the UI thread, the GL driver's threads
//! it starts, analyses) runs below it, so watching a generation costs it almost nothing.
//!
//! Threads inherit their creator's priority, so the order matters: [`start_generator_host`]
//! starts the thread that starts generations (and rayon's global pool, which the swap
//! optimizer uses) before [`lower_ui_thread`] lowers the UI thread and so everything it
//! starts later.
//! Analyses run on pools of their own, started from the generator host too: the live one
//! below the generator, the others at the lowest priority.

use std::sync::Mutex;
use std::sync::OnceLock;
use std::sync::mpsc::{Sender, channel};

use thread_priority::{ThreadPriority, set_current_thread_priority};

/// Work handed to the generator host.
type Task = Box<dyn FnOnce() + Send>;

static HOST: OnceLock<Mutex<Sender<Task>>> = OnceLock::new();
static ANALYSES: OnceLock<rayon::ThreadPool> = OnceLock::new();
static LIVE: OnceLock<rayon::ThreadPool> = OnceLock::new();

/// How far below the generator the UI thread (and the GL threads it starts) runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum UiPriority {
    /// The lowest (nice 19 on Linux): the generator keeps its cores; frames may wait while it
    /// runs. Measured: the generator as fast as on the command line.
    Lowest,
    /// Lower (nice 10 on Linux): frames on time, the generator ~1.3× slower on 2 cores.
    Low,
    /// Unchanged.
    Normal,
}

/// Starts the thread that starts generations, at the caller's priority, and builds rayon's
/// global pool and the analysis pools from it; call once before [`lower_ui_thread`]. Later
/// calls do nothing.
pub fn start_generator_host() {
    HOST.get_or_init(|| {
        let (tx, rx) = channel::<Task>();
        let (ready_tx, ready) = channel();
        std::thread::Builder::new()
            .name("stbn-generator-host".into())
            .spawn(move || {
                // The pool's threads inherit this thread's priority (it may already exist
                // when a library user built it: then it keeps its own). The analysis pools
                // too start from here, so that they can be set above the UI thread.
                let _ = rayon::ThreadPoolBuilder::new().build_global();
                let _ = (live(), analyses());
                let _ = ready_tx.send(());
                // Each generation on a thread of its own (at this thread's priority), so
                // two never wait for each other.
                for task in rx {
                    let _ = std::thread::Builder::new()
                        .name("stbn-generate".into())
                        .spawn(task);
                }
            })
            .expect("spawning the generator host");
        let _ = ready.recv();
        Mutex::new(tx)
    });
}

/// Runs `task` on a thread the generator host starts (the host started here if nobody did).
pub(crate) fn run_on_generator_host(task: impl FnOnce() + Send + 'static) {
    start_generator_host();
    let host = HOST.get().expect("started above");
    let sent = host
        .lock()
        .map(|tx| tx.send(Box::new(task)).is_ok())
        .unwrap_or(false);
    assert!(sent, "the generator host stopped");
}

/// Lowers the calling thread (the UI's) below the generator. Unprivileged processes cannot
/// raise a priority again, so this is for the binary, once, before the window opens.
pub fn lower_ui_thread(to: UiPriority) -> Result<(), String> {
    let p = match to {
        UiPriority::Lowest => ThreadPriority::Min,
        UiPriority::Low => low(),
        UiPriority::Normal => return Ok(()),
    };
    set_current_thread_priority(p)
        .map_err(|e| format!("cannot lower the UI thread's priority: {e:?}"))
}

/// The pool analyses of open masks run on (every core, lowest priority).
pub(crate) fn analyses() -> &'static rayon::ThreadPool {
    ANALYSES.get_or_init(|| pool("stbn-analysis", 0, ThreadPriority::Min))
}

/// The pool of the live analyses during a generation: one thread, so one live analysis runs
/// at a time and its thread's clock is its whole cost; below the generator (nice 10 on
/// Linux), but above the lowest, where a generator holding both cores would starve it
/// (30 ms of work taking seconds). Its cadence keeps it within its share of a core.
pub(crate) fn live() -> &'static rayon::ThreadPool {
    LIVE.get_or_init(|| pool("stbn-live", 1, low()))
}

/// Nice 10 on Linux (22 of 0..=99).
fn low() -> ThreadPriority {
    ThreadPriority::Crossplatform(22u8.try_into().expect("in range"))
}

/// A pool at priority `p` (best effort: where the system refuses, the creator's priority).
fn pool(name: &'static str, threads: usize, p: ThreadPriority) -> rayon::ThreadPool {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .thread_name(move |i| format!("{name}-{i}"))
        .start_handler(move |_| {
            let _ = set_current_thread_priority(p);
        })
        .build()
        .expect("building an analysis pool")
}
