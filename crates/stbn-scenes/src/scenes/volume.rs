//! Volumetric single scattering (supplement §3.3, fig. 6): a procedural cloud (Gaussian blobs
//! shaped by hash-based fbm) in the unit cube, lit by one directional light, seen
//! orthographically. Each pixel ray-marches `STEPS` steps whose start is jittered by one value
//! per pixel per frame. The truth is what that estimator converges to — the march averaged
//! over `TRUTH_OFFSETS` stratified starts — so the error is the noise's alone; its own gap to a
//! `FINE_STEPS`-step march is a fixed step bias (tests/scenes2.rs measures it).

use ndarray::{Array3, ArrayView3, ArrayViewMut3};
use rayon::prelude::*;

use crate::scene::ONE_SCALAR;
use crate::{Image, NoiseKind, Reads, Renderer, Rendering, Scene, SceneConfig};

/// Volumetric single scattering, a jittered ray-march start per pixel (§3.3 fig. 6).
pub struct Volume;

impl Scene for Volume {
    fn name(&self) -> &'static str {
        "volume"
    }

    fn description(&self) -> &'static str {
        "single scattering through a procedural cloud, 12 ray-march steps from a jittered start; truth the march over 256 stratified starts (§3.3 fig. 6)"
    }

    fn reads(&self) -> &'static [Reads] {
        &[ONE_SCALAR]
    }

    fn default_noises(&self) -> Vec<NoiseKind> {
        vec![
            NoiseKind::White,
            NoiseKind::Independent2d,
            NoiseKind::Golden,
            NoiseKind::Ign,
            NoiseKind::Stbn,
        ]
    }

    fn rendering(&self, config: &SceneConfig) -> Rendering {
        let (w, h) = config.size;
        let cloud = Cloud::new();
        Rendering::new(cloud.truth(w, h), cloud)
    }
}

/// Ray-march steps per pixel per frame.
pub const STEPS: usize = 12;
/// Stratified start offsets averaged for the truth.
pub const TRUTH_OFFSETS: usize = 256;
/// Steps of the fine march the estimator's step bias is measured against.
pub const FINE_STEPS: usize = 1024;
/// Grid cells per axis of the precomputed density and light.
const GRID: usize = 48;
/// Extinction of density 1 per unit length.
const SIGMA_T: f32 = 9.0;
/// Single-scattering albedo.
const ALBEDO: f32 = 0.85;
/// Light colour times intensity, and the background seen through the cloud.
const LIGHT: [f32; 3] = [1.25, 1.1, 0.9];
const BACKGROUND: [f32; 3] = [0.18, 0.26, 0.42];

/// Values on a GRID³ lattice over the unit cube, read trilinearly.
struct Grid(Vec<f32>);

impl Grid {
    fn from_fn(f: impl Fn([f32; 3]) -> f32 + Sync) -> Grid {
        let n = GRID;
        Grid(
            (0..n * n * n)
                .into_par_iter()
                .map(|i| {
                    let c = |k: usize| (k as f32 + 0.5) / n as f32;
                    f([c(i % n), c(i / n % n), c(i / (n * n))])
                })
                .collect(),
        )
    }

    fn at(&self, p: [f32; 3]) -> f32 {
        let n = GRID;
        let mut i0 = [0usize; 3];
        let mut fr = [0f32; 3];
        for k in 0..3 {
            let g = (p[k] * n as f32 - 0.5).clamp(0.0, (n - 1) as f32);
            i0[k] = (g as usize).min(n - 2);
            fr[k] = g - i0[k] as f32;
        }
        let idx = |x: usize, y: usize, z: usize| self.0[(z * n + y) * n + x];
        let mut v = 0.0;
        for (dz, wz) in [(0, 1.0 - fr[2]), (1, fr[2])] {
            for (dy, wy) in [(0, 1.0 - fr[1]), (1, fr[1])] {
                for (dx, wx) in [(0, 1.0 - fr[0]), (1, fr[0])] {
                    v += wx * wy * wz * idx(i0[0] + dx, i0[1] + dy, i0[2] + dz);
                }
            }
        }
        v
    }
}

/// A hash of a lattice point to [0, 1).
fn hash3(x: i32, y: i32, z: i32) -> f32 {
    let mut h = (x as u32).wrapping_mul(0x8da6_b343)
        ^ (y as u32).wrapping_mul(0xd816_3841)
        ^ (z as u32).wrapping_mul(0xcb1a_b31f);
    h ^= h >> 15;
    h = h.wrapping_mul(0x2c1b_3c6d);
    h ^= h >> 12;
    (h >> 8) as f32 / (1u32 << 24) as f32
}

/// Smooth value noise, then four octaves of it.
fn fbm(p: [f32; 3]) -> f32 {
    let value = |q: [f32; 3]| {
        let f = q.map(f32::floor);
        let t = [q[0] - f[0], q[1] - f[1], q[2] - f[2]].map(|t| t * t * (3.0 - 2.0 * t));
        let (x, y, z) = (f[0] as i32, f[1] as i32, f[2] as i32);
        let mut v = 0.0;
        for dz in 0..2 {
            for dy in 0..2 {
                for dx in 0..2 {
                    let w = |d: i32, t: f32| if d == 1 { t } else { 1.0 - t };
                    v += w(dx, t[0]) * w(dy, t[1]) * w(dz, t[2]) * hash3(x + dx, y + dy, z + dz);
                }
            }
        }
        v
    };
    let (mut sum, mut amp, mut freq) = (0.0, 0.5, 4.0);
    for _ in 0..4 {
        sum += amp * value(p.map(|c| c * freq));
        amp *= 0.5;
        freq *= 2.0;
    }
    sum
}

