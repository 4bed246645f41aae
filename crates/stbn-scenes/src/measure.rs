//! Error against frames: the single frame, the Monte Carlo mean and an EMA of a scene's
//! frames against its truth, as RMSE raw and after a toroidal Gaussian blur, with the
//! power spectrum of the single-frame error averaged over frames.

use ndarray::{Array3, ArrayView3};
use serde::Serialize;
use stbn_analysis::{GaussianBlur, PlaneSpectrum, ScalarMask, plane_spectrum};

use crate::{Image, SceneError, atrous3x3};

/// RMSE per frame count: index i is frame count i + 1.
#[derive(Debug, Clone, PartialEq, Default, Serialize)]
pub struct Curve {
    /// Root mean square error over pixels and channels.
    pub rmse: Vec<f64>,
    /// The same after blurring the error image (σ of the run).
    pub rmse_blurred: Vec<f64>,
}

impl Curve {
    /// (raw, blurred) at frame count `k` (1-based).
    pub fn at(&self, k: usize) -> (f64, f64) {
        (self.rmse[k - 1], self.rmse_blurred[k - 1])
    }
}

/// The frame counts of the supplement's columns for a run of `frames`: MC 4, MC 16 and the
/// EMA after every frame (each at most `frames`).
pub fn column_frames(frames: usize) -> Columns {
    Columns {
        mc_short: 4.min(frames),
        mc_long: 16.min(frames),
        ema: frames,
    }
}

/// Frame counts of the image columns (frame 1 is always the first).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct Columns {
    /// MC mean of this many frames (4).
    pub mc_short: usize,
    /// MC mean of this many frames (16).
    pub mc_long: usize,
    /// EMA after this many frames (all).
    pub ema: usize,
}

/// Least-squares slope of log y against log x over the points with both positive.
pub fn log_log_slope(x: &[f64], y: &[f64]) -> f64 {
    let pts: Vec<(f64, f64)> = x
        .iter()
        .zip(y)
        .filter(|(a, b)| **a > 0.0 && **b > 0.0)
        .map(|(a, b)| (a.ln(), b.ln()))
        .collect();
    let n = pts.len() as f64;
    let (mx, my) = pts
        .iter()
        .fold((0.0, 0.0), |(a, b), p| (a + p.0 / n, b + p.1 / n));
    let (sxy, sxx) = pts.iter().fold((0.0, 0.0), |(a, b), p| {
        (a + (p.0 - mx) * (p.1 - my), b + (p.0 - mx).powi(2))
    });
    sxy / sxx
}

/// Frames whose error spectra are averaged (the first ones; enough for a smooth estimate).
const SPECTRUM_FRAMES: usize = 64;

/// Accumulates a noise's frames and scores every estimate as it goes.
pub(crate) struct Measure<'a> {
    truth: ArrayView3<'a, f32>,
    blur: &'a GaussianBlur,
    alpha: f64,
    columns: Columns,
    k: usize,
    mc_sum: Array3<f64>,
    ema: Array3<f64>,
    /// What the denoiser makes of the truth: its converged output.
    denoised_truth: Option<Image>,
    tmp: Vec<f32>,
    err: Vec<f32>,
    blurred: Vec<f32>,
    spectrum: Option<PlaneSpectrum>,
    spectra: usize,
    pub frame: Curve,
    pub mc: Curve,
    pub ema_curve: Curve,
    pub denoised: Option<Curve>,
    /// Images of the columns: frame 1, MC short, MC long, EMA.
    pub snapshots: Vec<Image>,
}

impl<'a> Measure<'a> {
    pub fn new(
        truth: ArrayView3<'a, f32>,
        blur: &'a GaussianBlur,
        alpha: f64,
        denoise: bool,
        frames: usize,
    ) -> Self {
        let dim = truth.dim();
        Self {
            truth,
            blur,
            alpha,
            columns: column_frames(frames),
            k: 0,
            mc_sum: Array3::zeros(dim),
            ema: Array3::zeros(dim),
            denoised_truth: denoise.then(|| atrous3x3(truth)),
            tmp: Vec::new(),
            err: Vec::new(),
            blurred: Vec::new(),
            spectrum: None,
            spectra: 0,
            frame: Curve::default(),
            mc: Curve::default(),
            ema_curve: Curve::default(),
            denoised: denoise.then(Curve::default),
            snapshots: Vec::new(),
        }
    }

