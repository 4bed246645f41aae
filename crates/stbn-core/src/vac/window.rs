//! The kernel laid out for fast updates: per group, rows of contiguous x offsets.
//!
//! Turning a cell on adds its kernel to the energy of every cell in its window; each row is
//! one to three contiguous runs of memory (the middle, and the parts that wrap around a
//! toroidal x axis), so the inner loop is a plain slice addition.

use crate::kernel::Kernel;
use crate::{MAX_AXES, Shape};

#[derive(Debug, Clone)]
struct Row {
    /// Offset per axis (0 for x and for axes outside the group).
    offs: [i32; MAX_AXES],
    /// Start of this row's weights in the group's pool.
    start: usize,
}

#[derive(Debug, Clone)]
struct GroupRows {
    /// Whether the group contains x; if not, each row is a single cell at the centre's x.
    has_x: bool,
    x_lo: i32,
    x_len: usize,
    rows: Vec<Row>,
    pool: Vec<u32>,
}

/// The update window of a kernel on a shape.
#[derive(Debug, Clone)]
pub(crate) struct Window {
    ndim: usize,
    dims: [usize; MAX_AXES],
    strides: [usize; MAX_AXES],
    toroidal: [bool; MAX_AXES],
    groups: Vec<GroupRows>,
    self_term: u32,
}

impl Window {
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
        let groups = kernel
            .groups
            .iter()
            .map(|g| {
                let xpos = g.axes.iter().position(|&a| a == 0);
                let (x_lo, x_len) = match xpos {
                    Some(p) => (g.ranges[p].lo, g.ranges[p].len()),
                    None => (0, 1),
                };
                let mut rows = Vec::new();
                let mut pool = Vec::new();
                let n_rows = g.table.len() / x_len;
                let mut d = vec![0i32; g.axes.len()];
                for r in 0..n_rows {
                    // Offsets of the non-x group axes for this row.
                    let mut rest = r;
                    let mut offs = [0i32; MAX_AXES];
                    for (k, range) in g.ranges.iter().enumerate() {
                        if Some(k) == xpos {
                            continue;
                        }
                        d[k] = range.lo + (rest % range.len()) as i32;
                        rest /= range.len();
                        offs[g.axes[k]] = d[k];
                    }
                    let start = pool.len();
                    for xi in 0..x_len {
                        if let Some(p) = xpos {
                            d[p] = x_lo + xi as i32;
                        }
                        pool.push(g.table[g.index(&d).expect("offset inside the box")]);
                    }
                    if pool[start..].iter().all(|&w| w == 0) {
                        pool.truncate(start);
                    } else {
                        rows.push(Row { offs, start });
                    }
                }
                GroupRows {
                    has_x: xpos.is_some(),
                    x_lo,
                    x_len,
                    rows,
                    pool,
                }
            })
            .collect();
        Self {
            ndim,
            dims,
            strides,
            toroidal,
            groups,
            self_term: kernel.self_term,
        }
    }

    /// Adds (`ADD`) or subtracts the kernel centred on `center` to `f`, calling
    /// `touched(start, end)` for every run of cells changed.
    #[inline]
    pub(crate) fn apply<const ADD: bool, T: Energy>(
        &self,
        f: &mut [T],
        center: usize,
        mut touched: impl FnMut(usize, usize),
    ) {
        let mut c = [0isize; MAX_AXES];
        let mut rest = center;
        for (a, slot) in c.iter_mut().enumerate().take(self.ndim) {
            *slot = (rest % self.dims[a]) as isize;
            rest /= self.dims[a];
        }
        f[center] = f[center].op::<ADD>(self.self_term);
        touched(center, center + 1);
        let nx = self.dims[0] as isize;
        for g in &self.groups {
            'rows: for row in &g.rows {
                let mut base = 0usize;
                #[allow(clippy::needless_range_loop)] // four parallel per-axis arrays
                for a in 1..self.ndim {
                    let n = self.dims[a] as isize;
                    let mut p = c[a] + row.offs[a] as isize;
                    if p < 0 {
                        if !self.toroidal[a] {
                            continue 'rows;
                        }
                        p += n;
                    } else if p >= n {
                        if !self.toroidal[a] {
                            continue 'rows;
                        }
                        p -= n;
                    }
                    base += p as usize * self.strides[a];
                }
                let w = &g.pool[row.start..row.start + g.x_len];
                if !g.has_x {
                    let i = base + c[0] as usize;
                    f[i] = f[i].op::<ADD>(w[0]);
                    touched(i, i + 1);
                    continue;
                }
                let x0 = c[0] + g.x_lo as isize;
                let x1 = x0 + g.x_len as isize; // exclusive
                // Middle part, inside the axis.
                let m0 = x0.max(0);
                let m1 = x1.min(nx);
                if m1 > m0 {
                    let s = base + m0 as usize;
                    let len = (m1 - m0) as usize;
                    add_run::<ADD, T>(&mut f[s..s + len], &w[(m0 - x0) as usize..][..len]);
                    touched(s, s + len);
                }
                if self.toroidal[0] {
                    if x0 < 0 {
                        let len = (-x0) as usize;
                        let s = base + (nx + x0) as usize;
                        add_run::<ADD, T>(&mut f[s..s + len], &w[..len]);
                        touched(s, s + len);
                    }
                    if x1 > nx {
                        let len = (x1 - nx) as usize;
                        add_run::<ADD, T>(
                            &mut f[base..base + len],
                            &w[(nx - x0) as usize..][..len],
                        );
                        touched(base, base + len);
                    }
                }
            }
        }
    }
}

/// A per-cell value that kernel weights are added to.
pub(crate) trait Energy: Copy {
    /// `self ± w`.
    fn op<const ADD: bool>(self, w: u32) -> Self;
}

impl Energy for u32 {
    #[inline(always)]
    fn op<const ADD: bool>(self, w: u32) -> Self {
        if ADD {
            self.wrapping_add(w)
        } else {
            self.wrapping_sub(w)
        }
    }
}

/// Packed search keys hold the energy (or its complement) in bits 32..63.
impl Energy for u64 {
    #[inline(always)]
    fn op<const ADD: bool>(self, w: u32) -> Self {
        let w = (w as u64) << 32;
        if ADD {
            self.wrapping_add(w)
        } else {
            self.wrapping_sub(w)
        }
    }
}

#[inline(always)]
fn add_run<const ADD: bool, T: Energy>(dst: &mut [T], w: &[u32]) {
    for (d, &k) in dst.iter_mut().zip(w) {
        *d = d.op::<ADD>(k);
    }
}
