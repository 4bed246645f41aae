use super::*;
use crate::rng::SplitMix64;
use crate::swap::{Distance, SampleSpace, SwapOptimizerBuilder, SwapScope};
use crate::{AxisGroups, Silent};

fn builder(dims: &[usize], space: SampleSpace) -> SwapOptimizerBuilder {
    SwapOptimizerBuilder::new(dims, space)
        .seed(7)
        .max_swaps(6000)
}

/// Every quick sum lies within its stated bound of the exact sum, and the padded copy
/// follows the values through swaps.
fn bounds<const D: usize>(b: SwapOptimizerBuilder) {
    let opt = b.build().unwrap();
    let e = &opt.energy;
    let mut values = super::super::arrays::as_arrays::<D>(&opt.initial_values());
    let fresh = Screen::new(e, &values).expect("toroidal");
    let mut plain = fresh.clone().portable();
    let mut narrow = fresh.clone().narrow();
    let mut sc = fresh;
    let n = values.len();
    let mut rng = SplitMix64::new(3, 0);
    let (mut c, mut c2) = (vec![0; opt.shape.ndim()], vec![0; opt.shape.ndim()]);
    let mut buf = Vec::new();
    for _ in 0..300 {
        let (p, q) = (rng.below(n as u64) as usize, rng.below(n as u64) as usize);
        opt.shape.coords(p, &mut c);
        opt.shape.coords(q, &mut c2);
        let (vp, vq) = (values[p], values[q]);
        let mut cs = vec![0; c.len()];
        let (a, _) = e.window_sum(&values, p, &vq, usize::MAX, &mut cs, &mut buf);
        let (b, _) = e.window_sum(&values, q, &vp, usize::MAX, &mut cs, &mut buf);
        let exact = a + b;
        for s in [&sc, &narrow, &plain] {
            let at = (s.index(&c), s.index(&c2));
            let quick = s.pair_sum(e, at, (&vp, &vq), f64::INFINITY) as f64;
            // Both windows: twice one window's bounds (as `rejects` takes them).
            let bound = 2.0 * s.rounding * exact + s.approximation / 2.0;
            assert!(
                (quick - exact).abs() <= bound,
                "{:?}: quick {quick} exact {exact} bound {bound}",
                opt.shape.dims()
            );
            // A threshold below the sum stops it there, at a partial sum below the whole.
            let part = s.pair_sum(e, at, (&vp, &vq), quick * 0.5) as f64;
            assert!(
                part >= quick * 0.5 && part <= quick * (1.0 + 1e-5),
                "{part} {quick}"
            );
        }
        // Swap and follow.
        values.swap(p, q);
        for s in [&mut sc, &mut narrow, &mut plain] {
            s.set(&c, values[p]);
            s.set(&c2, values[q]);
        }
    }
    let fresh = Screen::new(e, &values).unwrap();
    assert!(sc.padded == fresh.padded, "padded copy drifted");
}

#[test]
fn quick_sums_stay_within_their_bound() {
    bounds::<2>(builder(&[16, 16, 8], SampleSpace::Uniform(2)));
    bounds::<2>(builder(&[16, 16, 8], SampleSpace::Uniform(2)).channel_weight(0.3));
    bounds::<1>(builder(&[16, 16, 8], SampleSpace::Uniform(1)).channel_weight(0.1));
    bounds::<3>(builder(&[12, 10, 6], SampleSpace::Uniform(3)).channel_weight(0.1));
    bounds::<4>(builder(&[8, 8, 4], SampleSpace::Uniform(4)).channel_weight(0.1));
    bounds::<2>(builder(&[16, 16, 8], SampleSpace::Uniform(2)).exponent(false));
    bounds::<3>(builder(&[16, 16, 4], SampleSpace::Sphere));
    // Stiff value σ (table steps coarse, terms underflow) and huge σ (all terms ≈ 1).
    bounds::<2>(builder(&[16, 16, 8], SampleSpace::Uniform(2)).value_sigma(0.05));
    bounds::<2>(builder(&[16, 16, 8], SampleSpace::Uniform(2)).value_sigma(100.0));
    // Axes of 2 and 1 (windows wrap onto the same cell), and a 4-D grouping.
    bounds::<2>(builder(&[2, 16, 1], SampleSpace::Uniform(2)).sigma(&[3.0]));
    let g = AxisGroups::parse("2Dx1Dx1D").unwrap();
    bounds::<2>(builder(&[8, 8, 4, 4], SampleSpace::Uniform(2)).groups(g));
    // Other distances take the scalar quick loop.
    bounds::<2>(builder(&[16, 16, 8], SampleSpace::Uniform(2)).distance(Distance::L1));
    bounds::<2>(builder(&[16, 16, 4], SampleSpace::Circle).distance(Distance::NegDot));
}