    /// Adds the next frame.
    pub fn push(&mut self, frame: ArrayView3<f32>) -> Result<(), SceneError> {
        self.k += 1;
        let k = self.k;
        if k == 1 {
            self.ema.zip_mut_with(&frame, |e, &f| *e = f as f64);
            self.snapshots.push(frame.to_owned());
        } else {
            let a = self.alpha;
            self.ema
                .zip_mut_with(&frame, |e, &f| *e += a * (f as f64 - *e));
        }
        self.mc_sum.zip_mut_with(&frame, |s, &f| *s += f as f64);
        let s = self.score(frame.iter().copied());
        push(&mut self.frame, s);
        if self.spectra < SPECTRUM_FRAMES {
            self.add_spectrum()?;
        }
        let inv = 1.0 / k as f64;
        let mc: Vec<f32> = self.mc_sum.iter().map(|&v| (v * inv) as f32).collect();
        let s = self.score(mc.iter().copied());
        push(&mut self.mc, s);
        let c = self.columns;
        for _ in 0..usize::from(k == c.mc_short) + usize::from(k == c.mc_long) {
            self.snapshots
                .push(Array3::from_shape_vec(self.truth.dim(), mc.clone()).expect("same shape"));
        }
        let ema = self.ema.mapv(|v| v as f32);
        let s = self.score(ema.iter().copied());
        push(&mut self.ema_curve, s);
        // Convergence of the denoised image to the denoiser's converged output (the filter's
        // own bias is not noise), i.e. the denoiser applied to the error.
        let shifted: Option<Vec<f32>> = self.denoised_truth.as_ref().map(|dt| {
            let d = atrous3x3(ema.view());
            d.iter()
                .zip(dt.iter())
                .zip(self.truth.iter())
                .map(|((d, dt), t)| d - dt + t)
                .collect()
        });
        if let Some(shifted) = shifted {
            let s = self.score(shifted.into_iter());
            push(self.denoised.as_mut().expect("denoise on"), s);
        }
        if k == self.columns.ema {
            self.snapshots.push(ema);
        }
        Ok(())
    }

    /// The single-frame error's spectrum averaged over the first frames.
    pub fn spectrum(&self) -> Option<PlaneSpectrum> {
        self.spectrum.as_ref().map(|s| PlaneSpectrum {
            axes: s.axes,
            size: s.size,
            power: s.power.iter().map(|p| p / self.spectra as f64).collect(),
        })
    }

    /// (raw, blurred) RMSE of `estimate` against the truth; leaves the error in `self.err`.
    fn score(&mut self, estimate: impl Iterator<Item = f32>) -> (f64, f64) {
        self.err.clear();
        self.err
            .extend(estimate.zip(self.truth.iter()).map(|(e, &t)| e - t));
        let (c, h, w) = self.truth.dim();
        let n = (c * h * w) as f64;
        let raw = (self.err.iter().map(|&e| (e as f64).powi(2)).sum::<f64>() / n).sqrt();
        self.blurred.resize(w * h, 0.0);
        let mut sum = 0f64;
        for ch in self.err.chunks(w * h) {
            self.blur.apply(ch, &mut self.blurred, w, h, &mut self.tmp);
            sum += self
                .blurred
                .iter()
                .map(|&e| (e as f64).powi(2))
                .sum::<f64>();
        }
        (raw, (sum / n).sqrt())
    }

    /// Adds the spectrum of the error left in `self.err` by the last frame's score.
    fn add_spectrum(&mut self) -> Result<(), SceneError> {
        let (c, h, w) = self.truth.dim();
        let mask = ScalarMask::new(&[w, h, c], self.err.clone())?;
        let s = plane_spectrum(&mask, [0, 1])?;
        match &mut self.spectrum {
            Some(acc) => acc
                .power
                .iter_mut()
                .zip(&s.power)
                .for_each(|(a, p)| *a += p),
            None => self.spectrum = Some(s),
        }
        self.spectra += 1;
        Ok(())
    }
}

fn push(c: &mut Curve, (raw, blurred): (f64, f64)) {
    c.rmse.push(raw);
    c.rmse_blurred.push(blurred);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mc_ema_and_blurred_errors_match_direct_formulas() {
        let truth = Array3::from_elem((1, 9, 9), 0.5f32);
        let blur = GaussianBlur::new(1.0);
        let mut m = Measure::new(truth.view(), &blur, 0.25, true, 3);
        let frames: Vec<Image> = (0..3)
            .map(|k| {
                Array3::from_shape_fn((1, 9, 9), |(_, y, x)| ((x + 2 * y + k) % 3) as f32 / 2.0)
            })
            .collect();
        for f in &frames {
            m.push(f.view()).unwrap();
        }
        // MC after 3 frames: each pixel sees 0, 0.5 and 1 once → exactly the truth.
        assert!(m.mc.rmse[2] < 1e-7);
        // EMA: e1 = f1, e2 = e1 + ¼(f2 − e1), …
        let mut e = frames[0].mapv(|v| v as f64);
        for f in &frames[1..] {
            e.zip_mut_with(f, |e, &v| *e += 0.25 * (v as f64 - *e));
        }
        let want = (e.iter().map(|v| (v - 0.5).powi(2)).sum::<f64>() / 81.0).sqrt();
        assert!((m.ema_curve.rmse[2] - want).abs() < 1e-6);
        // Frame 1: values 0, 0.5, 1 in equal thirds → RMSE √(1/6).
        assert!((m.frame.rmse[0] - (1.0f64 / 6.0).sqrt()).abs() < 1e-6);
        // A pattern of period 3 along the diagonal blurs to almost nothing.
        assert!(m.frame.rmse_blurred[0] < 0.2 * m.frame.rmse[0]);
        assert_eq!(m.snapshots.len(), 4);
        assert!(m.denoised.as_ref().unwrap().rmse[2] <= m.ema_curve.rmse[2]);
        let s = m.spectrum().unwrap();
        assert_eq!(s.size, [9, 9]);
        assert!(s.power.iter().all(|p| p.is_finite()));
    }

    #[test]
    fn slope_of_a_power_law() {
        let x: Vec<f64> = (1..=32).map(f64::from).collect();
        let y: Vec<f64> = x.iter().map(|k| 3.0 * k.powf(-0.5)).collect();
        assert!((log_log_slope(&x, &y) + 0.5).abs() < 1e-9);
    }
}
