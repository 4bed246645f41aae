//! stbn masks in a GPU pipeline. The shader snippets that read our textures live here as
//! files, so that docs/formats.md quotes them word for word and the tests compile them: the
//! WGSL one with naga (wgpu's front end), the GLSL and HLSL ones with glslangValidator.

/// WGSL functions that read a mask from a 3D texture or a 2D array, and decode vectors.
pub const WGSL: &str = include_str!("../shaders/stbn.wgsl");
/// The GLSL reading function (a `sampler3D` of R8).
pub const GLSL: &str = include_str!("../shaders/stbn.glsl");
/// The cosine-weighted hemisphere direction of a pixel's two values (the AO scene's map).
pub const HEMISPHERE: &str = include_str!("../shaders/hemisphere.wgsl");
/// The HLSL reading function (a `Texture3D<float>` of R8_UNORM).
pub const HLSL: &str = include_str!("../shaders/stbn.hlsl");

mod gpu;

pub use gpu::{Gpu, GpuError, MaskTexture};
mod render;

pub use render::{Readback, Scene, Settings};
