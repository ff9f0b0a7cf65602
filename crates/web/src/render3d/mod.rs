//! A small wgpu renderer for the 3D view, independent of egui: it draws a [`Scene`] (lit mesh
//! instances, lines, translucent triangles) into its own multisampled offscreen target with a depth
//! buffer, and blits the result into a render pass given to it (the UI's).
//!
//! Math is glam (f32); the app converts from the engine's nalgebra at its boundary.
//!
//! Colours are sRGB like the UI's; the mesh shader lights in linear space. The blit pipeline is
//! built for one colour format with one sample and no depth attachment, which is what eframe's
//! wgpu painter uses with its default options (`multisampling = 0`, `depth_buffer = 0`).

pub mod mesh;

use bytemuck::{Pod, Zeroable};
use glam::{Mat4, Vec3};
use mesh::{MeshData, MeshVertex};
use wgpu::util::DeviceExt as _;

/// Offscreen colour format (holds sRGB-encoded values written by the shaders).
const COLOUR_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;
/// Offscreen depth format (available on WebGL2 too).
const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth24Plus;

/// A vertex of an unlit line or triangle.
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
#[repr(C)]
pub struct FlatVertex {
    /// World position.
    pub position: [f32; 3],
    /// sRGB colour with alpha (not premultiplied).
    pub colour: [f32; 4],
}

/// Handle of a mesh uploaded with [`Renderer::add_mesh`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct MeshId(usize);

/// One placed mesh.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Instance {
    /// Which mesh.
    pub mesh: MeshId,
    /// World from mesh (rigid, optionally uniformly scaled).
    pub world_from_mesh: Mat4,
    /// sRGB colour with alpha.
    pub colour: [f32; 4],
}

/// Everything one frame of the 3D view shows.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Scene {
    /// Clip from world.
    pub clip_from_world: Mat4,
    /// Camera position, world.
    pub eye: Vec3,
    /// Unit direction towards the key light, world.
    pub light_dir: Vec3,
    /// Background, sRGB with alpha.
    pub clear: [f32; 4],
    /// Opaque lit meshes.
    pub instances: Vec<Instance>,
    /// Line list (pairs of vertices), depth-tested.
    pub lines: Vec<FlatVertex>,
    /// Translucent triangle list, depth-tested, not writing depth, drawn last.
    pub overlay: Vec<FlatVertex>,
}

impl Scene {
    /// Appends a line segment.
    pub fn line(&mut self, a: Vec3, b: Vec3, colour: [f32; 4]) {
        self.lines.push(FlatVertex {
            position: a.to_array(),
            colour,
        });
        self.lines.push(FlatVertex {
            position: b.to_array(),
            colour,
        });
    }

    /// Appends a polyline; segments with a non-finite end are left out (gaps in the data).
    pub fn polyline(&mut self, points: &[Vec3], colour: [f32; 4]) {
        for w in points.windows(2) {
            if w[0].is_finite() && w[1].is_finite() {
                self.line(w[0], w[1], colour);
            }
        }
    }

    /// Appends a dashed polyline: dashes of `dash` (world units, m) with gaps as long, measured
    /// along the line; segments with a non-finite end are left out.
    pub fn dashed_polyline(&mut self, points: &[Vec3], dash: f32, colour: [f32; 4]) {
        if !(dash.is_finite() && dash > 0.0) {
            return;
        }
        // Distance along the line, in dash lengths; even intervals are drawn.
        let mut along = 0.0f32;
        for w in points.windows(2) {
            let (a, b) = (w[0], w[1]);
            if !(a.is_finite() && b.is_finite()) {
                continue;
            }
            let length = a.distance(b) / dash;
            let mut t = 0.0f32;
            while t < length {
                let phase = along + t;
                let end = (phase.floor() + 1.0 - along).min(length);
                #[allow(clippy::cast_possible_truncation, reason = "a dash count")]
                if (phase.floor() as i64) % 2 == 0 {
                    self.line(a.lerp(b, t / length), a.lerp(b, end / length), colour);
                }
                t = end;
            }
            along += length;
        }
    }

