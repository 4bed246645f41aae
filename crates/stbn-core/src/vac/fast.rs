//! The fast generator: incremental fixed-point energies, a tournament tree per search.

use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::time::Instant;

use super::tree::{FANOUT, MinTree};
use super::window::Window;
use super::{cluster_key, initial_cells, relax_limit, tie_keys, void_key};
use crate::kernel::MAX_ENERGY;
use crate::progress::proceed;
use crate::{CoreError, Event, Observer, Phase, RankDomain, Ranks, VoidAndCluster};

/// Ranks between progress reports.
const REPORT_EVERY: usize = 1024;

/// Leaf blocks touched by one step, each listed once (an epoch stamp per block).
struct DirtyBlocks {
    list: Vec<u32>,
    stamp: Vec<u32>,
    epoch: u32,
}

impl DirtyBlocks {
    fn new(cells: usize) -> Self {
        Self {
            list: Vec::with_capacity(256),
            stamp: vec![0; cells.div_ceil(FANOUT)],
            epoch: 0,
        }
    }

    /// Starts a new step with an empty list.
    fn begin(&mut self) {
        if self.epoch == u32::MAX {
            self.stamp.iter_mut().for_each(|s| *s = 0);
            self.epoch = 0;
        }
        self.epoch += 1;
        self.list.clear();
    }

    #[inline(always)]
    fn mark(&mut self, b: usize) {
        if self.stamp[b] != self.epoch {
            self.stamp[b] = self.epoch;
            self.list.push(b as u32);
        }
    }
}

/// Energies and on/off state during relaxation, where cells move both ways.
struct State<'a> {
    win: &'a Window,
    tie: &'a [u32],
    f: Vec<u32>,
    on: Vec<bool>,
    dirty: DirtyBlocks,
}

impl<'a> State<'a> {
    fn new(win: &'a Window, tie: &'a [u32], f: Vec<u32>, on: Vec<bool>) -> Self {
        let dirty = DirtyBlocks::new(f.len());
        Self {
            win,
            tie,
            f,
            on,
            dirty,
        }
    }

    /// Turns `cell` on (`ON`) or off, updating energies and collecting every leaf block
    /// touched.
    fn toggle<const ON: bool>(&mut self, cell: usize) {
        self.on[cell] = ON;
        let dirty = &mut self.dirty;
        dirty.begin();
        dirty.mark(cell / FANOUT);
        self.win.apply::<ON, u32>(&mut self.f, cell, |s, e| {
            for b in s / FANOUT..=(e - 1) / FANOUT {
                dirty.mark(b);
            }
        });
    }

    fn void_tree(&self) -> MinTree {
        MinTree::build(self.f.len(), |i| self.void_key(i))
    }

    fn cluster_tree(&self) -> MinTree {
        MinTree::build(self.f.len(), |i| self.cluster_key(i))
    }

    #[inline(always)]
    fn void_key(&self, i: usize) -> u64 {
        if self.on[i] {
            u64::MAX
        } else {
            void_key(self.f[i], self.tie[i])
        }
    }

    #[inline(always)]
    fn cluster_key(&self, i: usize) -> u64 {
        if self.on[i] {
            cluster_key(self.f[i], self.tie[i])
        } else {
            u64::MAX
        }
    }

    /// Repairs both relaxation trees after a toggle.
    fn refresh(&self, voids: &mut MinTree, clusters: &mut MinTree) {
        let void_key = |i: usize| self.void_key(i);
        let cluster_key = |i: usize| self.cluster_key(i);
        for &b in &self.dirty.list {
            voids.refresh(b as usize, &void_key, false);
            clusters.refresh(b as usize, &cluster_key, false);
        }
    }
}

/// Flag bit of packed keys: set for cells that are no longer candidates.
const TAKEN: u64 = 1 << 63;

/// One monotone search of phases 1–3 over packed keys `flag | e << 32 | t`, where `e` is the
/// energy (voids) or `MAX_ENERGY − energy` (clusters) and `t` the tie key (voids) or its
/// complement (clusters). Every step only adds kernel weights to `e`, so keys only grow and
/// the tree repairs only blocks whose winner was touched.
struct Search<'a> {
    win: &'a Window,
    keys: Vec<u64>,
    tree: MinTree,
    dirty: DirtyBlocks,
}

impl<'a> Search<'a> {
    /// Largest voids among off cells.
    fn voids(win: &'a Window, f: &[u32], on: &[bool], tie: &[u32]) -> Self {
        let keys = (0..f.len())
            .map(|i| void_key(f[i], tie[i]) | if on[i] { TAKEN } else { 0 })
            .collect();
        Self::new(win, keys)
    }

