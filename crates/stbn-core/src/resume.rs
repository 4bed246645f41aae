//! Where a long run stands, so that it can be stopped and continued to the same bytes.
//!
//! A generator whose observer [wants a state](crate::Observer::wants_state) sends one as
//! [`Event::State`](crate::Event::State) at its next safe point; handing it back to
//! [`VoidAndCluster::resume`](crate::VoidAndCluster::resume) or
//! [`SwapOptimizer::resume`](crate::swap::SwapOptimizer::resume) with the same configuration
//! continues the run exactly where it stood. The states are opaque (serializable with the
//! `serde` feature) and checked against the configuration before use.

use std::time::Duration;

use crate::CoreError;
use crate::swap::Checkpoint;

/// Bytes per cell a void-and-cluster state adds while it is saved (its copies of both
/// phases' words and the ranks, and one array's encoding at a time), beyond
/// [`crate::BYTES_PER_CELL`].
pub const STATE_BYTES_PER_CELL: u64 = 16;

/// A void-and-cluster run during phases 1 to 3 (after the initial pattern's relaxation).
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct VacState {
    /// Phase 1's removal order of the initial pattern so far.
    #[cfg_attr(feature = "serde", serde(with = "le_bytes"))]
    pub(crate) order: Vec<u32>,
    /// Phase 1's cell words while it runs; empty once it has finished.
    #[cfg_attr(feature = "serde", serde(with = "le_bytes"))]
    pub(crate) phase1: Vec<u32>,
    /// Phase 2/3's cell words (`on << 31 | energy`).
    #[cfg_attr(feature = "serde", serde(with = "le_bytes"))]
    pub(crate) words: Vec<u32>,
    /// Ranks given so far by phases 2/3 (`u32::MAX` elsewhere).
    #[cfg_attr(feature = "serde", serde(with = "le_bytes"))]
    pub(crate) ranks: Vec<u32>,
    /// The next rank phases 2/3 give.
    pub(crate) next_rank: u64,
    /// Whether phase 3's energy shift has been applied.
    pub(crate) second_half: bool,
}

impl VacState {
    /// Ranks given so far, of `cells()`.
    pub fn done(&self) -> u64 {
        self.next_rank
    }

    /// Whether phase 1 (removing the initial pattern's cells, on its own thread) had finished.
    pub fn phase1_complete(&self) -> bool {
        self.phase1.is_empty()
    }

    /// Cells of the mask.
    pub fn cells(&self) -> u64 {
        self.words.len() as u64
    }

    /// Checks the state against a run of `n` cells whose initial pattern has `ones` cells and
    /// whose energies are at most `max_energy`, so that continuing it can neither panic nor
    /// give anything but a permutation.
    pub(crate) fn check(&self, n: usize, ones: usize, max_energy: u64) -> Result<(), CoreError> {
        let bad = |what: String| Err(CoreError::Resume(what));
        if self.words.len() != n || self.ranks.len() != n {
            return bad(format!(
                "it holds {} cells, this run has {n}",
                self.words.len()
            ));
        }
        let next = self.next_rank;
        if next < ones as u64 || next > n as u64 {
            return bad(format!("next rank {next}; expected {ones} to {n}"));
        }
        let bound = 2 * max_energy;
        let on = |w: u32| w >> 31 == 1;
        let energy_ok = |w: u32| u64::from(w & !(1 << 31)) <= bound;
        // The initial pattern: cells on in phase 2's words that phases 2/3 have not ranked.
        let mut given = vec![false; n];
        let mut pattern = vec![false; n];
        for (c, (&w, &r)) in self.words.iter().zip(&self.ranks).enumerate() {
            if r != u32::MAX {
                if (r as u64) < ones as u64 || r as u64 >= next || !on(w) {
                    return bad(format!(
                        "cell {c} has rank {r}; expected {ones} to {}",
                        next - 1
                    ));
                }
                if std::mem::replace(&mut given[(r as u64 - ones as u64) as usize], true) {
                    return bad(format!("rank {r} is given twice"));
                }
            } else {
                pattern[c] = on(w);
            }
            if !energy_ok(w) {
                return bad(format!("cell {c}'s energy word {w:#x} is out of range"));
            }
        }
        if pattern.iter().filter(|&&p| p).count() != ones {
            return bad(format!("its initial pattern is not of {ones} cells"));
        }
        if given[..(next as usize - ones)].iter().any(|g| !g) {
            return bad("a rank below the next rank is missing".into());
        }
        let mut removed = vec![false; n];
        for &c in &self.order {
            if c as usize >= n
                || !pattern[c as usize]
                || std::mem::replace(&mut removed[c as usize], true)
            {
                return bad(format!(
                    "removed cell {c} is not in the initial pattern, or repeated"
                ));
            }
        }
        match (self.phase1.len(), self.order.len()) {
            (0, k) if k == ones => Ok(()),
            (0, k) => bad(format!(
                "phase 1 removed {k} of {ones} cells but left no words"
            )),
            (len, _) if len != n => bad(format!("phase 1 holds {len} cells, this run has {n}")),
            (_, k) if k >= ones => bad("phase 1 is complete but left its words".into()),
            _ => {
                for (c, &w) in self.phase1.iter().enumerate() {
                    if on(w) != (pattern[c] && !removed[c]) || !energy_ok(w) {
                        return bad(format!("phase 1's word {w:#x} of cell {c} is inconsistent"));
                    }
                }
                Ok(())
            }
        }
    }
}

