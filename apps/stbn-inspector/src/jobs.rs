//! Analyses computed off the UI thread on the analysis pool ([`crate::priority`]), one per
//! open view, for the mask of a slot. A view reads [`Jobs::get`] and, while there is no
//! result, asks for it by returning an action; the app's [`Jobs::request`] starts it once;
//! results are polled without blocking.

use std::collections::HashMap;
use std::sync::Arc;

use crossbeam_channel::{Receiver, bounded};
use stbn_analysis::{
    ConvergenceParams, Histogram, Profile, ScalarMask, ema, monte_carlo, plane_spectrum,
    powers_of_two,
};
use stbn_core::baselines::BaselineKind;
use stbn_core::{BaselineBuilder, Silent};

use crate::budget::Wake;

/// What a view needs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum JobKind {
    /// Log DFT magnitude of the planes over two axes, averaged.
    Dft([usize; 2]),
    /// Radial power spectrum and autocorrelation of XY slices.
    Spectrum,
    /// Histogram of the volume and per slice.
    Histogram,
    /// MC and EMA RMSE against frames, for the mask and baselines of its shape.
    Convergence,
}

/// One curve of the convergence view.
pub struct NamedCurve {
    /// Mask name.
    pub name: String,
    /// Frame counts.
    pub frames: Vec<f64>,
    /// Mean blurred MC RMSE.
    pub mc: Vec<f64>,
    /// Mean blurred EMA RMSE.
    pub ema: Vec<f64>,
}

/// A finished analysis.
pub enum JobResult {
    /// Gray image, its size.
    Dft {
        /// Width and height.
        size: [usize; 2],
        /// 8-bit log magnitude, DC centred.
        pixels: Vec<u8>,
    },
    /// Spectrum and autocorrelation profiles.
    Spectrum {
        /// Radial power.
        radial: Profile,
        /// Radial autocorrelation.
        autocorrelation: Profile,
    },
    /// Counts.
    Histogram(Histogram),
    /// Curves for the mask and each baseline.
    Convergence(Vec<NamedCurve>),
    /// The analysis failed.
    Failed(String),
}

/// Jobs of the current mask.
#[derive(Default)]
pub struct Jobs {
    mask: Option<Arc<ScalarMask>>,
    pending: HashMap<JobKind, Receiver<JobResult>>,
    done: HashMap<JobKind, JobResult>,
}

impl Jobs {
    /// Forgets everything and works on `mask` from now on.
    pub fn set_mask(&mut self, mask: Option<Arc<ScalarMask>>) {
        self.mask = mask;
        self.pending.clear();
        self.done.clear();
    }

    /// The result of `kind`, if it is done.
    pub fn get(&self, kind: JobKind) -> Option<&JobResult> {
        self.done.get(&kind)
    }

    /// Starts `kind` unless it is done or running; `wake` wakes the UI when it ends.
    pub fn request(&mut self, kind: JobKind, wake: &Wake) {
        if self.done.contains_key(&kind) || self.pending.contains_key(&kind) {
            return;
        }
        let Some(mask) = self.mask.clone() else {
            return;
        };
        let (tx, rx) = bounded(1);
        let wake = wake.clone();
        crate::priority::analyses().spawn(move || {
            let _ = tx.send(compute(kind, &mask));
            wake.now();
        });
        self.pending.insert(kind, rx);
    }

    /// Moves finished results in; never blocks.
    pub fn poll(&mut self) {
        let finished: Vec<JobKind> = self
            .pending
            .iter()
            .filter_map(|(k, rx)| rx.try_recv().ok().map(|r| (*k, r)))
            .map(|(k, r)| {
                self.done.insert(k, r);
                k
            })
            .collect();
        for k in finished {
            self.pending.remove(&k);
        }
    }

    /// Jobs still running.
    pub fn running(&self) -> usize {
        self.pending.len()
    }
}

fn compute(kind: JobKind, mask: &ScalarMask) -> JobResult {
    let r = match kind {
        JobKind::Dft(axes) => plane_spectrum(mask, axes).map(|s| JobResult::Dft {
            size: s.size,
            pixels: s.image_u8(),
        }),
        JobKind::Spectrum => plane_spectrum(mask, [0, 1]).map(|s| JobResult::Spectrum {
            radial: s.radial(),
            autocorrelation: s.radial_autocorrelation(),
        }),
        JobKind::Histogram => Histogram::new(mask, 64).map(JobResult::Histogram),
        JobKind::Convergence => convergence(mask),
    };
    r.unwrap_or_else(|e| JobResult::Failed(e.to_string()))
}

fn convergence(mask: &ScalarMask) -> Result<JobResult, stbn_analysis::AnalysisError> {
    let params = ConvergenceParams {
        frames: powers_of_two(256),
        ..ConvergenceParams::default()
    };
    let mut masks = vec![("this mask".to_string(), mask.clone())];
    for kind in [
        BaselineKind::White,
        BaselineKind::Independent2d,
        BaselineKind::Golden,
    ] {
        let b = BaselineBuilder::new(mask.dims(), kind)
            .build()
            .and_then(|b| b.generate(&mut Silent));
        if let Ok(m) = b {
            masks.push((kind.name().to_string(), m.quantized_u8()));
        }
    }
    let mut out = Vec::new();
    for (name, m) in masks {
        let mc = monte_carlo(&m, &params)?;
        let e = ema(&m, &params, 0.1)?;
        out.push(NamedCurve {
            name,
            frames: mc.frames.iter().map(|&k| k as f64).collect(),
            mc: mc.mean_blurred(),
            ema: e.mean_blurred(),
        });
    }
    Ok(JobResult::Convergence(out))
}
