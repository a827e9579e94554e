//! The GPU side of the 3-D views: each view of a frame is drawn by the same [`Renderer`] as the
//! offscreen pictures, at the view's size in physical pixels, into a tile of one texture that
//! all the views of the frame share (one render pass, submitted with egui's own commands), and
//! shown as an egui image of its tile. The widget that lays a view out and takes its pointer
//! and keys is [`super::view_widget`].

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

use eframe::egui;
use eframe::egui_wgpu;

use crate::render::{Renderer, Tile};
use crate::scene::Scene;

/// The texture format of the views: plain RGBA8 holding gamma-encoded colour, as egui expects
/// of the images it draws (the renderer encodes gamma itself for it).
const FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;

/// The one texture all the views are drawn into, each in a tile of its own.
struct Atlas {
    texture: wgpu::Texture,
    /// Kept with the texture: in the browser each new view is a call into the page.
    view: wgpu::TextureView,
    id: egui::TextureId,
}

/// Pixels left free around every tile of the atlas: the views are drawn on screen at about
/// their own pixel size, and the free border (cleared to a view's background) keeps a filtered
/// image from taking in the edge of another view.
const TILE_PADDING: u32 = 2;

/// The atlas grows and shrinks by this many pixels a side, so a window resized by a few
/// pixels keeps its texture. Small, because every frame clears all of it.
const ATLAS_STEP: u32 = 64;

/// A view queued this frame: its scene, its size in pixels, and the image shape saved for it
/// in its painter, filled in by [`GpuViews::flush`] once the atlas is laid out.
struct QueuedView {
    scene: Scene,
    size: (u32, u32),
    painter: egui::Painter,
    shape: egui::layers::ShapeIdx,
    rect: egui::Rect,
}

/// The GPU side of the views: built from eframe's wgpu state, and rebuilt from nothing but the
/// CPU state when that device changes or is lost.
pub struct GpuViews {
    device: wgpu::Device,
    renderer: Renderer,
    egui_renderer: Arc<egui::mutex::RwLock<egui_wgpu::Renderer>>,
    atlas: Option<Atlas>,
    /// The views laid out this frame, drawn together by [`GpuViews::flush`].
    pending: Vec<QueuedView>,
    lost: Arc<AtomicBool>,
    /// Where the backend came from, for the status line ("WebGPU", "WebGL2", "Vulkan" …).
    pub backend: String,
}

/// Samples a pixel of the views on an adapter: multisampled on a GPU; not on a software
/// rasteriser (SwiftShader in the browser, lavapipe), where four samples cost more than
/// they show. On lavapipe at 1280×720 (`cargo bench --bench render`) the sphere view takes 68 ms
/// with them and 24 ms without, the nadir view 40 and 7 ms. The lines are anti-aliased by their
/// own shader either way; only the edges of the meshes lose their smoothing.
fn samples_for(info: &wgpu::AdapterInfo) -> u32 {
    if info.device_type == wgpu::DeviceType::Cpu {
        1
    } else {
        crate::render::SAMPLE_COUNT
    }
}

impl GpuViews {
    pub fn new(state: &egui_wgpu::RenderState) -> Self {
        let lost = Arc::new(AtomicBool::new(false));
        let flag = lost.clone();
        state
            .device
            .set_device_lost_callback(move |_, _| flag.store(true, Ordering::Relaxed));
        let info = state.adapter.get_info();
        let backend = match info.backend {
            wgpu::Backend::BrowserWebGpu => "WebGPU".to_string(),
            wgpu::Backend::Gl if cfg!(target_arch = "wasm32") => "WebGL2".to_string(),
            other => format!("{other:?} ({})", info.name),
        };
        let samples = samples_for(&info);
        Self {
            device: state.device.clone(),
            renderer: Renderer::with_samples(&state.device, &state.queue, FORMAT, samples),
            egui_renderer: state.renderer.clone(),
            atlas: None,
            pending: Vec::new(),
            lost,
            backend,
        }
    }