    /// Appends a translucent triangle.
    pub fn triangle(&mut self, a: Vec3, b: Vec3, c: Vec3, colour: [f32; 4]) {
        for p in [a, b, c] {
            self.overlay.push(FlatVertex {
                position: p.to_array(),
                colour,
            });
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
#[repr(C)]
struct Globals {
    clip_from_world: [[f32; 4]; 4],
    light_dir: [f32; 4],
    eye: [f32; 4],
}

#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
#[repr(C)]
struct InstanceRaw {
    world_from_mesh: [[f32; 4]; 4],
    colour: [f32; 4],
}

struct GpuMesh {
    vertices: wgpu::Buffer,
    indices: wgpu::Buffer,
    count: u32,
}

/// A vertex buffer that grows on demand.
struct GrowingBuffer {
    buffer: wgpu::Buffer,
    capacity: u64,
    label: &'static str,
}

impl GrowingBuffer {
    fn new(device: &wgpu::Device, label: &'static str) -> Self {
        let capacity = 4096;
        Self {
            buffer: Self::create(device, label, capacity),
            capacity,
            label,
        }
    }

    fn create(device: &wgpu::Device, label: &'static str, size: u64) -> wgpu::Buffer {
        device.create_buffer(&wgpu::BufferDescriptor {
            label: Some(label),
            size,
            usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        })
    }

    fn write(&mut self, device: &wgpu::Device, queue: &wgpu::Queue, bytes: &[u8]) {
        let needed = bytes.len() as u64;
        if needed > self.capacity {
            self.capacity = needed.next_power_of_two();
            self.buffer = Self::create(device, self.label, self.capacity);
        }
        if needed > 0 {
            queue.write_buffer(&self.buffer, 0, bytes);
        }
    }
}

struct Targets {
    size: [u32; 2],
    colour_msaa: Option<wgpu::TextureView>,
    resolved: wgpu::TextureView,
    depth: wgpu::TextureView,
    blit_bind_group: wgpu::BindGroup,
}

/// The renderer: pipelines, uploaded meshes, per-frame buffers and the offscreen target.
pub struct Renderer {
    samples: u32,
    globals: wgpu::Buffer,
    globals_bind_group: wgpu::BindGroup,
    mesh_pipeline: wgpu::RenderPipeline,
    line_pipeline: wgpu::RenderPipeline,
    overlay_pipeline: wgpu::RenderPipeline,
    blit_pipeline: wgpu::RenderPipeline,
    blit_layout: wgpu::BindGroupLayout,
    sampler: wgpu::Sampler,
    meshes: Vec<GpuMesh>,
    instances: GrowingBuffer,
    lines: GrowingBuffer,
    overlay: GrowingBuffer,
    line_count: u32,
    overlay_count: u32,
    draws: Vec<MeshId>,
    targets: Option<Targets>,
}

impl Renderer {
    /// Creates the pipelines for blitting into a pass of `target_format`. `samples` is the MSAA
    /// sample count of the offscreen target (1 or 4; see [`Renderer::supported_samples`]).
    #[must_use]
    pub fn new(device: &wgpu::Device, target_format: wgpu::TextureFormat, samples: u32) -> Self {
        let scene_module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("kick-studio scene"),
            source: wgpu::ShaderSource::Wgsl(include_str!("shader.wgsl").into()),
        });
        let blit_module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("kick-studio blit"),
            source: wgpu::ShaderSource::Wgsl(include_str!("blit.wgsl").into()),
        });
        let globals = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("kick-studio globals"),
            size: size_of::<Globals>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let globals_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("kick-studio globals"),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: None,
                },
                count: None,
            }],
        });
        let globals_bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("kick-studio globals"),
            layout: &globals_layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: globals.as_entire_binding(),
            }],
        });
        let scene_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("kick-studio scene"),
            bind_group_layouts: &[Some(&globals_layout)],
            immediate_size: 0,
        });

        let multisample = wgpu::MultisampleState {
            count: samples,
            mask: !0,
            alpha_to_coverage_enabled: false,
        };
        let depth = |write: bool| {
            Some(wgpu::DepthStencilState {
                format: DEPTH_FORMAT,
                depth_write_enabled: Some(write),
                depth_compare: Some(wgpu::CompareFunction::LessEqual),
                stencil: wgpu::StencilState::default(),
                bias: wgpu::DepthBiasState::default(),
            })
        };
        let colour_target = |blend: Option<wgpu::BlendState>| {
            [Some(wgpu::ColorTargetState {
                format: COLOUR_FORMAT,
                blend,
                write_mask: wgpu::ColorWrites::ALL,
            })]
        };
        let mesh_buffers = [
            Some(wgpu::VertexBufferLayout {
                array_stride: size_of::<MeshVertex>() as u64,
                step_mode: wgpu::VertexStepMode::Vertex,
                attributes: &wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3],
            }),
            Some(wgpu::VertexBufferLayout {
                array_stride: size_of::<InstanceRaw>() as u64,
                step_mode: wgpu::VertexStepMode::Instance,
                attributes: &wgpu::vertex_attr_array![
                    2 => Float32x4, 3 => Float32x4, 4 => Float32x4, 5 => Float32x4, 6 => Float32x4
                ],
            }),
        ];
        let opaque_target = colour_target(None);
        let mesh_pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("kick-studio meshes"),
            layout: Some(&scene_layout),
            vertex: wgpu::VertexState {
                module: &scene_module,
                entry_point: Some("vs_mesh"),
                buffers: &mesh_buffers,
                compilation_options: wgpu::PipelineCompilationOptions::default(),
            },
            primitive: wgpu::PrimitiveState {
                cull_mode: Some(wgpu::Face::Back),
                ..wgpu::PrimitiveState::default()
            },
            depth_stencil: depth(true),
            multisample,
            fragment: Some(wgpu::FragmentState {
                module: &scene_module,
                entry_point: Some("fs_mesh"),
                targets: &opaque_target,
                compilation_options: wgpu::PipelineCompilationOptions::default(),
            }),
            multiview_mask: None,
            cache: None,
        });
        let flat_buffers = [Some(wgpu::VertexBufferLayout {
            array_stride: size_of::<FlatVertex>() as u64,
            step_mode: wgpu::VertexStepMode::Vertex,
            attributes: &wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x4],
        })];
        let blended_target = colour_target(Some(wgpu::BlendState::ALPHA_BLENDING));
        let flat_pipeline = |label, topology, write_depth, targets: &[Option<_>]| {
            device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some(label),
                layout: Some(&scene_layout),
                vertex: wgpu::VertexState {
                    module: &scene_module,
                    entry_point: Some("vs_flat"),
                    buffers: &flat_buffers,
                    compilation_options: wgpu::PipelineCompilationOptions::default(),
                },
                primitive: wgpu::PrimitiveState {
                    topology,
                    ..wgpu::PrimitiveState::default()
                },
                depth_stencil: depth(write_depth),
                multisample,
                fragment: Some(wgpu::FragmentState {
                    module: &scene_module,
                    entry_point: Some("fs_flat"),
                    targets,
                    compilation_options: wgpu::PipelineCompilationOptions::default(),
                }),
                multiview_mask: None,
                cache: None,
            })
        };
        let line_pipeline = flat_pipeline(
            "kick-studio lines",
            wgpu::PrimitiveTopology::LineList,
            true,
            &blended_target,
        );
        let overlay_pipeline = flat_pipeline(
            "kick-studio overlay",
            wgpu::PrimitiveTopology::TriangleList,
            false,
            &blended_target,
        );

        let blit_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("kick-studio blit"),
            entries: &[
                wgpu::BindGroupLayoutEntry {
                    binding: 0,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Texture {
                        sample_type: wgpu::TextureSampleType::Float { filterable: true },
                        view_dimension: wgpu::TextureViewDimension::D2,
                        multisampled: false,
                    },
                    count: None,
                },
                wgpu::BindGroupLayoutEntry {
                    binding: 1,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering),
                    count: None,
                },
            ],
        });
        let blit_pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("kick-studio blit"),
            bind_group_layouts: &[Some(&blit_layout)],
            immediate_size: 0,
        });
        let blit_pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("kick-studio blit"),
            layout: Some(&blit_pipeline_layout),
            vertex: wgpu::VertexState {
                module: &blit_module,
                entry_point: Some("vs_blit"),
                buffers: &[],
                compilation_options: wgpu::PipelineCompilationOptions::default(),
            },
            primitive: wgpu::PrimitiveState::default(),
            depth_stencil: None,
            multisample: wgpu::MultisampleState::default(),
            fragment: Some(wgpu::FragmentState {
                module: &blit_module,
                entry_point: Some(if target_format.is_srgb() {
                    "fs_blit_linear"
                } else {
                    "fs_blit_gamma"
                }),
                targets: &[Some(wgpu::ColorTargetState {
                    format: target_format,
                    blend: None,
                    write_mask: wgpu::ColorWrites::ALL,
                })],
                compilation_options: wgpu::PipelineCompilationOptions::default(),
            }),
            multiview_mask: None,
            cache: None,
        });
        let sampler = device.create_sampler(&wgpu::SamplerDescriptor {
            label: Some("kick-studio blit"),
            mag_filter: wgpu::FilterMode::Linear,
            min_filter: wgpu::FilterMode::Linear,
            ..wgpu::SamplerDescriptor::default()
        });
        Self {
            samples,
            globals,
            globals_bind_group,
            mesh_pipeline,
            line_pipeline,
            overlay_pipeline,
            blit_pipeline,
            blit_layout,
            sampler,
            meshes: Vec::new(),
            instances: GrowingBuffer::new(device, "kick-studio instances"),
            lines: GrowingBuffer::new(device, "kick-studio lines"),
            overlay: GrowingBuffer::new(device, "kick-studio overlay"),
            line_count: 0,
            overlay_count: 0,
            draws: Vec::new(),
            targets: None,
        }
    }

    /// 4 if the adapter can multisample the offscreen formats 4×, else 1.
    #[must_use]
    pub fn supported_samples(adapter: &wgpu::Adapter) -> u32 {
        let ok = |format| {
            adapter
                .get_texture_format_features(format)
                .flags
                .sample_count_supported(4)
        };
        if ok(COLOUR_FORMAT) && ok(DEPTH_FORMAT) {
            4
        } else {
            1
        }
    }

    /// Uploads a mesh; the handle stays valid for the renderer's life.
    pub fn add_mesh(&mut self, device: &wgpu::Device, mesh: &MeshData) -> MeshId {
        let vertices = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("kick-studio mesh vertices"),
            contents: bytemuck::cast_slice(&mesh.vertices),
            usage: wgpu::BufferUsages::VERTEX,
        });
        let indices = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("kick-studio mesh indices"),
            contents: bytemuck::cast_slice(&mesh.indices),
            usage: wgpu::BufferUsages::INDEX,
        });
        // Meshes stay far below 2³² indices.
        #[allow(clippy::cast_possible_truncation)]
        let count = mesh.indices.len() as u32;
        self.meshes.push(GpuMesh {
            vertices,
            indices,
            count,
        });
        MeshId(self.meshes.len() - 1)
    }

    fn ensure_targets(&mut self, device: &wgpu::Device, size: [u32; 2]) {
        if self.targets.as_ref().is_some_and(|t| t.size == size) {
            return;
        }
        let extent = wgpu::Extent3d {
            width: size[0],
            height: size[1],
            depth_or_array_layers: 1,
        };
        let texture = |label, format, samples, usage| {
            device
                .create_texture(&wgpu::TextureDescriptor {
                    label: Some(label),
                    size: extent,
                    mip_level_count: 1,
                    sample_count: samples,
                    dimension: wgpu::TextureDimension::D2,
                    format,
                    usage,
                    view_formats: &[],
                })
                .create_view(&wgpu::TextureViewDescriptor::default())
        };
        let resolved = texture(
            "kick-studio colour",
            COLOUR_FORMAT,
            1,
            wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::TEXTURE_BINDING,
        );
        let colour_msaa = (self.samples > 1).then(|| {
            texture(
                "kick-studio colour msaa",
                COLOUR_FORMAT,
                self.samples,
                wgpu::TextureUsages::RENDER_ATTACHMENT,
            )
        });
        let depth = texture(
            "kick-studio depth",
            DEPTH_FORMAT,
            self.samples,
            wgpu::TextureUsages::RENDER_ATTACHMENT,
        );
        let blit_bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("kick-studio blit"),
            layout: &self.blit_layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: wgpu::BindingResource::TextureView(&resolved),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: wgpu::BindingResource::Sampler(&self.sampler),
                },
            ],
        });
        self.targets = Some(Targets {
            size,
            colour_msaa,
            resolved,
            depth,
            blit_bind_group,
        });
    }

    /// Renders `scene` at `size` pixels into the offscreen target, recording into `encoder`.
    pub fn prepare(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        encoder: &mut wgpu::CommandEncoder,
        scene: &Scene,
        size: [u32; 2],
    ) {
        let size = [size[0].clamp(1, 8192), size[1].clamp(1, 8192)];
        self.ensure_targets(device, size);
        let globals = Globals {
            clip_from_world: scene.clip_from_world.to_cols_array_2d(),
            light_dir: scene.light_dir.normalize_or_zero().extend(0.0).to_array(),
            eye: scene.eye.extend(1.0).to_array(),
        };
        queue.write_buffer(&self.globals, 0, bytemuck::bytes_of(&globals));
        self.draws.clear();
        let raw: Vec<InstanceRaw> = scene
            .instances
            .iter()
            .filter(|i| i.mesh.0 < self.meshes.len())
            .map(|i| {
                self.draws.push(i.mesh);
                InstanceRaw {
                    world_from_mesh: i.world_from_mesh.to_cols_array_2d(),
                    colour: i.colour,
                }
            })
            .collect();
        self.instances
            .write(device, queue, bytemuck::cast_slice(&raw));
        self.lines
            .write(device, queue, bytemuck::cast_slice(&scene.lines));
        self.overlay
            .write(device, queue, bytemuck::cast_slice(&scene.overlay));
        #[allow(clippy::cast_possible_truncation)]
        {
            self.line_count = scene.lines.len() as u32;
            self.overlay_count = scene.overlay.len() as u32;
        }
        let Some(targets) = &self.targets else {
            return;
        };
        let [r, g, b, a] = scene.clear.map(f64::from);
        let (view, resolve_target) = match &targets.colour_msaa {
            Some(msaa) => (msaa, Some(&targets.resolved)),
            None => (&targets.resolved, None),
        };
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("kick-studio scene"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view,
                depth_slice: None,
                resolve_target,
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Clear(wgpu::Color { r, g, b, a }),
                    store: wgpu::StoreOp::Store,
                },
            })],
            depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                view: &targets.depth,
                depth_ops: Some(wgpu::Operations {
                    load: wgpu::LoadOp::Clear(1.0),
                    store: wgpu::StoreOp::Discard,
                }),
                stencil_ops: None,
            }),
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        pass.set_bind_group(0, &self.globals_bind_group, &[]);
        pass.set_pipeline(&self.mesh_pipeline);
        let stride = size_of::<InstanceRaw>() as u64;
        for (k, mesh) in self.draws.iter().enumerate() {
            let gpu = &self.meshes[mesh.0];
            pass.set_vertex_buffer(0, gpu.vertices.slice(..));
            // One instance per draw, selected by the buffer offset (no base-instance needed).
            let offset = k as u64 * stride;
            pass.set_vertex_buffer(1, self.instances.buffer.slice(offset..offset + stride));
            pass.set_index_buffer(gpu.indices.slice(..), wgpu::IndexFormat::Uint32);
            pass.draw_indexed(0..gpu.count, 0, 0..1);
        }
        if self.line_count > 0 {
            pass.set_pipeline(&self.line_pipeline);
            pass.set_vertex_buffer(0, self.lines.buffer.slice(..));
            pass.draw(0..self.line_count, 0..1);
        }
        if self.overlay_count > 0 {
            pass.set_pipeline(&self.overlay_pipeline);
            pass.set_vertex_buffer(0, self.overlay.buffer.slice(..));
            pass.draw(0..self.overlay_count, 0..1);
        }
    }

    /// Blits the last prepared image into `pass` (its viewport set to the view's rectangle).
    pub fn paint(&self, pass: &mut wgpu::RenderPass<'static>) {
        if let Some(targets) = &self.targets {
            pass.set_pipeline(&self.blit_pipeline);
            pass.set_bind_group(0, &targets.blit_bind_group, &[]);
            pass.draw(0..3, 0..1);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_dashed_polyline_draws_every_other_dash_along_its_whole_length() {
        let mut scene = Scene::default();
        // 10 dashes' length over two segments (6 and 4 dash lengths), with a gap in the data.
        let points = [
            Vec3::ZERO,
            Vec3::new(0.6, 0.0, 0.0),
            Vec3::new(0.6, 0.4, 0.0),
            Vec3::new(f32::NAN, 0.0, 0.0),
        ];
        scene.dashed_polyline(&points, 0.1, [1.0; 4]);
        let drawn: f32 = scene
            .lines
            .chunks(2)
            .map(|l| Vec3::from(l[0].position).distance(Vec3::from(l[1].position)))
            .sum();
        assert!((drawn - 0.5).abs() < 1e-5, "{drawn}");
        // Dashes start at 0, 0.2, 0.4 along x and continue round the corner (rounding may add
        // slivers at a segment's end).
        let dashes = scene
            .lines
            .chunks(2)
            .filter(|l| Vec3::from(l[0].position).distance(Vec3::from(l[1].position)) > 1e-4)
            .count();
        assert_eq!(dashes, 5);
        assert!(
            scene
                .lines
                .iter()
                .all(|v| v.position.iter().all(|c| c.is_finite()))
        );
        // A nonsense dash length draws nothing.
        let mut none = Scene::default();
        none.dashed_polyline(&points, 0.0, [1.0; 4]);
        assert!(none.lines.is_empty());
    }
}
