//! Stopping a run at a saved state and continuing it gives the bytes of the run that never
//! stopped, for void and cluster (toroidal and not, 2-D to 4-D) and the swap
//! optimizer; a state from another configuration is refused, not followed.

use stbn_core::swap::{Annealing, SampleSpace, SwapOptimizerBuilder};
use stbn_core::{
    AxisGroups, CoreError, Event, Flow, Observer, ResumeState, Silent, VoidAndClusterBuilder,
};

mod common;
use common::Keep;

/// Stops the run at its `k`-th state, which it keeps.
struct StopAt(usize, Option<ResumeState>);

impl Observer for StopAt {
    fn event(&mut self, event: Event<'_>) -> Flow {
        if let Event::State(s) = event {
            if self.0 == 0 {
                self.1 = Some(s);
                return Flow::Cancel;
            }
            self.0 -= 1;
        }
        Flow::Continue
    }
    fn wants_state(&self) -> bool {
        true
    }
}

#[test]
fn void_and_cluster_resumed_from_any_state_gives_the_same_ranks() {
    for (dims, groups, non_toroidal) in [
        (&[96usize, 80][..], "2D", None),
        (&[32, 32, 16][..], "2Dx1D", None),
        (&[40, 30, 9][..], "2Dx1D", Some(2)),
        (&[12, 10, 8, 7][..], "2Dx2D", None),
    ] {
        let mut b = VoidAndClusterBuilder::new(dims)
            .groups(AxisGroups::parse(groups).unwrap())
            .seed(3);
        if let Some(a) = non_toroidal {
            b = b.non_toroidal(a);
        }
        let cfg = b.build().unwrap();
        let whole = cfg.generate(&mut Silent).unwrap();
        let mut keep = Keep::default();
        assert_eq!(cfg.generate(&mut keep).unwrap(), whole, "{dims:?} observed");
        let n = whole.as_slice().len() as u64;
        assert!(keep.0.len() >= 2, "{dims:?}: {} states", keep.0.len());
        // Before and after the half (phase 3, and its energy shift on non-toroidal axes).
        assert!(keep.0.iter().any(|s| s.progress().0 < n / 2), "{dims:?}");
        assert!(keep.0.iter().any(|s| s.progress().0 >= n / 2), "{dims:?}");
        for s in keep.0 {
            let ResumeState::VoidAndCluster(s) = s else {
                panic!("a void-and-cluster run sent another state")
            };
            let done = s.done();
            let resumed = cfg.resume(s, &mut Silent).unwrap();
            assert_eq!(resumed, whole, "{dims:?} resumed at rank {done}");
        }
    }
}

#[test]
fn a_run_stopped_while_phase_1_runs_resumes_both_phases() {
    // The first state of a run whose phase 1 has 26 000 cells to remove comes after ~1 400
    // ranks of phase 2: phase 1 is still running and hands over its words.
    let cfg = VoidAndClusterBuilder::new(&[128, 128, 16])
        .seed(2)
        .build()
        .unwrap();
    let whole = cfg.generate(&mut Silent).unwrap();
    let mut first = StopAt(0, None);
    assert_eq!(cfg.generate(&mut first), Err(CoreError::Cancelled));
    let Some(ResumeState::VoidAndCluster(s)) = first.1 else {
        panic!("no state")
    };
    assert!(
        !s.phase1_complete(),
        "phase 1 had finished at rank {}",
        s.done()
    );
    assert_eq!(cfg.resume(s, &mut Silent).unwrap(), whole);
}

#[test]
fn a_stopped_run_resumes_and_can_stop_again() {
    let cfg = VoidAndClusterBuilder::new(&[32, 32, 16])
        .seed(8)
        .build()
        .unwrap();
    let whole = cfg.generate(&mut Silent).unwrap();
    let mut first = StopAt(3, None);
    assert_eq!(cfg.generate(&mut first), Err(CoreError::Cancelled));
    let Some(ResumeState::VoidAndCluster(s)) = first.1 else {
        panic!("no state")
    };
    let mut second = StopAt(2, None);
    assert_eq!(cfg.resume(s, &mut second), Err(CoreError::Cancelled));
    let Some(ResumeState::VoidAndCluster(s)) = second.1 else {
        panic!("no second state")
    };
    assert_eq!(cfg.resume(s, &mut Silent).unwrap(), whole);
}

#[test]
fn a_state_from_another_configuration_is_refused() {
    let cfg = VoidAndClusterBuilder::new(&[32, 32, 8])
        .seed(1)
        .build()
        .unwrap();
    let mut stop = StopAt(1, None);
    let _ = cfg.generate(&mut stop);
    let Some(ResumeState::VoidAndCluster(s)) = stop.1 else {
        panic!("no state")
    };
    let other = VoidAndClusterBuilder::new(&[32, 32, 4]).build().unwrap();
    let denser = VoidAndClusterBuilder::new(&[32, 32, 8])
        .density(0.2)
        .build()
        .unwrap();
    for c in [other, denser] {
        match c.resume(s.clone(), &mut Silent) {
            Err(CoreError::Resume(why)) => eprintln!("refused: {why}"),
            r => panic!("expected a refusal, got {:?}", r.map(|_| ())),
        }
    }
}

#[test]
fn swap_optimization_resumed_from_any_state_gives_the_same_values() {
    let builders = [
        SwapOptimizerBuilder::new(&[16, 16, 8], SampleSpace::Uniform(2)).max_swaps(20_000),
        SwapOptimizerBuilder::new(&[16, 16, 4], SampleSpace::Circle)
            .stratified_time(true)
            .max_swaps(8_000),
        SwapOptimizerBuilder::new(&[16, 16, 4], SampleSpace::Uniform(1))
            .annealing(Annealing {
                start: 1.0,
                decay: 0.9995,
            })
            .max_swaps(8_000),
    ];
    for b in builders {
        let opt = b.seed(4).build().unwrap();
        let whole = opt.optimize(&mut Silent).unwrap();
        let mut keep = Keep::default();
        let seen = opt.optimize(&mut keep).unwrap();
        assert_eq!(seen.mask, whole.mask);
        assert!(keep.0.len() > 10, "{} states", keep.0.len());
        let step = keep.0.len() / 5;
        for s in keep.0.into_iter().step_by(step) {
            let ResumeState::Swap(s) = s else {
                panic!("a swap run sent another state")
            };
            let at = s.proposed();
            let resumed = opt.resume(s, &mut Silent).unwrap();
            assert_eq!(resumed.mask, whole.mask, "resumed at proposal {at}");
            assert_eq!(
                resumed.trace.last().unwrap().accepted,
                whole.trace.last().unwrap().accepted
            );
        }
    }
}