    /// Tightest clusters among on cells.
    fn clusters(win: &'a Window, f: &[u32], on: &[bool], tie: &[u32]) -> Self {
        let keys = (0..f.len())
            .map(|i| {
                let e = MAX_ENERGY - f[i] as u64;
                (e << 32) | (!tie[i]) as u64 | if on[i] { 0 } else { TAKEN }
            })
            .collect();
        Self::new(win, keys)
    }

    fn new(win: &'a Window, keys: Vec<u64>) -> Self {
        let tree = MinTree::build(keys.len(), |i| keys[i]);
        let dirty = DirtyBlocks::new(keys.len());
        Self {
            win,
            keys,
            tree,
            dirty,
        }
    }

    /// The best candidate.
    #[inline]
    fn best(&self) -> usize {
        self.tree.root().1
    }

    /// Removes `cell` from the candidates and adds its kernel to its window.
    fn take(&mut self, cell: usize) {
        self.keys[cell] |= TAKEN;
        let (dirty, tree) = (&mut self.dirty, &self.tree);
        dirty.begin();
        dirty.mark(cell / FANOUT);
        self.win.apply::<true, u64>(&mut self.keys, cell, |s, e| {
            for b in s / FANOUT..=(e - 1) / FANOUT {
                let a = tree.block_arg(b);
                if a >= s && a < e {
                    dirty.mark(b);
                }
            }
        });
        for &b in &self.dirty.list {
            self.tree.refresh_keys(b as usize, &self.keys, true);
        }
    }

    /// Adds `offset[i]` to the energy part of every key, then rebuilds the tree.
    fn shift(&mut self, offset: impl Fn(usize) -> u32) {
        for (i, k) in self.keys.iter_mut().enumerate() {
            *k += (offset(i) as u64) << 32;
        }
        let keys = &self.keys;
        self.tree = MinTree::build(keys.len(), |i| keys[i]);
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
        let mut st = State::new(&win, &tie, vec![0; n], vec![false; n]);
        for c in initial_cells(n, ones, self.seed) {
            st.on[c as usize] = true;
            win.apply::<true, u32>(&mut st.f, c as usize, |_, _| {});
        }

        // Relaxation: both searches at once, energies going both ways.
        {
            let mut voids = st.void_tree();
            let mut clusters = st.cluster_tree();
            for step in 0..relax_limit(n) {
                if step % REPORT_EVERY == REPORT_EVERY - 1 {
                    proceed(observer.event(Event::Progress { done: 0, total }))?;
                }
                let (_, c) = clusters.root();
                st.toggle::<false>(c);
                st.refresh(&mut voids, &mut clusters);
                let (_, v) = voids.root();
                if v == c {
                    st.toggle::<true>(c);
                    break;
                }
                st.toggle::<true>(v);
                st.refresh(&mut voids, &mut clusters);
            }
        }

        let mut ranks = vec![u32::MAX; n];
        let cancel = AtomicBool::new(false);
        let removed = AtomicU64::new(0);
        let clusters = Search::clusters(&win, &st.f, &st.on, &tie);
        let voids = Search::voids(&win, &st.f, &st.on, &tie);
        drop(st);
        let result = std::thread::scope(|s| {
            let phase1 = s.spawn(|| remove_clusters(clusters, ones, &cancel, &removed));
            let r = self.fill_voids(voids, &mut ranks, ones, observer, &cancel, &removed);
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

    /// Phases 2 and 3 on the calling thread.
    fn fill_voids(
        &self,
        mut search: Search<'_>,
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
                    let mut totals = vec![0u32; n];
                    for q in 0..n {
                        search.win.apply::<true, u32>(&mut totals, q, |_, _| {});
                    }
                    let tmax = totals.iter().copied().max().unwrap_or(0);
                    search.shift(|i| tmax - totals[i]);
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
            let v = search.best();
            ranks[v] = rank as u32;
            search.take(v);
        }
        Ok(())
    }
}

/// Phase 1: removal order of the initial pattern's cells, or `None` if cancelled.
fn remove_clusters(
    mut search: Search<'_>,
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
        let c = search.best();
        order.push(c as u32);
        search.take(c);
    }
    removed.store(ones as u64, Ordering::Relaxed);
    Some(order)
}

/// Energies after turning on `cells` one at a time through the incremental window update
/// (for drift checks against [`super::reference::energy_field`]).
pub fn incremental_energy(config: &VoidAndCluster, cells: &[usize]) -> Vec<u32> {
    let win = Window::new(&config.shape, &config.kernel);
    let mut f = vec![0u32; config.shape.cells()];
    for &c in cells {
        win.apply::<true, u32>(&mut f, c, |_, _| {});
    }
    f
}
