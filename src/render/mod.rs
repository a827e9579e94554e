//! The wgpu renderer: `Renderer::render(&Scene, target)` draws one frame into a texture it is
//! given, with its own depth buffer (and colour buffer, when multisampled), so the same code
//! serves the browser, the native window and the offscreen tests. `Renderer::render_all` draws
//! several pictures with one upload per buffer and one submission, a pass each;
//! `Renderer::encode_tiles` draws them as tiles of one texture in one pass (the app's views of
//! a frame), and leaves the submission to the caller.
//!
//! Order of drawing: opaque meshes, translucent meshes (both write depth), the lines twice —
//! dimmed where a surface hides them, in full where nothing does (lines write no depth, so the
//! segments of a polyline never cut each other) — and the overlay lines on top. Lines are
//! thick, anti-aliased quads expanded in screen space (`shaders/lines.wgsl`); meshes are lit
//! two-sided (`shaders/mesh.wgsl`). All GPU resources are built from CPU data, so a lost device
//! is replaced by building a new `Renderer`.

pub mod mesh;
pub mod offscreen;
pub mod stroke_font;

use std::collections::HashMap;
use std::ops::Range;

use wgpu::util::DeviceExt;

use crate::scene::{MeshKind, Scene, Segment};
use mesh::{Mesh, Vertex};

/// Multisampling of every pass on a GPU.
pub const SAMPLE_COUNT: u32 = 4;
const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;
/// How much of a line shows through the surface of S or a plane in front of it (its second
/// instance; see `shaders/lines.wgsl`).
const HIDDEN_LINE_VISIBILITY: f64 = 0.3;
/// The constants of every line pipeline: the same for all, so that they share a program on GL.
const LINE_CONSTANTS: &[(&str, f64)] = &[("hidden_visibility", HIDDEN_LINE_VISIBILITY)];
/// Uniform blocks (per picture and per draw) are this far apart: the minimum dynamic-offset
/// alignment.
const UNIFORM_STRIDE: u64 = 256;

#[repr(C)]
#[derive(Debug, Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct FrameUniform {
    clip_from_world: [[f32; 4]; 4],
    eye: [f32; 4],
    viewport: [f32; 4],
    /// Where the picture's top left lies in its target, pixels (x, y; the rest unused): a
    /// fragment's position counts from the target's corner, not the viewport's.
    origin: [f32; 4],
}

#[repr(C)]
#[derive(Debug, Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct DrawUniform {
    world_from_model: [[f32; 4]; 4],
    color: [f32; 4],
}

/// One corner of a segment's quad: the whole segment, and which corner (0, 1 at `a`; 2, 3 at
/// `b`; odd and even on opposite sides). Segments are plain indexed quads, not instances of one
/// quad: software rasterisers (SwiftShader, behind both browser paths here) run each instance of
/// an instanced draw as a draw of its own, and a frame has thousands of segments. 32 bytes: the
/// app writes a few hundred kB of them a frame, which the browser copies again on their way to
/// its GPU process.
#[repr(C, align(8))]
#[derive(Debug, Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct LineVertex {
    a: [f32; 3],
    b: [f32; 3],
    /// sRGB, straight alpha, 8 bits a channel.
    color: [u8; 4],
    /// Width in 1/256 pixel (of a 720-pixel-high picture), and the corner.
    width_corner: [u16; 2],
}

/// Widths are stored in this fraction of a pixel.
const WIDTH_UNITS: f32 = 256.0;

impl LineVertex {
    /// Appends the four corners of each of `segments` to `out` (the views write about 19 000
    /// corners a frame).
    fn push_corners(out: &mut Vec<Self>, segments: &[Segment]) {
        out.reserve(4 * segments.len());
        for s in segments {
            // Rounded by adding one half before the (saturating) cast: wasm has no instruction
            // for `f32::round`, which is a call into a software `roundf` there, five a segment.
            // In the page's steady WebGL2 frame, building the views' corners went from about
            // 0.35 to 0.27 ms.
            let color = s.color.map(|c| (c.clamp(0.0, 1.0) * 255.0 + 0.5) as u8);
            // Saturating: 255 pixels is wider than any line drawn.
            let width = (s.width.max(0.0) * WIDTH_UNITS + 0.5) as u16;
            let (a, b) = (s.a.to_array(), s.b.to_array());
            for corner in 0..4 {
                out.push(Self {
                    a,
                    b,
                    color,
                    width_corner: [width, corner],
                });
            }
        }
    }
}

