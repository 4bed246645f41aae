//! The swap polish with FAST's loss: incremental ΔL against the brute-force loss, L never
//! rises, slices keep their values, the same seed gives the same ranks.

use stbn_core::rng::SplitMix64;
use stbn_core::vac::{PolishBudget, fast_loss, swap_delta};
use stbn_core::{Combine, Filter, FilterSpec, Silent, VoidAndCluster, VoidAndClusterBuilder};

fn configs() -> Vec<VoidAndCluster> {
    let product = FilterSpec::default();
    let separate = FilterSpec {
        combine: Combine::Separate(0.4),
        ..product
    };
    let boxy = FilterSpec {
        spatial: Filter::Box(3),
        temporal: Filter::WeightedEma {
            alpha: 0.2,
            beta: 0.1,
        },
        combine: Combine::Product,
    };
    let mut out = Vec::new();
    for (dims, spec) in [
        (&[6, 6, 4][..], product),
        (&[5, 7, 6], separate),
        (&[7, 5, 3], boxy),
        (&[9, 7], product),
    ] {
        out.push(
            VoidAndClusterBuilder::new(dims)
                .filter(spec)
                .seed(4)
                .build()
                .unwrap(),
        );
    }
    // Eq. 1's Gaussian kernel works too.
    out.push(VoidAndClusterBuilder::new(&[6, 5, 4]).build().unwrap());
    out
}

#[test]
fn incremental_delta_equals_the_brute_force_loss_difference() {
    for c in configs() {
        let ranks = c.generate(&mut Silent).unwrap().as_slice().to_vec();
        let n = ranks.len();
        let base = fast_loss(&c, &ranks);
        let mut rng = SplitMix64::new(9, 0);
        for _ in 0..40 {
            let p = rng.below(n as u64) as usize;
            let q = rng.below(n as u64) as usize;
            if p == q {
                continue;
            }
            let mut swapped = ranks.clone();
            swapped.swap(p, q);
            let want = fast_loss(&c, &swapped) - base;
            assert_eq!(
                swap_delta(&c, &ranks, p, q) as i128,
                want,
                "{:?} cells {p} {q}",
                c.shape().dims()
            );
        }
    }
}

#[test]
fn the_polish_never_raises_the_loss_and_keeps_each_slice_values() {
    let mut accepted = 0;
    for c in configs() {
        let ranks = c.generate(&mut Silent).unwrap();
        let before = fast_loss(&c, ranks.as_slice());
        let budget = PolishBudget {
            swaps: Some(3000),
            time: None,
            radius: 2,
            seed: 1,
            ..PolishBudget::default()
        };
        let out = c.polish(ranks.clone(), &budget, &mut Silent).unwrap();
        let after = fast_loss(&c, out.ranks.as_slice());
        assert!(
            after <= before,
            "{:?}: {before} → {after}",
            c.shape().dims()
        );
        assert_eq!(after - before, out.loss_change as i128);
        accepted += out.accepted;
        let s = c.shape().slice_cells();
        for (a, b) in ranks
            .as_slice()
            .chunks(s)
            .zip(out.ranks.as_slice().chunks(s))
        {
            let (mut a, mut b) = (a.to_vec(), b.to_vec());
            a.sort_unstable();
            b.sort_unstable();
            assert_eq!(a, b, "swaps stay inside a slice");
        }
        let again = c.polish(ranks, &budget, &mut Silent).unwrap();
        assert_eq!(again.ranks, out.ranks, "same seed, same swaps");
    }
    assert!(
        accepted > 0,
        "void and cluster is not already a local optimum everywhere"
    );
}

#[test]
fn a_polish_needs_a_budget() {
    let c = VoidAndClusterBuilder::new(&[8, 8]).build().unwrap();
    let r = c.generate(&mut Silent).unwrap();
    let none = PolishBudget {
        swaps: None,
        time: None,
        ..PolishBudget::default()
    };
    assert!(c.polish(r, &none, &mut Silent).is_err());
}
