//! Filters a renderer applies to noisy frames, and their self-correlations F = f ⋆ f on a
//! torus: the kernels of FAST's loss (design notes §11). Void and cluster with F as its
//! energy kernel is the greedy minimizer of that loss, one threshold after another.

use std::fmt;
use std::str::FromStr;

use crate::CoreError;

/// A 1-D filter, spatial or temporal.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Filter {
    /// A sampled Gaussian of standard deviation σ (taps to ±⌈4σ⌉).
    Gauss(f64),
    /// A box of W taps.
    Box(usize),
    /// Binomial coefficients of order 2N (2N + 1 taps, variance N/2).
    Binomial(usize),
    /// The causal EMA f(t) = α(1−α)^t, t ≥ 0.
    Ema(f64),
    /// FAST's weighted exponential: the EMA of a history of m frames (started on frame
    /// m, as TAA starts), m drawn from a geometric distribution β(1−β)^(m−1), 1 ≤ m ≤ the
    /// axis size; β = 0 is the plain EMA.
    WeightedEma {
        /// Weight of the newest frame.
        alpha: f64,
        /// Parameter of the history-length distribution.
        beta: f64,
    },
}

impl fmt::Display for Filter {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Filter::Gauss(s) => write!(f, "gauss:{s}"),
            Filter::Box(w) => write!(f, "box:{w}"),
            Filter::Binomial(n) => write!(f, "binomial:{n}"),
            Filter::Ema(a) => write!(f, "ema:{a}"),
            Filter::WeightedEma { alpha, beta } => write!(f, "ema:{alpha}:{beta}"),
        }
    }
}

fn bad(text: &str, why: &str) -> CoreError {
    CoreError::InvalidParameter(format!(
        "filter '{text}': {why}; expected gauss:SIGMA, box:W, binomial:N, ema:ALPHA or ema:ALPHA:BETA"
    ))
}

impl FromStr for Filter {
    type Err = CoreError;

    fn from_str(text: &str) -> Result<Self, CoreError> {
        let parts: Vec<&str> = text.split(':').collect();
        let num = |s: &str| -> Result<f64, CoreError> {
            s.parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| bad(text, &format!("'{s}' is not a number")))
        };
        let whole = |s: &str| -> Result<usize, CoreError> {
            s.parse::<usize>()
                .ok()
                .filter(|&v| v >= 1)
                .ok_or_else(|| bad(text, &format!("'{s}' is not a whole number ≥ 1")))
        };
        let f = match parts[..] {
            ["gauss", s] => Filter::Gauss(num(s)?),
            ["box", w] => Filter::Box(whole(w)?),
            ["binomial", n] => Filter::Binomial(whole(n)?),
            ["ema", a] => Filter::Ema(num(a)?),
            ["ema", a, b] => Filter::WeightedEma {
                alpha: num(a)?,
                beta: num(b)?,
            },
            _ => return Err(bad(text, "unknown filter")),
        };
        f.check_values().map_err(|why| bad(text, &why))?;
        Ok(f)
    }
}

impl Filter {
    fn check_values(&self) -> Result<(), String> {
        match *self {
            Filter::Gauss(s) if !(s > 0.0 && s <= 1e4) => Err(format!("σ {s} is not in (0, 1e4]")),
            Filter::Ema(a) | Filter::WeightedEma { alpha: a, .. } if !(a > 0.0 && a <= 1.0) => {
                Err(format!("α {a} is not in (0, 1]"))
            }
            Filter::WeightedEma { beta, .. } if !(0.0..=1.0).contains(&beta) => {
                Err(format!("β {beta} is not in [0, 1]"))
            }
            Filter::Binomial(n) if n > 512 => Err(format!("order {n} is above 512")),
            _ => Ok(()),
        }
    }

