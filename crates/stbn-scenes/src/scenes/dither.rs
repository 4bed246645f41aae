//! Dithering before quantization (supplement §2.2, §3.2, §3.5 fig. 8): each channel c becomes
//! ⌊c·L + v⌋ / L with one value per channel read at R2 offsets, so the expected image is the
//! unquantized one. The albedo variant quantizes to 2 bits and is measured after a denoiser.

use ndarray::{ArrayView3, ArrayViewMut3, Axis, Zip};
use stbn_analysis::GaussianBlur;

use crate::image::{albedo, hstack, picture, to_srgb8, vstack};
use crate::render::fill_values;
use crate::{Image, Picture, Reads, Renderer, SceneConfig, SceneError, Source};

/// The quantizing renderer.
pub(crate) struct Quantize {
    truth: Image,
    /// Steps above 0: 1 for 1 bit, 3 for 2 bits.
    levels: f32,
    denoise: bool,
}

impl Quantize {
    /// The picture at 1 bit per channel (8 colours).
    pub fn dither(w: usize, h: usize) -> Self {
        Self {
            truth: picture(w, h),
            levels: 1.0,
            denoise: false,
        }
    }

    /// The G-buffer albedo at 2 bits per channel, measured after the denoiser too.
    pub fn albedo(w: usize, h: usize) -> Self {
        Self {
            truth: albedo(w, h),
            levels: 3.0,
            denoise: true,
        }
    }
}

impl Renderer for Quantize {
    fn reads(&self) -> Reads {
        Reads::Scalars {
            per_pixel: 3,
            spread: stbn_core::Spread::R2,
        }
    }

    fn truth(&self) -> &Image {
        &self.truth
    }

    fn render(&self, values: ArrayView3<f32>, mut out: ArrayViewMut3<f32>) {
        let l = self.levels;
        for ((mut o, v), c) in out
            .axis_iter_mut(Axis(0))
            .zip(values.axis_iter(Axis(0)))
            .zip(self.truth.axis_iter(Axis(0)))
        {
            Zip::from(&mut o)
                .and(&v)
                .and(&c)
                .for_each(|o, &v, &c| *o = ((c * l + v).floor() / l).min(1.0));
        }
    }

    fn denoised(&self) -> bool {
        self.denoise
    }
}

/// Fig. 2: frame 1 dithered with white noise and with STBN, raw (top) and blurred (bottom),
/// for the noises of the run named white and stbn (whichever are present).
pub(crate) fn blurred_comparison(
    sources: &[Source],
    config: &SceneConfig,
    blur: &GaussianBlur,
) -> Result<Option<Picture>, SceneError> {
    let (w, h) = config.size;
    let scene = Quantize::dither(w, h);
    let mut raw = Vec::new();
    let mut blurred = Vec::new();
    let mut values = ndarray::Array3::zeros((3, h, w));
    let mut buf = Vec::new();
    let mut tmp = Vec::new();
    for s in sources
        .iter()
        .filter(|s| matches!(s.name(), "white" | "stbn"))
    {
        fill_values(s, scene.reads(), config.first_frame, &mut values, &mut buf);
        let mut img = Image::zeros((3, h, w));
        scene.render(values.view(), img.view_mut());
        let mut b = Image::zeros((3, h, w));
        for (src, mut dst) in img.axis_iter(Axis(0)).zip(b.axis_iter_mut(Axis(0))) {
            let src = src.as_standard_layout().to_owned();
            let mut out = vec![0f32; w * h];
            blur.apply(src.as_slice().expect("standard"), &mut out, w, h, &mut tmp);
            dst.assign(&ndarray::ArrayView2::from_shape((h, w), &out).expect("w×h"));
        }
        raw.push((w, h, to_srgb8(img.view())));
        blurred.push((w, h, to_srgb8(b.view())));
    }
    if raw.is_empty() {
        return Ok(None);
    }
    let (tw, th, top) = hstack(&raw, 4);
    let (bw, bh, bottom) = hstack(&blurred, 4);
    let (width, height, rgb) = vstack(&[(tw, th, top), (bw, bh, bottom)], 4);
    Ok(Some(Picture {
        name: "fig2_white_vs_blue".into(),
        width,
        height,
        rgb,
    }))
}
