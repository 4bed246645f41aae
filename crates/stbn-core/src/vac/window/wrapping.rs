//! The wrapping path of an update's plan: windows that leave the shape on some axis.

use super::{Run, Scratch, Window};
use crate::MAX_AXES;
use crate::vac::simd::Isa;
use crate::vac::wrap::OFF_AXIS;

impl Window {
    /// [`Window::plan`] for the groups whose window leaves the shape on some axis.
    #[cold]
    #[inline(never)]
    pub(super) fn plan_wrapping(
        &self,
        isa: impl Isa,
        f: &[u32],
        center: usize,
        c: &[isize; MAX_AXES],
        parity: Option<usize>,
        scratch: &mut Scratch,
    ) {
        // Where each axis's offsets for this centre start in the wrap table.
        let mut at = [0usize; MAX_AXES];
        for a in 1..self.ndim {
            at[a] = self.wrap.start(a, c[a] as usize);
        }
        let runs = &mut scratch.runs;
        let mut push = |run: Run| {
            run.prefetch(isa, f);
            runs.push(run);
        };
        let nx = self.dims[0] as isize;
        for g in &self.groups {
            if self.rows_fixed(g, c) {
                continue; // planned by the caller
            }
            if let Some(t) = &g.combos {
                let k = self.wrap.combo(t, &g.axes, c) * g.rows.len();
                let r = g.range(parity);
                let offs = &t.offsets[k + r.start..k + r.end];
                for (row, &d) in g.rows[r].iter().zip(offs) {
                    if d != OFF_AXIS {
                        push(Run {
                            start: (center as isize + d) as usize,
                            len: 1,
                            w: row.start,
                            lanes: 0,
                        });
                    }
                }
                continue;
            }
            'rows: for row in &g.rows[g.range(parity)] {
                let mut base = center as isize;
                for (j, &a) in g.axes.iter().enumerate() {
                    let d = self.wrap.offset(at[a] + row.at[j] as usize);
                    if d == OFF_AXIS {
                        continue 'rows;
                    }
                    base += d;
                }
                if !g.has_x {
                    push(Run {
                        start: base as usize,
                        len: 1,
                        w: row.start,
                        lanes: 0,
                    });
                    continue;
                }
                let x0 = c[0] + g.x_lo;
                let x1 = x0 + g.x_len as isize; // exclusive
                let row0 = base - c[0]; // the row's cell at x = 0
                if x0 >= 0 && x1 <= nx {
                    push(Run {
                        start: (row0 + x0) as usize,
                        len: g.x_len,
                        w: row.start,
                        lanes: g.x_pad,
                    });
                    continue;
                }
                if g.circle {
                    push(self.circle(row0 as usize, x0, row));
                    continue;
                }
                // Middle part, inside the axis.
                let m0 = x0.max(0);
                let m1 = x1.min(nx);
                if m1 > m0 {
                    push(Run {
                        start: (row0 + m0) as usize,
                        len: (m1 - m0) as usize,
                        w: row.start + (m0 - x0) as usize,
                        lanes: 0,
                    });
                }
                if self.toroidal[0] {
                    let row0 = row0 as usize;
                    if x0 < 0 {
                        push(Run {
                            start: row0 + (nx + x0) as usize,
                            len: (-x0) as usize,
                            w: row.start,
                            lanes: 0,
                        });
                    }
                    if x1 > nx {
                        push(Run {
                            start: row0,
                            len: (x1 - nx) as usize,
                            w: row.start + (nx - x0) as usize,
                            lanes: 0,
                        });
                    }
                }
            }
        }
    }
}
