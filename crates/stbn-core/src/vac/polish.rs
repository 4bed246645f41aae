//! A swap polish of scalar ranks with FAST's loss (design notes §11): L = Σ_{i≠j}
//! F(x_i − x_j)·(−|r_i − r_j|) over the generator's own kernel F, exact in integers. Two
//! cells of one slice near each other exchange ranks when that lowers L, so the polish can
//! only improve on void and cluster (its greedy minimizer) and never raises L.

use std::time::{Duration, Instant};

use super::neighbours::Neighbours;
use crate::progress::proceed;
use crate::rng::SplitMix64;
use crate::{CoreError, Event, Observer, Ranks, VoidAndCluster};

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

/// Σ over the window of `center` of w·(|a − r_j| − |b − r_j|).
fn sum(nb: &Neighbours, r: &[u32], center: usize, a: i64, b: i64) -> i64 {
    let mut total = 0i64;
    nb.visit(center, |w, j| {
        let v = r[j] as i64;
        total += w * ((a - v).abs() - (b - v).abs());
    });
    total
}

/// The change of L if cells p and q exchanged ranks.
fn delta(nb: &Neighbours, r: &[u32], p: usize, q: usize) -> i64 {
    let (rp, rq) = (r[p] as i64, r[q] as i64);
    let d = (rp - rq).abs();
    let w = nb.weight(p, q);
    // L = −Σ F|Δr| over ordered pairs: the windows of p and q, less their own pair.
    2 * (sum(nb, r, p, rp, rq) + sum(nb, r, q, rq, rp) - 2 * w * d)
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
    delta(&Neighbours::new(config), ranks, p, q)
}

/// The proposal loop shared by the polishes: a random cell and a partner in its slice at
/// most `radius` away in x and y; `try_swap(p, q)` swaps if that lowers the loss and returns
/// the loss change so far, or `None` if it did not swap. Returns (proposed, accepted).
pub(crate) fn drive(
    dims: &[usize],
    budget: &PolishBudget,
    observer: &mut dyn Observer,
    mut try_swap: impl FnMut(usize, usize) -> Option<f64>,
) -> Result<(u64, u64), CoreError> {
    if budget.swaps.is_none() && budget.time.is_none() {
        return Err(CoreError::InvalidParameter(
            "a polish needs a swap budget or a time budget".into(),
        ));
    }
    let n: usize = dims.iter().product();
    let (w, h) = (dims[0], dims.get(1).copied().unwrap_or(1));
    let s = w * h;
    let rad = budget.radius.max(1) as i64;
    let span = (2 * rad + 1) as u64;
    let mut rng = SplitMix64::new(budget.seed, POLISH_STREAM);
    let start = Instant::now();
    let mut next = budget.checkpoint_every;
    let (mut proposed, mut accepted, mut change) = (0u64, 0u64, 0f64);
    let mut checkpoint = |proposed, accepted, change| {
        proceed(observer.event(Event::Checkpoint {
            elapsed: start.elapsed(),
            swaps: proposed,
            accepted,
            energy: change,
        }))
    };
    loop {
        if budget.swaps.is_some_and(|m| proposed >= m) {
            break;
        }
        if proposed % 256 == 0 {
            let elapsed = start.elapsed();
            let out_of_time = budget.time.is_some_and(|t| elapsed >= t);
            if elapsed >= next || out_of_time {
                checkpoint(proposed, accepted, change)?;
                next = elapsed + budget.checkpoint_every;
            }
            if out_of_time {
                break;
            }
        }
        proposed += 1;
        let p = rng.below(n as u64) as usize;
        let (x, y) = ((p % s) % w, (p % s) / w);
        let qx = (x as i64 + rng.below(span) as i64 - rad).rem_euclid(w as i64) as usize;
        let qy = (y as i64 + rng.below(span) as i64 - rad).rem_euclid(h as i64) as usize;
        let q = p - p % s + qy * w + qx;
        if q != p
            && let Some(c) = try_swap(p, q)
        {
            accepted += 1;
            change = c;
        }
    }
    checkpoint(proposed, accepted, change)?;
    Ok((proposed, accepted))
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
        let mut change = 0i64;
        let (proposed, accepted) = drive(&nb.dims, budget, observer, |p, q| {
            let d = delta(&nb, &r, p, q);
            if d < 0 {
                r.swap(p, q);
                change += d;
            }
            (d < 0).then_some(change as f64)
        })?;
        Ok(PolishOutcome {
            ranks: Ranks::new(shape, r, domain),
            proposed,
            accepted,
            loss_change: change,
        })
    }
}
