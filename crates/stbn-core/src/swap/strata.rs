//! Stratification over time (supplement §4.3): each pixel's histogram over the slices, and
//! whether a swap keeps it as stratified as before.

use super::SampleSpace;
use crate::Shape;

/// Per-pixel temporal histograms for stratification over time: the slices' count of strata
/// of the value space, each pixel ideally visiting each once.
pub(super) struct Strata {
    s: usize,
    bins: usize,
    /// counts[pixel * bins + stratum]
    counts: Vec<u16>,
    space: SampleSpace,
}

impl Strata {
    /// The histograms of `values` on `shape`, strata of `space`'s first parameter.
    pub(super) fn new<const D: usize>(
        shape: &Shape,
        space: &SampleSpace,
        values: &[[f32; D]],
    ) -> Self {
        let s = shape.slice_cells();
        let bins = (shape.cells() / s).max(1);
        let mut st = Self {
            s,
            bins,
            counts: vec![0; s * bins],
            space: space.clone(),
        };
        for (i, v) in values.iter().enumerate() {
            let b = st.bin(v);
            st.counts[(i % s) * bins + b] += 1;
        }
        st
    }

    /// Stratum of a value: the first component's (or angle's) position in `bins` equal parts.
    fn bin(&self, v: &[f32]) -> usize {
        let t = match self.space {
            SampleSpace::Circle => {
                ((v[1] as f64).atan2(v[0] as f64) / std::f64::consts::TAU).rem_euclid(1.0)
            }
            SampleSpace::Sphere => ((v[2] as f64 + 1.0) / 2.0).clamp(0.0, 1.0),
            SampleSpace::Hemisphere => (v[2] as f64 * v[2] as f64).clamp(0.0, 1.0),
            _ => ((v[0] as f64 + 1.0) / 2.0).clamp(0.0, 1.0),
        };
        ((t * self.bins as f64) as usize).min(self.bins - 1)
    }

    /// Σ over the pixel's strata of (count − 1)²: 0 when perfectly stratified.
    fn badness(&self, pixel: usize, extra: Option<(usize, usize)>) -> i64 {
        let c = &self.counts[pixel * self.bins..(pixel + 1) * self.bins];
        c.iter()
            .enumerate()
            .map(|(b, &k)| {
                let mut k = k as i64;
                if let Some((out, inn)) = extra {
                    k += i64::from(b == inn) - i64::from(b == out);
                }
                (k - 1) * (k - 1)
            })
            .sum()
    }

    pub(super) fn allows<const D: usize>(&self, values: &[[f32; D]], p: usize, q: usize) -> bool {
        let (pp, pq) = (p % self.s, q % self.s);
        if pp == pq {
            return true;
        }
        let (bp, bq) = (self.bin(&values[p]), self.bin(&values[q]));
        if bp == bq {
            return true;
        }
        let before = self.badness(pp, None) + self.badness(pq, None);
        let after = self.badness(pp, Some((bp, bq))) + self.badness(pq, Some((bq, bp)));
        after <= before
    }

    /// Updates the histograms after `p` and `q` exchanged values.
    pub(super) fn swapped<const D: usize>(&mut self, values: &[[f32; D]], p: usize, q: usize) {
        let (pp, pq) = (p % self.s, q % self.s);
        if pp == pq {
            return;
        }
        let now_p = self.bin(&values[p]);
        let now_q = self.bin(&values[q]);
        let b = self.bins;
        self.counts[pp * b + now_q] -= 1;
        self.counts[pp * b + now_p] += 1;
        self.counts[pq * b + now_p] -= 1;
        self.counts[pq * b + now_q] += 1;
    }
}
