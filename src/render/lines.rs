//! The line buffer: every segment of a batch as the four corners of an indexed quad, written
//! to the GPU only where it differs from the batch before, and the labels of offscreen pictures
//! as strokes.

use std::ops::Range;

use wgpu::util::DeviceExt;

use crate::scene::{Scene, Segment};

use super::stroke_font;

/// One corner of a segment's quad: the whole segment, and which corner (0, 1 at `a`; 2, 3 at
/// `b`; odd and even on opposite sides). Segments are plain indexed quads, not instances of one
/// quad: software rasterisers (SwiftShader, behind both browser paths here) run each instance of
/// an instanced draw as a draw of its own, and a frame has thousands of segments. 32 bytes: the
/// app writes a few hundred kB of them a frame, which the browser copies again on their way to
/// its GPU process.
#[repr(C, align(8))]
#[derive(Debug, Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
pub(super) struct LineVertex {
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
pub(super) const PICTURE_ALIGN: usize = 256;
/// Segments are compared with what the buffer holds, and written when they differ, in blocks of
/// this many.
const UPLOAD_BLOCK: usize = 64;
/// What fills the gaps between pictures in the line buffer: drawn by nobody.
pub(super) const PADDING: Segment = Segment {
    a: glam::Vec3::ZERO,
    b: glam::Vec3::ZERO,
    color: [0.0; 4],
    width: 0.0,
};

/// The segments' vertex and index buffers, and what they hold.
pub(super) struct LineBuffer {
    /// Four vertices a segment, and the indices of `capacity` segment quads.
    pub(super) vertices: wgpu::Buffer,
    pub(super) indices: wgpu::Buffer,
    capacity: u64,
    /// What `vertices` holds: the last batch's segments, one a quad (padding included). Most of
    /// a frame's lines (grids, circles, labels) are the frame before's, and in the browser
    /// every byte written is copied again on its way to the GPU process, so only the blocks
    /// that changed are turned into corners and written.
    uploaded: Vec<Segment>,
    /// The batch before last's, kept for its allocation.
    spare: Vec<Segment>,
    /// The corners of the blocks being written (kept for its allocation).
    corners: Vec<LineVertex>,
    /// Bytes of segment corners the last batch wrote, and the bytes it drew from.
    pub(super) segment_bytes: (usize, usize),
}

impl LineBuffer {
    pub(super) fn new(device: &wgpu::Device) -> Self {
        let capacity = 4096;
        let (vertices, indices) = Self::resources(device, capacity);
        Self {
            vertices,
            indices,
            capacity,
            uploaded: Vec::new(),
            spare: Vec::new(),
            corners: Vec::new(),
            segment_bytes: (0, 0),
        }
    }

    /// Vertex and index buffers for `capacity` segments.
    fn resources(device: &wgpu::Device, capacity: u64) -> (wgpu::Buffer, wgpu::Buffer) {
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

    /// An empty vector to fill with the next batch's segments (the batch before last's
    /// allocation).
    pub(super) fn take_spare(&mut self) -> Vec<Segment> {
        let mut segments = std::mem::take(&mut self.spare);
        segments.clear();
        segments
    }

    /// Room for `count` segments: the buffers grow to the next power of two, and are then
    /// written whole.
    pub(super) fn reserve(&mut self, device: &wgpu::Device, count: u64) {
        if count > self.capacity {
            self.capacity = count.next_power_of_two();
            (self.vertices, self.indices) = Self::resources(device, self.capacity);
            self.uploaded.clear();
        }
    }

    /// Writes the blocks of `segments` that differ from what the buffer holds (runs of them in
    /// one write each), and keeps `segments` as what it holds. Segments are compared before
    /// they become corners: a segment is 44 bytes and its four corners 128, and most blocks
    /// are unchanged, so they are never expanded. In the page's steady WebGL2 frame the views'
    /// corner building and comparing went from about 0.27 + 0.17 to 0.04 + 0.26 ms.
    pub(super) fn upload(&mut self, queue: &wgpu::Queue, segments: Vec<Segment>) {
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
            queue.write_buffer(
                &self.vertices,
                (run.start * size) as u64,
                bytemuck::cast_slice(&self.corners),
            );
        }
        self.spare = std::mem::replace(&mut self.uploaded, segments);
    }
}

/// The labels of a scene as screen-aligned strokes at their anchors' depth (for pictures
/// made without a user interface to draw text).
pub(super) fn label_segments(scene: &Scene, width: u32, height: u32) -> Vec<Segment> {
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