/// Every proposal the quick look rejects (vector and plain loops, early stop included)
/// has an exact delta ≥ 0, and at least `share` of random proposals are rejected.
fn rejections<const D: usize>(b: SwapOptimizerBuilder, share: f64) {
    let opt = b.build().unwrap();
    let out = opt.optimize(&mut Silent).unwrap();
    let values = super::super::arrays::as_arrays::<D>(out.mask.values());
    let e = &opt.energy;
    let local = e.local_energies(&values);
    let sc = Screen::new(e, &values).unwrap();
    let screens = [sc.clone(), sc.clone().narrow(), sc.portable()];
    let nd = opt.shape.ndim();
    let (mut cp, mut cq, mut c) = (vec![0; nd], vec![0; nd], vec![0; nd]);
    let (mut buf, mut rng) = (Vec::new(), SplitMix64::new(5, 0));
    let mut rejected = [0usize; 3];
    let tries = 3000;
    for _ in 0..tries {
        let n = values.len() as u64;
        let (p, q) = (rng.below(n) as usize, rng.below(n) as usize);
        let (vp, vq) = (values[p], values[q]);
        let (a, wpq) = e.window_sum(&values, p, &vq, q, &mut c, &mut buf);
        let (b, _) = e.window_sum(&values, q, &vp, p, &mut c, &mut buf);
        let pair = (wpq * e.term(&vp, &vq)) as f64;
        let delta = 2.0 * ((a - (local[p] - pair)) + (b - (local[q] - pair)));
        opt.shape.coords(p, &mut cp);
        opt.shape.coords(q, &mut cq);
        for (k, s) in screens.iter().enumerate() {
            if s.rejects(e, (&cp, &cq), (&vp, &vq), (local[p], local[q])) {
                assert!(delta >= 0.0, "{p} {q}: rejected, delta {delta}");
                rejected[k] += 1;
            }
        }
    }
    let least = (share * tries as f64) as usize;
    assert!(
        rejected.iter().all(|&r| r >= least),
        "{rejected:?} of {tries}"
    );
}

#[test]
fn rejected_proposals_raise_the_exact_energy() {
    let b = |dims: &[usize], s| builder(dims, s).max_swaps(20_000);
    rejections::<2>(b(&[32, 32, 8], SampleSpace::Uniform(2)), 0.8);
    rejections::<2>(
        b(&[32, 32, 8], SampleSpace::Uniform(2)).channel_weight(0.08),
        0.8,
    );
    rejections::<1>(b(&[32, 32, 8], SampleSpace::Uniform(1)), 0.8);
    rejections::<3>(b(&[16, 16, 8], SampleSpace::Sphere), 0.5);
    rejections::<4>(
        b(&[8, 8, 8], SampleSpace::Uniform(4)).channel_weight(0.1),
        0.5,
    );
    // Stiff value σ (the table's coarse steps widen the vector loop's margin: it rejects
    // 15 %, the plain loop 97 %), and huge σ (every delta ≈ 0: nothing need be rejected).
    rejections::<2>(
        b(&[32, 32, 8], SampleSpace::Uniform(2)).value_sigma(0.05),
        0.1,
    );
    rejections::<2>(
        b(&[16, 16, 8], SampleSpace::Uniform(2)).value_sigma(100.0),
        0.0,
    );
    rejections::<2>(
        b(&[16, 16, 8], SampleSpace::Uniform(2)).distance(Distance::L1),
        0.5,
    );
}

/// The optimizer gives the same bytes, trace and energy with and without the screen.
fn same_run(b: SwapOptimizerBuilder) {
    let mut opt = b.build().unwrap();
    let with = opt.optimize(&mut Silent).unwrap();
    opt.screen = false;
    let without = opt.optimize(&mut Silent).unwrap();
    assert_eq!(
        with.mask.values(),
        without.mask.values(),
        "{:?}",
        opt.shape.dims()
    );
    let (a, b) = (with.trace.last().unwrap(), without.trace.last().unwrap());
    assert_eq!((a.proposed, a.accepted), (b.proposed, b.accepted));
    assert_eq!(a.energy.to_bits(), b.energy.to_bits());
    assert!(a.accepted > 0);
}

