//! Live analysis during a generation: the DFT planes and the radial spectrum of the pattern
//! (or the ranks) so far, for the views that are open. One analysis runs at a time, on the
//! live pool; the next starts only when its cost allows ([`next_live_start`]: at most
//! [`crate::budget::LIVE_SHARE`] of a core). What is analysed is thinned, not the
//! generator's work: each DFT averages at most [`LIVE_CELLS`] cells of evenly spaced planes
//! (2 of the 64 XY slices of 256×256×64). The last results stay shown until new ones arrive.

use std::collections::BTreeSet;
use std::time::{Duration, Instant};

use crossbeam_channel::{Receiver, bounded};
use serde::{Deserialize, Serialize};
use stbn_analysis::{Profile, plane_spectrum};
use stbn_core::ScalarMask;

use crate::budget::{CpuTotal, Wake, next_live_start, thread_cpu};
use crate::generation::Generation;

/// How old the live slice's snapshot may get (the analyses' snapshots refresh it too).
const SLICE_EVERY: Duration = Duration::from_millis(500);

/// How long before the next analysis is due its snapshot is asked for.
const SNAPSHOT_AHEAD: Duration = Duration::from_millis(150);

/// Cells of the planes one live DFT averages, at most.
pub const LIVE_CELLS: usize = 1 << 17;

/// What the live views analyse.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum LiveView {
    /// 1 where a cell is ranked, 0 elsewhere: the point set at the current threshold.
    Pattern,
    /// The ranks given so far, as grey levels; unranked cells apart.
    Ranks,
}

/// What an open view needs while a generation runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum LiveWant {
    /// The live slice (fresh snapshots).
    Slice,
    /// The DFT magnitude of the planes over two axes.
    Dft([usize; 2]),
    /// The radial spectrum and autocorrelation of XY planes.
    Spectrum,
}

/// One plane's DFT image.
pub struct LiveDft {
    /// Its axes.
    pub axes: [usize; 2],
    /// Width and height.
    pub size: [usize; 2],
    /// 8-bit log magnitude, DC centred.
    pub pixels: Vec<u8>,
    /// Planes averaged (of all there are).
    pub planes: (usize, usize),
}

/// Results of the latest live analysis.
#[derive(Default)]
pub struct LiveResults {
    /// DFT images by plane.
    pub dft: Vec<LiveDft>,
    /// Radial power and autocorrelation of XY planes.
    pub spectrum: Option<(Profile, Profile)>,
    /// Cells ranked in the snapshot analysed, and in all.
    pub ranked: (usize, usize),
    /// Counts results (textures refresh when it changes).
    pub version: u64,
}

struct Computed {
    results: LiveResults,
    cost: Duration,
    ended: Instant,
}

/// The live analyses of the running generation.
#[derive(Default)]
pub struct Live {
    pending: Option<Receiver<Computed>>,
    /// The latest results.
    pub results: LiveResults,
    next_start: Option<Instant>,
    /// Snapshot version and view of the last analysis started.
    taken: Option<(u64, LiveView)>,
    /// What the views asked for in the last frame.
    wants: BTreeSet<LiveWant>,
    /// Analyses started (for tests and the status line).
    pub refreshes: u64,
    /// When the last results arrived, and the longest wait for new ones since the first
    /// analysis started.
    last_result: Option<Instant>,
    /// See `last_result`.
    pub longest_gap: Duration,
    /// CPU time the live analyses took, in all.
    pub cpu: CpuTotal,
}

impl Live {
    /// Analyses finished.
    pub fn finished(&self) -> u64 {
        self.results.version
    }

    /// Forgets everything (a new generation starts).
    pub fn reset(&mut self) {
        let cpu = self.cpu.clone();
        *self = Self {
            cpu,
            ..Self::default()
        };
    }

    /// An open view needs `w` (asked every frame it is drawn).
    pub fn want(&mut self, w: LiveWant) {
        self.wants.insert(w);
    }

    /// Whether an analysis is running.
    pub fn busy(&self) -> bool {
        self.pending.is_some()
    }

