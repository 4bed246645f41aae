//! A small, fully specified random number generator, so that the same seed gives the same
//! mask on every platform and with every version of every dependency.

/// SplitMix64 (Steele, Lea, Flood 2014): 64-bit state, passes BigCrush, trivially seekable.
#[derive(Debug, Clone)]
pub struct SplitMix64 {
    state: u64,
}

impl SplitMix64 {
    /// A generator for `seed`, on the numbered sub-stream `stream` (independent uses of one
    /// seed take different streams).
    pub fn new(seed: u64, stream: u64) -> Self {
        let mut s = Self {
            state: seed ^ stream.wrapping_mul(0xD1B5_4A32_D192_ED03),
        };
        s.next_u64();
        s
    }

    /// The whole state, to continue the stream later with [`SplitMix64::from_state`].
    pub fn state(&self) -> u64 {
        self.state
    }

    /// The generator whose [`state`](SplitMix64::state) was `state`.
    pub fn from_state(state: u64) -> Self {
        Self { state }
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in `0..n` (n > 0), by Lemire's multiply-shift with rejection: unbiased.
    pub fn below(&mut self, n: u64) -> u64 {
        debug_assert!(n > 0);
        let mut m = (self.next_u64() as u128) * (n as u128);
        // The threshold 2^64 mod n is below n: only a low word under n needs it (the same
        // draws as computing it every time, without the division).
        if (m as u64) < n {
            let threshold = n.wrapping_neg() % n;
            while (m as u64) < threshold {
                m = (self.next_u64() as u128) * (n as u128);
            }
        }
        (m >> 64) as u64
    }

    /// Uniform in [0, 1) with 53 random bits.
    pub fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }
}

/// A seeded uniformly random permutation of `0..n` (Fisher–Yates).
pub fn permutation(n: usize, seed: u64, stream: u64) -> Vec<u32> {
    permutation_until(n, seed, stream, &mut || false).expect("never stopped")
}

/// Swaps between two calls of [`permutation_until`]'s `stop` (about a millisecond).
const SWAPS_PER_CHECK: usize = 1 << 16;

/// [`permutation`], asking `stop` every [`SWAPS_PER_CHECK`] swaps whether to give up
/// (`None`): millions of cells take a tenth of a second and more.
pub(crate) fn permutation_until(
    n: usize,
    seed: u64,
    stream: u64,
    stop: &mut dyn FnMut() -> bool,
) -> Option<Vec<u32>> {
    let mut rng = SplitMix64::new(seed, stream);
    let mut p: Vec<u32> = (0..n as u32).collect();
    for (k, i) in (1..n).rev().enumerate() {
        if k % SWAPS_PER_CHECK == SWAPS_PER_CHECK - 1 && stop() {
            return None;
        }
        let j = rng.below(i as u64 + 1) as usize;
        p.swap(i, j);
    }
    Some(p)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn below_stays_in_range_and_covers_it() {
        let mut r = SplitMix64::new(7, 0);
        let mut seen = [0u32; 5];
        for _ in 0..5000 {
            seen[r.below(5) as usize] += 1;
        }
        assert!(seen.iter().all(|&c| (850..1150).contains(&c)), "{seen:?}");
    }

    /// Lemire's method as first written: the threshold computed on every call.
    fn below_slow(r: &mut SplitMix64, n: u64) -> u64 {
        let threshold = n.wrapping_neg() % n;
        loop {
            let m = (r.next_u64() as u128) * (n as u128);
            if (m as u64) >= threshold {
                return (m >> 64) as u64;
            }
        }
    }

    /// Skipping the division changes no draw (masks and ranks stay the same bytes), also
    /// where rejections are frequent (n just above 2^63 rejects almost half the draws).
    #[test]
    fn below_draws_as_the_division_every_time() {
        for n in [
            1u64,
            2,
            3,
            5,
            1000,
            1 << 20,
            (1 << 63) + 1,
            (1 << 63) + 12345,
            u64::MAX,
        ] {
            let (mut a, mut b) = (SplitMix64::new(n, 3), SplitMix64::new(n, 3));
            for _ in 0..2000 {
                assert_eq!(a.below(n), below_slow(&mut b, n), "n {n}");
            }
            assert_eq!(a.state(), b.state(), "same draws consumed, n {n}");
        }
    }

    #[test]
    fn a_permutation_asks_to_stop_every_few_swaps_and_gives_up_when_told() {
        let n = 5 * SWAPS_PER_CHECK + 7;
        let mut asked = 0;
        let p = permutation_until(n, 9, 2, &mut || {
            asked += 1;
            false
        });
        assert_eq!(asked, (n - 1) / SWAPS_PER_CHECK);
        // The same swaps as the plain loop.
        let mut want: Vec<u32> = (0..n as u32).collect();
        let mut rng = SplitMix64::new(9, 2);
        for i in (1..n).rev() {
            want.swap(i, rng.below(i as u64 + 1) as usize);
        }
        assert_eq!(p, Some(want));
        let mut asked = 0;
        let stopped = permutation_until(n, 9, 2, &mut || {
            asked += 1;
            asked == 2
        });
        assert_eq!((stopped, asked), (None, 2));
    }

    #[test]
    fn permutation_is_a_permutation_and_seeded() {
        let p = permutation(1000, 3, 1);
        let mut s = p.clone();
        s.sort_unstable();
        assert!(s.iter().enumerate().all(|(i, &v)| v as usize == i));
        assert_eq!(p, permutation(1000, 3, 1));
        assert_ne!(p, permutation(1000, 4, 1));
    }
}
