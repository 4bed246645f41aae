//! What every analysis reads: a [`MaskView`] — a [`ScalarMask`] or any `f32` ndarray view
//! with axes (…, z, y, x), e.g. an array from numpy or a sub-volume sliced out of a mask —
//! and the lines and planes of it that spectra average over, cut by ndarray.

use std::borrow::Cow;

use ndarray::{ArrayView, ArrayViewD, Dimension, IxDyn};

use crate::{AnalysisError, ScalarMask};

/// A mask as the analyses see it: axis sizes x first, values x fastest. Borrowed from a
/// [`ScalarMask`] or a standard-layout view; a view in any other layout (sliced, permuted,
/// Fortran order) is copied once into x-fastest order.
#[derive(Debug, Clone)]
pub struct MaskView<'a> {
    dims: Vec<usize>,
    values: Cow<'a, [f32]>,
}

impl<'a> From<&'a ScalarMask> for MaskView<'a> {
    fn from(mask: &'a ScalarMask) -> Self {
        MaskView {
            dims: mask.dims().to_vec(),
            values: Cow::Borrowed(mask.values()),
        }
    }
}

impl<'a> From<&'a MaskView<'a>> for MaskView<'a> {
    fn from(view: &'a MaskView<'a>) -> Self {
        MaskView {
            dims: view.dims.clone(),
            values: Cow::Borrowed(&view.values),
        }
    }
}

impl<'a, D: Dimension> TryFrom<ArrayView<'a, f32, D>> for MaskView<'a> {
    type Error = stbn_core::CoreError;

    /// An array of axes (…, z, y, x): 1 to 8 axes, none empty.
    fn try_from(view: ArrayView<'a, f32, D>) -> Result<Self, Self::Error> {
        let dims: Vec<usize> = view.shape().iter().rev().copied().collect();
        stbn_core::Shape::new(&dims)?;
        let values = match view.to_slice() {
            Some(s) => Cow::Borrowed(s),
            None => Cow::Owned(view.iter().copied().collect()),
        };
        Ok(MaskView { dims, values })
    }
}

impl<'a> MaskView<'a> {
    /// Borrows `values` (x fastest) as a mask of axis sizes `dims` (x first).
    pub fn new(dims: &[usize], values: &'a [f32]) -> Result<Self, AnalysisError> {
        let shape = stbn_core::Shape::new(dims).map_err(|e| AnalysisError::Shape(e.to_string()))?;
        if shape.cells() != values.len() {
            return Err(AnalysisError::Shape(format!(
                "{} values for shape {dims:?} of {} cells",
                values.len(),
                shape.cells()
            )));
        }
        Ok(MaskView {
            dims: dims.to_vec(),
            values: Cow::Borrowed(values),
        })
    }
}

