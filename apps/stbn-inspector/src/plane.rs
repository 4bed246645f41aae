//! Pure logic of the slice view: which plane of an N-D mask is shown, extracting it, and
//! turning values into pixels. No egui here, so it is unit-tested directly.

/// Which two axes are shown and where the others are fixed.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Plane {
    /// Horizontal and vertical axis.
    pub axes: [usize; 2],
    /// Index along every axis (the shown axes' entries are ignored).
    pub fixed: Vec<usize>,
}

impl Plane {
    /// X horizontal, Y vertical, every other axis at 0; a 1-D mask shows x against nothing.
    pub fn default_for(dims: &[usize]) -> Self {
        Self {
            axes: [0, if dims.len() > 1 { 1 } else { 0 }],
            fixed: vec![0; dims.len()],
        }
    }

    /// Makes the plane valid for `dims`: distinct axes in range, indices clamped.
    pub fn fit(&mut self, dims: &[usize]) {
        let n = dims.len();
        self.fixed.resize(n, 0);
        for (f, &d) in self.fixed.iter_mut().zip(dims) {
            *f = (*f).min(d - 1);
        }
        if self.axes[0] >= n {
            self.axes[0] = 0;
        }
        if self.axes[1] >= n || (self.axes[1] == self.axes[0] && n > 1) {
            self.axes[1] = (0..n).find(|&a| a != self.axes[0]).unwrap_or(0);
        }
    }

    /// Axes that get a slider.
    pub fn slider_axes(&self, ndim: usize) -> Vec<usize> {
        (0..ndim).filter(|a| !self.axes.contains(a)).collect()
    }
}

/// The flat cell indices of the shown plane, row by row, with its width and height (the
/// same cells, in the same order, as [`extract`]).
pub fn plane_cells(dims: &[usize], plane: &Plane) -> (usize, usize, Vec<usize>) {
    let [a, b] = plane.axes;
    let mut strides = vec![1usize; dims.len()];
    for k in 1..dims.len() {
        strides[k] = strides[k - 1] * dims[k - 1];
    }
    let base: usize = (0..dims.len())
        .filter(|k| !plane.axes.contains(k))
        .map(|k| plane.fixed[k] * strides[k])
        .sum();
    let (w, h) = (dims[a], if a == b { 1 } else { dims[b] });
    let mut cells = Vec::with_capacity(w * h);
    for y in 0..h {
        for x in 0..w {
            let yb = if a == b { 0 } else { y * strides[b] };
            cells.push(base + x * strides[a] + yb);
        }
    }
    (w, h, cells)
}

/// The shown plane as (width, height, values row by row), cut by stbn-analysis's
/// [`MaskView::plane`](stbn_analysis::MaskView::plane).
pub fn extract(dims: &[usize], values: &[f32], plane: &Plane) -> (usize, usize, Vec<f32>) {
    stbn_analysis::MaskView::new(dims, values)
        .expect("values of the mask's own shape")
        .plane(plane.axes, &plane.fixed)
}

/// Gray pixels (RGBA) for values in [0, 1); NaN (not yet ranked) shows dark blue. With a
/// threshold, cells below it are black points on white.
pub fn to_rgba(values: &[f32], threshold: Option<f32>) -> Vec<[u8; 4]> {
    values
        .iter()
        .map(|&v| {
            if v.is_nan() {
                return [20, 24, 60, 255];
            }
            let g = match threshold {
                Some(t) => {
                    if v < t {
                        0
                    } else {
                        255
                    }
                }
                None => (v.clamp(0.0, 1.0) * 255.0).round() as u8,
            };
            [g, g, g, 255]
        })
        .collect()
}

/// The image repeated 2×2, to check that the tile is seamless.
pub fn tile_2x2<T: Copy>(w: usize, h: usize, px: &[T]) -> (usize, usize, Vec<T>) {
    let mut out = Vec::with_capacity(4 * w * h);
    for y in 0..2 * h {
        let row = &px[(y % h) * w..(y % h + 1) * w];
        out.extend_from_slice(row);
        out.extend_from_slice(row);
    }
    (2 * w, 2 * h, out)
}

