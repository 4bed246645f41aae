//! What `stbn experiment` prints and writes.

use std::path::Path;

use stbn_analysis::plot::{self, LinePlot, Series};
use stbn_scenes::{Chart, Curve, NoiseKind, NoiseReport, Picture, SCENES, SceneReport, find_scene};

use crate::error::{CliError, output};

pub fn print_list() {
    outln!("| scene | reads | default noises | what it shows |");
    outln!("|---|---|---|---|");
    for s in SCENES {
        let reads: Vec<String> = s.reads().iter().map(ToString::to_string).collect();
        outln!(
            "| {} | {} | {} | {} |",
            s.name(),
            reads.join("; "),
            s.default_noises()
                .iter()
                .map(|n| match n {
                    NoiseKind::Hemisphere(None) => "hemisphere (one per --bake-times)".into(),
                    n => n.name(),
                })
                .collect::<Vec<_>>()
                .join(","),
            s.description()
        );
    }
}

fn cell(c: &Curve, k: usize) -> String {
    let (raw, blurred) = c.at(k);
    format!("{} / {}", num(raw), num(blurred))
}

/// Four decimals, or three significant digits below 0.001 (volume's errors are ~1e-4).
fn num(v: f64) -> String {
    if v != 0.0 && v.abs() < 0.001 {
        format!("{v:.2e}")
    } else {
        format!("{v:.4}")
    }
}

pub fn print_table(r: &SceneReport) {
    let c = r.columns;
    let denoise = r.noises.iter().any(|n| n.denoised.is_some());
    outln!(
        "\n{}: {}x{}, {} frames, EMA α {}, blur σ {} — RMSE raw / blurred",
        r.scene,
        r.size[0],
        r.size[1],
        r.frames,
        r.ema_alpha,
        r.blur_sigma
    );
    let mut head = format!(
        "| noise | mask s | render ms/frame | frame 1 | MC {} | MC {} | MC {} | EMA {} |",
        c.mc_short, c.mc_long, c.ema, c.ema
    );
    let mut rule = String::from("|---|---|---|---|---|---|---|---|");
    if denoise {
        head += &format!(" denoised {} |", c.ema);
        rule += "---|";
    }
    outln!("{head}");
    outln!("{rule}");
    for n in &r.noises {
        let mut row = format!(
            "| {} | {:.2} | {:.2} | {} | {} | {} | {} | {} |",
            n.name,
            n.mask_seconds,
            n.render_ms_per_frame,
            cell(&n.frame, 1),
            cell(&n.mc, c.mc_short),
            cell(&n.mc, c.mc_long),
            cell(&n.mc, c.ema),
            cell(&n.ema, c.ema)
        );
        if let Some(d) = &n.denoised {
            row += &format!(" {} |", cell(d, c.ema));
        }
        outln!("{row}");
    }
    if let Ok(scene) = find_scene(&r.scene) {
        for line in scene.summary(r) {
            outln!("{line}");
        }
    }
}

fn png(path: &Path, p: &Picture) -> Result<(), CliError> {
    stbn_io::write_rgb_png(path, p.width, p.height, &p.rgb).map_err(output)
}

fn draw(path: &Path, img: &plot::Rgb) -> Result<(), CliError> {
    stbn_io::write_rgb_png(path, img.width as usize, img.height as usize, &img.data).map_err(output)
}

fn failed(e: impl std::fmt::Display) -> CliError {
    CliError::Failed(e.to_string())
}

fn curve_series(noises: &[NoiseReport], pick: impl Fn(&NoiseReport) -> &Curve) -> Vec<Series> {
    noises
        .iter()
        .map(|n| {
            let y = &pick(n).rmse_blurred;
            let x: Vec<f64> = (1..=y.len()).map(|k| k as f64).collect();
            Series::new(n.name.clone(), &x, y)
        })
        .collect()
}

fn chart_plot(c: &Chart) -> LinePlot {
    LinePlot {
        title: c.title.clone(),
        x_label: c.x_label.clone(),
        y_label: c.y_label.clone(),
        log_x: c.log_x,
        log_y: c.log_y,
        series: c
            .series
            .iter()
            .map(|(l, x, y)| Series::new(l.clone(), x, y))
            .collect(),
    }
}

/// report.json, a strip per noise, the truth, the RMSE-against-frames plot (MC and EMA
/// panels), the error spectra, and the scene's own figures.
pub fn write_report(r: &SceneReport, dir: &Path) -> Result<(), CliError> {
    std::fs::create_dir_all(dir).map_err(|e| {
        failed(format!(
            "cannot create output folder {}: {e}",
            dir.display()
        ))
    })?;
    let text = serde_json::to_string_pretty(r).map_err(failed)?;
    stbn_io::write_bytes_atomic(&dir.join("report.json"), text.as_bytes()).map_err(output)?;
    for n in &r.noises {
        png(&dir.join(format!("{}.png", n.strip.name)), &n.strip)?;
    }
    for p in &r.pictures {
        png(&dir.join(format!("{}.png", p.name)), p)?;
    }
    let panel = |what: &str, series| LinePlot {
        title: format!("{}: {what} (blurred RMSE)", r.scene),
        x_label: "frames".into(),
        y_label: "RMSE after blur".into(),
        log_x: true,
        log_y: true,
        series,
    };
    let mut panels = vec![
        panel("Monte Carlo", curve_series(&r.noises, |n| &n.mc)),
        panel(
            &format!("EMA α {}", r.ema_alpha),
            curve_series(&r.noises, |n| &n.ema),
        ),
    ];
    if r.noises.iter().all(|n| n.denoised.is_some()) {
        panels.push(panel(
            "after the denoiser",
            curve_series(&r.noises, |n| n.denoised.as_ref().expect("checked")),
        ));
    }
    let images = panels
        .iter()
        .map(plot::lines)
        .collect::<Result<Vec<_>, _>>()
        .map_err(failed)?;
    draw(&dir.join("rmse.png"), &plot::side_by_side(&images))?;
    let spectra = LinePlot {
        title: format!(
            "{}: power spectrum of one frame's error (white = 1)",
            r.scene
        ),
        x_label: "frequency (cycles per pixel)".into(),
        y_label: "normalized power".into(),
        log_x: false,
        log_y: true,
        series: r
            .noises
            .iter()
            .map(|n| {
                Series::new(
                    n.name.clone(),
                    &n.error_spectrum.frequency,
                    &n.error_spectrum.power,
                )
            })
            .collect(),
    };
    draw(
        &dir.join("error_spectra.png"),
        &plot::lines(&spectra).map_err(failed)?,
    )?;
    for c in &r.charts {
        draw(
            &dir.join(format!("{}.png", c.name)),
            &plot::lines(&chart_plot(c)).map_err(failed)?,
        )?;
    }
    Ok(())
}
