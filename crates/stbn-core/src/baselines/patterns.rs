//! Closed-form per-pixel patterns: interleaved gradient noise and Bayer matrices.

/// Interleaved gradient noise (Jimenez 2014) at pixel (x, y) of `frame`, animated as in Call
/// of Duty: Advanced Warfare — the frame index modulo 64 shifts the pixel by 5.588238 in x and
/// y. Computed in f32 like the shader.
pub fn ign(x: usize, y: usize, frame: u64) -> f32 {
    let f = (frame % 64) as f32;
    let px = x as f32 + 5.588_238 * f;
    let py = y as f32 + 5.588_238 * f;
    let inner = 0.067_110_56f32 * px + 0.005_837_15 * py;
    let inner = inner - inner.floor();
    let v = 52.982_918f32 * inner;
    let v = v - v.floor();
    if v >= 1.0 { 0.0 } else { v }
}

/// Index of (x, y) in the Bayer matrix of size 2ⁿ × 2ⁿ (`order` = n ≤ 16): 0 … 4ⁿ − 1.
pub fn bayer_index(x: usize, y: usize, order: u32) -> u64 {
    let mut v = 0u64;
    for bit in 0..order {
        let xb = (x >> bit) as u64 & 1;
        let yb = (y >> bit) as u64 & 1;
        v |= (((xb ^ yb) << 1) | yb) << (2 * (order - 1 - bit));
    }
    v
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bayer_matrices_are_the_classic_ones_and_permutations() {
        let m2: Vec<u64> = (0..4).map(|i| bayer_index(i % 2, i / 2, 1)).collect();
        assert_eq!(m2, [0, 2, 3, 1]);
        let m4: Vec<u64> = (0..16).map(|i| bayer_index(i % 4, i / 4, 2)).collect();
        assert_eq!(m4, [0, 8, 2, 10, 12, 4, 14, 6, 3, 11, 1, 9, 15, 7, 13, 5]);
        for order in 0..=6 {
            let n = 1usize << order;
            let mut seen = vec![false; n * n];
            for y in 0..n {
                for x in 0..n {
                    seen[bayer_index(x, y, order) as usize] = true;
                }
            }
            assert!(seen.iter().all(|&s| s), "order {order}");
        }
    }

    #[test]
    fn ign_is_in_range_and_roughly_uniform() {
        let mut hist = [0u32; 8];
        for f in [0, 1, 63, 64, 1 << 40] {
            for y in 0..64 {
                for x in 0..64 {
                    let v = ign(x, y, f);
                    assert!((0.0..1.0).contains(&v));
                    hist[(v * 8.0) as usize] += 1;
                }
            }
        }
        let mean = hist.iter().sum::<u32>() as f64 / 8.0;
        assert!(
            hist.iter().all(|&h| (h as f64 - mean).abs() < 0.1 * mean),
            "{hist:?}"
        );
        assert_eq!(
            ign(3, 4, 5),
            ign(3, 4, 69),
            "animation repeats every 64 frames"
        );
        assert_ne!(ign(3, 4, 5), ign(3, 4, 6));
    }
}
