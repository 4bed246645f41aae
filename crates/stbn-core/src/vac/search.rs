//! One part's search state: its words, trees and scratch, and the moves of each phase
//! (turning a cell on or off, then repairing the trees over the blocks the part owns).

use super::parts::{Candidate, better};
use super::simd::{Isa, LINE};
use super::tree::Part;
use super::tree::{Cells, FLAG, LEAF, MinTree};
use super::window::{Scratch, Window};
use super::words::{Marking, Marks, Words};

/// Relaxation: one array of words, both trees, cells moving both ways.
pub(super) struct Relax<'a, I> {
    isa: I,
    part: Part<'a>,
    win: &'a Window,
    tie: &'a [u32],
    pub(super) words: Words,
    pub(super) voids: MinTree,
    pub(super) clusters: MinTree,
    scratch: Scratch,
    marks: Marks,
}

impl<'a, I: Isa> Relax<'a, I> {
    #[inline(always)]
    pub(super) fn new(
        isa: I,
        part: Part<'a>,
        win: &'a Window,
        tie: &'a [u32],
        words: Words,
    ) -> Self {
        let at = Cells {
            words: words.all(),
            tie,
        };
        let n = words.cells;
        Self {
            isa,
            part,
            win,
            tie,
            voids: MinTree::build(isa, part, n, 0, at),
            clusters: MinTree::build(isa, part, n, u32::MAX, at),
            words,
            scratch: win.scratch(),
            marks: Marks::new(),
        }
    }

    /// Turns `cell` on (`ON`) or off and repairs both trees: turning on only raises void
    /// keys and lowers cluster keys, turning off the reverse.
    #[inline(always)]
    pub(super) fn toggle<const ON: bool>(&mut self, cell: usize) {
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
        self.win.apply::<ON>(
            self.isa,
            self.part,
            words,
            cell,
            &mut self.scratch,
            &mut Marking::<true> {
                marks: &mut *marks,
                tree: grow_ref,
            },
        );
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
        for &c in &marks.cells {
            shrink.offer(c as usize, at);
        }
    }
}

/// One monotone search of phases 1–3 on its own copy of the words: the void search
/// (`CLUSTER = false`) turns the largest void on, the cluster search turns the tightest
/// cluster off. Either way the search's keys only grow, so the tree repairs only blocks
/// whose winner was touched.
pub(super) struct Search<'a, I, const CLUSTER: bool> {
    isa: I,
    part: Part<'a>,
    pub(super) win: &'a Window,
    tie: &'a [u32],
    pub(super) words: Words,
    tree: MinTree,
    scratch: Scratch,
    marks: Marks,
}

impl<'a, I: Isa, const CLUSTER: bool> Search<'a, I, CLUSTER> {
    /// What the tree reads the words through.
    pub(super) const FLIP: u32 = if CLUSTER { u32::MAX } else { 0 };

    /// A search over `words` with `tree`, or (resuming) a tree built from the words.
    #[inline(always)]
    pub(super) fn new(
        isa: I,
        part: Part<'a>,
        win: &'a Window,
        tie: &'a [u32],
        words: Words,
        tree: Option<MinTree>,
    ) -> Self {
        let tree = tree.unwrap_or_else(|| {
            let at = Cells {
                words: words.all(),
                tie,
            };
            MinTree::build(isa, part, words.cells, Self::FLIP, at)
        });
        Self {
            isa,
            part,
            win,
            tie,
            words,
            tree,
            scratch: win.scratch(),
            marks: Marks::new(),
        }
    }

    /// This part's best candidate (key `u32::MAX`: none).
    #[inline(always)]
    pub(super) fn best(&self) -> (u32, usize) {
        self.tree.root()
    }

    /// The best candidate, if any.
    #[inline(always)]
    pub(super) fn next(&self) -> Option<usize> {
        let (key, v) = self.tree.root();
        (key != u32::MAX).then_some(v)
    }

