//! The app's frames without a window: its model and UI run on an egui context fed with
//! synthetic input, and, where a wgpu adapter exists, painted as eframe paints them. The layout,
//! camera and paint tests and the frame and paint benchmarks all drive the app through this,
//! so they run exactly the frame the window and the page run.

use std::sync::Arc;

use eframe::{egui, egui_wgpu};

use super::Workbench;
use super::atlas::GpuViews;
use crate::app_model::AppModel;
use crate::notice::Notice;
use crate::options::AppOptions;

/// The input of frame number `frame` of a screen of `size` points (one point a pixel), on a
/// 60 Hz clock, with `events`.
pub fn frame_input(frame: u64, size: egui::Vec2, events: Vec<egui::Event>) -> egui::RawInput {
    egui::RawInput {
        screen_rect: Some(egui::Rect::from_min_size(egui::Pos2::ZERO, size)),
        time: Some(frame as f64 / 60.0),
        events,
        ..Default::default()
    }
}

/// The primary button pressed or released at `pos`, as a mouse or a finger sends it.
pub fn primary_button(pos: egui::Pos2, pressed: bool) -> egui::Event {
    egui::Event::PointerButton {
        pos,
        button: egui::PointerButton::Primary,
        pressed,
        modifiers: egui::Modifiers::NONE,
    }
}

/// `key` pressed, with no modifier.
pub fn key_pressed(key: egui::Key) -> egui::Event {
    egui::Event::Key {
        key,
        physical_key: None,
        pressed: true,
        repeat: false,
        modifiers: egui::Modifiers::NONE,
    }
}

/// Finger `id` at `pos` (points), as a phone's touch screen reports it.
pub fn touch(id: u64, phase: egui::TouchPhase, pos: egui::Pos2) -> egui::Event {
    egui::Event::Touch {
        device_id: egui::TouchDeviceId(1),
        id: egui::TouchId(id),
        phase,
        pos,
        force: None,
    }
}

/// What becomes of the views' GPU work at the end of a frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ViewWork {
    /// Handed to egui as a paint callback, as the app does.
    HandToEgui,
    /// Returned to the caller.
    Return,
}

/// One app instance run frame by frame at a fixed screen size, 1/60 s a frame.
pub struct HeadlessApp {
    pub model: AppModel,
    pub bench: Workbench,
    pub ctx: egui::Context,
    pub size: egui::Vec2,
    frame: u64,
    /// Files dropped on the window in the next frame.
    drops: Vec<egui::DroppedFileHandle>,
}

impl HeadlessApp {
    /// The app for page options `query` on a screen of `size` points, and the notices its
    /// options gave.
    pub fn new(query: &str, size: egui::Vec2) -> (Self, Vec<Notice>) {
        let (options, mut notices) = AppOptions::from_query(query);
        let (model, model_notices) = AppModel::new(&options);
        notices.extend(model_notices);
        let mut bench = Workbench::new(&options, vec![]);
        // No device unless a test plugs one in (whatever the machine running it has).
        bench
            .controls
            .gamepads
            .set_source(Box::new(|| Ok(Vec::new())));
        let ctx = egui::Context::default();
        super::egui_settings::apply(&ctx);
        // Every test of the UI fails on a character that none of the app's fonts has (tofu in
        // a screenshot is easy to miss).
        ctx.set_missing_glyph_policy(egui::MissingGlyphPolicy::Panic);
        let app = Self {
            model,
            bench,
            ctx,
            size,
            frame: 0,
            drops: Vec::new(),
        };
        (app, notices)
    }

    /// One frame with `events` and no GPU: the views draw a placeholder of their size. Returns
    /// egui's output, with its font-atlas update dropped (no painter takes it).
    pub fn run(&mut self, events: Vec<egui::Event>) -> egui::FullOutput {
        let mut output = self.frame_with(events, None, ViewWork::Return).0;
        output.textures_delta.clear();
        output
    }

    /// Drops `file` on the window in the next frame, as a user dragging it there would.
    pub fn drop_file(&mut self, file: egui::DroppedFileHandle) {
        self.drops.push(file);
    }

    /// A mouse click at `pos`: the pointer there and pressed in one frame, released in the
    /// next, then a few frames for what it does.
    pub fn click(&mut self, pos: egui::Pos2) {
        self.run(vec![
            egui::Event::PointerMoved(pos),
            primary_button(pos, true),
        ]);
        self.run(vec![primary_button(pos, false)]);
        self.idle(2);
    }

    /// A tap of finger `id` at `pos`, as the browser's touch events reach egui: the touch and
    /// the primary pointer with it, then the pointer gone; then a few frames.
    pub fn tap(&mut self, id: u64, pos: egui::Pos2) {
        self.run(vec![
            touch(id, egui::TouchPhase::Start, pos),
            egui::Event::PointerMoved(pos),
            primary_button(pos, true),
        ]);
        self.run(vec![
            touch(id, egui::TouchPhase::End, pos),
            primary_button(pos, false),
            egui::Event::PointerGone,
        ]);
        self.idle(3);
    }

