//! Swap optimization: incremental energy against brute force, conservation of values,
//! budgets, determinism, stratification over time, and stiff settings.

use std::time::Duration;

use stbn_core::kernel::{Kernel, Truncation};
use stbn_core::rng::SplitMix64;
use stbn_core::swap::{
    Distance, Energy, Init, SampleSpace, SwapOptimizerBuilder, SwapScope, reference_total,
};
use stbn_core::{AxisGroups, Event, Flow, Shape, Silent};

fn energy_for(
    dims: &[usize],
    groups: &str,
    sigma: f64,
    space: &SampleSpace,
    distance: Distance,
    value_sigma: f64,
) -> (Shape, Vec<Vec<usize>>, Kernel, Energy) {
    let shape = Shape::new(dims).unwrap();
    let g = AxisGroups::parse(groups).unwrap().groups();
    let sig = vec![sigma; dims.len()];
    let kernel =
        Kernel::build(&shape, &g, &sig, &vec![1.0; g.len()], Truncation::default()).unwrap();
    let e = Energy::new(
        &shape,
        &g,
        &kernel,
        space.dim(),
        distance,
        value_sigma,
        true,
    )
    .unwrap();
    (shape, g, kernel, e)
}

#[test]
fn windowed_energy_and_swap_deltas_equal_brute_force() {
    let cases: [(&[usize], &str, SampleSpace, Distance); 6] = [
        (&[6, 5, 4], "2Dx1D", SampleSpace::Uniform(2), Distance::L2),
        (&[7, 7], "2D", SampleSpace::Uniform(1), Distance::L1),
        (
            &[4, 4, 3, 3],
            "2Dx1Dx1D",
            SampleSpace::Uniform(3),
            Distance::LInf,
        ),
        (&[5, 4, 3], "2Dx1D", SampleSpace::Sphere, Distance::NegDot),
        (&[4, 3, 2, 2], "2Dx2D", SampleSpace::Circle, Distance::L2),
        (&[3, 5, 7], "3D", SampleSpace::Uniform(4), Distance::L2),
    ];
    for (dims, groups, space, dist) in cases {
        let (shape, g, kernel, e) = energy_for(dims, groups, 1.9, &space, dist, 1.0);
        let mut rng = SplitMix64::new(7, 0);
        let mut v = space.stratified(shape.cells(), &mut rng);
        let total = e.total(&v);
        let brute = reference_total(&shape, &g, &kernel, &e, &v);
        assert!(
            (total - brute).abs() <= 1e-4 * brute.abs(),
            "{groups} {dims:?}: {total} vs {brute}"
        );
        let d = space.dim();
        let mut coords = vec![0; dims.len()];
        for _ in 0..50 {
            let p = rng.below(shape.cells() as u64) as usize;
            let q = rng.below(shape.cells() as u64) as usize;
            if p == q {
                continue;
            }
            let delta = e.swap_delta(&v, p, q, &mut coords);
            let before = e.total(&v);
            for c in 0..d {
                v.swap(p * d + c, q * d + c);
            }
            let after = e.total(&v);
            assert!(
                (after - before - delta).abs() <= 1e-3 * before.abs().max(1.0) * 1e-2,
                "{groups} {dims:?}: ΔE {delta} vs recomputed {}",
                after - before
            );
        }
    }
}

