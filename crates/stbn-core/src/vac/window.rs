//! The kernel laid out for fast updates: per group, rows of contiguous x offsets.
//!
//! Turning a cell on adds its kernel to the energy of every cell in its window. Each row is
//! one contiguous run of memory, or two or three where it wraps around a toroidal x axis.
//! An update first lists its runs, prefetching their cache lines, then adds them. Where the
//! window stays inside the shape, rows sit at fixed offsets from the centre; only windows
//! that cross an edge take the slower wrapping path. Row weights are zero-padded to a
//! multiple of [`LANES`] so that an unwrapped row is added as whole vectors; the padding
//! adds 0 to the cells after the row, which changes nothing, so energy arrays carry
//! [`SLACK`] spare cells at their end.

mod circle;
pub(super) mod reach;
mod runs;
mod wrapping;

use super::simd::{Isa, LANES};
use super::tree::Part;
use super::wrap::{Combos, WrapTable};
use crate::kernel::Kernel;
use crate::{MAX_AXES, Shape};
use runs::{add_run, op};

/// Spare cells every energy array needs after its last cell.
pub(crate) const SLACK: usize = LANES;

/// What an update tells about each run of cells it changed (a trait rather than a closure
/// so that the hot loops inline it at every call site).
pub(crate) trait Touch {
    /// Cells `start..end` changed.
    fn touch(&mut self, start: usize, end: usize);
}

/// Ignores the runs.
pub(crate) struct NoTouch;

impl Touch for NoTouch {
    #[inline(always)]
    fn touch(&mut self, _: usize, _: usize) {}
}

#[derive(Debug, Clone)]
struct Row {
    /// Offset along each of the group's non-x axes, as an index into that axis's table.
    at: [u32; MAX_AXES],
    /// Memory offset of the row from the centre's row, when no axis wraps.
    off: isize,
    /// Start of this row's weights in the pool.
    start: usize,
}

#[derive(Debug, Clone)]
struct GroupRows {
    /// The group's axes other than x.
    axes: Vec<usize>,
    /// Bit `a` set for every axis `a` of the group, x included.
    mask: u32,
    /// Whether the group contains x; if not, each row is a single cell at the centre's x.
    has_x: bool,
    x_lo: isize,
    x_len: usize,
    /// `x_len` rounded up to a multiple of [`LANES`]: the length of a row in the pool.
    x_pad: usize,
    /// Whether rows are run as the whole toroidal x axis: their weights, padded to the axis,
    /// are twice in the pool, so that any centre's row is one run from x = 0.
    circle: bool,
    /// Rows whose offsets on the non-x axes sum to an even number, then the odd ones
    /// (from `odd`): a split search's part updates one kind or the other ([`Part`]).
    rows: Vec<Row>,
    odd: usize,
    /// Per row: memory offset of its first cell from the centre when nothing wraps, and
    /// its first weight (the direct path of [`Window::apply`]).
    direct: Vec<(isize, usize)>,
    /// Without x: every row's offset for each wrapping centre, where the table is small.
    combos: Option<Combos>,
}

/// The update window of a kernel on a shape.
#[derive(Debug, Clone)]
pub(crate) struct Window {
    ndim: usize,
    dims: [usize; MAX_AXES],
    strides: [usize; MAX_AXES],
    toroidal: [bool; MAX_AXES],
    /// Smallest offset and number of offsets kept along each axis.
    span: [(isize, usize); MAX_AXES],
    /// The wrapped offsets along every axis but x.
    wrap: WrapTable,
    /// log2 of every axis's size when all are powers of two.
    shifts: Option<[u32; MAX_AXES]>,
    groups: Vec<GroupRows>,
    /// The self term (at [`SELF_TERM`]), then every row's weights.
    pool: Vec<u32>,
}

/// Where the self term sits in the pool.
const SELF_TERM: usize = 0;

/// One contiguous piece of an update.
#[derive(Debug, Clone, Copy)]
struct Run {
    /// First cell.
    start: usize,
    /// Cells changed.
    len: usize,
    /// First weight in the pool.
    w: usize,
    /// Cells to add as whole vectors (a multiple of [`LANES`]), or 0 to add exactly `len`.
    lanes: usize,
}

/// What [`Window::plan`] lists: the groups not in `direct`, their rows of `parity`.
#[derive(Clone, Copy)]
struct Select {
    direct: u32,
    parity: Option<usize>,
}

