//! Checks against published data: NVIDIA's 128×128×64 STBN mask and FAST's own curve for it.
//! Runs when STBN_REFERENCE_DIR points at the reference folder (.ci/run sets it); without it
//! the tests pass as skipped, except under `CI=true`, where missing data is a failure.

use std::path::PathBuf;

use stbn_analysis::{
    ConvergenceParams, Histogram, TemporalParams, fast_temporal_metric, monte_carlo,
    plane_spectrum, xy_low_frequency_ratio, z_low_frequency_ratio,
};
use stbn_io::{LoadOptions, load};

fn reference_dir() -> Option<PathBuf> {
    match std::env::var_os("STBN_REFERENCE_DIR") {
        Some(d) => Some(PathBuf::from(d)),
        None => {
            assert!(
                !std::env::var("CI").is_ok_and(|v| v == "true"),
                "CI=true but STBN_REFERENCE_DIR is not set: the reference tests need NVIDIA's mask (shared/reference)"
            );
            println!("skipped: STBN_REFERENCE_DIR is not set");
            None
        }
    }
}

#[test]
fn reproduces_fast_temporal_curve_for_nvidia_stbn() {
    let Some(dir) = reference_dir() else { return };
    let mask = load(
        &dir.join("nvidia_stbn_128x128x64_strip.png"),
        &LoadOptions::default(),
    )
    .expect("reference strip loads");
    assert_eq!(mask.dims, vec![128, 128, 64]);
    let mask = mask.to_scalar();
    let want: Vec<f64> =
        std::fs::read_to_string(dir.join("nvidia_stbn_128x128x64_fast_temporal.csv"))
            .unwrap()
            .lines()
            .filter_map(|l| l.split(',').next_back()?.trim().parse().ok())
            .collect();
    assert_eq!(want.len(), 64);
    let curve = fast_temporal_metric(&mask, &TemporalParams::default()).unwrap();
    let mut worst = 0f64;
    for (f, (&a, &b)) in curve.per_frame.iter().zip(&want).enumerate() {
        let rel = (a - b).abs() / b;
        worst = worst.max(rel);
        assert!(
            rel < 0.01,
            "frame {f}: ours {a:.6} vs FAST {b:.6} ({:.2}%)",
            rel * 100.0
        );
    }
    let want_mean = want[32..].iter().sum::<f64>() / 32.0;
    println!(
        "last-32 mean: ours {:.6}, FAST {want_mean:.6}; worst frame {:.3}%",
        curve.score(),
        worst * 100.0
    );
    assert!((curve.score() - want_mean).abs() / want_mean < 0.01);
    assert!((want_mean - 0.005100).abs() < 1e-5);

    let xy = xy_low_frequency_ratio(&mask).unwrap();
    let z = z_low_frequency_ratio(&mask).unwrap();
    println!("NVIDIA XY LF ratio {xy:.4}, Z LF ratio {z:.4}");
    assert!((0.010..0.020).contains(&xy), "XY ratio {xy}");
    assert!((0.035..0.045).contains(&z), "Z ratio {z}");

    // The published Monte Carlo figures: blurred RMSE of [mask < 0.5] after 4 and
    // 16 frames, 0.0212 and 0.0090.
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
    println!("NVIDIA MC blurred RMSE t 0.5: k4 {k4:.5}, k16 {k16:.5}");
    assert!((k4 - 0.0212).abs() < 0.0002, "k4 {k4}");
    assert!((k16 - 0.0090).abs() < 0.0001, "k16 {k16}");

    // An 8-bit mask whose volume histogram is exactly flat, but not each slice.
    let h = Histogram::new(&mask, 256).unwrap();
    assert!(h.volume_flat() && !h.slices_flat());
    // Blue noise: the autocorrelation dips below zero next to each pixel.
    let a = plane_spectrum(&mask, [0, 1])
        .unwrap()
        .radial_autocorrelation();
    assert!(a.y[1] < -0.1, "r(1) = {}", a.y[1]);
}
