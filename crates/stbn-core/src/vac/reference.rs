//! The slow reference: every energy recomputed from scratch, by brute force over all pairs,
//! at every step. O(N²) per step; for tests on small shapes only.

use super::{cluster_key, initial_cells, relax_limit, tie_keys, void_key};
use crate::{RankDomain, Ranks, VoidAndCluster};

/// The energy `E(p, q)` of eq. 1 in fixed point, from coordinates alone.
pub fn pair_energy(config: &VoidAndCluster, p: &[usize], q: &[usize]) -> u32 {
    let k = &config.kernel;
    if p == q {
        return k.self_term;
    }
    let shape = &config.shape;
    let mut e = 0u32;
    'groups: for g in &k.groups {
        for a in 0..shape.ndim() {
            if !g.axes.contains(&a) && p[a] != q[a] {
                continue 'groups;
            }
        }
        let mut d = Vec::with_capacity(g.axes.len());
        for (&a, r) in g.axes.iter().zip(&g.ranges) {
            let n = shape.dims()[a] as i64;
            let raw = q[a] as i64 - p[a] as i64;
            let cands: &[i64] = if shape.toroidal()[a] {
                &[raw, raw - n, raw + n]
            } else {
                &[raw]
            };
            match cands
                .iter()
                .find(|&&c| c >= r.lo as i64 && c <= r.hi as i64)
            {
                Some(&c) => d.push(c as i32),
                None => continue 'groups,
            }
        }
        e += g.table[g.index(&d).expect("inside the box")];
    }
    e
}

/// All pair energies as an N×N matrix.
fn pair_matrix(config: &VoidAndCluster) -> Vec<u32> {
    let shape = &config.shape;
    let n = shape.cells();
    let coords: Vec<Vec<usize>> = (0..n)
        .map(|i| {
            let mut c = vec![0; shape.ndim()];
            shape.coords(i, &mut c);
            c
        })
        .collect();
    let mut m = vec![0u32; n * n];
    for p in 0..n {
        for q in 0..n {
            m[p * n + q] = pair_energy(config, &coords[p], &coords[q]);
        }
    }
    m
}

/// `F(p) = Σ_{q: on[q] == state} E(p, q)` for every p, from scratch.
pub fn energy_field(config: &VoidAndCluster, on: &[bool], state: bool) -> Vec<u64> {
    field(&pair_matrix(config), on, state)
}

/// `F(p) = Σ_{q in cells} E(p, q)` for every p, from scratch without the N×N matrix (for
/// checks on shapes too large for it).
pub fn energy_of_cells(config: &VoidAndCluster, cells: &[usize]) -> Vec<u64> {
    let shape = &config.shape;
    let coords = |i: usize| {
        let mut c = vec![0; shape.ndim()];
        shape.coords(i, &mut c);
        c
    };
    let on: Vec<Vec<usize>> = cells.iter().map(|&q| coords(q)).collect();
    (0..shape.cells())
        .map(|p| {
            let cp = coords(p);
            on.iter()
                .map(|cq| pair_energy(config, &cp, cq) as u64)
                .sum()
        })
        .collect()
}

fn field(m: &[u32], on: &[bool], state: bool) -> Vec<u64> {
    let n = on.len();
    (0..n)
        .map(|p| {
            (0..n)
                .filter(|&q| on[q] == state)
                .map(|q| m[p * n + q] as u64)
                .sum()
        })
        .collect()
}

/// The cell minimizing `key(energy, tie)` among cells with `on == state`.
fn best(f: &[u64], on: &[bool], state: bool, key: impl Fn(u32, u32) -> u64, tie: &[u32]) -> usize {
    (0..f.len())
        .filter(|&i| on[i] == state)
        .min_by_key(|&i| key(f[i] as u32, tie[i]))
        .expect("a candidate")
}

/// Void and cluster with no incremental state at all.
pub fn generate(config: &VoidAndCluster) -> Ranks {
    let shape = &config.shape;
    let n = shape.cells();
    if n == 1 {
        return Ranks::new(shape.clone(), vec![0], RankDomain::Global);
    }
    let m = pair_matrix(config);
    let tie = tie_keys(n, config.seed);
    let ones = config.initial_ones();
    let mut on = vec![false; n];
    for c in initial_cells(n, ones, config.seed) {
        on[c as usize] = true;
    }
    for _ in 0..relax_limit(n) {
        let c = best(&field(&m, &on, true), &on, true, cluster_key, &tie);
        on[c] = false;
        let v = best(&field(&m, &on, true), &on, false, void_key, &tie);
        on[v] = true;
        if v == c {
            break;
        }
    }
    let mut ranks = vec![u32::MAX; n];
    let mut p1 = on.clone();
    for rank in (0..ones).rev() {
        let c = best(&field(&m, &p1, true), &p1, true, cluster_key, &tie);
        p1[c] = false;
        ranks[c] = rank as u32;
    }
    for rank in ones..n {
        let v = if rank < n / 2 {
            best(&field(&m, &on, true), &on, false, void_key, &tie)
        } else {
            // Tightest cluster of off cells: largest energy from off cells.
            let off = field(&m, &on, false);
            let flipped: Vec<u64> = off.iter().map(|&e| u32::MAX as u64 - e).collect();
            best(&flipped, &on, false, void_key, &tie)
        };
        on[v] = true;
        ranks[v] = rank as u32;
    }
    Ranks::new(shape.clone(), ranks, RankDomain::Global)
}
