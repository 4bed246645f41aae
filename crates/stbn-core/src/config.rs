//! The validated configuration of the void-and-cluster generator.

use crate::filter::{Combine, FilterSpec};
use crate::kernel::{Kernel, Truncation, kernel_entries};
use crate::layout::{Layout, first_axis};
use crate::{AxisGroups, CoreError, Shape};

/// Default σ on every axis (NVIDIA's choice; Ulichney used 1.5).
pub const DEFAULT_SIGMA: f64 = 1.9;
/// Default fraction of cells on in the initial pattern.
pub const DEFAULT_DENSITY: f64 = 0.1;
/// Default memory limit for one run: 8 GiB.
pub const DEFAULT_MEMORY_LIMIT: u64 = 8 << 30;
/// Bytes the fast generator needs per cell at its peak: the cell words of the two searches
/// (each part's copy of both when the search is split between two threads), tie keys, tree
/// levels and the returned ranks (measured by the benchmark's counting allocator for a
/// million cells: 16.7 on one thread, 25.1 split; 19.3 for 4096 cells).
pub const BYTES_PER_CELL: u64 = 26;
/// Bytes per cell on top of [`BYTES_PER_CELL`] where the run works with another axis laid
/// out first (a copy of one per-cell array at a time, carried to the shape's order).
const RELAID_BYTES_PER_CELL: u64 = 4;

/// Collects settings; [`VoidAndClusterBuilder::build`] checks them all once.
#[derive(Debug, Clone)]
pub struct VoidAndClusterBuilder {
    dims: Vec<usize>,
    groups: Option<AxisGroups>,
    sigma: Vec<f64>,
    weights: Option<Vec<f64>>,
    non_toroidal: Vec<usize>,
    density: f64,
    seed: u64,
    truncation: Truncation,
    memory_limit: u64,
    filter: Option<FilterSpec>,
    threads: Option<usize>,
    layout: Layout,
}

impl VoidAndClusterBuilder {
    /// Starts from axis sizes (x first) with every default: one group per the usual preset
    /// (2D for 2 axes, 2Dx1D for 3, 2Dx1Dx1D for 4, one group otherwise), σ 1.9, density 0.1,
    /// seed 0, NVIDIA's cutoff, all axes toroidal.
    pub fn new(dims: &[usize]) -> Self {
        Self {
            dims: dims.to_vec(),
            groups: None,
            sigma: vec![DEFAULT_SIGMA],
            weights: None,
            non_toroidal: Vec::new(),
            density: DEFAULT_DENSITY,
            seed: 0,
            truncation: Truncation::default(),
            memory_limit: DEFAULT_MEMORY_LIMIT,
            filter: None,
            threads: None,
            layout: Layout::Auto,
        }
    }

    /// The memory layout the run works in ([`Layout::Auto`] unless set).
    pub fn layout(mut self, layout: Layout) -> Self {
        self.layout = layout;
        self
    }

    /// Threads one run may use: 1 never splits the search (phase 1 still runs beside phases
    /// 2 and 3), 2 or more split it between two threads wherever the shape allows (x a multiple
    /// of 64, the other axes even). Unset: split when that pays (large shapes with wide
    /// updates, two cores, not called from a rayon worker). The ranks are the same either way.
    pub fn threads(mut self, threads: usize) -> Self {
        self.threads = Some(threads.max(1));
        self
    }

    /// Uses the self-correlation of a renderer's filter as the energy kernel instead of
    /// eq. 1's Gaussians (filter-adapted masks, FAST's loss; design notes §11). The groups
    /// follow the filter's combination (product: one group; separate: XY and the rest), σ
    /// and weights are not used, and the truncation's cutoff applies to F.
    pub fn filter(mut self, spec: FilterSpec) -> Self {
        self.filter = Some(spec);
        self
    }

    /// Axis groups.
    pub fn groups(mut self, groups: AxisGroups) -> Self {
        self.groups = Some(groups);
        self
    }

    /// One σ for every axis, or one per axis.
    pub fn sigma(mut self, sigma: &[f64]) -> Self {
        self.sigma = sigma.to_vec();
        self
    }

    /// One weight per group (default 1 each).
    pub fn weights(mut self, weights: &[f64]) -> Self {
        self.weights = Some(weights.to_vec());
        self
    }

    /// Makes an axis non-toroidal (its distances do not wrap).
    pub fn non_toroidal(mut self, axis: usize) -> Self {
        self.non_toroidal.push(axis);
        self
    }

    /// Fraction of cells on in the initial pattern, in (0, 0.5].
    pub fn density(mut self, density: f64) -> Self {
        self.density = density;
        self
    }

    /// The seed: the same seed gives the same ranks everywhere.
    pub fn seed(mut self, seed: u64) -> Self {
        self.seed = seed;
        self
    }