/// Pixels of the live plane `cells` of the ranks so far (u32::MAX = not yet ranked), dark
/// blue where unranked: the pattern (ranked cells white), or the ranks as grey levels
/// from near black (rank 0) to white (the highest rank of the plane so far).
pub fn live_pixels(ranks: &[u32], cells: &[usize], grey: bool) -> Vec<[u8; 4]> {
    const UNRANKED: [u8; 4] = [20, 24, 60, 255];
    let top = cells
        .iter()
        .map(|&c| ranks[c])
        .filter(|&r| r != u32::MAX)
        .max()
        .unwrap_or(0) as f64;
    cells
        .iter()
        .map(|&c| match ranks[c] {
            u32::MAX => UNRANKED,
            _ if !grey => [255, 255, 255, 255],
            r => {
                let g = ((r as f64 + 0.5) / (top + 1.0) * 255.0).round() as u8;
                [g, g, g, 255]
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn plane_cells_are_the_cells_extract_cuts() {
        let dims = [4usize, 3, 5, 2];
        let values: Vec<f32> = (0..120).map(|i| i as f32).collect();
        for axes in [[0, 1], [2, 3], [3, 0], [1, 2]] {
            let plane = Plane {
                axes,
                fixed: vec![1, 2, 3, 1],
            };
            let (w, h, v) = extract(&dims, &values, &plane);
            let (w2, h2, cells) = plane_cells(&dims, &plane);
            assert_eq!((w, h), (w2, h2), "{axes:?}");
            let from_cells: Vec<f32> = cells.iter().map(|&c| values[c]).collect();
            assert_eq!(v, from_cells, "{axes:?}");
        }
    }

    #[test]
    fn extracts_any_plane_of_a_4d_mask() {
        let dims = [3, 2, 4, 2];
        let values: Vec<f32> = (0..48).map(|i| i as f32).collect();
        let mut p = Plane::default_for(&dims);
        p.fixed = vec![0, 0, 1, 1];
        let (w, h, v) = extract(&dims, &values, &p);
        assert_eq!((w, h), (3, 2));
        assert_eq!(v, [30.0, 31.0, 32.0, 33.0, 34.0, 35.0]);
        // XZ at y = 1, w = 0: x across, z down.
        p.axes = [0, 2];
        p.fixed = vec![0, 1, 0, 0];
        let (w, h, v) = extract(&dims, &values, &p);
        assert_eq!((w, h), (3, 4));
        assert_eq!(&v[..4], &[3.0, 4.0, 5.0, 9.0]);
        // Z across, W down at x = 2, y = 0.
        p.axes = [2, 3];
        p.fixed = vec![2, 0, 0, 0];
        let (_, _, v) = extract(&dims, &values, &p);
        assert_eq!(v, [2.0, 8.0, 14.0, 20.0, 26.0, 32.0, 38.0, 44.0]);
        assert_eq!(p.slider_axes(4), vec![0, 1]);
    }

    #[test]
    fn fitting_repairs_stale_planes() {
        let mut p = Plane {
            axes: [3, 3],
            fixed: vec![9, 9, 9, 9],
        };
        p.fit(&[4, 5, 6]);
        assert_eq!(p.axes, [0, 1]);
        assert_eq!(p.fixed, vec![3, 4, 5]);
        let mut q = Plane::default_for(&[7]);
        q.fit(&[7]);
        let (w, h, v) = extract(&[7], &[0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0], &q);
        assert_eq!((w, h, v.len()), (7, 1, 7));
    }

    #[test]
    fn colours_thresholds_and_tiling() {
        assert_eq!(
            to_rgba(&[0.0, 0.999, f32::NAN], None)[..2],
            [[0, 0, 0, 255], [255, 255, 255, 255]]
        );
        assert_eq!(to_rgba(&[f32::NAN], None)[0], [20, 24, 60, 255]);
        assert_eq!(
            to_rgba(&[0.05, 0.5], Some(0.1)),
            [[0, 0, 0, 255], [255, 255, 255, 255]]
        );
        let (w, h, t) = tile_2x2(2, 1, &[1, 2]);
        assert_eq!((w, h, t), (4, 2, vec![1, 2, 1, 2, 1, 2, 1, 2]));
        let ranks = [1, u32::MAX, 0, 3];
        let cells = [0, 1, 2, 3];
        let pattern = live_pixels(&ranks, &cells, false);
        assert_eq!(pattern[1], [20, 24, 60, 255]);
        assert_eq!((pattern[0], pattern[2]), ([255; 4], [255; 4]));
        // Grey: rank 0 dark, the plane's highest rank white, rank 1 between.
        let grey = live_pixels(&ranks, &cells, true);
        assert_eq!(
            grey.iter().map(|p| p[0]).collect::<Vec<_>>(),
            [96, 20, 32, 223]
        );
    }
}
