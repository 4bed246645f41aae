//! The swap optimizer's settings, and the checks that turn them into a [`SwapOptimizer`].

use std::time::Duration;

use super::optimizer::SwapOptimizer;
use super::options::{Annealing, Init, SwapScope, swap_bytes};
use super::{Distance, Energy, SampleSpace};
use crate::kernel::{Kernel, Truncation};
use crate::{AxisGroups, CoreError, Shape, default_groups};

/// Collects settings; [`SwapOptimizerBuilder::build`] checks them.
#[derive(Debug, Clone)]
pub struct SwapOptimizerBuilder {
    dims: Vec<usize>,
    space: SampleSpace,
    groups: Option<AxisGroups>,
    sigma: Vec<f64>,
    value_sigma: f64,
    distance: Distance,
    exponent: bool,
    seed: u64,
    scope: SwapScope,
    stratified_time: bool,
    max_swaps: Option<u64>,
    time_budget: Option<Duration>,
    energy_target: Option<f64>,
    annealing: Option<Annealing>,
    checkpoint_every: Duration,
    resync_every: Option<u64>,
    init: Option<Init>,
    channel_weight: Option<f64>,
    memory_limit: u64,
}

/// Default weight of the per-channel terms for vec2 to vec4: keeps every channel's own scores
/// while the swaps improve the joint ones (measured in docs/benchmarks.md).
pub const DEFAULT_CHANNEL_WEIGHT: f64 = 0.08;

/// Default σ of the value term.
pub const DEFAULT_VALUE_SIGMA: f64 = 1.0;

impl SwapOptimizerBuilder {
    /// Values from `space` on a mask of axis sizes `dims`, with every default: σ 1.9, value σ
    /// 1, L2 distance with the d/2 exponent, swaps anywhere, 0.001·N² swaps at most (NVIDIA's
    /// count), seed 0.
    pub fn new(dims: &[usize], space: SampleSpace) -> Self {
        Self {
            dims: dims.to_vec(),
            space,
            groups: None,
            sigma: vec![crate::DEFAULT_SIGMA],
            value_sigma: DEFAULT_VALUE_SIGMA,
            distance: Distance::L2,
            exponent: true,
            seed: 0,
            scope: SwapScope::Anywhere,
            stratified_time: false,
            max_swaps: None,
            time_budget: None,
            energy_target: None,
            annealing: None,
            checkpoint_every: Duration::from_millis(50),
            resync_every: None,
            init: None,
            channel_weight: None,
            memory_limit: crate::DEFAULT_MEMORY_LIMIT,
        }
    }

    /// Initial values (default: [`Init::Stbn`] where the space allows and the values are not
    /// stratified over time, else [`Init::Stratified`]).
    pub fn init(mut self, init: Init) -> Self {
        self.init = Some(init);
        self
    }

    /// Weight of the per-channel terms beside the joint value term
    /// ([`Energy::with_channel_weight`]; default [`DEFAULT_CHANNEL_WEIGHT`] for vec2 to vec4,
    /// whose channels are used on their own too, and 0 — NVIDIA's energy — elsewhere).
    pub fn channel_weight(mut self, weight: f64) -> Self {
        self.channel_weight = Some(weight);
        self
    }

    /// Largest memory estimate accepted ([`swap_bytes`]; default 8 GiB): a larger shape is
    /// refused before anything is allocated.
    pub fn memory_limit(mut self, bytes: u64) -> Self {
        self.memory_limit = bytes;
        self
    }

    /// Axis groups (default by axis count, as for void and cluster).
    pub fn groups(mut self, groups: AxisGroups) -> Self {
        self.groups = Some(groups);
        self
    }

    /// One σ for every axis, or one per axis.
    pub fn sigma(mut self, sigma: &[f64]) -> Self {
        self.sigma = sigma.to_vec();
        self
    }

    /// σ of the value term.
    pub fn value_sigma(mut self, s: f64) -> Self {
        self.value_sigma = s;
        self
    }

    /// Value distance.
    pub fn distance(mut self, d: Distance) -> Self {
        self.distance = d;
        self
    }

    /// Use Georgiev & Fajardo's |Δv|^{d/2} (default) or plain |Δv|.
    pub fn exponent(mut self, on: bool) -> Self {
        self.exponent = on;
        self
    }

    /// Seed of the initial values and of the swap proposals.
    pub fn seed(mut self, seed: u64) -> Self {
        self.seed = seed;
        self
    }

    /// Which pairs are proposed.
    pub fn scope(mut self, scope: SwapScope) -> Self {
        self.scope = scope;
        self
    }

    /// Supplement §4.3: no energy between slices, each pixel's values stratified over time,
    /// and a swap rejected if it makes the temporal histogram of either pixel worse.
    pub fn stratified_time(mut self, on: bool) -> Self {
        self.stratified_time = on;
        self
    }

    /// Stop after this many proposed swaps.
    pub fn max_swaps(mut self, n: u64) -> Self {
        self.max_swaps = Some(n);
        self
    }

