//! The fast generator: incremental fixed-point energies, a tournament tree per search.
//!
//! Every cell has one 32-bit word, `on << 31 | energy`. The void search reads the words as
//! they are, the cluster search reads their complement ([`super::tree`]), so relaxation keeps
//! one array and two trees, and each phase afterwards takes its own copy. The loops run
//! through [`dispatch`], compiled for AVX-512 or AVX2 where the CPU has them
//! ([`super::simd`]); the ranks are the same on every path.

use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::time::Instant;

use super::simd::{Isa, Job, Portable, dispatch};
use super::tree::{Cells, FLAG, LEAF, MinTree};
use super::window::{SLACK, Scratch, Window};
use super::{initial_cells, relax_limit, tie_keys};
use crate::progress::proceed;
use crate::{CoreError, Event, Observer, Phase, RankDomain, Ranks, VoidAndCluster};

/// Ranks between progress reports.
const REPORT_EVERY: usize = 1024;

/// Cell words, starting on a cache line (so a leaf block covers whole lines), followed by
/// [`SLACK`] spare zero words for the window's padded rows.
struct Words {
    buf: Vec<u32>,
    off: usize,
    cells: usize,
}

impl Words {
    fn zeroed(cells: usize) -> Self {
        let buf = vec![0u32; cells + SLACK + 16];
        let misalign = buf.as_ptr() as usize % 64;
        let off = ((64 - misalign) % 64) / 4;
        Self { buf, off, cells }
    }

    fn copy(&self) -> Self {
        let mut w = Self::zeroed(self.cells);
        w.all_mut().copy_from_slice(self.all());
        w
    }

    /// The cells and the spare words.
    #[inline(always)]
    fn all(&self) -> &[u32] {
        &self.buf[self.off..self.off + self.cells + SLACK]
    }

    #[inline(always)]
    fn all_mut(&mut self) -> &mut [u32] {
        &mut self.buf[self.off..self.off + self.cells + SLACK]
    }
}

/// The blocks a window update touched (`touched`) and those among them whose tree winner
/// changed energy (`dirty`). A block may be listed twice; repairing it again is a no-op.
struct Marks {
    touched: Vec<u32>,
    dirty: Vec<u32>,
}

impl Marks {
    fn new() -> Self {
        Self {
            touched: Vec::with_capacity(256),
            dirty: Vec::with_capacity(256),
        }
    }

    /// Marks every block of the run `s..e` as touched, and as dirty if `grow`'s winner of
    /// the block lies in the run.
    #[inline(always)]
    fn run<const TOUCHED: bool>(&mut self, grow: &MinTree, s: usize, e: usize) {
        for b in s / LEAF..=(e - 1) / LEAF {
            if TOUCHED {
                self.touched.push(b as u32);
            }
            let a = grow.block_arg(b);
            if a >= s && a < e {
                self.dirty.push(b as u32);
            }
        }
    }

    #[inline(always)]
    fn clear(&mut self) {
        self.touched.clear();
        self.dirty.clear();
    }
}

/// Relaxation: one array of words, both trees, cells moving both ways.
struct Relax<'a, I> {
    isa: I,
    win: &'a Window,
    tie: &'a [u32],
    words: Words,
    voids: MinTree,
    clusters: MinTree,
    scratch: Scratch,
    marks: Marks,
}

impl<'a, I: Isa> Relax<'a, I> {
    #[inline(always)]
    fn new(isa: I, win: &'a Window, tie: &'a [u32], words: Words) -> Self {
        let at = Cells {
            words: words.all(),
            tie,
        };
        let n = words.cells;
        Self {
            isa,
            win,
            tie,
            voids: MinTree::build(isa, n, 0, at),
            clusters: MinTree::build(isa, n, u32::MAX, at),
            words,
            scratch: win.scratch(),
            marks: Marks::new(),
        }
    }

    /// Turns `cell` on (`ON`) or off and repairs both trees: turning on only raises void
    /// keys and lowers cluster keys, turning off the reverse.
    #[inline(always)]
    fn toggle<const ON: bool>(&mut self, cell: usize) {
        let words = self.words.all_mut();
        if ON {
            words[cell] |= FLAG;
        } else {
            words[cell] &= !FLAG;
        }
        let (grow, shrink) = if ON {
            (&mut self.voids, &mut self.clusters)
        } else {
            (&mut self.clusters, &mut self.voids)
        };
        let marks = &mut self.marks;
        marks.clear();
        let grow_ref = &*grow;
        self.win
            .apply::<ON>(self.isa, words, cell, &mut self.scratch, |s, e| {
                marks.run::<true>(grow_ref, s, e)
            });
        let at = Cells {
            words,
            tie: self.tie,
        };
        for &b in &marks.dirty {
            grow.refresh_grown(self.isa, b as usize, at);
        }
        for &b in &marks.touched {
            shrink.refresh_shrunk(self.isa, b as usize, at);
        }
    }
}

