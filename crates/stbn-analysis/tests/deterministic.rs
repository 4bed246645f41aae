//! Analyses give the same bits whatever the thread count: their parallel sums are grouped and
//! added in a fixed order, so reports compare exactly between runs, machines and front ends.

use stbn_analysis::{ScalarMask, plane_spectrum, scores, z_low_frequency_ratio};

fn mask() -> ScalarMask {
    let dims = [32, 24, 40];
    let mut state = 0x9e37_79b9_7f4a_7c15u64;
    let values = (0..dims.iter().product::<usize>())
        .map(|_| {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (state >> 40) as f32 / (1u64 << 24) as f32
        })
        .collect();
    ScalarMask::new(&dims, values).unwrap()
}

fn in_pool<T: Send>(threads: usize, f: impl FnOnce() -> T + Send) -> T {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .unwrap()
        .install(f)
}

#[test]
fn spectra_and_scores_are_the_same_bits_on_one_thread_and_on_many() {
    let m = mask();
    let run = || {
        (
            plane_spectrum(&m, [0, 2]).unwrap().power,
            plane_spectrum(&m, [0, 1]).unwrap().power,
            z_low_frequency_ratio(&m),
            scores(&m),
        )
    };
    let one = in_pool(1, run);
    for threads in [2, 3, 7] {
        let many = in_pool(threads, run);
        assert_eq!(one.0, many.0, "XZ spectrum, {threads} threads");
        assert_eq!(one.1, many.1, "XY spectrum, {threads} threads");
        assert_eq!(one.2, many.2, "Z ratio, {threads} threads");
        assert_eq!(one.3, many.3, "scores, {threads} threads");
    }
}
