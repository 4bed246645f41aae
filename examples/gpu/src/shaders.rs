//! The shader sources, as files under `shaders/`: docs/formats.md quotes the snippets word
//! for word and the tests compile them.

/// WGSL functions that read a mask from a 3D texture or a 2D array, and decode vectors.
pub const WGSL: &str = include_str!("../shaders/stbn.wgsl");
/// The GLSL reading function (a `sampler3D` of R8).
pub const GLSL: &str = include_str!("../shaders/stbn.glsl");
/// The HLSL reading function (a `Texture3D<float>` of R8_UNORM).
pub const HLSL: &str = include_str!("../shaders/stbn.hlsl");
/// The cosine-weighted hemisphere direction of a pixel's two values (the AO scene's map).
pub const HEMISPHERE: &str = include_str!("../shaders/hemisphere.wgsl");
/// What every scene shader shares: bindings, the mask read, the mean and EMA.
pub(crate) const FRAME: &str = include_str!("../shaders/frame.wgsl");
/// Stochastic transparency.
pub(crate) const TRANSPARENCY: &str = include_str!("../shaders/transparency.wgsl");
/// Ambient occlusion.
pub(crate) const AO: &str = include_str!("../shaders/ao.wgsl");
/// The window's view of the EMA.
pub(crate) const BLIT: &str = include_str!("../shaders/blit.wgsl");
