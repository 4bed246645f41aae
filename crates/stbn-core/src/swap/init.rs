//! Where the swap optimizer's values start: stratified per slice (NVIDIA's start), or from
//! scalar STBN masks (one for all components through a curve, or one per component).

use std::time::Instant;

use super::optimizer::SwapOptimizer;
use super::options::Init;
use crate::rng::SplitMix64;
use crate::{CoreError, Event, Flow, Observer, Ranks};

/// Cancels a void-and-cluster run once it has passed `at`, or is projected to end after it:
/// from a twentieth of its ranks on, at the rate since its first ranks (the initial pattern
/// before them is not ranking).
struct Deadline {
    at: Instant,
    /// The first progress: when, and how many ranks were done.
    first: Option<(Instant, u64)>,
}

impl Observer for Deadline {
    fn event(&mut self, event: Event<'_>) -> Flow {
        let now = Instant::now();
        let late = match event {
            Event::Progress { done, total } if done > 0 => {
                let (t0, d0) = *self.first.get_or_insert((now, done));
                let ranked = done.saturating_sub(d0);
                ranked * 20 >= total
                    && now + (now - t0).mul_f64((total - done) as f64 / ranked as f64) > self.at
            }
            _ => false,
        };
        if late || now > self.at {
            Flow::Cancel
        } else {
            Flow::Continue
        }
    }
}

impl SwapOptimizer {
    /// Initial values: from a scalar STBN mask, or stratified per slice (per pixel over time
    /// when stratified over time); from the seed.
    pub fn initial_values(&self) -> Vec<f32> {
        self.values_by(None).0
    }

    /// Initial values, and the start they took: the configured one, or where the void and
    /// cluster behind it is projected to end after `deadline`, a cheaper one — shifted
    /// copies of one STBN mask instead of one mask per component, stratified values where
    /// not even one mask fits (or void and cluster fails). The builder has already turned
    /// starts a space cannot take into stratified ones.
    pub(super) fn values_by(&self, deadline: Option<Instant>) -> (Vec<f32>, Init) {
        let stratified = || (self.stratified_values(), Init::Stratified);
        if self.init == Init::Stratified {
            return stratified();
        }
        let begun = Instant::now();
        let Ok(first) = self.scalar_ranks(0, deadline) else {
            return stratified();
        };
        let d = self.space.dim();
        if matches!(self.init, Init::StbnChannels | Init::StbnShifted) {
            // Every further channel is projected to take what the first took.
            let each = begun.elapsed();
            let fits = self.init == Init::StbnChannels
                && deadline.is_none_or(|t| Instant::now() + each * (d as u32 - 1) <= t);
            let mut channels = vec![first.as_slice().to_vec()];
            while fits && channels.len() < d {
                match self.scalar_ranks(channels.len() as u64, deadline) {
                    Ok(r) => channels.push(r.as_slice().to_vec()),
                    Err(_) => break,
                }
            }
            if channels.len() == d {
                return (self.channel_values(&channels), Init::StbnChannels);
            }
            channels.truncate(1);
            for c in 1..d {
                channels.push(self.shifted(&channels[0], c));
            }
            return (self.channel_values(&channels), Init::StbnShifted);
        }
        (self.curve_values(&first), Init::Stbn)
    }

    /// The scalar STBN mask of `stream`, given up once it is projected to end after
    /// `deadline`.
    fn scalar_ranks(&self, stream: u64, deadline: Option<Instant>) -> Result<Ranks, CoreError> {
        let vac = crate::VoidAndClusterBuilder::new(self.shape.dims())
            .groups(self.groups.clone())
            .sigma(&self.sigma)
            .seed(SplitMix64::new(self.seed, 0x5A_1000 + stream).next_u64())
            .build()?;
        match deadline {
            None => vac.generate(&mut crate::Silent),
            Some(at) => vac.generate(&mut Deadline { at, first: None }),
        }
    }

    /// Channel 0's `ranks` moved around the torus by `c` times an offset per axis (the
    /// generalized golden ratio's powers of each axis's size: no two channels align).
    fn shifted(&self, ranks: &[u32], c: usize) -> Vec<u32> {
        let (dims, strides) = (self.shape.dims(), self.shape.strides());
        let k = dims.len() as f64;
        // The root of x^(k+1) = x + 1 (the golden ratio for one axis).
        let g = (0..64).fold(2f64, |x, _| (1.0 + x).powf(1.0 / (k + 1.0)));
        let shift: Vec<usize> = dims
            .iter()
            .enumerate()
            .map(|(a, &n)| ((c as f64 * g.powi(-(a as i32 + 1))).fract() * n as f64) as usize % n)
            .collect();
        let mut coords = vec![0; dims.len()];
        (0..ranks.len())
            .map(|i| {
                self.shape.coords(i, &mut coords);
                let from: usize = (0..dims.len())
                    .map(|a| (coords[a] + shift[a]) % dims[a] * strides[a])
                    .sum();
                ranks[from]
            })
            .collect()
    }

    fn channel_values(&self, channels: &[Vec<u32>]) -> Vec<f32> {
        let d = self.space.dim();
        let n = self.shape.cells();
        let mut out = vec![0f32; n * d];
        let mut rng = SplitMix64::new(self.seed, 0x5A_0004);
        for (c, ranks) in channels.iter().enumerate() {
            for (i, &r) in ranks.iter().enumerate() {
                let t = (r as f64 + rng.next_f64()) / n as f64;
                out[i * d + c] = (2.0 * t - 1.0) as f32;
            }
        }
        out
    }

    fn curve_values(&self, ranks: &Ranks) -> Vec<f32> {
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
        out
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
