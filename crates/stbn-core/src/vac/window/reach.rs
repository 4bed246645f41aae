//! Which cells an update may change, for batching steps ([`super::super::batch`]).

use super::Window;
use crate::MAX_AXES;

/// A cell's coordinates.
pub(crate) type Coords = [isize; MAX_AXES];

impl Window {
    /// Groups of the kernel.
    pub(crate) fn group_count(&self) -> usize {
        self.groups.len()
    }

    /// Per group `g`, the index of the cell at `c` with the group's axes set to 0: an update
    /// reaches another cell through group `g` only if the two agree on this.
    #[inline(always)]
    pub(crate) fn lines(&self, c: &Coords) -> [u32; MAX_AXES] {
        let mut out = [0u32; MAX_AXES];
        for (o, g) in out.iter_mut().zip(&self.groups) {
            *o = (0..self.ndim)
                .filter(|&a| g.mask >> a & 1 == 0)
                .map(|a| c[a] as usize * self.strides[a])
                .sum::<usize>() as u32;
        }
        out
    }

    /// Whether an update centred at `a` may change the word of the cell at `b` (a
    /// superset: every cell of a group's box counts, zero weights included).
    #[inline(always)]
    pub(crate) fn reaches(&self, a: &Coords, b: &Coords) -> bool {
        let mut differ = 0u32;
        for ax in 0..self.ndim {
            differ |= u32::from(a[ax] != b[ax]) << ax;
        }
        differ == 0
            || self.groups.iter().any(|g| {
                differ & !g.mask == 0
                    && (0..self.ndim)
                        .filter(|&ax| differ >> ax & 1 == 1)
                        .all(|ax| self.in_span(ax, b[ax] - a[ax]))
            })
    }

    /// Whether offset `d` along axis `ax` is inside the kernel's box (wrapped on a
    /// toroidal axis).
    #[inline(always)]
    fn in_span(&self, ax: usize, d: isize) -> bool {
        let (lo, len) = self.span[ax];
        let mut r = d - lo;
        if self.toroidal[ax] {
            r = r.rem_euclid(self.dims[ax] as isize);
        }
        r >= 0 && (r as usize) < len
    }
}
