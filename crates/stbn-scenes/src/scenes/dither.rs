//! Dithering before quantization (supplement §2.2, §3.2, §3.5 fig. 8): each channel c becomes
//! ⌊c·L + v⌋ / L with one value per channel read at R2 offsets, so the expected image is the
//! unquantized one. The albedo variant quantizes to 2 bits and is measured after a denoiser.

use ndarray::{ArrayView3, ArrayViewMut3, Axis, Zip};

use crate::image::{albedo, hstack, picture, to_srgb8, vstack};
use crate::render::{Run, fill_values};
use crate::{
    Extras, Image, NoiseKind, NoiseReport, Picture, Reads, Renderer, Rendering, Scene,
    SceneConfig, SceneError,
};

/// Three scalars per pixel per frame, one per channel, at R2 offsets.
pub(crate) const THREE_SCALARS: Reads = Reads::Scalars {
    per_pixel: 3,
    spread: stbn_core::Spread::R2,
};

/// RGB dithering to 1 bit per channel (§2.2 fig. 2, §3.2 fig. 5).
pub struct Dither;

impl Scene for Dither {
    fn name(&self) -> &'static str {
        "dither"
    }

    fn description(&self) -> &'static str {
        "a colour picture dithered to 1 bit per channel; truth the picture (§2.2 fig. 2, §3.2 fig. 5)"
    }

    fn reads(&self) -> &'static [Reads] {
        &[THREE_SCALARS]
    }

    fn default_noises(&self) -> Vec<NoiseKind> {
        super::transparency::Transparency.default_noises()
    }

    fn rendering(&self, config: &SceneConfig) -> Rendering {
        let (w, h) = config.size;
        Quantize::rendering(picture(w, h), 1.0)
    }

    fn extras(&self, run: &Run<'_>, _: &[NoiseReport]) -> Result<Extras, SceneError> {
        Ok(Extras {
            pictures: blurred_comparison(run)?
                .into_iter()
                .collect(),
            ..Extras::default()
        })
    }
}

/// The quantizing renderer.
pub(crate) struct Quantize {
    /// The unquantized colours.
    colour: Image,
    /// Steps above 0: 1 for 1 bit, 3 for 2 bits.
    levels: f32,
}

impl Quantize {
    /// `colour` quantized to `levels` steps above 0 per channel; its truth is `colour`.
    pub fn rendering(colour: Image, levels: f32) -> Rendering {
        Rendering::new(colour.clone(), Self { colour, levels })
    }

    /// The G-buffer albedo at 2 bits per channel.
    pub fn albedo(w: usize, h: usize) -> Rendering {
        Self::rendering(albedo(w, h), 3.0)
    }
}

impl Renderer for Quantize {
    fn render(&self, values: ArrayView3<f32>, mut out: ArrayViewMut3<f32>) {
        let l = self.levels;
        for ((mut o, v), c) in out
            .axis_iter_mut(Axis(0))
            .zip(values.axis_iter(Axis(0)))
            .zip(self.colour.axis_iter(Axis(0)))
        {
            Zip::from(&mut o)
                .and(&v)
                .and(&c)
                .for_each(|o, &v, &c| *o = ((c * l + v).floor() / l).min(1.0));
        }
    }
}

/// Fig. 2: frame 1 dithered with white noise and with STBN, raw (top) and blurred (bottom),
/// for the noises of the run named white and stbn (whichever are present).
fn blurred_comparison(run: &Run<'_>) -> Result<Option<Picture>, SceneError> {
    let (config, blur) = (run.config, run.blur);
    let (w, h) = config.size;
    let mut raw = Vec::new();
    let mut blurred = Vec::new();
    let mut values = ndarray::Array3::zeros((3, h, w));
    let mut buf = Vec::new();
    let mut tmp = Vec::new();
    for s in run
        .sources
        .iter()
        .filter(|s| matches!(s.name(), "white" | "stbn"))
    {
        fill_values(s, run.reads, config.first_frame, &mut values, &mut buf);
        let mut img = Image::zeros((3, h, w));
        run.rendering.renderer.render(values.view(), img.view_mut());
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
