//! Void-and-cluster speed and quality table: `cargo bench --manifest-path bench/Cargo.toml`.
//! Pass case names (e.g. `128x128x64`) to run only those; `table1` runs the supplement's
//! table 1 side by side (minutes: its 64^4 rows).

use stbn_bench::{CountingAlloc, measure};
use stbn_core::{AxisGroups, Silent, VoidAndClusterBuilder};

#[global_allocator]
static ALLOC: CountingAlloc = CountingAlloc;

fn main() {
    println!("{}", stbn_bench::machine());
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
    if filter.iter().any(|f| f == "table1") {
        table1();
    }
}

/// The supplement's table 1, every row: its generation time, ours, the ratio and our peak
/// memory; 4-D rows in both 4-D groupings. Then the exponent k of time ∝ cells^k fitted over
/// the rows, beside theirs (fitted the same way; "nearly O(n²)"). Pass `table1` to run it.
fn table1() {
    // (dims, groups, the supplement's time in seconds; "< 1 second" counted as 1).
    let rows: &[(&[usize], &str, f64)] = &[
        (&[64, 64], "2D", 1.0),
        (&[32, 32, 16], "2Dx1D", 1.0),
        (&[32, 32, 32], "2Dx1D", 2.0),
        (&[64, 64, 16], "2Dx1D", 10.0),
        (&[256, 256], "2D", 10.0),
        (&[128, 128, 8], "2Dx1D", 44.0),
        (&[64, 64, 64], "2Dx1D", 180.0),
        (&[128, 128, 32], "2Dx1D", 720.0),
        (&[64, 64, 16, 16], "2Dx1Dx1D", 2880.0),
        (&[64, 64, 16, 16], "2Dx2D", 2880.0),
        (&[64, 64, 64, 64], "2Dx1Dx1D", 206.0 * 3600.0),
        (&[64, 64, 64, 64], "2Dx2D", 206.0 * 3600.0),
    ];
    println!();
    println!("| table 1 row | groups | cells | theirs | ours s | ratio | peak MiB |");
    println!("|---|---|---|---|---|---|---|");
    let (mut fit_ours, mut fit_theirs) = (Vec::new(), Vec::new());
    for &(dims, groups, theirs) in rows {
        let size = dims
            .iter()
            .map(|d| d.to_string())
            .collect::<Vec<_>>()
            .join("x");
        let cfg = VoidAndClusterBuilder::new(dims)
            .groups(AxisGroups::parse(groups).unwrap())
            .seed(1)
            .build()
            .unwrap();
        let cells = cfg.shape().cells() as f64;
        let runs = if cells > 4e6 { 1 } else { 3 };
        let (secs, peak, _) = measure(runs, || cfg.generate(&mut Silent).unwrap());
        let theirs_text = match theirs {
            t if t <= 1.0 => "< 1 s".to_string(),
            t if t >= 3600.0 * 100.0 => format!("{:.0} h (est.)", t / 3600.0),
            t if t >= 60.0 => format!("{:.0} min", t / 60.0),
            t => format!("{t:.0} s"),
        };
        println!(
            "| {size} | {groups} | {cells} | {theirs_text} | {secs:.3} | {:.0}x | {:.1} |",
            theirs / secs,
            peak as f64 / (1 << 20) as f64
        );
        fit_ours.push((cells.ln(), secs.ln()));
        if theirs > 1.0 {
            fit_theirs.push((cells.ln(), theirs.ln()));
        }
    }
    println!();
    println!(
        "time ∝ cells^k, least squares over the rows: ours k = {:.2}, the supplement's k = {:.2} (rows above 1 s)",
        slope(&fit_ours),
        slope(&fit_theirs)
    );
}

/// Least-squares slope of y against x.
fn slope(p: &[(f64, f64)]) -> f64 {
    let n = p.len() as f64;
    let (mx, my) = (
        p.iter().map(|q| q.0).sum::<f64>() / n,
        p.iter().map(|q| q.1).sum::<f64>() / n,
    );
    let sxy: f64 = p.iter().map(|q| (q.0 - mx) * (q.1 - my)).sum();
    let sxx: f64 = p.iter().map(|q| (q.0 - mx).powi(2)).sum();
    sxy / sxx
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
