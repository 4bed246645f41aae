//! What phase 1 (on its own thread) shares with phases 2 and 3: its removal order so far,
//! the count published, the cancel flag, and a handshake that lets phase 2 take a copy of
//! phase 1's words at a safe point without stopping it for longer than a few steps.

use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, AtomicU32, AtomicU64, Ordering};

/// Phase 1's shared progress.
pub(super) struct Phase1 {
    /// The removal order, written by phase 1.
    pub(super) order: Vec<AtomicU32>,
    /// Entries of `order` written (published with release ordering).
    pub(super) removed: AtomicU64,
    /// Set when either side stops early.
    pub(super) cancel: AtomicBool,
    /// Phase 2 asks for a copy of phase 1's words.
    request: AtomicBool,
    /// Phase 1's answer: how many cells it had removed, and its words then.
    slot: Mutex<Option<(usize, Vec<u32>)>>,
}

/// Phase 1 answers a request at most this many of its steps later.
pub(super) const ANSWER_EVERY: usize = 64;

impl Phase1 {
    /// Progress of a run whose phase 1 removes `ones` cells, the first `done` of them (in
    /// this order) already removed.
    pub(super) fn new(ones: usize, done: &[u32]) -> Self {
        let order = (0..ones)
            .map(|k| AtomicU32::new(done.get(k).copied().unwrap_or(0)))
            .collect();
        Self {
            order,
            removed: AtomicU64::new(done.len() as u64),
            cancel: AtomicBool::new(false),
            request: AtomicBool::new(false),
            slot: Mutex::new(None),
        }
    }

    /// Cells phase 1 removes in all.
    pub(super) fn ones(&self) -> usize {
        self.order.len()
    }

    /// Whether phase 1 has finished.
    pub(super) fn complete(&self) -> bool {
        self.removed.load(Ordering::Acquire) == self.order.len() as u64
    }

    /// Phase 1's side: answers a pending request with `words` after `k` removals.
    #[inline(always)]
    pub(super) fn answer(&self, k: usize, words: impl FnOnce() -> Vec<u32>) {
        if self.request.load(Ordering::Acquire) {
            *self.slot.lock().expect("not poisoned") = Some((k, words()));
            self.request.store(false, Ordering::Release);
        }
    }

    /// Phase 2's side: the removal order so far and, while phase 1 still runs, a copy of
    /// its words consistent with that order (`None` once it has finished).
    pub(super) fn snapshot(&self) -> (Vec<u32>, Option<Vec<u32>>) {
        let load = |c: &AtomicU32| c.load(Ordering::Relaxed);
        if !self.complete() {
            self.request.store(true, Ordering::Release);
            while self.request.load(Ordering::Acquire) && !self.complete() {
                std::thread::yield_now();
            }
            self.request.store(false, Ordering::Release);
            // The mutex orders phase 1's writes of `order[..k]` before this read.
            if let Some((k, words)) = self.slot.lock().expect("not poisoned").take() {
                return (self.order[..k].iter().map(load).collect(), Some(words));
            }
        }
        (self.order.iter().map(load).collect(), None)
    }
}