    /// Stop after this much wall time.
    pub fn time_budget(mut self, t: Duration) -> Self {
        self.time_budget = Some(t);
        self
    }

    /// Stop once the energy is at or below this.
    pub fn energy_target(mut self, e: f64) -> Self {
        self.energy_target = Some(e);
        self
    }

    /// Accept some worse swaps early on.
    pub fn annealing(mut self, a: Annealing) -> Self {
        self.annealing = Some(a);
        self
    }

    /// Proposals between re-syncs of the running energy with a full recomputation (default
    /// 16·N; `u64::MAX`: never), which bounds the drift of the incremental updates.
    pub fn resync_every(mut self, proposals: u64) -> Self {
        self.resync_every = Some(proposals.max(1));
        self
    }

    /// How often a checkpoint is recorded and reported.
    pub fn checkpoint_every(mut self, t: Duration) -> Self {
        self.checkpoint_every = t;
        self
    }

    /// Checks every setting and builds the kernel.
    pub fn build(self) -> Result<SwapOptimizer, CoreError> {
        let shape = Shape::new(&self.dims)?;
        let nd = shape.ndim();
        let groups = self.groups.unwrap_or_else(|| default_groups(nd));
        groups.check_axes(nd)?;
        let sigma = crate::config::sigma_per_axis(&self.sigma, nd)?;
        let needed = swap_bytes(shape.cells(), self.space.dim());
        if needed > self.memory_limit {
            return Err(CoreError::MemoryLimit {
                needed,
                limit: self.memory_limit,
            });
        }
        if let SampleSpace::Uniform(d) = self.space
            && !(1..=4).contains(&d)
        {
            return Err(CoreError::InvalidParameter(format!(
                "vec{d}; expected vec1 to vec4"
            )));
        }
        if self.stratified_time && matches!(self.space, SampleSpace::Image(_)) {
            return Err(CoreError::InvalidParameter(
                "stratified over time is not available for importance-sampled images".into(),
            ));
        }
        if self.distance == Distance::NegDot && !self.space.is_unit() {
            return Err(CoreError::InvalidParameter(
                "the negative-dot distance needs unit vectors (circle, sphere, hemisphere)".into(),
            ));
        }
        let axis_groups = groups.groups();
        // Stratified over time: the spatial groups only (those without axis z and beyond).
        let weights: Vec<f64> = axis_groups
            .iter()
            .map(|g| {
                if self.stratified_time && g.iter().any(|&a| a >= 2) {
                    0.0
                } else {
                    1.0
                }
            })
            .collect();
        if weights.iter().all(|&w| w == 0.0) {
            return Err(CoreError::InvalidParameter(
                "stratified over time needs a spatial group (x, y)".into(),
            ));
        }
        // Zero-weight groups are dropped from the kernel rather than given weight 0.
        let kept: Vec<Vec<usize>> = axis_groups
            .iter()
            .zip(&weights)
            .filter(|(_, w)| **w > 0.0)
            .map(|(g, _)| g.clone())
            .collect();
        let ones = vec![1.0; kept.len()];
        let kernel = Kernel::build(&shape, &kept, &sigma, &ones, Truncation::default())?;
        let channel_weight = self.channel_weight.unwrap_or(match self.space {
            SampleSpace::Uniform(d) if d >= 2 => DEFAULT_CHANNEL_WEIGHT,
            _ => 0.0,
        });
        let energy = Energy::new(
            &shape,
            &kept,
            &kernel,
            self.space.dim(),
            self.distance,
            self.value_sigma,
            self.exponent,
        )?
        .with_channel_weight(channel_weight)?;
        if let Some(a) = self.annealing
            && !(a.start.is_finite() && a.start > 0.0 && a.decay > 0.0 && a.decay <= 1.0)
        {
            return Err(CoreError::InvalidParameter(format!(
                "annealing start {} decay {}; expected start > 0 and decay in (0, 1]",
                a.start, a.decay
            )));
        }
        let uniform = matches!(self.space, SampleSpace::Uniform(_));
        let init = match self.init {
            _ if self.stratified_time => Init::Stratified,
            Some(Init::StbnChannels | Init::StbnShifted) if !uniform => Init::Stratified,
            Some(Init::Stbn) if self.space.params() > 2 => Init::Stratified,
            Some(i) => i,
            None if uniform => Init::StbnChannels,
            None if self.space.params() <= 2 => Init::Stbn,
            None => Init::Stratified,
        };
        Ok(SwapOptimizer {
            shape,
            groups,
            space: self.space,
            energy,
            seed: self.seed,
            scope: self.scope,
            stratified_time: self.stratified_time,
            max_swaps: self.max_swaps,
            time_budget: self.time_budget,
            energy_target: self.energy_target,
            annealing: self.annealing,
            checkpoint_every: self.checkpoint_every,
            resync_every: self
                .resync_every
                .unwrap_or(16 * self.dims.iter().product::<usize>() as u64),
            init,
            sigma,
            value_sigma: self.value_sigma,
            distance: self.distance,
            channel_weight,
            screen: true,
        })
    }
}
