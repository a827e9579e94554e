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

mod batch;
mod lines;
mod pipelines;

use std::collections::HashMap;

use wgpu::util::DeviceExt;

use crate::scene::{MeshKind, Scene};
use batch::Place;
pub use batch::{Job, Tile};
use lines::LineBuffer;
use mesh::Mesh;
use pipelines::{DrawUniform, FrameUniform, Pipelines, UniformBlocks};

/// Multisampling of every pass on a GPU.
pub const SAMPLE_COUNT: u32 = 4;
const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;

struct GpuMesh {
    vertices: wgpu::Buffer,
    count: u32,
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
    lines: LineBuffer,
    meshes: HashMap<MeshKind, GpuMesh>,
    pipelines: Pipelines,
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
        let pipelines = Pipelines::new(device, format, samples, &frame_blocks, &draw_blocks);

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
            lines: LineBuffer::new(device),
            meshes,
            pipelines,
            targets: Vec::new(),
        }
    }

    /// The bytes of segment data the last batch wrote to the GPU, and the bytes its segments
    /// take (what it would write without comparing with the batch before).
    pub fn segment_bytes(&self) -> (usize, usize) {
        self.lines.segment_bytes
    }

    /// Samples a pixel of every pass.
    pub fn samples(&self) -> u32 {
        self.samples
    }

    /// The format of the textures this renderer draws into.
    pub fn format(&self) -> wgpu::TextureFormat {
        self.format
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
}
