//! The 3-D views inside the UI. Each view is drawn by the same [`Renderer`] as the offscreen
//! pictures, into a texture of the view's size in physical pixels, and shown as an egui image;
//! the labels are drawn by egui on top, so text is crisp at any pixel ratio.
//!
//! Mouse drag orbits (and slides a plane view like a map), the wheel or a pinch zooms, a double
//! click resets the camera; in teach mode a drag on the sphere moves the nose point A instead.

use std::collections::HashMap;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

use eframe::egui;
use eframe::egui_wgpu;
use glam::{Vec2, Vec3};

use crate::render::{Job, Renderer};
use crate::scene::{Camera, Scene, View, ViewSettings};

/// The texture format of the views: plain RGBA8 holding gamma-encoded colour, as egui expects
/// of the images it draws (the renderer encodes gamma itself for it).
const FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;

struct ViewTexture {
    texture: wgpu::Texture,
    /// Kept with the texture: in the browser each new view is a call into the page.
    view: wgpu::TextureView,
    id: egui::TextureId,
}

/// The GPU side of the views: built from eframe's wgpu state, and rebuilt from nothing but the
/// CPU state when that device changes or is lost.
pub struct GpuViews {
    device: wgpu::Device,
    renderer: Renderer,
    egui_renderer: Arc<egui::mutex::RwLock<egui_wgpu::Renderer>>,
    textures: HashMap<&'static str, ViewTexture>,
    /// The views laid out this frame, drawn together by [`GpuViews::flush`].
    pending: Vec<(&'static str, Scene)>,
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
            textures: HashMap::new(),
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

    /// Queues `scene` for view `slot` at `size` physical pixels (drawn by [`GpuViews::flush`]
    /// before egui paints); returns the image to show.
    fn draw(&mut self, slot: &'static str, scene: Scene, size: (u32, u32)) -> egui::TextureId {
        let fresh = match self.textures.get(slot) {
            Some(t) => (t.texture.width(), t.texture.height()) != size,
            None => true,
        };
        if fresh {
            let texture = self.device.create_texture(&wgpu::TextureDescriptor {
                label: Some(slot),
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
            let id = match self.textures.get(slot) {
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
            self.textures
                .insert(slot, ViewTexture { texture, view, id });
        }
        self.pending.push((slot, scene));
        self.textures[slot].id
    }

    /// Draws the views queued this frame, all in one submission.
    pub fn flush(&mut self) {
        let pending = std::mem::take(&mut self.pending);
        let jobs: Vec<Job> = pending
            .iter()
            .filter_map(|(slot, scene)| {
                let t = self.textures.get(slot)?;
                Some(Job {
                    scene,
                    target: &t.view,
                    width: t.texture.width(),
                    height: t.texture.height(),
                })
            })
            .collect();
        self.renderer.render_all(&jobs);
    }
}

impl Drop for GpuViews {
    fn drop(&mut self) {
        {
            let mut r = self.egui_renderer.write();
            for t in self.textures.values() {
                r.free_texture(&t.id);
            }
        }
    }
}

/// What the user did in a view this frame.
#[derive(Debug, Clone, Copy)]
pub struct ViewResponse {
    /// Teach mode: the nose point was dragged to (ψ, θ), radians.
    pub nose_to: Option<(f64, f64)>,
    /// Teach mode: turn the wing vector u (the bank φ) by this much, radians.
    pub turn_u: Option<f64>,
    pub hovered: bool,
    /// Where the view was drawn.
    pub rect: egui::Rect,
}

/// The camera ray through a point of the picture: origin and unit direction, world frame.
fn ray(camera: &Camera, pixel: Vec2, width: f32, height: f32) -> (Vec3, Vec3) {
    let world_from_clip = camera.clip_from_world(width / height).inverse();
    let ndc = Vec2::new(pixel.x / width * 2.0 - 1.0, 1.0 - pixel.y / height * 2.0);
    let near = world_from_clip.project_point3(ndc.extend(0.0));
    let far = world_from_clip.project_point3(ndc.extend(1.0));
    (near, (far - near).normalize())
}

/// Where a ray first meets the sphere S (centre at the origin, radius ½).
fn hit_sphere(origin: Vec3, direction: Vec3) -> Option<Vec3> {
    let r = crate::sphere::RADIUS as f32;
    let b = origin.dot(direction);
    let c = origin.length_squared() - r * r;
    let disc = b * b - c;
    (disc >= 0.0).then(|| origin + direction * (-b - disc.sqrt()))
}

/// One view: allocates `size` points, orbits/zooms from the pointer, draws the scene and its
/// labels. `teach` lets a drag on S move the nose point.
#[allow(clippy::too_many_arguments)]
pub fn show(
    ui: &mut egui::Ui,
    gpu: Option<&mut GpuViews>,
    slot: &'static str,
    settings: &mut ViewSettings,
    build: impl Fn(&ViewSettings) -> Scene,
    size: egui::Vec2,
    teach: bool,
    caption: &str,
) -> ViewResponse {
    let (rect, response) = ui.allocate_exact_size(
        size.max(egui::vec2(16.0, 16.0)),
        egui::Sense::click_and_drag(),
    );
    let mut out = ViewResponse {
        nose_to: None,
        turn_u: None,
        hovered: response.hovered(),
        rect,
    };
    let ppp = ui.ctx().pixels_per_point();
    let px = (
        ((rect.width() * ppp).round() as u32).clamp(16, 4096),
        ((rect.height() * ppp).round() as u32).clamp(16, 4096),
    );
    let on_sphere = matches!(settings.view, View::Sphere | View::Overview);
    let mut orbit = settings
        .orbit
        .unwrap_or_else(|| ViewSettings::default_orbit(settings.view));

    let mut dragged_on_sphere = false;
    // Shift-drag or a right-button drag on S turns u about A; a plain drag moves A.
    let turning = response.dragged_by(egui::PointerButton::Secondary)
        || (response.dragged() && ui.input(|i| i.modifiers.shift));
    if teach && on_sphere && turning {
        out.turn_u = Some(response.drag_delta().x as f64 * 0.01);
        dragged_on_sphere = true;
    } else if teach
        && on_sphere
        && response.dragged()
        && let Some(pointer) = response.interact_pointer_pos()
    {
        // The camera before this frame's changes, to find where the pointer is on S.
        let scene = build(settings);
        let local = (pointer - rect.min) * ppp;
        let (origin, direction) = ray(
            &scene.camera,
            Vec2::new(local.x, local.y),
            px.0 as f32,
            px.1 as f32,
        );
        if let Some(hit) = hit_sphere(origin, direction) {
            let a = hit.normalize();
            out.nose_to = Some((
                (a.y as f64).atan2(a.x as f64),
                (-a.z as f64).clamp(-1.0, 1.0).asin(),
            ));
            dragged_on_sphere = true;
        }
    }
    let on_plane = matches!(settings.view, View::Nadir | View::Zenith);
    if response.dragged() && !dragged_on_sphere {
        let d = response.drag_delta();
        if on_plane {
            // A plane view is a map (north up, east right): a drag slides it under the pointer.
            let plane_units_per_point = 2.0 * orbit.plane_half_height() / rect.height();
            orbit = orbit.panned(Vec2::new(d.y, -d.x) * plane_units_per_point);
        } else {
            orbit.azimuth -= d.x * 0.008;
            orbit.elevation = (orbit.elevation + d.y * 0.008).clamp(-1.5, 1.5);
        }
        settings.orbit = Some(orbit);
    }
    if response.hovered() {
        let (scroll, pinch) = ui.input(|i| (i.smooth_scroll_delta.y, i.zoom_delta()));
        if scroll != 0.0 || pinch != 1.0 {
            orbit.zoom = (orbit.zoom * (-scroll * 0.002).exp() / pinch).clamp(0.15, 6.0);
            settings.orbit = Some(orbit);
        }
        let keys = ui.input(|i| {
            let shift = i.modifiers.shift;
            let k = |key| shift && i.key_down(key);
            (
                k(egui::Key::ArrowLeft) as i32 - k(egui::Key::ArrowRight) as i32,
                k(egui::Key::ArrowUp) as i32 - k(egui::Key::ArrowDown) as i32,
                i.key_down(egui::Key::PageDown) as i32 - i.key_down(egui::Key::PageUp) as i32,
                i.stable_dt.min(0.1),
            )
        });
        if keys.0 != 0 || keys.1 != 0 || keys.2 != 0 {
            if on_plane {
                // Shift + arrows move the picture's centre, at a third of its height a second.
                let step = keys.3 * orbit.plane_half_height() * 0.67;
                orbit = orbit.panned(Vec2::new(keys.1 as f32, -keys.0 as f32) * step);
            } else {
                orbit.azimuth += keys.0 as f32 * 1.5 * keys.3;
                orbit.elevation = (orbit.elevation + keys.1 as f32 * 1.5 * keys.3).clamp(-1.5, 1.5);
            }
            orbit.zoom = (orbit.zoom * (keys.2 as f32 * 1.5 * keys.3).exp()).clamp(0.15, 6.0);
            settings.orbit = Some(orbit);
        }
    }
    if response.double_clicked() {
        settings.orbit = None;
    }
    let mut scene = build(settings);
    // egui draws the labels; the scene goes to the GPU queue.
    let labels = std::mem::take(&mut scene.labels);
    let camera = scene.camera;

    let painter = ui.painter_at(rect);
    match gpu {
        Some(gpu) => {
            let id = gpu.draw(slot, scene, px);
            painter.image(
                id,
                rect,
                egui::Rect::from_min_max(egui::pos2(0.0, 0.0), egui::pos2(1.0, 1.0)),
                egui::Color32::WHITE,
            );
        }
        None => {
            painter.rect_filled(rect, 4.0, egui::Color32::from_rgb(20, 24, 32));
            painter.text(
                rect.center(),
                egui::Align2::CENTER_CENTER,
                "no GPU renderer",
                egui::FontId::proportional(14.0),
                egui::Color32::LIGHT_GRAY,
            );
        }
    }
    for label in &labels {
        if let Some(p) = camera.to_pixels(label.anchor, px.0, px.1) {
            let pos = rect.min + egui::vec2(p.x, p.y) / ppp + egui::vec2(7.0, -7.0);
            let c = label.color;
            let color = egui::Color32::from_rgba_unmultiplied(
                (c[0] * 255.0) as u8,
                (c[1] * 255.0) as u8,
                (c[2] * 255.0) as u8,
                (c[3] * 255.0) as u8,
            );
            let font = egui::FontId::proportional(13.0);
            painter.text(
                pos + egui::vec2(1.0, 1.0),
                egui::Align2::LEFT_BOTTOM,
                &label.text,
                font.clone(),
                egui::Color32::from_black_alpha(200),
            );
            painter.text(pos, egui::Align2::LEFT_BOTTOM, &label.text, font, color);
        }
    }
    if !caption.is_empty() {
        // Bottom left: the top left is where the minimal UI's overlay sits.
        let galley_pos = rect.left_bottom() + egui::vec2(8.0, -6.0);
        painter.text(
            galley_pos + egui::vec2(1.0, 1.0),
            egui::Align2::LEFT_BOTTOM,
            caption,
            egui::FontId::proportional(13.0),
            egui::Color32::from_black_alpha(220),
        );
        painter.text(
            galley_pos,
            egui::Align2::LEFT_BOTTOM,
            caption,
            egui::FontId::proportional(13.0),
            egui::Color32::from_rgb(220, 226, 235),
        );
    }
    out
}
