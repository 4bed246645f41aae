//! Part 2 of the scenes: ambient occlusion, volumetrics, several values per pixel.

use stbn_core::rng::SplitMix64;
use stbn_scenes::{
    AoReport, HeitzBelcourReport, Noise, NoiseCache, NoiseKind, Scene, SceneConfig,
    cosine_hemisphere, cosine_hemisphere_inverse, find_scene, run_scene,
};

/// The registered scene named `name`.
fn scene(name: &str) -> &'static dyn Scene {
    find_scene(name).unwrap()
}

#[test]
fn the_cosine_map_has_the_cosine_pdf() {
    // 10 bins in cos θ (probability b² − a² under pdf cos θ / π) × 8 in φ (uniform).
    let (nt, np, n) = (10usize, 8usize, 400_000usize);
    let mut counts = vec![0f64; nt * np];
    let mut rng = SplitMix64::new(3, 0);
    for _ in 0..n {
        let d = cosine_hemisphere(rng.next_f64() as f32, rng.next_f64() as f32);
        let ct = d[2].clamp(0.0, 1.0 - 1e-7);
        let phi = (d[1].atan2(d[0]) / std::f32::consts::TAU).rem_euclid(1.0);
        let (i, j) = (
            (ct * nt as f32) as usize,
            ((phi * np as f32) as usize).min(np - 1),
        );
        counts[i * np + j] += 1.0;
    }
    let mut chi2 = 0.0;
    for i in 0..nt {
        let (a, b) = (i as f64 / nt as f64, (i + 1) as f64 / nt as f64);
        let expected = n as f64 * (b * b - a * a) / np as f64;
        for j in 0..np {
            chi2 += (counts[i * np + j] - expected).powi(2) / expected;
        }
    }
    // 79 degrees of freedom: the 0.999 quantile is 124.8.
    assert!(chi2 < 124.8, "χ² {chi2}");
    // A uniform map in φ only (ignoring the cosine) must fail the same test.
    let mut wrong = vec![0f64; nt];
    for _ in 0..n {
        wrong[((rng.next_f64() * nt as f64) as usize).min(nt - 1)] += 1.0;
    }
    let chi2_wrong: f64 = (0..nt)
        .map(|i| {
            let (a, b) = (i as f64 / nt as f64, (i + 1) as f64 / nt as f64);
            let e = n as f64 * (b * b - a * a);
            (wrong[i] - e).powi(2) / e
        })
        .sum();
    assert!(chi2_wrong > 1000.0, "{chi2_wrong}");
    // The inverse map recovers the pair.
    for _ in 0..1000 {
        let (u1, u2) = (rng.next_f64() as f32, rng.next_f64() as f32);
        let (a, b) = cosine_hemisphere_inverse(cosine_hemisphere(u1, u2));
        let db = (b - u2).abs();
        assert!((a - u1).abs() < 2e-5 && (db.min(1.0 - db) < 2e-4 || u1 < 1e-6));
    }
}

fn ao_run(noises: &[&str], frames: usize) -> stbn_scenes::SceneReport {
    let config = SceneConfig::builder(48, 40)
        .frames(frames)
        .depth(16)
        .build()
        .unwrap();
    let noises: Vec<Noise> = noises
        .iter()
        .map(|n| Noise::Kind(n.parse().unwrap()))
        .collect();
    run_scene(scene("ao"), &config, &noises, &mut NoiseCache::default()).unwrap()
}

#[test]
fn r2_offset_values_are_uncorrelated_and_advance_z_values_anticorrelated() {
    let r = ao_run(&["white", "stbn", "stbn-z", "golden", "hilbert"], 16);
    let Some(ao) = r.section::<AoReport>() else {
        panic!("ao reports its extras")
    };
    let corr = |name: &str| {
        ao.pair_correlation
            .iter()
            .find(|p| p.name == name)
            .unwrap()
            .r
    };
    // 48·40·16 = 30720 pairs: white noise's r has s.e. 0.006.
    assert!(corr("white").abs() < 0.03, "white {}", corr("white"));
    // One mask read at two R2 offsets of the same slice: as good as independent.
    assert!(corr("stbn").abs() < 0.05, "stbn R2 {}", corr("stbn"));
    assert!(corr("golden").abs() < 0.05, "golden R2 {}", corr("golden"));
    // Advancing z reads consecutive frames of a pixel's temporally blue sequence: they
    // avoid each other, a clearly negative correlation.
    assert!(corr("stbn-z") < -0.2, "stbn-z {}", corr("stbn-z"));
    // Every noise renders and converges toward the truth under MC.
    for n in &r.noises {
        assert!(n.mc.at(16).1 < n.mc.at(1).1, "{}", n.name);
    }
}

