//! The scenes on the GPU, frame after frame, with the running mean and the EMA accumulated
//! on the GPU (`shaders/frame.wgsl`, then the scene's shader).

use crate::gpu::le_bytes;
use crate::shaders::{AO, FRAME, HEMISPHERE, TRANSPARENCY, WGSL};
use crate::{Gpu, MaskTexture};

/// A scene the GPU renders, as stbn-scenes renders it on the CPU.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Scene {
    /// Stochastic transparency (§3.1): one scalar per pixel against an opacity, constant or
    /// (`None`) rising over x.
    Transparency(Option<f32>),
    /// Ambient occlusion (§3.4): one cosine-weighted direction per pixel from two values.
    Ao,
}

impl Scene {
    /// The whole WGSL of the scene: the snippets, the shared frame code (reading a 3D
    /// texture, or with `array` a 2D array), the scene.
    pub fn source(&self, array: bool) -> String {
        let scene = match self {
            Scene::Transparency(_) => TRANSPARENCY.to_string(),
            Scene::Ao => format!("{HEMISPHERE}\n{AO}"),
        };
        let frame = if array {
            FRAME
                .replace("texture_3d<f32>", "texture_2d_array<f32>")
                .replace(
                    "vec3<u32>(pixel % size.xy, params.frame % size.z)",
                    "pixel % size.xy, params.frame % textureNumLayers(stbn_mask)",
                )
        } else {
            FRAME.to_string()
        };
        format!("{WGSL}\n{frame}\n{scene}")
    }
}

/// How to run a scene.
#[derive(Debug, Clone, Copy)]
pub struct Settings {
    /// Image width and height.
    pub size: (u32, u32),
    /// Frames to render.
    pub frames: u32,
    /// Weight of the newest frame in the EMA.
    pub ema_alpha: f32,
    /// 8 or 16 for an 8- or 16-bit UNORM mask (read in the published convention), 0 for
    /// the values themselves (float textures).
    pub unorm_bits: u32,
    /// Whether the mask holds directions (a hemisphere vector mask) rather than (u1, u2).
    pub directions: bool,
}

/// One frame's images as read back: the frame, the running mean, the EMA (row by row).
pub struct Readback<'a> {
    /// The frame's index.
    pub frame: u32,
    /// The frame itself.
    pub image: &'a [f32],
    /// The mean of the frames so far.
    pub mean: &'a [f32],
    /// The EMA of the frames so far.
    pub ema: &'a [f32],
}

/// A scene set up on the GPU: its pipeline, the mask, the frame, mean and EMA buffers.
pub struct Frames {
    pipeline: wgpu::ComputePipeline,
    group: wgpu::BindGroup,
    /// The frame, the running mean, the EMA: `w × h` f32 each, row by row.
    pub images: [wgpu::Buffer; 3],
    params: wgpu::Buffer,
    settings: Settings,
    opacity: (f32, u32),
}

impl Frames {
    /// Writes frame `k`'s parameters and records its dispatch into `encoder`; the caller
    /// submits.
    pub fn encode(&self, gpu: &Gpu, k: u32, encoder: &mut wgpu::CommandEncoder) {
        let (w, h) = self.settings.size;
        let words: [u32; 8] = [
            w,
            h,
            k,
            self.settings.unorm_bits,
            self.settings.ema_alpha.to_bits(),
            self.opacity.0.to_bits(),
            self.opacity.1,
            u32::from(self.settings.directions),
        ];
        gpu.queue.write_buffer(&self.params, 0, &le_bytes(&words));
        let mut pass = encoder.begin_compute_pass(&Default::default());
        pass.set_pipeline(&self.pipeline);
        pass.set_bind_group(0, &self.group, &[]);
        pass.dispatch_workgroups(w.div_ceil(8), h.div_ceil(8), 1);
    }
}

impl Gpu {
    /// `scene` set up to render from `mask` with `settings`.
    pub fn frames(&self, scene: Scene, mask: &MaskTexture, settings: Settings) -> Frames {
        let (w, h) = settings.size;
        let n = (w * h) as u64;
        let view = self.upload(mask);
        let storage = wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC;
        let images = ["frame", "mean", "ema"].map(|label| self.buffer(label, 4 * n, storage));
        let params = self.buffer(
            "params",
            32,
            wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
        );
        let pipeline = self.compute("scene", &scene.source(mask.array));
        let [frame, mean, ema] = &images;
        let group = self.bind(&pipeline, &view, &[frame, mean, ema, &params]);
        let opacity = match scene {
            Scene::Transparency(Some(a)) => (a, 0u32),
            Scene::Transparency(None) => (0.0, 1),
            Scene::Ao => (0.0, 0),
        };
        Frames {
            pipeline,
            group,
            images,
            params,
            settings,
            opacity,
        }
    }

    /// Renders `settings.frames` frames of `scene` from `mask`; `each`, if given, sees every
    /// frame's images (read back after each frame), else only the GPU works. Returns the
    /// seconds the frames took, read-backs included.
    pub fn render(
        &self,
        scene: Scene,
        mask: &MaskTexture,
        settings: Settings,
        mut each: Option<&mut dyn FnMut(Readback<'_>)>,
    ) -> f64 {
        let frames = self.frames(scene, mask, settings);
        let n = (settings.size.0 * settings.size.1) as u64;
        let back = self.read_buffer(12 * n);
        let start = std::time::Instant::now();
        for k in 0..settings.frames {
            let mut encoder = self.device.create_command_encoder(&Default::default());
            frames.encode(self, k, &mut encoder);
            if each.is_some() {
                for (i, b) in frames.images.iter().enumerate() {
                    encoder.copy_buffer_to_buffer(b, 0, &back, 4 * n * i as u64, 4 * n);
                }
            }
            self.queue.submit([encoder.finish()]);
            if let Some(f) = each.as_mut() {
                let all = self.read_back(&back);
                let n = n as usize;
                f(Readback {
                    frame: k,
                    image: &all[..n],
                    mean: &all[n..2 * n],
                    ema: &all[2 * n..],
                });
            }
        }
        self.device
            .poll(wgpu::PollType::wait_indefinitely())
            .expect("waiting for the GPU");
        start.elapsed().as_secs_f64()
    }
}