/// The cloud's density at `p`: a few blobs eroded by fbm, 0 at the cube's faces.
fn density(p: [f32; 3]) -> f32 {
    const BLOBS: [([f32; 3], f32); 5] = [
        ([0.5, 0.5, 0.45], 0.22),
        ([0.32, 0.45, 0.55], 0.15),
        ([0.68, 0.55, 0.52], 0.16),
        ([0.45, 0.6, 0.68], 0.13),
        ([0.6, 0.4, 0.33], 0.12),
    ];
    let blob: f32 = BLOBS
        .iter()
        .map(|(c, r)| {
            let d2: f32 = (0..3).map(|k| (p[k] - c[k]).powi(2)).sum();
            (-d2 / (2.0 * r * r)).exp()
        })
        .sum();
    (blob * 1.6 - 0.45 + 0.9 * (fbm(p) - 0.5)).max(0.0)
}

/// The single-scattering renderer: the cloud, seen at the size of the values it is given.
pub struct Cloud {
    /// σ_t · density.
    extinction: Grid,
    /// σ_s · density · transmittance to the light.
    in_scatter: Grid,
}

impl Default for Cloud {
    fn default() -> Self {
        Self::new()
    }
}

impl Cloud {
    /// The cloud and its light.
    pub fn new() -> Self {
        let extinction = Grid::from_fn(|p| SIGMA_T * density(p));
        let to_light = [-0.55f32, -0.35, 0.76];
        let in_scatter = Grid::from_fn(|p| {
            // March toward the light until the cube is left.
            let steps = 48;
            let dt = 1.0 / steps as f32 * 1.2;
            let mut tau = 0.0;
            for k in 0..steps {
                let q = [0, 1, 2].map(|i| p[i] + to_light[i] * (k as f32 + 0.5) * dt);
                if q.iter().any(|&c| !(0.0..=1.0).contains(&c)) {
                    break;
                }
                tau += SIGMA_T * density(q) * dt;
            }
            ALBEDO * SIGMA_T * density(p) * (-tau).exp()
        });
        Cloud {
            extinction,
            in_scatter,
        }
    }

    /// The estimator's expectation at `w`×`h`: the march over `TRUTH_OFFSETS` stratified
    /// starts.
    pub fn truth(&self, w: usize, h: usize) -> Image {
        let truth: Vec<[f32; 3]> = (0..w * h)
            .into_par_iter()
            .map(|i| {
                let mut sum = [0f64; 3];
                for k in 0..TRUTH_OFFSETS {
                    let u = (k as f32 + 0.5) / TRUTH_OFFSETS as f32;
                    for (s, c) in sum.iter_mut().zip(self.march(i % w, i / w, w, h, STEPS, u)) {
                        *s += f64::from(c);
                    }
                }
                sum.map(|s| (s / TRUTH_OFFSETS as f64) as f32)
            })
            .collect();
        Array3::from_shape_fn((3, h, w), |(c, y, x)| truth[y * w + x][c])
    }

    /// The colour of pixel (x, y) marched finely: what the estimator's step bias is
    /// measured against.
    pub fn fine(&self, x: usize, y: usize, w: usize, h: usize) -> [f32; 3] {
        self.march(x, y, w, h, FINE_STEPS, 0.5)
    }

    /// The colour of pixel (x, y) by `steps` steps starting at `offset` (in [0, 1)) of one.
    fn march(&self, x: usize, y: usize, w: usize, h: usize, steps: usize, offset: f32) -> [f32; 3] {
        let (px, pz) = (
            (x as f32 + 0.5) / w as f32,
            1.0 - (y as f32 + 0.5) / h as f32,
        );
        let dt = 1.0 / steps as f32;
        let (mut trans, mut light) = (1.0f32, 0.0f32);
        for k in 0..steps {
            let p = [px, (k as f32 + offset) * dt, pz];
            let s = self.extinction.at(p);
            // Light scattered in over the step, attenuated by what lies before it.
            let step_t = (-s * dt).exp();
            if s > 0.0 {
                light += trans * self.in_scatter.at(p) / s * (1.0 - step_t);
            }
            trans *= step_t;
        }
        [0, 1, 2].map(|c| light * LIGHT[c] + trans * BACKGROUND[c])
    }
}

impl Renderer for Cloud {
    fn render(&self, values: ArrayView3<f32>, mut out: ArrayViewMut3<f32>) {
        let (_, h, w) = values.dim();
        for y in 0..h {
            for x in 0..w {
                let c = self.march(x, y, w, h, STEPS, values[[0, y, x]]);
                for (k, v) in c.into_iter().enumerate() {
                    out[[k, y, x]] = v;
                }
            }
        }
    }
}
