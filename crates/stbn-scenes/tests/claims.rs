//! The supplement's claims at a small size (64×64, masks 32 deep, 32 frames), asserted where
//! they hold here; docs/results.md has the full-size figures and the claims that do not hold.

use stbn_scenes::{
    Noise, NoiseCache, NoiseKind, PointsReport, Scene, SceneConfig, SceneReport, StrobeReport,
    find_scene, run_scene,
};

/// Swaps of the stratified-over-time mask: about what 1 s proposes on a quiet 2-core machine,
/// as a count so the mask is the same under any load (the claim holds from 100 000 to
/// 2 000 000 here).
const STRATIFIED_SWAPS: u64 = 1_000_000;

/// The registered scene named `name`.
fn scene(name: &str) -> &'static dyn Scene {
    find_scene(name).unwrap()
}

fn run(
    scene: &dyn Scene,
    frames: usize,
    kinds: &[NoiseKind],
    cache: &mut NoiseCache,
) -> SceneReport {
    let config = SceneConfig::builder(64, 64)
        .depth(32)
        .frames(frames)
        .stratified_swaps(STRATIFIED_SWAPS)
        .build()
        .unwrap();
    let noises: Vec<Noise> = kinds.iter().map(|&k| Noise::Kind(k)).collect();
    run_scene(scene, &config, &noises, cache).unwrap()
}

/// Blurred MC error of `name` after k frames.
fn mc(r: &SceneReport, name: &str, k: usize) -> f64 {
    r.noise(name).unwrap().mc.at(k).1
}

use NoiseKind::{Golden, GoldenMod, Independent2d, Stbn, Stratified, White};

#[test]
fn transparency_and_dithering_stbn_beats_2d_blue_noise_and_competes_with_golden_ratio() {
    let mut cache = NoiseCache::default();
    for scene in [scene("transparency"), scene("dither")] {
        let r = run(scene, 32, &[White, Independent2d, Golden, Stbn], &mut cache);
        let (stbn4, ind4, gold4) = (mc(&r, "stbn", 4), mc(&r, "indep2d", 4), mc(&r, "golden", 4));
        // §3.1/§3.2: at 4 frames of MC, better than independent 2D blue noise, competitive
        // with golden ratio (within 10 %), far better than white noise.
        assert!(
            stbn4 < ind4,
            "{scene:?} MC 4: stbn {stbn4} vs indep2d {ind4}"
        );
        assert!(
            stbn4 < 1.1 * gold4,
            "{scene:?} MC 4: stbn {stbn4} vs golden {gold4}"
        );
        assert!(stbn4 < 0.5 * mc(&r, "white", 4), "{scene:?}");
        // §2.2 fig. 2: one blue-noise dithered frame blurs smooth, white noise keeps blobs.
        let frame1 = |n: &str| r.noise(n).unwrap().frame.at(1).1;
        assert!(
            frame1("stbn") < 0.6 * frame1("white"),
            "{scene:?} frame 1 blurred"
        );
        // Converges faster than independent 2D blue noise over the whole run.
        for k in [8, 16, 32] {
            assert!(mc(&r, "stbn", k) < mc(&r, "indep2d", k), "{scene:?} MC {k}");
        }
    }
}

#[test]
fn albedo_stbn_is_more_converged_after_the_denoiser_than_2d_blue_noise() {
    let r = run(
        scene("albedo"),
        32,
        &[White, Independent2d, Stbn],
        &mut NoiseCache::default(),
    );
    let d = |n: &str| r.noise(n).unwrap().denoised.as_ref().unwrap().at(32).0;
    assert!(
        d("stbn") < d("indep2d") && d("indep2d") < d("white"),
        "{} {} {}",
        d("stbn"),
        d("indep2d"),
        d("white")
    );
}

