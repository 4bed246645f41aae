//! A wgpu device, masks as its textures, and the pieces every pipeline here is made of:
//! buffers, compute pipelines, their bindings and read-backs. [`Gpu::run`] is the one the
//! read-back tests use: a compute shader that writes what it read from a mask.

use wgpu::util::{DeviceExt, TextureDataOrder};

/// What the run needs and could not get, in one line naming the fix.
#[derive(Debug)]
pub struct GpuError(pub String);

impl std::fmt::Display for GpuError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for GpuError {}

/// A device and its queue on whatever adapter wgpu finds (Mesa's lavapipe on a machine
/// without a GPU).
pub struct Gpu {
    pub(crate) adapter_handle: wgpu::Adapter,
    pub(crate) device: wgpu::Device,
    pub(crate) queue: wgpu::Queue,
    /// The adapter's name and back end, for reports.
    pub adapter: String,
}

/// A mask as the texture it is uploaded as.
pub struct MaskTexture {
    /// Width, height and depth (or layers).
    pub size: [u32; 3],
    /// A 3D texture, or a 2D array of `size[2]` layers.
    pub array: bool,
    /// The texel format it is viewed as.
    pub format: wgpu::TextureFormat,
    /// Texels, x fastest, then y, then slices.
    pub bytes: Vec<u8>,
}

impl MaskTexture {
    /// The texture a mask file declares: R, RG or RGBA of 8- or 16-bit UNORM or 32-bit float
    /// (16-bit needs [`Gpu::has_unorm16`]), as
    /// a 3D texture or (`array`) a 2D array; depth or layers are every axis after y.
    pub fn from_loaded(mask: &stbn_io::LoadedMask, array: bool) -> Result<Self, GpuError> {
        use stbn_io::SampleType as S;
        use wgpu::TextureFormat as F;
        let formats = match mask.samples.sample_type() {
            S::U8 => [F::R8Unorm, F::Rg8Unorm, F::Rgba8Unorm],
            S::U16 => [F::R16Unorm, F::Rg16Unorm, F::Rgba16Unorm],
            S::F32 => [F::R32Float, F::Rg32Float, F::Rgba32Float],
            other => {
                return Err(GpuError(format!(
                    "{} samples: expected 8- or 16-bit UNORM or 32-bit float texels",
                    other.name()
                )));
            }
        };
        // Three components are padded to RGBA, as the texture files hold them.
        let format = match mask.channels {
            1 => formats[0],
            2 => formats[1],
            3 | 4 => formats[2],
            c => {
                return Err(GpuError(format!("{c} channels: expected 1 to 4")));
            }
        };
        let dim = |a: usize| mask.dims.get(a).copied().unwrap_or(1) as u32;
        let depth = mask.dims.iter().skip(2).product::<usize>() as u32;
        Ok(Self {
            size: [dim(0), dim(1), depth],
            array,
            format,
            bytes: stbn_io::texel_bytes(mask),
        })
    }
}

impl Gpu {
    /// The first adapter of any back end wgpu was built with.
    pub fn new() -> Result<Self, GpuError> {
        let instance = wgpu::Instance::new(wgpu::InstanceDescriptor::new_without_display_handle());
        Self::on(&instance, None)
    }

    /// An adapter of `instance` (one that can present to `surface`, if given).
    pub fn on(
        instance: &wgpu::Instance,
        surface: Option<&wgpu::Surface<'_>>,
    ) -> Result<Self, GpuError> {
        let options = wgpu::RequestAdapterOptions {
            compatible_surface: surface,
            ..Default::default()
        };
        let adapter = pollster::block_on(instance.request_adapter(&options)).map_err(|e| {
            GpuError(format!(
                "no GPU adapter ({e}); on Debian without a GPU: apt-get install mesa-vulkan-drivers libvulkan1"
            ))
        })?;
        let info = adapter.get_info();
        // 16-bit UNORM textures where the adapter has them (our 16-bit masks' format).
        let required_features = adapter.features() & wgpu::Features::TEXTURE_FORMAT_16BIT_NORM;
        let desc = wgpu::DeviceDescriptor {
            required_features,
            ..Default::default()
        };
        let (device, queue) = pollster::block_on(adapter.request_device(&desc))
            .map_err(|e| GpuError(format!("adapter {}: no device ({e})", info.name)))?;
        Ok(Self {
            adapter_handle: adapter,
            device,
            queue,
            adapter: format!("{} ({:?})", info.name, info.backend),
        })
    }

    /// Whether the device takes 16-bit UNORM textures (a feature of the adapter).
    pub fn has_unorm16(&self) -> bool {
        self.device
            .features()
            .contains(wgpu::Features::TEXTURE_FORMAT_16BIT_NORM)
    }

