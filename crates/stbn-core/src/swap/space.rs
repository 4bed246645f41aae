//! Sample spaces of vector masks, their pdfs, and stratified initial values per slice.

use crate::rng::SplitMix64;

/// Where the values of a vector mask live.
#[derive(Debug, Clone, PartialEq)]
pub enum SampleSpace {
    /// Uniform in [−1, 1]^dim, dim 1 to 4 (vec1 … vec4).
    Uniform(usize),
    /// Unit vectors in 2-D.
    Circle,
    /// Unit vectors in 3-D.
    Sphere,
    /// Unit vectors in 3-D, z ≥ 0, cosine-weighted (pdf cos θ / π).
    Hemisphere,
    /// 2-D points in [−1, 1]² with density proportional to an image's luminance.
    Image(ImportanceMap),
}

/// A luminance image as a sampling density over [−1, 1]² (x right, y down).
#[derive(Debug, Clone, PartialEq)]
pub struct ImportanceMap {
    width: usize,
    height: usize,
    /// Density per pixel, normalized to mean 1.
    density: Vec<f64>,
    /// Cumulative row sums (length height + 1), then per-row cumulative columns.
    rows: Vec<f64>,
    cols: Vec<f64>,
}

impl ImportanceMap {
    /// From `width × height` non-negative luminances with a positive sum.
    pub fn new(width: usize, height: usize, luminance: &[f32]) -> Result<Self, String> {
        if width == 0 || height == 0 || luminance.len() != width * height {
            return Err(format!(
                "importance image of {width}x{height} with {} values",
                luminance.len()
            ));
        }
        if luminance.iter().any(|v| !(v.is_finite() && *v >= 0.0)) {
            return Err("importance image has negative or non-finite values".into());
        }
        let total: f64 = luminance.iter().map(|&v| v as f64).sum();
        if total <= 0.0 {
            return Err(
                "importance image is black everywhere; expected some positive luminance".into(),
            );
        }
        let mean = total / luminance.len() as f64;
        let density: Vec<f64> = luminance.iter().map(|&v| v as f64 / mean).collect();
        let mut rows = vec![0.0; height + 1];
        let mut cols = vec![0.0; (width + 1) * height];
        for y in 0..height {
            let mut acc = 0.0;
            for x in 0..width {
                acc += density[y * width + x];
                cols[y * (width + 1) + x + 1] = acc;
            }
            rows[y + 1] = rows[y] + acc;
        }
        Ok(Self {
            width,
            height,
            density,
            rows,
            cols,
        })
    }

    /// The point for uniform (u, v) ∈ [0, 1)² by inverting the row, then the column CDF.
    fn warp(&self, u: f64, v: f64) -> [f32; 2] {
        let target = u * self.rows[self.height];
        let y = self
            .rows
            .partition_point(|&c| c <= target)
            .clamp(1, self.height)
            - 1;
        let fy = (target - self.rows[y]) / (self.rows[y + 1] - self.rows[y]).max(1e-300);
        let row = &self.cols[y * (self.width + 1)..(y + 1) * (self.width + 1)];
        let t = v * row[self.width];
        let x = row.partition_point(|&c| c <= t).clamp(1, self.width) - 1;
        let fx = (t - row[x]) / (row[x + 1] - row[x]).max(1e-300);
        [
            (((x as f64 + fx.clamp(0.0, 1.0)) / self.width as f64) * 2.0 - 1.0) as f32,
            (((y as f64 + fy.clamp(0.0, 1.0)) / self.height as f64) * 2.0 - 1.0) as f32,
        ]
    }

    /// Density at a point of [−1, 1]² relative to uniform over the square (mean 1).
    fn density_at(&self, p: &[f32]) -> f64 {
        let x = (((p[0] as f64 + 1.0) / 2.0 * self.width as f64) as usize).min(self.width - 1);
        let y = (((p[1] as f64 + 1.0) / 2.0 * self.height as f64) as usize).min(self.height - 1);
        self.density[y * self.width + x]
    }

