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
