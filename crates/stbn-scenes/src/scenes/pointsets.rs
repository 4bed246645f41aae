//! Thresholded masks against a dedicated 2-D blue-noise point set (supplement §4.4, fig. 13):
//! slice 0 of each noise thresholded at t = 1/8, 1/16, 1/32, and a Lloyd-relaxed point set of
//! the same count on the torus. The relaxed set is the better spatial pattern (less power at
//! low frequencies, larger nearest-neighbour distances) but has one density per set, and a new
//! set per frame is white over time; one STBN mask gives every density and stays blue over
//! time. The rendered image is the point set at t = 1/16 (the density fig. 13 compares).

use rayon::prelude::*;
use serde::Serialize;
use stbn_analysis::{ScalarMask, plane_spectrum, xy_low_frequency_ratio, z_low_frequency_ratio};
use stbn_core::rng::SplitMix64;

use super::points::{THRESHOLDS, binary, threshold, to_rgb};
use crate::image::{gray_to_rgb, hstack, vstack};
use crate::render::Run;
use crate::scene::ONE_SCALAR;
use crate::{
    Chart, Extras, NoiseKind, NoiseReport, Picture, Reads, Rendering, Scene, SceneConfig,
    SceneError, SceneReport,
};

/// Lloyd iterations from a white start.
pub const LLOYD_ITERATIONS: usize = 24;
/// Samples per pixel and axis of the discrete Voronoi cells.
pub const LLOYD_SUPERSAMPLE: usize = 2;
/// Frames over which the time axis is compared.
pub const TIME_FRAMES: usize = 16;
/// Frames read of each noise: 1/t of the sparsest threshold, for the coverage.
const NOISE_FRAMES: usize = 32;
/// The threshold whose relaxed sets are also stacked over time (fig. 13's 1/16).
const TIME_THRESHOLD: usize = 1;

/// Thresholded STBN slices against a Lloyd-relaxed point set (§4.4 fig. 13).
pub struct Pointsets;

impl Scene for Pointsets {
    fn name(&self) -> &'static str {
        "pointsets"
    }

    fn description(&self) -> &'static str {
        "slices thresholded at 1/8, 1/16, 1/32 against Lloyd-relaxed point sets of the same count: radial spectra, nearest-neighbour distances, and the time axis (§4.4 fig. 13)"
    }

    fn reads(&self) -> &'static [Reads] {
        &[ONE_SCALAR, Reads::Volume]
    }

    fn default_noises(&self) -> Vec<NoiseKind> {
        vec![NoiseKind::White, NoiseKind::Independent2d, NoiseKind::Stbn]
    }

    fn rendering(&self, config: &SceneConfig) -> Rendering {
        threshold(config.size, THRESHOLDS[TIME_THRESHOLD])
    }

    fn extras(&self, run: &Run<'_>, _: &[NoiseReport]) -> Result<Extras, SceneError> {
        extras(run)
    }

    fn summary(&self, report: &SceneReport) -> Vec<String> {
        let Some(p) = report.section::<PointsetsReport>() else {
            return Vec::new();
        };
        let f = |v: &Option<f64>| v.map_or("-".into(), |v| format!("{v:.3}"));
        let mut lines = vec![format!(
            "point sets of slice 0 at t = {:?} against Lloyd-relaxed sets: nearest-neighbour mean / min (÷ spacing) | XY LF | Z LF over {} frames | covered after 1/t frames:",
            p.thresholds, p.time_frames
        )];
        for e in &p.sets {
            let per_t: Vec<String> = (0..e.points.len())
                .map(|i| {
                    format!(
                        "{:.3} / {:.3} | {} | {} | {}",
                        e.nn_mean[i],
                        e.nn_min[i],
                        f(&e.xy_low_frequency[i]),
                        f(&e.z_low_frequency[i]),
                        f(&e.covered[i])
                    )
                })
                .collect();
            lines.push(format!("  {}: {}", e.name, per_t.join(" ;  ")));
        }
        lines
    }
}

