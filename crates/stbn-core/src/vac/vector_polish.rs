//! FAST's loss for vector values (design notes §4, §11): L = Σ_{i≠j} F(x_i − x_j)·K(v_i, v_j)
//! with K = −‖a − b‖ (vecN) or −(arc length) on the circle and sphere, minimized by the same
//! in-slice swaps as the scalar polish. Vector masks have no void-and-cluster order, so the
//! polish starts from the swap optimizer's initial values (stratified, or from scalar STBN).

use super::neighbours::Neighbours;
use super::polish::{PolishBudget, drive};
use crate::{CoreError, Observer, VectorMask, VoidAndCluster};

/// How far apart two values are in FAST's loss.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ValueDistance {
    /// ‖a − b‖.
    Euclidean,
    /// The angle between unit vectors (arc length on the circle and sphere).
    Arc,
}

impl ValueDistance {
    #[inline(always)]
    fn between(self, a: &[f32], b: &[f32]) -> f64 {
        match self {
            ValueDistance::Euclidean => a
                .iter()
                .zip(b)
                .map(|(x, y)| (*x as f64 - *y as f64).powi(2))
                .sum::<f64>()
                .sqrt(),
            // 2·atan2(‖a − b‖, ‖a + b‖): the angle of unit vectors, well conditioned at 0
            // and π (acos(a·b) is not) and exactly 0 for equal vectors.
            ValueDistance::Arc => {
                let (mut dd, mut ss) = (0f64, 0f64);
                for (x, y) in a.iter().zip(b) {
                    let (x, y) = (*x as f64, *y as f64);
                    dd += (x - y) * (x - y);
                    ss += (x + y) * (x + y);
                }
                2.0 * dd.sqrt().atan2(ss.sqrt())
            }
        }
    }
}

/// What a vector polish returns.
#[derive(Debug, Clone)]
pub struct VectorPolishOutcome {
    /// The polished values (the same vectors, rearranged within slices).
    pub mask: VectorMask,
    /// Swaps proposed.
    pub proposed: u64,
    /// Swaps accepted.
    pub accepted: u64,
    /// Change of L (< 0 when anything was accepted), in kernel units.
    pub loss_change: f64,
}

fn cell(v: &[f32], c: usize, i: usize) -> &[f32] {
    &v[i * c..(i + 1) * c]
}

fn delta(nb: &Neighbours, v: &[f32], c: usize, d: ValueDistance, p: usize, q: usize) -> f64 {
    let (vp, vq) = (cell(v, c, p), cell(v, c, q));
    let sum = |center: usize, a: &[f32], b: &[f32]| {
        let mut s = 0f64;
        nb.visit(center, |w, j| {
            let vj = cell(v, c, j);
            s += w as f64 * (d.between(a, vj) - d.between(b, vj));
        });
        s
    };
    let total = sum(p, vp, vq) + sum(q, vq, vp);
    2.0 * (total - 2.0 * nb.weight(p, q) as f64 * d.between(vp, vq))
}

/// FAST's vector loss by brute force over every ordered pair (for tests: O(N²)).
pub fn vector_fast_loss(config: &VoidAndCluster, mask: &VectorMask, d: ValueDistance) -> f64 {
    let nb = Neighbours::new(config);
    let (v, c) = (mask.values(), mask.channels());
    let n = v.len() / c;
    let mut loss = 0f64;
    for i in 0..n {
        for j in (0..n).filter(|&j| j != i) {
            let w = nb.weight(i, j);
            if w != 0 {
                loss -= w as f64 * d.between(cell(v, c, i), cell(v, c, j));
            }
        }
    }
    loss
}

/// The change of FAST's vector loss if cells `p` and `q` exchanged values.
pub fn vector_swap_delta(
    config: &VoidAndCluster,
    mask: &VectorMask,
    d: ValueDistance,
    p: usize,
    q: usize,
) -> f64 {
    delta(
        &Neighbours::new(config),
        mask.values(),
        mask.channels(),
        d,
        p,
        q,
    )
}

impl VoidAndCluster {
    /// Polishes vector values with FAST's loss under this configuration's kernel (a filter's
    /// self-correlation, or eq. 1's Gaussians); checkpoints go to the observer.
    pub fn polish_vectors(
        &self,
        mask: VectorMask,
        d: ValueDistance,
        budget: &PolishBudget,
        observer: &mut dyn Observer,
    ) -> Result<VectorPolishOutcome, CoreError> {
        if mask.dims() != self.shape().dims() {
            return Err(CoreError::ValueCount {
                values: mask.dims().iter().product(),
                cells: self.shape().cells(),
            });
        }
        let nb = Neighbours::new(self);
        let c = mask.channels();
        let dims = mask.dims().to_vec();
        let mut v = mask.values().to_vec();
        let mut change = 0f64;
        let (proposed, accepted) = drive(&nb.dims, budget, observer, |p, q| {
            let dl = delta(&nb, &v, c, d, p, q);
            if dl < 0.0 {
                for k in 0..c {
                    v.swap(p * c + k, q * c + k);
                }
                change += dl;
            }
            (dl < 0.0).then_some(change)
        })?;
        Ok(VectorPolishOutcome {
            mask: VectorMask::new(&dims, c, v)?,
            proposed,
            accepted,
            loss_change: change,
        })
    }
}
