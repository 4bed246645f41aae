//! Our default 128×128×64 2Dx1D mask (σ 1.9, 8-bit) must beat NVIDIA's published one
//! (design notes §7; FAST metric 0.00510, MC blurred RMSE 0.0212 / 0.0090 at 4 /
//! 16 frames, XY ratio 0.0155, Z ratio 0.040).

use stbn_analysis::{
    ConvergenceParams, ScalarMask, TemporalParams, fast_temporal_metric, monte_carlo,
    xy_low_frequency_ratio, z_low_frequency_ratio,
};
use stbn_core::{Silent, VoidAndClusterBuilder};

#[test]
fn default_128x128x64_beats_nvidia_on_every_score() {
    let dims = [128, 128, 64];
    let ranks = VoidAndClusterBuilder::new(&dims)
        .build()
        .unwrap()
        .generate(&mut Silent)
        .unwrap();
    let mask = ScalarMask::from_u8(&dims, &ranks.to_u8());
    let temporal = fast_temporal_metric(&mask, &TemporalParams::default())
        .unwrap()
        .score();
    let xy = xy_low_frequency_ratio(&mask).unwrap();
    let z = z_low_frequency_ratio(&mask).unwrap();
    let mc = monte_carlo(
        &mask,
        &ConvergenceParams {
            thresholds: vec![0.5],
            frames: vec![4, 16],
            ..ConvergenceParams::default()
        },
    )
    .unwrap();
    let (k4, k16) = (mc.blurred[0][0], mc.blurred[0][1]);
    println!(
        "FAST temporal {temporal:.5}, MC blurred t 0.5: k4 {k4:.4} k16 {k16:.4}, XY LF {xy:.4}, Z LF {z:.4}"
    );
    // NVIDIA: 0.0212 and 0.0090.
    assert!(k4 <= 0.019, "MC blurred RMSE at 4 frames {k4}");
    assert!(k16 <= 0.0077, "MC blurred RMSE at 16 frames {k16}");
    assert!(temporal <= 0.0046, "FAST temporal metric {temporal}");
    assert!(xy <= 0.001, "XY low-frequency ratio {xy}");
    assert!(z <= 0.040, "Z low-frequency ratio {z}");
}

#[test]
fn white_noise_scores_about_one() {
    let dims = [64, 64, 64];
    let mut rng = stbn_core::rng::SplitMix64::new(3, 0);
    let values: Vec<f32> = (0..64 * 64 * 64).map(|_| rng.next_f64() as f32).collect();
    let mask = ScalarMask::new(&dims, values).unwrap();
    let xy = xy_low_frequency_ratio(&mask).unwrap();
    let z = z_low_frequency_ratio(&mask).unwrap();
    assert!((0.85..1.15).contains(&xy), "white XY ratio {xy}");
    assert!((0.9..1.1).contains(&z), "white Z ratio {z}");
}
