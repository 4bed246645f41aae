//! One search on two threads: each thread owns the leaf blocks of alternate rows, keeps its
//! own copy of the words and its own trees over the blocks it owns, and applies only the
//! runs of an update that fall in them. The searches trade their best few candidates once
//! per batch of steps and both take the same ones ([`super::batch`]; the relaxation trades
//! its single best every step), so the ranks are exactly those of one thread.
//!
//! A row (the cells that share every coordinate but x) belongs to the part given by the
//! parity of its coordinates' sum, so an XY window's rows, a Z line's cells and a ZW
//! window's cells alternate between the parts and each does about half of every update,
//! on half of the memory. Rows must be whole leaf blocks (x a multiple of [`LEAF`]).

use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};

use super::tree::{LEAF, Part};
use crate::{CoreError, Shape};

/// Below this many cells a search stays on one thread (the batches would cost more than
/// the halved updates save).
pub(super) const MIN_SPLIT_CELLS: usize = 1 << 17;

/// Below this many rows per update a search stays on one thread: each part's pops and
/// merges of a batch ([`super::batch`]) cost more than half an update saves. Measured on
/// the 2-core machine: 32×32×16×16 2Dx2D (≈ 180 rows) gains, 1024×1024 2D (13) loses.
pub(super) const MIN_SPLIT_ROWS: usize = 64;

/// From this many cells, updates of [`MIN_WIDE_ROWS`] rows already gain: an update's
/// cache misses grow with the shape (128×128×64 2Dx1D, 25 rows, and 64×64×16×16
/// 2Dx1Dx1D gain 10–15 %; 128×128×32 2Dx1D neither gains nor loses).
const WIDE_CELLS: usize = 1 << 20;

/// See [`WIDE_CELLS`].
const MIN_WIDE_ROWS: usize = 24;

/// Spins on a trade before yielding the core to another thread: few, so that a part
/// whose partner was descheduled (or shares its core) gives the core back soon; a batch's
/// imbalance between the parts is mostly well under this.
const SPINS: u32 = 1 << 8;

/// Which part owns each leaf block; one part owns everything when the search is not split.
#[derive(Debug)]
pub(super) struct Split {
    /// Owner of every leaf block, or `None` for one part.
    owner: Option<Vec<u8>>,
}

impl Split {
    /// Two parts when the shape's rows are whole blocks and its other axes even (so that
    /// wrapping keeps a row's parity) and either `threads` is `Some(2 or more)` or, unset,
    /// the machine has two cores to spare, the shape is large and an update visits at least
    /// [`MIN_SPLIT_ROWS`] rows (`rows`; fewer on the largest shapes); else one.
    pub(super) fn new(shape: &Shape, threads: Option<usize>, rows: usize) -> Self {
        let dims = shape.dims();
        let cells = shape.cells();
        let nx = dims[0];
        let wanted = match threads {
            Some(t) => t >= 2,
            None => {
                rayon::current_thread_index().is_none()
                    && rayon::current_num_threads() >= 2
                    && cells >= MIN_SPLIT_CELLS
                    && (rows >= MIN_SPLIT_ROWS || (cells >= WIDE_CELLS && rows >= MIN_WIDE_ROWS))
            }
        };
        let two = wanted
            && dims.len() >= 2
            && nx.is_multiple_of(LEAF)
            && dims[1..].iter().all(|d| d.is_multiple_of(2))
            && cells / nx >= 2;
        let owner = two.then(|| {
            (0..cells / LEAF)
                .map(|b| {
                    let mut row = b * LEAF / nx;
                    let mut sum = 0;
                    for &d in &dims[1..] {
                        sum += row % d;
                        row /= d;
                    }
                    (sum % 2) as u8
                })
                .collect()
        });
        Self { owner }
    }

    /// 1 or 2.
    pub(super) fn parts(&self) -> usize {
        if self.owner.is_some() { 2 } else { 1 }
    }

    /// Part `id` (0 leads).
    pub(super) fn part(&self, id: u8) -> Part<'_> {
        Part {
            owner: self.owner.as_deref(),
            id,
        }
    }

    /// Completes part 0's words `mine` with the blocks part 1 owns, from its words `theirs`.
    pub(super) fn merge_into(&self, mine: &mut [u32], theirs: &[u32]) {
        if let Some(owner) = &self.owner {
            for (b, &o) in owner.iter().enumerate() {
                if o != 0 {
                    let r = b * LEAF..(b + 1) * LEAF;
                    mine[r.clone()].copy_from_slice(&theirs[r]);
                }
            }
        }
    }
}

/// Candidates each part offers per batch of steps ([`super::batch`]).
pub(super) const BATCH: usize = 16;

/// Words a part publishes per round: a batch of candidates, their count and a command.
const SLOT_WORDS: usize = BATCH + 2;

/// Words of a round that share the cache line of `round` (a step's trade), per parity.
const HEAD: usize = 2;

