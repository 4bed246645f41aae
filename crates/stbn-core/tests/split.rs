//! A void-and-cluster search split between two threads ranks every cell as the
//! single-threaded one does, on every grouping, on non-toroidal axes (phase 3's shift), from
//! any saved state (in either mode), and stops cleanly when cancelled.

use stbn_core::{
    AxisGroups, CoreError, Event, Flow, Observer, Phase, ResumeState, Silent, VoidAndClusterBuilder,
};

mod common;
use common::Keep;

/// Shapes the split accepts: x a multiple of 64, the other axes even.
fn cases() -> Vec<VoidAndClusterBuilder> {
    let b = |dims: &[usize], groups: &str| {
        VoidAndClusterBuilder::new(dims)
            .groups(AxisGroups::parse(groups).unwrap())
            .seed(5)
    };
    vec![
        b(&[64, 6, 6, 4], "2Dx2D"),
        b(&[64, 8, 10], "2Dx1D"),
        b(&[128, 4, 4, 6], "2Dx1Dx1D"),
        b(&[64, 6, 4], "3D"),
        b(&[64, 4, 6, 6], "2Dx2D").non_toroidal(2),
        b(&[64, 10, 6], "2Dx1D").non_toroidal(1).sigma(&[1.2]),
        // Stiff cases: axes of 2, tiny and huge σ, an axis of 1 (which the split refuses).
        b(&[64, 2, 2, 2], "2Dx2D"),
        b(&[64, 2], "2D"),
        b(&[128, 2, 4], "2Dx1D").non_toroidal(2).sigma(&[0.3]),
        b(&[64, 4, 4, 2], "2Dx2D").sigma(&[20.0]),
        b(&[64, 1, 4], "2Dx1D"),
        // Large enough for full batches, with picks whose windows meet now and then.
        b(&[128, 32, 16], "2Dx1D"),
        b(&[64, 8, 8, 8], "2Dx1Dx1D").sigma(&[2.5]),
    ]
}

#[test]
fn split_and_single_thread_searches_give_the_same_ranks() {
    for b in cases() {
        let one = b.clone().threads(1).build().unwrap();
        let two = b.threads(2).build().unwrap();
        let dims = one.shape().dims().to_vec();
        let a = one.generate(&mut Silent).unwrap();
        assert!(a.is_permutation(), "{dims:?}");
        assert_eq!(two.generate(&mut Silent).unwrap(), a, "{dims:?}");
    }
}

#[test]
fn states_of_a_split_search_resume_in_either_mode() {
    for b in [cases().remove(0), cases().remove(4)] {
        // 1024 initial cells of the 9216: phase 2 starts on a report point, so its first
        // state is taken while phase 1 (on the other thread) has barely begun, however the
        // two threads are scheduled.
        let b = b.density(1024.0 / 9216.0);
        let two = b.clone().threads(2).build().unwrap();
        let one = b.threads(1).build().unwrap();
        let whole = one.generate(&mut Silent).unwrap();
        let mut keep = Keep::default();
        assert_eq!(two.generate(&mut keep).unwrap(), whole);
        // Phase 1 runs first in a split search: its states hold phase 1's words.
        let during_phase_1 = keep.0.iter().filter(|s| match s {
            ResumeState::VoidAndCluster(s) => !s.phase1_complete(),
            _ => false,
        });
        assert!(during_phase_1.count() >= 1);
        assert!(keep.0.len() >= 3, "{} states", keep.0.len());
        for s in keep.0 {
            let ResumeState::VoidAndCluster(s) = s else {
                panic!("a void-and-cluster run sent another state")
            };
            let done = s.done();
            assert_eq!(
                two.resume(s.clone(), &mut Silent).unwrap(),
                whole,
                "split, {done}"
            );
            assert_eq!(
                one.resume(s, &mut Silent).unwrap(),
                whole,
                "one thread, {done}"
            );
        }
        // And a single-threaded run's states resume split.
        let mut keep = Keep::default();
        one.generate(&mut keep).unwrap();
        for s in keep.0 {
            let ResumeState::VoidAndCluster(s) = s else {
                panic!("a void-and-cluster run sent another state")
            };
            assert_eq!(two.resume(s, &mut Silent).unwrap(), whole);
        }
    }
}

#[test]
fn every_case_resumed_split_from_one_threads_states_gives_its_ranks() {
    // A fresh split run hands over wherever phase 1 happens to end; resuming from a state
    // takes the split path at a known rank, whatever the threads' timing.
    for b in cases() {
        let one = b.clone().threads(1).build().unwrap();
        let two = b.threads(2).build().unwrap();
        let dims = one.shape().dims().to_vec();
        let mut keep = Keep::default();
        let whole = one.generate(&mut keep).unwrap();
        for s in keep.0 {
            let ResumeState::VoidAndCluster(s) = s else {
                panic!("a void-and-cluster run sent another state")
            };
            let done = s.done();
            assert_eq!(
                two.resume(s, &mut Silent).unwrap(),
                whole,
                "{dims:?}, {done}"
            );
        }
    }
}

/// Cancels at the `k`-th progress report.
struct CancelAt(usize);

impl Observer for CancelAt {
    fn event(&mut self, event: Event<'_>) -> Flow {
        if let Event::Progress { .. } = event {
            if self.0 == 0 {
                return Flow::Cancel;
            }
            self.0 -= 1;
        }
        Flow::Continue
    }
}

#[test]
fn a_cancelled_split_search_stops_both_threads() {
    let cfg = cases().remove(0).threads(2).build().unwrap();
    for k in [0, 1, 3, 6] {
        let r = cfg.generate(&mut CancelAt(k));
        assert!(
            matches!(r, Err(CoreError::Cancelled)),
            "cancelled at report {k}"
        );
    }
}

/// With updates too narrow to split (2Dx1D), only the relaxation is split (where two cores
/// are there); the ranks stay those of one thread.
#[test]
fn a_split_relaxation_gives_the_same_ranks() {
    let b = VoidAndClusterBuilder::new(&[64, 64, 32]).seed(2);
    let auto = b.clone().build().unwrap().generate(&mut Silent).unwrap();
    let one = b.threads(1).build().unwrap().generate(&mut Silent).unwrap();
    assert_eq!(auto, one);
}

/// Keeps the phases a run announces and its last progress report.
#[derive(Default)]
struct Phases {
    seen: Vec<Phase>,
    done: Vec<u64>,
}

impl Observer for Phases {
    fn event(&mut self, event: Event<'_>) -> Flow {
        match event {
            Event::Phase(p) => self.seen.push(p),
            Event::Progress { done, .. } => self.done.push(done),
            _ => {}
        }
        Flow::Continue
    }
}

/// A split search runs phase 2 on one thread beside phase 1, then hands over to the split
/// at a report point: each phase is announced once, in order, and progress never goes back.
#[test]
fn a_handed_over_search_announces_each_phase_once() {
    for b in [cases().remove(11), cases().remove(12)] {
        let two = b.clone().threads(2).build().unwrap();
        let one = b.threads(1).build().unwrap();
        let mut phases = Phases::default();
        assert_eq!(
            two.generate(&mut phases).unwrap(),
            one.generate(&mut Silent).unwrap()
        );
        assert_eq!(
            phases.seen,
            [Phase::InitialPattern, Phase::FillVoids, Phase::SecondHalf]
        );
        assert!(
            phases.done.windows(2).all(|w| w[0] <= w[1]),
            "{:?}",
            phases.done
        );
        assert_eq!(phases.done.last(), Some(&(one.shape().cells() as u64)));
    }
}
