//! `--window`: the scene animating in a window, shown through TAA (the EMA of the frames),
//! the space bar switching to the next noise, Escape closing.

use std::sync::Arc;
use std::time::Instant;

use winit::application::ApplicationHandler;
use winit::event::{ElementState, WindowEvent};
use winit::event_loop::{ActiveEventLoop, EventLoop};
use winit::keyboard::{Key, NamedKey};
use winit::window::{Window, WindowId};

use crate::app::Plan;
use crate::gpu::le_bytes;
use crate::shaders::BLIT;
use crate::{Frames, Gpu, GpuError, NoiseChoice, Settings, Texture, texture};

/// Opens the window and runs until it is closed.
pub fn run(plan: &Plan) -> Result<(), GpuError> {
    let events = EventLoop::new().map_err(|e| {
        GpuError(format!(
            "--window: no display ({e}); expected an X11 display (DISPLAY), e.g. under xvfb-run"
        ))
    })?;
    let mut app = App {
        plan,
        view: None,
        error: None,
    };
    events
        .run_app(&mut app)
        .map_err(|e| GpuError(format!("--window: {e}")))?;
    if let Some(v) = &app.view {
        let secs = v.since.elapsed().as_secs_f64();
        println!(
            "{} frames of the last noise in {secs:.1} s ({:.1} fps) on {}",
            v.frame,
            v.frame as f64 / secs.max(1e-9),
            v.gpu.adapter
        );
    }
    app.error.map_or(Ok(()), Err)
}

struct App<'p> {
    plan: &'p Plan,
    view: Option<View>,
    error: Option<GpuError>,
}

/// The noises the space bar cycles through: the one asked for first.
fn noises(first: &NoiseChoice) -> Vec<NoiseChoice> {
    let mut all = vec![first.clone()];
    for n in [NoiseChoice::Stbn, NoiseChoice::White] {
        if !all.contains(&n) {
            all.push(n);
        }
    }
    all
}

struct View {
    window: Arc<Window>,
    surface: wgpu::Surface<'static>,
    gpu: Gpu,
    format: wgpu::TextureFormat,
    blit: wgpu::RenderPipeline,
    blit_params: wgpu::Buffer,
    textures: Vec<(NoiseChoice, Texture)>,
    current: usize,
    frames: Frames,
    group: wgpu::BindGroup,
    frame: u32,
    since: Instant,
}