#[test]
fn vector_masks_feed_ao_and_the_bake_chart_plots_error_against_mask_seconds() {
    let r = ao_run(&["stbn", "hemisphere:100ms", "hemisphere:400ms"], 8);
    let Some(ao) = r.section::<AoReport>() else {
        panic!("ao extras")
    };
    assert_eq!(ao.bake.len(), 3);
    let h = ao
        .bake
        .iter()
        .find(|b| b.name == "hemisphere:400ms")
        .unwrap();
    assert!(h.mask_seconds >= 0.4, "{}", h.mask_seconds);
    let charts: Vec<&str> = r.charts.iter().map(|c| c.name.as_str()).collect();
    assert_eq!(charts, ["bake_mc16", "bake_ema"]);
    // The hemisphere series has both masks, in order of their time.
    let (_, x, _) = &r.charts[0].series[0];
    assert!(x.len() == 2 && x[0] < x[1], "{x:?}");
    // A vector noise on a scene reading one value per pixel is refused by name.
    let config = SceneConfig::builder(32, 32).frames(2).build().unwrap();
    let e = run_scene(
        scene("transparency"),
        &config,
        &[Noise::Kind(NoiseKind::Hemisphere(Some(10)))],
        &mut NoiseCache::default(),
    )
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("hemisphere:10ms") && e.contains("2 values"),
        "{e}"
    );
}

#[test]
fn the_volume_estimator_is_a_small_step_bias_away_from_a_fine_march() {
    let (w, h) = (32, 24);
    let v = stbn_scenes::Cloud::new();
    let truth = v.truth(w, h);
    let (mut worst, mut mean_abs) = (0f64, 0f64);
    for y in 0..h {
        for x in 0..w {
            let fine = v.fine(x, y, w, h);
            for c in 0..3 {
                let d = f64::from((truth[[c, y, x]] - fine[c]).abs());
                worst = worst.max(d);
                mean_abs += d / (3 * w * h) as f64;
            }
        }
    }
    eprintln!("volume step bias: worst {worst:.5}, mean {mean_abs:.5}");
    // Measured: worst 0.0123, mean 0.0022 at 32×24 — what the 12-step estimator converges to
    // differs from a 1024-step march by this much (docs/results.md).
    assert!(
        worst < 0.015 && mean_abs < 0.003,
        "worst {worst}, mean {mean_abs}"
    );
    // The image is not flat: the cloud is lit and shadowed.
    let (lo, hi) = truth
        .iter()
        .fold((f32::MAX, f32::MIN), |(a, b), &v| (a.min(v), b.max(v)));
    assert!(hi - lo > 0.3, "{lo}..{hi}");
}

#[test]
fn retargeting_permutes_seeds_within_each_tile_in_target_order() {
    let (w, h, tile) = (20usize, 12usize, 8usize);
    let mut rng = SplitMix64::new(9, 0);
    // Few distinct values (like 1-spp visibility) and distinct targets.
    let values: Vec<f32> = (0..w * h)
        .map(|_| (rng.next_f64() * 3.0).floor() as f32)
        .collect();
    let target: Vec<f32> = (0..w * h).map(|_| rng.next_f64() as f32).collect();
    let from = stbn_scenes::retarget(&values, &target, w, h, tile);
    let mut seen = vec![false; w * h];
    for (q, &p) in from.iter().enumerate() {
        assert!(!seen[p], "seed of pixel {p} given twice");
        seen[p] = true;
        let tile_of = |i: usize| ((i % w) / tile, (i / w) / tile);
        assert_eq!(
            tile_of(p),
            tile_of(q),
            "pixel {q} got a seed from another tile"
        );
    }
    for q1 in 0..w * h {
        for q2 in 0..w * h {
            let same = (q1 % w) / tile == (q2 % w) / tile && (q1 / w) / tile == (q2 / w) / tile;
            if same && target[q1] < target[q2] {
                assert!(values[from[q1]] <= values[from[q2]], "{q1} {q2}");
            }
        }
    }
}

#[test]
fn heitz_belcour_puts_the_target_in_the_error_and_stbn_helps_it_converge() {
    let config = SceneConfig::builder(64, 64)
        .frames(32)
        .depth(32)
        .build()
        .unwrap();
    let noises = [
        Noise::Kind(NoiseKind::Independent2d),
        Noise::Kind(NoiseKind::Stbn),
    ];
    let r = run_scene(
        scene("heitz-belcour"),
        &config,
        &noises,
        &mut NoiseCache::default(),
    )
    .unwrap();
    let names: Vec<&str> = r.noises.iter().map(|n| n.name.as_str()).collect();
    assert_eq!(
        names,
        [
            "none",
            "sort:stylized",
            "sort:indep2d",
            "retarget:indep2d",
            "sort:stbn",
            "retarget:stbn"
        ]
    );
    let Some(hb) = r.section::<HeitzBelcourReport>() else {
        panic!("heitz-belcour extras")
    };
    let corr = |n: &str| {
        hb.stylized_correlation
            .iter()
            .find(|c| c.name == n)
            .unwrap()
            .r
    };
    // Measured at 64×64: 0.19 (1-spp visibility is binary, so only its order follows the
    // rings); every other entry below 0.05.
    assert!(corr("sort:stylized") > 0.1, "{}", corr("sort:stylized"));
    for n in ["none", "sort:stbn", "retarget:stbn"] {
        assert!(corr(n).abs() < 0.05, "{n} {}", corr(n));
    }
    let at = |n: &str, k: usize| r.noise(n).unwrap().mc.at(k).1;
    // Sorting toward blue noise makes frame 1's error blue: lower after the blur.
    assert!(at("sort:indep2d", 1) < at("none", 1));
    // Toward STBN the sorted errors also cancel over frames (fig. 18).
    assert!(
        at("sort:stbn", 16) < at("sort:indep2d", 16),
        "{} {}",
        at("sort:stbn", 16),
        at("sort:indep2d", 16)
    );
}