    /// Kernel truncation.
    pub fn truncation(mut self, truncation: Truncation) -> Self {
        self.truncation = truncation;
        self
    }

    /// Largest memory estimate accepted, in bytes.
    pub fn memory_limit(mut self, bytes: u64) -> Self {
        self.memory_limit = bytes;
        self
    }

    /// Validates everything, checks the memory estimate, then builds the kernel.
    pub fn build(self) -> Result<VoidAndCluster, CoreError> {
        let mut shape = Shape::new(&self.dims)?;
        for &a in &self.non_toroidal {
            shape = shape.with_non_toroidal(a)?;
        }
        let nd = shape.ndim();
        let groups = match (self.filter, self.groups) {
            (Some(f), _) => match f.combine {
                Combine::Product => AxisGroups::single(nd),
                Combine::Separate(_) if nd >= 3 => AxisGroups::parse(&format!("2Dx{}D", nd - 2))?,
                Combine::Separate(_) => {
                    return Err(CoreError::InvalidParameter(
                        "separate filters need a time axis; expected a W×H×Z shape".into(),
                    ));
                }
            },
            (None, Some(g)) => g,
            (None, None) => default_groups(nd),
        };
        groups.check_axes(nd)?;
        let sigma = crate::config::sigma_per_axis(&self.sigma, nd)?;
        let weights = match self.filter {
            Some(FilterSpec {
                combine: Combine::Separate(w),
                ..
            }) => vec![w, 1.0 - w],
            Some(_) => vec![1.0],
            None => self.weights.unwrap_or_else(|| vec![1.0; groups.len()]),
        };
        if weights.len() != groups.len() || weights.iter().any(|w| !(w.is_finite() && *w > 0.0)) {
            return Err(CoreError::InvalidWeights(format!(
                "{weights:?} for {} groups",
                groups.len()
            )));
        }
        if !(self.density > 0.0 && self.density <= 0.5) {
            return Err(CoreError::InvalidDensity(self.density));
        }
        if let Truncation::Cutoff(c) = self.truncation
            && !(c > 0.0 && c < 1.0)
        {
            return Err(CoreError::InvalidCutoff(c));
        }
        let axis_groups = groups.groups();
        let filtered = match self.filter {
            Some(f) => {
                let cutoff = match self.truncation {
                    Truncation::Cutoff(c) => c,
                    Truncation::None => 0.0,
                };
                Some(Kernel::from_filter(&shape, &f, cutoff)?.0)
            }
            None => None,
        };
        let entries = match &filtered {
            Some(k) => k.groups.iter().map(|g| g.table.len() as u64).sum(),
            None => kernel_entries(&shape, &axis_groups, &sigma, self.truncation),
        };
        let needed = (shape.cells() as u64)
            .saturating_mul(BYTES_PER_CELL)
            .saturating_add(entries.saturating_mul(12));
        if needed > self.memory_limit {
            return Err(CoreError::MemoryLimit {
                needed,
                limit: self.memory_limit,
            });
        }
        let kernel = match filtered {
            Some(k) => k,
            None => Kernel::build(&shape, &axis_groups, &sigma, &weights, self.truncation)?,
        };
        let config = VoidAndCluster {
            shape,
            groups,
            sigma,
            weights,
            density: self.density,
            seed: self.seed,
            truncation: self.truncation,
            kernel,
            filter: self.filter,
            threads: self.threads,
            layout: self.layout,
        };
        if first_axis(&config.shape, &config.kernel, config.layout).is_some() {
            // The copies that carry ranks, snapshots and states out of the layout.
            let needed = needed.saturating_add(config.shape.cells() as u64 * RELAID_BYTES_PER_CELL);
            if needed > self.memory_limit {
                return Err(CoreError::MemoryLimit {
                    needed,
                    limit: self.memory_limit,
                });
            }
        }
        Ok(config)
    }
}

/// One σ for every axis or one per axis, expanded to one per axis and checked (finite, > 0).
pub(crate) fn sigma_per_axis(sigma: &[f64], nd: usize) -> Result<Vec<f64>, CoreError> {
    let sigma = match sigma.len() {
        1 => vec![sigma[0]; nd],
        n if n == nd => sigma.to_vec(),
        n => return Err(CoreError::SigmaCount { given: n, axes: nd }),
    };
    for (a, &s) in sigma.iter().enumerate() {
        if !(s.is_finite() && s > 0.0) {
            return Err(CoreError::InvalidSigma {
                axis: crate::axis_name(a),
                value: s,
            });
        }
    }
    Ok(sigma)
}

