//! The fast generator: incremental fixed-point energies, a tournament tree per search.
//!
//! Every cell has one 32-bit word, `on << 31 | energy`. The void search reads the words as
//! they are, the cluster search reads their complement ([`super::tree`]), so relaxation keeps
//! one array and two trees, and each phase afterwards takes its own copy. The loops run
//! through [`dispatch`], compiled for AVX-512 or AVX2 where the CPU has them
//! ([`super::simd`]); the ranks are the same on every path.

use std::sync::atomic::{AtomicBool, AtomicU32, AtomicU64, Ordering};
use std::time::Instant;

use super::simd::{Isa, Job, Portable, dispatch};
use super::tree::{Cells, FLAG, MinTree};
use super::window::{Scratch, Window};
use super::words::{Marks, Words};
use super::{initial_cells, relax_limit, tie_keys};
use crate::progress::proceed;
use crate::{
    CoreError, Event, Observer, Phase, RankDomain, Ranks, ResumeState, VacState, VoidAndCluster,
};

/// Ranks between progress reports.
const REPORT_EVERY: usize = 1024;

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
        self.run(None, observer)
    }

    /// Continues the run that sent `state` (same configuration) to the ranks it would have
    /// given; a state from another configuration is refused.
    pub fn resume(&self, state: VacState, observer: &mut dyn Observer) -> Result<Ranks, CoreError> {
        self.run(Some(state), observer)
    }

    fn run(
        &self,
        resume: Option<VacState>,
        observer: &mut dyn Observer,
    ) -> Result<Ranks, CoreError> {
        let start = Instant::now();
        let n = self.shape.cells();
        let total = n as u64;
        let ones = self.initial_ones();
        if let Some(st) = &resume {
            st.check(n, ones, self.kernel.max_energy)?;
        }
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
        let cancel = AtomicBool::new(false);
        let (order, mut ranks) = match resume {
            Some(st) => {
                let mut words = Words::zeroed(n);
                words.all_mut()[..n].copy_from_slice(&st.words);
                let order: Vec<AtomicU32> = st.order.iter().map(|&c| AtomicU32::new(c)).collect();
                let removed = AtomicU64::new(ones as u64);
                let mut ranks = st.ranks;
                dispatch(FillVoids {
                    config: self,
                    win: &win,
                    tie: &tie,
                    words,
                    tree: None,
                    ranks: &mut ranks,
                    from: st.next_rank as usize,
                    second_half: st.second_half,
                    order: &order,
                    observer,
                    cancel: &cancel,
                    removed: &removed,
                })?;
                (order, ranks)
            }
            None => self.run_all(&win, &tie, ones, &cancel, observer)?,
        };
        for (k, c) in order.iter().enumerate() {
            ranks[c.load(Ordering::Relaxed) as usize] = (ones - 1 - k) as u32;
        }
        proceed(observer.event(Event::Progress { done: total, total }))?;
        proceed(observer.event(Event::Finished {
            elapsed: start.elapsed(),
        }))?;
        Ok(Ranks::new(self.shape.clone(), ranks, RankDomain::Global))
    }

    /// Relaxation, then phase 1 on a second thread beside phases 2 and 3: the removal order
    /// and the ranks of phases 2 and 3.
    fn run_all(
        &self,
        win: &Window,
        tie: &[u32],
        ones: usize,
        cancel: &AtomicBool,
        observer: &mut dyn Observer,
    ) -> Result<(Vec<AtomicU32>, Vec<u32>), CoreError> {
        let n = tie.len();
        let (words, voids, clusters) = dispatch(Relaxation {
            config: self,
            win,
            tie,
            ones,
            observer: &mut *observer,
        })?;
        let mut ranks = vec![u32::MAX; n];
        let removed = AtomicU64::new(0);
        let order: Vec<AtomicU32> = (0..ones).map(|_| AtomicU32::new(0)).collect();
        let cluster_words = words.copy();
        let complete = std::thread::scope(|s| {
            let phase1 = s.spawn(|| {
                dispatch(RemoveClusters {
                    win,
                    tie,
                    words: cluster_words,
                    tree: clusters,
                    order: &order,
                    cancel,
                    removed: &removed,
                })
            });
            let r = dispatch(FillVoids {
                config: self,
                win,
                tie,
                words,
                tree: Some(voids),
                ranks: &mut ranks,
                from: ones,
                second_half: false,
                order: &order,
                observer,
                cancel,
                removed: &removed,
            });
            if r.is_err() {
                cancel.store(true, Ordering::Relaxed);
            }
            let complete = phase1.join().expect("phase 1 thread panicked");
            r.map(|()| complete)
        })?;
        if !complete {
            return Err(CoreError::Cancelled);
        }
        Ok((order, ranks))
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

    /// Phases 2 and 3 on the calling thread, from rank `from` on; sends its state when the
    /// observer wants it and phase 1 (`order`) is complete.
    #[inline(always)]
    fn fill_voids<I: Isa>(
        &self,
        mut search: Search<'_, I, false>,
        ranks: &mut [u32],
        from: usize,
        mut second_half: bool,
        phase1: Phase1<'_>,
        observer: &mut dyn Observer,
    ) -> Result<(), CoreError> {
        let n = ranks.len();
        let total = n as u64;
        let half = n / 2;
        let ones = phase1.order.len();
        let non_toroidal = self.shape.toroidal().iter().any(|t| !t);
        proceed(observer.event(Event::Phase(Phase::FillVoids)))?;
        if second_half {
            proceed(observer.event(Event::Phase(Phase::SecondHalf)))?;
        }
        for rank in from..n {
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
                if phase1.cancel.load(Ordering::Relaxed) {
                    return Err(CoreError::Cancelled);
                }
                let removed = phase1.removed.load(Ordering::Acquire);
                let done = (rank - ones) as u64 + removed;
                proceed(observer.event(Event::Progress { done, total }))?;
                if observer.wants_snapshot() {
                    proceed(observer.event(Event::Snapshot { ranks }))?;
                }
                // Phase 1 (a tenth of the ranks, on its own thread) finishes early; until it
                // has, a state is not sent (waiting for it would lose the overlap).
                if removed == ones as u64 && observer.wants_state() {
                    let state = VacState {
                        order: phase1
                            .order
                            .iter()
                            .map(|c| c.load(Ordering::Relaxed))
                            .collect(),
                        words: search.words.all()[..n].to_vec(),
                        ranks: ranks.to_vec(),
                        next_rank: rank as u64,
                        second_half,
                    };
                    proceed(observer.event(Event::State(ResumeState::VoidAndCluster(state))))?;
                }
            }
            let v = search.best().expect("a candidate remains while ranks do");
            ranks[v] = rank as u32;
            search.take(v);
        }
        Ok(())
    }
}

