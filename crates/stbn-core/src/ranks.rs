//! Ranks produced by a generator, and their conversion to stored values.

use crate::{CoreError, Shape};

/// Whether ranks run over the whole volume or restart in each XY slice.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RankDomain {
    /// A permutation of `0..N` over all cells.
    Global,
    /// A permutation of `0..W·H` within every XY slice (exactly flat histogram per frame).
    PerSlice,
}

/// A rank per cell, x fastest.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Ranks {
    shape: Shape,
    ranks: Vec<u32>,
    domain: RankDomain,
}

/// Levels from which `(rank + 0.5) / levels` in f32 maps neighbouring ranks to one value.
pub const F32_DISTINCT_LEVELS: usize = 1 << 24;

impl RankDomain {
    /// How many ranks this domain has over `shape`: every cell, or one XY slice's cells.
    pub fn levels(self, shape: &Shape) -> usize {
        match self {
            RankDomain::Global => shape.cells(),
            RankDomain::PerSlice => shape.slice_cells(),
        }
    }

    /// Refuses, before anything is generated, ranks over `shape` that f32 values
    /// `(rank + 0.5) / levels` would not keep distinct (2^24 levels or more).
    pub fn check_f32(self, shape: &Shape) -> Result<(), CoreError> {
        let levels = self.levels(shape);
        if levels >= F32_DISTINCT_LEVELS {
            return Err(CoreError::F32Levels(levels));
        }
        Ok(())
    }
}

impl Ranks {
    /// Wraps ranks; `ranks.len()` must equal the shape's cell count.
    pub fn new(shape: Shape, ranks: Vec<u32>, domain: RankDomain) -> Self {
        assert_eq!(shape.cells(), ranks.len(), "one rank per cell");
        Self {
            shape,
            ranks,
            domain,
        }
    }

    /// The shape.
    pub fn shape(&self) -> &Shape {
        &self.shape
    }

    /// The ranks, x fastest.
    pub fn as_slice(&self) -> &[u32] {
        &self.ranks
    }

    /// Global or per slice.
    pub fn domain(&self) -> RankDomain {
        self.domain
    }

    /// Number of distinct ranks: N, or the cells of one slice.
    pub fn levels(&self) -> usize {
        self.domain.levels(&self.shape)
    }

    /// True if the ranks are a permutation of `0..levels` (in every slice, if per slice).
    pub fn is_permutation(&self) -> bool {
        let l = self.levels();
        self.ranks.chunks(l).all(|chunk| {
            let mut seen = vec![false; l];
            chunk.iter().all(|&r| {
                let r = r as usize;
                r < l && !std::mem::replace(&mut seen[r], true)
            })
        })
    }

    /// Whether [`Self::to_f32`] keeps every rank distinct: below 2^24 levels consecutive
    /// values are more than one f32 step apart in [0.5, 1); from 2^24 on, neighbours round to
    /// the same float (use [`Self::to_f64`] or the ranks themselves).
    pub fn f32_distinct(&self) -> bool {
        self.domain.check_f32(&self.shape).is_ok()
    }

    /// Values `(rank + 0.5) / levels` in (0, 1) in f64: distinct for every mask size.
    pub fn to_f64(&self) -> Vec<f64> {
        let l = self.levels() as f64;
        self.ranks.iter().map(|&r| (r as f64 + 0.5) / l).collect()
    }

    /// Values `(rank + 0.5) / levels` in (0, 1); not distinct from 2^24 levels on
    /// ([`Self::f32_distinct`]).
    pub fn to_f32(&self) -> Vec<f32> {
        let l = self.levels() as f64;
        self.ranks
            .iter()
            .map(|&r| ((r as f64 + 0.5) / l) as f32)
            .collect()
    }

    /// 8-bit values `⌊rank · 256 / levels⌋`.
    pub fn to_u8(&self) -> Vec<u8> {
        let l = self.levels() as u64;
        self.ranks
            .iter()
            .map(|&r| ((r as u64 * 256) / l) as u8)
            .collect()
    }

    /// 16-bit values `⌊rank · 65536 / levels⌋`.
    pub fn to_u16(&self) -> Vec<u16> {
        let l = self.levels() as u64;
        self.ranks
            .iter()
            .map(|&r| ((r as u64 * 65536) / l) as u16)
            .collect()
    }

    /// Re-ranks within each XY slice, keeping the global order: every frame's histogram is
    /// then exactly flat.
    pub fn per_slice(&self) -> Ranks {
        if self.domain == RankDomain::PerSlice {
            return self.clone();
        }
        let s = self.shape.slice_cells();
        let mut out = vec![0u32; self.ranks.len()];
        let mut order: Vec<u32> = Vec::with_capacity(s);
        for (src, dst) in self.ranks.chunks(s).zip(out.chunks_mut(s)) {
            order.clear();
            order.extend(0..s as u32);
            order.sort_unstable_by_key(|&i| src[i as usize]);
            for (rank, &i) in order.iter().enumerate() {
                dst[i as usize] = rank as u32;
            }
        }
        Ranks::new(self.shape.clone(), out, RankDomain::PerSlice)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn value_conversions_follow_the_formulas() {
        let shape = Shape::new(&[4, 2, 2]).unwrap();
        let r = Ranks::new(shape, (0..16).rev().collect(), RankDomain::Global);
        assert!(r.is_permutation());
        assert_eq!(r.to_u8()[0], (15 * 256 / 16) as u8);
        assert_eq!(r.to_u16()[15], 0);
        assert!((r.to_f32()[15] - 0.5 / 16.0).abs() < 1e-7);
        let p = r.per_slice();
        assert!(p.is_permutation());
        assert_eq!(p.levels(), 8);
        // slice 0 holds global ranks 15..8 in order → local 7..0
        assert_eq!(&p.as_slice()[..8], &[7, 6, 5, 4, 3, 2, 1, 0]);
        let mut h = [0u32; 256];
        for v in p.to_u8() {
            h[v as usize] += 1;
        }
        assert!(h.iter().all(|&c| c == 0 || c == 2));
    }

    #[test]
    fn f32_ranks_are_refused_from_2_to_the_24_levels_in_their_domain() {
        let below = Shape::new(&[4096, 4095]).unwrap();
        let at = Shape::new(&[4096, 4096]).unwrap();
        let frames = Shape::new(&[4096, 4095, 2]).unwrap();
        assert_eq!(RankDomain::Global.check_f32(&below), Ok(()));
        assert_eq!(
            RankDomain::Global.check_f32(&at),
            Err(CoreError::F32Levels(1 << 24))
        );
        // Two frames of just under 2^24 cells: too many levels globally, fine per slice.
        assert!(RankDomain::Global.check_f32(&frames).is_err());
        assert_eq!(RankDomain::PerSlice.check_f32(&frames), Ok(()));
        assert_eq!(RankDomain::PerSlice.levels(&frames), 4096 * 4095);
    }
}