    /// The mask as a texture in its format, viewed as a 3D texture or a 2D array.
    pub(crate) fn upload(&self, mask: &MaskTexture) -> wgpu::TextureView {
        let d = &self.device;
        let texture = d.create_texture_with_data(
            &self.queue,
            &wgpu::TextureDescriptor {
                label: Some("mask"),
                size: wgpu::Extent3d {
                    width: mask.size[0],
                    height: mask.size[1],
                    depth_or_array_layers: mask.size[2],
                },
                mip_level_count: 1,
                sample_count: 1,
                dimension: if mask.array {
                    wgpu::TextureDimension::D2
                } else {
                    wgpu::TextureDimension::D3
                },
                format: mask.format,
                usage: wgpu::TextureUsages::TEXTURE_BINDING,
                view_formats: &[],
            },
            TextureDataOrder::LayerMajor,
            &mask.bytes,
        );
        texture.create_view(&wgpu::TextureViewDescriptor {
            dimension: Some(if mask.array {
                wgpu::TextureViewDimension::D2Array
            } else {
                wgpu::TextureViewDimension::D3
            }),
            ..Default::default()
        })
    }

    /// Runs `source`, WGSL whose compute entry point `main` has `@workgroup_size(8, 8, 1)`,
    /// reads the mask at `@group(0) @binding(0)` and writes an array of f32 at binding 1,
    /// over `grid` invocations; returns that array (`len` values).
    pub fn run(&self, mask: &MaskTexture, source: &str, grid: [u32; 3], len: usize) -> Vec<f32> {
        let view = self.upload(mask);
        let bytes = (len * 4) as u64;
        let out = self.buffer(
            "out",
            bytes,
            wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC,
        );
        let back = self.read_buffer(bytes);
        let pipeline = self.compute("reads", source);
        let group = self.bind(&pipeline, &view, &[&out]);
        let mut encoder = self.device.create_command_encoder(&Default::default());
        {
            let mut pass = encoder.begin_compute_pass(&Default::default());
            pass.set_pipeline(&pipeline);
            pass.set_bind_group(0, &group, &[]);
            pass.dispatch_workgroups(grid[0].div_ceil(8), grid[1].div_ceil(8), grid[2]);
        }
        encoder.copy_buffer_to_buffer(&out, 0, &back, 0, bytes);
        self.queue.submit([encoder.finish()]);
        self.read_back(&back)
    }

    /// A buffer of `bytes` for `usage`.
    pub(crate) fn buffer(
        &self,
        label: &str,
        bytes: u64,
        usage: wgpu::BufferUsages,
    ) -> wgpu::Buffer {
        self.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some(label),
            size: bytes,
            usage,
            mapped_at_creation: false,
        })
    }

    /// A buffer that GPU buffers are copied into to be read back.
    pub(crate) fn read_buffer(&self, bytes: u64) -> wgpu::Buffer {
        self.buffer(
            "back",
            bytes,
            wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
        )
    }

    /// The compute pipeline of `source`'s entry point `main`, its layout from the shader.
    pub(crate) fn compute(&self, label: &str, source: &str) -> wgpu::ComputePipeline {
        let module = self
            .device
            .create_shader_module(wgpu::ShaderModuleDescriptor {
                label: Some(label),
                source: wgpu::ShaderSource::Wgsl(source.into()),
            });
        self.device
            .create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
                label: Some(label),
                layout: None,
                module: &module,
                entry_point: Some("main"),
                compilation_options: Default::default(),
                cache: None,
            })
    }

    /// Group 0 of `pipeline`: the mask at binding 0, `buffers` at bindings 1, 2, ….
    pub(crate) fn bind(
        &self,
        pipeline: &wgpu::ComputePipeline,
        mask: &wgpu::TextureView,
        buffers: &[&wgpu::Buffer],
    ) -> wgpu::BindGroup {
        let mut entries = vec![wgpu::BindGroupEntry {
            binding: 0,
            resource: wgpu::BindingResource::TextureView(mask),
        }];
        for (i, b) in buffers.iter().enumerate() {
            entries.push(wgpu::BindGroupEntry {
                binding: 1 + i as u32,
                resource: b.as_entire_binding(),
            });
        }
        self.device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: None,
            layout: &pipeline.get_bind_group_layout(0),
            entries: &entries,
        })
    }

    /// The f32 values of `back` (a [`Gpu::read_buffer`]) once the submitted work is done.
    pub(crate) fn read_back(&self, back: &wgpu::Buffer) -> Vec<f32> {
        back.map_async(wgpu::MapMode::Read, .., |r| {
            r.expect("mapping the read-back buffer")
        });
        self.device
            .poll(wgpu::PollType::wait_indefinitely())
            .expect("waiting for the GPU");
        let values = back
            .get_mapped_range(..)
            .expect("the mapped read-back buffer")
            .chunks_exact(4)
            .map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]]))
            .collect();
        back.unmap();
        values
    }
}

/// Words as the little-endian bytes a uniform buffer holds.
pub(crate) fn le_bytes(words: &[u32]) -> Vec<u8> {
    words.iter().flat_map(|v| v.to_le_bytes()).collect()
}
