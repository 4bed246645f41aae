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

#[test]
fn vector_delta_matches_the_brute_force_loss_and_the_polish_lowers_it() {
    use stbn_core::VectorMask;
    use stbn_core::vac::{ValueDistance, vector_fast_loss, vector_swap_delta};
    let c = VoidAndClusterBuilder::new(&[6, 5, 4])
        .filter(FilterSpec::default())
        .build()
        .unwrap();
    let mut rng = SplitMix64::new(3, 0);
    for (d, channels) in [(ValueDistance::Euclidean, 2), (ValueDistance::Arc, 3)] {
        let values: Vec<f32> = (0..120)
            .flat_map(|_| {
                let v: Vec<f64> = (0..channels).map(|_| rng.next_f64() * 2.0 - 1.0).collect();
                let norm = v.iter().map(|x| x * x).sum::<f64>().sqrt();
                v.into_iter()
                    .map(move |x| if d == ValueDistance::Arc { x / norm } else { x } as f32)
            })
            .collect();
        let mask = VectorMask::new(&[6, 5, 4], channels, values).unwrap();
        let base = vector_fast_loss(&c, &mask, d);
        for _ in 0..30 {
            let (p, q) = (rng.below(120) as usize, rng.below(120) as usize);
            if p == q {
                continue;
            }
            let mut v = mask.values().to_vec();
            for k in 0..channels {
                v.swap(p * channels + k, q * channels + k);
            }
            let swapped = VectorMask::new(&[6, 5, 4], channels, v).unwrap();
            let want = vector_fast_loss(&c, &swapped, d) - base;
            let got = vector_swap_delta(&c, &mask, d, p, q);
            assert!(
                (got - want).abs() <= 1e-9 * base.abs(),
                "{d:?} {p} {q}: {got} vs {want}"
            );
        }
        let budget = PolishBudget {
            swaps: Some(2000),
            time: None,
            radius: 2,
            ..PolishBudget::default()
        };
        let out = c.polish_vectors(mask, d, &budget, &mut Silent).unwrap();
        let after = vector_fast_loss(&c, &out.mask, d);
        assert!(out.accepted > 0, "{d:?}: random values improve");
        assert!(after < base, "{d:?}: {base} → {after}");
        assert!((after - base - out.loss_change).abs() <= 1e-9 * base.abs());
    }
}
