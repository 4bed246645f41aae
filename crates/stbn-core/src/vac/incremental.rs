//! The incremental generator: fixed-point energies updated in place, a tournament tree per search.
//! Phase 1 runs on a second thread beside phases 2 and 3; a search whose updates are wide
//! enough is split between two threads ([`super::split`]) once phase 1 has ended, since
//! until then each core has a phase of its own.
//!
//! Every cell has one 32-bit word, `on << 31 | energy`. The void search reads the words as
//! they are, the cluster search reads their complement ([`super::tree`]), so relaxation keeps
//! one array and two trees, and each phase afterwards takes its own copy. The loops run
//! through [`dispatch`], compiled for AVX-512 or AVX2 where the CPU has them
//! ([`super::simd`]); the ranks are the same on every path.

use std::sync::atomic::Ordering;
use std::time::Instant;

use super::parts::Split;
use super::relabel::{Outward, Relabel};
use super::search::Search;
use super::shared::{ANSWER_EVERY, Phase1};
use super::simd::{Isa, Job, Portable, dispatch};
use super::tree::MinTree;
use super::tree::Part;
use super::window::Window;
use super::words::Words;
use super::{Taken, split, tie_and_pattern};
use crate::progress::proceed;
use crate::{
    CoreError, Event, Flow, Observer, Phase, RankDomain, Ranks, ResumeState, VacState,
    VoidAndCluster,
};

