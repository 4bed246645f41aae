//! The curves scene (fig. 15): vector masks by curve inversion against the swap optimizer's,
//! and the source it reads them through.

use stbn_core::VectorMask;
use stbn_scenes::scenes::curves::CurvesReport;
use stbn_scenes::{Noise, NoiseCache, NoiseKind, SceneConfig, Source, find_scene, run_scene};

#[test]
fn a_vector_source_refuses_other_channel_counts_and_values_outside_0_1() {
    let two = VectorMask::new(&[4, 4, 2], 2, vec![0.5; 64]).unwrap();
    let s = Source::from_vectors("v", &two, 0.0).unwrap();
    assert_eq!((s.tile(), s.period()), ((4, 4), Some(2)));
    let three = VectorMask::new(&[4, 4, 2], 3, vec![0.5; 96]).unwrap();
    let e = Source::from_vectors("v", &three, 0.0)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("3 channels") && e.contains("two channels"),
        "{e}"
    );
    let mut v = vec![0.5; 64];
    v[7] = -0.25;
    let e = Source::from_vectors("v", &VectorMask::new(&[4, 4, 2], 2, v).unwrap(), 0.0)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("-0.25 at index 7") && e.contains("[0, 1]"),
        "{e}"
    );
}

/// Enough swaps for the figure's order on every score (about 2 s on the standard machine;
/// 400 000 leave vec2's XY ratio, 0.336, above Hilbert's 0.321).
const VEC2_SWAPS: u64 = 1_000_000;

#[test]
fn swap_optimized_vectors_beat_curve_inversion_and_hilbert_beats_morton() {
    let config = SceneConfig::builder(32, 32)
        .depth(16)
        .frames(16)
        .vector_tile(32)
        // A swap count, not a time: the same vectors however loaded the machine is.
        .vector_swaps(VEC2_SWAPS)
        .build()
        .unwrap();
    let noises = [Noise::Kind(NoiseKind::White), Noise::Kind(NoiseKind::Stbn)];
    let scene = find_scene("curves").unwrap();
    let r = run_scene(scene, &config, &noises, &mut NoiseCache::default()).unwrap();
    let c = r.section::<CurvesReport>().expect("curves' section");
    assert_eq!(c.tile, [32, 32, 16]);
    let names: Vec<&str> = r.noises.iter().map(|n| n.name.as_str()).collect();
    assert_eq!(names, ["white", "stbn", "hilbert", "morton", "vec2"]);
    let score = |name: &str| {
        let m = c.masks.iter().find(|m| m.name == name).unwrap();
        (
            m.halfspace_temporal.unwrap(),
            m.halfspace_xy_low_frequency.unwrap(),
            m.halfspace_z_low_frequency.unwrap(),
        )
    };
    let mc = |name: &str| r.noise(name).unwrap().mc.at(16).1;
    for n in ["hilbert", "morton", "vec2"] {
        eprintln!(
            "{n}: half-space {:?}; ao MC 16 blurred {:.4}",
            score(n),
            mc(n)
        );
    }
    eprintln!("white ao MC 16 {:.4}, stbn {:.4}", mc("white"), mc("stbn"));
    let (h, m, v) = (score("hilbert"), score("morton"), score("vec2"));
    // Fig. 15: the swap algorithm's vectors are the best, Hilbert better than Morton.
    assert!(v.0 < h.0 && h.0 < m.0, "temporal metric {v:?} {h:?} {m:?}");
    assert!(v.1 < h.1 && h.1 < m.1, "XY LF {v:?} {h:?} {m:?}");
    // Every vector mask integrates ao better than white noise.
    for n in ["hilbert", "morton", "vec2"] {
        assert!(mc(n) < mc("white"), "{n}");
    }
    assert!(r.pictures.iter().any(|p| p.name == "vector_dfts"));
}
