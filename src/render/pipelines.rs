//! The renderer's pipelines and uniforms: one pipeline per stage of a picture (backdrop,
//! opaque and translucent meshes, the lines dimmed where hidden, the lines, the overlay), and
//! the uniform blocks they read by dynamic offset (one frame block per picture, one draw block
//! per mesh draw).

use super::DEPTH_FORMAT;
use super::lines::LineVertex;
use super::mesh::Vertex;

/// How much of a line shows through the surface of S or a plane in front of it (its second
/// instance; see `shaders/lines.wgsl`).
const HIDDEN_LINE_VISIBILITY: f64 = 0.3;
/// The constants of every line pipeline: the same for all, so that they share a program on GL.
const LINE_CONSTANTS: &[(&str, f64)] = &[("hidden_visibility", HIDDEN_LINE_VISIBILITY)];
/// Uniform blocks (per picture and per draw) are this far apart: the minimum dynamic-offset
/// alignment.
pub(super) const UNIFORM_STRIDE: u64 = 256;

#[repr(C)]
#[derive(Debug, Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
pub(super) struct FrameUniform {
    pub(super) clip_from_world: [[f32; 4]; 4],
    pub(super) eye: [f32; 4],
    pub(super) viewport: [f32; 4],
    /// Where the picture's top left lies in its target, pixels (x, y; the rest unused): a
    /// fragment's position counts from the target's corner, not the viewport's.
    pub(super) origin: [f32; 4],
}

#[repr(C)]
#[derive(Debug, Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
pub(super) struct DrawUniform {
    pub(super) world_from_model: [[f32; 4]; 4],
    pub(super) color: [f32; 4],
}

/// A uniform buffer of blocks `UNIFORM_STRIDE` apart, bound one block at a time by a dynamic
/// offset (one frame block per picture of a batch, one draw block per mesh draw); it grows to
/// the next power of two when a batch needs more blocks.
pub(super) struct UniformBlocks {
    layout: wgpu::BindGroupLayout,
    pub(super) buffer: wgpu::Buffer,
    pub(super) group: wgpu::BindGroup,
    /// The size of one block's data, bytes.
    block: u64,
    capacity: u64,
}

impl UniformBlocks {
    pub(super) fn new(device: &wgpu::Device, label: &str, block: usize, capacity: u64) -> Self {
        let block = block as u64;
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some(label),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: true,
                    min_binding_size: wgpu::BufferSize::new(block),
                },
                count: None,
            }],
        });
        let (buffer, group) = Self::resources(device, &layout, block, capacity);
        Self {
            layout,
            buffer,
            group,
            block,
            capacity,
        }
    }

    fn resources(
        device: &wgpu::Device,
        layout: &wgpu::BindGroupLayout,
        block: u64,
        capacity: u64,
    ) -> (wgpu::Buffer, wgpu::BindGroup) {
        let buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("uniform blocks"),
            size: capacity * UNIFORM_STRIDE,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("uniform blocks"),
            layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: wgpu::BindingResource::Buffer(wgpu::BufferBinding {
                    buffer: &buffer,
                    offset: 0,
                    size: wgpu::BufferSize::new(block),
                }),
            }],
        });
        (buffer, group)
    }

    /// Room for `count` blocks.
    pub(super) fn reserve(&mut self, device: &wgpu::Device, count: usize) {
        if count as u64 > self.capacity {
            self.capacity = (count as u64).next_power_of_two();
            (self.buffer, self.group) =
                Self::resources(device, &self.layout, self.block, self.capacity);
        }
    }

    /// The dynamic offset of block `index`.
    pub(super) fn offset(index: usize) -> u32 {
        (index as u64 * UNIFORM_STRIDE) as u32
    }
}

/// One pipeline per stage.
pub(super) struct Pipelines {
    /// Fills one picture of a tiled batch with its background (see `Renderer::encode_tiles`).
    pub(super) backdrop: wgpu::RenderPipeline,
    pub(super) opaque: wgpu::RenderPipeline,
    pub(super) translucent: wgpu::RenderPipeline,
    pub(super) lines: wgpu::RenderPipeline,
    pub(super) hidden_lines: wgpu::RenderPipeline,
    pub(super) overlay: wgpu::RenderPipeline,
}