/// One monotone search of phases 1–3 on its own copy of the words: the void search
/// (`CLUSTER = false`) turns the largest void on, the cluster search turns the tightest
/// cluster off. Either way the search's keys only grow, so the tree repairs only blocks
/// whose winner was touched.
struct Search<'a, I, const CLUSTER: bool> {
    isa: I,
    win: &'a Window,
    tie: &'a [u32],
    words: Words,
    tree: MinTree,
    scratch: Scratch,
    marks: Marks,
}

impl<'a, I: Isa, const CLUSTER: bool> Search<'a, I, CLUSTER> {
    #[inline(always)]
    fn new(isa: I, win: &'a Window, tie: &'a [u32], words: Words, tree: MinTree) -> Self {
        Self {
            isa,
            win,
            tie,
            words,
            tree,
            scratch: win.scratch(),
            marks: Marks::new(),
        }
    }

    /// The best candidate, if any.
    #[inline(always)]
    fn best(&self) -> Option<usize> {
        let (key, v) = self.tree.root();
        (key != u32::MAX).then_some(v)
    }

    /// Turns `cell` on (void search) or off (cluster search) and repairs the tree.
    #[inline(always)]
    fn take(&mut self, cell: usize) {
        let words = self.words.all_mut();
        let marks = &mut self.marks;
        marks.clear();
        let tree = &self.tree;
        let mark = |s: usize, e: usize| marks.run::<false>(tree, s, e);
        if CLUSTER {
            words[cell] &= !FLAG;
            self.win
                .apply::<false>(self.isa, words, cell, &mut self.scratch, mark);
        } else {
            words[cell] |= FLAG;
            self.win
                .apply::<true>(self.isa, words, cell, &mut self.scratch, mark);
        }
        let at = Cells {
            words,
            tie: self.tie,
        };
        for &b in &self.marks.dirty {
            self.tree.refresh_grown(self.isa, b as usize, at);
        }
    }

    /// Adds `offset[i]` to the energy of every cell, then rebuilds the tree.
    fn shift(&mut self, offset: &[u32]) {
        let n = self.words.cells;
        for (w, &o) in self.words.all_mut()[..n].iter_mut().zip(offset) {
            *w += o;
        }
        let flip = if CLUSTER { u32::MAX } else { 0 };
        self.tree = MinTree::build(
            self.isa,
            n,
            flip,
            Cells {
                words: self.words.all(),
                tie: self.tie,
            },
        );
    }
}

impl VoidAndCluster {
    /// Ranks every cell. Deterministic: the same configuration and seed give the same ranks
    /// on every machine (phases 1 and 2 run on two threads, on separate copies).
    pub fn generate(&self, observer: &mut dyn Observer) -> Result<Ranks, CoreError> {
        let start = Instant::now();
        let n = self.shape.cells();
        let total = n as u64;
        proceed(observer.event(Event::Started { total }))?;
        proceed(observer.event(Event::Phase(Phase::InitialPattern)))?;
        if n == 1 {
            proceed(observer.event(Event::Finished {
                elapsed: start.elapsed(),
            }))?;
            return Ok(Ranks::new(self.shape.clone(), vec![0], RankDomain::Global));
        }
        let win = Window::new(&self.shape, &self.kernel);
        let tie = tie_keys(n, self.seed);
        let ones = self.initial_ones();
        let relax = dispatch(Relaxation {
            config: self,
            win: &win,
            tie: &tie,
            ones,
            observer: &mut *observer,
        })?;

        let mut ranks = vec![u32::MAX; n];
        let cancel = AtomicBool::new(false);
        let removed = AtomicU64::new(0);
        let (words, voids, clusters) = relax;
        let cluster_words = words.copy();
        let result = std::thread::scope(|s| {
            let phase1 = s.spawn(|| {
                dispatch(RemoveClusters {
                    win: &win,
                    tie: &tie,
                    words: cluster_words,
                    tree: clusters,
                    ones,
                    cancel: &cancel,
                    removed: &removed,
                })
            });
            let r = dispatch(FillVoids {
                config: self,
                win: &win,
                tie: &tie,
                words,
                tree: voids,
                ranks: &mut ranks,
                ones,
                observer,
                cancel: &cancel,
                removed: &removed,
            });
            if r.is_err() {
                cancel.store(true, Ordering::Relaxed);
            }
            let order = phase1.join().expect("phase 1 thread panicked");
            r.map(|()| order)
        })?;
        let order = result.ok_or(CoreError::Cancelled)?;
        for (k, &c) in order.iter().enumerate() {
            ranks[c as usize] = (ones - 1 - k) as u32;
        }
        proceed(observer.event(Event::Progress { done: total, total }))?;
        proceed(observer.event(Event::Finished {
            elapsed: start.elapsed(),
        }))?;
        Ok(Ranks::new(self.shape.clone(), ranks, RankDomain::Global))
    }