#[test]
fn optimization_lowers_energy_and_keeps_every_value() {
    let opt = SwapOptimizerBuilder::new(&[16, 16, 4], SampleSpace::Uniform(2))
        .seed(3)
        .init(Init::Stratified)
        .max_swaps(20_000)
        .build()
        .unwrap();
    let initial = opt.initial_values();
    let out = opt.optimize(&mut Silent).unwrap();
    let first = out.trace.first().unwrap();
    let last = out.trace.last().unwrap();
    assert_eq!(last.proposed, 20_000);
    assert!(last.accepted > 100);
    assert!(
        last.energy < first.energy * 0.99,
        "{} → {}",
        first.energy,
        last.energy
    );
    // The running energy is the energy of the result.
    let exact = opt.energy().total(out.mask.values());
    assert!(
        (exact - last.energy).abs() < 1e-6 * exact,
        "{exact} vs {}",
        last.energy
    );
    // Swaps only move values: the multiset is unchanged, bit for bit.
    let key = |v: &[f32]| {
        let mut k: Vec<(u32, u32)> = v
            .chunks(2)
            .map(|p| (p[0].to_bits(), p[1].to_bits()))
            .collect();
        k.sort_unstable();
        k
    };
    assert_eq!(key(&initial), key(out.mask.values()));
    // Same seed, same swap budget: the same bytes.
    let again = opt.optimize(&mut Silent).unwrap();
    assert_eq!(again.mask, out.mask);
    // Within a slice: every slice keeps its own values.
    let ws = SwapOptimizerBuilder::new(&[8, 8, 3], SampleSpace::Uniform(1))
        .scope(SwapScope::WithinSlice)
        .max_swaps(5_000)
        .build()
        .unwrap();
    let init = ws.initial_values();
    let res = ws.optimize(&mut Silent).unwrap();
    for z in 0..3 {
        let mut a: Vec<u32> = init[z * 64..(z + 1) * 64]
            .iter()
            .map(|v| v.to_bits())
            .collect();
        let mut b: Vec<u32> = res.mask.values()[z * 64..(z + 1) * 64]
            .iter()
            .map(|v| v.to_bits())
            .collect();
        a.sort_unstable();
        b.sort_unstable();
        assert_eq!(a, b, "slice {z}");
    }
}

#[test]
fn budgets_stop_the_run_and_checkpoints_reach_the_observer() {
    let b = || {
        SwapOptimizerBuilder::new(&[32, 32, 8], SampleSpace::Circle)
            .seed(1)
            .init(Init::Stratified)
            .time_budget(Duration::from_secs(20))
    };
    let t = std::time::Instant::now();
    let out = b()
        .time_budget(Duration::from_millis(150))
        .max_swaps(u64::MAX)
        .build()
        .unwrap()
        .optimize(&mut Silent)
        .unwrap();
    assert!(t.elapsed() < Duration::from_secs(2));
    assert!(out.trace.len() >= 2);
    let e0 = out.trace[0].energy;
    let out2 = b()
        .energy_target(e0 * 0.995)
        .build()
        .unwrap()
        .optimize(&mut Silent)
        .unwrap();
    assert!(out2.trace.last().unwrap().energy <= e0 * 0.995);
    let mut seen = 0;
    let mut obs = |ev: Event<'_>| {
        if let Event::Checkpoint { swaps, .. } = ev {
            seen += 1;
            if swaps > 2000 {
                return Flow::Cancel;
            }
        }
        Flow::Continue
    };
    let r = b()
        .checkpoint_every(Duration::ZERO)
        .max_swaps(1_000_000)
        .build()
        .unwrap()
        .optimize(&mut obs);
    assert!(matches!(r, Err(stbn_core::CoreError::Cancelled)));
    assert!(seen > 5);
}

#[test]
fn unit_vectors_stay_unit_and_negative_dot_behaves() {
    let out = SwapOptimizerBuilder::new(&[8, 8, 4], SampleSpace::Hemisphere)
        .distance(Distance::NegDot)
        .max_swaps(3000)
        .build()
        .unwrap()
        .optimize(&mut Silent)
        .unwrap();
    for v in out.mask.values().chunks(3) {
        let n = v.iter().map(|x| (*x as f64).powi(2)).sum::<f64>().sqrt();
        assert!((n - 1.0).abs() < 1e-6 && v[2] >= 0.0);
    }
    let a = [0.6f32, 0.8, 0.0];
    let b = [0.0f32, 0.6, 0.8];
    let nd = Distance::NegDot;
    assert_eq!(nd.between(&a, &b), nd.between(&b, &a));
    assert!(nd.between(&a, &a).abs() < 1e-6);
    assert!(nd.between(&a, &b) > nd.between(&a, &a));
    assert!((nd.between(&a, &[-0.6, -0.8, 0.0]) - 2.0).abs() < 1e-6);
    assert!(
        SwapOptimizerBuilder::new(&[4, 4], SampleSpace::Uniform(2))
            .distance(Distance::NegDot)
            .build()
            .is_err()
    );
}