impl Pipelines {
    /// The pipelines for targets of `format`, `samples` samples a pixel, reading `frame` and
    /// `draw` uniform blocks.
    pub(super) fn new(
        device: &wgpu::Device,
        format: wgpu::TextureFormat,
        samples: u32,
        frame: &UniformBlocks,
        draw: &UniformBlocks,
    ) -> Self {
        let mesh_shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("mesh.wgsl"),
            source: wgpu::ShaderSource::Wgsl(include_str!("../../shaders/mesh.wgsl").into()),
        });
        let line_shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("lines.wgsl"),
            source: wgpu::ShaderSource::Wgsl(include_str!("../../shaders/lines.wgsl").into()),
        });
        let mesh_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("mesh"),
            bind_group_layouts: &[Some(&frame.layout), Some(&draw.layout)],
            immediate_size: 0,
        });
        let line_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("lines"),
            bind_group_layouts: &[Some(&frame.layout)],
            immediate_size: 0,
        });
        let mesh_vertex = wgpu::VertexBufferLayout {
            array_stride: std::mem::size_of::<Vertex>() as u64,
            step_mode: wgpu::VertexStepMode::Vertex,
            attributes: &wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3],
        };
        let line_vertex = wgpu::VertexBufferLayout {
            array_stride: std::mem::size_of::<LineVertex>() as u64,
            step_mode: wgpu::VertexStepMode::Vertex,
            attributes: &wgpu::vertex_attr_array![
                0 => Float32x3, 1 => Float32x3, 2 => Unorm8x4, 3 => Uint16x2
            ],
        };
        // `buffer`: the vertex layout and the entry points' suffix (`vs_main`, `fs_main`); none:
        // the backdrop, which makes its triangle from the vertex index.
        let pipeline = |label: &str,
                        layout: &wgpu::PipelineLayout,
                        shader: &wgpu::ShaderModule,
                        buffer: Option<&wgpu::VertexBufferLayout>,
                        depth_write: bool,
                        depth_compare: wgpu::CompareFunction,
                        cull: Option<wgpu::Face>,
                        blend: Option<wgpu::BlendState>,
                        constants: &[(&str, f64)]| {
            let (vs, fs) = match buffer {
                Some(_) => ("vs_main", "fs_main"),
                None => ("vs_backdrop", "fs_backdrop"),
            };
            device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some(label),
                layout: Some(layout),
                vertex: wgpu::VertexState {
                    module: shader,
                    entry_point: Some(vs),
                    compilation_options: wgpu::PipelineCompilationOptions {
                        constants,
                        ..Default::default()
                    },
                    buffers: &buffer.into_iter().cloned().map(Some).collect::<Vec<_>>(),
                },
                primitive: wgpu::PrimitiveState {
                    topology: wgpu::PrimitiveTopology::TriangleList,
                    cull_mode: cull,
                    ..Default::default()
                },
                depth_stencil: Some(wgpu::DepthStencilState {
                    format: DEPTH_FORMAT,
                    depth_write_enabled: Some(depth_write),
                    depth_compare: Some(depth_compare),
                    stencil: Default::default(),
                    bias: Default::default(),
                }),
                multisample: wgpu::MultisampleState {
                    count: samples,
                    ..Default::default()
                },
                fragment: Some(wgpu::FragmentState {
                    module: shader,
                    entry_point: Some(fs),
                    compilation_options: wgpu::PipelineCompilationOptions {
                        constants,
                        ..Default::default()
                    },
                    targets: &[Some(wgpu::ColorTargetState {
                        format,
                        blend,
                        write_mask: wgpu::ColorWrites::ALL,
                    })],
                }),
                multiview_mask: None,
                cache: None,
            })
        };
        use wgpu::CompareFunction::{Always, Greater, LessEqual};
        let alpha = Some(wgpu::BlendState::ALPHA_BLENDING);
        let opaque_pipeline = pipeline(
            "opaque meshes",
            &mesh_layout,
            &mesh_shader,
            Some(&mesh_vertex),
            true,
            LessEqual,
            None,
            None,
            &[],
        );
        let translucent_pipeline = pipeline(
            "translucent meshes",
            &mesh_layout,
            &mesh_shader,
            Some(&mesh_vertex),
            true,
            LessEqual,
            Some(wgpu::Face::Back),
            alpha,
            &[],
        );
        let backdrop_pipeline = pipeline(
            "backdrop",
            &mesh_layout,
            &mesh_shader,
            None,
            false,
            Always,
            None,
            None,
            &[],
        );
        let hidden_line_pipeline = pipeline(
            "hidden lines",
            &line_layout,
            &line_shader,
            Some(&line_vertex),
            false,
            Greater,
            None,
            alpha,
            LINE_CONSTANTS,
        );
        let line_pipeline = pipeline(
            "lines",
            &line_layout,
            &line_shader,
            Some(&line_vertex),
            false,
            LessEqual,
            None,
            alpha,
            LINE_CONSTANTS,
        );
        let overlay_pipeline = pipeline(
            "overlay",
            &line_layout,
            &line_shader,
            Some(&line_vertex),
            false,
            Always,
            None,
            alpha,
            LINE_CONSTANTS,
        );

        Self {
            backdrop: backdrop_pipeline,
            opaque: opaque_pipeline,
            translucent: translucent_pipeline,
            lines: line_pipeline,
            hidden_lines: hidden_line_pipeline,
            overlay: overlay_pipeline,
        }
    }
}