    /// Checks that the filter fits an axis of `n` cells (a box no wider than the axis).
    pub fn check(&self, n: usize, axis: char) -> Result<(), CoreError> {
        self.check_values()
            .map_err(|why| bad(&self.to_string(), &why))?;
        match *self {
            Filter::Box(w) if w > n => Err(CoreError::InvalidParameter(format!(
                "filter '{self}' is wider than axis {axis} ({n} cells); expected a box of at most {n} taps"
            ))),
            Filter::Binomial(k) if 2 * k + 1 > n => Err(CoreError::InvalidParameter(format!(
                "filter '{self}' has {} taps, more than axis {axis} ({n} cells)",
                2 * k + 1
            ))),
            _ => Ok(()),
        }
    }

    /// The taps wrapped onto a torus of `n` cells (index t = offset mod n), summing to 1.
    pub fn taps(&self, n: usize) -> Vec<f64> {
        let mut f = vec![0f64; n];
        let wrap = |t: i64| t.rem_euclid(n as i64) as usize;
        match *self {
            Filter::Gauss(s) => {
                let r = (4.0 * s).ceil() as i64;
                for t in -r..=r {
                    f[wrap(t)] += (-(t * t) as f64 / (2.0 * s * s)).exp();
                }
            }
            Filter::Box(w) => (0..w as i64).for_each(|t| f[wrap(t)] += 1.0),
            Filter::Binomial(k) => {
                let order = 2 * k;
                let mut c = 1f64;
                for i in 0..=order {
                    f[wrap(i as i64 - k as i64)] += c;
                    c = c * (order - i) as f64 / (i + 1) as f64;
                }
            }
            Filter::Ema(a) => {
                // Σ over t ≡ k (mod n) of α(1−α)^t = α(1−α)^k / (1 − (1−α)^n).
                let keep = 1.0 - a;
                let wrap_sum = 1.0 / (1.0 - keep.powi(n as i32)).max(f64::MIN_POSITIVE);
                for (k, v) in f.iter_mut().enumerate() {
                    *v = a * keep.powi(k as i32) * wrap_sum;
                }
                if a == 1.0 {
                    f.fill(0.0);
                    f[0] = 1.0;
                }
            }
            Filter::WeightedEma { .. } => {
                // Not one filter but a mixture; its taps are the mixture of the histories'.
                for (m, w) in history_weights(self, n) {
                    for (v, h) in f.iter_mut().zip(cut_ema(self.alpha(), m, n)) {
                        *v += w * h;
                    }
                }
            }
        }
        let sum: f64 = f.iter().sum();
        f.iter_mut().for_each(|v| *v /= sum);
        f
    }

    fn alpha(&self) -> f64 {
        match *self {
            Filter::Ema(a) | Filter::WeightedEma { alpha: a, .. } => a,
            _ => 1.0,
        }
    }

    /// The self-correlation F(τ) = Σ_t f(t)·f(t + τ) on a torus of `n` cells, τ = 0..n; for
    /// the weighted EMA, the histories' self-correlations averaged with their weights.
    pub fn self_correlation(&self, n: usize) -> Vec<f64> {
        match self {
            Filter::WeightedEma { .. } => {
                let mut out = vec![0f64; n];
                for (m, w) in history_weights(self, n) {
                    for (o, c) in out.iter_mut().zip(correlate(&cut_ema(self.alpha(), m, n))) {
                        *o += w * c;
                    }
                }
                out
            }
            _ => correlate(&self.taps(n)),
        }
    }
}

/// F(τ) = Σ_t f(t) f((t + τ) mod n).
fn correlate(f: &[f64]) -> Vec<f64> {
    let n = f.len();
    (0..n)
        .map(|tau| (0..n).map(|t| f[t] * f[(t + tau) % n]).sum())
        .collect()
}

