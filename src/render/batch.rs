//! Batches: several pictures drawn with one upload per buffer, either a pass each
//! (`Renderer::render_all`) or as tiles of one texture in one pass (`Renderer::encode_tiles`),
//! each picture stage by stage.

use std::ops::Range;

use crate::scene::{MeshKind, Scene, Segment};

use super::Renderer;
use super::lines::{PADDING, PICTURE_ALIGN, label_segments};
use super::pipelines::{DrawUniform, FrameUniform, UNIFORM_STRIDE, UniformBlocks};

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
pub(super) struct Place {
    pub(super) rect: (u32, u32, u32, u32),
    pub(super) margin: u32,
}

/// Where one picture's data sits in the batch's buffers.
pub(super) struct Plan {
    pub(super) size: (u32, u32),
    /// The index of the picture's backdrop in the batch's draw uniforms (tiled batches only).
    backdrop: Option<usize>,
    /// Indices into the batch's draw uniforms; the first `opaque` are the opaque meshes.
    draws: Range<usize>,
    opaque: usize,
    lines: Range<u32>,
    overlay: Range<u32>,
}

/// A picture to draw: its scene, its top left in the target and its size, pixels.
pub(super) type Picture<'a> = (&'a Scene, (u32, u32), (u32, u32));

/// A batch's pictures, written to the GPU: where each one's data lies, and the mesh each draw
/// uniform is for (none: a backdrop).
pub(super) struct Batch {
    pub(super) plans: Vec<Plan>,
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

impl Renderer {
    /// The background that covers the most of the tiles' pixels: the pass clears to it, and
    /// only tiles of other backgrounds draw a backdrop (a software rasteriser fills a clear far
    /// faster than a triangle).
    pub(super) fn commonest_background(tiles: &[Tile]) -> [f32; 4] {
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
    pub(super) fn prepare(&mut self, pictures: &[Picture], cleared: Option<[f32; 4]>) -> Batch {
        let block = UNIFORM_STRIDE as usize;
        let mut frames = vec![0u8; pictures.len() * block];
        let mut uniforms: Vec<DrawUniform> = Vec::new();
        let mut kinds: Vec<Option<MeshKind>> = Vec::new();
        let mut segments = self.lines.take_spare();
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
                segments.extend_from_slice(&label_segments(scene, width, height));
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
        self.lines.reserve(&self.device, segments.len() as u64);
        self.lines.upload(&self.queue, segments);
        Batch { plans, kinds }
    }

    /// A pass over `target` (of `size`) that clears it to `clear`, with this renderer's depth
    /// (and multisampled colour) buffers of that size.
    pub(super) fn begin_pass<'e>(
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
    pub(super) fn draw_stages(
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
                        Stage::Backdrop => &self.pipelines.backdrop,
                        Stage::Opaque => &self.pipelines.opaque,
                        Stage::Translucent => &self.pipelines.translucent,
                        Stage::HiddenLines => &self.pipelines.hidden_lines,
                        Stage::Lines => &self.pipelines.lines,
                        Stage::Overlay => &self.pipelines.overlay,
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
                            pass.set_vertex_buffer(0, self.lines.vertices.slice(..));
                            pass.set_index_buffer(
                                self.lines.indices.slice(..),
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
