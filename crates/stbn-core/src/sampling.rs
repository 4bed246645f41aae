//! Reading masks the way renderers do (design notes §6): toroidal lookups, several values per
//! pixel by advancing z or at R2-sequence offsets, point sets, and sparse sampling.

use crate::{CoreError, ScalarMask, VectorMask};

/// The plastic constant g, root of x³ = x + 1: the R2 sequence steps by (1/g, 1/g²).
pub const PLASTIC: f64 = 1.324_717_957_244_746;

/// Flat index of pixel (x, y) in frame `frame` of a mask of `dims`: x and y wrap (negative
/// coordinates too), frames loop over the slices.
pub fn toroidal_index(dims: &[usize], x: i64, y: i64, frame: u64) -> usize {
    let w = dims[0];
    let h = dims.get(1).copied().unwrap_or(1);
    let slices: usize = dims.iter().skip(2).product();
    let xi = x.rem_euclid(w as i64) as usize;
    let yi = y.rem_euclid(h as i64) as usize;
    let z = (frame % slices as u64) as usize;
    (z * h + yi) * w + xi
}

/// Pixel offsets of the first `n` points of the R2 sequence on a W×H tile:
/// offset_i = frac(i·(1/g, 1/g²))·(W, H), rounded down; offset 0 is (0, 0).
pub fn r2_offsets(n: usize, w: usize, h: usize) -> Vec<(usize, usize)> {
    let (a1, a2) = (1.0 / PLASTIC, 1.0 / (PLASTIC * PLASTIC));
    (0..n)
        .map(|i| {
            let (fx, fy) = ((i as f64 * a1).fract(), (i as f64 * a2).fract());
            (
                ((fx * w as f64) as usize).min(w - 1),
                ((fy * h as f64) as usize).min(h - 1),
            )
        })
        .collect()
}

/// Where the i-th of `n` values of a pixel comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Spread {
    /// Consecutive slices: value i of frame k reads slice k·n + i (progressive, correlated).
    AdvanceZ,
    /// The same slice at R2 offsets: nearly independent values (e.g. RGB dithering).
    R2,
}

fn source(dims: &[usize], x: i64, y: i64, frame: u64, n: usize, spread: Spread) -> Vec<usize> {
    let (w, h) = (dims[0], dims.get(1).copied().unwrap_or(1));
    match spread {
        Spread::AdvanceZ => (0..n as u64)
            .map(|i| toroidal_index(dims, x, y, frame.wrapping_mul(n as u64).wrapping_add(i)))
            .collect(),
        Spread::R2 => r2_offsets(n, w, h)
            .into_iter()
            .map(|(ox, oy)| toroidal_index(dims, x + ox as i64, y + oy as i64, frame))
            .collect(),
    }
}

impl ScalarMask {
    /// The value at pixel (x, y) of `frame`, tiled in x and y and looped over frames.
    pub fn at(&self, x: i64, y: i64, frame: u64) -> f32 {
        self.values()[toroidal_index(self.dims(), x, y, frame)]
    }

    /// `n` values for pixel (x, y) of `frame`.
    pub fn samples(&self, x: i64, y: i64, frame: u64, n: usize, spread: Spread) -> Vec<f32> {
        source(self.dims(), x, y, frame, n, spread)
            .into_iter()
            .map(|i| self.values()[i])
            .collect()
    }
}

impl VectorMask {
    /// The vector at pixel (x, y) of `frame`, tiled in x and y and looped over frames.
    pub fn at(&self, x: i64, y: i64, frame: u64) -> &[f32] {
        self.cell(toroidal_index(self.dims(), x, y, frame))
    }

    /// `n` vectors for pixel (x, y) of `frame`.
    pub fn samples(&self, x: i64, y: i64, frame: u64, n: usize, spread: Spread) -> Vec<&[f32]> {
        source(self.dims(), x, y, frame, n, spread)
            .into_iter()
            .map(|i| self.cell(i))
            .collect()
    }
}

/// Pixels (x, y) with value below `threshold`, one list per XY slice.
pub fn point_sets(mask: &ScalarMask, threshold: f32) -> Vec<Vec<(u32, u32)>> {
    let w = mask.dims()[0];
    mask.values()
        .chunks(mask.slice_cells())
        .map(|slice| {
            slice
                .iter()
                .enumerate()
                .filter(|(_, v)| **v < threshold)
                .map(|(i, _)| ((i % w) as u32, (i / w) as u32))
                .collect()
        })
        .collect()
}

/// Cells below `threshold` over space-time, as coordinates (x, y, z, …).
pub fn space_time_points(mask: &ScalarMask, threshold: f32) -> Vec<Vec<usize>> {
    let dims = mask.dims();
    mask.values()
        .iter()
        .enumerate()
        .filter(|(_, v)| **v < threshold)
        .map(|(mut i, _)| {
            dims.iter()
                .map(|&d| {
                    let c = i % d;
                    i /= d;
                    c
                })
                .collect()
        })
        .collect()
}

/// Result of [`sparse_sampling`].
#[derive(Debug, Clone, PartialEq)]
pub struct SparseCoverage {
    /// Pixels sampled in each frame.
    pub per_frame: Vec<u64>,
    /// Fraction of all pixels sampled at least once after 1, 2, … frames.
    pub coverage: Vec<f64>,
}