/// The update's runs, reused from one update to the next.
#[derive(Debug, Clone)]
pub(crate) struct Scratch {
    runs: Vec<Run>,
}

impl GroupRows {
    /// The rows of offset parity `parity`, or all of them.
    #[inline(always)]
    fn range(&self, parity: Option<usize>) -> std::ops::Range<usize> {
        match parity {
            None => 0..self.rows.len(),
            Some(0) => 0..self.odd,
            Some(_) => self.odd..self.rows.len(),
        }
    }
}

impl Window {
    /// Rows an update visits (all groups), a measure of its work.
    pub(crate) fn rows(&self) -> usize {
        self.groups.iter().map(|g| g.rows.len()).sum()
    }

    pub(crate) fn new(shape: &Shape, kernel: &Kernel) -> Self {
        let ndim = shape.ndim();
        let mut dims = [1; MAX_AXES];
        let mut strides = [0; MAX_AXES];
        let mut toroidal = [true; MAX_AXES];
        for (a, s) in shape.strides().into_iter().enumerate() {
            dims[a] = shape.dims()[a];
            strides[a] = s;
            toroidal[a] = shape.toroidal()[a];
        }
        // An axis's kept offsets depend on the axis alone, not on the group.
        let mut span = [(0isize, 1usize); MAX_AXES];
        for g in &kernel.groups {
            for (&a, r) in g.axes.iter().zip(&g.ranges) {
                span[a] = (r.lo as isize, r.len());
            }
        }
        let wrap = WrapTable::new(ndim, &dims, &strides, &toroidal, &span);
        let mut pool = vec![kernel.self_term];
        let groups = kernel
            .groups
            .iter()
            .map(|g| {
                let xpos = g.axes.iter().position(|&a| a == 0);
                let (x_lo, x_len) = match xpos {
                    Some(p) => (g.ranges[p].lo as isize, g.ranges[p].len()),
                    None => (0, 1),
                };
                let x_pad = x_len.div_ceil(LANES) * LANES;
                let circle = Self::fits_circle(xpos.is_some(), toroidal[0], x_len, dims[0]);
                let others: Vec<usize> = (0..g.axes.len()).filter(|&k| Some(k) != xpos).collect();
                let mut rows = Vec::new();
                let n_rows = g.table.len() / x_len;
                let mut d = vec![0i32; g.axes.len()];
                for r in 0..n_rows {
                    // Offsets of the non-x group axes for this row.
                    let mut rest = r;
                    let mut row_at = [0u32; MAX_AXES];
                    for (k, range) in g.ranges.iter().enumerate() {
                        if Some(k) == xpos {
                            continue;
                        }
                        d[k] = range.lo + (rest % range.len()) as i32;
                        rest /= range.len();
                    }
                    let mut off = 0isize;
                    for (j, &k) in others.iter().enumerate() {
                        row_at[j] = (d[k] - g.ranges[k].lo) as u32;
                        off += d[k] as isize * strides[g.axes[k]] as isize;
                    }
                    let start = pool.len();
                    for xi in 0..x_len {
                        if let Some(p) = xpos {
                            d[p] = x_lo as i32 + xi as i32;
                        }
                        pool.push(g.table[g.index(&d).expect("offset inside the box")]);
                    }
                    if pool[start..].iter().all(|&w| w == 0) {
                        pool.truncate(start);
                    } else {
                        if circle {
                            pool.resize(start + dims[0], 0);
                            pool.extend_from_within(start..);
                        } else {
                            pool.resize(start + x_pad, 0);
                        }
                        let odd = others.iter().map(|&k| d[k]).sum::<i32>() & 1 == 1;
                        rows.push((
                            odd,
                            Row {
                                at: row_at,
                                off,
                                start,
                            },
                        ));
                    }
                }
                rows.sort_by_key(|r| r.0);
                let odd = rows.iter().take_while(|r| !r.0).count();
                let rows: Vec<Row> = rows.into_iter().map(|r| r.1).collect();
                let x_off = if xpos.is_some() { x_lo } else { 0 };
                let axes: Vec<usize> = others.iter().map(|&k| g.axes[k]).collect();
                let combos = xpos.is_none().then(|| {
                    let at: Vec<_> = rows.iter().map(|r| r.at).collect();
                    wrap.cell_offsets(&axes, &at, 1 << 20)
                });
                GroupRows {
                    mask: g.axes.iter().map(|&a| 1u32 << a).sum(),
                    combos: combos.flatten(),
                    axes,
                    has_x: xpos.is_some(),
                    circle,
                    x_lo,
                    x_len,
                    x_pad,
                    direct: rows.iter().map(|r| (r.off + x_off, r.start)).collect(),
                    rows,
                    odd,
                }
            })
            .collect();
        Self {
            ndim,
            dims,
            strides,
            toroidal,
            span,
            wrap,
            shifts: dims[..ndim]
                .iter()
                .all(|d| d.is_power_of_two())
                .then(|| dims.map(|d| d.trailing_zeros())),
            groups,
            pool,
        }
    }

