//! `stbn experiment all` at its defaults (256×256, 64 frames; golden-strobe 128) scene by
//! scene, as the CLI runs it (one mask cache for the run), then again with every mask made
//! (render and measurement alone): `cargo bench --manifest-path bench/Cargo.toml --bench
//! scenes`. Targets: the whole run ≤ 60 s on the 2-core machine; `ao` ≤ 60 s with
//! its default bakes 0.5 + 2 + 10 s. Quality columns:
//! blurred RMSE of STBN and of the best other noise at MC 4 and EMA K — what the time buys.

use std::time::Instant;

use stbn_bench::{CountingAlloc, measure};
use stbn_scenes::{Noise, NoiseCache, SCENES, Scene, SceneConfig, SceneReport, run_scene};

#[global_allocator]
static ALLOC: CountingAlloc = CountingAlloc;

fn noises(scene: &dyn Scene, config: &SceneConfig) -> Vec<Noise> {
    scene
        .default_noise_kinds(config)
        .into_iter()
        .map(Noise::Kind)
        .collect()
}

/// (STBN, best other noise and its name) blurred RMSE at MC `k`, or EMA after all frames.
fn quality(r: &SceneReport, mc: Option<usize>) -> (f64, f64, String) {
    let at = |n: &stbn_scenes::NoiseReport| match mc {
        Some(k) => n.mc.at(k.min(r.frames)).1,
        None => n.ema.at(r.frames).1,
    };
    // heitz-belcour's STBN entry is its sorting toward STBN.
    let ours = if r.noise("stbn").is_some() {
        "stbn"
    } else {
        "sort:stbn"
    };
    let stbn = r.noise(ours).map_or(f64::NAN, at);
    let (best, name) = r
        .noises
        .iter()
        .filter(|n| n.name != ours)
        .map(|n| (at(n), n.name.clone()))
        .min_by(|a, b| a.0.total_cmp(&b.0))
        .unwrap_or((f64::NAN, "-".into()));
    (stbn, best, name)
}

fn main() {
    println!("{}", stbn_bench::machine());
    let config = SceneConfig::builder(256, 256).build().unwrap();
    let mut cache = NoiseCache::default();
    println!(
        "stbn experiment all, defaults: 256x256, masks 64 deep, 64 frames (golden-strobe 128)"
    );
    println!();
    println!(
        "| scene | noises | cold s (masks made here) | warm s (render + measure) | peak MiB | STBN MC 4 | best other MC 4 | STBN EMA K | best other EMA K |"
    );
    println!("|---|---|---|---|---|---|---|---|---|");
    let total = Instant::now();
    let mut cold_sum = 0.0;
    let mut warm_sum = 0.0;
    for &scene in SCENES {
        let n = noises(scene, &config);
        let t = Instant::now();
        let report = run_scene(scene, &config, &n, &mut cache).unwrap();
        let cold = t.elapsed().as_secs_f64();
        let (warm, peak, _) = measure(3, || run_scene(scene, &config, &n, &mut cache).unwrap());
        cold_sum += cold;
        warm_sum += warm;
        let (s4, b4, n4) = quality(&report, Some(4));
        let (se, be, ne) = quality(&report, None);
        println!(
            "| {} | {} | {cold:.2} | {warm:.2} | {:.0} | {s4:.3e} | {b4:.3e} ({n4}) | {se:.3e} | {be:.3e} ({ne}) |",
            scene.name(),
            n.len(),
            peak as f64 / (1 << 20) as f64,
        );
    }
    println!("| **all** | | **{cold_sum:.1}** | {warm_sum:.1} | | | | | |");
    println!();
    println!(
        "whole run as the CLI does it (cold): {cold_sum:.1} s against the 60 s target ({:.1}x under); bench wall time {:.1} s",
        60.0 / cold_sum,
        total.elapsed().as_secs_f64()
    );
}
