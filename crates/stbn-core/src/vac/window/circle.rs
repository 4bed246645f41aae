//! Rows that cover most of a toroidal x axis are run as the whole axis: every centre's row
//! starts at x = 0, its weights (zero past the row's own offsets) rotated by the centre's x.
//! With those weights twice in the pool, the rotation is where the run's weights start, and
//! the run is added as whole vectors, one tree block after another, instead of as two
//! wrapped pieces.

use super::{Row, Run, Window};
use crate::vac::simd::{Isa, LANES, LINE};

impl Run {
    /// Asks for every cache line of the run.
    #[inline(always)]
    pub(super) fn prefetch(&self, isa: impl Isa, f: &[u32]) {
        let mut at = self.start;
        let end = self.start + self.len;
        while at < end {
            isa.prefetch(&f[at]);
            at += LINE;
        }
        if self.len > 1 {
            isa.prefetch(&f[end - 1]);
        }
    }
}

impl Window {
    /// Whether a group's rows take this path: a group with x whose window covers more than
    /// half of a toroidal x axis of whole vectors.
    pub(super) fn fits_circle(has_x: bool, toroidal: bool, x_len: usize, nx: usize) -> bool {
        has_x && toroidal && 2 * x_len > nx && nx.is_multiple_of(LANES)
    }

    /// The run of `row` (of a group that [`Window::fits_circle`]) whose cell at x = 0 is `row0`, for a
    /// window whose first x offset lands at `x0` (any integer).
    #[inline(always)]
    pub(super) fn circle(&self, row0: usize, x0: isize, row: &Row) -> Run {
        let nx = self.dims[0];
        Run {
            start: row0,
            len: nx,
            w: row.start + (-x0).rem_euclid(nx as isize) as usize,
            lanes: nx,
        }
    }
}
