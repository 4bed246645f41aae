//! A tournament tree (64-cell leaves, 32-way above) answering "which candidate cell has
//! the smallest key" in O(1) and repairing itself after a few cells change.
//!
//! Cells hold 32-bit words `flag << 31 | energy`. A tree reads them through `flip` (0 or
//! all ones): the key of cell `i` is `word[i] ^ flip`, a cell is a candidate when its key
//! is below 2^31, and equal keys are ordered by the cell's seeded tie key `tie[i] ^ flip`.
//! With `flip = 0` the winner is the off cell of least energy (the largest void); with all
//! ones it is the on cell of greatest energy (the tightest cluster), so one array of words
//! serves both searches. A leaf covers one block of [`LEAF`] words, whole cache lines.
//!
//! Nodes store their winner's key (`u32::MAX` if they have no candidate) and cell. Tie keys
//! are read only when two keys are equal, which is rare, so a repair touches the words and
//! the tree but not the tie array. A repair stops as soon as a node's answer is unchanged;
//! when keys only grew, as soon as the changed child was not the node's winner; when keys
//! only shrank, as soon as the new key does not beat the node's.

use super::simd::Isa;

/// Fan-out of the levels above the leaves (two vectors per scan; four levels for a
/// million cells).
const FANOUT: usize = 32;

/// Cells per leaf block. Large blocks mean fewer of them are touched by an update and
/// fewer whose winner changes, for a little more work per rescan.
pub(crate) const LEAF: usize = 64;

/// The blocks one thread owns.
#[derive(Debug, Clone, Copy)]
pub(super) struct Part<'a> {
    /// Owner of every leaf block, or `None` for one part owning all.
    pub(super) owner: Option<&'a [u8]>,
    /// This part's number.
    pub(super) id: u8,
}

impl Part<'_> {
    /// The part that owns every cell.
    pub(super) const WHOLE: Part<'static> = Part { owner: None, id: 0 };

    /// Whether this part owns `cell` (and every cell of its row).
    #[inline(always)]
    pub(super) fn owns(self, cell: usize) -> bool {
        self.owner.is_none_or(|o| o[cell / LEAF] == self.id)
    }

    /// The parity of the row offsets this part updates around a centre whose coordinates
    /// (but x) sum to `center`; `None`: every row.
    #[inline(always)]
    pub(super) fn row_parity(self, center: usize) -> Option<usize> {
        self.owner.map(|_| (center & 1) ^ self.id as usize)
    }

    /// Whether this part owns leaf block `b`.
    #[inline(always)]
    pub(super) fn owns_block(self, b: usize) -> bool {
        self.owner.is_none_or(|o| o[b] == self.id)
    }
}

/// Bit 31 of a cell's word: the cell is on.
pub(crate) const FLAG: u32 = 1 << 31;

/// One tree level: winner key and winner cell per node, padded to whole blocks of
/// [`FANOUT`] with nodes that have no candidate.
#[derive(Debug, Clone)]
struct Level {
    key: Vec<u32>,
    arg: Vec<u32>,
}

/// The tree; level 0 holds one node per block of 16 cells.
#[derive(Debug, Clone)]
pub(crate) struct MinTree {
    cells: usize,
    flip: u32,
    levels: Vec<Level>,
}

/// The cells' words and tie keys, as a tree reads them.
#[derive(Clone, Copy)]
pub(crate) struct Cells<'a> {
    /// One word per cell (at least `cells` of them).
    pub(crate) words: &'a [u32],
    /// One tie key per cell.
    pub(crate) tie: &'a [u32],
}