    fn max_density(&self) -> f64 {
        self.density.iter().copied().fold(0.0, f64::max)
    }
}

impl SampleSpace {
    /// Components per value.
    pub fn dim(&self) -> usize {
        match self {
            SampleSpace::Uniform(d) => *d,
            SampleSpace::Circle | SampleSpace::Image(_) => 2,
            SampleSpace::Sphere | SampleSpace::Hemisphere => 3,
        }
    }

    /// Whether values are unit vectors.
    pub fn is_unit(&self) -> bool {
        matches!(
            self,
            SampleSpace::Circle | SampleSpace::Sphere | SampleSpace::Hemisphere
        )
    }

    /// Name used on the command line and in manifests.
    pub fn name(&self) -> String {
        match self {
            SampleSpace::Uniform(d) => format!("vec{d}"),
            SampleSpace::Circle => "circle".into(),
            SampleSpace::Sphere => "sphere".into(),
            SampleSpace::Hemisphere => "hemisphere".into(),
            SampleSpace::Image(_) => "image".into(),
        }
    }

    /// Density of `v` with respect to the space's own measure (volume of [−1, 1]^d, arc length,
    /// solid angle).
    pub fn pdf(&self, v: &[f32]) -> f64 {
        match self {
            SampleSpace::Uniform(d) => 0.5f64.powi(*d as i32),
            SampleSpace::Circle => 1.0 / (2.0 * std::f64::consts::PI),
            SampleSpace::Sphere => 1.0 / (4.0 * std::f64::consts::PI),
            SampleSpace::Hemisphere => (v[2].max(0.0) as f64) / std::f64::consts::PI,
            SampleSpace::Image(m) => m.density_at(v) / 4.0,
        }
    }

    /// [`Self::pdf`] divided by its largest value, in [0, 1] (PNG alpha).
    pub fn normalized_pdf(&self, v: &[f32]) -> f64 {
        match self {
            SampleSpace::Hemisphere => v[2].max(0.0) as f64,
            SampleSpace::Image(m) => m.density_at(v) / m.max_density().max(1e-300),
            _ => 1.0,
        }
    }

    /// Maps a uniform point of [0, 1)^k (k = 1 for vec1 and the circle, else the number of
    /// free parameters) into the space.
    fn warp(&self, u: &[f64], out: &mut Vec<f32>) {
        use std::f64::consts::PI;
        match self {
            SampleSpace::Uniform(_) => out.extend(u.iter().map(|&x| (2.0 * x - 1.0) as f32)),
            SampleSpace::Circle => {
                let a = 2.0 * PI * u[0];
                out.extend([a.cos() as f32, a.sin() as f32]);
            }
            SampleSpace::Sphere => {
                let z = 1.0 - 2.0 * u[0];
                let r = (1.0 - z * z).max(0.0).sqrt();
                let a = 2.0 * PI * u[1];
                out.extend(normalize([r * a.cos(), r * a.sin(), z]));
            }
            SampleSpace::Hemisphere => {
                // Shirley's concentric map of the square to the disk, lifted to the
                // hemisphere (Malley): cosine-weighted, strata stay compact.
                let (a, b) = (2.0 * u[0] - 1.0, 2.0 * u[1] - 1.0);
                let (r, phi) = if a == 0.0 && b == 0.0 {
                    (0.0, 0.0)
                } else if a.abs() > b.abs() {
                    (a, PI / 4.0 * (b / a))
                } else {
                    (b, PI / 2.0 - PI / 4.0 * (a / b))
                };
                let (x, y) = (r * phi.cos(), r * phi.sin());
                let z = (1.0 - x * x - y * y).max(0.0).sqrt();
                out.extend(normalize([x, y, z]));
            }
            SampleSpace::Image(m) => out.extend(m.warp(u[0], u[1])),
        }
    }

    /// Maps uniform parameters (as many as [`Self::params`]) into the space.
    pub fn warp_params(&self, u: &[f64], out: &mut Vec<f32>) {
        self.warp(u, out)
    }