    /// Takes finished results, asks `g` for a snapshot when one will be needed, and starts
    /// the next analysis when it is due; never blocks.
    pub fn update(&mut self, g: &Generation, view: LiveView, wake: &Wake) {
        let now = Instant::now();
        if let Some(done) = self.pending.as_ref().and_then(|rx| rx.try_recv().ok()) {
            self.pending = None;
            let version = self.results.version + 1;
            self.results = LiveResults {
                version,
                ..done.results
            };
            self.next_start = Some(next_live_start(done.ended, done.cost));
            if let Some(t) = self.last_result {
                self.longest_gap = self.longest_gap.max(done.ended.duration_since(t));
            }
            self.last_result = Some(done.ended);
        }
        let wants = std::mem::take(&mut self.wants);
        let analyses: Vec<LiveWant> = wants
            .iter()
            .copied()
            .filter(|w| *w != LiveWant::Slice)
            .collect();
        let due = self.pending.is_none() && self.next_start.is_none_or(|t| now >= t);
        // Ask early enough that the snapshot is here when the analysis is due.
        let soon =
            self.pending.is_none() && self.next_start.is_none_or(|t| now + SNAPSHOT_AHEAD >= t);
        let stale_slice = wants.contains(&LiveWant::Slice)
            && g.snapshot_at
                .is_none_or(|t| now.duration_since(t) >= SLICE_EVERY);
        let fresh = g.snapshot.is_some() && self.taken != Some((g.snapshot_version, view));
        // The first snapshot makes the views live; later ones are asked for when needed.
        let first = g.snapshot.is_none();
        if (soon && !analyses.is_empty() && !fresh) || stale_slice || first {
            g.want_snapshot();
        }
        if !(due && fresh && !analyses.is_empty()) {
            return;
        }
        let Some(snapshot) = g.snapshot.clone() else {
            return;
        };
        let dims = g.dims.clone();
        let (tx, rx) = bounded(1);
        let (cpu, wake) = (self.cpu.clone(), wake.clone());
        crate::priority::live().spawn(move || {
            let t = thread_cpu();
            let results = analyse(&snapshot, &dims, view, &analyses);
            let cost = thread_cpu().saturating_sub(t);
            cpu.add(cost);
            let ended = Instant::now();
            let _ = tx.send(Computed {
                results,
                cost,
                ended,
            });
            wake.soon();
        });
        self.pending = Some(rx);
        self.taken = Some((g.snapshot_version, view));
        self.refreshes += 1;
        self.last_result.get_or_insert(now);
    }
}

/// The live analyses `wants` of the ranks so far.
fn analyse(ranks: &[u32], dims: &[usize], view: LiveView, wants: &[LiveWant]) -> LiveResults {
    let n = ranks.len();
    let ranked = ranks.iter().filter(|&&r| r != u32::MAX).count();
    let value = |r: u32| -> f32 {
        match (view, r == u32::MAX) {
            (LiveView::Pattern, unranked) => f32::from(u8::from(!unranked)),
            (LiveView::Ranks, true) => 1.0,
            (LiveView::Ranks, false) => ((r as f64 + 0.5) / n as f64) as f32,
        }
    };
    let mut planes: Vec<[usize; 2]> = wants
        .iter()
        .filter_map(|w| match w {
            LiveWant::Dft(a) => Some(*a),
            LiveWant::Spectrum => Some([0, 1]),
            LiveWant::Slice => None,
        })
        .collect();
    planes.sort();
    planes.dedup();
    let mut out = LiveResults {
        ranked: (ranked, n),
        ..LiveResults::default()
    };
    for axes in planes {
        let t = thinned(dims, ranks, axes, value);
        let used = t.planes;
        let Ok(s) = ScalarMask::new(&t.dims, t.values) else {
            continue;
        };
        let Ok(spectrum) = plane_spectrum(&s, axes) else {
            continue;
        };
        if axes == [0, 1] && wants.contains(&LiveWant::Spectrum) {
            out.spectrum = Some((spectrum.radial(), spectrum.radial_autocorrelation()));
        }
        if wants.contains(&LiveWant::Dft(axes)) {
            out.dft.push(LiveDft {
                axes,
                size: spectrum.size,
                pixels: spectrum.image_u8(),
                planes: used,
            });
        }
    }
    out
}

/// A mask of some of the planes of another.
pub struct Thinned {
    /// Its axis sizes.
    pub dims: Vec<usize>,
    /// Its values.
    pub values: Vec<f32>,
    /// Planes kept, and in all.
    pub planes: (usize, usize),
}