#[test]
fn stiff_sigmas_give_finite_energies() {
    for (sigma, value_sigma) in [(0.05, 1.0), (1000.0, 1.0), (1.9, 1e-4), (0.05, 1e-4)] {
        let opt = SwapOptimizerBuilder::new(&[8, 6, 3], SampleSpace::Uniform(2))
            .sigma(&[sigma])
            .value_sigma(value_sigma)
            .max_swaps(500)
            .build()
            .unwrap();
        let out = opt.optimize(&mut Silent).unwrap();
        for c in &out.trace {
            assert!(
                c.energy.is_finite() && c.energy >= 0.0,
                "σ {sigma} value σ {value_sigma}: {}",
                c.energy
            );
        }
    }
    assert!(
        SwapOptimizerBuilder::new(&[4, 4], SampleSpace::Uniform(2))
            .value_sigma(0.0)
            .build()
            .is_err()
    );
    assert!(
        SwapOptimizerBuilder::new(&[4, 4], SampleSpace::Uniform(5))
            .build()
            .is_err()
    );
    assert!(
        SwapOptimizerBuilder::new(&[4, 4], SampleSpace::Uniform(2))
            .sigma(&[f64::NAN])
            .build()
            .is_err()
    );
}

#[test]
fn stratified_over_time_keeps_each_pixel_stratified() {
    let dims = [8, 8, 8];
    let opt = SwapOptimizerBuilder::new(&dims, SampleSpace::Uniform(1))
        .stratified_time(true)
        .max_swaps(20_000)
        .build()
        .unwrap();
    let out = opt.optimize(&mut Silent).unwrap();
    // Every pixel's 8 values fall in 8 different eighths of [−1, 1].
    for p in 0..64 {
        let mut bins: Vec<usize> = (0..8)
            .map(|z| (((out.mask.values()[z * 64 + p] + 1.0) / 2.0 * 8.0) as usize).min(7))
            .collect();
        bins.sort_unstable();
        assert_eq!(bins, (0..8).collect::<Vec<_>>(), "pixel {p}");
    }
    // No energy between slices: the energy is the sum of the slices' 2-D energies.
    let t = out.trace.last().unwrap();
    assert!(t.accepted > 0 && t.energy < out.trace[0].energy);
    let slice = SwapOptimizerBuilder::new(&[8, 8], SampleSpace::Uniform(1))
        .build()
        .unwrap();
    let per_slice: f64 = (0..8)
        .map(|z| {
            slice
                .energy()
                .total(&out.mask.values()[z * 64..(z + 1) * 64])
        })
        .sum();
    assert!((per_slice - opt.energy().total(out.mask.values())).abs() < 1e-6 * per_slice);
}