/// What one part publishes for one round, padded to its own cache lines.
#[repr(align(128))]
struct Slot {
    /// The last round published.
    round: AtomicU64,
    /// The round's first words, double-buffered by the round's parity: a part can be at
    /// most one round ahead of the other, so the buffer being read is never overwritten.
    /// On the line of `round`, so that a step's trade moves one line.
    head: [[AtomicU64; HEAD]; 2],
    /// The rest of a batch's words, as `head`.
    tail: [[AtomicU64; SLOT_WORDS - HEAD]; 2],
}

impl Slot {
    /// Word `i` of the buffer of parity `p`.
    #[inline(always)]
    fn word(&self, p: usize, i: usize) -> &AtomicU64 {
        if i < HEAD {
            &self.head[p][i]
        } else {
            &self.tail[p][i - HEAD]
        }
    }
}

impl Default for Slot {
    fn default() -> Self {
        Self {
            round: AtomicU64::new(0),
            head: std::array::from_fn(|_| std::array::from_fn(|_| AtomicU64::new(0))),
            tail: std::array::from_fn(|_| std::array::from_fn(|_| AtomicU64::new(0))),
        }
    }
}

/// The meeting point of the two parts.
#[derive(Default)]
pub(super) struct Exchange {
    slots: [Slot; 2],
    stop: Stop,
}

/// Set when a part stops early; on cache lines of its own, since a waiting part reads it
/// on every spin.
#[repr(align(128))]
#[derive(Default)]
struct Stop(AtomicBool);

impl Exchange {
    /// Makes every waiting or later trade fail (a part stopped early).
    pub(super) fn stop(&self) {
        self.stop.0.store(true, Ordering::Relaxed);
    }
}

/// Stops the exchange if its thread unwinds, so that the other part does not wait forever.
pub(super) struct StopOnPanic<'a>(pub(super) &'a Exchange);

impl Drop for StopOnPanic<'_> {
    fn drop(&mut self) {
        if std::thread::panicking() {
            self.0.stop();
        }
    }
}

/// One part's end of the exchange (none when the search is not split).
pub(super) struct Link<'a> {
    ex: Option<&'a Exchange>,
    me: usize,
    round: u64,
}

/// A candidate: its key (`u32::MAX`: none) and cell.
pub(super) type Candidate = (u32, usize);

impl<'a> Link<'a> {
    /// A search on one thread: every trade returns this part's own candidate.
    pub(super) fn alone() -> Self {
        Self {
            ex: None,
            me: 0,
            round: 0,
        }
    }

    /// Part `me` of a split search.
    pub(super) fn new(ex: &'a Exchange, me: usize) -> Self {
        Self {
            ex: Some(ex),
            me,
            round: 0,
        }
    }

    /// Publishes `mine` for the next round and waits for the other part's words (none
    /// alone).
    #[inline(always)]
    fn trade<const M: usize>(&mut self, mine: [u64; M]) -> Result<Option<[u64; M]>, CoreError> {
        let Some(ex) = self.ex else {
            return Ok(None);
        };
        self.round += 1;
        let r = self.round;
        let p = (r & 1) as usize;
        let slot = &ex.slots[self.me];
        for (i, &w) in mine.iter().enumerate() {
            slot.word(p, i).store(w, Ordering::Relaxed);
        }
        slot.round.store(r, Ordering::Release);
        let other = &ex.slots[1 - self.me];
        let mut spins = 0u32;
        while other.round.load(Ordering::Acquire) < r {
            if ex.stop.0.load(Ordering::Relaxed) {
                return Err(CoreError::Cancelled);
            }
            if spins < SPINS {
                spins += 1;
                std::hint::spin_loop();
            } else {
                std::thread::yield_now();
            }
        }
        Ok(Some(std::array::from_fn(|i| {
            other.word(p, i).load(Ordering::Relaxed)
        })))
    }

    /// Publishes this part's candidates (at most [`BATCH`]; `full`: more may follow them)
    /// and returns the other part's (none alone) in `theirs`, with their count and whether
    /// more may follow them.
    #[inline(always)]
    pub(super) fn trade_list(
        &mut self,
        mine: &[Candidate],
        full: bool,
        theirs: &mut [Candidate; BATCH],
    ) -> Result<(usize, bool), CoreError> {
        let mut words = [0u64; SLOT_WORDS];
        words[0] = mine.len() as u64 | u64::from(full) << 32;
        for (w, &(k, c)) in words[1..].iter_mut().zip(mine) {
            *w = (u64::from(k) << 32) | c as u64;
        }
        let Some(got) = self.trade(words)? else {
            return Ok((0, false));
        };
        let count = ((got[0] & u64::from(u32::MAX)) as usize).min(BATCH);
        for (t, &w) in theirs.iter_mut().zip(&got[1..=count]) {
            *t = ((w >> 32) as u32, (w & u64::from(u32::MAX)) as usize);
        }
        Ok((count, got[0] >> 32 != 0))
    }

    /// The leader's `command` on both parts.
    pub(super) fn command(&mut self, command: u64) -> Result<u64, CoreError> {
        Ok(match self.trade([command])? {
            Some([theirs]) if self.me != 0 => theirs,
            _ => command,
        })
    }

