//! Filter-adapted masks at 128×128×64: time and quality of void and cluster with
//! each filter's self-correlation, against our eq. 1 STBN and NVIDIA's published mask
//! measured in the same run, and FAST's published product texture (0.00383, design notes §7);
//! then the product kernels in the layout they run in against the shape's own (the previous
//! version's), median of three:
//! `cargo bench --manifest-path bench/Cargo.toml --bench fast`.

use std::path::Path;
use std::time::Instant;

use stbn_analysis::{ScalarMask, scores};
use stbn_core::{Combine, Filter, FilterSpec, Layout, Silent, VoidAndClusterBuilder};

/// FAST's published 128×128×64 product texture (Gauss 1.3435 × EMA 0.1, β 0.1).
const FAST_PUBLISHED: f64 = 0.00383;

fn row(name: &str, secs: Option<f64>, mask: &ScalarMask) {
    let s = scores(mask);
    let t = s.temporal.unwrap();
    println!(
        "| {name} | {} | {t:.5} | {:.2} | {:.4} | {:.4} | {:.4} | {:.4} |",
        secs.map_or("-".into(), |s| format!("{s:.2}")),
        t / FAST_PUBLISHED,
        s.mc_k4.unwrap(),
        s.mc_k16.unwrap(),
        s.xy.unwrap(),
        s.z.unwrap(),
    );
}

fn main() {
    println!("{}", stbn_bench::machine());
    let dims = [128, 128, 64];
    println!(
        "128x128x64, seed 0, 8-bit values; FAST metric ratio against FAST's published 0.00383"
    );
    println!();
    println!(
        "| mask | s | FAST metric | ÷ FAST published | MC k4 blurred | MC k16 blurred | XY LF | Z LF |"
    );
    println!("|---|---|---|---|---|---|---|---|");
    let reference = std::env::var_os("STBN_REFERENCE_DIR")
        .map(|d| Path::new(&d).join("nvidia_stbn_128x128x64_strip.png"))
        .filter(|p| p.exists());
    if let Some(p) = reference {
        let m = stbn_io::load(&p, &stbn_io::LoadOptions::default()).unwrap();
        row("NVIDIA published STBN", None, &m.to_scalar());
    }
    let time = |b: VoidAndClusterBuilder| {
        let cfg = b.build().unwrap();
        let t = Instant::now();
        let r = cfg.generate(&mut Silent).unwrap();
        (
            t.elapsed().as_secs_f64(),
            ScalarMask::from_u8(&dims, &r.to_u8()),
        )
    };
    let (s, m) = time(VoidAndClusterBuilder::new(&dims));
    row("ours, eq. 1 STBN σ 1.9 (previous best)", Some(s), &m);
    let ema = Filter::Ema(0.1);
    let mut layouts = Vec::new();
    for (name, spec) in [
        ("fast product gauss:1.3435 × ema:0.1", FilterSpec::default()),
        (
            "fast separate:0.5 gauss:1.3435 + ema:0.1",
            FilterSpec {
                combine: Combine::Separate(0.5),
                ..FilterSpec::default()
            },
        ),
        (
            "fast product gauss:1.3435 × ema:0.1:0.1",
            FilterSpec {
                temporal: Filter::WeightedEma {
                    alpha: 0.1,
                    beta: 0.1,
                },
                ..FilterSpec::default()
            },
        ),
        (
            "fast product box:3 × ema:0.1",
            FilterSpec {
                spatial: Filter::Box(3),
                temporal: ema,
                combine: Combine::Product,
            },
        ),
        (
            "fast product binomial:2 × ema:0.1",
            FilterSpec {
                spatial: Filter::Binomial(2),
                temporal: ema,
                combine: Combine::Product,
            },
        ),
    ] {
        let (s, m) = time(VoidAndClusterBuilder::new(&dims).filter(spec));
        row(name, Some(s), &m);
        if spec.combine == Combine::Product {
            layouts.push((name, spec));
        }
    }
    println!();
    layout_table(&dims, &layouts);
}

/// Runs of each product kernel in the layout it picks and in the shape's own order (the
/// previous version's), alternated: median seconds, speed-up, and whether the ranks agree.
fn layout_table(dims: &[usize], specs: &[(&str, FilterSpec)]) {
    const RUNS: usize = 3;
    println!(
        "void and cluster, median of {RUNS} alternated runs; previous: the shape's own layout"
    );
    println!();
    println!("| mask | previous s | now s | speed-up | same ranks |");
    println!("|---|---|---|---|---|");
    for &(name, spec) in specs {
        let b = VoidAndClusterBuilder::new(dims).filter(spec);
        let mut times = [Vec::new(), Vec::new()];
        let mut ranks: [Vec<u32>; 2] = [Vec::new(), Vec::new()];
        for _ in 0..RUNS {
            for (k, layout) in [Layout::Shape, Layout::Auto].into_iter().enumerate() {
                let cfg = b.clone().layout(layout).build().unwrap();
                let t = Instant::now();
                let r = cfg.generate(&mut Silent).unwrap();
                times[k].push(t.elapsed().as_secs_f64());
                ranks[k] = r.as_slice().to_vec();
            }
        }
        let [before, now] = times.map(|mut t| {
            t.sort_by(f64::total_cmp);
            t[RUNS / 2]
        });
        println!(
            "| {name} | {before:.2} | {now:.2} | {:.2}× | {} |",
            before / now,
            if ranks[0] == ranks[1] { "yes" } else { "NO" }
        );
    }
}