/// One point set family: a noise thresholded, or the relaxed sets.
#[derive(Debug, Clone, Serialize)]
pub struct PointsetEntry {
    /// The noise, or `lloyd`.
    pub name: String,
    /// Points in the set, per threshold.
    pub points: Vec<usize>,
    /// XY low-frequency ratio of the set's image per threshold (1 = white; lower is bluer).
    pub xy_low_frequency: Vec<Option<f64>>,
    /// Mean nearest-neighbour distance ÷ the mean spacing √(W·H/N), per threshold (toroidal;
    /// a hexagonal packing gives 1.07).
    pub nn_mean: Vec<f64>,
    /// Smallest nearest-neighbour distance ÷ the mean spacing, per threshold.
    pub nn_min: Vec<f64>,
    /// Z low-frequency ratio over the first `time_frames` frames, per threshold (the relaxed
    /// sets: one new set per frame, at 1/16 only).
    pub z_low_frequency: Vec<Option<f64>>,
    /// Fraction of pixels in a point set of the first 1/t frames (as many as there are), per
    /// threshold: 1 when the frames take turns, 1 − (1 − t)^(1/t) ≈ 0.64 for independent sets.
    pub covered: Vec<Option<f64>>,
}

/// The pointsets scene's own results.
#[derive(Debug, Clone, Serialize)]
pub struct PointsetsReport {
    /// Thresholds t.
    pub thresholds: Vec<f64>,
    /// Frames of the time-axis comparison.
    pub time_frames: usize,
    /// Per noise, then the relaxed sets.
    pub sets: Vec<PointsetEntry>,
}

fn extras(run: &Run<'_>) -> Result<Extras, SceneError> {
    let config = run.config;
    let (w, h) = config.size;
    let mut sets = Vec::new();
    let mut rows = Vec::new();
    let mut images: Vec<Vec<ScalarMask>> = Vec::new();
    for s in run.sources {
        let (tw, th) = s.tile();
        let frames = NOISE_FRAMES.min(s.period().unwrap_or(config.depth)).max(2);
        let vol = s.volume(config.first_frame, frames);
        let mut entry = empty_entry(s.name());
        let mut row = Vec::new();
        for &t in &THRESHOLDS {
            let bits = binary(&vol, t);
            let first = ScalarMask::new(&[tw, th], bits.values()[..tw * th].to_vec())?;
            measure_set(&mut entry, &first);
            let z = TIME_FRAMES.min(frames);
            let window = ScalarMask::new(&[tw, th, z], bits.values()[..tw * th * z].to_vec())?;
            entry.z_low_frequency.push(z_low_frequency_ratio(&window));
            entry.covered.push(Some(covered(&bits, t)));
            row.push(first);
        }
        sets.push(entry);
        images.push(row);
    }
    let relaxed = relaxed_sets(config, (w, h))?;
    let mut entry = empty_entry("lloyd");
    for (stack, &t) in relaxed.iter().zip(&THRESHOLDS) {
        measure_set(&mut entry, &stack[0]);
        if stack.len() > 1 {
            let values = stack.iter().flat_map(|m| m.values().iter().copied());
            let vol = ScalarMask::new(&[w, h, stack.len()], values.collect())?;
            entry.z_low_frequency.push(z_low_frequency_ratio(&vol));
            entry.covered.push(Some(covered(&vol, t)));
        } else {
            entry.z_low_frequency.push(None);
            entry.covered.push(None);
        }
    }
    sets.push(entry);
    images.push(relaxed.into_iter().map(|mut s| s.swap_remove(0)).collect());
    let mut series = Vec::new();
    for (entry, row) in sets.iter().zip(&images) {
        let mut tiles = Vec::new();
        for (i, set) in row.iter().enumerate() {
            let [sw, sh] = [set.dims()[0], set.dims()[1]];
            let spectrum = plane_spectrum(set, [0, 1])?;
            tiles.push((sw, sh, to_rgb(set)));
            tiles.push((sw, sh, gray_to_rgb(&spectrum.image_u8())));
            if i == TIME_THRESHOLD {
                let p = spectrum.radial();
                series.push((entry.name.clone(), p.x, p.y));
            }
        }
        rows.push(hstack(&tiles, 4));
    }
    let (pw, ph, rgb) = vstack(&rows, 8);
    let chart = Chart {
        name: "pointset_spectra".into(),
        title: format!(
            "Radial power of the point sets at t = 1/{:.0} (white = 1)",
            1.0 / THRESHOLDS[TIME_THRESHOLD]
        ),
        x_label: "cycles per pixel".into(),
        y_label: "power".into(),
        log_x: false,
        log_y: true,
        series,
    };
    Ok(Extras::new(
        PointsetsReport {
            thresholds: THRESHOLDS.to_vec(),
            time_frames: TIME_FRAMES,
            sets,
        },
        vec![chart],
        vec![Picture {
            name: "pointsets".into(),
            width: pw,
            height: ph,
            rgb,
        }],
    ))
}