/// Phase 1's shared progress: the removal order (written by phase 1), how much of it is
/// written (published with release ordering), and the cancel flag.
#[derive(Clone, Copy)]
struct Phase1<'a> {
    order: &'a [AtomicU32],
    removed: &'a AtomicU64,
    cancel: &'a AtomicBool,
}

/// Phase 1: writes the removal order of the initial pattern's cells; false if cancelled.
#[inline(always)]
fn remove_clusters<I: Isa>(mut search: Search<'_, I, true>, phase1: Phase1<'_>) -> bool {
    let ones = phase1.order.len();
    for k in 0..ones {
        if k % REPORT_EVERY == 0 {
            if phase1.cancel.load(Ordering::Relaxed) {
                return false;
            }
            phase1.removed.store(k as u64, Ordering::Release);
        }
        let c = search.best().expect("a candidate remains while ranks do");
        phase1.order[k].store(c as u32, Ordering::Relaxed);
        search.take(c);
    }
    phase1.removed.store(ones as u64, Ordering::Release);
    true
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

/// [`VoidAndCluster::fill_voids`] as a [`Job`]; without a tree, one is built (resuming).
struct FillVoids<'s> {
    config: &'s VoidAndCluster,
    win: &'s Window,
    tie: &'s [u32],
    words: Words,
    tree: Option<MinTree>,
    ranks: &'s mut [u32],
    from: usize,
    second_half: bool,
    order: &'s [AtomicU32],
    observer: &'s mut dyn Observer,
    cancel: &'s AtomicBool,
    removed: &'s AtomicU64,
}

impl Job for FillVoids<'_> {
    type Out = Result<(), CoreError>;
    #[inline(always)]
    fn run<I: Isa>(self, isa: I) -> Self::Out {
        let tree = self.tree.unwrap_or_else(|| {
            let at = Cells {
                words: self.words.all(),
                tie: self.tie,
            };
            MinTree::build(isa, self.words.cells, 0, at)
        });
        let phase1 = Phase1 {
            order: self.order,
            removed: self.removed,
            cancel: self.cancel,
        };
        self.config.fill_voids(
            Search::new(isa, self.win, self.tie, self.words, tree),
            self.ranks,
            self.from,
            self.second_half,
            phase1,
            self.observer,
        )
    }
}

/// [`remove_clusters`] as a [`Job`].
struct RemoveClusters<'s> {
    win: &'s Window,
    tie: &'s [u32],
    words: Words,
    tree: MinTree,
    order: &'s [AtomicU32],
    cancel: &'s AtomicBool,
    removed: &'s AtomicU64,
}

impl Job for RemoveClusters<'_> {
    type Out = bool;
    #[inline(always)]
    fn run<I: Isa>(self, isa: I) -> Self::Out {
        let search = Search::new(isa, self.win, self.tie, self.words, self.tree);
        let phase1 = Phase1 {
            order: self.order,
            removed: self.removed,
            cancel: self.cancel,
        };
        remove_clusters(search, phase1)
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
