//! Runs the transparency scene with a noise of your own (here a per-frame hash, i.e. white
//! noise you computed) beside STBN, and prints the blurred error after 1, 4 and 16 frames:
//! `cargo run --release -p stbn-scenes --example own_noise`.

use std::sync::Arc;

use stbn_core::ScalarMask;
use stbn_scenes::{Noise, NoiseCache, NoiseKind, SceneConfig, find_scene, run_scene};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let (w, h, frames) = (64, 64, 16);
    // Any W×H×Z values in [0, 1): here an integer hash of (x, y, z).
    let values = (0..w * h * frames as u32)
        .map(|i| (i.wrapping_mul(2_654_435_761) >> 8) as f32 / (1u32 << 24) as f32)
        .collect();
    let mine = ScalarMask::new(&[w as usize, h as usize, frames], values)?;
    let noises = [
        Noise::Mask {
            name: "mine".into(),
            mask: Arc::new(mine),
        },
        Noise::Kind(NoiseKind::Stbn),
    ];
    let config = SceneConfig::builder(w as usize, h as usize)
        .frames(frames)
        .build()?;
    let report = run_scene(
        find_scene("transparency")?,
        &config,
        &noises,
        &mut NoiseCache::default(),
    )?;
    for n in &report.noises {
        let at = |k| n.mc.at(k).1;
        println!(
            "{:5}: MC 1 {:.4}, MC 4 {:.4}, MC 16 {:.4}",
            n.name,
            at(1),
            at(4),
            at(16)
        );
    }
    Ok(())
}