fn empty_entry(name: &str) -> PointsetEntry {
    PointsetEntry {
        name: name.into(),
        points: Vec::new(),
        xy_low_frequency: Vec::new(),
        nn_mean: Vec::new(),
        nn_min: Vec::new(),
        z_low_frequency: Vec::new(),
        covered: Vec::new(),
    }
}

/// Fraction of pixels set in any of the first 1/t slices of `bits` (as many as it has).
fn covered(bits: &ScalarMask, t: f64) -> f64 {
    let d = bits.dims();
    let cells = d[0] * d[1];
    let n = ((1.0 / t).round() as usize).clamp(1, d[2]);
    let v = bits.values();
    let hit = (0..cells)
        .filter(|&p| (0..n).any(|k| v[k * cells + p] > 0.5))
        .count();
    hit as f64 / cells as f64
}

/// Adds one set's count, spectrum ratio and nearest-neighbour distances to `entry`.
fn measure_set(entry: &mut PointsetEntry, set: &ScalarMask) {
    let [w, h] = [set.dims()[0], set.dims()[1]];
    let pts: Vec<[f64; 2]> = set
        .values()
        .iter()
        .enumerate()
        .filter(|(_, v)| **v > 0.5)
        .map(|(i, _)| [(i % w) as f64 + 0.5, (i / w) as f64 + 0.5])
        .collect();
    let (mean, min) = nearest_neighbours(&pts, (w, h));
    entry.points.push(pts.len());
    entry.xy_low_frequency.push(xy_low_frequency_ratio(set));
    entry.nn_mean.push(mean);
    entry.nn_min.push(min);
}

/// Per threshold, Lloyd-relaxed sets with as many points as the threshold keeps, drawn as
/// images: one set, or `TIME_FRAMES` independent ones at the time-axis threshold.
fn relaxed_sets(
    config: &SceneConfig,
    (w, h): (usize, usize),
) -> Result<Vec<Vec<ScalarMask>>, SceneError> {
    let jobs: Vec<(usize, usize)> = (0..THRESHOLDS.len())
        .flat_map(|i| {
            let frames = if i == TIME_THRESHOLD { TIME_FRAMES } else { 1 };
            (0..frames).map(move |f| (i, f))
        })
        .collect();
    let images = jobs
        .par_iter()
        .map(|&(i, f)| {
            let n = ((THRESHOLDS[i] * (w * h) as f64).round() as usize).max(1);
            let mut rng = SplitMix64::new(config.seed, 0x110D_0000 + ((i as u64) << 16) + f as u64);
            let pts = lloyd(n, (w, h), &mut rng);
            let mut img = vec![0f32; w * h];
            for p in pts {
                img[(p[1] as usize).min(h - 1) * w + (p[0] as usize).min(w - 1)] = 1.0;
            }
            Ok(ScalarMask::new(&[w, h], img)?)
        })
        .collect::<Result<Vec<_>, SceneError>>()?;
    let mut out: Vec<Vec<ScalarMask>> = vec![Vec::new(); THRESHOLDS.len()];
    for ((i, _), img) in jobs.into_iter().zip(images) {
        out[i].push(img);
    }
    Ok(out)
}

/// `n` points relaxed by Lloyd's algorithm on the `w`×`h` torus: each point moves to the
/// centroid of its discrete Voronoi cell, `LLOYD_ITERATIONS` times.
pub fn lloyd(n: usize, (w, h): (usize, usize), rng: &mut SplitMix64) -> Vec<[f64; 2]> {
    let size = [w as f64, h as f64];
    let mut pts: Vec<[f64; 2]> = (0..n)
        .map(|_| [rng.next_f64() * size[0], rng.next_f64() * size[1]])
        .collect();
    let s = LLOYD_SUPERSAMPLE;
    for _ in 0..LLOYD_ITERATIONS {
        let grid = Buckets::new(&pts, size);
        let mut sum = vec![[0f64; 2]; n];
        let mut count = vec![0u32; n];
        for sy in 0..h * s {
            for sx in 0..w * s {
                let q = [
                    (sx as f64 + 0.5) / s as f64,
                    (sy as f64 + 0.5) / s as f64,
                ];
                let (i, _) = grid.nearest(&pts, q, None);
                let d = delta(q, pts[i], size);
                sum[i][0] += d[0];
                sum[i][1] += d[1];
                count[i] += 1;
            }
        }
        for ((p, s), &c) in pts.iter_mut().zip(&sum).zip(&count) {
            if c > 0 {
                for a in 0..2 {
                    p[a] = (p[a] + s[a] / f64::from(c)).rem_euclid(size[a]);
                }
            }
        }
    }
    pts
}