/// The mask that keeps `axes` whole and some indices of the other axes, at most
/// [`LIVE_CELLS`] cells, with `value` of each rank: evenly spaced indices, except along x
/// (the fastest axis), where a run of neighbours is read a cache line at a time.
pub fn thinned(
    dims: &[usize],
    ranks: &[u32],
    axes: [usize; 2],
    value: impl Fn(u32) -> f32,
) -> Thinned {
    let plane = dims[axes[0]] * dims[axes[1]];
    let others: Vec<usize> = (0..dims.len()).filter(|a| !axes.contains(a)).collect();
    let all: usize = others.iter().map(|&a| dims[a]).product();
    let budget = (LIVE_CELLS / plane.max(1)).max(1);
    let per_axis = if others.is_empty() {
        1
    } else {
        ((budget as f64).powf(1.0 / others.len() as f64).floor() as usize).max(1)
    };
    // Kept indices along every axis but x; x keeps 0..nx.
    let kept: Vec<Vec<usize>> = (0..dims.len())
        .map(|a| {
            let d = dims[a];
            if axes.contains(&a) || d <= per_axis || a == 0 {
                (0..d.min(if axes.contains(&a) { d } else { per_axis })).collect()
            } else {
                (0..per_axis).map(|i| i * d / per_axis).collect()
            }
        })
        .collect();
    let sub: Vec<usize> = kept.iter().map(Vec::len).collect();
    let mut strides = vec![1usize; dims.len()];
    for k in 1..dims.len() {
        strides[k] = strides[k - 1] * dims[k - 1];
    }
    let nx = sub[0];
    let rows: usize = sub[1..].iter().product();
    let mut values = Vec::with_capacity(nx * rows);
    // Every row of x: an odometer over the kept indices of the other axes.
    let mut idx = vec![0usize; dims.len()];
    for _ in 0..rows {
        let base: usize = (1..dims.len()).map(|a| kept[a][idx[a]] * strides[a]).sum();
        values.extend(ranks[base..base + nx].iter().map(|&r| value(r)));
        for a in 1..dims.len() {
            idx[a] += 1;
            if idx[a] < sub[a] {
                break;
            }
            idx[a] = 0;
        }
    }
    Thinned {
        planes: (values.len() / plane.max(1), all),
        dims: sub,
        values,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn thinning_keeps_the_plane_axes_whole_and_spaces_the_others_evenly() {
        let dims = [4usize, 3, 5, 2];
        let ranks: Vec<u32> = (0..120).collect();
        let t = thinned(&dims, &ranks, [0, 1], |r| r as f32);
        // 12 cells a plane, 10 planes: all fit.
        assert_eq!((t.dims.as_slice(), t.planes), (&dims[..], (10, 10)));
        assert_eq!(t.values[119], 119.0);
        // Planes of 2^16 cells: 2 of 64 kept, z = 0 and 32.
        let dims = [256usize, 256, 64];
        let ranks: Vec<u32> = (0..256 * 256 * 64).collect();
        let t = thinned(&dims, &ranks, [0, 1], |r| r as f32);
        assert_eq!((t.dims, t.planes), (vec![256, 256, 2], (2, 64)));
        assert_eq!(t.values[256 * 256 + 7], (32 * 256 * 256 + 7) as f32);
        // XZ keeps x and z whole, 8 of the 256 rows, evenly spaced.
        let t = thinned(&dims, &ranks, [0, 2], |r| r as f32);
        assert_eq!((t.dims.clone(), t.planes.0), (vec![256, 8, 64], 8));
        assert_eq!(t.values[256], (32 * 256) as f32);
        // YZ keeps y and z whole and a run of 8 neighbouring columns (cache lines).
        let t = thinned(&dims, &ranks, [1, 2], |r| r as f32);
        assert_eq!((t.dims.clone(), t.planes.0), (vec![8, 256, 64], 8));
        assert_eq!(t.values[7 + 8 * 3], (7 + 3 * 256) as f32);
        assert_eq!(t.values[8 * 256], (256 * 256) as f32);
    }

    #[test]
    fn a_thinned_dft_of_uniform_planes_equals_the_full_one() {
        // Every z slice is the same: averaging some of them is averaging all.
        let dims = [32usize, 32, 64];
        let slice: Vec<u32> = (0..32 * 32).map(|i| (i * 7919 % 1024) as u32).collect();
        let ranks: Vec<u32> = (0..64).flat_map(|_| slice.iter().copied()).collect();
        let value = |r: u32| r as f32 / 1024.0;
        let full = ScalarMask::new(&dims, ranks.iter().map(|&r| value(r)).collect()).unwrap();
        let t = thinned(&dims, &ranks, [0, 1], value);
        assert_eq!(t.planes.0, 64, "a small plane keeps all");
        let small = [256usize, 256, 16];
        let big: Vec<u32> = (0..16)
            .flat_map(|_| (0..65536u32).map(|i| i * 31 % 65536))
            .collect();
        let t2 = thinned(&small, &big, [0, 1], |r| r as f32 / 65536.0);
        assert_eq!(t2.planes.0, 2);
        let a = plane_spectrum(&ScalarMask::new(&t2.dims, t2.values).unwrap(), [0, 1]).unwrap();
        let whole: Vec<f32> = big.iter().map(|&r| r as f32 / 65536.0).collect();
        let b = plane_spectrum(&ScalarMask::new(&small, whole).unwrap(), [0, 1]).unwrap();
        assert_eq!(a.image_u8(), b.image_u8());
        let c = plane_spectrum(&ScalarMask::new(&t.dims, t.values).unwrap(), [0, 1]).unwrap();
        let d = plane_spectrum(&full, [0, 1]).unwrap();
        assert_eq!(c.image_u8(), d.image_u8());
    }
}