    /// Whether these resources still belong to `state`'s live device.
    pub fn is_current(&self, state: &egui_wgpu::RenderState) -> bool {
        self.device == state.device && !self.lost.load(Ordering::Relaxed)
    }

    /// The renderer that draws the views.
    pub fn renderer(&self) -> &Renderer {
        &self.renderer
    }

    /// Samples a pixel of the views.
    pub fn samples(&self) -> u32 {
        self.renderer.samples()
    }

    /// Whether the device was lost (the page must rebuild its GPU context).
    pub fn is_lost(&self) -> bool {
        self.lost.load(Ordering::Relaxed)
    }

    /// Queues `scene` to be drawn at `size` physical pixels and shown in `rect` by `painter`:
    /// the image's place in the painter's shapes is kept now (what is painted after it lies on
    /// top), and it is filled in by [`GpuViews::flush`].
    pub(super) fn draw(
        &mut self,
        scene: Scene,
        size: (u32, u32),
        painter: &egui::Painter,
        rect: egui::Rect,
    ) {
        let shape = painter.add(egui::Shape::Noop);
        self.pending.push(QueuedView {
            scene,
            size,
            painter: painter.clone(),
            shape,
            rect,
        });
    }

    /// Ends the frame's views (call it at the end of egui's pass): draws them with
    /// [`GpuViews::flush`] and hands the commands to egui's paint of this frame.
    pub fn hand_to_egui(&mut self, ctx: &egui::Context) {
        if let Some(commands) = self.flush() {
            ctx.layer_painter(egui::LayerId::background())
                .add(ViewCommands::shape(ctx, commands));
        }
    }

    /// Draws the views queued this frame into the atlas, all in one pass, fills in their
    /// images, and returns the commands, to be submitted with egui's own (see
    /// [`ViewCommands`]) before egui draws the images.
    pub fn flush(&mut self) -> Option<wgpu::CommandBuffer> {
        let pending = std::mem::take(&mut self.pending);
        if pending.is_empty() {
            return None;
        }
        let limit = self.device.limits().max_texture_dimension_2d;
        let sizes: Vec<_> = pending.iter().map(|v| v.size).collect();
        let layout = AtlasLayout::pack(&sizes, limit);
        let atlas = self.atlas_for(layout.size, limit);
        let (width, height) = (atlas.texture.width(), atlas.texture.height());
        let tiles: Vec<Tile> = pending
            .iter()
            .zip(&layout.tiles)
            .map(|(v, &(x, y, w, h))| Tile {
                scene: &v.scene,
                x,
                y,
                width: w,
                height: h,
                margin: TILE_PADDING,
            })
            .collect();
        let view = atlas.view.clone();
        let id = atlas.id;
        let commands = self.renderer.encode_tiles(&view, (width, height), &tiles);
        for (v, &(x, y, w, h)) in pending.iter().zip(&layout.tiles) {
            let uv = egui::Rect::from_min_size(
                egui::pos2(x as f32 / width as f32, y as f32 / height as f32),
                egui::vec2(w as f32 / width as f32, h as f32 / height as f32),
            );
            v.painter.set(
                v.shape,
                egui::Shape::image(id, v.rect, uv, egui::Color32::WHITE),
            );
        }
        Some(commands)
    }

