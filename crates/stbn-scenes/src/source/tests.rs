//! The cache's and the sources' tests.

use super::*;

#[test]
fn animated_sources_match_the_baseline_masks_frame_by_frame() {
    let config = SceneConfig::builder(16, 16)
        .depth(4)
        .seed(5)
        .build()
        .unwrap();
    let mut cache = NoiseCache::default();
    for (kind, base) in [
        (NoiseKind::Golden, BaselineKind::Golden),
        (
            NoiseKind::GoldenMod(Some(3)),
            BaselineKind::GoldenMod { period: 3 },
        ),
        (NoiseKind::Ign, BaselineKind::Ign),
        (NoiseKind::Independent2d, BaselineKind::Independent2d),
    ] {
        let src = cache.source(&Noise::Kind(kind), &config).unwrap();
        let want = baseline(&[16, 16, 4], base, 5).unwrap();
        assert_eq!(src.volume(0, 4), want, "{kind}");
    }
    // Frames past the depth: animated kinds go on, masks loop.
    let g = cache
        .source(&Noise::Kind(NoiseKind::Golden), &config)
        .unwrap();
    let mut a = Vec::new();
    let mut b = Vec::new();
    assert_ne!(g.slice(4, &mut a), g.slice(0, &mut b));
    let s = cache
        .source(&Noise::Kind(NoiseKind::Stbn), &config)
        .unwrap();
    assert_eq!(s.slice(4, &mut a), s.slice(0, &mut b));
    assert_eq!(s.period(), Some(4));
    // White noise: new values every frame, the same for the same seed.
    let wn = cache
        .source(&Noise::Kind(NoiseKind::White), &config)
        .unwrap();
    let f0 = wn.slice(0, &mut a).to_vec();
    assert_ne!(f0, wn.slice(1, &mut b));
    assert_eq!(f0, wn.slice(0, &mut b));
}

#[test]
fn each_mask_is_made_once_and_per_slice_reuses_the_stbn_ranks() {
    let config = SceneConfig::builder(16, 16).depth(4).build().unwrap();
    let mut cache = NoiseCache::default();
    for _ in 0..2 {
        for k in [NoiseKind::Stbn, NoiseKind::StbnPerSlice, NoiseKind::White] {
            cache.source(&Noise::Kind(k), &config).unwrap();
        }
    }
    // One STBN generation, two derived volumes; white noise stores nothing.
    assert_eq!(cache.made_count(), 3);
    let flat = cache
        .source(&Noise::Kind(NoiseKind::StbnPerSlice), &config)
        .unwrap()
        .volume(0, 4);
    let mut first: Vec<f32> = flat.values()[..256].to_vec();
    first.sort_by(f32::total_cmp);
    assert!(
        first
            .iter()
            .enumerate()
            .all(|(i, &v)| v == (i as f32 + 0.5) / 256.0)
    );
}

/// Stratified-over-time sources.
mod stratified {
    use super::*;

    #[test]
    fn stratified_noise_is_stratified_per_pixel_over_time() {
        let config = SceneConfig::builder(16, 16)
            .depth(8)
            .stratified_budget(std::time::Duration::from_millis(200))
            .build()
            .unwrap();
        let s = NoiseCache::default()
            .source(&Noise::Kind(NoiseKind::Stratified), &config)
            .unwrap();
        let v = s.volume(0, 8);
        for p in 0..256 {
            let mut bins: Vec<usize> = (0..8)
                .map(|z| (v.values()[z * 256 + p] * 8.0) as usize)
                .collect();
            bins.sort_unstable();
            assert_eq!(bins, (0..8).collect::<Vec<_>>(), "pixel {p}");
        }
    }

    #[test]
    fn a_swap_count_gives_the_same_stratified_mask_every_run() {
        let volume = |swaps: u64| {
            let config = SceneConfig::builder(16, 16)
                .depth(8)
                .stratified_swaps(swaps)
                .build()
                .unwrap();
            NoiseCache::default()
                .source(&Noise::Kind(NoiseKind::Stratified), &config)
                .unwrap()
                .volume(0, 8)
                .values()
                .to_vec()
        };
        assert_eq!(volume(20_000), volume(20_000));
        assert_ne!(volume(20_000), volume(0), "the swaps changed nothing");
    }
}
