//! Quality of vector masks the way FAST judges them: random Heaviside integrands are random
//! half-spaces. For points in [−1, 1]^d: a uniform random unit direction n and an offset o
//! uniform in [−√d, √d], indicator [n·v < o]; for unit vectors a half-space through the
//! origin, [n·v < 0]. The scalar pipelines then run on the indicators.

use rayon::prelude::*;
use stbn_core::VectorMask;
use stbn_core::rng::SplitMix64;
use stbn_core::swap::SampleSpace;

use crate::temporal::{check, curve};
use crate::{
    AnalysisError, GaussianBlur, ScalarMask, TemporalCurve, TemporalParams, xy_low_frequency_ratio,
    z_low_frequency_ratio,
};

/// A family of half-spaces.
#[derive(Debug, Clone, PartialEq)]
pub struct HalfSpaces {
    dim: usize,
    /// Unit normals, `dim` per half-space.
    normals: Vec<f32>,
    /// Offsets (0 for unit-vector spaces).
    offsets: Vec<f32>,
}

impl HalfSpaces {
    /// `count` stratified half-spaces for values of `dim` components: normals stratified on
    /// the circle / sphere (±1 in 1-D), offsets stratified in [−√d, √d] (or 0 when `through_origin`).
    pub fn new(dim: usize, through_origin: bool, count: usize, seed: u64) -> Self {
        let mut rng = SplitMix64::new(seed, 0x4A1F);
        let normals: Vec<f32> = match dim {
            1 => (0..count)
                .map(|i| {
                    if (i + rng.below(2) as usize).is_multiple_of(2) {
                        1.0
                    } else {
                        -1.0
                    }
                })
                .collect(),
            2 => SampleSpace::Circle.stratified(count, &mut rng),
            3 => SampleSpace::Sphere.stratified(count, &mut rng),
            _ => (0..count)
                .flat_map(|_| {
                    // Uniform on S^{d−1}: a normalized Gaussian vector (Box–Muller).
                    let g: Vec<f64> = (0..dim)
                        .map(|_| {
                            let (u, v) = (rng.next_f64().max(1e-300), rng.next_f64());
                            (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
                        })
                        .collect();
                    let n = g.iter().map(|x| x * x).sum::<f64>().sqrt().max(1e-300);
                    g.into_iter().map(move |x| (x / n) as f32)
                })
                .collect(),
        };
        let r = (dim as f64).sqrt();
        let mut offsets: Vec<f32> = (0..count)
            .map(|i| {
                if through_origin {
                    0.0
                } else {
                    (((i as f64 + rng.next_f64()) / count as f64 * 2.0 - 1.0) * r) as f32
                }
            })
            .collect();
        for i in (1..count).rev() {
            offsets.swap(i, rng.below(i as u64 + 1) as usize);
        }
        Self {
            dim,
            normals,
            offsets,
        }
    }

    /// Half-spaces in the family.
    pub fn len(&self) -> usize {
        self.offsets.len()
    }

    /// True if empty.
    pub fn is_empty(&self) -> bool {
        self.offsets.is_empty()
    }

    /// Whether `v` lies in half-space `i`.
    #[inline]
    pub fn contains(&self, i: usize, v: &[f32]) -> bool {
        let n = &self.normals[i * self.dim..(i + 1) * self.dim];
        n.iter().zip(v).map(|(a, b)| a * b).sum::<f32>() < self.offsets[i]
    }

    /// Indicator mask (0/1 values) of half-space `i` over the whole mask.
    pub fn indicator(&self, i: usize, mask: &VectorMask) -> ScalarMask {
        let v = mask
            .values()
            .chunks(mask.channels())
            .map(|c| f32::from(u8::from(self.contains(i, c))))
            .collect();
        ScalarMask::new(mask.dims(), v).expect("same shape")
    }
}

fn family(mask: &VectorMask, through_origin: bool, count: usize, seed: u64) -> HalfSpaces {
    HalfSpaces::new(mask.channels(), through_origin, count, seed)
}

/// FAST's temporal metric on half-space indicators: `params.thresholds` half-spaces, blur σ,
/// EMA α, frames looped; `through_origin` for unit-vector masks.
pub fn halfspace_temporal_metric(
    mask: &VectorMask,
    through_origin: bool,
    params: &TemporalParams,
) -> Result<TemporalCurve, AnalysisError> {
    check(params)?;
    let (w, h) = (mask.dims()[0], mask.dims().get(1).copied().unwrap_or(1));
    let s = w * h;
    let slices = mask.dims().iter().skip(2).product::<usize>();
    let hs = family(mask, through_origin, params.thresholds, params.seed);
    let c = mask.channels();
    let values = mask.values();
    Ok(curve(w, h, params, hs.len(), |i, f, bin| {
        let slice = &values[(f % slices) * s * c..][..s * c];
        for (b, v) in bin.iter_mut().zip(slice.chunks(c)) {
            *b = f32::from(u8::from(hs.contains(i, v)));
        }
    }))
}

/// XY and Z low-frequency ratios of the half-space indicator masks, averaged over `count`
/// half-spaces (1 = white noise).
pub fn halfspace_low_frequency_ratios(
    mask: &VectorMask,
    through_origin: bool,
    count: usize,
    seed: u64,
) -> (Option<f64>, Option<f64>) {
    let hs = family(mask, through_origin, count, seed);
    let r: Vec<(Option<f64>, Option<f64>)> = (0..hs.len())
        .into_par_iter()
        .map(|i| {
            let m = hs.indicator(i, mask);
            (xy_low_frequency_ratio(&m), z_low_frequency_ratio(&m))
        })
        .collect();
    let mean = |v: Vec<f64>| (!v.is_empty()).then(|| v.iter().sum::<f64>() / v.len() as f64);
    (
        mean(r.iter().filter_map(|x| x.0).collect()),
        mean(r.iter().filter_map(|x| x.1).collect()),
    )
}

/// Monte Carlo RMSE of half-space indicators after k frames (k in `frames`, looping), blurred
/// by a Gaussian of `blur_sigma`, against each half-space's measure under the mask's own
/// values (the fraction of all cells inside): the mean over `count` half-spaces.
pub fn halfspace_monte_carlo(
    mask: &VectorMask,
    through_origin: bool,
    count: usize,
    frames: &[usize],
    blur_sigma: f64,
    seed: u64,
) -> Result<Vec<f64>, AnalysisError> {
    if frames.contains(&0) || !(blur_sigma.is_finite() && blur_sigma > 0.0) {
        return Err(AnalysisError::Parameter {
            name: "frames/blur sigma",
            value: blur_sigma,
            expected: "frame counts ≥ 1 and a finite σ > 0",
        });
    }
    let hs = family(mask, through_origin, count, seed);
    let (w, h) = (mask.dims()[0], mask.dims().get(1).copied().unwrap_or(1));
    let s = w * h;
    let c = mask.channels();
    let slices = mask.dims().iter().skip(2).product::<usize>();
    let blur = GaussianBlur::new(blur_sigma);
    let max_k = frames.iter().copied().max().unwrap_or(0);
    let sums: Vec<Vec<f64>> = (0..hs.len())
        .into_par_iter()
        .map(|i| {
            let ind: Vec<f32> = mask
                .values()
                .chunks(c)
                .map(|v| f32::from(u8::from(hs.contains(i, v))))
                .collect();
            let truth = ind.iter().map(|&b| b as f64).sum::<f64>() / ind.len() as f64;
            let mut acc = vec![0f64; s];
            let (mut err, mut out, mut tmp) = (vec![0f32; s], vec![0f32; s], Vec::new());
            let mut res = Vec::with_capacity(frames.len());
            for k in 1..=max_k {
                let z = (k - 1) % slices;
                for (a, &b) in acc.iter_mut().zip(&ind[z * s..(z + 1) * s]) {
                    *a += b as f64;
                }
                if frames.contains(&k) {
                    for (e, &a) in err.iter_mut().zip(&acc) {
                        *e = (a / k as f64 - truth) as f32;
                    }
                    blur.apply(&err, &mut out, w, h, &mut tmp);
                    let mse = out.iter().map(|&v| (v as f64).powi(2)).sum::<f64>() / s as f64;
                    res.push((k, mse.sqrt()));
                }
            }
            frames
                .iter()
                .map(|k| res.iter().find(|r| r.0 == *k).map_or(f64::NAN, |r| r.1))
                .collect()
        })
        .collect();
    Ok((0..frames.len())
        .map(|j| sums.iter().map(|v| v[j]).sum::<f64>() / sums.len() as f64)
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn half_spaces_are_stratified_and_cut_the_cube_fairly() {
        for d in 1..=4 {
            let hs = HalfSpaces::new(d, false, 256, 0);
            assert_eq!(hs.len(), 256);
            for n in hs.normals.chunks(d) {
                let l: f32 = n.iter().map(|x| x * x).sum::<f32>().sqrt();
                assert!((l - 1.0).abs() < 1e-5);
            }
            assert!(hs.offsets.iter().all(|o| o.abs() <= (d as f32).sqrt()));
            // Offsets: one per 1/256 stratum of [−√d, √d].
            let mut strata: Vec<usize> = hs
                .offsets
                .iter()
                .map(|o| ((o / (d as f32).sqrt() + 1.0) / 2.0 * 256.0) as usize)
                .collect();
            strata.sort_unstable();
            strata.dedup();
            assert_eq!(strata.len(), 256, "vec{d}");
        }
        let origin = HalfSpaces::new(3, true, 8, 1);
        assert!(origin.contains(0, &[0.0, 0.0, 0.0]) == (0.0 < 0.0));
    }

    #[test]
    fn blue_vectors_beat_white_vectors() {
        use stbn_core::Silent;
        use stbn_core::swap::SwapOptimizerBuilder;
        let dims = [32, 32, 8];
        let opt = SwapOptimizerBuilder::new(&dims, SampleSpace::Uniform(2))
            .max_swaps(300_000)
            .build()
            .unwrap();
        let blue = opt.optimize(&mut Silent).unwrap().mask;
        let mut rng = SplitMix64::new(5, 0);
        let white = VectorMask::new(
            &dims,
            2,
            (0..32 * 32 * 8 * 2)
                .map(|_| (rng.next_f64() * 2.0 - 1.0) as f32)
                .collect(),
        )
        .unwrap();
        let p = TemporalParams {
            thresholds: 64,
            ..TemporalParams::default()
        };
        let tb = halfspace_temporal_metric(&blue, false, &p).unwrap().score();
        let tw = halfspace_temporal_metric(&white, false, &p)
            .unwrap()
            .score();
        assert!(tb < 0.8 * tw, "blue {tb} white {tw}");
        let (xb, _) = halfspace_low_frequency_ratios(&blue, false, 32, 0);
        let (xw, zw) = halfspace_low_frequency_ratios(&white, false, 32, 0);
        assert!(xb.unwrap() < 0.5 * xw.unwrap());
        assert!((0.8..1.2).contains(&zw.unwrap()), "white Z {zw:?}");
        let mb = halfspace_monte_carlo(&blue, false, 32, &[1, 4], 1.0, 0).unwrap();
        let mw = halfspace_monte_carlo(&white, false, 32, &[1, 4], 1.0, 0).unwrap();
        assert!(mb[0] < mw[0] && mb[1] < mw[1], "{mb:?} {mw:?}");
        assert!(halfspace_monte_carlo(&blue, false, 4, &[0], 1.0, 0).is_err());
    }
}