/// Supplement fig. 16: frame k samples pixel p iff `importance[p] > mask(p, k)`; frames loop
/// over the slices. `importance` holds one value in [0, 1] per XY pixel.
pub fn sparse_sampling(
    mask: &ScalarMask,
    importance: &[f32],
    frames: usize,
) -> Result<SparseCoverage, CoreError> {
    let s = mask.slice_cells();
    if importance.len() != s {
        return Err(CoreError::ValueCount {
            values: importance.len(),
            cells: s,
        });
    }
    let mut seen = vec![false; s];
    let mut covered = 0u64;
    let mut out = SparseCoverage {
        per_frame: Vec::with_capacity(frames),
        coverage: Vec::with_capacity(frames),
    };
    for k in 0..frames {
        let z = k % mask.slices();
        let slice = &mask.values()[z * s..(z + 1) * s];
        let mut count = 0;
        for ((seen, &f), &v) in seen.iter_mut().zip(importance).zip(slice) {
            if f > v {
                count += 1;
                if !*seen {
                    *seen = true;
                    covered += 1;
                }
            }
        }
        out.per_frame.push(count);
        out.coverage.push(covered as f64 / s as f64);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Silent, VoidAndClusterBuilder};

    fn torus(a: (usize, usize), b: (usize, usize), n: usize) -> f64 {
        let dx = a.0.abs_diff(b.0).min(n - a.0.abs_diff(b.0)) as f64;
        let dy = a.1.abs_diff(b.1).min(n - a.1.abs_diff(b.1)) as f64;
        dx.hypot(dy)
    }

    #[test]
    fn r2_offsets_for_three_values_are_far_apart() {
        let o = r2_offsets(3, 128, 128);
        assert_eq!(o[0], (0, 0));
        for i in 0..3 {
            for j in 0..i {
                let d = torus(o[i], o[j], 128);
                assert!(d >= 0.3 * 128.0, "offsets {i} and {j}: {d:.1} pixels apart");
            }
        }
        assert_eq!(PLASTIC.powi(3), PLASTIC + 1.0);
    }

    #[test]
    fn lookups_wrap_in_both_directions_and_loop_frames() {
        let dims = [4, 3, 2];
        let m = ScalarMask::new(&dims, (0..24).map(|i| i as f32 / 24.0).collect()).unwrap();
        assert_eq!(m.at(0, 0, 0), 0.0);
        assert_eq!(m.at(-1, 0, 0), m.at(3, 0, 0));
        assert_eq!(m.at(-5, -4, 0), m.at(3, 2, 0));
        assert_eq!(m.at(i64::MIN, 0, 0), m.at(0, 0, 0));
        assert_eq!(m.at(1, 1, 3), m.at(1, 1, 1));
        assert_eq!(m.at(1, 1, 1), 17.0 / 24.0);
        assert_eq!(m.at(2, 1, u64::MAX), m.at(2, 1, 1));
        // Advancing z: value i of frame k is slice 2k + i.
        assert_eq!(
            m.samples(1, 1, 0, 2, Spread::AdvanceZ),
            [5.0 / 24.0, 17.0 / 24.0]
        );
        // R2: offset 0 is the pixel itself.
        assert_eq!(m.samples(1, 1, 0, 3, Spread::R2)[0], m.at(1, 1, 0));
        let v = VectorMask::new(&[2, 1], 2, vec![0.1, 0.2, 0.3, 0.4]).unwrap();
        assert_eq!(v.at(-1, 5, 7), &[0.3, 0.4]);
        assert_eq!(v.samples(0, 0, 0, 2, Spread::AdvanceZ).len(), 2);
    }

    #[test]
    fn flat_slices_give_exact_point_counts() {
        let ranks = VoidAndClusterBuilder::new(&[16, 16, 4])
            .build()
            .unwrap()
            .generate(&mut Silent)
            .unwrap()
            .per_slice();
        let m = ScalarMask::from_ranks(&ranks);
        for (t, want) in [(0.25f32, 64usize), (0.5, 128), (0.1, 26)] {
            let sets = point_sets(&m, t);
            assert!(sets.iter().all(|p| p.len() == want), "t {t}");
            assert_eq!(space_time_points(&m, t).len(), 4 * want);
        }
        let pts = space_time_points(&m, 0.01);
        assert!(pts.iter().all(|p| p.len() == 3 && p[0] < 16 && p[2] < 4));
    }

    #[test]
    fn sparse_sampling_with_stbn_covers_more_than_white_noise() {
        let dims = [32, 32, 16];
        let m = ScalarMask::from_ranks(
            &VoidAndClusterBuilder::new(&dims)
                .build()
                .unwrap()
                .generate(&mut Silent)
                .unwrap()
                .per_slice(),
        );
        let mut rng = crate::rng::SplitMix64::new(1, 0);
        let white = ScalarMask::new(
            &dims,
            (0..32 * 32 * 16).map(|_| rng.next_f64() as f32).collect(),
        )
        .unwrap();
        let f = vec![0.125f32; 1024];
        let a = sparse_sampling(&m, &f, 8).unwrap();
        let b = sparse_sampling(&white, &f, 8).unwrap();
        assert!(a.per_frame.iter().all(|&c| c == 128));
        assert!(a.coverage[7] > b.coverage[7] + 0.1, "{a:?} {b:?}");
        assert!(a.coverage.windows(2).all(|w| w[0] <= w[1]));
        assert!(sparse_sampling(&m, &f[1..], 8).is_err());
    }
}