impl MinTree {
    /// Builds the tree over the first `cells` words; the blocks `part` does not own hold
    /// no candidate.
    pub(crate) fn build(
        isa: impl Isa,
        part: Part<'_>,
        cells: usize,
        flip: u32,
        at: Cells<'_>,
    ) -> Self {
        let blocks = cells.div_ceil(LEAF);
        let mut l0 = Level {
            key: vec![u32::MAX; blocks.next_multiple_of(FANOUT)],
            arg: vec![0; blocks.next_multiple_of(FANOUT)],
        };
        for b in (0..blocks).filter(|&b| part.owns_block(b)) {
            let (k, a) = scan_block(isa, at, flip, cells, b);
            l0.key[b] = k;
            l0.arg[b] = a;
        }
        let mut levels = vec![l0];
        let mut nodes = blocks;
        while nodes > 1 {
            let below = levels.last().expect("non-empty");
            nodes = nodes.div_ceil(FANOUT);
            let mut up = Level {
                key: vec![u32::MAX; nodes.next_multiple_of(FANOUT)],
                arg: vec![0; nodes.next_multiple_of(FANOUT)],
            };
            for p in 0..nodes {
                let (k, a) = scan_level(isa, below, p, flip, at.tie);
                up.key[p] = k;
                up.arg[p] = a;
            }
            levels.push(up);
        }
        Self {
            cells,
            flip,
            levels,
        }
    }

    /// The smallest key and its cell.
    #[inline(always)]
    pub(crate) fn root(&self) -> (u32, usize) {
        let top = self.levels.last().expect("non-empty");
        (top.key[0], top.arg[0] as usize)
    }

    /// The cell that wins leaf block `b`.
    #[inline(always)]
    pub(crate) fn block_arg(&self, b: usize) -> usize {
        self.levels[0].arg[b] as usize
    }

    /// Rescans leaf block `b`, whose keys have only grown since the last repair.
    #[inline(always)]
    pub(crate) fn refresh_grown(&mut self, isa: impl Isa, b: usize, at: Cells<'_>) {
        let (k, a) = scan_block(isa, at, self.flip, self.cells, b);
        let l0 = &mut self.levels[0];
        if l0.key[b] == k && l0.arg[b] == a {
            return;
        }
        let old_arg = l0.arg[b];
        l0.key[b] = k;
        l0.arg[b] = a;
        self.grow_above(isa, b, old_arg, at.tie);
    }

    /// Takes leaf block `b` out of the candidates without reading its words (its cells'
    /// keys are unknown until [`Self::restore`] rescans it).
    #[inline(always)]
    pub(crate) fn withdraw(&mut self, isa: impl Isa, b: usize, tie: &[u32]) {
        let l0 = &mut self.levels[0];
        let old_arg = l0.arg[b];
        l0.key[b] = u32::MAX;
        l0.arg[b] = 0;
        self.grow_above(isa, b, old_arg, tie);
    }

    /// Rescans leaf block `b`, withdrawn or with keys only shrunk since the last repair, and
    /// returns its winner.
    #[inline(always)]
    pub(crate) fn restore(&mut self, isa: impl Isa, b: usize, at: Cells<'_>) -> (u32, usize) {
        let (k, a) = scan_block(isa, at, self.flip, self.cells, b);
        self.lift(b, k, a, at.tie);
        (k, a as usize)
    }

    /// Repairs the nodes above leaf block `b`, whose winner `old_arg` lost: each node that
    /// it won is rescanned, up to the first that keeps its winner.
    #[inline(always)]
    fn grow_above(&mut self, isa: impl Isa, b: usize, mut old_arg: u32, tie: &[u32]) {
        let mut idx = b;
        for lv in 1..self.levels.len() {
            let p = idx / FANOUT;
            let (lower, upper) = self.levels.split_at_mut(lv);
            let below = &lower[lv - 1];
            let node = &mut upper[0];
            if node.arg[p] != old_arg {
                return;
            }
            let (k, a) = scan_level(isa, below, p, self.flip, tie);
            if node.key[p] == k && node.arg[p] == a {
                return;
            }
            old_arg = node.arg[p];
            node.key[p] = k;
            node.arg[p] = a;
            idx = p;
        }
    }

    /// Rescans leaf block `b`, whose keys have only shrunk since the last repair.
    #[inline(always)]
    pub(crate) fn refresh_shrunk(&mut self, isa: impl Isa, b: usize, at: Cells<'_>) {
        let (k, a) = scan_block(isa, at, self.flip, self.cells, b);
        self.lift(b, k, a, at.tie);
    }

    /// Repairs the tree after the key of `cell` alone in its block shrank: the block's new
    /// winner is the old one or `cell`, so no rescan is needed.
    #[inline(always)]
    pub(crate) fn offer(&mut self, cell: usize, at: Cells<'_>) {
        let k = at.words[cell] ^ self.flip;
        if k < FLAG {
            self.lift(cell / LEAF, k, cell as u32, at.tie);
        }
    }

