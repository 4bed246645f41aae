//! Golden ratio against STBN over time (supplement §3.5 fig. 9, fig. 4): the golden sequence
//! damages some frames' spectra (strobing), and a modulo restart shows as an EMA error spike.
//! The spectra are of the noise itself; the error curves are transparency at α 0.9.

use stbn_analysis::{ScalarMask, plane_spectrum, xy_low_frequency_ratios};

use crate::extras::{StrobeNoise, StrobeReport};
use crate::image::{gray_to_rgb, hstack, vstack};
use crate::{Chart, NoiseReport, Picture, SceneConfig, SceneError, Source};

/// The frames fig. 9 shows.
pub const SHOWN_FRAMES: [usize; 5] = [0, 13, 14, 21, 22];
/// Frames before a seam whose mean EMA error is the reference, and frames after it searched
/// for the peak.
pub const SEAM_WINDOW: usize = 8;

pub(crate) fn extras(
    sources: &[Source],
    reports: &[NoiseReport],
    config: &SceneConfig,
    frames: usize,
) -> Result<(StrobeReport, Vec<Chart>, Vec<Picture>), SceneError> {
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
    Ok((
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