    /// Turns `cell` on (void search) or off (cluster search) and repairs the tree.
    #[inline(always)]
    pub(super) fn take(&mut self, cell: usize) {
        let words = self.words.all_mut();
        let marks = &mut self.marks;
        marks.clear();
        let mut mark = Marking::<false> {
            marks,
            tree: &self.tree,
        };
        let (isa, part) = (self.isa, self.part);
        // Another part's cell: its flag is that part's, and reading the line would stall.
        if part.owns(cell) {
            Self::set_taken(words, cell, true);
        }
        if CLUSTER {
            self.win
                .apply::<false>(isa, part, words, cell, &mut self.scratch, &mut mark);
        } else {
            self.win
                .apply::<true>(isa, part, words, cell, &mut self.scratch, &mut mark);
        }
        let at = Cells {
            words,
            tie: self.tie,
        };
        for &b in &self.marks.dirty {
            self.tree.refresh_grown(isa, b as usize, at);
        }
    }

    /// Marks `cell` taken by this search (`taken`: turned on by the void search, off by
    /// the cluster search) or not.
    #[inline(always)]
    fn set_taken(words: &mut [u32], cell: usize, taken: bool) {
        if taken != CLUSTER {
            words[cell] |= FLAG;
        } else {
            words[cell] &= !FLAG;
        }
    }

    /// Takes the block of `cell` (its winner) out of the candidates without reading its
    /// words, and starts loading them: the root is then the best of the other blocks, known
    /// without waiting for the line. [`Self::confirm`] puts the block back.
    #[inline(always)]
    pub(super) fn withdraw(&mut self, cell: usize) {
        let b = cell / LEAF;
        let words = self.words.all();
        for at in (b * LEAF..((b + 1) * LEAF).min(self.words.cells)).step_by(LINE) {
            self.isa.prefetch(&words[at]);
        }
        self.tree.withdraw(self.isa, b, self.tie);
    }

    /// Puts back the blocks of the cells [`Self::withdraw`] took, in order, taking each cell
    /// out of the candidates, and returns how many of them are the true next candidates in
    /// turn: the run stops at the first that a withdrawn block's next best beats (that cell
    /// and the later ones stay candidates).
    #[inline(always)]
    pub(super) fn confirm(&mut self, withdrawn: &[Candidate]) -> usize {
        let flip = Self::FLIP;
        let mut runner_up: Candidate = (u32::MAX, 0);
        let mut valid = withdrawn.len();
        for (i, &cand) in withdrawn.iter().enumerate() {
            // No runner-up yet (key u32::MAX) never beats a candidate.
            if i < valid && better(runner_up, cand, flip, self.tie) == runner_up {
                valid = i;
            }
            let words = self.words.all_mut();
            if i < valid {
                Self::set_taken(words, cand.1, true);
            }
            let at = Cells {
                words,
                tie: self.tie,
            };
            let next = self.tree.restore(self.isa, cand.1 / LEAF, at);
            if i < valid {
                runner_up = better(runner_up, next, flip, self.tie);
            }
        }
        valid
    }

    /// Takes `cell`, the root, out of the candidates without its update (its key only
    /// grows), so that the tree's root is the next best of the present keys.
    #[inline(always)]
    pub(super) fn pop(&mut self, cell: usize) {
        let words = self.words.all_mut();
        Self::set_taken(words, cell, true);
        let at = Cells {
            words,
            tie: self.tie,
        };
        self.tree.refresh_grown(self.isa, cell / LEAF, at);
    }

    /// Makes a cell [`Self::confirm`] or [`Self::pop`] took out of the candidates one again,
    /// without its update: its key only shrinks, so the cell is offered to the tree.
    #[inline(always)]
    pub(super) fn unpop(&mut self, cell: usize) {
        let words = self.words.all_mut();
        Self::set_taken(words, cell, false);
        let at = Cells {
            words,
            tie: self.tie,
        };
        self.tree.offer(cell, at);
    }

    /// Adds `offset[i]` to the energy of every cell, then rebuilds the tree.
    pub(super) fn shift(&mut self, offset: &[u32]) {
        let n = self.words.cells;
        for (w, &o) in self.words.all_mut()[..n].iter_mut().zip(offset) {
            *w = w.wrapping_add(o);
        }
        let at = Cells {
            words: self.words.all(),
            tie: self.tie,
        };
        self.tree = MinTree::build(self.isa, self.part, n, Self::FLIP, at);
    }
}