    /// The atlas, made anew when it cannot hold `need` pixels, or holds over four times as many
    /// as needed (the window shrank).
    fn atlas_for(&mut self, need: (u32, u32), limit: u32) -> &Atlas {
        let fits = self.atlas.as_ref().is_some_and(|a| {
            let (w, h) = (a.texture.width(), a.texture.height());
            w >= need.0 && h >= need.1 && (w as u64 * h as u64) <= 4 * need.0 as u64 * need.1 as u64
        });
        if !fits {
            let side = |n: u32| n.next_multiple_of(ATLAS_STEP).min(limit);
            let size = (side(need.0), side(need.1));
            let texture = self.device.create_texture(&wgpu::TextureDescriptor {
                label: Some("views"),
                size: wgpu::Extent3d {
                    width: size.0,
                    height: size.1,
                    depth_or_array_layers: 1,
                },
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format: FORMAT,
                usage: wgpu::TextureUsages::RENDER_ATTACHMENT
                    | wgpu::TextureUsages::TEXTURE_BINDING,
                view_formats: &[],
            });
            let view = texture.create_view(&Default::default());
            let mut egui_renderer = self.egui_renderer.write();
            let id = match &self.atlas {
                Some(old) => {
                    egui_renderer.update_egui_texture_from_wgpu_texture(
                        &self.device,
                        &view,
                        wgpu::FilterMode::Linear,
                        old.id,
                    );
                    old.id
                }
                None => egui_renderer.register_native_texture(
                    &self.device,
                    &view,
                    wgpu::FilterMode::Linear,
                ),
            };
            self.atlas = Some(Atlas { texture, view, id });
        }
        self.atlas.as_ref().expect("just made")
    }
}

/// The views' commands of a frame, handed to egui as a paint callback so that they are
/// submitted with egui's own commands, before them: in the browser each submission is a round
/// of calls into the page's GPU API (on WebGL2 a flush, a fence and a reset of GL state).
pub struct ViewCommands(std::sync::Mutex<Option<wgpu::CommandBuffer>>);

impl ViewCommands {
    /// A shape that submits `commands` with egui's next paint. Its rectangle is one point at
    /// the top left of the screen, where it draws nothing; a callback with no area would be
    /// dropped, and its commands with it.
    pub fn shape(ctx: &egui::Context, commands: wgpu::CommandBuffer) -> egui::Shape {
        let at = ctx.content_rect().min;
        egui::Shape::Callback(egui_wgpu::Callback::new_paint_callback(
            egui::Rect::from_min_size(at, egui::vec2(1.0, 1.0)),
            ViewCommands(std::sync::Mutex::new(Some(commands))),
        ))
    }
}

impl egui_wgpu::CallbackTrait for ViewCommands {
    fn prepare(
        &self,
        _device: &wgpu::Device,
        _queue: &wgpu::Queue,
        _screen_descriptor: &egui_wgpu::ScreenDescriptor,
        _egui_encoder: &mut wgpu::CommandEncoder,
        _callback_resources: &mut egui_wgpu::CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        let taken = match self.0.lock() {
            Ok(mut commands) => commands.take(),
            Err(poisoned) => poisoned.into_inner().take(),
        };
        taken.into_iter().collect()
    }

    fn paint(
        &self,
        _info: egui::PaintCallbackInfo,
        _render_pass: &mut wgpu::RenderPass<'static>,
        _callback_resources: &egui_wgpu::CallbackResources,
    ) {
    }
}

/// Where the views lie in the atlas: rows of tiles, left to right, each tile with
/// `TILE_PADDING` (2) pixels free around it.
#[derive(Debug, Clone, PartialEq)]
pub struct AtlasLayout {
    /// (x, y, width, height) of each tile, pixels, in the order of the sizes given.
    pub tiles: Vec<(u32, u32, u32, u32)>,
    /// The pixels the tiles take, padding included.
    pub size: (u32, u32),
}

impl AtlasLayout {
    /// Rows as wide as the widest tile or 2048 pixels, whichever is more (within `limit`, the
    /// device's largest texture side). Where the tiles do not fit in `limit` × `limit`, all are
    /// halved until they do: the views are then drawn at less than their pixel size, never
    /// left out.
    pub fn pack(sizes: &[(u32, u32)], limit: u32) -> Self {
        let mut scale = 1;
        loop {
            let scaled: Vec<_> = sizes
                .iter()
                .map(|&(w, h)| ((w / scale).max(1), (h / scale).max(1)))
                .collect();
            let layout = Self::rows(&scaled, limit);
            if (layout.size.0 <= limit && layout.size.1 <= limit) || scale >= 64 {
                return layout;
            }
            scale *= 2;
        }
    }