/// A swap optimization between two proposals.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct SwapState {
    #[cfg_attr(feature = "serde", serde(with = "le_bytes"))]
    pub(crate) values: Vec<f32>,
    #[cfg_attr(feature = "serde", serde(with = "le_bytes"))]
    pub(crate) local: Vec<f64>,
    pub(crate) energy: f64,
    pub(crate) rng: u64,
    pub(crate) proposed: u64,
    pub(crate) accepted: u64,
    pub(crate) temperature: Option<f64>,
    pub(crate) trace: Vec<Checkpoint>,
    pub(crate) elapsed: Duration,
    pub(crate) next_checkpoint: Duration,
}

impl SwapState {
    /// Swaps proposed so far.
    pub fn proposed(&self) -> u64 {
        self.proposed
    }

    /// Time spent so far (earlier sessions included).
    pub fn elapsed(&self) -> Duration {
        self.elapsed
    }

    /// Checks the state against a run of `n` cells of `d` components.
    pub(crate) fn check(&self, n: usize, d: usize) -> Result<(), CoreError> {
        let bad = |what: String| Err(CoreError::Resume(what));
        if self.values.len() != n * d || self.local.len() != n {
            return bad(format!(
                "it holds {} values and {} energies, this run has {n} cells of {d} components",
                self.values.len(),
                self.local.len()
            ));
        }
        if let Some(i) = self.values.iter().position(|v| !v.is_finite()) {
            return bad(format!("value {i} is {}", self.values[i]));
        }
        if !self.energy.is_finite() || self.local.iter().any(|e| !e.is_finite()) {
            return bad("an energy is not finite".into());
        }
        if self.accepted > self.proposed || self.temperature.is_some_and(|t| !t.is_finite()) {
            return bad("its counters are inconsistent".into());
        }
        Ok(())
    }
}

/// The state of either generator.
#[derive(Debug, Clone, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum ResumeState {
    /// Void and cluster (scalar masks, filter-adapted ones included).
    VoidAndCluster(VacState),
    /// Swap optimization (vector masks).
    Swap(SwapState),
}

impl ResumeState {
    /// Work done and in all, in the generator's units (ranks; swaps proposed, 0 in all when
    /// the budget is not a count).
    pub fn progress(&self) -> (u64, u64) {
        match self {
            ResumeState::VoidAndCluster(s) => (s.done(), s.cells()),
            ResumeState::Swap(s) => (s.proposed, 0),
        }
    }
}

/// Arrays of numbers as one little-endian byte string.
#[cfg(feature = "serde")]
mod le_bytes {
    use serde::{Deserializer, Serializer, de::Error};

    /// A number of fixed width.
    pub trait Le: Sized {
        const WIDTH: usize;
        fn put(&self, out: &mut Vec<u8>);
        fn get(b: &[u8]) -> Self;
    }

    macro_rules! le {
        ($($t:ty),*) => {$(
            impl Le for $t {
                const WIDTH: usize = std::mem::size_of::<$t>();
                fn put(&self, out: &mut Vec<u8>) {
                    out.extend_from_slice(&self.to_le_bytes());
                }
                fn get(b: &[u8]) -> Self {
                    <$t>::from_le_bytes(b.try_into().expect("chunks of the width"))
                }
            }
        )*};
    }
    le!(u32, f32, f64);

    pub fn serialize<T: Le, S: Serializer>(v: &[T], s: S) -> Result<S::Ok, S::Error> {
        let mut out = Vec::with_capacity(v.len() * T::WIDTH);
        for x in v {
            x.put(&mut out);
        }
        s.serialize_bytes(&out)
    }

    pub fn deserialize<'de, T: Le, D: Deserializer<'de>>(d: D) -> Result<Vec<T>, D::Error> {
        let b: serde_bytes::ByteBuf = serde::Deserialize::deserialize(d)?;
        if !b.len().is_multiple_of(T::WIDTH) {
            return Err(D::Error::custom(format!(
                "an array of {} bytes is not one of {}-byte numbers",
                b.len(),
                T::WIDTH
            )));
        }
        Ok(b.chunks_exact(T::WIDTH).map(T::get).collect())
    }
}
