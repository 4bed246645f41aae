//! Error against run time of the swap optimizer (vec2, and hemisphere at 256×256×64): for
//! each time budget, the start it took and its time, the swaps done, the energy, and the
//! half-space and per-channel quality scores, run over 64 frames.
//! `cargo bench --manifest-path bench/Cargo.toml --bench swap [64x64x16|128x128x64|hemisphere|seeds]`
//! (`seeds`: vec2 64×64×16 within 1 s for seeds 0 to 4, against NVIDIA's four scores).
//! Writes the plot to docs/swap-quality-vs-time.png (not with `STBN_BENCH_NO_PLOT` set).

use std::time::Duration;

use stbn_analysis::plot::{self, LinePlot, Series};
use stbn_analysis::{
    TemporalParams, fast_temporal_metric, halfspace_temporal_metric, xy_low_frequency_ratio,
    z_low_frequency_ratio,
};
use stbn_core::Silent;
use stbn_core::swap::{SampleSpace, SwapOptimizerBuilder};

/// One row group: a shape, a sample space, λ (None: the space's default), the budgets.
struct Case {
    dims: [usize; 3],
    space: SampleSpace,
    lambda: Option<f64>,
    budgets: &'static [f64],
}

/// The four scores: half-space FAST, then each scalar measure's worst channel (vecN, whose
/// channels are used alone; NaN for unit vectors).
fn scores(mask: &stbn_core::VectorMask, space: &SampleSpace) -> (f64, f64, f64, f64) {
    let p = TemporalParams::default();
    let unit = space.is_unit();
    let hs = halfspace_temporal_metric(mask, unit, &p).unwrap().score();
    if unit {
        return (hs, f64::NAN, f64::NAN, f64::NAN);
    }
    let (mut cf, mut xy, mut z) = (0f64, 0f64, 0f64);
    for c in 0..space.dim() {
        let ch = mask.channel(c).quantized_u8();
        cf = cf.max(fast_temporal_metric(&ch, &p).unwrap().score());
        xy = xy.max(xy_low_frequency_ratio(&ch).unwrap_or(f64::NAN));
        z = z.max(z_low_frequency_ratio(&ch).unwrap_or(f64::NAN));
    }
    (hs, cf, xy, z)
}

/// NVIDIA's vec2 64×64×16 result: half-space 0.0103, per channel 0.0099, XY 0.059, Z 0.20.
fn nvidia_met(hs: f64, cf: f64, xy: f64, z: f64) -> bool {
    hs <= 0.0103 && cf <= 0.0099 && xy <= 0.059 && z <= 0.20
}

/// vec2 64×64×16 at λ 0.08 within 1 s, seeds 0 to 4: whether every seed meets NVIDIA's four.
fn seeds() {
    println!();
    println!("vec2 64x64x16, channel weight 0.08, budget 1 s, by seed:");
    println!(
        "| seed | start | run s | swaps | half-space FAST | worst channel FAST | worst channel XY LF | worst channel Z LF | NVIDIA's four met |"
    );
    println!("|---|---|---|---|---|---|---|---|---|");
    let space = SampleSpace::Uniform(2);
    let mut all = true;
    let mut worst = 0f64;
    for seed in 0..5 {
        let t = std::time::Instant::now();
        let out = SwapOptimizerBuilder::new(&[64, 64, 16], space.clone())
            .seed(seed)
            .channel_weight(0.08)
            .time_budget(Duration::from_secs(1))
            .build()
            .unwrap()
            .optimize(&mut Silent)
            .unwrap();
        let run = t.elapsed().as_secs_f64();
        let (hs, cf, xy, z) = scores(&out.mask, &space);
        let met = nvidia_met(hs, cf, xy, z);
        all &= met;
        worst = worst.max(hs);
        println!(
            "| {seed} | {} | {run:.3} | {} | {hs:.5} | {cf:.5} | {xy:.4} | {z:.4} | {} |",
            out.startup.init.map_or("resumed", |i| i.name()),
            out.trace.last().unwrap().proposed,
            if met { "yes" } else { "no" }
        );
    }
    println!(
        "seeds 0-4 within 1 s: worst half-space {worst:.5} (target <= 0.0103); NVIDIA's four on every seed: {}",
        if all { "met" } else { "NOT met" }
    );
}

