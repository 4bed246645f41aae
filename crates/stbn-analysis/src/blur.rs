//! Separable toroidal Gaussian blur of 2-D slices.

/// A normalized, truncated Gaussian (radius `round(4σ)`, as scipy's default `truncate=4`).
#[derive(Debug, Clone)]
pub struct GaussianBlur {
    radius: usize,
    weights: Vec<f32>,
}

impl GaussianBlur {
    /// A blur of standard deviation `sigma` (> 0, in pixels).
    pub fn new(sigma: f64) -> Self {
        let radius = (4.0 * sigma + 0.5).floor().max(0.0) as usize;
        let raw: Vec<f64> = (0..=2 * radius)
            .map(|i| {
                let d = i as f64 - radius as f64;
                (-d * d / (2.0 * sigma * sigma)).exp()
            })
            .collect();
        let sum: f64 = raw.iter().sum();
        Self {
            radius,
            weights: raw.iter().map(|&v| (v / sum) as f32).collect(),
        }
    }

    /// The normalized 1-D taps, `2·radius + 1` of them.
    pub fn taps(&self) -> &[f32] {
        &self.weights
    }

    /// Kernel radius in pixels.
    pub fn radius(&self) -> usize {
        self.radius
    }

    /// Blurs the `w`×`h` image `src` into `dst`, wrapping at the edges. `tmp` is scratch.
    pub fn apply(&self, src: &[f32], dst: &mut [f32], w: usize, h: usize, tmp: &mut Vec<f32>) {
        let r = self.radius;
        // Scratch: the horizontally blurred image, then one padded row.
        tmp.resize(w * h + w + 2 * r, 0.0);
        let (tmp, pad) = tmp.split_at_mut(w * h);
        // Horizontal: a padded copy of each row, then one pass per tap.
        for y in 0..h {
            let row = &src[y * w..(y + 1) * w];
            for (i, p) in pad.iter_mut().enumerate() {
                *p = row[(i + w * (r / w + 1) - r) % w];
            }
            let out = &mut tmp[y * w..(y + 1) * w];
            out.fill(0.0);
            for (k, &wk) in self.weights.iter().enumerate() {
                for (o, &p) in out.iter_mut().zip(&pad[k..k + w]) {
                    *o += wk * p;
                }
            }
        }
        // Vertical: accumulate whole rows.
        for y in 0..h {
            let out = &mut dst[y * w..(y + 1) * w];
            out.fill(0.0);
            for (k, &wk) in self.weights.iter().enumerate() {
                let sy = (y + k + h * (r / h + 1) - r) % h;
                for (o, &p) in out.iter_mut().zip(&tmp[sy * w..(sy + 1) * w]) {
                    *o += wk * p;
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Direct 2-D toroidal convolution with the same taps.
    fn direct(b: &GaussianBlur, src: &[f32], w: usize, h: usize) -> Vec<f32> {
        let r = b.radius as isize;
        let mut out = vec![0f32; w * h];
        for y in 0..h as isize {
            for x in 0..w as isize {
                let mut s = 0f64;
                for dy in -r..=r {
                    for dx in -r..=r {
                        let sx = (x + dx).rem_euclid(w as isize) as usize;
                        let sy = (y + dy).rem_euclid(h as isize) as usize;
                        s += (b.weights[(dx + r) as usize] * b.weights[(dy + r) as usize]) as f64
                            * src[sy * w + sx] as f64;
                    }
                }
                out[y as usize * w + x as usize] = s as f32;
            }
        }
        out
    }

    #[test]
    fn separable_matches_direct_convolution_even_when_the_kernel_wraps() {
        for (w, h, sigma) in [(16, 12, 1.3435), (5, 3, 2.0), (1, 7, 1.0)] {
            let src: Vec<f32> = (0..w * h).map(|i| ((i * 37) % 11) as f32).collect();
            let b = GaussianBlur::new(sigma);
            let mut dst = vec![0f32; w * h];
            b.apply(&src, &mut dst, w, h, &mut Vec::new());
            let want = direct(&b, &src, w, h);
            for (a, e) in dst.iter().zip(&want) {
                assert!((a - e).abs() < 1e-4, "{w}x{h}: {a} vs {e}");
            }
            let sum_in: f32 = src.iter().sum();
            let sum_out: f32 = dst.iter().sum();
            assert!((sum_in - sum_out).abs() < 1e-2 * sum_in.max(1.0));
        }
    }
}