    /// Free parameters per value: 1 for vec1 and the circle, 2 for the sphere, hemisphere
    /// and images, d for vecd.
    pub fn params(&self) -> usize {
        match self {
            SampleSpace::Uniform(d) => *d,
            SampleSpace::Circle => 1,
            _ => 2,
        }
    }

    /// `n` values (n × dim floats) stratified where the space allows: a jittered grid of
    /// ⌊n^(1/k)⌋^k strata in parameter space, the rest i.i.d., in random order.
    pub fn stratified(&self, n: usize, rng: &mut SplitMix64) -> Vec<f32> {
        let k = self.params();
        let m = ((n as f64).powf(1.0 / k as f64) + 1e-9).floor().max(1.0) as usize;
        let strata = m.pow(k as u32).min(n);
        let mut out = Vec::with_capacity(n * self.dim());
        let mut u = vec![0f64; k];
        for i in 0..n {
            if i < strata {
                let mut rest = i;
                for x in u.iter_mut() {
                    *x = ((rest % m) as f64 + rng.next_f64()) / m as f64;
                    rest /= m;
                }
            } else {
                for x in u.iter_mut() {
                    *x = rng.next_f64();
                }
            }
            self.warp(&u, &mut out);
        }
        // Random order: Fisher–Yates over whole values.
        let d = self.dim();
        for i in (1..n).rev() {
            let j = rng.below(i as u64 + 1) as usize;
            for c in 0..d {
                out.swap(i * d + c, j * d + c);
            }
        }
        out
    }
}

impl SampleSpace {
    /// `n` values in random order whose first parameter (component x of vecN and image
    /// points, the angle on the circle, z on the sphere, z² on the hemisphere) is stratified
    /// into `n` equal parts; the others are i.i.d. Used per pixel over time.
    pub fn stratified_first(&self, n: usize, rng: &mut SplitMix64) -> Vec<f32> {
        let k = self.params();
        let d = self.dim();
        let mut order: Vec<usize> = (0..n).collect();
        for i in (1..n).rev() {
            order.swap(i, rng.below(i as u64 + 1) as usize);
        }
        let mut out = Vec::with_capacity(n * d);
        let mut u = vec![0f64; k];
        for &i in &order {
            u[0] = (i as f64 + rng.next_f64()) / n as f64;
            for x in u.iter_mut().skip(1) {
                *x = rng.next_f64();
            }
            match self {
                SampleSpace::Sphere => {
                    // z = 2u − 1 so that (z + 1)/2 = u.
                    let z = 2.0 * u[0] - 1.0;
                    let r = (1.0 - z * z).max(0.0).sqrt();
                    let a = std::f64::consts::TAU * u[1];
                    out.extend(normalize([r * a.cos(), r * a.sin(), z]));
                }
                SampleSpace::Hemisphere => {
                    // Polar map: z² = u, cosine-weighted.
                    let z = u[0].sqrt();
                    let r = (1.0 - u[0]).max(0.0).sqrt();
                    let a = std::f64::consts::TAU * u[1];
                    out.extend(normalize([r * a.cos(), r * a.sin(), z]));
                }
                _ => self.warp(&u, &mut out),
            }
        }
        out
    }
}