#[test]
fn screened_runs_give_the_exact_runs_bytes() {
    same_run(builder(&[16, 16, 8], SampleSpace::Uniform(2)).max_swaps(20_000));
    same_run(builder(&[16, 16, 8], SampleSpace::Uniform(2)).channel_weight(0.08));
    same_run(builder(&[16, 16, 8], SampleSpace::Uniform(1)));
    same_run(builder(&[12, 10, 6], SampleSpace::Uniform(3)).value_sigma(0.1));
    same_run(builder(&[16, 16, 4], SampleSpace::Circle).scope(SwapScope::WithinSlice));
    same_run(builder(&[16, 16, 8], SampleSpace::Uniform(2)).stratified_time(true));
    same_run(builder(&[2, 16, 1], SampleSpace::Uniform(2)).sigma(&[3.0]));
    let g = AxisGroups::parse("2Dx2D").unwrap();
    same_run(builder(&[8, 8, 4, 4], SampleSpace::Uniform(2)).groups(g));
}

/// The screen's energies of every cell (eight at a time on the vector loop, the rest one by
/// one) have the bits of the plain loop's and of the energy's own, and equal each cell's
/// window summed in window order to 1e-12 relative.
fn same_local_energies<const D: usize>(b: SwapOptimizerBuilder) {
    let opt = b.build().unwrap();
    let e = &opt.energy;
    let values = super::super::arrays::as_arrays::<D>(&opt.initial_values());
    let sc = Screen::new(e, &values).expect("toroidal");
    assert!(
        e.half_window().is_some(),
        "{:?}: a window of mirror pairs",
        opt.shape.dims()
    );
    let vector = sc.local_energies(e, &values);
    let plain = sc.clone().portable().local_energies(e, &values);
    let direct = e.local_energies(&values);
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&vector), bits(&plain), "{:?}", opt.shape.dims());
    assert_eq!(bits(&vector), bits(&direct), "{:?}", opt.shape.dims());
    let (mut coords, mut buf) = (vec![0; opt.shape.ndim()], Vec::new());
    for (p, &got) in vector.iter().enumerate() {
        let (window, _) = e.window_sum(&values, p, &values[p], usize::MAX, &mut coords, &mut buf);
        let err = (got - window).abs() / window.abs().max(f64::MIN_POSITIVE);
        assert!(
            err <= 1e-12,
            "{:?} cell {p}: {got} against {window}",
            opt.shape.dims()
        );
    }
}

#[test]
fn local_energies_have_the_plain_loops_bits() {
    let b = |dims: &[usize], s| builder(dims, s).init(crate::swap::Init::Stratified);
    // Each exponent (1/2, 1, 3/2, 2), with and without channel terms, rows of 8 and of
    // others (a remainder, and rows shorter than the lanes).
    same_local_energies::<1>(b(&[16, 16, 8], SampleSpace::Uniform(1)).channel_weight(0.1));
    same_local_energies::<2>(b(&[32, 16, 8], SampleSpace::Uniform(2)));
    same_local_energies::<2>(b(&[19, 13, 5], SampleSpace::Uniform(2)).channel_weight(0.08));
    same_local_energies::<3>(b(&[21, 16, 4], SampleSpace::Hemisphere));
    same_local_energies::<3>(b(&[12, 10, 6], SampleSpace::Uniform(3)).channel_weight(0.1));
    same_local_energies::<4>(b(&[9, 8, 4], SampleSpace::Uniform(4)).channel_weight(0.1));
    same_local_energies::<2>(b(&[16, 16, 8], SampleSpace::Uniform(2)).exponent(false));
    // Stiff and huge value σ (the table's ends), axes of 2 and 1, a 4-D grouping.
    same_local_energies::<2>(b(&[24, 16, 8], SampleSpace::Uniform(2)).value_sigma(0.05));
    same_local_energies::<2>(b(&[16, 16, 8], SampleSpace::Uniform(2)).value_sigma(100.0));
    same_local_energies::<2>(b(&[2, 16, 1], SampleSpace::Uniform(2)).sigma(&[3.0]));
    let g = AxisGroups::parse("2Dx2D").unwrap();
    same_local_energies::<2>(b(&[8, 8, 4, 4], SampleSpace::Uniform(2)).groups(g));
}