impl MaskView<'_> {
    /// Axis sizes, x first.
    pub fn dims(&self) -> &[usize] {
        &self.dims
    }

    /// Values, x fastest.
    pub fn values(&self) -> &[f32] {
        &self.values
    }

    /// Cells per XY slice.
    pub fn slice_cells(&self) -> usize {
        self.dims.iter().take(2).product()
    }

    /// Number of XY slices (product of the axes after y; 1 for 2-D masks).
    pub fn slices(&self) -> usize {
        self.dims.iter().skip(2).product()
    }

    /// Whether the values are borrowed (no copy was made).
    pub fn is_borrowed(&self) -> bool {
        matches!(self.values, Cow::Borrowed(_))
    }

    /// The values as an ndarray view of axes (…, z, y, x).
    pub fn view(&self) -> ArrayViewD<'_, f32> {
        let shape: Vec<usize> = self.dims.iter().rev().copied().collect();
        ArrayViewD::from_shape(IxDyn(&shape), &self.values).expect("one value per cell")
    }

    /// The plane over `axes` (horizontal, vertical) through `at` (the index along every
    /// axis; the shown axes' entries are ignored), as (width, height, values row by row). With
    /// both axes the same, the line along it. ndarray fixes the other axes.
    pub fn plane(&self, axes: [usize; 2], at: &[usize]) -> (usize, usize, Vec<f32>) {
        let ndim = self.dims.len();
        let nd = |a: usize| ndim - 1 - a;
        let mut v = self.view();
        // Fix the other axes from the outermost ndarray axis in, so indices stay valid.
        for a in (0..ndim).filter(|a| !axes.contains(a)) {
            let i = at.get(a).copied().unwrap_or(0).min(self.dims[a] - 1);
            v.index_axis_inplace(ndarray::Axis(nd(a)), i);
        }
        let [ax, ay] = axes;
        if ax == ay {
            return (self.dims[ax], 1, v.iter().copied().collect());
        }
        // Two axes left, in ndarray order; rows must run along ay.
        if nd(ay) > nd(ax) {
            v.swap_axes(0, 1);
        }
        (self.dims[ax], self.dims[ay], v.iter().copied().collect())
    }

    /// Every line (one axis) or plane (two axes) over `axes`, as consecutive copies in one
    /// buffer, the first of `axes` fastest: ndarray permutes the other axes outward.
    /// Returns the sizes of `axes` and the buffer (borrowed when already in that order).
    pub(crate) fn sections(
        &self,
        axes: &[usize],
    ) -> Result<(Vec<usize>, Cow<'_, [f32]>), AnalysisError> {
        let ndim = self.dims.len();
        for (i, &a) in axes.iter().enumerate() {
            if a >= ndim || axes[..i].contains(&a) {
                return Err(AnalysisError::Axes {
                    axes: axes.to_vec(),
                    ndim,
                });
            }
        }
        // ndarray axis of mask axis a is ndim − 1 − a; the chosen axes go last, axes[0] last.
        let nd = |a: usize| ndim - 1 - a;
        let mut order: Vec<usize> = (0..ndim)
            .filter(|&k| !axes.iter().any(|&a| nd(a) == k))
            .collect();
        order.extend(axes.iter().rev().map(|&a| nd(a)));
        let permuted = self.view().permuted_axes(IxDyn(&order));
        let sizes = axes.iter().map(|&a| self.dims[a]).collect();
        let data = match permuted.to_slice() {
            Some(_) => Cow::Borrowed(self.values()),
            None => Cow::Owned(permuted.iter().copied().collect()),
        };
        Ok((sizes, data))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sections_cover_every_cell_once_in_order() {
        let dims = [3, 4, 5, 2];
        let m = ScalarMask::new(&dims, (0..120).map(|i| i as f32).collect()).unwrap();
        let v = MaskView::from(&m);
        for axes in [[0, 1], [0, 2], [1, 2], [2, 3], [3, 0]] {
            let (sizes, data) = v.sections(&axes).unwrap();
            let mut seen = vec![0; 120];
            for &x in data.iter() {
                seen[x as usize] += 1;
            }
            assert!(seen.iter().all(|&c| c == 1), "{axes:?}");
            assert_eq!(sizes, [dims[axes[0]], dims[axes[1]]]);
        }
        // XY planes need no copy; the XZ plane at y = 1, w = 0 is x fastest, then z.
        assert!(matches!(v.sections(&[0, 1]).unwrap().1, Cow::Borrowed(_)));
        let (_, xz) = v.sections(&[0, 2]).unwrap();
        assert_eq!(&xz[15..19], &[3.0, 4.0, 5.0, 15.0]);
        assert!(v.sections(&[0, 4]).is_err());
        assert!(v.sections(&[1, 1]).is_err());
    }

    #[test]
    fn ndarray_views_are_borrowed_when_standard_and_copied_otherwise() {
        let m = ScalarMask::new(&[4, 3, 2], (0..24).map(|i| i as f32).collect()).unwrap();
        let a = m.view();
        let v = MaskView::try_from(a.view()).unwrap();
        assert!(v.is_borrowed());
        assert_eq!(v.values().as_ptr(), m.values().as_ptr());
        assert_eq!(v.dims(), m.dims());
        // Frames 0..1 of y = 1 row only: a sliced, non-contiguous view.
        let row = a.slice(ndarray::s![.., 1..2, ..]);
        let r = MaskView::try_from(row).unwrap();
        assert!(!r.is_borrowed());
        assert_eq!(r.dims(), [4, 1, 2]);
        assert_eq!(r.values(), [4.0, 5.0, 6.0, 7.0, 16.0, 17.0, 18.0, 19.0]);
        let empty = ndarray::Array2::<f32>::zeros((0, 3));
        assert!(MaskView::try_from(empty.view()).is_err());
    }
}
