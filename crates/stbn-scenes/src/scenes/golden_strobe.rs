//! Golden ratio against STBN over time (supplement §3.5 fig. 9, fig. 4): the golden sequence
//! damages some frames' spectra (strobing), and a modulo restart shows as an EMA error spike.
//! The spectra are of the noise itself; the error curves are transparency at α 0.9.

use serde::Serialize;
use stbn_analysis::{ScalarMask, plane_spectrum, xy_low_frequency_ratios};

use super::transparency::coverage;
use crate::image::{gray_to_rgb, hstack, vstack};
use crate::render::Run;
use crate::scene::ONE_SCALAR;
use crate::{
    Chart, Extras, NoiseKind, NoiseReport, Opacity, Picture, Reads, Rendering, Scene, SceneError,
    SceneReport,
};

/// The frames fig. 9 shows.
pub const SHOWN_FRAMES: [usize; 5] = [0, 13, 14, 21, 22];
/// Frames before a seam whose mean EMA error is the reference, and frames after it searched
/// for the peak.
pub const SEAM_WINDOW: usize = 8;

/// Golden-ratio animation against STBN over time (§3.5 fig. 9, fig. 4's restart).
pub struct GoldenStrobe;

impl Scene for GoldenStrobe {
    fn name(&self) -> &'static str {
        "golden-strobe"
    }

    fn description(&self) -> &'static str {
        "per-frame XY spectra and low-frequency ratios of golden-ratio noise vs STBN, and the EMA spike of a restart (§3.5 fig. 9, fig. 4)"
    }

    fn reads(&self) -> &'static [Reads] {
        &[ONE_SCALAR, Reads::Volume]
    }

    fn default_noises(&self) -> Vec<NoiseKind> {
        vec![NoiseKind::Golden, NoiseKind::GoldenMod(None), NoiseKind::Stbn]
    }

    fn default_frames(&self) -> usize {
        128
    }

    fn rendering(&self, config: &crate::SceneConfig) -> Rendering {
        coverage(config.size, Opacity::Constant(0.9))
    }

    fn extras(&self, run: &Run<'_>, noises: &[NoiseReport]) -> Result<Extras, SceneError> {
        extras(run, noises)
    }

    fn summary(&self, report: &SceneReport) -> Vec<String> {
        report
            .section::<StrobeReport>()
            .map(StrobeReport::summary)
            .unwrap_or_default()
    }
}

/// One noise's behaviour over time.
#[derive(Debug, Clone, Serialize)]
pub struct StrobeNoise {
    /// The noise.
    pub name: String,
    /// XY low-frequency ratio of every frame (1 = white; lower is bluer).
    pub xy_low_frequency: Vec<f64>,
    /// The ratio at the shown frames.
    pub at_shown_frames: Vec<f64>,
    /// Smallest ratio over the frames.
    pub min: f64,
    /// Largest ratio.
    pub max: f64,
    /// Mean ratio.
    pub mean: f64,
    /// Frame count after which the noise repeats (its loop or restart; the mask depth for
    /// noises that never repeat).
    pub seam: usize,
    /// Peak blurred EMA error in the 2·8 frames after the seam ÷ the mean over the 8 frames
    /// before it (`None` when the run is too short): a restart shows as a spike above 1.
    pub ema_spike: Option<f64>,
}

/// The golden-strobe scene's own results.
#[derive(Debug, Clone, Serialize)]
pub struct StrobeReport {
    /// Frames shown in the figure.
    pub shown_frames: Vec<usize>,
    /// Per noise.
    pub noises: Vec<StrobeNoise>,
}

