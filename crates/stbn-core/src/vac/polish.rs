//! A swap polish of scalar ranks with FAST's loss (design notes §11): L = Σ_{i≠j}
//! F(x_i − x_j)·(−|r_i − r_j|) over the generator's own kernel F, exact in integers. Two
//! cells of one slice near each other exchange ranks when that lowers L, so the polish can
//! only improve on void and cluster (its greedy minimizer) and never raises L.

use std::time::{Duration, Instant};

use crate::progress::proceed;
use crate::rng::SplitMix64;
use crate::{CoreError, Event, MAX_AXES, Observer, Ranks, VoidAndCluster};

/// Random stream of the polish's proposals.
const POLISH_STREAM: u64 = 0x0F05_7000;

/// How long to polish and where to look for partners.
#[derive(Debug, Clone, PartialEq)]
pub struct PolishBudget {
    /// Most proposals (`None`: no limit).
    pub swaps: Option<u64>,
    /// Wall-clock budget (`None`: no limit; one of the two must be set).
    pub time: Option<Duration>,
    /// The partner of a cell is in its slice, at most this far in x and in y.
    pub radius: usize,
    /// Seed of the proposals: with a swap budget, the same seed gives the same ranks.
    pub seed: u64,
    /// Time between checkpoints sent to the observer.
    pub checkpoint_every: Duration,
}

impl Default for PolishBudget {
    fn default() -> Self {
        Self {
            swaps: None,
            time: Some(Duration::from_secs(30)),
            radius: 4,
            seed: 0,
            checkpoint_every: Duration::from_millis(250),
        }
    }
}

/// What a polish returns.
#[derive(Debug, Clone)]
pub struct PolishOutcome {
    /// The polished ranks (the same values, rearranged within slices).
    pub ranks: Ranks,
    /// Swaps proposed.
    pub proposed: u64,
    /// Swaps accepted.
    pub accepted: u64,
    /// Change of L (≤ 0), in the kernel's fixed-point units × rank differences.
    pub loss_change: i64,
}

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
struct Neighbours {
    dims: Vec<usize>,
    strides: Vec<usize>,
    groups: Vec<Group>,
}

