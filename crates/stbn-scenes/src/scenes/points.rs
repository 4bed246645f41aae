//! Spatiotemporal point sets (supplement §4.4): masks thresholded at t keep a fraction t of
//! pixels, blue over space and time (fig. 14), and sparse sampling with an importance map
//! covers new pixels each frame (fig. 16). The rendered image is the point set at t = 1/8,
//! whose MC mean is each pixel's sampling rate.

use ndarray::{Array3, ArrayView3, ArrayViewMut3, Axis, Zip};
use serde::Serialize;
use stbn_analysis::{ScalarMask, plane_spectrum, xy_low_frequency_ratio, z_low_frequency_ratio};
use stbn_core::sampling::sparse_sampling;

use crate::image::{gray_to_rgb, hstack, vstack};
use crate::render::{Run, plane};
use crate::scene::ONE_SCALAR;
use crate::{
    Chart, Extras, NoiseKind, NoiseReport, Picture, Reads, Renderer, Rendering, Scene,
    SceneError, SceneReport,
};

/// Densities of fig. 14.
pub const THRESHOLDS: [f64; 3] = [1.0 / 8.0, 1.0 / 16.0, 1.0 / 32.0];
/// Frames after which fig. 16 shows the pixels sampled.
pub const SPARSE_SHOWN_AFTER: usize = 5;

/// Thresholded point sets and sparse sampling (§4.4 figs 14, 16).
pub struct Points;

impl Scene for Points {
    fn name(&self) -> &'static str {
        "points"
    }

    fn aliases(&self) -> &'static [&'static str] {
        &["sparse"]
    }

    fn description(&self) -> &'static str {
        "thresholded masks t = 1/8, 1/16, 1/32 as point sets (XY, YZ spectra) and sparse sampling (§4.4 figs 14, 16)"
    }

    fn reads(&self) -> &'static [Reads] {
        &[ONE_SCALAR, Reads::Volume]
    }

    fn default_noises(&self) -> Vec<NoiseKind> {
        NoiseKind::BASIC.to_vec()
    }

    fn rendering(&self, config: &crate::SceneConfig) -> Rendering {
        threshold(config.size, THRESHOLDS[0])
    }

    fn extras(&self, run: &Run<'_>, _: &[NoiseReport]) -> Result<Extras, SceneError> {
        extras(run)
    }

    fn summary(&self, report: &SceneReport) -> Vec<String> {
        report
            .section::<PointsReport>()
            .map(PointsReport::summary)
            .unwrap_or_default()
    }
}

/// Point-set spectra of one noise.
#[derive(Debug, Clone, Serialize)]
pub struct PointSets {
    /// The noise.
    pub name: String,
    /// XY low-frequency ratio of `[mask < t]` per threshold (1 = white).
    pub xy_low_frequency: Vec<Option<f64>>,
    /// Z low-frequency ratio of `[mask < t]` per threshold.
    pub z_low_frequency: Vec<Option<f64>>,
}

/// Sparse sampling of one noise.
#[derive(Debug, Clone, Serialize)]
pub struct Sparse {
    /// The noise.
    pub name: String,
    /// Fraction of pixels sampled at least once after 1, 2, … frames.
    pub coverage: Vec<f64>,
    /// Pixels sampled in each frame.
    pub per_frame: Vec<u64>,
}

/// The points scene's own results.
#[derive(Debug, Clone, Serialize)]
pub struct PointsReport {
    /// Thresholds t of the point sets.
    pub thresholds: Vec<f64>,
    /// Spectra of the point sets, per noise.
    pub point_sets: Vec<PointSets>,
    /// Mean of the importance map.
    pub importance_mean: f64,
    /// Sparse sampling, per noise.
    pub sparse: Vec<Sparse>,
}

impl PointsReport {
    /// The point sets' ratios and the sparse coverage, a line per noise.
    pub fn summary(&self) -> Vec<String> {
        let mut lines = vec![format!(
            "point sets [mask < t], t = {:?}: XY / Z low-frequency ratios; sparse coverage after 1, 5, K frames:",
            self.thresholds
        )];
        for (ps, sp) in self
            .point_sets
            .iter()
            .zip(self.sparse.iter().map(Some).chain(std::iter::repeat(None)))
        {
            let f = |v: &Option<f64>| v.map_or("-".into(), |v| format!("{v:.4}"));
            let lf: Vec<String> = ps
                .xy_low_frequency
                .iter()
                .zip(&ps.z_low_frequency)
                .map(|(a, b)| format!("{} / {}", f(a), f(b)))
                .collect();
            let cov = sp.map_or(String::new(), |s| {
                let at = |k: usize| {
                    s.coverage
                        .get(k.min(s.coverage.len()) - 1)
                        .copied()
                        .unwrap_or(0.0)
                };
                format!(
                    " | coverage {:.3} {:.3} {:.3}",
                    at(1),
                    at(5),
                    at(s.coverage.len())
                )
            });
            lines.push(format!("  {}: {}{cov}", ps.name, lf.join(", ")));
        }
        lines
    }
}

/// Renders `[value < t]`.
struct Threshold {
    t: f32,
}

/// The point set `[value < t]` at `w`×`h`: its MC mean converges to `t` everywhere.
pub(crate) fn threshold((w, h): (usize, usize), t: f64) -> Rendering {
    Rendering::new(
        Array3::from_elem((1, h, w), t as f32),
        Threshold { t: t as f32 },
    )
}

