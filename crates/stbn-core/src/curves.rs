//! Space-filling curves on a 2ⁿ × 2ⁿ grid, and curve inversion (supplement §4.5): a scalar
//! mask becomes a 2-D vector mask by reading each value as a position along the curve.

use crate::{CoreError, ScalarMask, VectorMask};

/// Which curve.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Curve {
    /// Hilbert: consecutive indices are grid neighbours (better).
    Hilbert,
    /// Morton (Z-order): bit interleaving; jumps at power-of-two boundaries.
    Morton,
}

impl Curve {
    /// Name used on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Curve::Hilbert => "hilbert",
            Curve::Morton => "morton",
        }
    }

    /// Grid point of index `d` (0 … 4ⁿ − 1) on the curve of `order` n (≤ 16).
    pub fn point(self, d: u64, order: u32) -> (u32, u32) {
        match self {
            Curve::Hilbert => hilbert_point(d, order),
            Curve::Morton => (compact(d), compact(d >> 1)),
        }
    }
}

/// Every other bit of `v`, starting with bit 0.
fn compact(v: u64) -> u32 {
    let mut x = v & 0x5555_5555_5555_5555;
    x = (x | (x >> 1)) & 0x3333_3333_3333_3333;
    x = (x | (x >> 2)) & 0x0F0F_0F0F_0F0F_0F0F;
    x = (x | (x >> 4)) & 0x00FF_00FF_00FF_00FF;
    x = (x | (x >> 8)) & 0x0000_FFFF_0000_FFFF;
    x = (x | (x >> 16)) & 0x0000_0000_FFFF_FFFF;
    x as u32
}

/// The classic iterative d → (x, y) of the Hilbert curve.
fn hilbert_point(d: u64, order: u32) -> (u32, u32) {
    let (mut x, mut y) = (0u64, 0u64);
    let mut t = d;
    let mut s = 1u64;
    while s < 1u64 << order {
        let rx = 1 & (t / 2);
        let ry = 1 & (t ^ rx);
        if ry == 0 {
            if rx == 1 {
                x = s - 1 - x;
                y = s - 1 - y;
            }
            std::mem::swap(&mut x, &mut y);
        }
        x += s * rx;
        y += s * ry;
        t /= 4;
        s *= 2;
    }
    (x as u32, y as u32)
}

/// Largest curve order accepted.
pub const MAX_CURVE_ORDER: u32 = 12;

/// Maps each value v ∈ [0, 1) to the centre of grid cell `curve.point(⌊v·4ⁿ⌋)`, scaled to
/// [−1, 1]²: a 2-channel mask.
pub fn invert(mask: &ScalarMask, curve: Curve, order: u32) -> Result<VectorMask, CoreError> {
    if !(1..=MAX_CURVE_ORDER).contains(&order) {
        return Err(CoreError::InvalidParameter(format!(
            "curve order {order}; expected 1 to {MAX_CURVE_ORDER}"
        )));
    }
    let cells = 1u64 << (2 * order);
    let side = (1u64 << order) as f32;
    let mut out = Vec::with_capacity(mask.values().len() * 2);
    for &v in mask.values() {
        let d = ((v.clamp(0.0, 1.0) as f64 * cells as f64) as u64).min(cells - 1);
        let (x, y) = curve.point(d, order);
        out.push((x as f32 + 0.5) / side * 2.0 - 1.0);
        out.push((y as f32 + 0.5) / side * 2.0 - 1.0);
    }
    VectorMask::new(mask.dims(), 2, out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn both_curves_are_bijections_on_the_grid() {
        for curve in [Curve::Hilbert, Curve::Morton] {
            for order in 0..=6 {
                let n = 1usize << order;
                let mut seen = vec![false; n * n];
                for d in 0..(n * n) as u64 {
                    let (x, y) = curve.point(d, order);
                    assert!((x as usize) < n && (y as usize) < n);
                    let i = y as usize * n + x as usize;
                    assert!(!seen[i], "{curve:?} order {order} visits ({x}, {y}) twice");
                    seen[i] = true;
                }
            }
        }
    }

    #[test]
    fn hilbert_neighbours_are_grid_neighbours_and_morton_jumps() {
        for order in 1..=7 {
            for d in 1..1u64 << (2 * order) {
                let (a, b) = (hilbert_point(d - 1, order), hilbert_point(d, order));
                let step = a.0.abs_diff(b.0) + a.1.abs_diff(b.1);
                assert_eq!(step, 1, "order {order}, index {d}");
            }
        }
        let jumps = (1..256u64)
            .filter(|&d| {
                let (a, b) = (Curve::Morton.point(d - 1, 4), Curve::Morton.point(d, 4));
                a.0.abs_diff(b.0) + a.1.abs_diff(b.1) > 1
            })
            .count();
        assert!(jumps > 50, "Morton has {jumps} jumps");
        assert_eq!(Curve::Morton.point(0b1011, 2), (0b01, 0b11));
    }

    #[test]
    fn inversion_covers_the_square() {
        let values: Vec<f32> = (0..256).map(|i| (i as f32 + 0.5) / 256.0).collect();
        let m = ScalarMask::new(&[16, 16], values).unwrap();
        for curve in [Curve::Hilbert, Curve::Morton] {
            let v = invert(&m, curve, 4).unwrap();
            assert_eq!(v.channels(), 2);
            let mut cells: Vec<(i32, i32)> = (0..256)
                .map(|i| {
                    let c = v.cell(i);
                    (((c[0] + 1.0) * 8.0) as i32, ((c[1] + 1.0) * 8.0) as i32)
                })
                .collect();
            cells.sort_unstable();
            cells.dedup();
            assert_eq!(cells.len(), 256);
            assert!(v.values().iter().all(|x| x.abs() < 1.0));
        }
        assert!(invert(&m, Curve::Hilbert, 0).is_err());
        assert!(invert(&m, Curve::Hilbert, 13).is_err());
    }
}