    /// Coordinates of cell `i`.
    #[inline(always)]
    pub(crate) fn coords(&self, i: usize) -> [isize; MAX_AXES] {
        let mut c = [0isize; MAX_AXES];
        let mut rest = i;
        if let Some(shift) = &self.shifts {
            // Every axis a power of two: masks and shifts instead of a chain of divisions.
            for (a, slot) in c.iter_mut().enumerate().take(self.ndim) {
                *slot = (rest & (self.dims[a] - 1)) as isize;
                rest >>= shift[a];
            }
            return c;
        }
        for (a, slot) in c.iter_mut().enumerate().take(self.ndim) {
            *slot = (rest % self.dims[a]) as isize;
            rest /= self.dims[a];
        }
        c
    }

    /// Scratch space for [`Window::apply`].
    pub(crate) fn scratch(&self) -> Scratch {
        let rows = self.groups.iter().map(|g| g.rows.len()).sum::<usize>();
        Scratch {
            // A row is at most three runs.
            runs: Vec::with_capacity(3 * rows),
        }
    }

    /// Adds (`ADD`) or subtracts the kernel centred on `center` to the low 31 bits of `f`,
    /// calling `touched.touch(start, end)` for every run of cells changed. `f` holds the shape's
    /// cells followed by at least [`SLACK`] spare ones.
    ///
    /// Groups whose window stays inside the shape (most centres) take the direct path: their
    /// rows sit at fixed offsets, so they are prefetched and added straight from the group's
    /// table; only the others are listed as runs first.
    ///
    /// Only the cells `part` owns change: with all axes but x even, a row's owner is the
    /// parity of the centre's coordinates and of the row's offsets, so a part visits only
    /// the rows of one parity.
    #[inline(always)]
    pub(crate) fn apply<const ADD: bool>(
        &self,
        isa: impl Isa,
        part: Part<'_>,
        f: &mut [u32],
        center: usize,
        scratch: &mut Scratch,
        touched: &mut impl Touch,
    ) {
        let c = self.coords(center);
        let parity = part.row_parity(c[1..self.ndim].iter().sum::<isize>() as usize);
        let mut direct = 0u32;
        for (i, g) in self.groups.iter().enumerate() {
            if self.inside(g, &c) {
                direct |= 1 << i;
                let len = if g.has_x { g.x_len } else { 1 };
                for &(off, _) in &g.direct[g.range(parity)] {
                    let start = (center as isize + off) as usize;
                    isa.prefetch(&f[start]);
                    if len > 1 {
                        isa.prefetch(&f[start + len - 1]);
                    }
                }
            }
        }
        scratch.runs.clear();
        self.plan(isa, f, center, &c, Select { direct, parity }, scratch);
        for (i, g) in self.groups.iter().enumerate() {
            if direct & (1 << i) == 0 {
                continue;
            }
            if g.has_x {
                for &(off, w) in &g.direct[g.range(parity)] {
                    let start = (center as isize + off) as usize;
                    isa.add_lanes::<ADD>(
                        &mut f[start..start + g.x_pad],
                        &self.pool[w..][..g.x_pad],
                    );
                    touched.touch(start, start + g.x_len);
                }
            } else {
                for &(off, w) in &g.direct[g.range(parity)] {
                    let start = (center as isize + off) as usize;
                    f[start] = op::<ADD>(f[start], self.pool[w]);
                    touched.touch(start, start + 1);
                }
            }
        }
        self.execute::<ADD>(isa, f, scratch, touched);
    }

    /// Whether the window of group `g` centred at `c` stays inside the shape on every
    /// group axis, x included.
    #[inline(always)]
    fn inside(&self, g: &GroupRows, c: &[isize; MAX_AXES]) -> bool {
        self.rows_fixed(g, c)
            && (!g.has_x || {
                let x0 = c[0] + g.x_lo;
                x0 >= 0 && x0 + g.x_len as isize <= self.dims[0] as isize
            })
    }