impl Renderer for Threshold {
    fn render(&self, values: ArrayView3<f32>, mut out: ArrayViewMut3<f32>) {
        let t = self.t;
        Zip::from(out.index_axis_mut(Axis(0), 0))
            .and(&plane(&values, 0))
            .for_each(|o, &v| *o = f32::from(u8::from(v < t)));
    }
}

/// The radial importance map of fig. 16: 0.3 at the centre down to 0.02 at the corners.
pub fn radial_importance(w: usize, h: usize) -> Vec<f32> {
    let (cx, cy) = ((w as f32 - 1.0) / 2.0, (h as f32 - 1.0) / 2.0);
    let rmax = cx.hypot(cy).max(1.0);
    (0..w * h)
        .map(|i| {
            let r = ((i % w) as f32 - cx).hypot((i / w) as f32 - cy) / rmax;
            0.02 + 0.28 * (1.0 - r)
        })
        .collect()
}

/// `[mask < t]` as 0/1 values.
pub(crate) fn binary(mask: &ScalarMask, t: f64) -> ScalarMask {
    let v = mask
        .values()
        .iter()
        .map(|&v| f32::from(u8::from((v as f64) < t)))
        .collect();
    ScalarMask::new(mask.dims(), v).expect("same shape")
}

/// Points black on white.
pub(crate) fn to_rgb(bits: &ScalarMask) -> Vec<u8> {
    gray_to_rgb(
        &bits
            .values()
            .iter()
            .map(|&v| if v > 0.5 { 0 } else { 255 })
            .collect::<Vec<u8>>(),
    )
}

fn extras(run: &Run<'_>) -> Result<Extras, SceneError> {
    let (sources, config, frames) = (run.sources, run.config, run.frames);
    let (w, h) = config.size;
    let importance = config
        .importance
        .clone()
        .unwrap_or_else(|| radial_importance(w, h));
    let mut point_sets = Vec::new();
    let mut sparse = Vec::new();
    let mut rows = Vec::new();
    let mut sampled = Vec::new();
    for s in sources {
        let (tw, th) = s.tile();
        let depth = s.period().unwrap_or(config.depth);
        let vol = s.volume(config.first_frame, depth);
        let mut xy = Vec::new();
        let mut z = Vec::new();
        let mut tiles = Vec::new();
        for &t in &THRESHOLDS {
            let b = binary(&vol, t);
            xy.push(xy_low_frequency_ratio(&b));
            z.push(z_low_frequency_ratio(&b));
            let first = ScalarMask::new(&[tw, th], b.values()[..tw * th].to_vec())?;
            tiles.push((tw, th, to_rgb(&first)));
            let sxy = plane_spectrum(&b, [0, 1])?;
            tiles.push((tw, th, gray_to_rgb(&sxy.image_u8())));
            // The YZ section at x = 0: y across, z down.
            let yz: Vec<f32> = (0..depth)
                .flat_map(|zz| (0..th).map(move |y| (zz, y)))
                .map(|(zz, y)| b.values()[(zz * th + y) * tw])
                .collect();
            tiles.push((th, depth, to_rgb(&ScalarMask::new(&[th, depth], yz)?)));
            let syz = plane_spectrum(&b, [1, 2])?;
            tiles.push((th, depth, gray_to_rgb(&syz.image_u8())));
        }
        rows.push(hstack(&tiles, 4));
        point_sets.push(PointSets {
            name: s.name().into(),
            xy_low_frequency: xy,
            z_low_frequency: z,
        });
        // Sparse sampling needs the image-sized tile; sources made here always have it.
        if (tw, th) == (w, h) {
            let frames_vol = s.volume(config.first_frame, frames);
            let c = sparse_sampling(&frames_vol, &importance, frames)?;
            let shown = SPARSE_SHOWN_AFTER.min(frames);
            let hit: Vec<f32> = (0..w * h)
                .map(|p| {
                    let any =
                        (0..shown).any(|k| importance[p] > frames_vol.values()[k * w * h + p]);
                    f32::from(u8::from(any))
                })
                .collect();
            sampled.push((w, h, to_rgb(&ScalarMask::new(&[w, h], hit)?)));
            sparse.push(Sparse {
                name: s.name().into(),
                coverage: c.coverage,
                per_frame: c.per_frame,
            });
        }
    }
    let (pw, ph, prgb) = vstack(&rows, 8);
    let (sw, sh, srgb) = hstack(&sampled, 4);
    let importance_mean =
        importance.iter().map(|&v| v as f64).sum::<f64>() / importance.len() as f64;
    let x: Vec<f64> = (1..=frames).map(|k| k as f64).collect();
    let chart = Chart {
        name: "sparse_coverage".into(),
        title: format!("Sparse sampling: pixels covered (importance mean {importance_mean:.3})"),
        x_label: "frames".into(),
        y_label: "fraction of pixels sampled at least once".into(),
        log_x: true,
        log_y: false,
        series: sparse
            .iter()
            .map(|s| (s.name.clone(), x.clone(), s.coverage.clone()))
            .collect(),
    };
    let mut pictures = vec![Picture {
        name: "point_sets".into(),
        width: pw,
        height: ph,
        rgb: prgb,
    }];
    if !sampled.is_empty() {
        pictures.push(Picture {
            name: format!("sparse_after_{SPARSE_SHOWN_AFTER}_frames"),
            width: sw,
            height: sh,
            rgb: srgb,
        });
    }
    Ok(Extras::new(
        PointsReport {
            thresholds: THRESHOLDS.to_vec(),
            point_sets,
            importance_mean,
            sparse,
        },
        if x.is_empty() {
            Vec::new()
        } else {
            vec![chart]
        },
        pictures,
    ))
}
