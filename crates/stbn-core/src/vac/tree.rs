//! A 16-ary tournament tree over per-cell `u64` keys, answering "which cell has the
//! smallest key" in O(1) and repairing itself after a few cells change.
//!
//! Keys pack `energy << 32 | tie` so that they are unique; cells that are not candidates
//! carry `u64::MAX`. Each node stores its minimum key and the cell holding it, so a repair
//! stops as soon as a node's answer is unchanged, and, when keys only grow (every phase of
//! void and cluster), as soon as the changed child was not the node's winner.

/// Fan-out of every level, and cells per leaf block.
pub(crate) const FANOUT: usize = 16;

#[derive(Debug, Clone)]
struct Level {
    key: Vec<u64>,
    arg: Vec<u32>,
}

/// The tree; level 0 holds one node per block of 16 cells.
#[derive(Debug, Clone)]
pub(crate) struct MinTree {
    cells: usize,
    levels: Vec<Level>,
}

impl MinTree {
    /// Builds the tree over `cells` keys.
    pub(crate) fn build(cells: usize, key: impl Fn(usize) -> u64) -> Self {
        let blocks = cells.div_ceil(FANOUT);
        let mut l0 = Level {
            key: vec![u64::MAX; blocks],
            arg: vec![0; blocks],
        };
        for b in 0..blocks {
            let (k, a) = scan_cells(b, cells, &key);
            l0.key[b] = k;
            l0.arg[b] = a;
        }
        let mut levels = vec![l0];
        while levels.last().map(|l| l.key.len()).unwrap_or(1) > 1 {
            let below = levels.last().expect("non-empty");
            let n = below.key.len().div_ceil(FANOUT);
            let mut up = Level {
                key: vec![u64::MAX; n],
                arg: vec![0; n],
            };
            for p in 0..n {
                let (k, a) = scan_level(below, p);
                up.key[p] = k;
                up.arg[p] = a;
            }
            levels.push(up);
        }
        Self { cells, levels }
    }

    /// The smallest key and its cell.
    #[inline]
    pub(crate) fn root(&self) -> (u64, usize) {
        let top = self.levels.last().expect("non-empty");
        (top.key[0], top.arg[0] as usize)
    }

    /// The cell that wins leaf block `b`.
    #[inline]
    pub(crate) fn block_arg(&self, b: usize) -> usize {
        self.levels[0].arg[b] as usize
    }

    /// Rescans leaf block `b` and repairs the path to the root. With `grow_only`, keys are
    /// known never to have decreased since the last repair.
    pub(crate) fn refresh(&mut self, b: usize, key: &impl Fn(usize) -> u64, grow_only: bool) {
        let (k, a) = scan_cells(b, self.cells, key);
        self.set_leaf(b, k, a, grow_only);
    }

    #[inline]
    fn set_leaf(&mut self, b: usize, k: u64, a: u32, grow_only: bool) {
        let l0 = &mut self.levels[0];
        if l0.key[b] == k && l0.arg[b] == a {
            return;
        }
        let mut old_arg = l0.arg[b];
        l0.key[b] = k;
        l0.arg[b] = a;
        let mut idx = b;
        for lv in 1..self.levels.len() {
            let p = idx / FANOUT;
            let (lower, upper) = self.levels.split_at_mut(lv);
            let below = &lower[lv - 1];
            let node = &mut upper[0];
            if grow_only && node.arg[p] != old_arg {
                return;
            }
            let (k, a) = scan_level(below, p);
            if node.key[p] == k && node.arg[p] == a {
                return;
            }
            old_arg = node.arg[p];
            node.key[p] = k;
            node.arg[p] = a;
            idx = p;
        }
    }

    /// [`MinTree::refresh`] for keys stored in one slice.
    #[inline]
    pub(crate) fn refresh_keys(&mut self, b: usize, keys: &[u64], grow_only: bool) {
        let start = b * FANOUT;
        let end = (start + FANOUT).min(keys.len());
        let block = &keys[start..end];
        let best = block.iter().copied().min().unwrap_or(u64::MAX);
        let at = block.iter().position(|&k| k == best).unwrap_or(0);
        self.set_leaf(b, best, (start + at) as u32, grow_only);
    }
}

#[inline]
fn scan_cells(b: usize, cells: usize, key: &impl Fn(usize) -> u64) -> (u64, u32) {
    let start = b * FANOUT;
    let end = (start + FANOUT).min(cells);
    let mut best = u64::MAX;
    let mut arg = start;
    for i in start..end {
        let k = key(i);
        if k < best {
            best = k;
            arg = i;
        }
    }
    (best, arg as u32)
}

#[inline]
fn scan_level(below: &Level, p: usize) -> (u64, u32) {
    let start = p * FANOUT;
    let end = (start + FANOUT).min(below.key.len());
    let keys = &below.key[start..end];
    let mut best = u64::MAX;
    let mut at = 0;
    for (i, &k) in keys.iter().enumerate() {
        if k < best {
            best = k;
            at = i;
        }
    }
    (best, below.arg[start + at])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::SplitMix64;

    #[test]
    fn tracks_the_minimum_under_random_updates() {
        let n = 1000;
        let mut rng = SplitMix64::new(1, 0);
        let mut keys: Vec<u64> = (0..n).map(|i| (rng.below(50) << 32) | i as u64).collect();
        let mut tree = {
            let k = keys.clone();
            MinTree::build(n, move |i| k[i])
        };
        for step in 0..3000 {
            let grow_only = step % 2 == 0;
            let i = rng.below(n as u64) as usize;
            let old = keys[i] >> 32;
            let new = if grow_only {
                old + rng.below(5)
            } else {
                rng.below(60)
            };
            keys[i] = (new << 32) | i as u64;
            let k = keys.clone();
            tree.refresh(i / FANOUT, &move |j| k[j], grow_only);
            let want = keys.iter().enumerate().min_by_key(|(_, k)| **k).unwrap();
            assert_eq!(tree.root(), (*want.1, want.0), "step {step}");
        }
    }
}
