//! The masks the paper compares STBN against (design notes §5), with the same shape, seed and
//! observer as the void-and-cluster generator. Each produces a [`ScalarMask`] of any shape;
//! the axes after y are frames (slices, in order).

pub mod golden;
mod patterns;

pub use patterns::{bayer_index, ign};

use std::time::Instant;

use crate::progress::proceed;
use crate::rng::SplitMix64;
use crate::{CoreError, Event, Flow, Observer, ScalarMask, Shape, VoidAndClusterBuilder};

/// Which baseline.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum BaselineKind {
    /// Seeded uniform values, independent per pixel and frame.
    White,
    /// A separate 2-D void-and-cluster mask per frame (seeds derived from the master seed).
    Independent2d,
    /// One 2-D blue noise mask animated by the golden ratio, exactly (fixed point).
    Golden,
    /// The same in f32 as shaders write it: drifts after tens of thousands of frames.
    GoldenNaive,
    /// The same with the frame index taken modulo a period: restarts every `period` frames.
    GoldenMod {
        /// Frames before the sequence restarts.
        period: u64,
    },
    /// Interleaved gradient noise, animated per frame (Jimenez 2014).
    Ign,
    /// A 2ⁿ × 2ⁿ Bayer matrix tiled over each frame, the same in every frame.
    Bayer,
    /// The Bayer matrix with a golden-ratio value offset per frame (exact).
    BayerOffset,
}

impl BaselineKind {
    /// Name used on the command line and in manifests.
    pub fn name(self) -> &'static str {
        match self {
            BaselineKind::White => "white",
            BaselineKind::Independent2d => "indep2d",
            BaselineKind::Golden => "golden",
            BaselineKind::GoldenNaive => "golden-naive",
            BaselineKind::GoldenMod { .. } => "golden-mod",
            BaselineKind::Ign => "ign",
            BaselineKind::Bayer => "bayer",
            BaselineKind::BayerOffset => "bayer-offset",
        }
    }
}

/// Default restart period of [`BaselineKind::GoldenMod`]: short enough to show within a
/// 64-frame analysis.
pub const DEFAULT_GOLDEN_PERIOD: u64 = 32;

/// A validated baseline configuration.
#[derive(Debug, Clone)]
pub struct Baseline {
    shape: Shape,
    kind: BaselineKind,
    seed: u64,
    sigma: f64,
    first_frame: u64,
    bayer_order: u32,
}

/// Builds a [`Baseline`]; every setting is checked in [`BaselineBuilder::build`].
#[derive(Debug, Clone)]
pub struct BaselineBuilder {
    dims: Vec<usize>,
    kind: BaselineKind,
    seed: u64,
    sigma: f64,
    first_frame: u64,
    bayer_order: Option<u32>,
}

impl BaselineBuilder {
    /// A baseline of `kind` with axis sizes `dims` (x first).
    pub fn new(dims: &[usize], kind: BaselineKind) -> Self {
        Self {
            dims: dims.to_vec(),
            kind,
            seed: 0,
            sigma: crate::DEFAULT_SIGMA,
            first_frame: 0,
            bayer_order: None,
        }
    }

    /// Master seed (white noise, the 2-D blue noise masks).
    pub fn seed(mut self, seed: u64) -> Self {
        self.seed = seed;
        self
    }

    /// σ of the 2-D void-and-cluster masks (independent 2D and golden ratio).
    pub fn sigma(mut self, sigma: f64) -> Self {
        self.sigma = sigma;
        self
    }

    /// Frame index of the first slice (animated kinds), e.g. 2³² to look far ahead.
    pub fn first_frame(mut self, frame: u64) -> Self {
        self.first_frame = frame;
        self
    }

    /// Bayer matrix size 2ⁿ (default: the largest that fits the smaller of x and y).
    pub fn bayer_order(mut self, order: u32) -> Self {
        self.bayer_order = Some(order);
        self
    }

    /// Checks the settings.
    pub fn build(self) -> Result<Baseline, CoreError> {
        let shape = Shape::new(&self.dims)?;
        if !(self.sigma.is_finite() && self.sigma > 0.0) {
            return Err(CoreError::InvalidSigma {
                axis: 'x',
                value: self.sigma,
            });
        }
        if let BaselineKind::GoldenMod { period: 0 } = self.kind {
            return Err(CoreError::InvalidParameter(
                "golden-ratio period 0; expected a period of at least 1 frame".into(),
            ));
        }
        let (w, h) = slice_size(&shape);
        let fits = usize::BITS - 1 - w.min(h).leading_zeros();
        let bayer_order = match self.bayer_order {
            Some(o) if o > 12 => {
                return Err(CoreError::InvalidParameter(format!(
                    "Bayer order {o}; expected 0 to 12 (matrices up to 4096x4096)"
                )));
            }
            Some(o) => o,
            None => fits.min(12),
        };
        // Golden ratio and independent 2D need a valid 2-D void-and-cluster configuration.
        if matches!(
            self.kind,
            BaselineKind::Independent2d
                | BaselineKind::Golden
                | BaselineKind::GoldenNaive
                | BaselineKind::GoldenMod { .. }
        ) {
            self.slice_generator(&shape, 0).build()?;
        }
        Ok(Baseline {
            shape,
            kind: self.kind,
            seed: self.seed,
            sigma: self.sigma,
            first_frame: self.first_frame,
            bayer_order,
        })
    }