/// The per-channel terms: windowed energies and swap deltas still equal brute force, the
/// table still matches the exact term, and bad weights are refused.
#[test]
fn channel_terms_keep_the_energy_exact() {
    for (dims, groups, space) in [
        (&[6usize, 5, 4][..], "2Dx1D", SampleSpace::Uniform(2)),
        (&[4, 4, 3, 3], "2Dx1Dx1D", SampleSpace::Uniform(3)),
        (&[7, 7], "2D", SampleSpace::Uniform(1)),
    ] {
        let (shape, g, kernel, e) = energy_for(dims, groups, 1.9, &space, Distance::L2, 1.0);
        let e = e.with_channel_weight(0.3).unwrap();
        let mut rng = SplitMix64::new(5, 0);
        let v = space.stratified(shape.cells(), &mut rng);
        let (total, brute) = (e.total(&v), reference_total(&shape, &g, &kernel, &e, &v));
        assert!(
            (total - brute).abs() < 1e-9 * brute,
            "{dims:?}: {total} vs {brute}"
        );
        let mut coords = vec![0; shape.ndim()];
        let (p, q) = (1, shape.cells() - 2);
        let mut w = v.clone();
        let d = space.dim();
        for k in 0..d {
            w.swap(p * d + k, q * d + k);
        }
        let delta = e.swap_delta(&v, p, q, &mut coords);
        let after = reference_total(&shape, &g, &kernel, &e, &w);
        assert!(
            (brute + delta - after).abs() < 1e-6 * brute,
            "{dims:?}: delta {delta}"
        );
        for (a, b) in v.chunks(d).zip(v.chunks(d).skip(1)) {
            let (t, x) = (e.value_term(a, b) as f64, e.value_term_exact(a, b));
            assert!((t - x).abs() < 1e-6 * 3.0, "table {t} exact {x}");
        }
        // Without the weight the terms are lower by exactly the channel sum.
        let (_, _, _, plain) = energy_for(dims, groups, 1.9, &space, Distance::L2, 1.0);
        assert!(plain.total(&v) < total);
    }
    let (_, _, _, e) = energy_for(
        &[4, 4],
        "2D",
        1.9,
        &SampleSpace::Uniform(2),
        Distance::L2,
        1.0,
    );
    for bad in [-0.1, f64::NAN, f64::INFINITY] {
        assert!(e.clone().with_channel_weight(bad).is_err(), "{bad}");
    }
}

/// With the per-channel terms, the swaps keep each channel bluer (its own FAST-style
/// energy, measured here by the channel's scalar energy) than without, at the same count.
#[test]
fn channel_weight_keeps_the_channels_blue() {
    let run = |lambda: f64| {
        SwapOptimizerBuilder::new(&[16, 16, 8], SampleSpace::Uniform(2))
            .seed(4)
            .channel_weight(lambda)
            .max_swaps(40_000)
            .build()
            .unwrap()
            .optimize(&mut Silent)
            .unwrap()
    };
    let (plain, weighted) = (run(0.0), run(0.3));
    // Each channel's energy as vec1 values under the same kernel.
    let (_, _, _, scalar) = energy_for(
        &[16, 16, 8],
        "2Dx1D",
        1.9,
        &SampleSpace::Uniform(1),
        Distance::L2,
        1.0,
    );
    for c in 0..2 {
        let of = |m: &stbn_core::VectorMask| {
            let v: Vec<f32> = m.values().iter().skip(c).step_by(2).copied().collect();
            scalar.total(&v)
        };
        assert!(
            of(&weighted.mask) < of(&plain.mask),
            "channel {c}: {} vs {}",
            of(&weighted.mask),
            of(&plain.mask)
        );
    }
}

#[test]
fn the_value_table_matches_the_exact_term() {
    for (space, dist) in [
        (SampleSpace::Uniform(1), Distance::L1),
        (SampleSpace::Uniform(2), Distance::L2),
        (SampleSpace::Uniform(3), Distance::LInf),
        (SampleSpace::Uniform(4), Distance::L2),
        (SampleSpace::Sphere, Distance::NegDot),
    ] {
        let (_, _, _, e) = energy_for(&[4, 4], "2D", 1.9, &space, dist, 1.0);
        let mut rng = SplitMix64::new(11, 0);
        let v = space.stratified(2000, &mut rng);
        let d = space.dim();
        for (a, b) in v.chunks(d).zip(v.chunks(d).skip(1)) {
            let t = e.value_term(a, b) as f64;
            let x = e.value_term_exact(a, b);
            assert!((t - x).abs() < 1e-6, "{dist:?}: table {t} exact {x}");
        }
    }
}

