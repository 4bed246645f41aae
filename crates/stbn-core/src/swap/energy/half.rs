//! The window as pairs: an offset o and its mirror −o (around the torus) give the two
//! halves of one pair of cells, whose term is the same seen from either cell. Every cell's
//! energy is summed over one offset of each pair in window order — the term with c + o, then
//! the term of c − o with c; an offset that is its own mirror (0, or half of an even axis)
//! once — an order that does not depend on the memory layout, so the screen can compute each
//! pair's term once for both cells and keep the bits of the sum here.

use std::collections::HashMap;

use super::*;

impl Energy {
    /// One offset of every mirror pair, the first in window order, and the offsets that are
    /// their own mirror, where every offset's mirror is in the window with the same weight
    /// and no two offsets reach the same cell; `None` otherwise (the energies are then summed
    /// over the whole window, in window order).
    pub(crate) fn half_window(&self) -> Option<&[HalfEntry]> {
        self.half.as_deref()
    }

    /// [`Self::half_window`], found from the window (once, when the energy is built).
    pub(super) fn mirror_pairs(&self) -> Option<Vec<HalfEntry>> {
        let key = |o: &Offset, sign: i32| {
            let mut d = vec![0i32; self.dims.len()];
            for (k, &a) in self.groups[o.group as usize].iter().enumerate() {
                let x = sign * o.d[k] as i32;
                d[a] = if self.toroidal[a] {
                    x.rem_euclid(self.dims[a] as i32)
                } else {
                    x
                };
            }
            d
        };
        let mut at = HashMap::with_capacity(self.offsets.len());
        for (i, o) in self.offsets.iter().enumerate() {
            if at.insert(key(o, 1), i).is_some() {
                return None;
            }
        }
        let mut taken = vec![false; self.offsets.len()];
        let mut half = Vec::new();
        for (i, o) in self.offsets.iter().enumerate() {
            if taken[i] {
                continue;
            }
            let &j = at.get(&key(o, -1))?;
            if self.offsets[j].w.to_bits() != o.w.to_bits() {
                return None;
            }
            taken[i] = true;
            taken[j] = true;
            half.push(HalfEntry {
                index: i,
                once: i == j,
            });
        }
        Some(half)
    }

    /// The cell at `cell` + `sign`·(offset `i`), `coords` being `cell`'s coordinates and
    /// `inside` whether its whole window stays inside the shape; `None` off a non-toroidal
    /// edge.
    #[inline]
    pub(crate) fn neighbour(
        &self,
        cell: usize,
        coords: &[usize],
        inside: bool,
        i: usize,
        sign: isize,
    ) -> Option<usize> {
        if inside {
            return Some((cell as isize + sign * self.flat[i]) as usize);
        }
        let o = &self.offsets[i];
        let mut idx = cell as isize;
        for (k, &a) in self.groups[o.group as usize].iter().enumerate() {
            let r = self.reach[a] as isize;
            let at = coords[a] as isize * (2 * r + 1) + sign * o.d[k] as isize + r;
            let w = self.wrap[a][at as usize];
            if w == isize::MIN {
                return None;
            }
            idx += w;
        }
        Some(idx as usize)
    }

    /// The coordinates of `cell` into `coords`; whether its window stays inside the shape.
    #[inline]
    pub(crate) fn locate(&self, cell: usize, coords: &mut [usize]) -> bool {
        let mut rest = cell;
        let mut inside = true;
        for ((c, &n), &r) in coords.iter_mut().zip(&self.dims).zip(&self.reach) {
            *c = rest % n;
            rest /= n;
            inside &= *c >= r && *c + r < n;
        }
        inside
    }

    /// The energy of `cell` over the half window `half` ([`Self::half_window`]).
    #[inline]
    pub(crate) fn half_sum<const D: usize>(
        &self,
        values: &[[f32; D]],
        cell: usize,
        coords: &mut [usize],
        half: &[HalfEntry],
    ) -> f64 {
        let inside = self.locate(cell, coords);
        let v = &values[cell];
        let mut s = 0f64;
        with_term!(self, D, term, {
            for h in half {
                let w = self.offsets[h.index].w;
                if let Some(q) = self.neighbour(cell, coords, inside, h.index, 1) {
                    s += (w * term(v, &values[q])) as f64;
                }
                if h.once {
                    continue;
                }
                if let Some(r) = self.neighbour(cell, coords, inside, h.index, -1) {
                    s += (w * term(&values[r], v)) as f64;
                }
            }
        });
        s
    }
}
