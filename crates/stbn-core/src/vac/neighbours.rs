//! The kernel of a void-and-cluster configuration as rows of integer weights, for code that
//! visits a cell's window directly (the swap polishes with FAST's loss).

use crate::{MAX_AXES, VoidAndCluster};

/// One row of a group's kernel: offsets along the group's axes other than x, then the
/// weights over its x offsets (a single weight if x is not in the group).
#[derive(Debug, Clone)]
struct Row {
    at: [i32; MAX_AXES],
    weights: Vec<i64>,
}

#[derive(Debug, Clone)]
struct Group {
    /// Group axes other than x.
    axes: Vec<usize>,
    has_x: bool,
    x_lo: i32,
    rows: Vec<Row>,
}

/// The kernel as rows of integer weights, with the shape's geometry.
#[derive(Debug, Clone)]
pub(crate) struct Neighbours {
    pub(crate) dims: Vec<usize>,
    strides: Vec<usize>,
    groups: Vec<Group>,
}

impl Neighbours {
    pub(crate) fn new(config: &VoidAndCluster) -> Self {
        let shape = config.shape();
        let groups = config
            .kernel()
            .groups
            .iter()
            .map(|g| {
                let xpos = g.axes.iter().position(|&a| a == 0);
                let x_len = xpos.map_or(1, |p| g.ranges[p].len());
                let mut rows: Vec<Row> = Vec::new();
                for (i, chunk) in g.table.chunks(x_len).enumerate() {
                    let mut rest = i;
                    let mut at = [0i32; MAX_AXES];
                    let mut j = 0;
                    for (k, r) in g.ranges.iter().enumerate() {
                        if Some(k) == xpos {
                            continue;
                        }
                        at[j] = r.lo + (rest % r.len()) as i32;
                        rest /= r.len();
                        j += 1;
                    }
                    if chunk.iter().any(|&w| w > 0) {
                        rows.push(Row {
                            at,
                            weights: chunk.iter().map(|&w| w as i64).collect(),
                        });
                    }
                }
                Group {
                    axes: g.axes.iter().copied().filter(|&a| a != 0).collect(),
                    has_x: xpos.is_some(),
                    x_lo: xpos.map_or(0, |p| g.ranges[p].lo),
                    rows,
                }
            })
            .collect();
        Self {
            dims: shape.dims().to_vec(),
            strides: shape.strides(),
            groups,
        }
    }

    pub(crate) fn coords(&self, mut i: usize) -> [usize; MAX_AXES] {
        let mut c = [0; MAX_AXES];
        for (a, &d) in self.dims.iter().enumerate() {
            c[a] = i % d;
            i /= d;
        }
        c
    }

    /// Calls `f(w, j)` for every cell j of the kernel window of `center` with weight w > 0.
    #[inline(always)]
    pub(crate) fn visit(&self, center: usize, mut f: impl FnMut(i64, usize)) {
        let c = self.coords(center);
        let nx = self.dims[0] as i64;
        for g in &self.groups {
            for row in &g.rows {
                let mut base = center as i64 - c[0] as i64;
                for (j, &ax) in g.axes.iter().enumerate() {
                    let n = self.dims[ax] as i64;
                    let p = (c[ax] as i64 + row.at[j] as i64).rem_euclid(n);
                    base += (p - c[ax] as i64) * self.strides[ax] as i64;
                }
                if !g.has_x {
                    f(row.weights[0], (base + c[0] as i64) as usize);
                    continue;
                }
                let x0 = c[0] as i64 + g.x_lo as i64;
                let len = row.weights.len() as i64;
                if x0 >= 0 && x0 + len <= nx {
                    let s = (base + x0) as usize;
                    for (k, &w) in row.weights.iter().enumerate() {
                        f(w, s + k);
                    }
                } else {
                    for (k, &w) in row.weights.iter().enumerate() {
                        f(w, (base + (x0 + k as i64).rem_euclid(nx)) as usize);
                    }
                }
            }
        }
    }

    /// F(q − p): the weight of cell q in the window of p.
    pub(crate) fn weight(&self, p: usize, q: usize) -> i64 {
        let (cp, cq) = (self.coords(p), self.coords(q));
        let mut w = 0;
        for g in &self.groups {
            let in_group = |a: usize| a == 0 && g.has_x || g.axes.contains(&a);
            if (0..self.dims.len()).any(|a| !in_group(a) && cp[a] != cq[a]) {
                continue;
            }
            let off = |a: usize| {
                let n = self.dims[a] as i64;
                (cq[a] as i64 - cp[a] as i64).rem_euclid(n)
            };
            'rows: for row in &g.rows {
                for (j, &ax) in g.axes.iter().enumerate() {
                    let n = self.dims[ax] as i64;
                    if (row.at[j] as i64).rem_euclid(n) != off(ax) {
                        continue 'rows;
                    }
                }
                if !g.has_x {
                    w += row.weights[0];
                    continue;
                }
                let nx = self.dims[0] as i64;
                for (k, &wk) in row.weights.iter().enumerate() {
                    if (g.x_lo as i64 + k as i64).rem_euclid(nx) == off(0) {
                        w += wk;
                    }
                }
            }
        }
        w
    }
}
