//! A run laid out with another axis first gives the reference's ranks and those of the
//! shape's own layout, split or not, and its snapshots and states are in the shape's order.

use crate::filter::{Combine, Filter, FilterSpec};
use crate::vac::reference;
use crate::{
    AxisGroups, Event, Flow, Layout, Observer, ResumeState, Silent, VoidAndCluster,
    VoidAndClusterBuilder,
};

/// Whether `config` runs with another axis laid out first.
fn relaid(config: &VoidAndCluster) -> bool {
    crate::layout::first_axis(&config.shape, &config.kernel, config.layout).is_some()
}

fn product(dims: &[usize]) -> VoidAndClusterBuilder {
    VoidAndClusterBuilder::new(dims)
        .filter(FilterSpec::default())
        .seed(4)
}

fn gauss_3d(dims: &[usize]) -> VoidAndClusterBuilder {
    VoidAndClusterBuilder::new(dims)
        .groups(AxisGroups::parse("3D").unwrap())
        .sigma(&[0.8, 0.8, 60.0])
}

/// The ranks of `b`'s configuration run in the shape's own layout.
fn own_layout(b: &VoidAndClusterBuilder) -> Vec<u32> {
    let cfg = b.clone().layout(Layout::Shape).build().unwrap();
    assert!(!relaid(&cfg));
    cfg.generate(&mut Silent).unwrap().as_slice().to_vec()
}

#[test]
fn relaid_runs_match_the_reference_and_the_shapes_own_layout() {
    let cases = [
        product(&[8, 8, 16]),
        product(&[6, 5, 16]).seed(9),
        VoidAndClusterBuilder::new(&[4, 4, 32]).filter(FilterSpec {
            spatial: Filter::Box(3),
            temporal: Filter::Ema(0.05),
            combine: Combine::Product,
        }),
        // Gaussian kernels whose σ along z reaches every frame, on toroidal axes or not.
        gauss_3d(&[5, 4, 16]),
        gauss_3d(&[8, 8, 16]).non_toroidal(0),
        gauss_3d(&[7, 6, 16]).non_toroidal(1).seed(1),
        // Windows over part of z (21 of 32 frames), and FAST's weighted EMA (51 of 64).
        gauss_3d(&[6, 5, 32]).sigma(&[0.8, 0.8, 3.2]),
        gauss_3d(&[4, 4, 32])
            .sigma(&[0.8, 0.8, 3.2])
            .non_toroidal(0),
        VoidAndClusterBuilder::new(&[3, 3, 64]).filter(FilterSpec {
            temporal: Filter::WeightedEma {
                alpha: 0.1,
                beta: 0.1,
            },
            ..FilterSpec::default()
        }),
    ];
    for b in cases {
        let cfg = b.clone().build().unwrap();
        let dims = cfg.shape().dims().to_vec();
        assert!(relaid(&cfg), "{dims:?} is not laid out anew");
        let fast = cfg.generate(&mut Silent).unwrap();
        assert!(fast.is_permutation(), "{dims:?}");
        assert_eq!(
            fast.as_slice(),
            reference::generate(&cfg).as_slice(),
            "{dims:?}"
        );
        assert_eq!(fast.as_slice(), own_layout(&b), "{dims:?}");
    }
}

#[test]
fn kernels_with_short_rows_elsewhere_keep_the_shapes_layout() {
    for b in [
        VoidAndClusterBuilder::new(&[32, 32, 16]),
        VoidAndClusterBuilder::new(&[16, 16, 16]).sigma(&[1.9, 1.9, 60.0]),
        product(&[16, 16, 12]),
        product(&[16, 16, 16]).filter(FilterSpec {
            combine: Combine::Separate(0.5),
            ..FilterSpec::default()
        }),
    ] {
        let cfg = b.build().unwrap();
        assert!(!relaid(&cfg), "{:?}", cfg.shape().dims());
    }
}

/// Keeps every state and snapshot a run sends.
#[derive(Default)]
struct KeepAll {
    states: Vec<ResumeState>,
    snapshots: Vec<Vec<u32>>,
}

impl Observer for KeepAll {
    fn event(&mut self, event: Event<'_>) -> Flow {
        match event {
            Event::State(s) => self.states.push(s),
            Event::Snapshot { ranks } => self.snapshots.push(ranks.to_vec()),
            _ => {}
        }
        Flow::Continue
    }
    fn wants_snapshot(&self) -> bool {
        true
    }
    fn wants_state(&self) -> bool {
        true
    }
}

#[test]
fn split_runs_states_and_snapshots_are_the_shapes_own() {
    for threads in [1, 2] {
        let b = product(&[8, 8, 64]).threads(threads);
        let cfg = b.clone().build().unwrap();
        assert!(relaid(&cfg));
        let own = own_layout(&b);
        let in_shape = b.layout(Layout::Shape).build().unwrap();
        let mut keep = KeepAll::default();
        let ranks = cfg.generate(&mut keep).unwrap();
        assert_eq!(ranks.as_slice(), own, "{threads} threads");
        assert!(keep.states.len() >= 2 && !keep.snapshots.is_empty());
        for snap in &keep.snapshots {
            for (c, (&s, &r)) in snap.iter().zip(&own).enumerate() {
                assert!(
                    s == u32::MAX || s == r,
                    "snapshot cell {c}: {s}, ranked {r}"
                );
            }
        }
        for s in keep.states {
            let ResumeState::VoidAndCluster(s) = s else {
                panic!("another kind of state")
            };
            // The state resumes the same in either layout.
            let in_own = in_shape.resume(s.clone(), &mut Silent).unwrap();
            assert_eq!(in_own.as_slice(), own, "{threads} threads, own layout");
            let relaid = cfg.resume(s, &mut Silent).unwrap();
            assert_eq!(relaid.as_slice(), own, "{threads} threads, relaid");
        }
    }
}

#[test]
fn rows_over_most_of_x_match_the_reference() {
    // Rows run as the whole x axis in the shape's own layout: 13 or 27 of 16 or 32 cells.
    for b in [
        VoidAndClusterBuilder::new(&[16, 4, 4]),
        VoidAndClusterBuilder::new(&[32, 6]).sigma(&[4.0]).seed(2),
        VoidAndClusterBuilder::new(&[16, 5, 3])
            .groups(AxisGroups::parse("3D").unwrap())
            .non_toroidal(1),
    ] {
        let cfg = b.build().unwrap();
        let fast = cfg.generate(&mut Silent).unwrap();
        let dims = cfg.shape().dims().to_vec();
        assert_eq!(
            fast.as_slice(),
            reference::generate(&cfg).as_slice(),
            "{dims:?}"
        );
    }
}
