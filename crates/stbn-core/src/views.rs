//! Masks as `ndarray` views (design notes §12): standard layout with axes (…, z, y, x) and,
//! for vectors, a trailing channel axis — the order numpy users get from `np.load` and
//! engines store slices in. Our buffers are x fastest, so every view is zero-copy.

use ndarray::{ArrayViewD, IxDyn};

use crate::{Ranks, ScalarMask, VectorMask};

/// The axis sizes in ndarray order: the last axis first, x last.
fn reversed(dims: &[usize]) -> Vec<usize> {
    dims.iter().rev().copied().collect()
}

impl ScalarMask {
    /// The values as an array of axes (…, z, y, x), sharing this mask's buffer.
    pub fn view(&self) -> ArrayViewD<'_, f32> {
        ArrayViewD::from_shape(IxDyn(&reversed(self.dims())), self.values())
            .expect("the buffer holds one value per cell")
    }
}

impl VectorMask {
    /// The values as an array of axes (…, z, y, x, channel), sharing this mask's buffer.
    pub fn view(&self) -> ArrayViewD<'_, f32> {
        let mut shape = reversed(self.dims());
        shape.push(self.channels());
        ArrayViewD::from_shape(IxDyn(&shape), self.values())
            .expect("the buffer holds channels values per cell")
    }
}

impl Ranks {
    /// The ranks as an array of axes (…, z, y, x), sharing this buffer.
    pub fn view(&self) -> ArrayViewD<'_, u32> {
        ArrayViewD::from_shape(IxDyn(&reversed(self.shape().dims())), self.as_slice())
            .expect("one rank per cell")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Silent, VoidAndClusterBuilder};

    #[test]
    fn views_are_zero_copy_and_index_as_numpy_does() {
        let m = ScalarMask::new(&[4, 3, 2], (0..24).map(|i| i as f32).collect()).unwrap();
        let v = m.view();
        assert_eq!(v.shape(), &[2, 3, 4]);
        assert_eq!(v.as_ptr(), m.values().as_ptr());
        assert!(v.is_standard_layout());
        // (z, y, x) = (1, 2, 3) is cell x + 4·(y + 3·z) = 23.
        assert_eq!(v[[1, 2, 3]], 23.0);
        assert_eq!(v[[0, 1, 0]], m.at(0, 1, 0));
        let vm = VectorMask::new(&[2, 1], 3, (0..6).map(|i| i as f32).collect()).unwrap();
        let vv = vm.view();
        assert_eq!(vv.shape(), &[1, 2, 3]);
        assert_eq!(vv.as_ptr(), vm.values().as_ptr());
        assert_eq!(vv[[0, 1, 2]], 5.0);
        let r = VoidAndClusterBuilder::new(&[5, 4, 3])
            .build()
            .unwrap()
            .generate(&mut Silent)
            .unwrap();
        let rv = r.view();
        assert_eq!(rv.shape(), &[3, 4, 5]);
        assert_eq!(rv.as_ptr(), r.as_slice().as_ptr());
        assert_eq!(rv[[2, 3, 4]], r.as_slice()[59]);
    }
}
