//! Stochastic transparency (supplement §3.1): a surface of opacity α over a background is
//! kept where the pixel's value is below α, so the expected image is the alpha blend.

use ndarray::{Array2, Array3, ArrayView3, ArrayViewMut3};

use crate::image::background;
use crate::render::plane;
use crate::{Image, Opacity, Reads, Renderer};

/// The surface's gray level.
const SURFACE: f32 = 0.9;

/// The transparency renderer.
pub(crate) struct Transparency {
    alpha: Array2<f32>,
    background: Image,
    truth: Image,
}

impl Transparency {
    pub fn new(w: usize, h: usize, opacity: Opacity) -> Self {
        let alpha = Array2::from_shape_fn((h, w), |(_, x)| match opacity {
            Opacity::Constant(a) => a as f32,
            Opacity::Gradient => (x as f32 + 0.5) / w as f32,
        });
        let background = background(w, h);
        let truth = Array3::from_shape_fn((1, h, w), |(_, y, x)| {
            let a = alpha[[y, x]];
            a * SURFACE + (1.0 - a) * background[[0, y, x]]
        });
        Self {
            alpha,
            background,
            truth,
        }
    }
}

impl Renderer for Transparency {
    fn reads(&self) -> Reads {
        Reads::Scalars {
            per_pixel: 1,
            spread: stbn_core::Spread::R2,
        }
    }

    fn truth(&self) -> &Image {
        &self.truth
    }

    fn render(&self, values: ArrayView3<f32>, mut out: ArrayViewMut3<f32>) {
        let v = plane(&values, 0);
        ndarray::Zip::from(out.index_axis_mut(ndarray::Axis(0), 0))
            .and(&v)
            .and(&self.alpha)
            .and(self.background.index_axis(ndarray::Axis(0), 0))
            .for_each(|o, &v, &a, &b| *o = if v < a { SURFACE } else { b });
    }
}