impl StrobeReport {
    /// The ratios at the shown frames, their range, and the EMA spike, a line per noise.
    pub fn summary(&self) -> Vec<String> {
        let mut lines = vec![format!(
            "XY low-frequency ratio at frames {:?} | min / mean / max over all frames | EMA spike after the noise repeats:",
            self.shown_frames
        )];
        for n in &self.noises {
            let at: Vec<String> = n
                .at_shown_frames
                .iter()
                .map(|v| format!("{v:.4}"))
                .collect();
            let spike = n
                .ema_spike
                .map_or("run too short".into(), |s| format!("×{s:.3}"));
            lines.push(format!(
                "  {}: {} | {:.4} / {:.4} / {:.4} | {spike} after frame {}",
                n.name,
                at.join(" "),
                n.min,
                n.mean,
                n.max,
                n.seam
            ));
        }
        lines
    }
}

fn extras(run: &Run<'_>, reports: &[NoiseReport]) -> Result<Extras, SceneError> {
    let (sources, config, frames) = (run.sources, run.config, run.frames);
    let mut out = Vec::new();
    let mut rows = Vec::new();
    for (s, r) in sources.iter().zip(reports) {
        let vol = s.volume(config.first_frame, frames);
        let (tw, th) = s.tile();
        let ratios: Vec<f64> = xy_low_frequency_ratios(&vol)
            .unwrap_or_default()
            .into_iter()
            .map(|v| if v.is_finite() { v } else { 0.0 })
            .collect();
        let at: Vec<f64> = SHOWN_FRAMES
            .iter()
            .map(|&f| ratios.get(f).copied().unwrap_or(f64::NAN))
            .collect();
        let n = ratios.len().max(1) as f64;
        let e = &r.ema.rmse_blurred;
        let seam = s.restart_period().unwrap_or(config.depth as u64) as usize;
        let ema_spike = (seam >= SEAM_WINDOW && e.len() > seam).then(|| {
            let before = e[seam - SEAM_WINDOW..seam].iter().sum::<f64>() / SEAM_WINDOW as f64;
            let after = &e[seam..e.len().min(seam + 2 * SEAM_WINDOW)];
            after.iter().copied().fold(0.0, f64::max) / before
        });
        // Fig. 9's row: the XZ DFT, then the DFTs of the shown frames.
        let xz = plane_spectrum(&vol, [0, 2])?;
        let mut tiles = vec![(tw, frames, gray_to_rgb(&xz.image_u8()))];
        for &f in SHOWN_FRAMES.iter().filter(|&&f| f < frames) {
            let slice = ScalarMask::new(
                &[tw, th],
                vol.values()[f * tw * th..(f + 1) * tw * th].to_vec(),
            )?;
            tiles.push((
                tw,
                th,
                gray_to_rgb(&plane_spectrum(&slice, [0, 1])?.image_u8()),
            ));
        }
        rows.push(hstack(&tiles, 4));
        out.push(StrobeNoise {
            name: s.name().into(),
            min: ratios.iter().copied().fold(f64::INFINITY, f64::min),
            max: ratios.iter().copied().fold(0.0, f64::max),
            mean: ratios.iter().sum::<f64>() / n,
            xy_low_frequency: ratios,
            at_shown_frames: at,
            seam,
            ema_spike,
        });
    }
    let (width, height, rgb) = vstack(&rows, 8);
    let chart = Chart {
        name: "xy_low_frequency_per_frame".into(),
        title: "XY low-frequency ratio of each frame (lower is bluer)".into(),
        x_label: "frame".into(),
        y_label: "XY low-frequency ratio".into(),
        log_x: false,
        log_y: true,
        series: out
            .iter()
            .map(|n| {
                let x = (0..n.xy_low_frequency.len()).map(|f| f as f64).collect();
                (n.name.clone(), x, n.xy_low_frequency.clone())
            })
            .collect(),
    };
    Ok(Extras::new(
        StrobeReport {
            shown_frames: SHOWN_FRAMES.to_vec(),
            noises: out,
        },
        vec![chart],
        vec![Picture {
            name: "dft_over_time".into(),
            width,
            height,
            rgb,
        }],
    ))
}