/// The two triangles of segment quad `k`, whose corners are vertices 4k..4k+4.
const QUAD_INDICES: [u32; 6] = [0, 1, 2, 2, 1, 3];
/// Each picture's segments start at a multiple of this many segments in the batch's buffer, so
/// that a picture whose segment count changes (a growing trail) does not move the next ones.
const PICTURE_ALIGN: usize = 256;
/// Segments are compared with what the buffer holds, and written when they differ, in blocks of
/// this many.
const UPLOAD_BLOCK: usize = 64;
/// What fills the gaps between pictures in the line buffer: drawn by nobody.
const PADDING: Segment = Segment {
    a: glam::Vec3::ZERO,
    b: glam::Vec3::ZERO,
    color: [0.0; 4],
    width: 0.0,
};

struct GpuMesh {
    vertices: wgpu::Buffer,
    count: u32,
}

/// One picture of a batch: `scene` drawn into `target`, a view of a `width` × `height` texture
/// of the renderer's format usable as a render attachment.
pub struct Job<'a> {
    pub scene: &'a Scene,
    pub target: &'a wgpu::TextureView,
    pub width: u32,
    pub height: u32,
}

/// One picture of a tiled batch ([`Renderer::encode_tiles`]): `scene` drawn into the rectangle
/// at (`x`, `y`), `width` × `height` pixels, of the batch's target, and its background also
/// over `margin` pixels around it (free pixels a filtered image of the tile may take in).
pub struct Tile<'a> {
    pub scene: &'a Scene,
    pub x: u32,
    pub y: u32,
    pub width: u32,
    pub height: u32,
    pub margin: u32,
}

/// Where a picture of a tiled pass goes: (x, y, width, height) of the target, pixels, and the
/// margin its backdrop covers around that.
#[derive(Clone, Copy)]
struct Place {
    rect: (u32, u32, u32, u32),
    margin: u32,
}

/// Where one picture's data sits in the batch's buffers.
struct Plan {
    size: (u32, u32),
    /// The index of the picture's backdrop in the batch's draw uniforms (tiled batches only).
    backdrop: Option<usize>,
    /// Indices into the batch's draw uniforms; the first `opaque` are the opaque meshes.
    draws: Range<usize>,
    opaque: usize,
    lines: Range<u32>,
    overlay: Range<u32>,
}

/// A picture to draw: its scene, its top left in the target and its size, pixels.
type Picture<'a> = (&'a Scene, (u32, u32), (u32, u32));

/// A batch's pictures, written to the GPU: where each one's data lies, and the mesh each draw
/// uniform is for (none: a backdrop).
struct Batch {
    plans: Vec<Plan>,
    kinds: Vec<Option<MeshKind>>,
}

/// The stages of a picture, in the order they are drawn.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Stage {
    Backdrop,
    Opaque,
    Translucent,
    HiddenLines,
    Lines,
    Overlay,
}

impl Stage {
    const ALL: [Stage; 6] = [
        Stage::Backdrop,
        Stage::Opaque,
        Stage::Translucent,
        Stage::HiddenLines,
        Stage::Lines,
        Stage::Overlay,
    ];
}

/// A uniform buffer of blocks `UNIFORM_STRIDE` apart, bound one block at a time by a dynamic
/// offset (one frame block per picture of a batch, one draw block per mesh draw); it grows to
/// the next power of two when a batch needs more blocks.
struct UniformBlocks {
    layout: wgpu::BindGroupLayout,
    buffer: wgpu::Buffer,
    group: wgpu::BindGroup,
    /// The size of one block's data, bytes.
    block: u64,
    capacity: u64,
}

