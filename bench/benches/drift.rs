//! Drift of the swap optimizer's running energy over long runs: after each swap
//! count, |running − exact| / exact, where exact recomputes every cell's energy. Re-syncs
//! are turned off, so this is the bare drift of the incremental updates (the default re-syncs
//! every 16·N proposals and can only do better).
//! `cargo bench --manifest-path bench/Cargo.toml --bench drift [--swaps 100000000]`

use std::time::Instant;

use stbn_core::Silent;
use stbn_core::swap::{Init, SampleSpace, SwapOptimizerBuilder};

fn main() {
    println!("{}", stbn_bench::machine());
    let args: Vec<String> = std::env::args().collect();
    let most: u64 = args
        .iter()
        .position(|a| a == "--swaps")
        .and_then(|i| args.get(i + 1))
        .map(|s| s.parse().expect("--swaps takes a count"))
        .unwrap_or(100_000_000);
    println!(
        "| mask | proposals | accepted | seconds | running energy | exact energy | relative drift |"
    );
    println!("|---|---|---|---|---|---|---|");
    let mut swaps = 1_000_000u64;
    loop {
        let swaps_now = swaps.min(most);
        let opt = SwapOptimizerBuilder::new(&[32, 32, 8], SampleSpace::Uniform(2))
            .seed(5)
            .init(Init::Stratified)
            .max_swaps(swaps_now)
            .resync_every(u64::MAX)
            .build()
            .unwrap();
        let t = Instant::now();
        let out = opt.optimize(&mut Silent).unwrap();
        let secs = t.elapsed().as_secs_f64();
        let last = out.trace.last().unwrap();
        let exact = opt.energy().total(out.mask.values());
        println!(
            "| vec2 32x32x8, no re-sync | {} | {} | {secs:.1} | {:.12e} | {exact:.12e} | {:.2e} |",
            last.proposed,
            last.accepted,
            last.energy,
            (last.energy - exact).abs() / exact
        );
        if swaps_now == most {
            break;
        }
        swaps *= 10;
    }
}
