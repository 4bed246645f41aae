//! The cell words of a search and the blocks an update marked for repair.

use super::simd::Isa;
use super::tree::Part;
use super::tree::{FLAG, LEAF, MinTree};
use super::window::{NoTouch, SLACK, Touch, Window};

/// Cell words, starting on a cache line (so a leaf block covers whole lines), followed by
/// [`SLACK`] spare zero words for the window's padded rows.
pub(super) struct Words {
    buf: Vec<u32>,
    off: usize,
    pub(super) cells: usize,
}

impl Words {
    pub(super) fn zeroed(cells: usize) -> Self {
        let buf = vec![0u32; cells + SLACK + 16];
        let misalign = buf.as_ptr() as usize % 64;
        let off = ((64 - misalign) % 64) / 4;
        Self { buf, off, cells }
    }

    /// Words holding `cells` (a saved state's).
    pub(super) fn from_cells(cells: &[u32]) -> Self {
        let mut w = Self::zeroed(cells.len());
        w.all_mut()[..cells.len()].copy_from_slice(cells);
        w
    }

    /// Words with `cells` on (`on`) or not, and the energy of their kernels added to the
    /// cells `part` owns, one update at a time.
    #[inline(always)]
    pub(super) fn with_kernels(
        isa: impl Isa,
        win: &Window,
        part: Part<'_>,
        n: usize,
        cells: impl IntoIterator<Item = usize>,
        on: bool,
    ) -> Self {
        let mut w = Self::zeroed(n);
        w.add_kernels(isa, win, part, cells, on);
        w
    }

    /// Adds the kernel of every one of `cells` (turned on with `on`): what
    /// [`Self::with_kernels`] does, in pieces a caller can stop between.
    pub(super) fn add_kernels(
        &mut self,
        isa: impl Isa,
        win: &Window,
        part: Part<'_>,
        cells: impl IntoIterator<Item = usize>,
        on: bool,
    ) {
        let mut scratch = win.scratch();
        for c in cells {
            let all = self.all_mut();
            if on {
                all[c] |= FLAG;
            }
            win.apply::<true>(isa, part, all, c, &mut scratch, &mut NoTouch);
        }
    }

    pub(super) fn copy(&self) -> Self {
        let mut w = Self::zeroed(self.cells);
        w.all_mut().copy_from_slice(self.all());
        w
    }

    /// The cells and the spare words.
    #[inline(always)]
    pub(super) fn all(&self) -> &[u32] {
        &self.buf[self.off..self.off + self.cells + SLACK]
    }

    #[inline(always)]
    pub(super) fn all_mut(&mut self) -> &mut [u32] {
        &mut self.buf[self.off..self.off + self.cells + SLACK]
    }
}

/// The blocks a window update touched with runs of several cells (`touched`), the single
/// cells it touched (`cells`: a tree whose keys only shrank takes them one by one instead of
/// rescanning their blocks), and the blocks whose tree winner changed energy (`dirty`). A
/// block or cell may be listed twice; repairing it again is a no-op.
pub(super) struct Marks {
    pub(super) touched: Vec<u32>,
    pub(super) cells: Vec<u32>,
    pub(super) dirty: Vec<u32>,
}

impl Marks {
    pub(super) fn new() -> Self {
        Self {
            touched: Vec::with_capacity(256),
            cells: Vec::with_capacity(256),
            dirty: Vec::with_capacity(256),
        }
    }

    /// Marks every block of the run `s..e` as touched (a run of one cell: the cell), and as
    /// dirty if `grow`'s winner of the block lies in the run.
    #[inline(always)]
    pub(super) fn run<const TOUCHED: bool>(&mut self, grow: &MinTree, s: usize, e: usize) {
        let (first, last) = (s / LEAF, (e - 1) / LEAF);
        if first == last {
            // The common case: a run inside one block.
            if TOUCHED {
                if e - s == 1 {
                    self.cells.push(s as u32);
                } else {
                    self.touched.push(first as u32);
                }
            }
            let a = grow.block_arg(first);
            if a >= s && a < e {
                self.dirty.push(first as u32);
            }
            return;
        }
        for b in first..last + 1 {
            if TOUCHED {
                self.touched.push(b as u32);
            }
            let a = grow.block_arg(b);
            if a >= s && a < e {
                self.dirty.push(b as u32);
            }
        }
    }

    #[inline(always)]
    pub(super) fn clear(&mut self) {
        self.touched.clear();
        self.cells.clear();
        self.dirty.clear();
    }
}

/// Marks the blocks of every run an update touches against `tree`'s winners (`TOUCHED`:
/// also lists them as touched).
pub(super) struct Marking<'a, const TOUCHED: bool> {
    pub(super) marks: &'a mut Marks,
    pub(super) tree: &'a MinTree,
}

impl<const TOUCHED: bool> Touch for Marking<'_, TOUCHED> {
    #[inline(always)]
    fn touch(&mut self, start: usize, end: usize) {
        self.marks.run::<TOUCHED>(self.tree, start, end);
    }
}
