//! The pointsets scene (fig. 13): its nearest-neighbour search against brute force, Lloyd's
//! relaxation, and the figure's claims at 64×64.

use stbn_core::rng::SplitMix64;
use stbn_scenes::scenes::pointsets::{PointsetEntry, PointsetsReport, lloyd, nearest_neighbours};
use stbn_scenes::{Noise, NoiseCache, NoiseKind, SceneConfig, find_scene, run_scene};

/// Toroidal nearest-neighbour distances by comparing every pair, ÷ the mean spacing.
fn brute_force(pts: &[[f64; 2]], (w, h): (usize, usize)) -> (f64, f64) {
    let (wf, hf) = (w as f64, h as f64);
    let d: Vec<f64> = pts
        .iter()
        .enumerate()
        .map(|(i, a)| {
            pts.iter()
                .enumerate()
                .filter(|&(j, _)| j != i)
                .map(|(_, b)| {
                    let dx = (a[0] - b[0]).abs();
                    let dy = (a[1] - b[1]).abs();
                    dx.min(wf - dx).hypot(dy.min(hf - dy))
                })
                .fold(f64::INFINITY, f64::min)
        })
        .collect();
    let spacing = (wf * hf / pts.len() as f64).sqrt();
    (
        d.iter().sum::<f64>() / d.len() as f64 / spacing,
        d.iter().copied().fold(f64::INFINITY, f64::min) / spacing,
    )
}

#[test]
fn bucketed_nearest_neighbours_equal_brute_force() {
    let mut rng = SplitMix64::new(5, 0);
    // Odd sizes, a thin strip, two points, and clustered points.
    for (n, w, h) in [
        (2, 7, 5),
        (50, 33, 17),
        (300, 64, 64),
        (40, 128, 3),
        (64, 1, 64),
    ] {
        let mut pts: Vec<[f64; 2]> = (0..n)
            .map(|_| [rng.next_f64() * w as f64, rng.next_f64() * h as f64])
            .collect();
        // A tight cluster near a corner tests the wrap-around.
        pts.extend((0..5).map(|k| [0.01 * k as f64, h as f64 - 0.01 * k as f64 - 1e-3]));
        let fast = nearest_neighbours(&pts, (w, h));
        let slow = brute_force(&pts, (w, h));
        assert!(
            (fast.0 - slow.0).abs() < 1e-12 && (fast.1 - slow.1).abs() < 1e-12,
            "{n} points on {w}x{h}: {fast:?} vs {slow:?}"
        );
    }
}

#[test]
fn lloyd_relaxation_spreads_white_points() {
    let (w, h) = (48, 40);
    let white: Vec<[f64; 2]> = {
        let mut rng = SplitMix64::new(1, 0);
        (0..120)
            .map(|_| [rng.next_f64() * w as f64, rng.next_f64() * h as f64])
            .collect()
    };
    let relaxed = lloyd(120, (w, h), &mut SplitMix64::new(1, 0));
    assert_eq!(relaxed.len(), 120);
    assert!(
        relaxed
            .iter()
            .all(|p| p[0] >= 0.0 && p[0] < w as f64 && p[1] >= 0.0 && p[1] < h as f64)
    );
    let (wm, wmin) = nearest_neighbours(&white, (w, h));
    let (rm, rmin) = nearest_neighbours(&relaxed, (w, h));
    eprintln!("white nn mean {wm:.3} min {wmin:.3}; relaxed {rm:.3} min {rmin:.3}");
    // White points' mean nearest-neighbour distance is 0.5 spacing; a relaxed set's nears the
    // hexagonal 1.07.
    assert!((0.35..0.65).contains(&wm), "{wm}");
    assert!(rm > 0.9 && rmin > 0.6, "{rm} {rmin}");
}

#[test]
fn the_relaxed_set_is_the_better_spatial_pattern_and_stbn_the_only_one_blue_over_time() {
    let config = SceneConfig::builder(64, 64)
        .depth(32)
        .frames(8)
        .build()
        .unwrap();
    let noises = [Noise::Kind(NoiseKind::White), Noise::Kind(NoiseKind::Stbn)];
    let scene = find_scene("pointsets").unwrap();
    let r = run_scene(scene, &config, &noises, &mut NoiseCache::default()).unwrap();
    let p = r.section::<PointsetsReport>().expect("pointsets' section");
    let by = |name: &str| p.sets.iter().find(|s| s.name == name).unwrap();
    let (white, stbn, lloyd) = (by("white"), by("stbn"), by("lloyd"));
    for (i, t) in p.thresholds.iter().enumerate() {
        eprintln!(
            "t {t}: points {} / {} / {}; nn mean {:.3} / {:.3} / {:.3}; nn min {:.3} / {:.3} / {:.3}; xy {:?} / {:?} / {:?}",
            white.points[i],
            stbn.points[i],
            lloyd.points[i],
            white.nn_mean[i],
            stbn.nn_mean[i],
            lloyd.nn_mean[i],
            white.nn_min[i],
            stbn.nn_min[i],
            lloyd.nn_min[i],
            white.xy_low_frequency[i],
            stbn.xy_low_frequency[i],
            lloyd.xy_low_frequency[i],
        );
        eprintln!(
            "  z LF {:?} / {:?} / {:?}; covered after 1/t frames {:?} / {:?} / {:?}",
            white.z_low_frequency[i],
            stbn.z_low_frequency[i],
            lloyd.z_low_frequency[i],
            white.covered[i],
            stbn.covered[i],
            lloyd.covered[i],
        );
    }
    for (i, t) in p.thresholds.iter().enumerate() {
        let want = t * 64.0 * 64.0;
        // A 3-D rank mask keeps t of its cells over the volume, about t of each slice; a
        // relaxed set has as many points less any that share a pixel.
        assert!((stbn.points[i] as f64 - want).abs() <= 0.05 * want, "t {t}");
        let (got, want) = (lloyd.points[i] as f64, want.round());
        assert!(got <= want && got >= 0.98 * want, "t {t}");
        // Fig. 13: the dedicated point set is the better spatial pattern by nearest-neighbour
        // distance; both are far from white noise in distance and in low-frequency power.
        assert!(lloyd.nn_mean[i] > stbn.nn_mean[i], "t {t}");
        assert!(stbn.nn_mean[i] > 1.3 * white.nn_mean[i], "t {t}");
        let xy = |e: &PointsetEntry| e.xy_low_frequency[i].unwrap();
        assert!(xy(lloyd).max(xy(stbn)) < 0.25 * xy(white), "t {t}");
    }
    // The time axis the point set lacks: STBN's frames take turns over the pixels (measured
    // 0.74 of them in 16 frames at 1/16), new relaxed sets per frame fall on pixels
    // independently (1 - (15/16)^16 = 0.644; one pixel's coverage varies by ±0.0075).
    let (cs, cl) = (stbn.covered[1].unwrap(), lloyd.covered[1].unwrap());
    assert!((cl - 0.644).abs() < 0.03 && cs > cl + 0.05, "{cs} {cl}");
    assert!(r.pictures.iter().any(|p| p.name == "pointsets"));
    assert_eq!(r.charts[0].series.len(), 3);
}
