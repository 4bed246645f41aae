//! Figures rendered into RGB buffers (plotters' bitmap backend, a bundled DejaVu Sans), so
//! this crate does no file I/O: callers encode the pixels (stbn-io writes PNG).

use std::sync::Once;

use plotters::coord::ranged1d::{Ranged, ValueFormatter};
use plotters::prelude::*;

use crate::AnalysisError;

const FONT: &[u8] = crate::DEJAVU_SANS;
const FAMILY: &str = "sans-serif";

/// An 8-bit RGB image, rows top to bottom.
#[derive(Debug, Clone, PartialEq)]
pub struct Rgb {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// `width × height × 3` bytes.
    pub data: Vec<u8>,
}

/// One named curve.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Legend text.
    pub label: String,
    /// Points in drawing order.
    pub points: Vec<(f64, f64)>,
}

impl Series {
    /// A series from parallel x and y slices.
    pub fn new(label: impl Into<String>, x: &[f64], y: &[f64]) -> Self {
        Self {
            label: label.into(),
            points: x.iter().copied().zip(y.iter().copied()).collect(),
        }
    }
}

/// A line chart.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct LinePlot {
    /// Caption above the chart.
    pub title: String,
    /// X axis label.
    pub x_label: String,
    /// Y axis label.
    pub y_label: String,
    /// Logarithmic x axis (non-positive x are dropped).
    pub log_x: bool,
    /// Logarithmic y axis (non-positive y are dropped).
    pub log_y: bool,
    /// Curves.
    pub series: Vec<Series>,
}

/// Size of every figure.
pub const SIZE: (u32, u32) = (800, 500);

const COLOURS: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(255, 127, 14),
    RGBColor(148, 103, 189),
    RGBColor(90, 90, 90),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];

fn register_font() -> Result<(), AnalysisError> {
    static ONCE: Once = Once::new();
    let mut result = Ok(());
    ONCE.call_once(|| {
        result = plotters::style::register_font(FAMILY, FontStyle::Normal, FONT)
            .map_err(|_| AnalysisError::Plot("bundled font does not load".into()));
    });
    result
}

fn plot_err(e: impl std::fmt::Display) -> AnalysisError {
    AnalysisError::Plot(e.to_string())
}

/// Draws `plot`; an empty plot (no finite points) is an error.
pub fn lines(plot: &LinePlot) -> Result<Rgb, AnalysisError> {
    register_font()?;
    let keep = |&(x, y): &(f64, f64)| {
        x.is_finite() && y.is_finite() && (!plot.log_x || x > 0.0) && (!plot.log_y || y > 0.0)
    };
    let series: Vec<Series> = plot
        .series
        .iter()
        .map(|s| Series {
            label: s.label.clone(),
            points: s.points.iter().copied().filter(keep).collect(),
        })
        .collect();
    let all = series.iter().flat_map(|s| s.points.iter());
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for &(x, y) in all {
        (x0, x1, y0, y1) = (x0.min(x), x1.max(x), y0.min(y), y1.max(y));
    }
    if x0 > x1 {
        return Err(AnalysisError::Plot(format!(
            "“{}” has no points to draw",
            plot.title
        )));
    }
    // A log axis over less than a decade gets no ticks from plotters: draw it linear.
    let plot = &LinePlot {
        log_x: plot.log_x && x1 / x0 >= 10.0,
        log_y: plot.log_y && y1 / y0 >= 10.0,
        ..plot.clone()
    };
    let (x0, x1) = pad(x0, x1, plot.log_x);
    let (y0, y1) = pad(y0, y1, plot.log_y);
    let mut data = vec![255u8; (SIZE.0 * SIZE.1 * 3) as usize];
    {
        let root = BitMapBackend::with_buffer(&mut data, SIZE).into_drawing_area();
        root.fill(&WHITE).map_err(plot_err)?;
        match (plot.log_x, plot.log_y) {
            (false, false) => draw(&root, plot, &series, x0..x1, y0..y1),
            (true, false) => draw(&root, plot, &series, (x0..x1).log_scale(), y0..y1),
            (false, true) => draw(&root, plot, &series, x0..x1, (y0..y1).log_scale()),
            (true, true) => draw(
                &root,
                plot,
                &series,
                (x0..x1).log_scale(),
                (y0..y1).log_scale(),
            ),
        }?;
        root.present().map_err(plot_err)?;
    }
    Ok(Rgb {
        width: SIZE.0,
        height: SIZE.1,
        data,
    })
}

