//! Error against run time of the vec2 swap optimizer: for each time budget, the
//! swaps done, the energy, and the half-space and per-channel quality scores, run over 64
//! frames. `cargo bench --manifest-path bench/Cargo.toml --bench swap [64x64x16|128x128x64]`
//! Writes the plot to docs/swap-quality-vs-time.png (not with `STBN_BENCH_NO_PLOT` set).

use std::time::Duration;

use stbn_analysis::plot::{self, LinePlot, Series};
use stbn_analysis::{
    TemporalParams, fast_temporal_metric, halfspace_temporal_metric, xy_low_frequency_ratio,
    z_low_frequency_ratio,
};
use stbn_core::Silent;
use stbn_core::swap::{SampleSpace, SwapOptimizerBuilder};

fn main() {
    let filter: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| !a.starts_with('-'))
        .collect();
    let budgets = [0.3, 1.0, 2.0, 3.0, 10.0];
    let mut series = Vec::new();
    println!(
        "| size | channel weight | budget s | swaps | accepted | energy | half-space FAST | worst channel FAST | worst channel XY LF | worst channel Z LF | NVIDIA's four met |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|---|");
    for dims in [[64usize, 64, 16], [128, 128, 64]] {
        let size = format!("{}x{}x{}", dims[0], dims[1], dims[2]);
        if !filter.is_empty() && !filter.iter().any(|f| size.contains(f.as_str())) {
            continue;
        }
        for lambda in [0.0, 0.08] {
            let mut pts = Vec::new();
            for &b in &budgets {
                let out = SwapOptimizerBuilder::new(&dims, SampleSpace::Uniform(2))
                    .seed(0)
                    .channel_weight(lambda)
                    .time_budget(Duration::from_secs_f64(b))
                    .build()
                    .unwrap()
                    .optimize(&mut Silent)
                    .unwrap();
                let last = out.trace.last().unwrap();
                let p = TemporalParams::default();
                let hs = halfspace_temporal_metric(&out.mask, false, &p)
                    .unwrap()
                    .score();
                // The worst of the two channels on each scalar measure.
                let (mut cf, mut xy, mut z) = (0f64, 0f64, 0f64);
                for c in 0..2 {
                    let ch = out.mask.channel(c).quantized_u8();
                    cf = cf.max(fast_temporal_metric(&ch, &p).unwrap().score());
                    xy = xy.max(xy_low_frequency_ratio(&ch).unwrap_or(f64::NAN));
                    z = z.max(z_low_frequency_ratio(&ch).unwrap_or(f64::NAN));
                }
                // NVIDIA's vec2 64x64x16 result: 0.0103, 0.0099, 0.059, 0.20.
                let met = hs <= 0.0103 && cf <= 0.0099 && xy <= 0.059 && z <= 0.20;
                println!(
                    "| {size} | {lambda} | {b} | {} | {} | {:.5e} | {hs:.5} | {cf:.5} | {xy:.4} | {z:.4} | {} |",
                    last.proposed,
                    last.accepted,
                    last.energy,
                    if met { "yes" } else { "no" }
                );
                pts.push((last.elapsed.as_secs_f64(), hs));
            }
            pts.sort_by(|a, b| a.0.total_cmp(&b.0));
            let (x, y): (Vec<f64>, Vec<f64>) = pts.into_iter().unzip();
            series.push(Series::new(
                format!("vec2 {size}, channel weight {lambda}"),
                &x,
                &y,
            ));
        }
    }
    // bench/compare.py runs two versions: neither writes the plot.
    if !series.is_empty() && std::env::var_os("STBN_BENCH_NO_PLOT").is_none() {
        let img = plot::lines(&LinePlot {
            title: "vec2 swap optimizer: half-space temporal metric against run time".into(),
            x_label: "seconds (initial STBN channels included)".into(),
            y_label: "half-space FAST metric (last 32 of 64 frames)".into(),
            log_x: true,
            log_y: false,
            series,
        })
        .unwrap();
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../docs/swap-quality-vs-time.png");
        stbn_io::write_rgb_png(&path, img.width as usize, img.height as usize, &img.data).unwrap();
        println!();
        println!("plot: {}", path.display());
    }
}
