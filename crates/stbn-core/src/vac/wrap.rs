//! Where each kept offset along an axis lands, relative to a window's centre, for the
//! centres near either end of the axis (wrapped on toroidal axes, off the others): looked
//! up by the window's slow path instead of recomputed on every update that wraps.

use crate::MAX_AXES;

/// Marks a coordinate that falls off a non-toroidal axis.
pub(super) const OFF_AXIS: isize = isize::MIN;

/// Memory offsets, relative to the centre, of every kept offset along each axis but x.
/// Axis `a`'s table starts at `at[a]` and has one row of `len[a]` offsets per centre
/// coordinate within `len[a]` of either end, and one row shared by every coordinate
/// between ([`wrap_row`]).
#[derive(Debug, Clone)]
pub(super) struct WrapTable {
    offsets: Vec<isize>,
    at: [usize; MAX_AXES],
    dims: [usize; MAX_AXES],
    len: [usize; MAX_AXES],
}

impl WrapTable {
    /// The table of a shape (`dims`, `strides`, `toroidal`) for a window keeping
    /// `span[a] = (lowest offset, count)` along each axis.
    pub(super) fn new(
        ndim: usize,
        dims: &[usize; MAX_AXES],
        strides: &[usize; MAX_AXES],
        toroidal: &[bool; MAX_AXES],
        span: &[(isize, usize); MAX_AXES],
    ) -> Self {
        let mut offsets = Vec::new();
        let mut at = [0; MAX_AXES];
        let mut len_of = [0; MAX_AXES];
        for a in 1..ndim {
            at[a] = offsets.len();
            let n = dims[a] as isize;
            let (lo, len) = span[a];
            len_of[a] = len;
            let stride = strides[a] as isize;
            for row in 0..wrap_rows(n as usize, len) {
                let c = wrap_coord(row, n as usize, len) as isize;
                offsets.extend((0..len as isize).map(|k| {
                    let p = c + lo + k;
                    if (0..n).contains(&p) {
                        (lo + k) * stride
                    } else if !toroidal[a] {
                        OFF_AXIS
                    } else {
                        (p.rem_euclid(n) - c) * stride
                    }
                }));
            }
        }
        Self {
            offsets,
            at,
            dims: *dims,
            len: len_of,
        }
    }

    /// Where the offsets along axis `a` of a centre at coordinate `c` start.
    #[inline(always)]
    pub(super) fn start(&self, a: usize, c: usize) -> usize {
        self.at[a] + wrap_row(c, self.dims[a], self.len[a]) * self.len[a]
    }

    /// The offset at `i` (a [`WrapTable::start`] plus the offset's index along the axis).
    #[inline(always)]
    pub(super) fn offset(&self, i: usize) -> isize {
        self.offsets[i]
    }

    /// For single cells spread over `axes` (x not among them; each cell's index into every
    /// axis's offsets in `cells`): each cell's memory offset from the centre, for every
    /// combination of the axes' table rows — `cells.len()` per combination, `OFF_AXIS` where
    /// a cell falls off — so that a wrapping window's cells are one lookup each. `None` past
    /// `limit` entries.
    pub(super) fn cell_offsets(
        &self,
        axes: &[usize],
        cells: &[[u32; MAX_AXES]],
        limit: usize,
    ) -> Option<Combos> {
        let rows: Vec<usize> = axes
            .iter()
            .map(|&a| wrap_rows(self.dims[a], self.len[a]))
            .collect();
        let mut stride = [0usize; MAX_AXES];
        let mut combos = 1usize;
        for j in (0..axes.len()).rev() {
            stride[j] = combos;
            combos = combos.checked_mul(rows[j])?;
        }
        if combos.checked_mul(cells.len())? > limit {
            return None;
        }
        let mut offsets = Vec::with_capacity(combos * cells.len());
        for k in 0..combos {
            let start: Vec<usize> = (0..axes.len())
                .map(|j| self.at[axes[j]] + (k / stride[j]) % rows[j] * self.len[axes[j]])
                .collect();
            offsets.extend(cells.iter().map(|at| {
                let mut d = 0isize;
                for (j, s) in start.iter().enumerate() {
                    let o = self.offsets[s + at[j] as usize];
                    if o == OFF_AXIS {
                        return OFF_AXIS;
                    }
                    d += o;
                }
                d
            }));
        }
        Some(Combos { stride, offsets })
    }

    /// The combination of table rows, in [`Combos`], of a centre at `c`.
    #[inline(always)]
    pub(super) fn combo(&self, combos: &Combos, axes: &[usize], c: &[isize; MAX_AXES]) -> usize {
        axes.iter()
            .zip(&combos.stride)
            .map(|(&a, &s)| wrap_row(c[a] as usize, self.dims[a], self.len[a]) * s)
            .sum()
    }
}

/// Per combination of table rows, the memory offsets of a set of cells
/// ([`WrapTable::cell_offsets`]).
#[derive(Debug, Clone)]
pub(super) struct Combos {
    stride: [usize; MAX_AXES],
    /// `offsets[combo · cells + cell]`.
    pub(super) offsets: Vec<isize>,
}

/// Rows of an axis's table: one per coordinate within `len` of either end, one for all
/// between.
fn wrap_rows(n: usize, len: usize) -> usize {
    if n <= 2 * len { n } else { 2 * len + 1 }
}

/// The row of centre coordinate `c` on an axis of `n` with `len` kept offsets.
#[inline(always)]
fn wrap_row(c: usize, n: usize, len: usize) -> usize {
    if n <= 2 * len || c < len {
        c
    } else if c >= n - len {
        len + 1 + (c - (n - len))
    } else {
        len
    }
}

/// A centre coordinate whose offsets fill row `row` (the inverse of [`wrap_row`]).
fn wrap_coord(row: usize, n: usize, len: usize) -> usize {
    if n <= 2 * len || row < len {
        row
    } else if row == len {
        len
    } else {
        n - len + (row - len - 1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_and_coordinates_are_inverse_and_the_inside_shares_one_row() {
        for (n, len) in [(64, 13), (20, 13), (27, 13), (5, 3), (1, 1)] {
            for row in 0..wrap_rows(n, len) {
                assert_eq!(
                    wrap_row(wrap_coord(row, n, len), n, len),
                    row,
                    "n {n} len {len}"
                );
            }
            if n > 2 * len {
                assert_eq!(wrap_row(len, n, len), wrap_row(n - len - 1, n, len));
            }
        }
    }
}