impl UniformBlocks {
    fn new(device: &wgpu::Device, label: &str, block: usize, capacity: u64) -> Self {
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
    fn reserve(&mut self, device: &wgpu::Device, count: usize) {
        if count as u64 > self.capacity {
            self.capacity = (count as u64).next_power_of_two();
            (self.buffer, self.group) =
                Self::resources(device, &self.layout, self.block, self.capacity);
        }
    }

    /// The dynamic offset of block `index`.
    fn offset(index: usize) -> u32 {
        (index as u64 * UNIFORM_STRIDE) as u32
    }
}

struct Targets {
    size: (u32, u32),
    /// The multisampled colour buffer; none without multisampling, where a pass draws into its
    /// job's target directly.
    color: Option<wgpu::TextureView>,
    depth: wgpu::TextureView,
}

/// Draws [`Scene`]s into textures of one format.
pub struct Renderer {
    device: wgpu::Device,
    queue: wgpu::Queue,
    format: wgpu::TextureFormat,
    samples: u32,
    frame_blocks: UniformBlocks,
    draw_blocks: UniformBlocks,
    /// Four vertices a segment, and the indices of `line_capacity` segment quads.
    line_vertices: wgpu::Buffer,
    line_indices: wgpu::Buffer,
    line_capacity: u64,
    /// What `line_vertices` holds: the last batch's segments, one a quad (padding included).
    /// Most of a frame's lines (grids, circles, labels) are the frame before's, and in the
    /// browser every byte written is copied again on its way to the GPU process, so only the
    /// blocks that changed are turned into corners and written.
    uploaded: Vec<Segment>,
    /// The batch before last's, kept for its allocation.
    spare: Vec<Segment>,
    /// The corners of the blocks being written (kept for its allocation).
    corners: Vec<LineVertex>,
    /// Bytes of segment corners the last batch wrote, and the bytes it drew from.
    segment_bytes: (usize, usize),
    meshes: HashMap<MeshKind, GpuMesh>,
    /// Fills one picture of a tiled batch with its background (see [`Renderer::encode_tiles`]).
    backdrop_pipeline: wgpu::RenderPipeline,
    opaque_pipeline: wgpu::RenderPipeline,
    translucent_pipeline: wgpu::RenderPipeline,
    line_pipeline: wgpu::RenderPipeline,
    hidden_line_pipeline: wgpu::RenderPipeline,
    overlay_pipeline: wgpu::RenderPipeline,
    /// Depth (and multisampled colour) per picture size, most recently used last: one renderer
    /// draws several views of different sizes each frame without recreating them.
    targets: Vec<Targets>,
}

/// Picture sizes whose targets are kept.
const KEPT_TARGETS: usize = 6;

impl Renderer {
    /// A renderer for targets of `format` (an sRGB format gives correct blending), multisampled
    /// `SAMPLE_COUNT` times.
    pub fn new(device: &wgpu::Device, queue: &wgpu::Queue, format: wgpu::TextureFormat) -> Self {
        Self::with_samples(device, queue, format, SAMPLE_COUNT)
    }

    /// A renderer whose passes take `samples` samples a pixel (1: no multisampling).
    pub fn with_samples(
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        format: wgpu::TextureFormat,
        samples: u32,
    ) -> Self {
        let frame_blocks =
            UniformBlocks::new(device, "frame", std::mem::size_of::<FrameUniform>(), 4);
        let draw_blocks =
            UniformBlocks::new(device, "draw", std::mem::size_of::<DrawUniform>(), 64);
        let line_capacity = 4096;
        let (line_vertices, line_indices) = Self::line_resources(device, line_capacity);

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
            bind_group_layouts: &[Some(&frame_blocks.layout), Some(&draw_blocks.layout)],
            immediate_size: 0,
        });
        let line_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("lines"),
            bind_group_layouts: &[Some(&frame_blocks.layout)],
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

