//! A vector mask shown as vectors: the channel the scalar views analyse, a direction image
//! of the current plane (hue = angle of the first two components, brightness = length), and
//! the half-space scores (FAST's way of judging vector noise), computed off the UI thread.

use std::sync::Arc;

use crossbeam_channel::{Receiver, bounded};
use stbn_analysis::{TemporalParams, halfspace_low_frequency_ratios, halfspace_temporal_metric};
use stbn_core::VectorMask;

use crate::budget::Wake;

/// Half-space scores of a vector mask.
#[derive(Debug, Clone, PartialEq)]
pub struct HalfSpaceScores {
    /// FAST's temporal metric over half-space indicators (lower is better).
    pub temporal: f64,
    /// XY and Z low-frequency ratios of the indicators (1 = white noise).
    pub xy: Option<f64>,
    /// See `xy`.
    pub z: Option<f64>,
}

/// The vector mask open as A, the channel shown, and its scores.
pub struct Vectors {
    /// The mask.
    pub mask: Arc<VectorMask>,
    /// The channel the scalar views show.
    pub channel: usize,
    scores: Option<Result<HalfSpaceScores, String>>,
    pending: Option<Receiver<Result<HalfSpaceScores, String>>>,
}

impl Vectors {
    /// Starts computing the scores of `mask` on the analysis pool.
    pub fn new(mask: VectorMask, wake: &Wake) -> Self {
        let mask = Arc::new(mask);
        let (tx, rx) = bounded(1);
        let (m, wake) = (mask.clone(), wake.clone());
        crate::priority::analyses().spawn(move || {
            let _ = tx.send(scores(&m));
            wake.now();
        });
        Self {
            mask,
            channel: 0,
            scores: None,
            pending: Some(rx),
        }
    }

    /// Takes the scores once computed; never blocks.
    pub fn poll(&mut self) {
        if let Some(r) = self.pending.as_ref().and_then(|rx| rx.try_recv().ok()) {
            self.scores = Some(r);
            self.pending = None;
        }
    }

    /// The scores, once computed.
    pub fn scores(&self) -> Option<&Result<HalfSpaceScores, String>> {
        self.scores.as_ref()
    }
}

/// Unit vectors (every cell of length 1 ± 1e-3) take half-spaces through the origin.
fn scores(mask: &VectorMask) -> Result<HalfSpaceScores, String> {
    let unit = (0..mask.values().len() / mask.channels()).all(|i| {
        let l: f32 = mask.cell(i).iter().map(|v| v * v).sum();
        (l.sqrt() - 1.0).abs() < 1e-3
    });
    let temporal = halfspace_temporal_metric(mask, unit, &TemporalParams::default())
        .map_err(|e| e.to_string())?
        .score();
    let (xy, z) = halfspace_low_frequency_ratios(mask, unit, 64, 0);
    Ok(HalfSpaceScores { temporal, xy, z })
}

/// RGBA pixels of the plane `(w, h, cells)`: hue from the angle of components 0 and 1,
/// brightness from the length (of all components, over √channels).
pub fn direction_pixels(mask: &VectorMask, cells: &[usize]) -> Vec<u8> {
    let c = mask.channels();
    let mut out = Vec::with_capacity(cells.len() * 4);
    for &i in cells {
        let v = mask.cell(i);
        let (x, y) = (v[0], v.get(1).copied().unwrap_or(0.0));
        let len = (v.iter().map(|a| a * a).sum::<f32>() / c as f32)
            .sqrt()
            .min(1.0);
        let hue = (y.atan2(x) / std::f32::consts::TAU).rem_euclid(1.0);
        let [r, g, b] = hsv(hue, 1.0, 0.25 + 0.75 * len);
        out.extend_from_slice(&[r, g, b, 255]);
    }
    out
}

fn hsv(h: f32, s: f32, v: f32) -> [u8; 3] {
    let rgb = eframe::egui::ecolor::Hsva::new(h, s, v, 1.0).to_srgb();
    [rgb[0], rgb[1], rgb[2]]
}
