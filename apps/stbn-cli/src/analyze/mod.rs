//! `stbn analyze`: every requested analysis of one mask, as `report.json`, PNG figures and a
//! short summary. Parts not asked for are neither computed nor allocated.

mod report;

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};
use std::time::Instant;

use stbn_analysis::plot::{self, LinePlot, Rgb, Series};
use stbn_analysis::{
    ConvergenceParams, Histogram, PlaneSpectrum, ScalarMask, TemporalParams, axis_spectrum,
    fast_temporal_metric, is_permutation, plane_spectrum, powers_of_two, slices_mean,
    spectrum_profile, xy_low_frequency_ratios, z_low_frequency_ratio,
};
use stbn_core::axis_name;
use stbn_io::{LoadedMask, Samples};

use report::{
    Curve, CurvesPart, HistogramPart, MaskInfo, Report, ScoresPart, SpectrumPart, TemporalPart,
};

use crate::args::{AnalyzeArgs, Part};
use crate::error::{CliError, input, output};

/// Bars in the histogram figure.
const FIGURE_BINS: usize = 64;

/// Bytes an analyzed sample costs at most: the stored sample, its f32 value, an FFT buffer
/// (complex f32) and the convergence accumulators.
const ANALYZE_BYTES_PER_SAMPLE: u64 = 32;

pub fn run(args: &AnalyzeArgs) -> Result<(), CliError> {
    let parts: BTreeSet<Part> = if args.only.is_empty() {
        <Part as clap::ValueEnum>::value_variants()
            .iter()
            .copied()
            .collect()
    } else {
        args.only.iter().copied().collect()
    };
    let convergence = ConvergenceParams {
        frames: powers_of_two(args.frames),
        blur_sigma: args.blur_sigma,
        ..ConvergenceParams::default()
    };
    check_numbers(args)?;
    if args.out.is_file() {
        return Err(CliError::Usage(format!(
            "--out {} is a file; expected a folder",
            args.out.display()
        )));
    }
    crate::error::check_memory(&args.mask, ANALYZE_BYTES_PER_SAMPLE, args.read.memory_limit)?;
    let loaded = stbn_io::load(&args.mask, &args.read.load_options()).map_err(input)?;
    let mask = loaded.to_scalar();
    std::fs::create_dir_all(&args.out).map_err(|e| {
        CliError::Failed(format!(
            "cannot create output folder {}: {e}",
            args.out.display()
        ))
    })?;
    let mut a = Analysis {
        out: &args.out,
        mask: &mask,
        report: Report {
            mask: MaskInfo {
                path: args.mask.display().to_string(),
                dims: loaded.dims.clone(),
                sample_type: loaded.samples.type_name().into(),
            },
            ..Report::default()
        },
        xy: None,
    };
    outln!(
        "{}: {} {}",
        args.mask.display(),
        dims_string(&loaded.dims),
        loaded.samples.type_name()
    );
    for &part in &parts {
        let start = Instant::now();
        match part {
            Part::Scores => a.scores()?,
            Part::Spectrum => a.spectrum()?,
            Part::Autocorrelation => a.autocorrelation()?,
            Part::Histogram => a.histogram(&loaded)?,
            Part::Dft => a.dft()?,
            Part::Mc => a.convergence(&convergence, None)?,
            Part::Ema => a.convergence(&convergence, Some(args.ema_alpha))?,
            Part::Temporal => a.temporal()?,
        }
        a.report
            .seconds
            .insert(part.key().into(), start.elapsed().as_secs_f64());
    }
    let report = a.report;
    let figures = &report.figures;
    let text =
        serde_json::to_string_pretty(&report).map_err(|e| CliError::Failed(e.to_string()))?;
    stbn_io::write_bytes_atomic(&args.out.join("report.json"), text.as_bytes()).map_err(output)?;
    outln!(
        "wrote report.json and {} figure{} to {}",
        figures.len(),
        if figures.len() == 1 { "" } else { "s" },
        args.out.display()
    );
    Ok(())
}