/// Ranks between progress reports.
const REPORT_EVERY: usize = 1024;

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

    /// Runs in the layout [`Relabel::choose`] picks, giving the ranks in the shape's order.
    fn run(
        &self,
        resume: Option<VacState>,
        observer: &mut dyn Observer,
    ) -> Result<Ranks, CoreError> {
        let Some((relabel, inner)) = Relabel::choose(self) else {
            return self.run_in(resume, None, observer);
        };
        let resume = match resume {
            Some(st) => {
                st.check(
                    self.shape.cells(),
                    self.initial_ones(),
                    self.kernel.max_energy,
                )?;
                Some(relabel.state_to_inner(st))
            }
            None => None,
        };
        let mut outward = Outward {
            relabel: &relabel,
            observer,
        };
        let ranks = inner.run_in(resume, Some(&relabel), &mut outward)?;
        let ranks = relabel.to_outer(ranks.as_slice());
        Ok(Ranks::new(self.shape.clone(), ranks, RankDomain::Global))
    }

    /// Runs in this configuration's own layout; `relabel` carries the tie keys and the
    /// initial pattern, drawn for the shape's order, into it.
    fn run_in(
        &self,
        resume: Option<VacState>,
        relabel: Option<&Relabel>,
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
        // The keys of millions of cells take a while: the observer may cancel meanwhile.
        let keys = tie_and_pattern(n, ones, self.seed, resume.is_none(), &mut || {
            observer.event(Event::Progress { done: 0, total }) == Flow::Cancel
        });
        let Some((tie, pattern)) = keys else {
            return Err(CoreError::Cancelled);
        };
        let (tie, pattern) = match relabel {
            Some(r) => {
                let mut cells = r.cells_to_inner(&pattern);
                cells.sort_unstable();
                (r.to_inner(&tie), cells)
            }
            None => (tie, pattern),
        };
        let split = Split::new(&self.shape, self.threads, win.rows());
        let (order, ranks) = if split.parts() == 2 {
            let mut resume = resume;
            let mut handed_over = false;
            let mut words = None;
            if resume.is_none() {
                // Phase 1 on the second core beside phase 2 on one thread, then the split.
                let (phase1, ranks, hand) = self.run_all(&win, &tie, pattern, true, observer)?;
                let order = phase1.snapshot().0;
                let Some(h) = hand else {
                    return self.finish(start, order, ranks, observer);
                };
                handed_over = true;
                resume = Some(VacState {
                    order,
                    phase1: Vec::new(),
                    words: Vec::new(),
                    ranks,
                    next_rank: h.rank as u64,
                    second_half: h.second_half,
                });
                words = Some(h.words);
            }
            let (order, ranks) = match &mut resume {
                Some(st) => (std::mem::take(&mut st.order), std::mem::take(&mut st.ranks)),
                None => (Vec::new(), vec![u32::MAX; n]),
            };
            let shared = split::Shared {
                config: self,
                win: &win,
                tie: &tie,
                pattern: &[],
                split: &split,
                ones,
                resume: resume.as_ref(),
                removed: order.len(),
                handed_over,
            };
            split::run(&shared, observer, order, ranks, words)?
        } else {
            let (phase1, ranks) = match resume {
                Some(st) => {
                    let shared = Phase1::new(ones, &st.order);
                    let words = Words::from_cells(&st.words);
                    let p1 = (!st.phase1.is_empty())
                        .then(|| (Words::from_cells(&st.phase1), None, st.order.len()));
                    let mut ranks = st.ranks;
                    let p2 = (words, None, st.next_rank as usize, st.second_half);
                    self.run_phases(&win, &tie, p1, p2, &mut ranks, &shared, false, observer)?;
                    (shared, ranks)
                }
                None => {
                    let (phase1, ranks, _) = self.run_all(&win, &tie, pattern, false, observer)?;
                    (phase1, ranks)
                }
            };
            (phase1.snapshot().0, ranks)
        };
        self.finish(start, order, ranks, observer)
    }

    /// Writes phase 1's ranks from its removal `order` and reports the end.
    fn finish(
        &self,
        start: Instant,
        order: Vec<u32>,
        mut ranks: Vec<u32>,
        observer: &mut dyn Observer,
    ) -> Result<Ranks, CoreError> {
        let ones = order.len();
        let total = ranks.len() as u64;
        for (k, &c) in order.iter().enumerate() {
            ranks[c as usize] = (ones - 1 - k) as u32;
        }
        proceed(observer.event(Event::Progress { done: total, total }))?;
        proceed(observer.event(Event::Finished {
            elapsed: start.elapsed(),
        }))?;
        Ok(Ranks::new(self.shape.clone(), ranks, RankDomain::Global))
    }

    /// Relaxation, then phases 1 to 3: the removal order and the ranks of phases 2 and 3.
    /// The relaxation (a core would otherwise wait on it) is split between two threads
    /// where the shape allows, whatever the width of its updates ([`split::relax`]). With
    /// `hand_over`, phase 2 stops once phase 1 has ended, for a split search to go on from
    /// where it stopped.
    fn run_all(
        &self,
        win: &Window,
        tie: &[u32],
        pattern: Vec<u32>,
        hand_over: bool,
        observer: &mut dyn Observer,
    ) -> Result<(Phase1, Vec<u32>, Option<Handover>), CoreError> {
        let n = tie.len();
        let ones = pattern.len();
        let relax_split = Split::new(&self.shape, self.threads, usize::MAX);
        let shared = split::Shared {
            config: self,
            win,
            tie,
            pattern: &pattern,
            split: &relax_split,
            ones,
            resume: None,
            removed: 0,
            handed_over: false,
        };
        let (words, voids, clusters) = split::relax(&shared, observer)?;
        // Its cells are in the words now; the phases never read it.
        drop(pattern);
        let mut ranks = vec![u32::MAX; n];
        let shared = Phase1::new(ones, &[]);
        let p1 = Some((words.copy(), clusters, 0));
        let p2 = (words, voids, ones, false);
        let hand = self.run_phases(win, tie, p1, p2, &mut ranks, &shared, hand_over, observer)?;
        Ok((shared, ranks, hand))
    }

    /// Phase 1 (if it has cells left: its words, tree and removals done) on a second thread
    /// beside phases 2 and 3 (words, tree, next rank, whether phase 3's shift is applied) on
    /// this one; a missing tree is built from the words. With `hand_over`, phases 2 and 3
    /// stop at the first report point after phase 1 has ended and return where they are.
    #[allow(clippy::too_many_arguments, clippy::type_complexity)]
    fn run_phases(
        &self,
        win: &Window,
        tie: &[u32],
        p1: Option<(Words, Option<MinTree>, usize)>,
        p2: (Words, Option<MinTree>, usize, bool),
        ranks: &mut [u32],
        shared: &Phase1,
        hand_over: bool,
        observer: &mut dyn Observer,
    ) -> Result<Option<Handover>, CoreError> {
        let (words, tree, from, second_half) = p2;
        let (complete, hand) = std::thread::scope(|s| {
            let phase1 = p1.map(|(w, t, done)| {
                s.spawn(move || {
                    dispatch(RemoveClusters {
                        win,
                        tie,
                        words: w,
                        tree: t,
                        from: done,
                        shared,
                    })
                })
            });
            let r = dispatch(FillVoids {
                config: self,
                win,
                tie,
                words,
                tree,
                ranks,
                from,
                second_half,
                shared,
                hand_over,
                observer,
            });
            if r.is_err() {
                shared.cancel.store(true, Ordering::Relaxed);
            }
            let complete = phase1.is_none_or(|p| p.join().expect("phase 1 thread panicked"));
            r.map(|hand| (complete, hand))
        })?;
        if !complete {
            return Err(CoreError::Cancelled);
        }
        Ok(hand)
    }

    /// Phases 2 and 3 on the calling thread, from rank `from` on; sends its state when the
    /// observer wants it. With `hand_over`, stops at the first report point after phase 1
    /// has ended and returns its words and rank.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn fill_voids<I: Isa>(
        &self,
        mut search: Search<'_, I, false>,
        ranks: &mut [u32],
        from: usize,
        mut second_half: bool,
        phase1: &Phase1,
        hand_over: bool,
        observer: &mut dyn Observer,
    ) -> Result<Option<Handover>, CoreError> {
        let n = ranks.len();
        let total = n as u64;
        let half = n / 2;
        let ones = phase1.ones();
        let non_toroidal = self.shape.toroidal().iter().any(|t| !t);
        proceed(observer.event(Event::Phase(Phase::FillVoids)))?;
        if second_half {
            proceed(observer.event(Event::Phase(Phase::SecondHalf)))?;
        }
        let mut taken = Taken::new(from);
        for rank in from..n {
            if !second_half && rank >= half {
                second_half = true;
                proceed(observer.event(Event::Phase(Phase::SecondHalf)))?;
                if non_toroidal {
                    // The tightest cluster of off cells maximizes Total − F: shift every energy
                    // by (max Total − Total) so the same min-search finds it.
                    let totals = split::energy_all(Portable, search.win, Part::WHOLE, n);
                    let tmax = totals.iter().copied().max().unwrap_or(0);
                    let offset: Vec<u32> = totals.iter().map(|&t| tmax - t).collect();
                    search.shift(&offset);
                }
            }
            if rank % REPORT_EVERY == 0 {
                taken.flush(ranks);
                if phase1.cancel.load(Ordering::Relaxed) {
                    return Err(CoreError::Cancelled);
                }
                if hand_over && phase1.complete() {
                    return Ok(Some(Handover {
                        words: search.words,
                        rank,
                        second_half,
                    }));
                }
                let done = (rank - ones) as u64 + phase1.removed.load(Ordering::Relaxed);
                proceed(observer.event(Event::Progress { done, total }))?;
                if observer.wants_snapshot() {
                    proceed(observer.event(Event::Snapshot { ranks }))?;
                }
                if observer.wants_state() {
                    // Phase 1 hands over a copy of its words within a few of its steps.
                    let (order, words1) = phase1.snapshot();
                    let state = VacState {
                        order,
                        phase1: words1.unwrap_or_default(),
                        words: search.words.all()[..n].to_vec(),
                        ranks: ranks.to_vec(),
                        next_rank: rank as u64,
                        second_half,
                    };
                    proceed(observer.event(Event::State(ResumeState::VoidAndCluster(state))))?;
                }
            }
            let v = search.next().expect("a candidate remains while ranks do");
            taken.push(v);
            search.take(v);
        }
        taken.flush(ranks);
        Ok(None)
    }
}

