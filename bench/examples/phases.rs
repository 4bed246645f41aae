//! Wall time per void-and-cluster stage: `cargo run --release --example phases -- 128x128x64 2Dx1D
//! [runs [threads]]`.

use std::time::Instant;

use stbn_core::{AxisGroups, Event, Flow, Observer, VoidAndClusterBuilder};

struct Stages {
    start: Instant,
    last: Instant,
    name: &'static str,
}

impl Observer for Stages {
    fn event(&mut self, e: Event<'_>) -> Flow {
        let next = match e {
            Event::Phase(p) => Some(p.name()),
            Event::Finished { .. } => Some("end"),
            _ => None,
        };
        if let Some(n) = next {
            let now = Instant::now();
            println!(
                "{:>16}: {:.3} s",
                self.name,
                (now - self.last).as_secs_f64()
            );
            self.last = now;
            self.name = n;
            if n == "end" {
                println!("{:>16}: {:.3} s", "total", (now - self.start).as_secs_f64());
            }
        }
        Flow::Continue
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let dims: Vec<usize> = args
        .first()
        .map(|s| s.as_str())
        .unwrap_or("128x128x64")
        .split('x')
        .map(|d| d.parse().unwrap())
        .collect();
    let groups = args.get(1).map(|s| s.as_str()).unwrap_or("2Dx1D");
    let mut b = VoidAndClusterBuilder::new(&dims)
        .groups(AxisGroups::parse(groups).unwrap())
        .seed(1);
    if let Some(t) = args.get(3) {
        b = b.threads(t.parse().unwrap());
    }
    let cfg = b.build().unwrap();
    for _ in 0..args.get(2).map(|r| r.parse().unwrap()).unwrap_or(1) {
        let now = Instant::now();
        let mut o = Stages {
            start: now,
            last: now,
            name: "setup",
        };
        let r = cfg.generate(&mut o).unwrap();
        std::hint::black_box(r);
    }
}