/// The weights of history lengths m = 1..=n (normalized), for the weighted EMA.
fn history_weights(f: &Filter, n: usize) -> Vec<(usize, f64)> {
    let Filter::WeightedEma { beta, .. } = *f else {
        return vec![(n, 1.0)];
    };
    if beta == 0.0 {
        return vec![(n, 1.0)];
    }
    let raw: Vec<f64> = (1..=n)
        .map(|m| beta * (1.0 - beta).powi(m as i32 - 1))
        .collect();
    let sum: f64 = raw.iter().sum();
    raw.into_iter()
        .enumerate()
        .map(|(i, w)| (i + 1, w / sum))
        .filter(|(_, w)| *w > 0.0)
        .collect()
}

/// The weights an EMA gives the last m frames when it started m frames ago (the oldest
/// frame keeps (1−α)^(m−1)), on a torus of n ≥ m cells.
fn cut_ema(alpha: f64, m: usize, n: usize) -> Vec<f64> {
    let mut f = vec![0f64; n];
    let keep = 1.0 - alpha;
    for (t, v) in f.iter_mut().enumerate().take(m) {
        *v = if t + 1 == m {
            keep.powi(t as i32)
        } else {
            alpha * keep.powi(t as i32)
        };
    }
    f
}

/// How the spatial and temporal kernels combine (FAST's two modes).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Combine {
    /// One group over all axes, F = F_x·F_y·F_z (both filters are applied).
    Product,
    /// Groups XY and Z with weights w and 1 − w, as eq. 1 (only one filter at a time).
    Separate(f64),
}

impl FromStr for Combine {
    type Err = CoreError;

    fn from_str(text: &str) -> Result<Self, CoreError> {
        if text == "product" {
            return Ok(Combine::Product);
        }
        let w = text
            .strip_prefix("separate:")
            .or(if text == "separate" {
                Some("0.5")
            } else {
                None
            })
            .and_then(|w| w.parse::<f64>().ok())
            .filter(|w| *w > 0.0 && *w < 1.0);
        w.map(Combine::Separate).ok_or_else(|| {
            CoreError::InvalidParameter(format!(
                "combine '{text}'; expected product or separate:W with W in (0, 1)"
            ))
        })
    }
}

/// A renderer's filter: spatial on x and y, temporal on the axes after them, combined.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FilterSpec {
    /// Filter along x and y.
    pub spatial: Filter,
    /// Filter along z (and further axes).
    pub temporal: Filter,
    /// How they combine.
    pub combine: Combine,
}

