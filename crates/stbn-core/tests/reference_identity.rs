//! The fast generator must return exactly the reference's ranks.

use stbn_core::vac::{incremental_energy, reference};
use stbn_core::{AxisGroups, Silent, Truncation, VoidAndCluster, VoidAndClusterBuilder};

fn config(dims: &[usize], groups: &str) -> VoidAndClusterBuilder {
    VoidAndClusterBuilder::new(dims).groups(AxisGroups::parse(groups).unwrap())
}

fn check(c: VoidAndCluster) {
    let fast = c.generate(&mut Silent).unwrap();
    assert!(fast.is_permutation(), "not a permutation: {:?}", c.shape());
    let slow = reference::generate(&c);
    assert_eq!(
        fast.as_slice(),
        slow.as_slice(),
        "fast != reference for {:?} {} σ {:?}",
        c.shape(),
        c.groups(),
        c.sigma()
    );
}

#[test]
fn every_preset_matches_the_reference() {
    for (dims, groups) in [
        (&[8, 8][..], "2D"),
        (&[7, 5][..], "2D"),
        (&[6, 6, 4][..], "2Dx1D"),
        (&[4, 4, 3, 3][..], "2Dx1Dx1D"),
        (&[4, 4, 4, 4][..], "2Dx2D"),
        (&[4, 5, 6][..], "3D"),
        (&[5, 4, 3][..], "1Dx1Dx1D"),
        (&[4, 4, 3, 2][..], "3Dx1D"),
        (&[37][..], "1D"),
    ] {
        for seed in [0, 1] {
            check(config(dims, groups).seed(seed).build().unwrap());
        }
    }
}

#[test]
fn odd_sizes_and_axes_of_one_and_two() {
    for dims in [
        &[3, 5, 7][..],
        &[4, 4, 2],
        &[2, 2, 2],
        &[1, 8, 8],
        &[8, 1, 8],
        &[9, 9, 1],
    ] {
        check(config(dims, "2Dx1D").seed(3).build().unwrap());
    }
    check(config(&[1, 1], "2D").build().unwrap());
    check(config(&[2, 1], "2D").build().unwrap());
}

#[test]
fn non_toroidal_axes_get_a_real_phase_three() {
    for axis in [0, 1, 2] {
        check(
            config(&[6, 5, 6], "2Dx1D")
                .non_toroidal(axis)
                .seed(axis as u64)
                .build()
                .unwrap(),
        );
    }
    check(
        config(&[9, 9], "2D")
            .non_toroidal(0)
            .non_toroidal(1)
            .build()
            .unwrap(),
    );
}

#[test]
fn several_sigmas_cutoffs_and_weights() {
    for sigma in [
        &[0.05][..],
        &[0.7],
        &[1.5],
        &[1.9, 1.9, 1.5],
        &[3.0],
        &[1000.0],
    ] {
        check(
            config(&[6, 7, 5], "2Dx1D")
                .sigma(sigma)
                .seed(9)
                .build()
                .unwrap(),
        );
    }
    check(
        config(&[6, 6, 6], "2Dx1D")
            .truncation(Truncation::None)
            .build()
            .unwrap(),
    );
    check(
        config(&[6, 6, 6], "2Dx1D")
            .truncation(Truncation::Cutoff(0.2))
            .build()
            .unwrap(),
    );
    check(
        config(&[6, 6, 6], "2Dx1D")
            .weights(&[1.0, 3.5])
            .density(0.3)
            .build()
            .unwrap(),
    );
}

/// Every path of the window update (rows added straight from the table inside the shape,
/// rows crossing the x edge, rows wrapping or falling off other axes) against energies
/// recomputed from scratch, on shapes large enough to have an inside.
#[test]
fn incremental_energy_does_not_drift() {
    let cases = [
        config(&[9, 7, 6], "2Dx1D").non_toroidal(1),
        config(&[40, 33, 30], "2Dx1D").non_toroidal(1),
        config(&[70, 9], "2D").non_toroidal(0),
        config(&[48, 20], "2D"),
        config(&[20, 18, 17, 16], "2Dx2D").non_toroidal(2),
        config(&[18, 16, 15, 14], "2Dx1Dx1D"),
    ];
    for (k, c) in cases.into_iter().enumerate() {
        let c = c.build().unwrap();
        let n = c.shape().cells();
        // Dense on the smallest shape (the N×N reference), sparse on the others.
        let (cells, slow): (Vec<usize>, Vec<u64>) = if k == 0 {
            let cells: Vec<usize> = (0..n).filter(|i| (i * 7919) % 5 < 2).collect();
            let mut on = vec![false; n];
            for &i in &cells {
                on[i] = true;
            }
            let slow = reference::energy_field(&c, &on, true);
            (cells, slow)
        } else {
            let cells: Vec<usize> = (0..n).filter(|i| (i * 7919) % 211 == 0).collect();
            let slow = reference::energy_of_cells(&c, &cells);
            (cells, slow)
        };
        let fast = incremental_energy(&c, &cells);
        let drift = fast
            .iter()
            .zip(&slow)
            .map(|(&a, &b)| (a as i64 - b as i64).abs())
            .max()
            .unwrap();
        println!(
            "{:?}: max drift between incremental and recomputed energy: {drift}",
            c.shape().dims()
        );
        assert_eq!(drift, 0, "{:?}", c.shape().dims());
    }
}

#[test]
fn filter_kernels_match_the_reference() {
    use stbn_core::{Combine, Filter, FilterSpec};
    let specs = [
        FilterSpec::default(),
        FilterSpec {
            combine: Combine::Separate(0.5),
            ..FilterSpec::default()
        },
        FilterSpec {
            spatial: Filter::Box(3),
            temporal: Filter::WeightedEma {
                alpha: 0.1,
                beta: 0.1,
            },
            combine: Combine::Product,
        },
        FilterSpec {
            spatial: Filter::Binomial(1),
            temporal: Filter::Gauss(1.0),
            combine: Combine::Separate(0.3),
        },
    ];
    for spec in specs {
        for dims in [&[8, 8, 6][..], &[7, 5, 9], &[6, 6, 2]] {
            check(
                VoidAndClusterBuilder::new(dims)
                    .filter(spec)
                    .seed(2)
                    .build()
                    .unwrap(),
            );
        }
    }
    // 2-D: the product of the spatial filter alone.
    check(
        VoidAndClusterBuilder::new(&[9, 7])
            .filter(FilterSpec::default())
            .build()
            .unwrap(),
    );
}