    /// The initial pattern, relaxed by moving the tightest cluster to the largest void until
    /// the move would undo itself.
    #[inline(always)]
    fn relax<I: Isa>(
        &self,
        isa: I,
        win: &Window,
        tie: &[u32],
        ones: usize,
        observer: &mut dyn Observer,
    ) -> Result<(Words, MinTree, MinTree), CoreError> {
        let n = tie.len();
        let total = n as u64;
        let mut words = Words::zeroed(n);
        let mut scratch = win.scratch();
        for c in initial_cells(n, ones, self.seed) {
            let all = words.all_mut();
            all[c as usize] |= FLAG;
            win.apply::<true>(isa, all, c as usize, &mut scratch, |_, _| {});
        }
        let mut st = Relax::new(isa, win, tie, words);
        for step in 0..relax_limit(n) {
            if step % REPORT_EVERY == REPORT_EVERY - 1 {
                proceed(observer.event(Event::Progress { done: 0, total }))?;
            }
            let (_, c) = st.clusters.root();
            st.toggle::<false>(c);
            let (_, v) = st.voids.root();
            if v == c {
                st.toggle::<true>(c);
                break;
            }
            st.toggle::<true>(v);
        }
        Ok((st.words, st.voids, st.clusters))
    }

    /// Phases 2 and 3 on the calling thread.
    #[inline(always)]
    fn fill_voids<I: Isa>(
        &self,
        mut search: Search<'_, I, false>,
        ranks: &mut [u32],
        ones: usize,
        observer: &mut dyn Observer,
        cancel: &AtomicBool,
        removed: &AtomicU64,
    ) -> Result<(), CoreError> {
        let n = ranks.len();
        let total = n as u64;
        let half = n / 2;
        let non_toroidal = self.shape.toroidal().iter().any(|t| !t);
        proceed(observer.event(Event::Phase(Phase::FillVoids)))?;
        let mut second_half = false;
        for rank in ones..n {
            if !second_half && rank >= half {
                second_half = true;
                proceed(observer.event(Event::Phase(Phase::SecondHalf)))?;
                if non_toroidal {
                    // The tightest cluster of off cells maximizes Total − F: shift every energy
                    // by (max Total − Total) so the same min-search finds it.
                    let totals = incremental_energy_all(search.win, n);
                    let tmax = totals.iter().copied().max().unwrap_or(0);
                    let offset: Vec<u32> = totals.iter().map(|&t| tmax - t).collect();
                    search.shift(&offset);
                }
            }
            if rank % REPORT_EVERY == 0 {
                if cancel.load(Ordering::Relaxed) {
                    return Err(CoreError::Cancelled);
                }
                let done = (rank - ones) as u64 + removed.load(Ordering::Relaxed);
                proceed(observer.event(Event::Progress { done, total }))?;
                if observer.wants_snapshot() {
                    proceed(observer.event(Event::Snapshot { ranks }))?;
                }
            }
            let v = search.best().expect("a candidate remains while ranks do");
            ranks[v] = rank as u32;
            search.take(v);
        }
        Ok(())
    }
}

/// Phase 1: removal order of the initial pattern's cells, or `None` if cancelled.
#[inline(always)]
fn remove_clusters<I: Isa>(
    mut search: Search<'_, I, true>,
    ones: usize,
    cancel: &AtomicBool,
    removed: &AtomicU64,
) -> Option<Vec<u32>> {
    let mut order = Vec::with_capacity(ones);
    for k in 0..ones {
        if k % REPORT_EVERY == 0 {
            if cancel.load(Ordering::Relaxed) {
                return None;
            }
            removed.store(k as u64, Ordering::Relaxed);
        }
        let c = search.best().expect("a candidate remains while ranks do");
        order.push(c as u32);
        search.take(c);
    }
    removed.store(ones as u64, Ordering::Relaxed);
    Some(order)
}