    fn rows(sizes: &[(u32, u32)], limit: u32) -> Self {
        let cell = |n: u32| n + 2 * TILE_PADDING;
        let widest = sizes.iter().map(|s| cell(s.0)).max().unwrap_or(0);
        let row_width = widest.max(2048.min(limit));
        let (mut x, mut y, mut row_height, mut width) = (0, 0, 0, 0);
        let mut tiles = Vec::with_capacity(sizes.len());
        for &(w, h) in sizes {
            if x > 0 && x + cell(w) > row_width {
                y += row_height;
                x = 0;
                row_height = 0;
            }
            tiles.push((x + TILE_PADDING, y + TILE_PADDING, w, h));
            x += cell(w);
            width = width.max(x);
            row_height = row_height.max(cell(h));
        }
        Self {
            tiles,
            size: (width, y + row_height),
        }
    }
}

impl Drop for GpuViews {
    fn drop(&mut self) {
        if let Some(atlas) = &self.atlas {
            self.egui_renderer.write().free_texture(&atlas.id);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Whether tiles `a` and `b`, each grown by the padding, overlap.
    fn touch(a: (u32, u32, u32, u32), b: (u32, u32, u32, u32)) -> bool {
        let p = TILE_PADDING;
        let (ax0, ay0, ax1, ay1) = (a.0 - p, a.1 - p, a.0 + a.2 + p, a.1 + a.3 + p);
        let (bx0, by0, bx1, by1) = (b.0 - p, b.1 - p, b.0 + b.2 + p, b.1 + b.3 + p);
        ax0 < bx1 && bx0 < ax1 && ay0 < by1 && by0 < ay1
    }

    fn check(layout: &AtlasLayout, limit: u32) {
        assert!(
            layout.size.0 <= limit && layout.size.1 <= limit,
            "{layout:?}"
        );
        for (i, &a) in layout.tiles.iter().enumerate() {
            assert!(a.0 >= TILE_PADDING && a.1 >= TILE_PADDING, "{a:?}");
            assert!(
                a.0 + a.2 + TILE_PADDING <= layout.size.0,
                "{a:?} in {layout:?}"
            );
            assert!(
                a.1 + a.3 + TILE_PADDING <= layout.size.1,
                "{a:?} in {layout:?}"
            );
            for &b in &layout.tiles[i + 1..] {
                assert!(!touch(a, b), "{a:?} and {b:?} with their padding overlap");
            }
        }
    }

    #[test]
    fn the_views_of_a_desktop_layout_lie_apart_in_one_row_at_their_own_size() {
        let sizes = [(566, 465), (566, 465), (281, 230), (281, 230)];
        let layout = AtlasLayout::pack(&sizes, 8192);
        check(&layout, 8192);
        let drawn: Vec<_> = layout.tiles.iter().map(|t| (t.2, t.3)).collect();
        assert_eq!(drawn, sizes);
        assert_eq!(layout.size.1, 465 + 2 * TILE_PADDING);
    }

    #[test]
    fn tiles_wrap_into_rows_and_shrink_only_where_the_device_cannot_hold_them() {
        let sizes = [(1800, 900), (1800, 900), (900, 500), (400, 300)];
        let layout = AtlasLayout::pack(&sizes, 8192);
        check(&layout, 8192);
        assert!(
            layout
                .tiles
                .iter()
                .zip(&sizes)
                .all(|(t, s)| (t.2, t.3) == *s)
        );
        // On a device whose textures are at most 2048 pixels a side, every view is halved.
        let small = AtlasLayout::pack(&sizes, 2048);
        check(&small, 2048);
        let drawn: Vec<_> = small.tiles.iter().map(|t| (t.2, t.3)).collect();
        assert_eq!(drawn, [(900, 450), (900, 450), (450, 250), (200, 150)]);
    }
}
