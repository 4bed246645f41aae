//! What the generation panel offers and how its fields become a validated job.

use std::time::Duration;

use serde::{Deserialize, Serialize};
use stbn_core::baselines::BaselineKind;
use stbn_core::{AxisGroups, BaselineBuilder, Combine, Filter, FilterSpec, VoidAndClusterBuilder};

/// Generators the panel offers.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum GenKind {
    /// Spatiotemporal blue noise by void and cluster.
    Stbn,
    /// White noise.
    White,
    /// Independent 2-D blue noise per frame.
    Independent2d,
    /// 2-D blue noise animated by the golden ratio (exact).
    Golden,
    /// Interleaved gradient noise.
    Ign,
    /// Bayer matrix.
    Bayer,
    /// 2-D vectors by swap optimization (shown: channel 0).
    Vec2,
    /// Filter-adapted void and cluster (FAST's loss).
    Fast,
}

impl GenKind {
    /// Every kind, in menu order.
    pub const ALL: [GenKind; 8] = [
        GenKind::Stbn,
        GenKind::Fast,
        GenKind::White,
        GenKind::Independent2d,
        GenKind::Golden,
        GenKind::Ign,
        GenKind::Bayer,
        GenKind::Vec2,
    ];

    /// Menu text.
    pub fn label(self) -> &'static str {
        match self {
            GenKind::Stbn => "STBN (void and cluster)",
            GenKind::White => "white noise",
            GenKind::Independent2d => "independent 2D",
            GenKind::Golden => "golden ratio",
            GenKind::Ign => "interleaved gradient noise",
            GenKind::Bayer => "Bayer",
            GenKind::Vec2 => "vec2 (swap optimizer)",
            GenKind::Fast => "filter-adapted (FAST's loss)",
        }
    }

    fn baseline(self) -> Option<BaselineKind> {
        Some(match self {
            GenKind::Stbn | GenKind::Vec2 | GenKind::Fast => return None,
            GenKind::White => BaselineKind::White,
            GenKind::Independent2d => BaselineKind::Independent2d,
            GenKind::Golden => BaselineKind::Golden,
            GenKind::Ign => BaselineKind::Ign,
            GenKind::Bayer => BaselineKind::Bayer,
        })
    }
}

/// A checked request, ready to run.
pub enum Job {
    /// Void and cluster.
    Stbn(stbn_core::VoidAndCluster),
    /// A baseline.
    Baseline(stbn_core::Baseline),
    /// Swap optimization of vectors.
    Swap(Box<stbn_core::swap::SwapOptimizer>),
}

impl Job {
    /// Axis sizes of the mask it makes.
    pub fn dims(&self) -> &[usize] {
        match self {
            Job::Stbn(c) => c.shape().dims(),
            Job::Baseline(b) => b.shape().dims(),
            Job::Swap(o) => o.shape().dims(),
        }
    }
}

/// Turns the panel's fields into a validated job (the message names what is wrong).
pub fn configure(s: &GeneratorSettings) -> Result<Job, String> {
    let dims = stbn_core::parse_size(&s.size)?;
    if s.kind == GenKind::Vec2 {
        if !(s.time_budget > 0.0 && s.time_budget <= 3600.0) {
            return Err(format!(
                "time budget {} s; expected more than 0 and at most 3600",
                s.time_budget
            ));
        }
        return stbn_core::swap::SwapOptimizerBuilder::new(
            &dims,
            stbn_core::swap::SampleSpace::Uniform(2),
        )
        .sigma(&[s.sigma])
        .seed(s.seed)
        .time_budget(Duration::from_secs_f64(s.time_budget))
        .build()
        .map(|o| Job::Swap(Box::new(o)))
        .map_err(|e| e.to_string());
    }
    match s.kind.baseline() {
        None => {
            let mut b = VoidAndClusterBuilder::new(&dims)
                .sigma(&[s.sigma])
                .seed(s.seed)
                .density(s.density);
            if s.kind == GenKind::Fast {
                let parse = |t: &str| t.trim().parse::<Filter>().map_err(|e| e.to_string());
                b = b.filter(FilterSpec {
                    spatial: parse(&s.filter_xy)?,
                    temporal: parse(&s.filter_z)?,
                    combine: s
                        .combine
                        .trim()
                        .parse::<Combine>()
                        .map_err(|e| e.to_string())?,
                });
            } else if !s.groups.trim().is_empty() {
                b = b.groups(AxisGroups::parse(s.groups.trim()).map_err(|e| e.to_string())?);
            }
            b.build().map(Job::Stbn).map_err(|e| e.to_string())
        }
        Some(k) => BaselineBuilder::new(&dims, k)
            .seed(s.seed)
            .sigma(s.sigma)
            .build()
            .map(Job::Baseline)
            .map_err(|e| e.to_string()),
    }
}

/// Fields of the generation panel.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct GeneratorSettings {
    /// What to generate.
    pub kind: GenKind,
    /// Axis sizes, e.g. `64x64x16`.
    pub size: String,
    /// Axis groups (STBN), empty for the default.
    pub groups: String,
    /// σ of every axis.
    pub sigma: f64,
    /// Seed.
    pub seed: u64,
    /// Initial pattern density (STBN).
    pub density: f64,
    /// Wall-time budget of the swap optimizer, seconds.
    pub time_budget: f64,
    /// Filter-adapted masks: the spatial filter, e.g. `gauss:1.3435`.
    pub filter_xy: String,
    /// Filter-adapted masks: the temporal filter, e.g. `ema:0.1`.
    pub filter_z: String,
    /// Filter-adapted masks: `product` or `separate:W`.
    pub combine: String,
}

impl Default for GeneratorSettings {
    fn default() -> Self {
        Self {
            kind: GenKind::Stbn,
            size: "64x64x16".into(),
            groups: String::new(),
            sigma: stbn_core::DEFAULT_SIGMA,
            seed: 0,
            density: stbn_core::DEFAULT_DENSITY,
            time_budget: 2.0,
            filter_xy: "gauss:1.3435".into(),
            filter_z: "ema:0.1".into(),
            combine: "product".into(),
        }
    }
}
