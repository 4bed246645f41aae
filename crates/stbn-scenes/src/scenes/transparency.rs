//! Stochastic transparency (supplement §3.1): a surface of opacity α over a background is
//! kept where the pixel's value is below α, so the expected image is the alpha blend.

use ndarray::{Array2, Array3, ArrayView3, ArrayViewMut3};

use crate::image::background;
use crate::render::plane;
use crate::scene::ONE_SCALAR;
use crate::{Image, NoiseKind, Opacity, Reads, Renderer, Rendering, Scene, SceneConfig};

/// The surface's gray level.
const SURFACE: f32 = 0.9;

/// Stochastic transparency (§3.1, figs 3–4).
pub struct Transparency;

impl Scene for Transparency {
    fn name(&self) -> &'static str {
        "transparency"
    }

    fn description(&self) -> &'static str {
        "stochastic transparency: keep the surface where value < α (0.9); truth the alpha blend (§3.1, figs 3-4)"
    }

    fn reads(&self) -> &'static [Reads] {
        &[ONE_SCALAR]
    }

    fn default_noises(&self) -> Vec<NoiseKind> {
        use NoiseKind::*;
        vec![White, Independent2d, Golden, GoldenMod(None), Ign, BayerOffset, Stbn]
    }

    fn rendering(&self, config: &SceneConfig) -> Rendering {
        coverage(config.size, config.opacity)
    }
}

/// The transparency renderer: the surface where the value is below its opacity.
pub(crate) struct Coverage {
    alpha: Array2<f32>,
    background: Image,
}

/// The surface of `opacity` over the background at `w`×`h`, and its alpha blend.
pub(crate) fn coverage((w, h): (usize, usize), opacity: Opacity) -> Rendering {
    let alpha = Array2::from_shape_fn((h, w), |(_, x)| match opacity {
        Opacity::Constant(a) => a as f32,
        Opacity::Gradient => (x as f32 + 0.5) / w as f32,
    });
    let background = background(w, h);
    let truth = Array3::from_shape_fn((1, h, w), |(_, y, x)| {
        let a = alpha[[y, x]];
        a * SURFACE + (1.0 - a) * background[[0, y, x]]
    });
    Rendering::new(truth, Coverage { alpha, background })
}

impl Renderer for Coverage {
    fn render(&self, values: ArrayView3<f32>, mut out: ArrayViewMut3<f32>) {
        let v = plane(&values, 0);
        ndarray::Zip::from(out.index_axis_mut(ndarray::Axis(0), 0))
            .and(&v)
            .and(&self.alpha)
            .and(self.background.index_axis(ndarray::Axis(0), 0))
            .for_each(|o, &v, &a, &b| *o = if v < a { SURFACE } else { b });
    }
}