/// Widens a range a little, and a degenerate one enough to draw.
fn pad(lo: f64, hi: f64, log: bool) -> (f64, f64) {
    if log {
        let (lo, hi) = if hi / lo < 1.01 {
            (lo / 2.0, hi * 2.0)
        } else {
            (lo, hi)
        };
        (lo / 1.1, hi * 1.1)
    } else {
        let span = if hi > lo { hi - lo } else { lo.abs().max(1.0) };
        (lo - 0.05 * span, hi + 0.05 * span)
    }
}

fn draw<X, Y>(
    root: &DrawingArea<BitMapBackend<'_>, plotters::coord::Shift>,
    plot: &LinePlot,
    series: &[Series],
    x: impl plotters::coord::ranged1d::AsRangedCoord<CoordDescType = X, Value = f64>,
    y: impl plotters::coord::ranged1d::AsRangedCoord<CoordDescType = Y, Value = f64>,
) -> Result<(), AnalysisError>
where
    X: Ranged<ValueType = f64> + ValueFormatter<f64>,
    Y: Ranged<ValueType = f64> + ValueFormatter<f64>,
{
    let mut chart = ChartBuilder::on(root)
        .caption(&plot.title, (FAMILY, 22))
        .margin(12)
        .x_label_area_size(42)
        .y_label_area_size(70)
        .build_cartesian_2d(x, y)
        .map_err(plot_err)?;
    let (log_x, log_y) = (plot.log_x, plot.log_y);
    chart
        .configure_mesh()
        .x_desc(&plot.x_label)
        .y_desc(&plot.y_label)
        .x_label_formatter(&|v| tick(*v, log_x))
        .y_label_formatter(&|v| tick(*v, log_y))
        .label_style((FAMILY, 14))
        .axis_desc_style((FAMILY, 16))
        .draw()
        .map_err(plot_err)?;
    for (i, s) in series.iter().enumerate() {
        let colour = COLOURS[i % COLOURS.len()];
        chart
            .draw_series(LineSeries::new(
                s.points.iter().copied(),
                colour.stroke_width(2),
            ))
            .map_err(plot_err)?
            .label(&s.label)
            .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], colour.stroke_width(2)));
        // Few points (one per mask, say) get markers, so a single point still shows.
        if s.points.len() <= 12 {
            chart
                .draw_series(s.points.iter().map(|&p| Circle::new(p, 4, colour.filled())))
                .map_err(plot_err)?;
        }
    }
    if series.iter().any(|s| !s.label.is_empty()) {
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .label_font((FAMILY, 14))
            .draw()
            .map_err(plot_err)?;
    }
    Ok(())
}

/// Tick text: compact numbers; on log axes only 1, 2 and 5 times a power of ten, so the
/// dense minor ticks do not overprint.
fn tick(v: f64, log: bool) -> String {
    if log && v > 0.0 {
        let m = v / 10f64.powf(v.log10().floor());
        if ![1.0, 2.0, 5.0, 10.0]
            .iter()
            .any(|t| (m - t).abs() < 1e-6 * t)
        {
            return String::new();
        }
    }
    let a = v.abs();
    if a == 0.0 {
        "0".into()
    } else if (1e-3..1e5).contains(&a) {
        let s = format!("{v:.4}");
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        format!("{v:.0e}")
    }
}

/// Figures side by side, top-aligned on white (e.g. the MC and EMA panels of one plot).
pub fn side_by_side(images: &[Rgb]) -> Rgb {
    let width: u32 = images.iter().map(|i| i.width).sum();
    let height = images.iter().map(|i| i.height).max().unwrap_or(0);
    let mut data = vec![255u8; (width * height * 3) as usize];
    let mut x0 = 0usize;
    for img in images {
        let row = img.width as usize * 3;
        for y in 0..img.height as usize {
            let dst = (y * width as usize) * 3 + x0 * 3;
            data[dst..dst + row].copy_from_slice(&img.data[y * row..(y + 1) * row]);
        }
        x0 += img.width as usize;
    }
    Rgb {
        width,
        height,
        data,
    }
}