fn main() {
    let filter: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| !a.starts_with('-'))
        .collect();
    let small: &[f64] = &[0.3, 1.0, 2.0, 3.0, 10.0];
    let large: &[f64] = &[0.25, 0.5, 1.0, 2.0, 4.0, 10.0];
    let vec2 = SampleSpace::Uniform(2);
    let cases = [
        Case {
            dims: [64, 64, 16],
            space: vec2.clone(),
            lambda: Some(0.0),
            budgets: small,
        },
        Case {
            dims: [64, 64, 16],
            space: vec2.clone(),
            lambda: Some(0.08),
            budgets: small,
        },
        Case {
            dims: [128, 128, 64],
            space: vec2.clone(),
            lambda: Some(0.0),
            budgets: large,
        },
        Case {
            dims: [128, 128, 64],
            space: vec2.clone(),
            lambda: Some(0.08),
            budgets: large,
        },
        Case {
            dims: [256, 256, 64],
            space: SampleSpace::Hemisphere,
            lambda: None,
            budgets: large,
        },
    ];
    let size = |c: &Case| format!("{}x{}x{}", c.dims[0], c.dims[1], c.dims[2]);
    let chosen: Vec<&Case> = cases
        .iter()
        .filter(|c| {
            filter.is_empty()
                || filter
                    .iter()
                    .any(|f| size(c).contains(f.as_str()) || c.space.name() == *f)
        })
        .collect();
    let mut series = Vec::new();
    println!("{}", stbn_bench::machine());
    if !chosen.is_empty() {
        println!(
            "| size | space | channel weight | budget s | start | start-up s (values + energies) | swaps | accepted | energy | half-space FAST | worst channel FAST | worst channel XY LF | worst channel Z LF | NVIDIA's four met |"
        );
        println!("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|");
    }
    for case in chosen {
        let dims = case.dims;
        let size = size(case);
        let name = case.space.name();
        let mut pts = Vec::new();
        let mut lambda = 0.0;
        for &b in case.budgets {
            let mut builder = SwapOptimizerBuilder::new(&dims, case.space.clone())
                .seed(0)
                .time_budget(Duration::from_secs_f64(b));
            if let Some(l) = case.lambda {
                builder = builder.channel_weight(l);
            }
            let opt = builder.build().unwrap();
            lambda = opt.channel_weight();
            let out = opt.optimize(&mut Silent).unwrap();
            let last = out.trace.last().unwrap();
            let unit = case.space.is_unit();
            let (hs, cf, xy, z) = scores(&out.mask, &case.space);
            let channels = if unit {
                "— | — | —".to_string()
            } else {
                format!("{cf:.5} | {xy:.4} | {z:.4}")
            };
            let met = !unit && nvidia_met(hs, cf, xy, z);
            let s = out.startup;
            println!(
                "| {size} | {name} | {lambda} | {b} | {} | {:.3} ({:.3} + {:.3}) | {} | {} | {:.5e} | {hs:.5} | {channels} | {} |",
                s.init.map_or("resumed", |i| i.name()),
                (s.values + s.energies).as_secs_f64(),
                s.values.as_secs_f64(),
                s.energies.as_secs_f64(),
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
            format!("{name} {size}, channel weight {lambda}"),
            &x,
            &y,
        ));
    }
    if filter.is_empty() || filter.iter().any(|f| f == "seeds") {
        seeds();
    }
    // bench/compare.py runs two versions: neither writes the plot.
    if !series.is_empty() && std::env::var_os("STBN_BENCH_NO_PLOT").is_none() {
        let img = plot::lines(&LinePlot {
            title: "swap optimizer: half-space temporal metric against run time".into(),
            x_label: "seconds (start-up included)".into(),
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
