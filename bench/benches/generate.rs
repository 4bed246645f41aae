//! Void-and-cluster speed and quality table: `cargo bench --manifest-path bench/Cargo.toml`.
//! Pass case names (e.g. `128x128x64`) to run only those.

use stbn_bench::{CountingAlloc, measure};
use stbn_core::{AxisGroups, Silent, VoidAndClusterBuilder};

#[global_allocator]
static ALLOC: CountingAlloc = CountingAlloc;

fn main() {
    let filter: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| !a.starts_with('-'))
        .collect();
    let want = |name: &str| filter.is_empty() || filter.iter().any(|f| name.contains(f.as_str()));
    let cases: &[(&str, &[usize], usize)] = &[
        ("2D", &[64, 64], 5),
        ("2D", &[128, 128], 5),
        ("2D", &[256, 256], 5),
        ("2Dx1D", &[64, 64, 16], 5),
        ("2Dx1D", &[64, 64, 64], 3),
        ("2Dx1D", &[128, 128, 64], 3),
        ("2Dx1D", &[256, 256, 64], 1),
        ("2Dx1Dx1D", &[32, 32, 8, 8], 3),
        ("2Dx1Dx1D", &[64, 64, 16, 16], 1),
        ("2Dx2D", &[64, 64, 16, 16], 1),
    ];
    println!("| groups | size | median s | peak MiB | bytes/cell | XY LF ratio | Z LF ratio |");
    println!("|---|---|---|---|---|---|---|");
    for &(groups, dims, runs) in cases {
        let size = dims
            .iter()
            .map(|d| d.to_string())
            .collect::<Vec<_>>()
            .join("x");
        if !want(&size) && !want(groups) {
            continue;
        }
        let cfg = VoidAndClusterBuilder::new(dims)
            .groups(AxisGroups::parse(groups).unwrap())
            .seed(1)
            .build()
            .unwrap();
        let (secs, peak, ranks) = measure(runs, || cfg.generate(&mut Silent).unwrap());
        let cells = ranks.as_slice().len();
        let mask = stbn_core::ScalarMask::from_u8(dims, &ranks.to_u8());
        let xy = fmt(stbn_analysis::xy_low_frequency_ratio(&mask));
        let z = fmt(stbn_analysis::z_low_frequency_ratio(&mask));
        println!(
            "| {groups} | {size} | {secs:.3} | {:.1} | {:.1} | {xy} | {z} |",
            peak as f64 / (1 << 20) as f64,
            peak as f64 / cells as f64
        );
    }
    peer_table(&want);
}

/// 2D side by side with the published `blue-noise` crate, measured in the same run.
fn peer_table(want: &dyn Fn(&str) -> bool) {
    if !want("peer") && !want("blue-noise") {
        return;
    }
    println!();
    println!("| 2D size | stbn s | blue-noise s | ratio | stbn XY LF | blue-noise XY LF |");
    println!("|---|---|---|---|---|---|");
    for n in [64usize, 128, 256] {
        let cfg = VoidAndClusterBuilder::new(&[n, n]).seed(1).build().unwrap();
        let (ours, _, ranks) = measure(3, || cfg.generate(&mut Silent).unwrap());
        let (theirs, _, res) = measure(1, || {
            blue_noise::BlueNoiseGenerator::new(blue_noise::BlueNoiseConfig {
                width: n,
                height: n,
                sigma: 1.9,
                initial_density: 0.1,
                seed: Some(1),
                verbose: false,
            })
            .unwrap()
            .generate()
            .unwrap()
        });
        let a = fmt(stbn_analysis::xy_low_frequency_ratio(
            &stbn_core::ScalarMask::from_u8(&[n, n], &ranks.to_u8()),
        ));
        let b = fmt(stbn_analysis::xy_low_frequency_ratio(
            &stbn_core::ScalarMask::from_u8(&[n, n], &res.data),
        ));
        println!(
            "| {n}x{n} | {ours:.4} | {theirs:.3} | {:.0}x | {a} | {b} |",
            theirs / ours
        );
    }
}

fn fmt(v: Option<f64>) -> String {
    v.map_or_else(|| "-".into(), |v| format!("{v:.4}"))
}