        let upload = |mesh: Mesh| GpuMesh {
            vertices: device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some("mesh"),
                contents: bytemuck::cast_slice(&mesh.vertices),
                usage: wgpu::BufferUsages::VERTEX,
            }),
            count: mesh.vertices.len() as u32,
        };
        let mut meshes = HashMap::new();
        meshes.insert(MeshKind::Sphere, upload(Mesh::uv_sphere(48, 96)));
        meshes.insert(MeshKind::Square, upload(Mesh::square()));
        // The model is part of the binary and tested to parse; an empty mesh would only hide
        // the aircraft, never stop the frame.
        meshes.insert(
            MeshKind::Aircraft,
            upload(Mesh::from_obj(mesh::MONOPLANE_OBJ).unwrap_or_default()),
        );

        Self {
            device: device.clone(),
            queue: queue.clone(),
            format,
            samples,
            frame_blocks,
            draw_blocks,
            line_vertices,
            line_indices,
            line_capacity,
            uploaded: Vec::new(),
            spare: Vec::new(),
            corners: Vec::new(),
            segment_bytes: (0, 0),
            meshes,
            backdrop_pipeline,
            opaque_pipeline,
            translucent_pipeline,
            line_pipeline,
            hidden_line_pipeline,
            overlay_pipeline,
            targets: Vec::new(),
        }
    }

    /// The bytes of segment data the last batch wrote to the GPU, and the bytes its segments
    /// take (what it would write without comparing with the batch before).
    pub fn segment_bytes(&self) -> (usize, usize) {
        self.segment_bytes
    }

    /// Samples a pixel of every pass.
    pub fn samples(&self) -> u32 {
        self.samples
    }

    /// The format of the textures this renderer draws into.
    pub fn format(&self) -> wgpu::TextureFormat {
        self.format
    }

    /// Vertex and index buffers for `capacity` segments.
    fn line_resources(device: &wgpu::Device, capacity: u64) -> (wgpu::Buffer, wgpu::Buffer) {
        let vertices = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("segment corners"),
            size: capacity * 4 * std::mem::size_of::<LineVertex>() as u64,
            usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let indices: Vec<u32> = (0..capacity as u32)
            .flat_map(|k| QUAD_INDICES.map(|i| 4 * k + i))
            .collect();
        let indices = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("segment quads"),
            contents: bytemuck::cast_slice(&indices),
            usage: wgpu::BufferUsages::INDEX,
        });
        (vertices, indices)
    }

    fn targets(&mut self, size: (u32, u32)) -> &Targets {
        if let Some(i) = self.targets.iter().position(|t| t.size == size) {
            let kept = self.targets.remove(i);
            self.targets.push(kept);
        } else {
            let texture = |label: &str, format: wgpu::TextureFormat| {
                self.device
                    .create_texture(&wgpu::TextureDescriptor {
                        label: Some(label),
                        size: wgpu::Extent3d {
                            width: size.0,
                            height: size.1,
                            depth_or_array_layers: 1,
                        },
                        mip_level_count: 1,
                        sample_count: self.samples,
                        dimension: wgpu::TextureDimension::D2,
                        format,
                        usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
                        view_formats: &[],
                    })
                    .create_view(&Default::default())
            };
            let targets = Targets {
                size,
                color: (self.samples > 1).then(|| texture("multisampled colour", self.format)),
                depth: texture("depth", DEPTH_FORMAT),
            };
            if self.targets.len() >= KEPT_TARGETS {
                self.targets.remove(0);
            }
            self.targets.push(targets);
        }
        self.targets.last().expect("just kept")
    }

    /// The labels of a scene as screen-aligned strokes at their anchors' depth (for pictures
    /// made without a user interface to draw text).
    fn label_segments(scene: &Scene, width: u32, height: u32) -> Vec<Segment> {
        let camera = &scene.camera;
        let clip_from_world = camera.clip_from_world(width as f32 / height as f32);
        let world_from_clip = clip_from_world.inverse();
        let size = (height as f32 / 720.0).max(0.7);
        let mut segments = Vec::new();
        for label in &scene.labels {
            let clip = clip_from_world * label.anchor.extend(1.0);
            if clip.w <= 0.0 {
                continue;
            }
            let ndc = clip.truncate() / clip.w;
            let anchor = glam::Vec2::new(
                (ndc.x + 1.0) * 0.5 * width as f32,
                (1.0 - ndc.y) * 0.5 * height as f32,
            );
            let to_world = |pixel: glam::Vec2| {
                let p = glam::Vec4::new(
                    pixel.x / width as f32 * 2.0 - 1.0,
                    1.0 - pixel.y / height as f32 * 2.0,
                    ndc.z,
                    1.0,
                );
                let w = world_from_clip * p;
                w.truncate() / w.w
            };
            let offset = glam::Vec2::new(9.0, -9.0) * size;
            for (a, b) in stroke_font::layout(&label.text, 15.0 * size, offset) {
                let (a, b) = (to_world(anchor + a), to_world(anchor + b));
                // A dark halo under each stroke keeps the text readable over lines.
                segments.push(Segment {
                    a,
                    b,
                    color: [0.02, 0.03, 0.05, 0.8],
                    width: 4.5,
                });
            }
            for (a, b) in stroke_font::layout(&label.text, 15.0 * size, offset) {
                segments.push(Segment {
                    a: to_world(anchor + a),
                    b: to_world(anchor + b),
                    color: label.color,
                    width: 1.7,
                });
            }
        }
        segments
    }

    /// Writes the blocks of `segments` that differ from what the buffer holds (runs of them in
    /// one write each), and keeps `segments` as what it holds. Segments are compared before
    /// they become corners: a segment is 44 bytes and its four corners 128, and most blocks
    /// are unchanged, so they are never expanded. In the page's steady WebGL2 frame the views'
    /// corner building and comparing went from about 0.27 + 0.17 to 0.04 + 0.26 ms.
    fn upload_segments(&mut self, segments: Vec<Segment>) {
        let held = |k: usize, end: usize| self.uploaded.get(k..end) == Some(&segments[k..end]);
        let mut runs: Vec<Range<usize>> = Vec::new();
        for start in (0..segments.len()).step_by(UPLOAD_BLOCK) {
            let end = (start + UPLOAD_BLOCK).min(segments.len());
            if held(start, end) {
                continue;
            }
            match runs.last_mut() {
                Some(run) if run.end == start => run.end = end,
                _ => runs.push(start..end),
            }
        }
        let size = 4 * std::mem::size_of::<LineVertex>();
        let written = runs.iter().map(|run| run.len() * size).sum();
        self.segment_bytes = (written, segments.len() * size);
        for run in runs {
            self.corners.clear();
            LineVertex::push_corners(&mut self.corners, &segments[run.clone()]);
            self.queue.write_buffer(
                &self.line_vertices,
                (run.start * size) as u64,
                bytemuck::cast_slice(&self.corners),
            );
        }
        self.spare = std::mem::replace(&mut self.uploaded, segments);
    }

    /// Draws `scene` into `target` (a view of a `width` × `height` texture of this renderer's
    /// format, usable as a render attachment), and submits the work.
    pub fn render(&mut self, scene: &Scene, target: &wgpu::TextureView, width: u32, height: u32) {
        self.render_all(&[Job {
            scene,
            target,
            width,
            height,
        }]);
    }

    /// Draws every job, in order, with one upload per buffer, one command encoder and one
    /// submission (a pass per job).
    pub fn render_all(&mut self, jobs: &[Job]) {
        if jobs.is_empty() {
            return;
        }
        let pictures: Vec<_> = jobs
            .iter()
            .map(|job| (job.scene, (0, 0), (job.width.max(1), job.height.max(1))))
            .collect();
        let batch = self.prepare(&pictures, None);
        let mut encoder = self
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("pictures"),
            });
        for (j, job) in jobs.iter().enumerate() {
            let mut pass = self.begin_pass(
                &mut encoder,
                job.target,
                batch.plans[j].size,
                job.scene.clear,
            );
            self.draw_stages(&mut pass, &batch, &[(j, None)]);
        }
        self.queue.submit([encoder.finish()]);
    }

    /// Records every tile into its rectangle of `target` (a view of a texture of `size` of this
    /// renderer's format, usable as a render attachment), all in one pass, and returns the
    /// commands for the caller to submit (the app hands them to egui's submission of the frame).
    /// Each tile is the picture its scene would be alone at the tile's size. The pass clears
    /// `target` with the background that covers the most of the tiles, and draws each other
    /// tile's own first, over the tile and its margin; what lies outside every tile keeps the
    /// clear.
    ///
    /// On WebGL2 every pass costs wgpu a framebuffer rebuilt and a dozen state calls, and every
    /// pipeline bound restates blending, depth, stencil and each vertex attribute; so the app's
    /// views share one texture and one pass, drawn stage by stage (every tile's backdrop, then
    /// every tile's opaque meshes, and so on) with each pipeline bound once.
    pub fn encode_tiles(
        &mut self,
        target: &wgpu::TextureView,
        size: (u32, u32),
        tiles: &[Tile],
    ) -> wgpu::CommandBuffer {
        let mut encoder = self
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("tiles"),
            });
        if !tiles.is_empty() {
            let clear = Self::commonest_background(tiles);
            let places: Vec<_> = tiles
                .iter()
                .map(|t| Place {
                    rect: (t.x, t.y, t.width.max(1), t.height.max(1)),
                    margin: t.margin,
                })
                .collect();
            let pictures: Vec<_> = tiles
                .iter()
                .zip(&places)
                .map(|(t, p)| (t.scene, (p.rect.0, p.rect.1), (p.rect.2, p.rect.3)))
                .collect();
            let batch = self.prepare(&pictures, Some(clear));
            let mut pass = self.begin_pass(&mut encoder, target, size, clear);
            let entries: Vec<_> = places.into_iter().map(Some).enumerate().collect();
            self.draw_stages(&mut pass, &batch, &entries);
        }
        encoder.finish()
    }

    /// The background that covers the most of the tiles' pixels: the pass clears to it, and
    /// only tiles of other backgrounds draw a backdrop (a software rasteriser fills a clear far
    /// faster than a triangle).
    fn commonest_background(tiles: &[Tile]) -> [f32; 4] {
        let mut areas: Vec<([f32; 4], u64)> = Vec::new();
        for t in tiles {
            let area = t.width as u64 * t.height as u64;
            match areas.iter_mut().find(|(c, _)| *c == t.scene.clear) {
                Some((_, sum)) => *sum += area,
                None => areas.push((t.scene.clear, area)),
            }
        }
        areas
            .iter()
            .max_by_key(|(_, area)| *area)
            .map_or([0.0; 4], |(c, _)| *c)
    }

    /// Writes the uniforms and segments of `pictures` (scene, top left in the target and size,
    /// pixels), and says where each picture's data lies. With `cleared` (the colour a tiled
    /// pass clears its target to), each picture of another background gets a backdrop draw.
    fn prepare(&mut self, pictures: &[Picture], cleared: Option<[f32; 4]>) -> Batch {
        let block = UNIFORM_STRIDE as usize;
        let mut frames = vec![0u8; pictures.len() * block];
        let mut uniforms: Vec<DrawUniform> = Vec::new();
        let mut kinds: Vec<Option<MeshKind>> = Vec::new();
        let mut segments = std::mem::take(&mut self.spare);
        segments.clear();
        let mut plans = Vec::with_capacity(pictures.len());
        for (j, &(scene, (x, y), (width, height))) in pictures.iter().enumerate() {
            let frame = FrameUniform {
                clip_from_world: scene
                    .camera
                    .clip_from_world(width as f32 / height as f32)
                    .to_cols_array_2d(),
                eye: scene.camera.eye.extend(1.0).to_array(),
                // Line widths are given for a 720-pixel-high picture; below ~500 pixels they
                // stop shrinking, so small pictures keep visible lines.
                viewport: [
                    width as f32,
                    height as f32,
                    (height as f32 / 720.0).max(0.7),
                    if self.format.is_srgb() { 0.0 } else { 1.0 },
                ],
                origin: [x as f32, y as f32, 0.0, 0.0],
            };
            frames[j * block..][..std::mem::size_of::<FrameUniform>()]
                .copy_from_slice(bytemuck::bytes_of(&frame));
            let backdrop = cleared.filter(|c| *c != scene.clear).map(|_| {
                uniforms.push(DrawUniform {
                    world_from_model: glam::Mat4::IDENTITY.to_cols_array_2d(),
                    color: scene.clear,
                });
                kinds.push(None);
                uniforms.len() - 1
            });
            let first_draw = uniforms.len();
            for d in scene.opaque.iter().chain(scene.translucent.iter()) {
                uniforms.push(DrawUniform {
                    world_from_model: d.world_from_model.to_cols_array_2d(),
                    color: d.color,
                });
                kinds.push(Some(d.kind));
            }
            let count = |segments: &Vec<Segment>| segments.len() as u32;
            let aligned = segments.len().next_multiple_of(PICTURE_ALIGN);
            segments.resize(aligned, PADDING);
            let first_line = count(&segments);
            segments.extend_from_slice(&scene.lines);
            let first_overlay = count(&segments);
            segments.extend_from_slice(&scene.overlay);
            if scene.draw_labels {
                segments.extend_from_slice(&Self::label_segments(scene, width, height));
            }
            plans.push(Plan {
                size: (width, height),
                backdrop,
                draws: first_draw..uniforms.len(),
                opaque: scene.opaque.len(),
                lines: first_line..first_overlay,
                overlay: first_overlay..count(&segments),
            });
        }

        self.frame_blocks.reserve(&self.device, pictures.len());
        self.queue
            .write_buffer(&self.frame_blocks.buffer, 0, &frames);
        self.draw_blocks.reserve(&self.device, uniforms.len());
        if !uniforms.is_empty() {
            let mut bytes = vec![0u8; uniforms.len() * block];
            for (k, uniform) in uniforms.iter().enumerate() {
                bytes[k * block..][..std::mem::size_of::<DrawUniform>()]
                    .copy_from_slice(bytemuck::bytes_of(uniform));
            }
            self.queue.write_buffer(&self.draw_blocks.buffer, 0, &bytes);
        }
        let segment_count = segments.len() as u64;
        if segment_count > self.line_capacity {
            self.line_capacity = segment_count.next_power_of_two();
            (self.line_vertices, self.line_indices) =
                Self::line_resources(&self.device, self.line_capacity);
            self.uploaded.clear();
        }
        self.upload_segments(segments);
        Batch { plans, kinds }
    }

    /// A pass over `target` (of `size`) that clears it to `clear`, with this renderer's depth
    /// (and multisampled colour) buffers of that size.
    fn begin_pass<'e>(
        &mut self,
        encoder: &'e mut wgpu::CommandEncoder,
        target: &wgpu::TextureView,
        size: (u32, u32),
        clear: [f32; 4],
    ) -> wgpu::RenderPass<'e> {
        let srgb_target = self.format.is_srgb();
        let linear = |c: f32| {
            if srgb_target {
                (c as f64).powf(2.2)
            } else {
                c as f64
            }
        };
        let targets = self.targets(size);
        let (color, depth) = (targets.color.clone(), targets.depth.clone());
        encoder
            .begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("scene"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: color.as_ref().unwrap_or(target),
                    depth_slice: None,
                    resolve_target: color.as_ref().map(|_| target),
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(wgpu::Color {
                            r: linear(clear[0]),
                            g: linear(clear[1]),
                            b: linear(clear[2]),
                            a: clear[3] as f64,
                        }),
                        // Multisampled: only the resolved picture is kept.
                        store: if color.is_some() {
                            wgpu::StoreOp::Discard
                        } else {
                            wgpu::StoreOp::Store
                        },
                    },
                })],
                depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                    view: &depth,
                    depth_ops: Some(wgpu::Operations {
                        load: wgpu::LoadOp::Clear(1.0),
                        store: wgpu::StoreOp::Discard,
                    }),
                    stencil_ops: None,
                }),
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            })
            .forget_lifetime()
    }

    /// Draws the pictures `entries` names (an index into `batch`'s plans, and the rectangle of
    /// the pass's target it goes to, or none for the whole target) stage by stage: each
    /// picture's backdrop, then opaque meshes, translucent meshes, the lines dimmed where
    /// hidden, the lines, the overlay. Pictures in one pass lie in rectangles of their own with
    /// depth cleared once, so they cannot touch each other, and each keeps its own order.
    ///
    /// A pipeline is bound only for draws that use it, and a mesh's vertices only when they
    /// change: on WebGL2, wgpu sets every piece of a pipeline's state (blend, depth, stencil,
    /// culling, each vertex attribute) with its own GL call when it is bound, and the plane
    /// views draw no meshes at all.
    fn draw_stages(
        &self,
        pass: &mut wgpu::RenderPass,
        batch: &Batch,
        entries: &[(usize, Option<Place>)],
    ) {
        #[derive(Clone, Copy, PartialEq)]
        enum Bound {
            Mesh(MeshKind),
            Lines,
        }
        let mut bound: Option<Bound> = None;
        let mut current: Option<usize> = None;
        let quads = |segments: &Range<usize>| 6 * segments.start as u32..6 * segments.end as u32;
        let wide = |r: &Range<u32>| r.start as usize..r.end as usize;
        for stage in Stage::ALL {
            if stage == Stage::Opaque {
                // The backdrops' viewports took in the margins.
                current = None;
            }
            let mut pipeline_set = false;
            for &(j, place) in entries {
                let plan = &batch.plans[j];
                let split = plan.draws.start + plan.opaque;
                let work = match stage {
                    Stage::Backdrop => plan.backdrop.map_or(0..0, |k| k..k + 1),
                    Stage::Opaque => plan.draws.start..split,
                    Stage::Translucent => split..plan.draws.end,
                    Stage::HiddenLines | Stage::Lines => wide(&plan.lines),
                    Stage::Overlay => wide(&plan.overlay),
                };
                if work.is_empty() {
                    continue;
                }
                if !pipeline_set {
                    pass.set_pipeline(match stage {
                        Stage::Backdrop => &self.backdrop_pipeline,
                        Stage::Opaque => &self.opaque_pipeline,
                        Stage::Translucent => &self.translucent_pipeline,
                        Stage::HiddenLines => &self.hidden_line_pipeline,
                        Stage::Lines => &self.line_pipeline,
                        Stage::Overlay => &self.overlay_pipeline,
                    });
                    pipeline_set = true;
                }
                if current != Some(j) {
                    if let Some(place) = place {
                        // The backdrop covers the tile's margin too.
                        let margin = if stage == Stage::Backdrop {
                            place.margin
                        } else {
                            0
                        };
                        let (x, y, w, h) = place.rect;
                        let (x, y) = (x.saturating_sub(margin), y.saturating_sub(margin));
                        let (w, h) = (w + 2 * margin, h + 2 * margin);
                        pass.set_viewport(x as f32, y as f32, w as f32, h as f32, 0.0, 1.0);
                        pass.set_scissor_rect(x, y, w, h);
                    }
                    pass.set_bind_group(0, &self.frame_blocks.group, &[UniformBlocks::offset(j)]);
                    current = Some(j);
                }
                match stage {
                    Stage::Backdrop | Stage::Opaque | Stage::Translucent => {
                        for k in work {
                            pass.set_bind_group(
                                1,
                                &self.draw_blocks.group,
                                &[UniformBlocks::offset(k)],
                            );
                            match batch.kinds[k] {
                                None => pass.draw(0..3, 0..1),
                                Some(kind) => {
                                    let mesh = &self.meshes[&kind];
                                    if bound != Some(Bound::Mesh(kind)) {
                                        pass.set_vertex_buffer(0, mesh.vertices.slice(..));
                                        bound = Some(Bound::Mesh(kind));
                                    }
                                    pass.draw(0..mesh.count, 0..1);
                                }
                            }
                        }
                    }
                    Stage::HiddenLines | Stage::Lines | Stage::Overlay => {
                        if bound != Some(Bound::Lines) {
                            pass.set_vertex_buffer(0, self.line_vertices.slice(..));
                            pass.set_index_buffer(
                                self.line_indices.slice(..),
                                wgpu::IndexFormat::Uint32,
                            );
                            bound = Some(Bound::Lines);
                        }
                        // The hidden lines are the lines' second instance (see lines.wgsl).
                        let instance = u32::from(stage == Stage::HiddenLines);
                        pass.draw_indexed(quads(&work), 0, instance..instance + 1);
                    }
                }
            }
        }
    }
}
