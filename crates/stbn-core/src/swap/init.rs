//! Where the swap optimizer's values start: stratified per slice (NVIDIA's start), or from
//! scalar STBN masks (one for all components through a curve, or one per component).

use super::optimizer::SwapOptimizer;
use super::options::Init;
use crate::CoreError;
use crate::rng::SplitMix64;

impl SwapOptimizer {
    /// Initial values: from a scalar STBN mask, or stratified per slice (per pixel over time
    /// when stratified over time); from the seed.
    pub fn initial_values(&self) -> Vec<f32> {
        let v = match self.init {
            Init::Stbn => self.stbn_values(),
            Init::StbnChannels => self.stbn_channel_values(),
            Init::Stratified => return self.stratified_values(),
        };
        v.unwrap_or_else(|_| self.stratified_values())
    }

    fn scalar_ranks(&self, stream: u64) -> Result<crate::Ranks, CoreError> {
        crate::VoidAndClusterBuilder::new(self.shape.dims())
            .groups(self.groups.clone())
            .sigma(&self.sigma)
            .seed(SplitMix64::new(self.seed, 0x5A_1000 + stream).next_u64())
            .build()?
            .generate(&mut crate::Silent)
    }

    fn stbn_channel_values(&self) -> Result<Vec<f32>, CoreError> {
        let d = self.space.dim();
        let n = self.shape.cells();
        let mut out = vec![0f32; n * d];
        let mut rng = SplitMix64::new(self.seed, 0x5A_0004);
        for c in 0..d {
            let ranks = self.scalar_ranks(c as u64)?;
            for (i, &r) in ranks.as_slice().iter().enumerate() {
                let t = (r as f64 + rng.next_f64()) / n as f64;
                out[i * d + c] = (2.0 * t - 1.0) as f32;
            }
        }
        Ok(out)
    }

    fn stbn_values(&self) -> Result<Vec<f32>, CoreError> {
        let ranks = self.scalar_ranks(0)?;
        let n = self.shape.cells() as f64;
        let mut rng = SplitMix64::new(self.seed, 0x5A_0003);
        let k = self.space.params();
        let order = ((n.log2() / 2.0).ceil() as u32).clamp(1, 12);
        let side = (1u64 << order) as f64;
        let cells = (1u64 << (2 * order)) as f64;
        let mut out = Vec::with_capacity(self.shape.cells() * self.space.dim());
        let mut u = [0f64; 2];
        for &r in ranks.as_slice() {
            let t = (r as f64 + rng.next_f64()) / n;
            if k == 1 {
                u[0] = t;
            } else {
                let d = ((t * cells) as u64).min(cells as u64 - 1);
                let (x, y) = crate::curves::Curve::Hilbert.point(d, order);
                u = [
                    (x as f64 + rng.next_f64()) / side,
                    (y as f64 + rng.next_f64()) / side,
                ];
            }
            self.space.warp_params(&u[..k], &mut out);
        }
        Ok(out)
    }

    fn stratified_values(&self) -> Vec<f32> {
        let d = self.space.dim();
        let n = self.shape.cells();
        let s = self.shape.slice_cells();
        let slices = n / s;
        let mut rng = SplitMix64::new(self.seed, 0x5A_0001);
        if self.stratified_time {
            // Each pixel's sequence over the slices is one stratified set.
            let mut v = vec![0f32; n * d];
            for p in 0..s {
                let seq = self.space.stratified_first(slices, &mut rng);
                for z in 0..slices {
                    v[(z * s + p) * d..(z * s + p + 1) * d]
                        .copy_from_slice(&seq[z * d..(z + 1) * d]);
                }
            }
            v
        } else {
            (0..slices)
                .flat_map(|_| self.space.stratified(s, &mut rng))
                .collect()
        }
    }
}