#[test]
fn golden_ratio_strobes_and_its_modulo_restart_spikes_while_stbn_stays_even() {
    let r = run(
        scene("golden-strobe"),
        96,
        &[Golden, GoldenMod(None), Stbn],
        &mut NoiseCache::default(),
    );
    let Some(s) = r.section::<StrobeReport>() else {
        panic!("strobe results")
    };
    let by = |n: &str| s.noises.iter().find(|x| x.name == n).unwrap();
    let (g, gm, st) = (by("golden"), by("golden-mod"), by("stbn"));
    // §3.5 fig. 9: golden ratio's per-frame spectra are uneven, STBN's even.
    assert!(g.max / g.min > 10.0 * (st.max / st.min), "{g:?} {st:?}");
    assert!(
        st.max < g.mean,
        "every STBN frame bluer than the average golden-ratio frame"
    );
    // Fig. 4: the restart of golden-mod (period = depth 32) raises the EMA error after it.
    let (spike, calm) = (gm.ema_spike.unwrap(), st.ema_spike.unwrap());
    assert!(
        spike > 1.1 && spike > calm,
        "golden-mod ×{spike}, stbn ×{calm}"
    );
    assert!(g.ema_spike.unwrap() < spike);
}

#[test]
fn stratified_converges_best_only_once_every_slice_is_used() {
    let r = run(
        scene("stratified"),
        32,
        &[Stratified, Stbn],
        &mut NoiseCache::default(),
    );
    // §4.3: not progressive (worse than STBN early), very good with all 32 samples.
    for k in [2, 4, 8] {
        assert!(mc(&r, "stratified", k) > mc(&r, "stbn", k), "MC {k}");
    }
    let raw = |n: &str| r.noise(n).unwrap().mc.at(32).0;
    assert!(raw("stratified") < raw("stbn"), "MC 32 raw");
    assert!(
        mc(&r, "stratified", 32) < mc(&r, "stbn", 32),
        "MC 32 blurred"
    );
}

#[test]
fn thresholded_stbn_keeps_blue_spectra_and_sparse_sampling_covers_more() {
    let r = run(
        scene("points"),
        32,
        &[White, Stbn],
        &mut NoiseCache::default(),
    );
    let Some(p) = r.section::<PointsReport>() else {
        panic!("points results")
    };
    let (w, s) = (&p.point_sets[0], &p.point_sets[1]);
    for i in 0..3 {
        // §4.4 fig. 14: blue over space and over time at every density.
        assert!(
            s.xy_low_frequency[i].unwrap() < 0.2 * w.xy_low_frequency[i].unwrap(),
            "t {i}"
        );
        assert!(
            s.z_low_frequency[i].unwrap() < w.z_low_frequency[i].unwrap(),
            "t {i}"
        );
    }
    // Fig. 16: STBN covers new pixels each frame, white noise repeats some.
    let (cw, cs) = (&p.sparse[0].coverage, &p.sparse[1].coverage);
    assert!(
        cs[4] > cw[4] + 0.1,
        "after 5 frames: stbn {} white {}",
        cs[4],
        cw[4]
    );
}

/// Mean normalized power of the error spectrum below 0.1 cycles/pixel (white noise = 1).
fn low_power(r: &SceneReport, name: &str) -> f64 {
    let s = &r.noise(name).unwrap().error_spectrum;
    let low: Vec<f64> = s
        .frequency
        .iter()
        .zip(&s.power)
        .filter(|(f, _)| **f > 0.0 && **f < 0.1)
        .map(|(_, p)| *p)
        .collect();
    low.iter().sum::<f64>() / low.len() as f64
}

#[test]
fn ao_stbn_converges_faster_than_2d_blue_noise_and_both_render_blue_error() {
    let r = run(
        scene("ao"),
        32,
        &[White, Independent2d, Stbn],
        &mut NoiseCache::default(),
    );
    // §3.4 fig. 7: both show blue-noise frequencies in the render...
    for n in ["indep2d", "stbn"] {
        assert!(low_power(&r, n) < 0.6, "{n}: {}", low_power(&r, n));
    }
    assert!(low_power(&r, "white") > 0.8);
    // ... but STBN converges toward the real render more quickly (raw MC error at 16 frames:
    // 2D blue noise is no better than white per pixel over time).
    let raw = |n: &str| r.noise(n).unwrap().mc.at(16).0;
    assert!(
        raw("stbn") < 0.85 * raw("indep2d"),
        "{} {}",
        raw("stbn"),
        raw("indep2d")
    );
    assert!(mc(&r, "stbn", 16) < mc(&r, "indep2d", 16));
}
