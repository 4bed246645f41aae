//! Which memory layout a void-and-cluster run works in: the shape's order, or another axis
//! laid out first where that makes each row of the update window a long contiguous run.

use crate::Shape;
use crate::kernel::Kernel;
use crate::vac::LEAF;
use crate::vac::simd::LANES;

/// The memory layout a void-and-cluster run works in. The ranks are the same in either.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Layout {
    /// Another axis first where the kernel's window covers more than half of that toroidal
    /// axis and the update then visits at most half as many rows (filter-adapted product
    /// kernels, whose EMA reaches every frame); else the shape's order.
    #[default]
    Auto,
    /// The shape's order, x first, always (for comparisons).
    Shape,
}

/// Rows (runs of cells along the first axis) an update visits if `first` is laid out first.
fn rows_with_first(kernel: &Kernel, first: usize) -> usize {
    kernel
        .groups
        .iter()
        .map(|g| {
            let cells: usize = g.ranges.iter().map(|r| r.len()).product();
            match g.axes.iter().position(|&a| a == first) {
                Some(p) => cells / g.ranges[p].len(),
                None => cells,
            }
        })
        .sum()
}

/// The axis to lay out first, if not x: a toroidal one of whole vectors (and whole tree
/// blocks where x is) that a window covers more than half of, so that rows along it run the
/// whole axis, with at most half the rows of x.
pub(crate) fn first_axis(shape: &Shape, kernel: &Kernel, layout: Layout) -> Option<usize> {
    if layout == Layout::Shape {
        return None;
    }
    let dims = shape.dims();
    let most = |a: usize| {
        shape.toroidal()[a]
            && kernel.groups.iter().any(|g| {
                g.axes
                    .iter()
                    .zip(&g.ranges)
                    .any(|(&b, r)| b == a && 2 * r.len() > dims[a])
            })
    };
    let rows_x = rows_with_first(kernel, 0);
    (1..shape.ndim())
        .filter(|&a| {
            most(a)
                && dims[a].is_multiple_of(LANES)
                && (dims[a].is_multiple_of(LEAF) || !dims[0].is_multiple_of(LEAF))
                && 2 * rows_with_first(kernel, a) <= rows_x
        })
        .min_by_key(|&a| rows_with_first(kernel, a))
}
