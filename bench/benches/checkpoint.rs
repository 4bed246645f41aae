//! What writing checkpoints costs a run (target: at most 5 %): each run without
//! checkpoints and with a state saved to a file every `--every` (default 1 s; the CLI's
//! default is 30 s), alternating, median of three, in one process. As in `stbn generate
//! --checkpoint`, the state is encoded and written on a writer thread, and no state is asked
//! for while one is being written.
//! `cargo bench --manifest-path bench/Cargo.toml --bench checkpoint [-- --every 1s]`

use std::time::{Duration, Instant};

use stbn_core::swap::{SampleSpace, SwapOptimizerBuilder};
use stbn_core::{AxisGroups, Event, Flow, Observer, VoidAndClusterBuilder};
use stbn_io::{RunCheckpoint, write_checkpoint};

/// Saves a state to `path` whenever `every` has passed since the last one, on a thread.
struct Saving {
    every: Option<Duration>,
    last: Instant,
    path: std::path::PathBuf,
    saves: usize,
    bytes: u64,
    /// Time the writer threads took.
    spent: Duration,
    writer: Option<std::thread::JoinHandle<Duration>>,
}

impl Saving {
    fn join(&mut self) {
        if let Some(w) = self.writer.take() {
            self.spent += w.join().unwrap();
            self.bytes = std::fs::metadata(&self.path).unwrap().len();
        }
    }
}

impl Observer for Saving {
    fn event(&mut self, e: Event<'_>) -> Flow {
        if let Event::State(s) = e {
            self.join();
            let ck = RunCheckpoint {
                cwd: ".".into(),
                args: vec!["generate".into()],
                state: Some(s),
            };
            let path = self.path.clone();
            self.writer = Some(std::thread::spawn(move || {
                let t = Instant::now();
                write_checkpoint(&path, &ck).unwrap();
                t.elapsed()
            }));
            self.saves += 1;
            self.last = Instant::now();
        }
        Flow::Continue
    }
    fn wants_state(&self) -> bool {
        let writing = self.writer.as_ref().is_some_and(|w| !w.is_finished());
        !writing && self.every.is_some_and(|e| self.last.elapsed() >= e)
    }
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    println!("{}", stbn_bench::machine());
    let args: Vec<String> = std::env::args().collect();
    let every = args
        .iter()
        .position(|a| a == "--every")
        .and_then(|i| args.get(i + 1))
        .map(|s| humantime::parse_duration(s).expect("--every takes a duration like 1s"))
        .unwrap_or(Duration::from_secs(1));
    let dir = std::env::temp_dir().join(format!("stbn-bench-ckpt-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("run.ckpt");
    println!(
        "| run | without s | with a checkpoint every {every:?}, s | slowdown | checkpoints | file MB | s per checkpoint (writer thread) |"
    );
    println!("|---|---|---|---|---|---|---|");
    type Job = Box<dyn Fn(&mut Saving)>;
    let jobs: Vec<(&str, Job)> = vec![
        (
            "void and cluster 256x256x64 2Dx1D",
            Box::new(|o: &mut Saving| {
                let c = VoidAndClusterBuilder::new(&[256, 256, 64]).build().unwrap();
                c.generate(o).unwrap();
            }),
        ),
        (
            "void and cluster 64x64x32x32 2Dx2D",
            Box::new(|o: &mut Saving| {
                let c = VoidAndClusterBuilder::new(&[64, 64, 32, 32])
                    .groups(AxisGroups::parse("2Dx2D").unwrap())
                    .build()
                    .unwrap();
                c.generate(o).unwrap();
            }),
        ),
        (
            "swap vec2 64x64x16, 2e6 proposals",
            Box::new(|o: &mut Saving| {
                SwapOptimizerBuilder::new(&[64, 64, 16], SampleSpace::Uniform(2))
                    .max_swaps(2_000_000)
                    .build()
                    .unwrap()
                    .optimize(o)
                    .unwrap();
            }),
        ),
    ];
    for (name, job) in jobs {
        let (mut without, mut with) = (Vec::new(), Vec::new());
        let mut last = None;
        for _ in 0..3 {
            for save in [false, true] {
                let mut o = Saving {
                    every: save.then_some(every),
                    last: Instant::now(),
                    path: path.clone(),
                    saves: 0,
                    bytes: 0,
                    spent: Duration::ZERO,
                    writer: None,
                };
                let t = Instant::now();
                job(&mut o);
                o.join();
                let s = t.elapsed().as_secs_f64();
                if save {
                    with.push(s);
                    last = Some((o.saves, o.bytes, o.spent));
                } else {
                    without.push(s);
                }
            }
        }
        let (a, b) = (median(without), median(with));
        let (saves, bytes, spent) = last.unwrap();
        println!(
            "| {name} | {a:.2} | {b:.2} | {:+.1} % | {saves} | {:.1} | {:.3} |",
            (b / a - 1.0) * 100.0,
            bytes as f64 / 1e6,
            spent.as_secs_f64() / saves.max(1) as f64
        );
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