/// Where phases 2 and 3 on one thread stopped for a split search to go on: their words
/// (phase 3's shift applied if `second_half`) and the next rank.
struct Handover {
    words: Words,
    rank: usize,
    second_half: bool,
}

/// Phase 1 from `from` removals on: writes the removal order of the initial pattern's
/// cells, answering phase 2's requests for its words; false if cancelled.
#[inline(always)]
fn remove_clusters<I: Isa>(mut search: Search<'_, I, true>, from: usize, p: &Phase1) -> bool {
    let ones = p.ones();
    let n = search.words.cells;
    for k in from..ones {
        if k % ANSWER_EVERY == 0 {
            if k % REPORT_EVERY == 0 {
                if p.cancel.load(Ordering::Relaxed) {
                    return false;
                }
                p.removed.store(k as u64, Ordering::Release);
            }
            p.answer(k, || search.words.all()[..n].to_vec());
        }
        let c = search.next().expect("a candidate remains while ranks do");
        p.order[k].store(c as u32, Ordering::Relaxed);
        search.take(c);
    }
    p.removed.store(ones as u64, Ordering::Release);
    true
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
    shared: &'s Phase1,
    hand_over: bool,
    observer: &'s mut dyn Observer,
}

impl Job for FillVoids<'_> {
    type Out = Result<Option<Handover>, CoreError>;
    #[inline(always)]
    fn run<I: Isa>(self, isa: I) -> Self::Out {
        self.config.fill_voids(
            Search::new(isa, Part::WHOLE, self.win, self.tie, self.words, self.tree),
            self.ranks,
            self.from,
            self.second_half,
            self.shared,
            self.hand_over,
            self.observer,
        )
    }
}

/// [`remove_clusters`] as a [`Job`]; without a tree, one is built (resuming).
struct RemoveClusters<'s> {
    win: &'s Window,
    tie: &'s [u32],
    words: Words,
    tree: Option<MinTree>,
    from: usize,
    shared: &'s Phase1,
}

impl Job for RemoveClusters<'_> {
    type Out = bool;
    #[inline(always)]
    fn run<I: Isa>(self, isa: I) -> Self::Out {
        let search = Search::new(isa, Part::WHOLE, self.win, self.tie, self.words, self.tree);
        remove_clusters(search, self.from, self.shared)
    }
}

/// Energies after turning on `cells` one at a time through the incremental window update
/// (for drift checks against [`super::reference::energy_field`]).
pub fn incremental_energy(config: &VoidAndCluster, cells: &[usize]) -> Vec<u32> {
    let win = Window::new(&config.shape, &config.kernel);
    let n = config.shape.cells();
    let f = Words::with_kernels(Portable, &win, Part::WHOLE, n, cells.iter().copied(), false);
    f.all()[..n].to_vec()
}

#[cfg(test)]
mod tests {
    use std::sync::atomic::Ordering;

    use crate::cpu::FORCE_PORTABLE;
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
