//! Part 2 of the scenes: ambient occlusion, volumetrics, several values per pixel.

use ndarray::Array3;
use stbn_core::rng::SplitMix64;
use stbn_scenes::{
    Extra, Noise, NoiseCache, NoiseKind, SceneConfig, SceneName, cosine_hemisphere,
    cosine_hemisphere_inverse, run_scene, scene_renderer,
};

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
    run_scene(SceneName::Ao, &config, &noises, &mut NoiseCache::default()).unwrap()
}

#[test]
fn r2_offset_values_are_uncorrelated_and_advance_z_values_anticorrelated() {
    let r = ao_run(&["white", "stbn", "stbn-z", "golden", "hilbert"], 16);
    let Some(Extra::Ao(ao)) = &r.extra else {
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
    let Some(Extra::Ao(ao)) = &r.extra else {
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
        SceneName::Transparency,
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
fn the_volume_march_converges_to_its_truth_up_to_a_small_step_bias() {
    let config = SceneConfig::builder(32, 24).build().unwrap();
    let r = scene_renderer(SceneName::Volume, &config);
    let truth = r.truth();
    // The estimator's expectation over the start offset, by 512 stratified offsets (no MC
    // noise): what every noise converges to, against the 1024-step truth.
    let frames = 512;
    let mut sum = Array3::<f64>::zeros(truth.dim());
    let mut out = Array3::<f32>::zeros(truth.dim());
    for k in 0..frames {
        let v = Array3::from_elem((1, 24, 32), (k as f32 + 0.5) / frames as f32);
        r.render(v.view(), out.view_mut());
        sum.zip_mut_with(&out, |s, &o| *s += f64::from(o));
    }
    let (mut worst, mut mean_abs) = (0f64, 0f64);
    for (s, t) in sum.iter().zip(truth.iter()) {
        let d = (s / frames as f64 - f64::from(*t)).abs();
        worst = worst.max(d);
        mean_abs += d / truth.len() as f64;
    }
    eprintln!("volume step bias: worst {worst:.5}, mean {mean_abs:.5}");
    // Measured: worst 0.0123, mean 0.0022 at 32×24 — the floor no noise goes below
    // (docs/results.md).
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