/// The usual groups for a shape of `ndim` axes: 2D, 2Dx1D, 2Dx1Dx1D, else one group.
pub fn default_groups(ndim: usize) -> AxisGroups {
    match ndim {
        3 => AxisGroups::parse("2Dx1D").expect("preset"),
        4 => AxisGroups::parse("2Dx1Dx1D").expect("preset"),
        n => AxisGroups::single(n),
    }
}

/// A checked void-and-cluster configuration with its kernel; run it with
/// [`VoidAndCluster::generate`].
#[derive(Debug, Clone)]
pub struct VoidAndCluster {
    pub(crate) shape: Shape,
    pub(crate) groups: AxisGroups,
    pub(crate) sigma: Vec<f64>,
    pub(crate) weights: Vec<f64>,
    pub(crate) density: f64,
    pub(crate) seed: u64,
    pub(crate) truncation: Truncation,
    pub(crate) kernel: Kernel,
    pub(crate) filter: Option<FilterSpec>,
    pub(crate) threads: Option<usize>,
    pub(crate) layout: Layout,
}

impl VoidAndCluster {
    /// Shape of the mask.
    pub fn shape(&self) -> &Shape {
        &self.shape
    }
    /// Axis groups.
    pub fn groups(&self) -> &AxisGroups {
        &self.groups
    }
    /// σ per axis.
    pub fn sigma(&self) -> &[f64] {
        &self.sigma
    }
    /// Weight per group.
    pub fn weights(&self) -> &[f64] {
        &self.weights
    }
    /// Initial density.
    pub fn density(&self) -> f64 {
        self.density
    }
    /// Seed.
    pub fn seed(&self) -> u64 {
        self.seed
    }
    /// Kernel truncation.
    pub fn truncation(&self) -> Truncation {
        self.truncation
    }
    /// The renderer's filter whose self-correlation is the kernel, if any.
    pub fn filter(&self) -> Option<&FilterSpec> {
        self.filter.as_ref()
    }

    /// The quantized kernel.
    pub fn kernel(&self) -> &Kernel {
        &self.kernel
    }
    /// Number of cells on in the initial pattern: round(density·N), at least 1, below N
    /// unless N = 1.
    pub fn initial_ones(&self) -> usize {
        let n = self.shape.cells();
        let ones = (self.density * n as f64).round() as usize;
        ones.clamp(1, n.saturating_sub(1).max(1))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rejects_bad_settings_with_the_value() {
        let b = || VoidAndClusterBuilder::new(&[8, 8, 4]);
        assert!(matches!(
            b().sigma(&[0.0]).build(),
            Err(CoreError::InvalidSigma { value, .. }) if value == 0.0
        ));
        assert!(matches!(
            b().sigma(&[f64::NAN]).build(),
            Err(CoreError::InvalidSigma { .. })
        ));
        assert!(matches!(
            b().sigma(&[1.0, 2.0]).build(),
            Err(CoreError::SigmaCount { given: 2, axes: 3 })
        ));
        assert!(matches!(
            b().density(0.7).build(),
            Err(CoreError::InvalidDensity(_))
        ));
        assert!(matches!(
            b().density(0.0).build(),
            Err(CoreError::InvalidDensity(_))
        ));
        assert!(matches!(
            b().weights(&[1.0]).build(),
            Err(CoreError::InvalidWeights(_))
        ));
        assert!(matches!(
            b().truncation(Truncation::Cutoff(1.5)).build(),
            Err(CoreError::InvalidCutoff(_))
        ));
        assert!(matches!(
            b().groups(AxisGroups::parse("2D").unwrap()).build(),
            Err(CoreError::GroupAxisMismatch { .. })
        ));
        assert!(matches!(
            b().non_toroidal(5).build(),
            Err(CoreError::AxisCount(_))
        ));
    }

    #[test]
    fn refuses_over_the_memory_limit_before_allocating() {
        // 2^31 cells would need ~48 GiB; the check runs before any allocation.
        let r = VoidAndClusterBuilder::new(&[1 << 16, 1 << 15]).build();
        assert!(matches!(r, Err(CoreError::MemoryLimit { .. })), "{r:?}");
        let r = VoidAndClusterBuilder::new(&[64, 64])
            .memory_limit(1000)
            .build();
        assert!(matches!(r, Err(CoreError::MemoryLimit { limit: 1000, .. })));
    }

    #[test]
    fn initial_ones_is_clamped() {
        let c = VoidAndClusterBuilder::new(&[1]).build().unwrap();
        assert_eq!(c.initial_ones(), 1);
        let c = VoidAndClusterBuilder::new(&[2]).build().unwrap();
        assert_eq!(c.initial_ones(), 1);
        let c = VoidAndClusterBuilder::new(&[10, 10]).build().unwrap();
        assert_eq!(c.initial_ones(), 10);
    }
}
