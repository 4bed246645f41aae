//! The scenes' estimators: unbiased with uniform values, and white noise converges like
//! k^-1/2 under Monte Carlo.

use ndarray::Array3;
use stbn_core::rng::SplitMix64;
use stbn_scenes::{
    Noise, NoiseCache, NoiseKind, Opacity, SCENES, Scene, SceneConfig, find_scene, log_log_slope,
    run_scene,
};

/// The registered scene named `name`.
fn scene(name: &str) -> &'static dyn Scene {
    find_scene(name).unwrap()
}

#[test]
fn white_noise_mc_error_on_transparency_falls_like_inverse_sqrt_k() {
    let config = SceneConfig::builder(64, 64)
        .frames(32)
        .depth(32)
        .build()
        .unwrap();
    let r = run_scene(
        scene("transparency"),
        &config,
        &[Noise::Kind(NoiseKind::White)],
        &mut NoiseCache::default(),
    )
    .unwrap();
    let mc = &r.noises[0].mc;
    let k: Vec<f64> = (1..=32).map(f64::from).collect();
    for (what, y) in [("raw", &mc.rmse), ("blurred", &mc.rmse_blurred)] {
        let slope = log_log_slope(&k, y);
        assert!((-0.6..=-0.4).contains(&slope), "{what} slope {slope}");
    }
}

/// Mean of many frames rendered from i.i.d. uniform values, against the truth: the bias over
/// the whole image within 5 standard errors (+ `image_tol`), every pixel within 5.5 (+
/// `pixel_tol`, for truths that are themselves estimates: AO's 1024 stratified directions).
fn assert_unbiased(scene: &dyn Scene, opacity: Opacity) {
    assert_unbiased_within(scene, opacity, 0.0, 0.0);
}

fn assert_unbiased_within(scene: &dyn Scene, opacity: Opacity, pixel_tol: f64, image_tol: f64) {
    let (w, h) = (24, 20);
    let config = SceneConfig::builder(w, h).opacity(opacity).build().unwrap();
    let r = scene.rendering(&config);
    let (per_pixel, _) = scene.scalars();
    let truth = &r.truth;
    let frames = 4096;
    let mut rng = SplitMix64::new(11, 0);
    let mut sum = Array3::<f64>::zeros(truth.dim());
    let mut sq = Array3::<f64>::zeros(truth.dim());
    let mut out = Array3::<f32>::zeros(truth.dim());
    for _ in 0..frames {
        let values = Array3::from_shape_simple_fn((per_pixel, h, w), || rng.next_f64() as f32);
        r.renderer.render(values.view(), out.view_mut());
        sum.zip_mut_with(&out, |s, &o| *s += o as f64);
        sq.zip_mut_with(&out, |s, &o| *s += (o as f64).powi(2));
    }
    let n = frames as f64;
    let mut bias = 0.0;
    let mut var_sum = 0.0;
    for ((s, q), t) in sum.iter().zip(&sq).zip(truth.iter()) {
        let mean = s / n;
        let var = (q / n - mean * mean).max(0.0);
        let se = (var / n).sqrt();
        assert!(
            (mean - *t as f64).abs() <= 5.5 * se + 1e-6 + pixel_tol,
            "{scene:?}: pixel mean {mean} vs truth {t} (se {se})"
        );
        bias += mean - *t as f64;
        var_sum += var;
    }
    let cells = truth.len() as f64;
    let se_all = (var_sum / n).sqrt() / cells;
    assert!(
        (bias / cells).abs() <= 5.0 * se_all + 1e-7 + image_tol,
        "{scene:?}: mean bias {} (se {se_all})",
        bias / cells
    );
}

#[test]
fn every_scene_estimate_is_unbiased() {
    for &scene in SCENES {
        match scene.name() {
            // The truth is 32×32 stratified directions per pixel: an estimate itself, off by
            // at most a few of its 1024 directions.
            "ao" => assert_unbiased_within(scene, Opacity::Constant(0.9), 0.01, 1e-3),
            // The truth averages 256 stratified starts: exact up to that quadrature.
            "volume" => assert_unbiased_within(scene, Opacity::Constant(0.9), 1e-3, 1e-4),
            _ => assert_unbiased(scene, Opacity::Constant(0.9)),
        }
    }
    assert_unbiased(scene("transparency"), Opacity::Gradient);
    assert_unbiased(scene("transparency"), Opacity::Constant(0.0));
    assert_unbiased(scene("transparency"), Opacity::Constant(1.0));
}

#[test]
fn stiff_settings_stay_finite() {
    // EMA alpha near 0 and 1, a huge blur, frames far ahead, an odd tiny image.
    for (alpha, sigma, first) in [(1e-9, 1.0, 0u64), (1.0, 7.0, 0), (0.1, 1.0, 1 << 40)] {
        let config = SceneConfig::builder(61, 61)
            .frames(6)
            .depth(3)
            .ema_alpha(alpha)
            .blur_sigma(sigma)
            .first_frame(first)
            .build()
            .unwrap();
        let noises = [
            Noise::Kind(NoiseKind::GoldenNaive),
            Noise::Kind(NoiseKind::Stbn),
            Noise::Kind(NoiseKind::Ign),
        ];
        let r = run_scene(
            scene("dither"),
            &config,
            &noises,
            &mut NoiseCache::default(),
        )
        .unwrap();
        for n in &r.noises {
            for c in [&n.frame, &n.mc, &n.ema] {
                assert!(
                    c.rmse
                        .iter()
                        .chain(&c.rmse_blurred)
                        .all(|v| v.is_finite() && *v >= 0.0)
                );
            }
        }
        if alpha == 1.0 {
            // EMA with α 1 is the last frame.
            assert_eq!(r.noises[1].ema.rmse, r.noises[1].frame.rmse);
        }
    }
}

#[test]
fn file_masks_that_do_not_fit_are_refused() {
    let config = SceneConfig::builder(16, 16).frames(4).build().unwrap();
    let flat = stbn_core::ScalarMask::new(&[16, 16], vec![0.5; 256]).unwrap();
    let noise = Noise::Mask {
        name: "flat".into(),
        mask: std::sync::Arc::new(flat),
    };
    let e = run_scene(
        scene("transparency"),
        &config,
        &[noise],
        &mut NoiseCache::default(),
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("'flat'") && e.contains("no frames"), "{e}");
    let small = stbn_core::ScalarMask::new(&[8, 8, 4], vec![0.5; 256]).unwrap();
    let noise = Noise::Mask {
        name: "small".into(),
        mask: std::sync::Arc::new(small),
    };
    // Tiled renders accept any tile; the point-set analyses need the image size.
    assert!(
        run_scene(
            scene("transparency"),
            &config,
            std::slice::from_ref(&noise),
            &mut NoiseCache::default()
        )
        .is_ok()
    );
    let e = run_scene(
        scene("points"),
        &config,
        &[noise],
        &mut NoiseCache::default(),
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("8x8"), "{e}");
}
