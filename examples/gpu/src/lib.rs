//! stbn masks in a GPU pipeline: the shader snippets that read our textures (files under
//! `shaders/`, compiled by the tests: WGSL with naga, GLSL and HLSL with glslangValidator), a
//! wgpu device that reads our texture files through them, and the supplement's transparency
//! and AO scenes rendered frame after frame with the mean and EMA accumulated on the GPU.

pub mod app;
mod gpu;
mod noise;
mod render;
mod shaders;
pub mod window;

pub use gpu::{Gpu, GpuError, MaskTexture};
pub use noise::{NoiseChoice, Texture, texture};
pub use render::{Frames, Readback, Scene, Settings};
pub use shaders::{GLSL, HEMISPHERE, HLSL, WGSL};
