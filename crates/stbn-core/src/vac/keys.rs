//! What every void-and-cluster search starts from and orders by: the tie-breaking keys,
//! the initial pattern, the set of cells taken, and the keys of the void and cluster heaps.

use std::sync::atomic::{AtomicBool, Ordering};

use crate::rng::{permutation, permutation_until};

/// Stream of the tie-break permutation.
const TIE_STREAM: u64 = 1;
/// Stream of the initial-pattern permutation.
const PATTERN_STREAM: u64 = 2;

/// The seeded tie-break key of every cell: a permutation of `0..n`.
pub(crate) fn tie_keys(n: usize, seed: u64) -> Vec<u32> {
    permutation(n, seed, TIE_STREAM)
}

/// The cells on in the initial pattern (before relaxation).
pub(crate) fn initial_cells(n: usize, ones: usize, seed: u64) -> Vec<u32> {
    let mut p = permutation(n, seed, PATTERN_STREAM);
    p.truncate(ones);
    p
}

/// From this many cells, the tie keys and the initial pattern are drawn on two threads.
const TWO_THREAD_SEEDS: usize = 1 << 16;

/// The tie keys and, if `pattern`, the initial pattern's cells in index order (in which
/// their kernels are added with the fewest cache misses; the order changes no energy):
/// on two threads for large shapes. `stop` is asked now and then (on this thread) whether
/// to give up; `None` if it said so.
pub(crate) fn tie_and_pattern(
    n: usize,
    ones: usize,
    seed: u64,
    pattern: bool,
    stop: &mut dyn FnMut() -> bool,
) -> Option<(Vec<u32>, Vec<u32>)> {
    let stopped = AtomicBool::new(false);
    let cells = || {
        if !pattern {
            return Some(Vec::new());
        }
        let mut p = permutation_until(n, seed, PATTERN_STREAM, &mut || {
            stopped.load(Ordering::Relaxed)
        })?;
        p.truncate(ones);
        let mut on = vec![false; n];
        for c in p {
            on[c as usize] = true;
        }
        Some((0..n as u32).filter(|&c| on[c as usize]).collect())
    };
    let mut tie = || {
        let t = permutation_until(n, seed, TIE_STREAM, stop);
        if t.is_none() {
            stopped.store(true, Ordering::Relaxed);
        }
        t
    };
    if n < TWO_THREAD_SEEDS {
        return Some((tie()?, cells()?));
    }
    std::thread::scope(|s| {
        let p = s.spawn(cells);
        let tie = tie();
        let cells = p.join().expect("the pattern's thread panicked");
        Some((tie?, cells?))
    })
}

/// Cells given ranks `first..`, in rank order, not yet written into the ranks: appending
/// them is cheaper than a scattered write into the ranks on every step's critical path.
pub(crate) struct Taken {
    first: usize,
    cells: Vec<u32>,
}

impl Taken {
    /// None taken yet; the next is given rank `first`.
    pub(crate) fn new(first: usize) -> Self {
        Self {
            first,
            cells: Vec::with_capacity(1024),
        }
    }

    /// `cell` gets the next rank.
    #[inline(always)]
    pub(crate) fn push(&mut self, cell: usize) {
        self.cells.push(cell as u32);
    }

    /// Writes the ranks of the cells taken since the last flush.
    pub(crate) fn flush(&mut self, ranks: &mut [u32]) {
        for (k, &c) in self.cells.iter().enumerate() {
            ranks[c as usize] = (self.first + k) as u32;
        }
        self.first += self.cells.len();
        self.cells.clear();
    }
}

/// Most relaxation moves before giving up on a fixed point (it is reached long before).
pub(crate) fn relax_limit(n: usize) -> usize {
    4 * n + 16
}

/// Key of a candidate void: smaller is a larger void.
#[inline(always)]
pub(crate) fn void_key(energy: u32, tie: u32) -> u64 {
    ((energy as u64) << 32) | tie as u64
}

/// Key of a candidate cluster: smaller is a tighter cluster.
#[inline(always)]
pub(crate) fn cluster_key(energy: u32, tie: u32) -> u64 {
    !void_key(energy, tie)
}