    /// The better of this part's best candidate and the other's, ordered as the trees
    /// order them (key, then `tie ^ flip`), and the leader's command for this round.
    #[inline(always)]
    pub(super) fn best(
        &mut self,
        mine: Candidate,
        command: u64,
        flip: u32,
        tie: &[u32],
    ) -> Result<(Candidate, u64), CoreError> {
        let packed = (u64::from(mine.0) << 32) | mine.1 as u64;
        let Some([theirs, their_command]) = self.trade([packed, command])? else {
            return Ok((mine, command));
        };
        let other = (
            (theirs >> 32) as u32,
            (theirs & u64::from(u32::MAX)) as usize,
        );
        let command = if self.me == 0 { command } else { their_command };
        Ok((better(mine, other, flip, tie), command))
    }

    /// The larger of this part's `value` and the other's.
    pub(super) fn max(&mut self, value: u32) -> Result<u32, CoreError> {
        Ok(match self.trade([u64::from(value), 0])? {
            Some([theirs, _]) => value.max(theirs as u32),
            None => value,
        })
    }

    /// Whether the other part (or this one) stopped early.
    pub(super) fn stopped(&self) -> bool {
        self.ex.is_some_and(|ex| ex.stop.0.load(Ordering::Relaxed))
    }

    /// Stops the other part (this one is stopping early).
    pub(super) fn stop(&self) {
        if let Some(ex) = self.ex {
            ex.stop();
        }
    }
}

/// The better of two candidates: the smaller key, equal keys by the smaller `tie ^ flip`.
#[inline(always)]
pub(super) fn better(a: Candidate, b: Candidate, flip: u32, tie: &[u32]) -> Candidate {
    if a.0 != b.0 {
        return if a.0 < b.0 { a } else { b };
    }
    if a.0 == u32::MAX || (tie[a.1] ^ flip) <= (tie[b.1] ^ flip) {
        a
    } else {
        b
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_alternate_and_merge_takes_each_block_from_its_owner() {
        let shape = Shape::new(&[64, 32, 64]).unwrap();
        let split = Split::new(&shape, Some(2), 0);
        assert_eq!(split.parts(), 2);
        let (a, b) = (split.part(0), split.part(1));
        // Row (y, z) = (0, 0) and (1, 1) to part 0; (1, 0) and (0, 1) to part 1.
        assert!(a.owns(0) && a.owns(64 * 33) && b.owns(64) && b.owns(64 * 32));
        let n = shape.cells();
        let mut merged = vec![0u32; n];
        split.merge_into(&mut merged, &vec![1u32; n]);
        for c in (0..n).step_by(7) {
            assert_eq!(merged[c] == 1, b.owns(c), "cell {c}");
        }
        assert_eq!(Split::new(&shape, Some(1), 1000).parts(), 1);
        let small = Shape::new(&[64, 32, 16]).unwrap();
        assert_eq!(Split::new(&small, None, 1000).parts(), 1, "too few cells");
        let big = Shape::new(&[64, 64, 64]).unwrap();
        assert_eq!(
            Split::new(&big, None, 30).parts(),
            1,
            "too little work per update"
        );
        let odd = Shape::new(&[100, 40, 40]).unwrap();
        assert_eq!(
            Split::new(&odd, Some(2), 0).parts(),
            1,
            "rows not whole blocks"
        );
        let odd = Shape::new(&[64, 40, 41]).unwrap();
        assert_eq!(Split::new(&odd, Some(2), 0).parts(), 1, "an odd axis");
    }

    #[test]
    fn trades_pick_the_better_candidate_on_both_sides() {
        let tie: Vec<u32> = (0..8).rev().collect();
        let ex = Exchange::default();
        let (l, r) = std::thread::scope(|s| {
            let h = s.spawn(|| {
                let mut link = Link::new(&ex, 1);
                let first = link.best((5, 1), 0, 0, &tie).unwrap();
                let tied = link.best((3, 2), 0, 0, &tie).unwrap();
                (first, tied, link.max(4).unwrap())
            });
            let mut link = Link::new(&ex, 0);
            let first = link.best((7, 0), 9, 0, &tie).unwrap();
            let tied = link.best((3, 6), 0, 0, &tie).unwrap();
            ((first, tied, link.max(11).unwrap()), h.join().unwrap())
        });
        assert_eq!(l, r);
        assert_eq!(l.0, ((5, 1), 9), "smaller key; the leader's command");
        assert_eq!(
            l.1.0,
            (3, 6),
            "equal keys: smaller tie key (tie[6] = 1 < tie[2] = 5)"
        );
        assert_eq!(l.2, 11);
    }

    #[test]
    fn a_stopped_exchange_fails_the_waiting_part() {
        let ex = Exchange::default();
        std::thread::scope(|s| {
            let h = s.spawn(|| Link::new(&ex, 1).best((1, 1), 0, 0, &[0, 0]));
            std::thread::sleep(std::time::Duration::from_millis(20));
            ex.stop();
            assert!(matches!(h.join().unwrap(), Err(CoreError::Cancelled)));
        });
    }
}