impl Default for FilterSpec {
    /// FAST's published product texture: Gaussian σ 1.3435 × EMA 0.1.
    fn default() -> Self {
        Self {
            spatial: Filter::Gauss(1.3435),
            temporal: Filter::Ema(0.1),
            combine: Combine::Product,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Direct toroidal self-convolution of the taps, slow and plain.
    fn direct(f: &[f64]) -> Vec<f64> {
        let n = f.len() as i64;
        (0..n)
            .map(|tau| {
                let mut s = 0.0;
                for t in 0..n {
                    s += f[t as usize] * f[(t + tau).rem_euclid(n) as usize];
                }
                s
            })
            .collect()
    }

    #[test]
    fn self_correlations_equal_direct_self_convolution() {
        for (f, n) in [
            (Filter::Gauss(1.3435), 32),
            (Filter::Gauss(0.3), 7),
            (Filter::Gauss(40.0), 16),
            (Filter::Box(3), 10),
            (Filter::Box(10), 10),
            (Filter::Binomial(2), 9),
            (Filter::Ema(0.1), 64),
            (Filter::Ema(1.0), 5),
            (Filter::Ema(1e-6), 8),
        ] {
            let taps = f.taps(n);
            assert!((taps.iter().sum::<f64>() - 1.0).abs() < 1e-12, "{f}");
            let got = f.self_correlation(n);
            for (a, b) in got.iter().zip(direct(&taps)) {
                assert!((a - b).abs() < 1e-14, "{f} n {n}: {a} vs {b}");
            }
            // Symmetric and largest at 0.
            for t in 1..n {
                assert!((got[t] - got[n - t]).abs() < 1e-14, "{f}");
                assert!(got[t] <= got[0] + 1e-15, "{f}");
            }
        }
        // A Gaussian's self-correlation is a Gaussian of σ√2: σ 1.3435 gives STBN's 1.9.
        let f = Filter::Gauss(1.3435).self_correlation(64);
        let ratio = f[1] / f[0];
        assert!(
            (ratio - (-1.0f64 / (2.0 * 1.9 * 1.9)).exp()).abs() < 1e-3,
            "{ratio}"
        );
        // EMA: F(τ) ∝ (1−α)^|τ| (wrapped).
        let e = Filter::Ema(0.1).self_correlation(64);
        assert!((e[1] / e[0] - (0.9 + 0.9f64.powi(63)) / (1.0 + 0.9f64.powi(64))).abs() < 1e-2);
        // Box of the whole axis: flat.
        let b = Filter::Box(6).self_correlation(6);
        assert!(b.iter().all(|v| (v - 1.0 / 6.0).abs() < 1e-15));
    }

    #[test]
    fn weighted_ema_averages_cut_histories() {
        let n = 16;
        let w = Filter::WeightedEma {
            alpha: 0.1,
            beta: 0.1,
        };
        let got = w.self_correlation(n);
        let mut want = vec![0f64; n];
        let mut total = 0.0;
        for m in 1..=n {
            let wm = 0.1 * 0.9f64.powi(m as i32 - 1);
            total += wm;
            let f = cut_ema(0.1, m, n);
            assert!(
                (f.iter().sum::<f64>() - 1.0).abs() < 1e-12,
                "history {m} sums to 1"
            );
            for (o, c) in want.iter_mut().zip(direct(&f)) {
                *o += wm * c;
            }
        }
        for (a, b) in got.iter().zip(&want) {
            assert!((a - b / total).abs() < 1e-14);
        }
        // β = 0: the plain EMA over the whole axis; β = 1: one frame, no correlation.
        let plain = Filter::WeightedEma {
            alpha: 0.1,
            beta: 0.0,
        }
        .self_correlation(n);
        let one = Filter::WeightedEma {
            alpha: 0.1,
            beta: 1.0,
        }
        .self_correlation(n);
        assert!(one[1..].iter().all(|&v| v == 0.0) && one[0] == 1.0);
        assert!(plain[1] > 0.0);
    }

    #[test]
    fn parsing_and_bad_filters() {
        assert_eq!(
            "gauss:1.3435".parse::<Filter>().unwrap(),
            Filter::Gauss(1.3435)
        );
        assert_eq!(
            "ema:0.1:0.1".parse::<Filter>().unwrap(),
            Filter::WeightedEma {
                alpha: 0.1,
                beta: 0.1
            }
        );
        for (text, want) in [
            ("gauss:0", "σ 0"),
            ("gauss:-1", "σ -1"),
            ("ema:0", "α 0"),
            ("ema:1.5", "α 1.5"),
            ("ema:0.1:2", "β 2"),
            ("box:0", "'0'"),
            ("tent:3", "unknown filter"),
            ("gauss:x", "'x'"),
        ] {
            let e = text.parse::<Filter>().unwrap_err().to_string();
            assert!(e.contains(want) && e.contains(text), "{text}: {e}");
        }
        assert!(
            Filter::Box(9)
                .check(8, 'x')
                .unwrap_err()
                .to_string()
                .contains("wider")
        );
        assert!(Filter::Box(8).check(8, 'x').is_ok());
        assert_eq!(
            "separate:0.3".parse::<Combine>().unwrap(),
            Combine::Separate(0.3)
        );
        assert!(
            "separate:1.5"
                .parse::<Combine>()
                .unwrap_err()
                .to_string()
                .contains("1.5")
        );
        assert_eq!("product".parse::<Combine>().unwrap(), Combine::Product);
    }
}
