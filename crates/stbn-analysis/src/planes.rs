//! Strided views of an N-D mask: the lines along one axis and the planes spanned by two.

use crate::AnalysisError;

/// The cells of a mask seen as many copies of a 1-D line or 2-D plane over chosen axes.
#[derive(Debug, Clone)]
pub(crate) struct Section {
    /// Sizes of the chosen axes (1 or 2).
    pub(crate) sizes: Vec<usize>,
    /// Strides of the chosen axes in the flat array.
    pub(crate) strides: Vec<usize>,
    /// Flat index of the first cell of each copy (chosen coordinates all 0).
    pub(crate) bases: Vec<usize>,
}

impl Section {
    /// Lines or planes over `axes` of a mask of `dims` (x first, x fastest).
    pub(crate) fn new(dims: &[usize], axes: &[usize]) -> Result<Self, AnalysisError> {
        for (i, &a) in axes.iter().enumerate() {
            if a >= dims.len() || axes[..i].contains(&a) {
                return Err(AnalysisError::Axes {
                    axes: axes.to_vec(),
                    ndim: dims.len(),
                });
            }
        }
        let mut strides_all = Vec::with_capacity(dims.len());
        let mut s = 1;
        for &d in dims {
            strides_all.push(s);
            s *= d;
        }
        let mut bases = vec![0usize];
        for (a, &d) in dims.iter().enumerate() {
            if axes.contains(&a) {
                continue;
            }
            let stride = strides_all[a];
            bases = (0..d)
                .flat_map(|i| bases.iter().map(move |&b| b + i * stride))
                .collect();
        }
        bases.sort_unstable();
        Ok(Self {
            sizes: axes.iter().map(|&a| dims[a]).collect(),
            strides: axes.iter().map(|&a| strides_all[a]).collect(),
            bases,
        })
    }

    /// Copies the cells of copy `base` into `out`, first chosen axis fastest.
    pub(crate) fn gather(&self, values: &[f32], base: usize, out: &mut Vec<f32>) {
        out.clear();
        match self.sizes[..] {
            [n] => out.extend((0..n).map(|i| values[base + i * self.strides[0]])),
            [w, h] => {
                for y in 0..h {
                    let row = base + y * self.strides[1];
                    out.extend((0..w).map(|x| values[row + x * self.strides[0]]));
                }
            }
            _ => unreachable!("sections have 1 or 2 axes"),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn planes_cover_every_cell_once() {
        let dims = [3, 4, 5, 2];
        let values: Vec<f32> = (0..120).map(|i| i as f32).collect();
        for axes in [[0, 1], [0, 2], [1, 2], [2, 3], [3, 0]] {
            let s = Section::new(&dims, &axes).unwrap();
            let mut seen = vec![0; 120];
            let mut buf = Vec::new();
            for &b in &s.bases {
                s.gather(&values, b, &mut buf);
                assert_eq!(buf.len(), s.sizes.iter().product::<usize>());
                for &v in &buf {
                    seen[v as usize] += 1;
                }
            }
            assert!(seen.iter().all(|&c| c == 1), "{axes:?}");
        }
        // The XZ plane at y = 1, w = 0: x fastest, then z.
        let s = Section::new(&dims, &[0, 2]).unwrap();
        let mut buf = Vec::new();
        s.gather(&values, s.bases[1], &mut buf);
        assert_eq!(&buf[..4], &[3.0, 4.0, 5.0, 15.0]);
    }

    #[test]
    fn bad_axes_are_refused() {
        assert!(Section::new(&[4, 4], &[0, 2]).is_err());
        assert!(Section::new(&[4, 4], &[1, 1]).is_err());
    }
}