fn check_numbers(args: &AnalyzeArgs) -> Result<(), CliError> {
    if args.frames == 0 {
        return Err(CliError::Usage(
            "--frames 0 is invalid; expected a frame count ≥ 1".into(),
        ));
    }
    if !(args.ema_alpha > 0.0 && args.ema_alpha <= 1.0) {
        return Err(CliError::Usage(format!(
            "--ema-alpha {} is invalid; expected a number in (0, 1]",
            args.ema_alpha
        )));
    }
    if !(args.blur_sigma.is_finite() && args.blur_sigma > 0.0) {
        return Err(CliError::Usage(format!(
            "--blur-sigma {} is invalid; expected a finite number > 0",
            args.blur_sigma
        )));
    }
    Ok(())
}

fn dims_string(dims: &[usize]) -> String {
    dims.iter()
        .map(|d| d.to_string())
        .collect::<Vec<_>>()
        .join("x")
}

fn analysis_err(e: stbn_analysis::AnalysisError) -> CliError {
    CliError::Failed(e.to_string())
}

/// State of one run: what has been computed, the report so far, the figures written.
struct Analysis<'a> {
    out: &'a Path,
    mask: &'a ScalarMask,
    report: Report,
    /// XY power spectrum, shared by the spectrum and autocorrelation parts.
    xy: Option<PlaneSpectrum>,
}

