//! Stiff and extreme cases: degenerate kernels, tiny and thin shapes, determinism,
//! cancellation and the observer's event order.

use stbn_core::{
    AxisGroups, CoreError, Event, Flow, Phase, Silent, Truncation, VoidAndClusterBuilder,
};

fn vac(dims: &[usize]) -> VoidAndClusterBuilder {
    VoidAndClusterBuilder::new(dims)
}

#[test]
fn delta_and_flat_kernels_still_give_permutations() {
    for sigma in [0.05, 1000.0] {
        for trunc in [Truncation::default(), Truncation::None] {
            let c = vac(&[16, 16, 8])
                .sigma(&[sigma])
                .truncation(trunc)
                .build()
                .unwrap();
            assert!(c.kernel().max_energy < 1 << 31);
            let r = c.generate(&mut Silent).unwrap();
            assert!(r.is_permutation(), "σ {sigma} {trunc:?}");
            assert!(
                r.to_f32()
                    .iter()
                    .all(|v| v.is_finite() && *v > 0.0 && *v < 1.0)
            );
        }
    }
}

#[test]
fn tiny_and_thin_shapes() {
    for dims in [
        &[1][..],
        &[1, 1],
        &[2, 2, 2],
        &[1, 64, 64],
        &[64, 1, 4],
        &[3, 3, 1, 1],
    ] {
        let r = vac(dims).build().unwrap().generate(&mut Silent).unwrap();
        assert!(r.is_permutation(), "{dims:?}");
    }
}

#[test]
fn non_power_of_two_sizes() {
    let r = vac(&[45, 37, 11])
        .non_toroidal(2)
        .build()
        .unwrap()
        .generate(&mut Silent)
        .unwrap();
    assert!(r.is_permutation());
}

#[test]
fn same_seed_same_ranks_other_seed_other_ranks() {
    let make = |seed| {
        vac(&[32, 32, 8])
            .seed(seed)
            .build()
            .unwrap()
            .generate(&mut Silent)
            .unwrap()
    };
    assert_eq!(make(5), make(5));
    assert_ne!(make(5), make(6));
}

#[test]
fn observer_sees_phases_in_order_and_can_cancel() {
    let c = vac(&[64, 64, 4])
        .groups(AxisGroups::parse("2Dx1D").unwrap())
        .build()
        .unwrap();
    let mut phases = Vec::new();
    let mut last = 0;
    let mut finished = false;
    let r = c.generate(&mut |e: Event<'_>| {
        match e {
            Event::Phase(p) => phases.push(p),
            Event::Progress { done, total } => {
                assert!(done >= last && done <= total);
                last = done;
            }
            Event::Finished { .. } => finished = true,
            _ => {}
        }
        Flow::Continue
    });
    assert!(r.is_ok() && finished);
    assert_eq!(last, 64 * 64 * 4);
    assert_eq!(
        phases,
        [Phase::InitialPattern, Phase::FillVoids, Phase::SecondHalf]
    );

    let mut calls = 0;
    let r = c.generate(&mut |e: Event<'_>| {
        if matches!(e, Event::Progress { .. }) {
            calls += 1;
        }
        if calls >= 3 {
            Flow::Cancel
        } else {
            Flow::Continue
        }
    });
    assert_eq!(r, Err(CoreError::Cancelled));
}

#[test]
fn snapshots_show_ranks_so_far() {
    struct Snap(Vec<usize>);
    impl stbn_core::Observer for Snap {
        fn event(&mut self, e: Event<'_>) -> Flow {
            if let Event::Snapshot { ranks } = e {
                self.0
                    .push(ranks.iter().filter(|&&r| r != u32::MAX).count());
            }
            Flow::Continue
        }
        fn wants_snapshot(&self) -> bool {
            true
        }
    }
    let mut s = Snap(Vec::new());
    vac(&[64, 64]).build().unwrap().generate(&mut s).unwrap();
    assert!(s.0.len() > 2);
    assert!(s.0.windows(2).all(|w| w[0] < w[1]));
}

#[test]
fn extreme_group_weights_still_give_a_permutation_and_follow_the_heavy_group() {
    use stbn_core::{Silent, VoidAndClusterBuilder};
    for w in [[1e-6, 1e6], [1e6, 1e-6], [1e-6, 1e-6], [1e6, 1e6]] {
        let r = VoidAndClusterBuilder::new(&[16, 16, 8])
            .weights(&w)
            .seed(2)
            .build()
            .unwrap()
            .generate(&mut Silent)
            .unwrap();
        assert!(r.is_permutation(), "weights {w:?}");
    }
    // A vanishing weight does not break the fixed-point energies: the heavy group still
    // shapes the mask (XY weight 1e6 gives blue slices; XY weight 1e-6 leaves them whiter).
    let lf = |w: [f64; 2]| {
        let r = VoidAndClusterBuilder::new(&[32, 32, 8])
            .weights(&w)
            .build()
            .unwrap()
            .generate(&mut Silent)
            .unwrap();
        stbn_analysis_free_xy_ratio(&r)
    };
    assert!(lf([1e6, 1e-6]) < lf([1e-6, 1e6]));
}

/// The share of each XY slice's non-DC power below 0.15 cycles/pixel, by a direct DFT.
fn stbn_analysis_free_xy_ratio(r: &stbn_core::Ranks) -> f64 {
    let v = stbn_core::ScalarMask::from_ranks(r);
    let (w, h) = (32usize, 32usize);
    let mut low = 0.0;
    let mut all = 0.0;
    for z in 0..8 {
        let s = &v.values()[z * w * h..(z + 1) * w * h];
        let mean = s.iter().map(|&x| f64::from(x)).sum::<f64>() / (w * h) as f64;
        for ky in 0..h {
            for kx in 0..w {
                if kx == 0 && ky == 0 {
                    continue;
                }
                let (mut re, mut im) = (0.0, 0.0);
                for y in 0..h {
                    for x in 0..w {
                        let a = std::f64::consts::TAU
                            * (kx as f64 * x as f64 / w as f64 + ky as f64 * y as f64 / h as f64);
                        let d = f64::from(s[y * w + x]) - mean;
                        re += d * a.cos();
                        im -= d * a.sin();
                    }
                }
                let p = re * re + im * im;
                let fx = if kx > w / 2 {
                    kx as f64 - w as f64
                } else {
                    kx as f64
                } / w as f64;
                let fy = if ky > h / 2 {
                    ky as f64 - h as f64
                } else {
                    ky as f64
                } / h as f64;
                all += p;
                if fx.hypot(fy) < 0.15 {
                    low += p;
                }
            }
        }
    }
    low / all
}
