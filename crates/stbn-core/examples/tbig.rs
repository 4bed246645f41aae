//! temp
use stbn_core::{AxisGroups, Silent, VoidAndClusterBuilder};
fn main() {
    let a: Vec<String> = std::env::args().collect();
    let dims: Vec<usize> = a[1].split('x').map(|s| s.parse().unwrap()).collect();
    let threads: Vec<usize> = a[3].split(',').map(|s| s.parse().unwrap()).collect();
    for &t in &threads {
        let cfg = VoidAndClusterBuilder::new(&dims)
            .groups(AxisGroups::parse(&a[2]).unwrap())
            .seed(1)
            .threads(t)
            .build()
            .unwrap();
        let s = std::time::Instant::now();
        let r = cfg.generate(&mut Silent).unwrap();
        let h: u64 = r
            .as_slice()
            .iter()
            .enumerate()
            .map(|(i, &v)| (i as u64 ^ v as u64).wrapping_mul(0x9E3779B97F4A7C15))
            .fold(0, |a, b| a.rotate_left(5) ^ b);
        eprintln!(
            "{} {} threads {t} {:.3} s {h:x}",
            a[1],
            a[2],
            s.elapsed().as_secs_f64()
        );
    }
}