impl Neighbours {
    fn new(config: &VoidAndCluster) -> Self {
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

    fn coords(&self, mut i: usize) -> [usize; MAX_AXES] {
        let mut c = [0; MAX_AXES];
        for (a, &d) in self.dims.iter().enumerate() {
            c[a] = i % d;
            i /= d;
        }
        c
    }

    /// Σ over the kernel window of `center` of w·(|a − r_j| − |b − r_j|).
    fn sum(&self, r: &[u32], center: usize, a: i64, b: i64) -> i64 {
        let c = self.coords(center);
        let nx = self.dims[0] as i64;
        let mut total = 0i64;
        for g in &self.groups {
            for row in &g.rows {
                let mut base = center as i64 - c[0] as i64;
                for (j, &ax) in g.axes.iter().enumerate() {
                    let n = self.dims[ax] as i64;
                    let p = (c[ax] as i64 + row.at[j] as i64).rem_euclid(n);
                    base += (p - c[ax] as i64) * self.strides[ax] as i64;
                }
                let term = |v: u32| (a - v as i64).abs() - (b - v as i64).abs();
                if !g.has_x {
                    total += row.weights[0] * term(r[(base + c[0] as i64) as usize]);
                    continue;
                }
                let x0 = c[0] as i64 + g.x_lo as i64;
                let len = row.weights.len() as i64;
                if x0 >= 0 && x0 + len <= nx {
                    let s = (base + x0) as usize;
                    total += row
                        .weights
                        .iter()
                        .zip(&r[s..s + len as usize])
                        .map(|(&w, &v)| w * term(v))
                        .sum::<i64>();
                } else {
                    for (k, &w) in row.weights.iter().enumerate() {
                        let x = (x0 + k as i64).rem_euclid(nx);
                        total += w * term(r[(base + x) as usize]);
                    }
                }
            }
        }
        total
    }

    /// F(q − p): the weight of cell q in the window of p.
    fn weight(&self, p: usize, q: usize) -> i64 {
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

    /// The change of L if cells p and q exchanged ranks.
    fn delta(&self, r: &[u32], p: usize, q: usize) -> i64 {
        let (rp, rq) = (r[p] as i64, r[q] as i64);
        let d = (rp - rq).abs();
        let w = self.weight(p, q);
        // L = −Σ F|Δr| over ordered pairs: the windows of p and q, less their own pair.
        2 * (self.sum(r, p, rp, rq) + self.sum(r, q, rq, rp) - 2 * w * d)
    }
}

/// FAST's loss of `ranks` under the generator's kernel, by brute force over every ordered
/// pair of cells, F looked up in the kernel's tables (for tests: O(N²)).
pub fn fast_loss(config: &VoidAndCluster, ranks: &[u32]) -> i128 {
    let dims = config.shape().dims();
    let coords = |mut i: usize| -> Vec<i64> {
        dims.iter()
            .map(|&d| {
                let c = (i % d) as i64;
                i /= d;
                c
            })
            .collect()
    };
    let n = ranks.len();
    let mut loss = 0i128;
    for i in 0..n {
        let ci = coords(i);
        for j in (0..n).filter(|&j| j != i) {
            let cj = coords(j);
            let mut f = 0i128;
            for g in &config.kernel().groups {
                if (0..dims.len()).any(|a| !g.axes.contains(&a) && ci[a] != cj[a]) {
                    continue;
                }
                let d: Vec<i32> = g
                    .axes
                    .iter()
                    .zip(&g.ranges)
                    .map(|(&a, r)| {
                        let size = dims[a] as i64;
                        ((cj[a] - ci[a] - r.lo as i64).rem_euclid(size) + r.lo as i64) as i32
                    })
                    .collect();
                if let Some(k) = g.index(&d) {
                    f += g.table[k] as i128;
                }
            }
            loss -= f * (ranks[i] as i128 - ranks[j] as i128).abs();
        }
    }
    loss
}

/// The change of FAST's loss if cells `p` and `q` exchanged ranks (what the polish uses).
pub fn swap_delta(config: &VoidAndCluster, ranks: &[u32], p: usize, q: usize) -> i64 {
    Neighbours::new(config).delta(ranks, p, q)
}

impl VoidAndCluster {
    /// Polishes `ranks` (from [`VoidAndCluster::generate`]) with swaps that lower FAST's loss
    /// under this configuration's kernel; checkpoints go to the observer, which may cancel.
    pub fn polish(
        &self,
        ranks: Ranks,
        budget: &PolishBudget,
        observer: &mut dyn Observer,
    ) -> Result<PolishOutcome, CoreError> {
        if budget.swaps.is_none() && budget.time.is_none() {
            return Err(CoreError::InvalidParameter(
                "a polish needs a swap budget or a time budget".into(),
            ));
        }
        if ranks.shape() != self.shape() {
            return Err(CoreError::ValueCount {
                values: ranks.shape().cells(),
                cells: self.shape().cells(),
            });
        }
        let nb = Neighbours::new(self);
        let domain = ranks.domain();
        let shape = ranks.shape().clone();
        let mut r = ranks.as_slice().to_vec();
        let (w, h) = (nb.dims[0], nb.dims.get(1).copied().unwrap_or(1));
        let s = w * h;
        let rad = budget.radius.max(1) as i64;
        let mut rng = SplitMix64::new(budget.seed, POLISH_STREAM);
        let start = Instant::now();
        let mut next = budget.checkpoint_every;
        let (mut proposed, mut accepted, mut change) = (0u64, 0u64, 0i64);
        let span = (2 * rad + 1) as u64;
        loop {
            if budget.swaps.is_some_and(|n| proposed >= n) {
                break;
            }
            if proposed % 256 == 0 {
                let elapsed = start.elapsed();
                let out_of_time = budget.time.is_some_and(|t| elapsed >= t);
                if elapsed >= next || out_of_time {
                    proceed(observer.event(Event::Checkpoint {
                        elapsed,
                        swaps: proposed,
                        accepted,
                        energy: change as f64,
                    }))?;
                    next = elapsed + budget.checkpoint_every;
                }
                if out_of_time {
                    break;
                }
            }
            proposed += 1;
            let p = rng.below(r.len() as u64) as usize;
            let (x, y) = ((p % s) % w, (p % s) / w);
            let dx = rng.below(span) as i64 - rad;
            let dy = rng.below(span) as i64 - rad;
            let qx = (x as i64 + dx).rem_euclid(w as i64) as usize;
            let qy = (y as i64 + dy).rem_euclid(h as i64) as usize;
            let q = p - p % s + qy * w + qx;
            if q == p {
                continue;
            }
            let d = nb.delta(&r, p, q);
            if d < 0 {
                r.swap(p, q);
                accepted += 1;
                change += d;
            }
        }
        proceed(observer.event(Event::Checkpoint {
            elapsed: start.elapsed(),
            swaps: proposed,
            accepted,
            energy: change as f64,
        }))?;
        Ok(PolishOutcome {
            ranks: Ranks::new(shape, r, domain),
            proposed,
            accepted,
            loss_change: change,
        })
    }
}