impl View {
    fn new(plan: &Plan, window: Arc<Window>) -> Result<Self, GpuError> {
        let instance = wgpu::Instance::new(wgpu::InstanceDescriptor::new_without_display_handle());
        let surface = instance
            .create_surface(window.clone())
            .map_err(|e| GpuError(format!("--window: no surface ({e})")))?;
        let gpu = Gpu::on(&instance, Some(&surface))?;
        let (w, h) = plan.size;
        let caps = surface.get_capabilities(&gpu.adapter_handle);
        let format = caps
            .formats
            .iter()
            .copied()
            .find(|f| f.is_srgb())
            .or_else(|| caps.formats.first().copied())
            .ok_or_else(|| GpuError("--window: the surface offers no format".into()))?;
        let mut config = surface
            .get_default_config(&gpu.adapter_handle, w as u32, h as u32)
            .ok_or_else(|| GpuError("--window: the adapter cannot present to the window".into()))?;
        config.format = format;
        config.view_formats = vec![];
        surface.configure(&gpu.device, &config);
        let tile = plan.tile_config()?;
        let textures = noises(&plan.noise)
            .into_iter()
            .filter_map(|n| {
                texture(&n, plan.scene, &tile, gpu.has_unorm16())
                    .ok()
                    .map(|t| (n, t))
            })
            .collect::<Vec<_>>();
        let module = gpu
            .device
            .create_shader_module(wgpu::ShaderModuleDescriptor {
                label: Some("blit"),
                source: wgpu::ShaderSource::Wgsl(BLIT.into()),
            });
        let blit = gpu
            .device
            .create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some("blit"),
                layout: None,
                vertex: wgpu::VertexState {
                    module: &module,
                    entry_point: Some("vs"),
                    compilation_options: Default::default(),
                    buffers: &[],
                },
                fragment: Some(wgpu::FragmentState {
                    module: &module,
                    entry_point: Some("fs"),
                    compilation_options: Default::default(),
                    targets: &[Some(format.into())],
                }),
                primitive: Default::default(),
                depth_stencil: None,
                multisample: Default::default(),
                multiview_mask: None,
                cache: None,
            });
        let blit_params = gpu.buffer(
            "blit",
            16,
            wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
        );
        let words = [w as u32, h as u32, u32::from(format.is_srgb()), 0];
        gpu.queue.write_buffer(&blit_params, 0, &le_bytes(&words));
        let (frames, group) = Self::scene(&gpu, plan, &textures[0], &blit, &blit_params);
        Ok(Self {
            window,
            surface,
            gpu,
            format,
            blit,
            blit_params,
            textures,
            current: 0,
            frames,
            group,
            frame: 0,
            since: Instant::now(),
        })
    }

    /// The scene set up on one noise, and the blit's bindings to its EMA.
    fn scene(
        gpu: &Gpu,
        plan: &Plan,
        (_, made): &(NoiseChoice, Texture),
        blit: &wgpu::RenderPipeline,
        params: &wgpu::Buffer,
    ) -> (Frames, wgpu::BindGroup) {
        let settings = Settings {
            size: (plan.size.0 as u32, plan.size.1 as u32),
            frames: 0,
            ema_alpha: 0.1,
            unorm_bits: made.unorm_bits,
            directions: made.directions,
        };
        let frames = gpu.frames(plan.scene, &made.mask, settings);
        let group = gpu.device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("blit"),
            layout: &blit.get_bind_group_layout(0),
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: frames.images[2].as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: params.as_entire_binding(),
                },
            ],
        });
        (frames, group)
    }

    fn next_noise(&mut self, plan: &Plan) {
        self.current = (self.current + 1) % self.textures.len();
        let t = &self.textures[self.current];
        (self.frames, self.group) = Self::scene(&self.gpu, plan, t, &self.blit, &self.blit_params);
        self.frame = 0;
        self.since = Instant::now();
    }

    fn draw(&mut self, plan: &Plan) {
        let target = match self.surface.get_current_texture() {
            wgpu::CurrentSurfaceTexture::Success(t)
            | wgpu::CurrentSurfaceTexture::Suboptimal(t) => t,
            _ => return,
        };
        let view = target.texture.create_view(&wgpu::TextureViewDescriptor {
            format: Some(self.format),
            ..Default::default()
        });
        let mut encoder = self.gpu.device.create_command_encoder(&Default::default());
        self.frames.encode(&self.gpu, self.frame, &mut encoder);
        {
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("blit"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: &view,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(wgpu::Color::BLACK),
                        store: wgpu::StoreOp::Store,
                    },
                })],
                depth_stencil_attachment: None,
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            pass.set_pipeline(&self.blit);
            pass.set_bind_group(0, &self.group, &[]);
            pass.draw(0..3, 0..1);
        }
        self.gpu.queue.submit([encoder.finish()]);
        self.gpu.queue.present(target);
        self.frame += 1;
        let fps = self.frame as f64 / self.since.elapsed().as_secs_f64().max(1e-9);
        self.window.set_title(&format!(
            "stbn-gpu: {} with {:?}, TAA (EMA 0.1), frame {}, {fps:.1} fps (space: next noise)",
            plan.scene_name(),
            self.textures[self.current].0,
            self.frame
        ));
    }
}

impl ApplicationHandler for App<'_> {
    fn resumed(&mut self, events: &ActiveEventLoop) {
        if self.view.is_some() {
            return;
        }
        let (w, h) = self.plan.size;
        let attributes = Window::default_attributes()
            .with_title("stbn-gpu")
            .with_resizable(false)
            .with_inner_size(winit::dpi::PhysicalSize::new(w as u32, h as u32));
        let made = events
            .create_window(attributes)
            .map_err(|e| GpuError(format!("--window: {e}")))
            .and_then(|win| View::new(self.plan, Arc::new(win)));
        match made {
            Ok(v) => {
                v.window.request_redraw();
                self.view = Some(v);
            }
            Err(e) => {
                self.error = Some(e);
                events.exit();
            }
        }
    }

    fn window_event(&mut self, events: &ActiveEventLoop, _: WindowId, event: WindowEvent) {
        let Some(view) = self.view.as_mut() else {
            return;
        };
        match event {
            WindowEvent::CloseRequested => events.exit(),
            WindowEvent::KeyboardInput { event, .. } if event.state == ElementState::Pressed => {
                match event.logical_key {
                    Key::Named(NamedKey::Escape) => events.exit(),
                    Key::Named(NamedKey::Space) => view.next_noise(self.plan),
                    _ => {}
                }
            }
            WindowEvent::RedrawRequested => {
                view.draw(self.plan);
                view.window.request_redraw();
            }
            _ => {}
        }
    }
}
