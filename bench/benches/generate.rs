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

/// The supplement's table 1, every row, then larger 2Dx1D and 2D shapes it does not list:
/// its generation time, ours, the ratio, our peak memory and bytes per cell; 4-D rows in both
/// 4-D groupings. Then the exponent k of time ∝ cells^k fitted over the rows, beside theirs
/// (fitted the same way; "nearly O(n²)"), and over our 2Dx1D rows, with the speed targets.
/// Pass `table1` to run it.
fn table1() {
    // (dims, groups, the supplement's time in seconds; "< 1 second" counted as 1; none for
    // the shapes it does not list).
    let rows: &[(&[usize], &str, Option<f64>)] = &[
        (&[64, 64], "2D", Some(1.0)),
        (&[32, 32, 16], "2Dx1D", Some(1.0)),
        (&[32, 32, 32], "2Dx1D", Some(2.0)),
        (&[64, 64, 16], "2Dx1D", Some(10.0)),
        (&[256, 256], "2D", Some(10.0)),
        (&[128, 128, 8], "2Dx1D", Some(44.0)),
        (&[64, 64, 64], "2Dx1D", Some(180.0)),
        (&[128, 128, 32], "2Dx1D", Some(720.0)),
        (&[64, 64, 16, 16], "2Dx1Dx1D", Some(2880.0)),
        (&[64, 64, 16, 16], "2Dx2D", Some(2880.0)),
        (&[64, 64, 64, 64], "2Dx1Dx1D", Some(206.0 * 3600.0)),
        (&[64, 64, 64, 64], "2Dx2D", Some(206.0 * 3600.0)),
        (&[128, 128, 64], "2Dx1D", None),
        (&[256, 256, 64], "2Dx1D", None),
        (&[512, 512, 64], "2Dx1D", None),
        (&[1024, 1024], "2D", None),
    ];
    println!();
    println!(
        "| table 1 row | groups | cells | theirs | ours s | ratio | M ranks/s | peak MiB | bytes/cell |"
    );
    println!("|---|---|---|---|---|---|---|---|---|");
    let (mut fit_ours, mut fit_theirs, mut fit_2dx1d) = (Vec::new(), Vec::new(), Vec::new());
    let mut targets = Vec::new();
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
            None => "-".to_string(),
            Some(t) if t <= 1.0 => "< 1 s".to_string(),
            Some(t) if t >= 3600.0 * 100.0 => format!("{:.0} h (est.)", t / 3600.0),
            Some(t) if t >= 60.0 => format!("{:.0} min", t / 60.0),
            Some(t) => format!("{t:.0} s"),
        };
        let ratio = theirs.map_or("-".to_string(), |t| format!("{:.0}x", t / secs));
        let per_cell = peak as f64 / cells;
        println!(
            "| {size} | {groups} | {cells} | {theirs_text} | {secs:.3} | {ratio} | {:.2} | {:.1} | {per_cell:.1} |",
            cells / secs / 1e6,
            peak as f64 / (1 << 20) as f64
        );
        fit_ours.push((cells.ln(), secs.ln()));
        if let Some(t) = theirs.filter(|&t| t > 1.0) {
            fit_theirs.push((cells.ln(), t.ln()));
        }
        if groups == "2Dx1D" {
            fit_2dx1d.push((cells.ln(), secs.ln()));
        }
        match (size.as_str(), groups) {
            ("512x512x64", _) => targets.push(format!(
                "512x512x64 2Dx1D: {secs:.2} s (target ≤ 10 s: {}), {per_cell:.1} bytes/cell (target ≤ 16: {})",
                met(secs <= 10.0),
                met(per_cell <= 16.0)
            )),
            ("64x64x64x64", "2Dx2D") => targets.push(format!(
                "64^4 2Dx2D: {secs:.1} s (target ≤ 60 s: {})",
                met(secs <= 60.0)
            )),
            _ => {}
        }
    }
    println!();
    println!(
        "time ∝ cells^k, least squares over the rows: ours k = {:.2}, the supplement's k = {:.2} (rows above 1 s)",
        slope(&fit_ours),
        slope(&fit_theirs)
    );
    let small: Vec<_> = fit_2dx1d
        .iter()
        .copied()
        .filter(|p| p.0 <= (4e6f64).ln())
        .collect();
    let large: Vec<_> = fit_2dx1d
        .iter()
        .copied()
        .filter(|p| p.0 >= (1e6f64).ln())
        .collect();
    let k = slope(&fit_2dx1d);
    println!(
        "2Dx1D rows: k = {k:.2} across (target ≤ 1.1: {}), {:.2} up to 4 M cells, {:.2} from 1 M cells",
        met(k <= 1.1),
        slope(&small),
        slope(&large)
    );
    for t in targets {
        println!("{t}");
    }
}

fn met(ok: bool) -> &'static str {
    if ok { "met" } else { "NOT met" }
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