    /// Puts candidate `(k, a)` of leaf block `b` into every node it now wins.
    #[inline(always)]
    fn lift(&mut self, b: usize, k: u32, a: u32, tie: &[u32]) {
        let mut idx = b;
        for level in &mut self.levels {
            let (old_k, old_a) = (level.key[idx], level.arg[idx]);
            let beats = k < old_k
                || (k == old_k && k != u32::MAX && a != old_a && before(tie, self.flip, a, old_a));
            if !beats {
                return;
            }
            level.key[idx] = k;
            level.arg[idx] = a;
            idx /= FANOUT;
        }
    }
}

/// The smallest key among the cells of leaf block `b`, and its cell.
#[inline(always)]
fn scan_block(isa: impl Isa, at: Cells<'_>, flip: u32, cells: usize, b: usize) -> (u32, u32) {
    let start = b * LEAF;
    if start + LEAF > cells {
        return scan_tail(at, flip, cells, start);
    }
    let words: &[u32; LEAF] = at.words[start..start + LEAF]
        .try_into()
        .expect("a whole block");
    let (best, i) = winner(isa.min_and_hits(words, flip), |i| at.tie[start + i] ^ flip);
    (best, (start + i) as u32)
}

/// The smallest key and its position from [`Isa::min_and_hits`], equal keys ordered by
/// `tie(position)`; keys of `FLAG` and above (no candidate) all read as `u32::MAX`.
#[inline(always)]
fn winner((best, hits): (u32, u64), tie: impl Fn(usize) -> u32) -> (u32, usize) {
    if best >= FLAG {
        return (u32::MAX, 0);
    }
    let at = if hits & (hits - 1) == 0 {
        hits.trailing_zeros() as usize
    } else {
        tie_break(hits, tie)
    };
    (best, at)
}

/// Among the positions flagged in `hits` (equal keys), the one with the smallest tie key.
#[cold]
#[inline(never)]
fn tie_break(mut hits: u64, tie: impl Fn(usize) -> u32) -> usize {
    let mut best = (u32::MAX, 0);
    while hits != 0 {
        let i = hits.trailing_zeros() as usize;
        hits &= hits - 1;
        best = best.min((tie(i), i));
    }
    best.1
}

/// Whether cell `a` beats cell `b` on an equal key.
#[cold]
#[inline(never)]
fn before(tie: &[u32], flip: u32, a: u32, b: u32) -> bool {
    (tie[a as usize] ^ flip) < (tie[b as usize] ^ flip)
}

/// [`scan_block`] for the last, partial block.
#[cold]
#[inline(never)]
fn scan_tail(at: Cells<'_>, flip: u32, cells: usize, start: usize) -> (u32, u32) {
    let mut keys = [u32::MAX; LEAF];
    for (k, &w) in keys.iter_mut().zip(&at.words[start..cells]) {
        *k = w ^ flip;
    }
    let (best, i) = winner(super::simd::Portable.min_and_hits(&keys, 0), |i| {
        at.tie[start + i] ^ flip
    });
    (best, (start + i) as u32)
}