/// Mean and smallest toroidal nearest-neighbour distance ÷ the mean spacing (0, 0 for fewer
/// than two points).
pub fn nearest_neighbours(pts: &[[f64; 2]], (w, h): (usize, usize)) -> (f64, f64) {
    if pts.len() < 2 {
        return (0.0, 0.0);
    }
    let size = [w as f64, h as f64];
    let grid = Buckets::new(pts, size);
    let spacing = (size[0] * size[1] / pts.len() as f64).sqrt();
    let d: Vec<f64> = (0..pts.len())
        .map(|i| grid.nearest(pts, pts[i], Some(i)).1.sqrt() / spacing)
        .collect();
    (
        d.iter().sum::<f64>() / d.len() as f64,
        d.iter().copied().fold(f64::INFINITY, f64::min),
    )
}

/// The shortest toroidal offset from `b` to `a`.
fn delta(a: [f64; 2], b: [f64; 2], size: [f64; 2]) -> [f64; 2] {
    [0, 1].map(|i| {
        let d = a[i] - b[i];
        d - size[i] * (d / size[i]).round()
    })
}

/// Points bucketed in a grid of cells about one mean spacing wide, for nearest searches.
struct Buckets {
    cells: [usize; 2],
    cell: [f64; 2],
    size: [f64; 2],
    start: Vec<u32>,
    items: Vec<u32>,
}

impl Buckets {
    fn new(pts: &[[f64; 2]], size: [f64; 2]) -> Self {
        let spacing = (size[0] * size[1] / pts.len().max(1) as f64).sqrt();
        let cells = [0, 1].map(|a| ((size[a] / spacing).floor() as usize).clamp(1, 4096));
        let cell = [0, 1].map(|a| size[a] / cells[a] as f64);
        let index = |p: &[f64; 2]| {
            let c = [0, 1].map(|a| ((p[a] / cell[a]) as usize).min(cells[a] - 1));
            c[1] * cells[0] + c[0]
        };
        let mut start = vec![0u32; cells[0] * cells[1] + 1];
        for p in pts {
            start[index(p) + 1] += 1;
        }
        for i in 1..start.len() {
            start[i] += start[i - 1];
        }
        let mut fill = start.clone();
        let mut items = vec![0u32; pts.len()];
        for (i, p) in pts.iter().enumerate() {
            let c = index(p);
            items[fill[c] as usize] = i as u32;
            fill[c] += 1;
        }
        Self {
            cells,
            cell,
            size,
            start,
            items,
        }
    }

    /// The point nearest `q` (other than `skip`) and its squared toroidal distance, searching
    /// rings of cells outward until no farther ring can hold a nearer point.
    fn nearest(&self, pts: &[[f64; 2]], q: [f64; 2], skip: Option<usize>) -> (usize, f64) {
        let [cw, ch] = self.cells;
        let home = [0, 1].map(|a| ((q[a] / self.cell[a]) as usize).min(self.cells[a] - 1));
        let (mut best, mut best_d) = (0usize, f64::INFINITY);
        let max_ring = cw.max(ch) / 2 + 1;
        let min_cell = self.cell[0].min(self.cell[1]);
        for r in 0..=max_ring as isize {
            for dy in -r..=r {
                for dx in -r..=r {
                    if dx.abs() != r && dy.abs() != r {
                        continue;
                    }
                    let cx = (home[0] as isize + dx).rem_euclid(cw as isize) as usize;
                    let cy = (home[1] as isize + dy).rem_euclid(ch as isize) as usize;
                    let c = cy * cw + cx;
                    for &i in &self.items[self.start[c] as usize..self.start[c + 1] as usize] {
                        let i = i as usize;
                        if Some(i) == skip {
                            continue;
                        }
                        let d = delta(q, pts[i], self.size);
                        let d2 = d[0] * d[0] + d[1] * d[1];
                        if d2 < best_d {
                            (best, best_d) = (i, d2);
                        }
                    }
                }
            }
            // Cells of ring r + 1 and beyond lie at least r cells away.
            let reach = r as f64 * min_cell;
            if best_d <= reach * reach {
                break;
            }
        }
        (best, best_d)
    }
}