    /// Applies the runs [`Window::plan`] listed, calling `touched.touch(start, end)` for each.
    #[inline(always)]
    fn execute<const ADD: bool>(
        &self,
        isa: impl Isa,
        f: &mut [u32],
        scratch: &Scratch,
        touched: &mut impl Touch,
    ) {
        for r in &scratch.runs {
            if r.lanes > 0 {
                isa.add_lanes::<ADD>(
                    &mut f[r.start..r.start + r.lanes],
                    &self.pool[r.w..][..r.lanes],
                );
            } else {
                add_run::<ADD>(&mut f[r.start..r.start + r.len], &self.pool[r.w..][..r.len]);
            }
            touched.touch(r.start, r.start + r.len);
        }
    }

    /// Lists the runs of the update centred on `center` (at coordinates `c`) in
    /// `scratch.runs`, but for the groups in `direct`, asking the CPU to fetch each run's
    /// cache lines meanwhile, so that the update's cache misses overlap instead of following
    /// one another.
    #[inline(always)]
    fn plan(
        &self,
        isa: impl Isa,
        f: &[u32],
        center: usize,
        c: &[isize; MAX_AXES],
        select: Select,
        scratch: &mut Scratch,
    ) {
        let Select { direct, parity } = select;
        let runs = &mut scratch.runs;
        let mut push = |run: Run| {
            run.prefetch(isa, f);
            runs.push(run);
        };
        if parity != Some(1) {
            push(Run {
                start: center,
                len: 1,
                w: SELF_TERM,
                lanes: 0,
            });
        }
        let mut wraps = false;
        for (i, g) in self.groups.iter().enumerate() {
            if direct & (1 << i) != 0 {
                continue;
            }
            if !self.rows_fixed(g, c) {
                wraps = true;
                continue;
            }
            // No axis of the group but x leaves the shape: rows are fixed offsets.
            let center = center as isize;
            let rows = &g.rows[g.range(parity)];
            if !g.has_x {
                for row in rows {
                    push(Run {
                        start: (center + row.off) as usize,
                        len: 1,
                        w: row.start,
                        lanes: 0,
                    });
                }
                continue;
            }
            let nx = self.dims[0] as isize;
            let x0 = c[0] + g.x_lo;
            let x1 = x0 + g.x_len as isize; // exclusive
            if x0 >= 0 && x1 <= nx {
                for row in rows {
                    push(Run {
                        start: (center + g.x_lo + row.off) as usize,
                        len: g.x_len,
                        w: row.start,
                        lanes: g.x_pad,
                    });
                }
                continue;
            }
            if g.circle {
                for row in rows {
                    push(self.circle((center - c[0] + row.off) as usize, x0, row));
                }
                continue;
            }
            // Rows cross the x edge: the same pieces (start from the row's x = 0, length,
            // first weight) in every row.
            let mut pieces = [(0isize, 0usize, 0usize); 3];
            let mut count = 0;
            let (m0, m1) = (x0.max(0), x1.min(nx));
            if m1 > m0 {
                pieces[count] = (m0, (m1 - m0) as usize, (m0 - x0) as usize);
                count += 1;
            }
            if self.toroidal[0] && x0 < 0 {
                pieces[count] = (nx + x0, (-x0) as usize, 0);
                count += 1;
            }
            if self.toroidal[0] && x1 > nx {
                pieces[count] = (0, (x1 - nx) as usize, (nx - x0) as usize);
                count += 1;
            }
            for row in rows {
                let row0 = center - c[0] + row.off;
                for &(x, len, w) in &pieces[..count] {
                    push(Run {
                        start: (row0 + x) as usize,
                        len,
                        w: row.start + w,
                        lanes: 0,
                    });
                }
            }
        }
        if wraps {
            self.plan_wrapping(isa, f, center, c, parity, scratch);
        }
    }

    /// Whether the window of group `g` centred at `c` stays inside the shape on every
    /// group axis but x, so that its rows sit at fixed offsets from the centre.
    #[inline(always)]
    fn rows_fixed(&self, g: &GroupRows, c: &[isize; MAX_AXES]) -> bool {
        g.axes.iter().all(|&a| {
            let (lo, len) = self.span[a];
            c[a] + lo >= 0 && c[a] + lo + len as isize <= self.dims[a] as isize
        })
    }
}