/// [`VoidAndCluster::relax`] as a [`Job`].
struct Relaxation<'s> {
    config: &'s VoidAndCluster,
    win: &'s Window,
    tie: &'s [u32],
    ones: usize,
    observer: &'s mut dyn Observer,
}

impl Job for Relaxation<'_> {
    type Out = Result<(Words, MinTree, MinTree), CoreError>;
    #[inline(always)]
    fn run<I: Isa>(self, isa: I) -> Self::Out {
        self.config
            .relax(isa, self.win, self.tie, self.ones, self.observer)
    }
}

/// [`VoidAndCluster::fill_voids`] as a [`Job`].
struct FillVoids<'s> {
    config: &'s VoidAndCluster,
    win: &'s Window,
    tie: &'s [u32],
    words: Words,
    tree: MinTree,
    ranks: &'s mut [u32],
    ones: usize,
    observer: &'s mut dyn Observer,
    cancel: &'s AtomicBool,
    removed: &'s AtomicU64,
}

impl Job for FillVoids<'_> {
    type Out = Result<(), CoreError>;
    #[inline(always)]
    fn run<I: Isa>(self, isa: I) -> Self::Out {
        self.config.fill_voids(
            Search::new(isa, self.win, self.tie, self.words, self.tree),
            self.ranks,
            self.ones,
            self.observer,
            self.cancel,
            self.removed,
        )
    }
}

/// [`remove_clusters`] as a [`Job`].
struct RemoveClusters<'s> {
    win: &'s Window,
    tie: &'s [u32],
    words: Words,
    tree: MinTree,
    ones: usize,
    cancel: &'s AtomicBool,
    removed: &'s AtomicU64,
}

impl Job for RemoveClusters<'_> {
    type Out = Option<Vec<u32>>;
    #[inline(always)]
    fn run<I: Isa>(self, isa: I) -> Self::Out {
        let search = Search::new(isa, self.win, self.tie, self.words, self.tree);
        remove_clusters(search, self.ones, self.cancel, self.removed)
    }
}

/// Energy of every cell with every cell on (the total phase 3 needs on non-toroidal axes).
fn incremental_energy_all(win: &Window, n: usize) -> Vec<u32> {
    let mut f = Words::zeroed(n);
    let mut scratch = win.scratch();
    for q in 0..n {
        win.apply::<true>(Portable, f.all_mut(), q, &mut scratch, |_, _| {});
    }
    f.all()[..n].to_vec()
}

/// Energies after turning on `cells` one at a time through the incremental window update
/// (for drift checks against [`super::reference::energy_field`]).
pub fn incremental_energy(config: &VoidAndCluster, cells: &[usize]) -> Vec<u32> {
    let win = Window::new(&config.shape, &config.kernel);
    let n = config.shape.cells();
    let mut f = Words::zeroed(n);
    let mut scratch = win.scratch();
    for &c in cells {
        win.apply::<true>(Portable, f.all_mut(), c, &mut scratch, |_, _| {});
    }
    f.all()[..n].to_vec()
}

#[cfg(test)]
mod tests {
    use std::sync::atomic::Ordering;

    use crate::vac::simd::FORCE_PORTABLE;
    use crate::{AxisGroups, Silent, VoidAndClusterBuilder};

    /// The vector loops and the portable ones rank every cell the same. (Other tests that
    /// run meanwhile may take the portable path too; their results are the same either way.)
    #[test]
    fn portable_and_vector_loops_agree() {
        for (dims, groups) in [
            (&[37usize, 29][..], "2D"),
            (&[24, 20, 9][..], "2Dx1D"),
            (&[12, 10, 4, 3][..], "2Dx2D"),
        ] {
            let cfg = VoidAndClusterBuilder::new(dims)
                .groups(AxisGroups::parse(groups).unwrap())
                .seed(9)
                .build()
                .unwrap();
            let fast = cfg.generate(&mut Silent).unwrap();
            FORCE_PORTABLE.store(true, Ordering::Relaxed);
            let portable = cfg.generate(&mut Silent);
            FORCE_PORTABLE.store(false, Ordering::Relaxed);
            assert_eq!(
                fast.as_slice(),
                portable.unwrap().as_slice(),
                "{groups} {dims:?}"
            );
        }
    }
}