impl Analysis<'_> {
    fn figure(
        &mut self,
        name: &str,
        img: Result<Rgb, stbn_analysis::AnalysisError>,
    ) -> Result<(), CliError> {
        let img = img.map_err(analysis_err)?;
        let path: PathBuf = self.out.join(name);
        stbn_io::write_rgb_png(&path, img.width as usize, img.height as usize, &img.data)
            .map_err(output)?;
        self.report.figures.push(name.into());
        Ok(())
    }

    fn xy_spectrum(&mut self) -> Result<Option<&PlaneSpectrum>, CliError> {
        if self.xy.is_none() && self.mask.dims().len() >= 2 {
            self.xy = Some(plane_spectrum(self.mask, [0, 1]).map_err(analysis_err)?);
        }
        Ok(self.xy.as_ref())
    }

    fn scores(&mut self) -> Result<(), CliError> {
        let per_slice = xy_low_frequency_ratios(self.mask);
        let xy = per_slice.as_deref().and_then(slices_mean);
        let z = z_low_frequency_ratio(self.mask);
        outln!(
            "  XY low-frequency ratio {}   Z low-frequency ratio {}   (1 = white noise)",
            crate::quality::fmt(xy),
            crate::quality::fmt(z)
        );
        let finite: Vec<f64> = per_slice
            .iter()
            .flatten()
            .copied()
            .filter(|v| v.is_finite())
            .collect();
        if per_slice.as_ref().is_some_and(|r| r.len() > 1) && !finite.is_empty() {
            let (lo, hi) = finite
                .iter()
                .fold((f64::MAX, f64::MIN), |(a, b), &v| (a.min(v), b.max(v)));
            let skipped = per_slice.as_ref().map_or(0, |r| r.len() - finite.len());
            let note = if skipped > 0 {
                format!(" ({skipped} constant slices left out)")
            } else {
                String::new()
            };
            outln!("  XY low-frequency ratio per slice: {lo:.4} to {hi:.4}{note}");
        }
        self.report.scores = Some(ScoresPart {
            xy_low_frequency_ratio: xy,
            xy_low_frequency_ratio_per_slice: per_slice,
            z_low_frequency_ratio: z,
        });
        Ok(())
    }

    fn spectrum(&mut self) -> Result<(), CliError> {
        let mut part = SpectrumPart {
            xy_radial: None,
            axes: BTreeMap::new(),
        };
        let mut series = Vec::new();
        if let Some(xy) = self.xy_spectrum()? {
            let r = xy.radial();
            let low = mean_where(&r, |f| f < 0.1);
            let high = mean_where(&r, |f| f > 0.35);
            outln!(
                "  XY radial power (white = 1): below 0.1 cycles/px {low:.4}, above 0.35 {high:.3}"
            );
            part.xy_radial = Some(Curve::new(&r, "frequency", "power"));
            series.push(Series::new("XY slices, radial", &r.x, &r.y));
        }
        let ndim = self.mask.dims().len();
        for axis in if ndim == 1 { 0..1 } else { 2..ndim } {
            let p = spectrum_profile(&axis_spectrum(self.mask, axis).map_err(analysis_err)?);
            let name = axis_name(axis).to_string();
            part.axes
                .insert(name.clone(), Curve::new(&p, "frequency", "power"));
            series.push(Series::new(format!("along {name}"), &p.x, &p.y));
        }
        self.report.spectrum = Some(part);
        self.figure(
            "spectrum.png",
            plot::lines(&LinePlot {
                title: "Power spectrum (normalized: white noise = 1)".into(),
                x_label: "frequency (cycles per pixel or frame)".into(),
                y_label: "power".into(),
                series,
                ..LinePlot::default()
            }),
        )
    }

    fn autocorrelation(&mut self) -> Result<(), CliError> {
        let Some(xy) = self.xy_spectrum()? else {
            outln!("  autocorrelation: skipped (needs two axes)");
            return Ok(());
        };
        let a = xy.radial_autocorrelation();
        let at = |d: usize| a.y.get(d).copied().unwrap_or(f64::NAN);
        outln!(
            "  XY radial autocorrelation: r(1) {:.3}, r(2) {:.3}, r(3) {:.3}",
            at(1),
            at(2),
            at(3)
        );
        self.report.autocorrelation = Some(Curve::new(&a, "distance", "correlation"));
        self.figure(
            "autocorrelation.png",
            plot::lines(&LinePlot {
                title: "Radial autocorrelation of XY slices".into(),
                x_label: "distance (pixels)".into(),
                y_label: "correlation".into(),
                series: vec![Series::new("", &a.x[1..], &a.y[1..])],
                ..LinePlot::default()
            }),
        )
    }

    fn histogram(&mut self, loaded: &LoadedMask) -> Result<(), CliError> {
        let bins = match loaded.samples {
            Samples::U16(_) => 65536,
            _ => 256,
        };
        let h = Histogram::new(self.mask, bins).map_err(analysis_err)?;
        let permutation = match &loaded.samples {
            Samples::U32(v) => Some(is_permutation(v)),
            _ => None,
        };
        outln!(
            "  histogram ({bins} bins): volume flat {}, every slice flat {} (largest slice deviation {:.1} %){}",
            yes(h.volume_flat()),
            yes(h.slices_flat()),
            100.0 * h.slice_max_deviation(),
            permutation.map_or(String::new(), |p| format!(
                ", ranks a permutation {}",
                yes(p)
            ))
        );
        self.report.histogram = Some(HistogramPart {
            bins,
            volume: h.volume.clone(),
            volume_flat: h.volume_flat(),
            slices_flat: h.slices_flat(),
            volume_max_deviation: h.volume_max_deviation(),
            slice_max_deviation: h.slice_max_deviation(),
            permutation,
        });
        let group = bins / FIGURE_BINS;
        let bars: Vec<f64> = h
            .volume
            .chunks(group)
            .map(|c| c.iter().sum::<u64>() as f64)
            .collect();
        self.figure(
            "histogram.png",
            plot::bars(
                "Histogram of the volume",
                "value",
                "count",
                (0.0, 1.0),
                &bars,
            ),
        )
    }

    fn dft(&mut self) -> Result<(), CliError> {
        let n = self.mask.dims().len();
        let mut planes = vec![];
        if n >= 2 {
            planes.push([0, 1]);
        }
        if n >= 3 {
            planes.extend([[0, 2], [1, 2]]);
        }
        let mut files = BTreeMap::new();
        for axes in planes {
            let s = plane_spectrum(self.mask, axes).map_err(analysis_err)?;
            let name = format!("{}{}", axis_name(axes[0]), axis_name(axes[1]));
            let file = format!("dft_{name}.png");
            let [w, h] = s.size;
            let (img, zw, zh) = enlarge(&s.image_u8(), w, h);
            stbn_io::write_gray_png(&self.out.join(&file), zw, zh, &Samples::U8(img))
                .map_err(output)?;
            self.report.figures.push(file.clone());
            files.insert(name, file);
        }
        outln!("  DFT magnitude images (log, DC centred): {}", files.len());
        self.report.dft = Some(files);
        Ok(())
    }

    fn convergence(&mut self, p: &ConvergenceParams, ema: Option<f64>) -> Result<(), CliError> {
        let c = match ema {
            None => stbn_analysis::monte_carlo(self.mask, p),
            Some(alpha) => stbn_analysis::ema(self.mask, p, alpha),
        }
        .map_err(analysis_err)?;
        let (key, label) = match ema {
            None => ("mc", "Monte Carlo mean".to_string()),
            Some(a) => ("ema", format!("EMA (alpha {a})")),
        };
        let mean = c.mean_blurred();
        let show: Vec<String> = [1usize, 4, 16, 64]
            .iter()
            .filter_map(|&k| {
                let i = c.frames.iter().position(|&f| f == k)?;
                Some(format!("k {k}: {:.4}", mean[i]))
            })
            .collect();
        outln!(
            "  {label}, blurred RMSE (mean of 5 thresholds): {}",
            show.join(", ")
        );
        let part = Some(CurvesPart::new(&c, ema));
        match ema {
            None => self.report.mc = part,
            Some(_) => self.report.ema = part,
        }
        let k: Vec<f64> = c.frames.iter().map(|&k| k as f64).collect();
        let mid = c.thresholds.iter().position(|&t| t == 0.5);
        let mut series = vec![
            Series::new("raw, mean of thresholds", &k, &c.mean_raw()),
            Series::new("blurred, mean of thresholds", &k, &mean),
        ];
        if let Some(i) = mid {
            series.push(Series::new("blurred, threshold 0.5", &k, &c.blurred[i]));
        }
        self.figure(
            &format!("{key}_rmse.png"),
            plot::lines(&LinePlot {
                title: format!("{label}: RMSE of [mask < t] against t"),
                x_label: "frames".into(),
                y_label: "RMSE".into(),
                log_x: true,
                log_y: true,
                series,
            }),
        )
    }

    fn temporal(&mut self) -> Result<(), CliError> {
        let curve =
            fast_temporal_metric(self.mask, &TemporalParams::default()).map_err(analysis_err)?;
        outln!(
            "  FAST temporal metric (mean of last 32 of 64 frames): {:.5}",
            curve.score()
        );
        self.report.temporal = Some(TemporalPart {
            per_frame: curve.per_frame.clone(),
            last32_mean: curve.score(),
        });
        let f: Vec<f64> = (1..=curve.per_frame.len()).map(|k| k as f64).collect();
        self.figure(
            "temporal.png",
            plot::lines(&LinePlot {
                title: "FAST temporal metric (Gaussian 1.3435, EMA 0.1)".into(),
                x_label: "frame".into(),
                y_label: "RMS deviation".into(),
                log_y: true,
                series: vec![Series::new("", &f, &curve.per_frame)],
                ..LinePlot::default()
            }),
        )
    }
}

/// Nearest-neighbour enlargement by the integer factor that brings the longer side to at
/// most 512 pixels, so small spectra are visible.
fn enlarge(img: &[u8], w: usize, h: usize) -> (Vec<u8>, usize, usize) {
    let f = (512 / w.max(h)).max(1);
    let (zw, zh) = (w * f, h * f);
    let out = (0..zw * zh)
        .map(|i| img[(i / zw / f) * w + (i % zw) / f])
        .collect();
    (out, zw, zh)
}

fn yes(b: bool) -> &'static str {
    if b { "yes" } else { "no" }
}

fn mean_where(p: &stbn_analysis::Profile, keep: impl Fn(f64) -> bool) -> f64 {
    let v: Vec<f64> =
        p.x.iter()
            .zip(&p.y)
            .filter(|(x, _)| keep(**x))
            .map(|(_, y)| *y)
            .collect();
    v.iter().sum::<f64>() / v.len().max(1) as f64
}