    fn slice_generator(&self, shape: &Shape, seed: u64) -> VoidAndClusterBuilder {
        VoidAndClusterBuilder::new(&shape.dims()[..shape.ndim().min(2)])
            .sigma(&[self.sigma])
            .seed(seed)
    }
}

fn slice_size(shape: &Shape) -> (usize, usize) {
    let d = shape.dims();
    (d[0], d.get(1).copied().unwrap_or(1))
}

/// Observes a 2-D generation inside a baseline: forwards cancellation only.
struct Inner<'a> {
    outer: &'a mut dyn Observer,
    done: u64,
    total: u64,
}

impl Observer for Inner<'_> {
    fn event(&mut self, event: Event<'_>) -> Flow {
        match event {
            Event::Progress { done, .. } => self.outer.event(Event::Progress {
                done: self.done + done,
                total: self.total,
            }),
            _ => Flow::Continue,
        }
    }
}

impl Baseline {
    /// The mask's shape.
    pub fn shape(&self) -> &Shape {
        &self.shape
    }

    /// Which baseline.
    pub fn kind(&self) -> BaselineKind {
        self.kind
    }

    /// Master seed.
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// σ of the 2-D masks.
    pub fn sigma(&self) -> f64 {
        self.sigma
    }

    /// Frame index of the first slice.
    pub fn first_frame(&self) -> u64 {
        self.first_frame
    }

    /// Bayer matrix order n (size 2ⁿ).
    pub fn bayer_order(&self) -> u32 {
        self.bayer_order
    }

    /// Seed of the 2-D mask of slice `i` (independent 2D; the golden ratio uses slice 0).
    pub fn slice_seed(&self, i: u64) -> u64 {
        SplitMix64::new(self.seed, 0x00B1_0000 + i).next_u64()
    }

    /// Computes the mask. Progress counts cells; the observer may cancel between slices.
    pub fn generate(&self, observer: &mut dyn Observer) -> Result<ScalarMask, CoreError> {
        let start = Instant::now();
        let n = self.shape.cells();
        let (w, h) = slice_size(&self.shape);
        let s = w * h;
        let slices = n / s;
        let total = n as u64;
        proceed(observer.event(Event::Started { total }))?;
        let mut values = Vec::with_capacity(n);
        let base = match self.kind {
            BaselineKind::Golden | BaselineKind::GoldenNaive | BaselineKind::GoldenMod { .. } => {
                Some(self.slice_2d(0, observer, 0, total)?)
            }
            _ => None,
        };
        let mut rng = SplitMix64::new(self.seed, 0x000A_117E);
        for z in 0..slices {
            let frame = self.first_frame.wrapping_add(z as u64);
            match self.kind {
                BaselineKind::White => values
                    .extend((0..s).map(|_| (rng.next_u64() >> 40) as f32 / (1u32 << 24) as f32)),
                BaselineKind::Independent2d => {
                    values.extend(self.slice_2d(z as u64, observer, (z * s) as u64, total)?)
                }
                BaselineKind::Golden => {
                    values.extend(base.iter().flatten().map(|&v| golden::exact(v, frame)))
                }
                BaselineKind::GoldenNaive => {
                    values.extend(base.iter().flatten().map(|&v| golden::naive(v, frame)))
                }
                BaselineKind::GoldenMod { period } => values.extend(
                    base.iter()
                        .flatten()
                        .map(|&v| golden::modulo(v, frame, period)),
                ),
                BaselineKind::Ign => {
                    values.extend((0..s).map(|i| ign(i % w, i / w, frame)));
                }
                BaselineKind::Bayer | BaselineKind::BayerOffset => {
                    let o = self.bayer_order;
                    let m = 1usize << o;
                    let levels = (1u64 << (2 * o)) as f64;
                    values.extend((0..s).map(|i| {
                        let b = bayer_index(i % w % m, i / w % m, o);
                        let v = (b as f64 + 0.5) / levels;
                        if self.kind == BaselineKind::Bayer {
                            v as f32
                        } else {
                            golden::fixed_to_f32(golden::exact_fixed(golden::to_fixed(v), frame))
                        }
                    }));
                }
            }
            proceed(observer.event(Event::Progress {
                done: ((z + 1) * s) as u64,
                total,
            }))?;
        }
        proceed(observer.event(Event::Finished {
            elapsed: start.elapsed(),
        }))?;
        ScalarMask::new(self.shape.dims(), values)
    }

