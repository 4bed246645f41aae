//! What a manifest records of how each kind makes its mask, from the validated
//! configurations alone (the run appends what only it knows, such as swap counts).

use std::time::Duration;

use stbn_core::baselines::BaselineKind;
use stbn_core::curves::Curve;
use stbn_core::swap::SwapOptimizer;
use stbn_core::vac::ValueDistance;
use stbn_core::{Baseline, RankDomain, Truncation, VoidAndCluster};
use stbn_io::Manifest;

/// The kernel of void and cluster, as the summary line and the manifest name it.
pub fn kernel(config: &VoidAndCluster) -> String {
    match config.filter() {
        Some(f) => format!("filter {} x {}, {:?}", f.spatial, f.temporal, f.combine),
        None => format!("sigma {}", join(config.sigma())),
    }
}

/// Scalar void and cluster, with the polish (if any) a filter-adapted mask gets.
pub fn scalar(
    base: Manifest,
    config: &VoidAndCluster,
    domain: RankDomain,
    polish: Option<Duration>,
) -> Manifest {
    let algorithm = match config.filter() {
        Some(_) => format!(
            "filter-adapted void-and-cluster ({}; FAST's loss), fixed-point energies{}",
            kernel(config),
            polish.map_or(String::new(), |d| format!(", swap polish {d:?}"))
        ),
        None => "void-and-cluster, eq. 1 unnormalized, fixed-point energies".into(),
    };
    Manifest {
        algorithm,
        ..void_and_cluster(base, config, domain)
    }
}

/// Curve inversion of void and cluster's ranks.
pub fn curve(
    base: Manifest,
    config: &VoidAndCluster,
    domain: RankDomain,
    curve: Curve,
    order: u32,
) -> Manifest {
    Manifest {
        algorithm: format!(
            "void and cluster, then curve inversion through a {} curve of order {order}",
            curve.name()
        ),
        ..void_and_cluster(base, config, domain)
    }
}

/// `base` with how void and cluster made the ranks: rank domain, groups, σ and weights,
/// toroidal axes, density, seed and kernel cutoff.
fn void_and_cluster(base: Manifest, config: &VoidAndCluster, domain: RankDomain) -> Manifest {
    Manifest {
        rank_domain: match domain {
            RankDomain::Global => "global",
            RankDomain::PerSlice => "per-slice",
        }
        .into(),
        groups: config.groups().to_string(),
        sigma: config.sigma().to_vec(),
        group_weights: config.weights().to_vec(),
        toroidal: config.shape().toroidal().to_vec(),
        density: config.density(),
        seed: config.seed(),
        kernel_cutoff: match config.truncation() {
            Truncation::Cutoff(c) => Some(c),
            Truncation::None => None,
        },
        ..base
    }
}

/// A baseline: its algorithm in words, and σ where it starts from 2-D void and cluster.
pub fn baseline(base: Manifest, config: &Baseline, sigma: f64, first_frame: u64) -> Manifest {
    let kind = config.kind();
    let uses_vac = matches!(
        kind,
        BaselineKind::Independent2d
            | BaselineKind::Golden
            | BaselineKind::GoldenNaive
            | BaselineKind::GoldenMod { .. }
    );
    let algorithm = match kind {
        BaselineKind::White => "white noise, SplitMix64 per cell".to_string(),
        BaselineKind::Independent2d => {
            "independent 2-D void and cluster per slice (seed per slice from the master seed)"
                .into()
        }
        BaselineKind::Golden => format!(
            "2-D void and cluster + golden ratio, exact 64-bit fixed point, first frame {first_frame}"
        ),
        BaselineKind::GoldenNaive => format!(
            "2-D void and cluster + golden ratio in f32 (shader formula), first frame {first_frame}"
        ),
        BaselineKind::GoldenMod { period } => format!(
            "2-D void and cluster + golden ratio with frame index mod {period}, first frame {first_frame}"
        ),
        BaselineKind::Ign => format!(
            "interleaved gradient noise (Jimenez 2014), frame mod 64 offset 5.588238, first frame {first_frame}"
        ),
        BaselineKind::Bayer => {
            format!("Bayer matrix {0}x{0}, static", 1u32 << config.bayer_order())
        }
        BaselineKind::BayerOffset => format!(
            "Bayer matrix {0}x{0} + exact golden-ratio offset per frame, first frame {first_frame}",
            1u32 << config.bayer_order(),
        ),
    };
    Manifest {
        sigma: if uses_vac { vec![sigma] } else { vec![] },
        toroidal: config.shape().toroidal().to_vec(),
        seed: config.seed(),
        algorithm,
        ..base
    }
}

/// Swap optimization; the run appends the swaps it proposed and accepted.
pub fn vectors(base: Manifest, opt: &SwapOptimizer) -> Manifest {
    Manifest {
        algorithm: format!(
            "swap optimization: value sigma {}, distance {}{}",
            opt.value_sigma(),
            opt.distance().name(),
            match opt.channel_weight() {
                0.0 => String::new(),
                w => format!(", channel weight {w}"),
            },
        ),
        ..vector_base(
            base,
            opt.groups().to_string(),
            opt.sigma().to_vec(),
            opt.seed(),
        )
    }
}

/// FAST's vector loss from the initial values; the run appends the swap counts.
pub fn fast_vectors(base: Manifest, config: &VoidAndCluster, distance: ValueDistance) -> Manifest {
    let spec = config.filter().expect("a filter-adapted configuration");
    Manifest {
        algorithm: format!(
            "filter-adapted swaps (FAST's vector loss, {distance:?} distance), filter {} x {} ({:?})",
            spec.spatial, spec.temporal, spec.combine
        ),
        ..vector_base(base, config.groups().to_string(), Vec::new(), config.seed())
    }
}

fn vector_base(base: Manifest, groups: String, sigma: Vec<f64>, seed: u64) -> Manifest {
    Manifest {
        groups,
        toroidal: vec![true; base.shape.len()],
        sigma,
        seed,
        ..base
    }
}

/// One number, or the list when they differ.
fn join(v: &[f64]) -> String {
    let first = v[0];
    if v.iter().all(|&s| s == first) {
        return first.to_string();
    }
    v.iter()
        .map(|s| s.to_string())
        .collect::<Vec<_>>()
        .join(",")
}
