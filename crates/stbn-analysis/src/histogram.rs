//! Value histograms per XY slice and over the volume, with flatness and permutation checks.

use crate::{AnalysisError, MaskView};

/// Counts of values in `bins` equal bins over [0, 1).
#[derive(Debug, Clone, PartialEq)]
pub struct Histogram {
    /// Counts over the whole volume.
    pub volume: Vec<u64>,
    /// Counts per XY slice.
    pub per_slice: Vec<Vec<u64>>,
}

impl Histogram {
    /// Histogram of `mask` in `bins` bins; values outside [0, 1) go to the end bins.
    pub fn new<'a>(mask: impl Into<MaskView<'a>>, bins: usize) -> Result<Self, AnalysisError> {
        let mask = mask.into();
        if bins == 0 || bins > 1 << 24 {
            return Err(AnalysisError::Parameter {
                name: "bins",
                value: bins as f64,
                expected: "1 to 16777216",
            });
        }
        let s = mask.slice_cells();
        let per_slice: Vec<Vec<u64>> = mask
            .values()
            .chunks(s)
            .map(|slice| {
                let mut c = vec![0u64; bins];
                for &v in slice {
                    c[bin_of(v, bins)] += 1;
                }
                c
            })
            .collect();
        let mut volume = vec![0u64; bins];
        for c in &per_slice {
            for (v, &x) in volume.iter_mut().zip(c) {
                *v += x;
            }
        }
        Ok(Self { volume, per_slice })
    }

    /// Every bin of the volume holds the same count (to within one where the count does not
    /// divide evenly).
    pub fn volume_flat(&self) -> bool {
        is_flat(&self.volume)
    }

    /// Every slice is flat on its own.
    pub fn slices_flat(&self) -> bool {
        self.per_slice.iter().all(|c| is_flat(c))
    }

    /// Largest relative deviation of a volume bin from the mean count.
    pub fn volume_max_deviation(&self) -> f64 {
        max_deviation(&self.volume)
    }

    /// Largest relative deviation of a bin from the mean count, over all slices.
    pub fn slice_max_deviation(&self) -> f64 {
        self.per_slice
            .iter()
            .map(|c| max_deviation(c))
            .fold(0.0, f64::max)
    }
}

/// Bin of `v` in `bins` equal bins over [0, 1), clamped.
fn bin_of(v: f32, bins: usize) -> usize {
    let b = (v as f64 * bins as f64).floor();
    if b.is_nan() || b < 0.0 {
        0
    } else {
        (b as usize).min(bins - 1)
    }
}

/// All counts equal, or within one of each other when the total does not divide evenly.
pub fn is_flat(counts: &[u64]) -> bool {
    if counts.is_empty() {
        return true;
    }
    let total: u64 = counts.iter().sum();
    let (min, max) = counts
        .iter()
        .fold((u64::MAX, 0), |(lo, hi), &c| (lo.min(c), hi.max(c)));
    let slack = u64::from(!total.is_multiple_of(counts.len() as u64));
    max - min <= slack
}

fn max_deviation(counts: &[u64]) -> f64 {
    let mean = counts.iter().sum::<u64>() as f64 / counts.len() as f64;
    if mean == 0.0 {
        return 0.0;
    }
    counts
        .iter()
        .map(|&c| (c as f64 - mean).abs() / mean)
        .fold(0.0, f64::max)
}

/// The values are exactly the integers 0..n−1, each once.
pub fn is_permutation(values: &[u32]) -> bool {
    let mut seen = vec![false; values.len()];
    for &v in values {
        match seen.get_mut(v as usize) {
            Some(s) if !*s => *s = true,
            _ => return false,
        }
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ScalarMask;

    #[test]
    fn counts_and_flatness() {
        // Two slices of 4: the first flat over 4 bins, the second not.
        let vals = [0.1, 0.3, 0.6, 0.9, 0.1, 0.1, 0.6, 0.9];
        let mask = ScalarMask::new(&[2, 2, 2], vals.to_vec()).unwrap();
        let h = Histogram::new(&mask, 4).unwrap();
        assert_eq!(h.per_slice[0], vec![1, 1, 1, 1]);
        assert_eq!(h.per_slice[1], vec![2, 0, 1, 1]);
        assert_eq!(h.volume, vec![3, 1, 2, 2]);
        assert!(!h.slices_flat() && !h.volume_flat());
        assert!((h.volume_max_deviation() - 0.5).abs() < 1e-12);
        assert!(is_flat(&[3, 2, 3]) && !is_flat(&[4, 2, 3]) && !is_flat(&[3, 2, 4, 3]));
    }

    #[test]
    fn exact_8bit_levels_fall_in_their_own_bins() {
        let v: Vec<u8> = (0..=255).collect();
        let mask = ScalarMask::from_u8(&[16, 16], &v);
        let h = Histogram::new(&mask, 256).unwrap();
        assert!(h.volume.iter().all(|&c| c == 1));
        // Out-of-range and NaN values are clamped, never a panic.
        let odd = ScalarMask::new(&[3], vec![-1.0, 1.0, f32::NAN]).unwrap();
        assert_eq!(Histogram::new(&odd, 2).unwrap().volume, vec![2, 1]);
        assert!(Histogram::new(&odd, 0).is_err());
    }

    #[test]
    fn permutations() {
        assert!(is_permutation(&[2, 0, 1]));
        assert!(!is_permutation(&[2, 0, 2]));
        assert!(!is_permutation(&[3, 0, 1]));
        assert!(is_permutation(&[]));
    }
}