    /// One 2-D void-and-cluster mask as values (rank + 0.5)/N.
    fn slice_2d(
        &self,
        i: u64,
        observer: &mut dyn Observer,
        done: u64,
        total: u64,
    ) -> Result<Vec<f32>, CoreError> {
        let dims = &self.shape.dims()[..self.shape.ndim().min(2)];
        let ranks = VoidAndClusterBuilder::new(dims)
            .sigma(&[self.sigma])
            .seed(self.slice_seed(i))
            .build()?
            .generate(&mut Inner {
                outer: observer,
                done,
                total,
            })?;
        Ok(ranks.to_f32())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Silent;

    fn make(dims: &[usize], kind: BaselineKind) -> ScalarMask {
        BaselineBuilder::new(dims, kind)
            .seed(3)
            .build()
            .unwrap()
            .generate(&mut Silent)
            .unwrap()
    }

    const ALL: [BaselineKind; 8] = [
        BaselineKind::White,
        BaselineKind::Independent2d,
        BaselineKind::Golden,
        BaselineKind::GoldenNaive,
        BaselineKind::GoldenMod { period: 4 },
        BaselineKind::Ign,
        BaselineKind::Bayer,
        BaselineKind::BayerOffset,
    ];

    #[test]
    fn every_kind_fills_any_shape_with_values_in_range() {
        for kind in ALL {
            for dims in [
                &[16usize, 12, 5][..],
                &[7, 3],
                &[9],
                &[4, 4, 2, 3],
                &[1, 1, 3],
            ] {
                let m = make(dims, kind);
                assert_eq!(m.dims(), dims);
                assert!(
                    m.values().iter().all(|v| (0.0..1.0).contains(v)),
                    "{kind:?} {dims:?}"
                );
                assert_eq!(m, make(dims, kind), "{kind:?} is deterministic");
            }
        }
    }

    #[test]
    fn kinds_do_what_they_say() {
        let dims = [16, 16, 6];
        let s = 256;
        // Independent 2D: every slice a permutation of the 2-D levels, slices differ.
        let ind = make(&dims, BaselineKind::Independent2d);
        for z in 0..6 {
            let mut r: Vec<u32> = ind.values()[z * s..(z + 1) * s]
                .iter()
                .map(|v| (v * 256.0) as u32)
                .collect();
            r.sort_unstable();
            assert_eq!(r, (0..256).collect::<Vec<_>>());
        }
        assert_ne!(ind.values()[..s], ind.values()[s..2 * s]);
        // Golden: slice k = frac(slice 0 + k φ⁻¹).
        let g = make(&dims, BaselineKind::Golden);
        for i in 0..s {
            let want = (g.values()[i] as f64 + 3.0 * 0.618_033_988_749_895).fract();
            assert!((g.values()[3 * s + i] as f64 - want).abs() < 1e-6);
        }
        // Golden mod 4 restarts at frame 4.
        let gm = make(&dims, BaselineKind::GoldenMod { period: 4 });
        assert_eq!(gm.values()[..s], gm.values()[4 * s..5 * s]);
        // Bayer: static, a permutation of 16×16 levels; the offset form moves by φ⁻¹.
        let b = make(&dims, BaselineKind::Bayer);
        assert_eq!(b.values()[..s], b.values()[5 * s..]);
        let bo = make(&dims, BaselineKind::BayerOffset);
        assert!((bo.values()[s] as f64 - (b.values()[0] as f64 + 0.618_034).fract()).abs() < 1e-5);
        // White: no two slices alike, mean ≈ 0.5.
        let w = make(&[64, 64, 4], BaselineKind::White);
        let mean = w.values().iter().map(|&v| v as f64).sum::<f64>() / w.values().len() as f64;
        assert!((mean - 0.5).abs() < 0.01);
    }

    #[test]
    fn bad_settings_are_refused_and_cancel_stops() {
        let b = |k| BaselineBuilder::new(&[8, 8, 2], k);
        assert!(b(BaselineKind::GoldenMod { period: 0 }).build().is_err());
        assert!(b(BaselineKind::Bayer).bayer_order(13).build().is_err());
        assert!(b(BaselineKind::Golden).sigma(0.0).build().is_err());
        assert!(
            BaselineBuilder::new(&[0, 8], BaselineKind::White)
                .build()
                .is_err()
        );
        let mut cancel = |_: Event<'_>| Flow::Cancel;
        let r = b(BaselineKind::Independent2d)
            .build()
            .unwrap()
            .generate(&mut cancel);
        assert!(matches!(r, Err(CoreError::Cancelled)));
    }
}