/// A bar chart of `values` over equal bins of [x0, x1).
pub fn bars(
    title: &str,
    x_label: &str,
    y_label: &str,
    (x0, x1): (f64, f64),
    values: &[f64],
) -> Result<Rgb, AnalysisError> {
    register_font()?;
    if values.is_empty() || x1.partial_cmp(&x0) != Some(std::cmp::Ordering::Greater) {
        return Err(AnalysisError::Plot(format!(
            "“{title}” has no bars to draw"
        )));
    }
    let top = values
        .iter()
        .copied()
        .fold(0.0, f64::max)
        .max(f64::MIN_POSITIVE)
        * 1.1;
    let mut data = vec![255u8; (SIZE.0 * SIZE.1 * 3) as usize];
    {
        let root = BitMapBackend::with_buffer(&mut data, SIZE).into_drawing_area();
        root.fill(&WHITE).map_err(plot_err)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, (FAMILY, 22))
            .margin(12)
            .x_label_area_size(42)
            .y_label_area_size(70)
            .build_cartesian_2d(x0..x1, 0.0..top)
            .map_err(plot_err)?;
        chart
            .configure_mesh()
            .x_desc(x_label)
            .y_desc(y_label)
            .y_label_formatter(&|v| format!("{v:.0}"))
            .label_style((FAMILY, 14))
            .axis_desc_style((FAMILY, 16))
            .draw()
            .map_err(plot_err)?;
        let step = (x1 - x0) / values.len() as f64;
        chart
            .draw_series(values.iter().enumerate().map(|(i, &v)| {
                let a = x0 + i as f64 * step;
                Rectangle::new([(a, 0.0), (a + step, v)], COLOURS[0].filled())
            }))
            .map_err(plot_err)?;
        root.present().map_err(plot_err)?;
    }
    Ok(Rgb {
        width: SIZE.0,
        height: SIZE.1,
        data,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn non_white(img: &Rgb) -> usize {
        img.data.chunks(3).filter(|p| p != &[255, 255, 255]).count()
    }

    #[test]
    fn line_and_bar_charts_draw_something() {
        let x: Vec<f64> = (1..=64).map(|k| k as f64).collect();
        let y: Vec<f64> = x.iter().map(|k| 0.1 / k.sqrt()).collect();
        for (log_x, log_y) in [(false, false), (true, true), (true, false), (false, true)] {
            let img = lines(&LinePlot {
                title: "RMSE".into(),
                x_label: "frames".into(),
                y_label: "error".into(),
                log_x,
                log_y,
                series: vec![Series::new("a", &x, &y), Series::new("b", &x, &x)],
            })
            .unwrap();
            assert_eq!(img.data.len(), (img.width * img.height * 3) as usize);
            assert!(non_white(&img) > 2000, "log {log_x} {log_y}");
        }
        let img = bars("h", "v", "n", (0.0, 1.0), &[1.0, 3.0, 2.0]).unwrap();
        assert!(non_white(&img) > 10_000);
        let two = side_by_side(&[img.clone(), img.clone()]);
        assert_eq!((two.width, two.height), (2 * img.width, img.height));
        assert_eq!(non_white(&two), 2 * non_white(&img));
    }

    #[test]
    fn ticks_are_compact_and_sparse_on_log_axes() {
        assert_eq!(tick(10.0, true), "10");
        assert_eq!(tick(20.0, true), "20");
        assert_eq!(tick(30.0, true), "");
        assert_eq!(tick(0.005, true), "0.005");
        assert_eq!(tick(0.25, false), "0.25");
        assert_eq!(tick(1e-6, false), "1e-6");
        assert_eq!(tick(0.0, false), "0");
    }

    #[test]
    fn nothing_to_draw_is_an_error_not_a_panic() {
        let p = LinePlot {
            log_y: true,
            series: vec![Series::new("zero", &[1.0, 2.0], &[0.0, f64::NAN])],
            ..LinePlot::default()
        };
        assert!(lines(&p).is_err());
        assert!(bars("h", "", "", (0.0, 1.0), &[]).is_err());
        // A single point still draws.
        let one = LinePlot {
            series: vec![Series::new("", &[3.0], &[3.0])],
            ..LinePlot::default()
        };
        assert!(lines(&one).is_ok());
    }
}