/// The winner among the children of node `p` of the level above `below`.
#[inline(always)]
fn scan_level(isa: impl Isa, below: &Level, p: usize, flip: u32, tie: &[u32]) -> (u32, u32) {
    let start = p * FANOUT;
    let keys: &[u32; FANOUT] = below.key[start..start + FANOUT]
        .try_into()
        .expect("levels are padded to whole blocks");
    let args = &below.arg[start..start + FANOUT];
    let (best, i) = winner(isa.min_and_hits(keys, 0), |i| tie[args[i] as usize] ^ flip);
    (best, args[i])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::SplitMix64;
    use crate::vac::simd::Portable;

    /// The smallest `(key, tie)` by brute force, as the tree should report it.
    fn brute(words: &[u32], tie: &[u32], flip: u32) -> (u32, usize) {
        (0..words.len())
            .filter(|&i| words[i] ^ flip < FLAG)
            .map(|i| (words[i] ^ flip, tie[i] ^ flip, i))
            .min()
            .map(|(k, _, i)| (k, i))
            .unwrap_or((u32::MAX, 0))
    }

    #[test]
    fn tracks_the_minimum_under_growing_and_shrinking_keys() {
        for (n, flip) in [
            (1000, 0),
            (1000, u32::MAX),
            (37, 0),
            (16 * 16 * 16 + 3, u32::MAX),
        ] {
            let mut rng = SplitMix64::new(n as u64, flip as u64);
            // Few distinct energies, so equal keys inside a block are common.
            let mut words: Vec<u32> = (0..n)
                .map(|_| rng.below(8) as u32 | if rng.below(3) == 0 { FLAG } else { 0 })
                .collect();
            let tie = crate::rng::permutation(n, 5, 0);
            let mut tree = MinTree::build(
                Portable,
                Part::WHOLE,
                n,
                flip,
                Cells {
                    words: &words,
                    tie: &tie,
                },
            );
            for step in 0..3000 {
                let grow = step % 2 == 0;
                // A few cells of one block change the same way, as a window update does.
                let b = rng.below(n.div_ceil(LEAF) as u64) as usize;
                let mut changed = [0; 3];
                for c in &mut changed {
                    let i = (b * LEAF + rng.below(LEAF as u64) as usize).min(n - 1);
                    *c = i;
                    let key = words[i] ^ flip;
                    let new = if grow {
                        key.saturating_add(rng.below(3) as u32)
                            | if rng.below(8) == 0 { FLAG } else { 0 }
                    } else if key >= FLAG && rng.below(2) == 0 {
                        rng.below(8) as u32
                    } else {
                        key.saturating_sub(rng.below(2) as u32)
                    };
                    let new = if grow { new.max(key) } else { new.min(key) };
                    words[i] = new ^ flip;
                }
                let at = Cells {
                    words: &words,
                    tie: &tie,
                };
                let b = b.min((n - 1) / LEAF);
                if grow {
                    tree.refresh_grown(Portable, b, at);
                } else if step % 4 == 1 {
                    // Shrunk keys offered cell by cell instead of rescanning the block.
                    for &i in &changed {
                        tree.offer(i, at);
                    }
                } else {
                    tree.refresh_shrunk(Portable, b, at);
                }
                let want = brute(&words, &tie, flip);
                let got = tree.root();
                if want.0 == u32::MAX {
                    assert_eq!(got.0, u32::MAX, "n {n} step {step}");
                } else {
                    assert_eq!(got, want, "n {n} flip {flip} step {step}");
                }
            }
        }
    }

    #[test]
    fn withdrawn_blocks_leave_the_root_to_the_others_until_restored() {
        let n = 64 * 40 + 7;
        let mut rng = SplitMix64::new(3, 4);
        let mut words: Vec<u32> = (0..n).map(|_| rng.below(50) as u32).collect();
        let tie = crate::rng::permutation(n, 9, 0);
        fn at<'a>(words: &'a [u32], tie: &'a [u32]) -> Cells<'a> {
            Cells { words, tie }
        }
        let mut tree = MinTree::build(Portable, Part::WHOLE, n, 0, at(&words, &tie));
        // Withdraw the winners' blocks one after another: the root is the best outside them.
        let mut out = Vec::new();
        for _ in 0..6 {
            let (_, c) = tree.root();
            let b = c / LEAF;
            tree.withdraw(Portable, b, &tie);
            out.push(b);
            let mut masked = words.clone();
            for &o in &out {
                let end = ((o + 1) * LEAF).min(n);
                masked[o * LEAF..end].fill(FLAG);
            }
            assert_eq!(tree.root(), brute(&masked, &tie, 0));
        }
        // Take one cell of each block, then restore: the tree is as if rebuilt.
        for &b in &out {
            words[b * LEAF + 1] |= FLAG;
            let got = tree.restore(Portable, b, at(&words, &tie));
            let end = ((b + 1) * LEAF).min(n);
            let (k, i) = brute(&words[b * LEAF..end], &tie[b * LEAF..end], 0);
            assert_eq!(got, (k, b * LEAF + i));
        }
        assert_eq!(tree.root(), brute(&words, &tie, 0));
    }
}