fn normalize(v: [f64; 3]) -> [f32; 3] {
    let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt().max(1e-300);
    [(v[0] / n) as f32, (v[1] / n) as f32, (v[2] / n) as f32]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Pearson χ² of counts against equal expectations.
    fn chi2(counts: &[f64]) -> f64 {
        let mean = counts.iter().sum::<f64>() / counts.len() as f64;
        counts.iter().map(|c| (c - mean).powi(2) / mean).sum()
    }

    #[test]
    fn uniform_spaces_fill_their_cube_evenly() {
        for d in 1..=4 {
            let s = SampleSpace::Uniform(d);
            let v = s.stratified(4096, &mut SplitMix64::new(1, d as u64));
            assert_eq!(v.len(), 4096 * d);
            assert!(v.iter().all(|x| (-1.0..1.0).contains(x)));
            // Each component: 16 bins, χ² with 15 dof far below 50 (p ≈ 1e-5).
            for c in 0..d {
                let mut bins = [0f64; 16];
                for x in v.iter().skip(c).step_by(d) {
                    bins[((x + 1.0) * 8.0) as usize] += 1.0;
                }
                assert!(chi2(&bins) < 50.0, "vec{d} component {c}: {bins:?}");
            }
        }
        // Stratified: with 16 values of vec2, every cell of a 4×4 grid holds one.
        let v = SampleSpace::Uniform(2).stratified(16, &mut SplitMix64::new(2, 0));
        let mut cells: Vec<usize> = v
            .chunks(2)
            .map(|p| ((p[0] + 1.0) * 2.0) as usize + 4 * ((p[1] + 1.0) * 2.0) as usize)
            .collect();
        cells.sort_unstable();
        assert_eq!(cells, (0..16).collect::<Vec<_>>());
    }

    #[test]
    fn unit_vectors_have_norm_one_and_the_right_distribution() {
        for s in [
            SampleSpace::Circle,
            SampleSpace::Sphere,
            SampleSpace::Hemisphere,
        ] {
            let d = s.dim();
            let v = s.stratified(8192, &mut SplitMix64::new(3, 0));
            for p in v.chunks(d) {
                let n: f64 = p.iter().map(|&x| (x as f64).powi(2)).sum::<f64>().sqrt();
                assert!((n - 1.0).abs() < 1e-6, "{s:?}: norm {n}");
            }
            match s {
                SampleSpace::Circle => {
                    let mut bins = [0f64; 16];
                    for p in v.chunks(2) {
                        let a = (p[1] as f64).atan2(p[0] as f64) + std::f64::consts::PI;
                        bins[((a / (2.0 * std::f64::consts::PI) * 16.0) as usize).min(15)] += 1.0;
                    }
                    assert!(chi2(&bins) < 50.0, "{bins:?}");
                }
                SampleSpace::Sphere => {
                    // Archimedes: z is uniform on [−1, 1].
                    let mut bins = [0f64; 16];
                    for p in v.chunks(3) {
                        bins[(((p[2] + 1.0) * 8.0) as usize).min(15)] += 1.0;
                    }
                    assert!(chi2(&bins) < 50.0, "{bins:?}");
                }
                _ => {
                    // Cosine-weighted: z² is uniform on [0, 1]; mean z = 2/3.
                    let mut bins = [0f64; 16];
                    let mut mean = 0.0;
                    for p in v.chunks(3) {
                        assert!(p[2] >= 0.0);
                        bins[((p[2] * p[2] * 16.0) as usize).min(15)] += 1.0;
                        mean += p[2] as f64 / 8192.0;
                    }
                    assert!(chi2(&bins) < 50.0, "{bins:?}");
                    assert!((mean - 2.0 / 3.0).abs() < 0.01);
                    assert!((s.pdf(&[0.0, 0.0, 1.0]) - 1.0 / std::f64::consts::PI).abs() < 1e-12);
                }
            }
        }
    }

    #[test]
    fn importance_sampling_follows_the_image() {
        // Left half 3× brighter than the right half.
        let lum: Vec<f32> = (0..16).map(|i| if i % 4 < 2 { 3.0 } else { 1.0 }).collect();
        let s = SampleSpace::Image(ImportanceMap::new(4, 4, &lum).unwrap());
        let v = s.stratified(8000, &mut SplitMix64::new(4, 0));
        let left = v.chunks(2).filter(|p| p[0] < 0.0).count() as f64 / 8000.0;
        assert!((left - 0.75).abs() < 0.02, "left share {left}");
        assert!(v.iter().all(|x| (-1.0..=1.0).contains(x)));
        assert!((s.normalized_pdf(&[-0.5, 0.0]) - 1.0).abs() < 1e-12);
        assert!((s.normalized_pdf(&[0.5, 0.0]) - 1.0 / 3.0).abs() < 1e-12);
        assert!(ImportanceMap::new(2, 2, &[0.0; 4]).is_err());
        assert!(ImportanceMap::new(2, 2, &[1.0; 3]).is_err());
    }
}