#[test]
fn stbn_initial_values_start_lower_and_keep_the_distribution() {
    for space in [
        SampleSpace::Uniform(2),
        SampleSpace::Circle,
        SampleSpace::Sphere,
    ] {
        let b = || {
            SwapOptimizerBuilder::new(&[16, 16, 4], space.clone())
                .seed(2)
                .max_swaps(0)
        };
        let stbn = b().build().unwrap();
        let strat = b().init(Init::Stratified).build().unwrap();
        assert_ne!(stbn.init(), Init::Stratified);
        let (a, c) = (stbn.initial_values(), strat.initial_values());
        let (ea, ec) = (stbn.energy().total(&a), strat.energy().total(&c));
        assert!(ea < ec, "{space:?}: STBN start {ea} vs stratified {ec}");
        // Still the sample space: unit vectors are unit, uniform values cover [−1, 1].
        let d = space.dim();
        if space.is_unit() {
            for v in a.chunks(d) {
                let n: f32 = v.iter().map(|x| x * x).sum::<f32>().sqrt();
                assert!((n - 1.0).abs() < 1e-6);
            }
        } else {
            let mut bins = [0usize; 8];
            for x in &a {
                bins[((x + 1.0) * 4.0) as usize] += 1;
            }
            assert!(bins.iter().all(|&b| b == a.len() / 8), "{bins:?}");
        }
    }
}

/// |running − exact| / exact at the end of `swaps` proposals on a 32×32×8 vec2 mask.
fn drift(swaps: u64, resync: Option<u64>) -> (f64, u64) {
    let mut b = SwapOptimizerBuilder::new(&[32, 32, 8], SampleSpace::Uniform(2))
        .seed(5)
        .init(Init::Stratified)
        .max_swaps(swaps);
    if let Some(r) = resync {
        b = b.resync_every(r);
    }
    let opt = b.build().unwrap();
    let out = opt.optimize(&mut Silent).unwrap();
    let last = out.trace.last().unwrap();
    let exact = opt.energy().total(out.mask.values());
    ((last.energy - exact).abs() / exact, last.accepted)
}

#[test]
fn the_running_energy_is_resynchronized_and_stays_close_over_long_runs() {
    // 5·10^5 proposals (≈ 60 per cell, most of the accepted swaps of a run): the energy an
    // energy-target stop reads, re-synced every 16·N proposals, against a full recomputation.
    // The window terms are summed in f64, so the drift is rounding of f64 sums (the f32 sums
    // of earlier versions drifted by 1.9e-9 here); 10^8 proposals: `cargo bench --bench swap`.
    let (synced, accepted) = drift(500_000, None);
    let (free, _) = drift(500_000, Some(u64::MAX));
    eprintln!(
        "drift after 5e5 proposals ({accepted} accepted): re-synced {synced:.3e}, never {free:.3e}"
    );
    assert!(accepted > 5_000, "{accepted}");
    assert!(synced <= 1e-9, "re-synced drift {synced:.3e}");
    assert!(free <= 1e-9, "drift without re-syncs {free:.3e}");
}

#[test]
fn refuses_over_the_memory_limit_before_allocating() {
    let b = || SwapOptimizerBuilder::new(&[64, 64, 16], SampleSpace::Uniform(2));
    let need = stbn_core::swap::swap_bytes(64 * 64 * 16, 2);
    let r = b().memory_limit(need - 1).build();
    assert!(
        matches!(r, Err(stbn_core::CoreError::MemoryLimit { needed, .. }) if needed == need),
        "{r:?}"
    );
    assert!(b().memory_limit(need).build().is_ok());
    // A mask of 2^30 cells is refused under the default limit, not allocated.
    let huge = SwapOptimizerBuilder::new(&[32768, 32768], SampleSpace::Uniform(4)).build();
    assert!(
        matches!(huge, Err(stbn_core::CoreError::MemoryLimit { .. })),
        "{huge:?}"
    );
}
