//! The swap energy by brute force over all pairs, for tests.

use super::Energy;
use crate::Shape;
use crate::kernel::Kernel;

/// Brute-force energy over all pairs, for tests: the same definition with no windows.
pub fn reference_total(
    shape: &Shape,
    groups: &[Vec<usize>],
    kernel: &Kernel,
    energy: &Energy,
    values: &[f32],
) -> f64 {
    let n = shape.cells();
    let d = energy.dim();
    let (mut cp, mut cq) = (vec![0; shape.ndim()], vec![0; shape.ndim()]);
    let mut e = 0f64;
    for p in 0..n {
        shape.coords(p, &mut cp);
        for q in 0..n {
            if p == q {
                continue;
            }
            shape.coords(q, &mut cq);
            // The one group the pair differs in, if any.
            let differ: Vec<usize> = (0..shape.ndim()).filter(|&a| cp[a] != cq[a]).collect();
            let Some((gi, g)) = groups
                .iter()
                .enumerate()
                .find(|(_, g)| differ.iter().all(|a| g.contains(a)))
            else {
                continue;
            };
            let off: Vec<i32> = g
                .iter()
                .map(|&a| {
                    let n = shape.dims()[a] as i32;
                    let mut o = cq[a] as i32 - cp[a] as i32;
                    if shape.toroidal()[a] {
                        o = o.rem_euclid(n);
                        let r = &kernel.groups[gi].ranges[g.iter().position(|&x| x == a).unwrap()];
                        if o > r.hi {
                            o -= n;
                        }
                    }
                    o
                })
                .collect();
            if let Some(i) = kernel.groups[gi].index(&off) {
                let w = kernel.groups[gi].table[i] as f64 / kernel.scale as f64;
                if w > 0.0 {
                    e += w * energy
                        .value_term(&values[p * d..(p + 1) * d], &values[q * d..(q + 1) * d])
                        as f64;
                }
            }
        }
    }
    e
}
