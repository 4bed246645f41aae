//! Speed of every analysis of a 128×128×64 mask (target: all of them ≤ 3 s on the 2-core
//! machine): `cargo bench --manifest-path bench/Cargo.toml --bench analyze`.

use stbn_analysis::plot::{self, LinePlot, Series};
use stbn_analysis::{
    ConvergenceParams, Histogram, ScalarMask, TemporalParams, axis_spectrum, ema,
    fast_temporal_metric, monte_carlo, plane_spectrum, xy_low_frequency_ratio,
    z_low_frequency_ratio,
};
use stbn_bench::{CountingAlloc, measure};
use stbn_core::{Silent, VoidAndClusterBuilder};

#[global_allocator]
static ALLOC: CountingAlloc = CountingAlloc;

fn main() {
    println!("{}", stbn_bench::machine());
    let dims = [128, 128, 64];
    let ranks = VoidAndClusterBuilder::new(&dims)
        .build()
        .unwrap()
        .generate(&mut Silent)
        .unwrap();
    let mask = ScalarMask::from_u8(&dims, &ranks.to_u8());
    let runs = 5;
    let conv = ConvergenceParams::default();
    type Case<'a> = (&'a str, Box<dyn Fn() -> f64 + 'a>);
    let cases: Vec<Case> = vec![
        (
            "low-frequency ratios (XY, Z)",
            Box::new(|| {
                xy_low_frequency_ratio(&mask).unwrap() + z_low_frequency_ratio(&mask).unwrap()
            }),
        ),
        (
            "XY spectrum + radial + autocorrelation",
            Box::new(|| {
                let s = plane_spectrum(&mask, [0, 1]).unwrap();
                s.radial().y[1] + s.radial_autocorrelation().y[1]
            }),
        ),
        (
            "XZ + YZ spectra (DFT images)",
            Box::new(|| {
                let a = plane_spectrum(&mask, [0, 2]).unwrap().image_u8();
                let b = plane_spectrum(&mask, [1, 2]).unwrap().image_u8();
                (a[1] as usize + b[1] as usize) as f64
            }),
        ),
        (
            "z spectrum",
            Box::new(|| axis_spectrum(&mask, 2).unwrap()[1]),
        ),
        (
            "histograms (256 bins)",
            Box::new(|| Histogram::new(&mask, 256).unwrap().volume_max_deviation()),
        ),
        (
            "Monte Carlo, 5 thresholds, 11 frame counts to 1024",
            Box::new(|| monte_carlo(&mask, &conv).unwrap().mean_blurred()[0]),
        ),
        (
            "EMA 0.1, 5 thresholds, 11 frame counts to 1024",
            Box::new(|| ema(&mask, &conv, 0.1).unwrap().mean_blurred()[0]),
        ),
        (
            "FAST temporal metric (256 thresholds, 64 frames)",
            Box::new(|| {
                fast_temporal_metric(&mask, &TemporalParams::default())
                    .unwrap()
                    .score()
            }),
        ),
        (
            "one line plot (800×500)",
            Box::new(|| {
                let x: Vec<f64> = (1..=64).map(f64::from).collect();
                let img = plot::lines(&LinePlot {
                    log_y: true,
                    series: vec![Series::new("a", &x, &x)],
                    ..LinePlot::default()
                })
                .unwrap();
                img.data[0] as f64
            }),
        ),
    ];
    println!("128x128x64 2Dx1D mask (default settings, 8-bit), median of {runs} runs");
    println!();
    println!("| analysis | median s | peak MiB |");
    println!("|---|---|---|");
    let mut total = 0.0;
    for (name, f) in &cases {
        let (secs, peak, _) = measure(runs, f);
        total += secs;
        println!(
            "| {name} | {secs:.3} | {:.1} |",
            peak as f64 / (1 << 20) as f64
        );
    }
    println!("| **all of the above** | **{total:.3}** (target ≤ 3) | |");
}