    /// The named widget's rectangle in the last frame, if it was drawn.
    pub fn rect(&self, name: &str) -> Option<egui::Rect> {
        self.bench.rects.get(name).copied()
    }

    /// The clock moves `seconds` on before the next frame, as if the frame in between took that
    /// long to draw (a slow device, a software renderer).
    pub fn stall(&mut self, seconds: f64) {
        self.frame += (seconds * 60.0).round() as u64;
    }

    /// `frames` frames without input.
    pub fn idle(&mut self, frames: usize) {
        for _ in 0..frames {
            self.run(vec![]);
        }
    }

    /// One frame with `events`, its views drawn through `gpu` when given, their work handed
    /// to egui or returned as `views` asks.
    pub fn frame_with(
        &mut self,
        events: Vec<egui::Event>,
        mut gpu: Option<&mut GpuViews>,
        views: ViewWork,
    ) -> (egui::FullOutput, Option<wgpu::CommandBuffer>) {
        self.frame += 1;
        let mut input = frame_input(self.frame, self.size, events);
        input.dropped_files = std::mem::take(&mut self.drops);
        let (model, bench) = (&mut self.model, &mut self.bench);
        let mut commands = None;
        let output = self.ctx.run_ui(input, |ui| {
            bench.ui(ui, model, gpu.as_deref_mut(), 1.0 / 60.0);
            if let Some(gpu) = gpu.as_deref_mut() {
                match views {
                    ViewWork::HandToEgui => gpu.hand_to_egui(ui.ctx()),
                    ViewWork::Return => commands = gpu.flush(),
                }
            }
        });
        (output, commands)
    }

    /// The named widget rectangles of the last frame, sorted by name.
    pub fn rects(&self) -> Vec<(String, egui::Rect)> {
        let mut rects: Vec<_> = self
            .bench
            .rects
            .iter()
            .map(|(k, r)| (k.clone(), *r))
            .collect();
        rects.sort_by(|a, b| a.0.cmp(&b.0));
        rects
    }
}

/// eframe's wgpu state made by hand, on the first adapter the environment allows (lavapipe, or
/// SwiftShader with `VK_ICD_FILENAMES`), with WebGL2's limits, and egui's renderer for targets
/// of `format`; none without an adapter.
pub fn render_state(format: wgpu::TextureFormat) -> Option<egui_wgpu::RenderState> {
    let instance = wgpu::Instance::new(wgpu::InstanceDescriptor {
        backends: wgpu::Backends::from_env().unwrap_or(wgpu::Backends::PRIMARY),
        ..wgpu::InstanceDescriptor::new_without_display_handle_from_env()
    });
    let adapter = pollster::block_on(instance.request_adapter(&Default::default())).ok()?;
    let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
        required_limits:
            wgpu::Limits::downlevel_webgl2_defaults().using_resolution(adapter.limits()),
        ..Default::default()
    }))
    .ok()?;
    let renderer = egui_wgpu::Renderer::new(&device, format, Default::default());
    Some(egui_wgpu::RenderState {
        adapter,
        available_adapters: vec![],
        instance,
        device,
        queue,
        target_format: format,
        renderer: Arc::new(egui::mutex::RwLock::new(renderer)),
    })
}

/// Takes egui's texture updates (the font atlas) into its renderer.
pub fn update_textures(state: &egui_wgpu::RenderState, delta: &egui::TexturesDelta) {
    let mut renderer = state.renderer.write();
    for (id, images) in &delta.set {
        for image in images {
            renderer.update_texture(&state.device, &state.queue, *id, image);
        }
    }
}

/// Paints egui's `primitives` into `target` as eframe does: buffers and paint callbacks first
/// (the callbacks' commands, and `views`, go before egui's in the one submission), then egui's
/// pass over a black clear.
pub fn paint_egui(
    state: &egui_wgpu::RenderState,
    target: &wgpu::TextureView,
    screen: &egui_wgpu::ScreenDescriptor,
    primitives: &[egui::ClippedPrimitive],
    views: Option<wgpu::CommandBuffer>,
) {
    let mut encoder = state.device.create_command_encoder(&Default::default());
    let mut renderer = state.renderer.write();
    let extra = renderer.update_buffers(
        &state.device,
        &state.queue,
        &mut encoder,
        primitives,
        screen,
    );
    {
        let mut pass = encoder
            .begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("egui"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: target,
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
            })
            .forget_lifetime();
        renderer.render(&mut pass, primitives, screen);
    }
    state
        .queue
        .submit(views.into_iter().chain(extra).chain([encoder.finish()]));
}
