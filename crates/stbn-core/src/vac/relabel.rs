//! The memory layout a run works in. A kernel whose window spans most of a toroidal axis
//! other than x (the product of a spatial filter and an EMA reaches every frame) updates
//! many short x rows per rank; with that axis laid out first, each row of the window is one
//! whole contiguous column, added as whole vectors and repaired as whole tree blocks.
//!
//! The run then works on the shape with its axes reordered, and every per-cell input and
//! output is carried across: tie keys and the initial pattern go in, ranks, snapshots and
//! states come out in the shape's own order. Ties are broken by the cells' own keys, so the
//! ranks are those of the run in the shape's order (tested against the reference).

use crate::layout::first_axis;
use crate::{Event, Flow, MAX_AXES, Observer, ResumeState, Shape, VacState, VoidAndCluster};

/// How the cells of a shape map to the cells of the reordered layout.
#[derive(Debug, Clone)]
pub(super) struct Relabel {
    /// Axis sizes in the shape's order.
    dims: Vec<usize>,
    /// Stride in the layout of each of the shape's axes.
    strides: [usize; MAX_AXES],
}

impl Relabel {
    /// The layout for `config` and the configuration that runs in it, or `None` when the
    /// shape's own order is the better one.
    pub(super) fn choose(config: &VoidAndCluster) -> Option<(Relabel, VoidAndCluster)> {
        let first = first_axis(&config.shape, &config.kernel, config.layout)?;
        let nd = config.shape.ndim();
        let order: Vec<usize> = std::iter::once(first)
            .chain((0..nd).filter(|&a| a != first))
            .collect();
        // Position in the layout of each of the shape's axes.
        let mut at = [0usize; MAX_AXES];
        for (i, &a) in order.iter().enumerate() {
            at[a] = i;
        }
        let dims = config.shape.dims();
        let inner_dims: Vec<usize> = order.iter().map(|&a| dims[a]).collect();
        let mut shape = Shape::new(&inner_dims).expect("the same cells as a valid shape");
        for (i, &a) in order.iter().enumerate() {
            if !config.shape.toroidal()[a] {
                shape = shape.with_non_toroidal(i).expect("an axis of the shape");
            }
        }
        let inner_strides = shape.strides();
        let mut strides = [0usize; MAX_AXES];
        for a in 0..nd {
            strides[a] = inner_strides[at[a]];
        }
        let mut inner = config.clone();
        inner.shape = shape;
        for g in &mut inner.kernel.groups {
            for a in &mut g.axes {
                *a = at[*a];
            }
        }
        let relabel = Relabel {
            dims: dims.to_vec(),
            strides,
        };
        Some((relabel, inner))
    }

    /// The layout's index of the shape's cell `c`.
    pub(super) fn inner(&self, c: usize) -> usize {
        let mut rest = c;
        let mut i = 0;
        for (a, &d) in self.dims.iter().enumerate() {
            i += (rest % d) * self.strides[a];
            rest /= d;
        }
        i
    }

    /// Calls `f(shape's index, layout's index)` for every cell, in the shape's order.
    fn each(&self, mut f: impl FnMut(usize, usize)) {
        let n: usize = self.dims.iter().product();
        let mut coord = [0usize; MAX_AXES];
        let mut i = 0usize;
        for c in 0..n {
            f(c, i);
            for (a, &d) in self.dims.iter().enumerate() {
                coord[a] += 1;
                i += self.strides[a];
                if coord[a] < d {
                    break;
                }
                coord[a] = 0;
                i -= d * self.strides[a];
            }
        }
    }

    /// Per-cell values in the shape's order, laid out.
    pub(super) fn to_inner(&self, v: &[u32]) -> Vec<u32> {
        let mut out = vec![0; v.len()];
        self.each(|c, i| out[i] = v[c]);
        out
    }

    /// Per-cell values in the layout, in the shape's order.
    pub(super) fn to_outer(&self, v: &[u32]) -> Vec<u32> {
        let mut out = vec![0; v.len()];
        self.each(|c, i| out[c] = v[i]);
        out
    }

    /// Cells of the shape as cells of the layout (the same order).
    pub(super) fn cells_to_inner(&self, cells: &[u32]) -> Vec<u32> {
        cells
            .iter()
            .map(|&c| self.inner(c as usize) as u32)
            .collect()
    }

    /// Cells of the layout as cells of the shape.
    fn cells_to_outer(&self, cells: &[u32]) -> Vec<u32> {
        let mut back = vec![0u32; self.dims.iter().product()];
        self.each(|c, i| back[i] = c as u32);
        cells.iter().map(|&i| back[i as usize]).collect()
    }

    /// A state of the shape's order, laid out (one array copied at a time).
    pub(super) fn state_to_inner(&self, mut st: VacState) -> VacState {
        st.order = self.cells_to_inner(&st.order);
        if !st.phase1.is_empty() {
            st.phase1 = self.to_inner(&st.phase1);
        }
        st.words = self.to_inner(&st.words);
        st.ranks = self.to_inner(&st.ranks);
        st
    }

    /// A state of the layout, in the shape's order (one array copied at a time).
    fn state_to_outer(&self, mut st: VacState) -> VacState {
        st.order = self.cells_to_outer(&st.order);
        if !st.phase1.is_empty() {
            st.phase1 = self.to_outer(&st.phase1);
        }
        st.words = self.to_outer(&st.words);
        st.ranks = self.to_outer(&st.ranks);
        st
    }
}

/// Passes a run's events on to the caller's observer, with snapshots and states in the
/// shape's order.
pub(super) struct Outward<'a> {
    pub(super) relabel: &'a Relabel,
    pub(super) observer: &'a mut dyn Observer,
}

impl Observer for Outward<'_> {
    fn event(&mut self, event: Event<'_>) -> Flow {
        match event {
            Event::Snapshot { ranks } => {
                let ranks = self.relabel.to_outer(ranks);
                self.observer.event(Event::Snapshot { ranks: &ranks })
            }
            Event::State(ResumeState::VoidAndCluster(st)) => {
                let st = self.relabel.state_to_outer(st);
                self.observer
                    .event(Event::State(ResumeState::VoidAndCluster(st)))
            }
            other => self.observer.event(other),
        }
    }

    fn wants_snapshot(&self) -> bool {
        self.observer.wants_snapshot()
    }

    fn wants_state(&self) -> bool {
        self.observer.wants_state()
    }
}

#[cfg(test)]
mod tests;
