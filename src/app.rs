//! The eframe app: a thin wrapper that owns the GPU views and hands each frame to the UI over
//! the shared [`AppModel`]. The same app runs in a native window ([`run_native`]) and in the browser
//! (`web.rs`); the page keeps the [`Shared`] state outside the app, so a lost GPU context is
//! rebuilt from it without losing the flight.

use std::cell::RefCell;
use std::collections::VecDeque;
use std::rc::Rc;

use eframe::egui;

use crate::app_model::AppModel;
use crate::input_mapping::InputSettings;
use crate::notice::Notice;
use crate::options::AppOptions;
use crate::ui::atlas::GpuViews;
use crate::ui::saved_settings::{PlatformStore, SettingsStore, StoreError};
use crate::ui::{SnapshotFor, Workbench};

/// Where the user's gamepad and joystick settings are kept ([`SettingsStore`]: the browser's
/// local storage, natively a file in the user's data folder).
const INPUT_SETTINGS_KEY: &str = "stereoflight.input";

/// Frames whose CPU time is kept for the mean.
const STATS_FRAMES: usize = 240;

/// CPU time per frame (eframe's measure: the app, egui's layout, tessellation and the paint
/// submission), seconds.
#[derive(Debug, Default, Clone)]
pub struct FrameStats {
    cpu_s: VecDeque<f32>,
    /// The app's own part of each frame (the model, the UI layout, scene building and the
    /// views' render passes), ms.
    app_ms: VecDeque<f64>,
    pub frames: u64,
}

impl FrameStats {
    fn push(&mut self, cpu_s: Option<f32>, app_ms: f64) {
        self.frames += 1;
        if self.app_ms.len() == STATS_FRAMES {
            self.app_ms.pop_front();
        }
        self.app_ms.push_back(app_ms);
        if let Some(s) = cpu_s {
            if self.cpu_s.len() == STATS_FRAMES {
                self.cpu_s.pop_front();
            }
            self.cpu_s.push_back(s);
        }
    }

    /// Mean CPU time of the last frames, ms.
    pub fn mean_ms(&self) -> f64 {
        if self.cpu_s.is_empty() {
            return 0.0;
        }
        self.cpu_s.iter().map(|&s| s as f64).sum::<f64>() * 1000.0 / self.cpu_s.len() as f64
    }

    /// Mean of the app's own part of the last frames, ms.
    pub fn mean_app_ms(&self) -> f64 {
        if self.app_ms.is_empty() {
            return 0.0;
        }
        self.app_ms.iter().sum::<f64>() / self.app_ms.len() as f64
    }

    pub fn clear(&mut self) {
        self.cpu_s.clear();
        self.app_ms.clear();
    }
}

/// A monotonic clock in ms (performance.now() in the browser).
fn now_ms() -> f64 {
    #[cfg(target_arch = "wasm32")]
    {
        web_sys::window()
            .and_then(|w| w.performance())
            .map_or(0.0, |p| p.now())
    }
    #[cfg(not(target_arch = "wasm32"))]
    {
        use std::sync::OnceLock;
        static START: OnceLock<std::time::Instant> = OnceLock::new();
        START
            .get_or_init(std::time::Instant::now)
            .elapsed()
            .as_secs_f64()
            * 1000.0
    }
}

/// What the model's live source sent, waiting for the next frame.
#[derive(Debug, Clone, PartialEq)]
pub enum LiveInput {
    /// Bytes, as they came.
    Bytes(Vec<u8>),
    /// The link's news.
    State(crate::live::LinkState),
}

/// The most bytes held for the next frame: a hidden page's frames stop while its WebSocket
/// goes on (250 Hz of telemetry is about 60 kB a second).
pub const MAX_LIVE_PENDING: usize = 8 << 20;

/// The bytes and link news of the model's live source, taken in at the start of each frame on
/// the frame's clock: natively from a link read on a thread of its own (opened and closed as
/// the model starts and stops following a source), in the browser from the page's WebSocket.
#[derive(Default)]
pub struct LiveFeed {
    #[cfg(not(target_arch = "wasm32"))]
    reader: Option<(String, crate::live::link::LinkReader)>,
    pending: VecDeque<LiveInput>,
    pending_bytes: usize,
    /// Bytes let go because frames did not run to take them (a hidden page).
    pub dropped_bytes: u64,
}

impl LiveFeed {
    /// Queues what the page's WebSocket gave, the oldest let go past [`MAX_LIVE_PENDING`].
    pub fn push(&mut self, input: LiveInput) {
        if let LiveInput::Bytes(b) = &input {
            self.pending_bytes += b.len();
        }
        self.pending.push_back(input);
        while self.pending_bytes > MAX_LIVE_PENDING {
            match self.pending.pop_front() {
                Some(LiveInput::Bytes(b)) => {
                    self.pending_bytes -= b.len();
                    self.dropped_bytes += b.len() as u64;
                }
                Some(_) => {}
                None => break,
            }
        }
    }

    /// Hands everything waiting to `model` at `now`; true if anything came.
    pub fn take_into(&mut self, model: &mut AppModel, now: f64) -> bool {
        #[cfg(not(target_arch = "wasm32"))]
        {
            let wanted = model.live().map(|l| l.address().to_string());
            if self.reader.as_ref().map(|(a, _)| a) != wanted.as_ref() {
                self.reader = wanted.and_then(|address| {
                    let parsed: crate::live::LiveAddress = address.parse().ok()?;
                    Some((address, crate::live::link::LinkReader::spawn(parsed)))
                });
            }
            if let Some((_, reader)) = &self.reader {
                for event in reader.drain() {
                    match event {
                        crate::live::link::LinkEvent::Bytes(b) => {
                            self.pending_bytes += b.len();
                            self.pending.push_back(LiveInput::Bytes(b));
                        }
                        crate::live::link::LinkEvent::State(s) => {
                            self.pending.push_back(LiveInput::State(s));
                        }
                        crate::live::link::LinkEvent::Ignored(_) => {}
                    }
                }
            }
        }
        let any = !self.pending.is_empty();
        for input in self.pending.drain(..) {
            match input {
                LiveInput::Bytes(b) => model.feed_live(&b, now),
                LiveInput::State(s) => model.live_link_state(s, now),
            }
        }
        self.pending_bytes = 0;
        any
    }
}

/// Everything that survives a rebuilt GPU context: the model and the UI state.
pub struct Shared {
    pub model: AppModel,
    pub bench: Workbench,
    pub stats: FrameStats,
    /// The GPU device was lost; the page rebuilds the app on a new context.
    pub gpu_lost: bool,
    /// "WebGPU", "WebGL2", or the native backend and adapter.
    pub backend: String,
    /// Samples a pixel of the views (1 on a software rasteriser).
    pub samples: u32,
    /// The running app's context, to ask for a frame after a change from outside (the page).
    pub egui_ctx: Option<egui::Context>,
    /// Sets the canvas's size in pixels to its CSS size times the device's pixel ratio where
    /// they disagree (web only; each frame, before egui reads the size). eframe sizes the canvas
    /// from the browser's `devicePixelContentBoxSize`, which Chromium's phone emulation reports
    /// in CSS pixels: the canvas then stayed 390 pixels wide at a pixel ratio of 3, the picture
    /// was a third of the page, and every touch landed three times too far.
    pub fit_canvas: Option<Box<dyn Fn()>>,
    /// The page's last `snapshot()`: the PNG, or why there is none (taken by the page).
    pub snapshot_result: Option<Result<Vec<u8>, crate::ui::snapshot::PictureError>>,
    /// Who the picture being taken is for.
    snapshot_for: Option<SnapshotFor>,
    /// Where egui's screenshot callback leaves the picture.
    snapshot_slot: crate::ui::snapshot::PictureSlot,
    /// What the live source sent since the last frame.
    pub live_feed: LiveFeed,
}

impl Shared {
    /// The model and UI for `options`, with every notice from parsing them and from the model.
    pub fn new(options: &AppOptions, mut notices: Vec<Notice>) -> Self {
        let (model, lab_notices) = AppModel::new(options);
        notices.extend(lab_notices);
        Self {
            model,
            bench: Workbench::new(options, notices),
            stats: FrameStats::default(),
            gpu_lost: false,
            backend: String::new(),
            samples: 0,
            egui_ctx: None,
            fit_canvas: None,
            snapshot_result: None,
            snapshot_for: None,
            snapshot_slot: Default::default(),
            live_feed: LiveFeed::default(),
        }
    }
}

pub struct StereoflightApp {
    shared: Rc<RefCell<Shared>>,
    gpu: Option<GpuViews>,
    /// Where the gamepad settings are read at the start and kept on each change.
    store: PlatformStore,
}

impl StereoflightApp {
    pub fn new(cc: &eframe::CreationContext<'_>, shared: Rc<RefCell<Shared>>) -> Self {
        crate::ui::egui_settings::apply(&cc.egui_ctx);
        let gpu = cc.wgpu_render_state.as_ref().map(GpuViews::new);
        let store = PlatformStore::default();
        {
            let mut s = shared.borrow_mut();
            if let Some(gpu) = &gpu {
                s.backend = gpu.backend.clone();
                s.samples = gpu.samples();
            }
            s.egui_ctx = Some(cc.egui_ctx.clone());
            match load_input_settings(&store) {
                Ok(Some(settings)) => s.bench.controls.gamepads.settings = settings,
                Err(notice) => s.bench.notices.push(notice),
                Ok(None) => {}
            }
        }
        Self { shared, gpu, store }
    }
}

impl eframe::App for StereoflightApp {
    fn ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
        if let Some(state) = frame.wgpu_render_state() {
            if self.gpu.as_ref().is_some_and(GpuViews::is_lost) {
                self.shared.borrow_mut().gpu_lost = true;
            }
            if !self.gpu.as_ref().is_some_and(|g| g.is_current(state)) {
                self.gpu = Some(GpuViews::new(state));
            }
        }
        // The frame's real time, bounded: a hidden tab or a slow frame does not pile up steps
        // (the simulation also caps the steps of one advance).
        let dt = ui.input(|i| i.unstable_dt).clamp(0.0, 0.1) as f64;
        let mut shared = self.shared.borrow_mut();
        if let Some(fit) = &shared.fit_canvas {
            fit();
        }
        let Shared {
            model,
            bench,
            stats,
            snapshot_result,
            snapshot_for,
            snapshot_slot,
            live_feed,
            ..
        } = &mut *shared;
        let start = now_ms();
        // The live source's bytes on the frame's clock, before the step: a message shown in
        // the frame after it came.
        let now = ui.input(|i| i.time);
        live_feed.take_into(model, now);
        if model.live().is_some() {
            // The link's state ("no data for 3 s") moves on without messages.
            ui.ctx()
                .request_repaint_after(std::time::Duration::from_millis(100));
        }
        if let Some(purpose) = *snapshot_for
            && let Some(png) = snapshot_slot.lock().ok().and_then(|mut s| s.take())
        {
            *snapshot_for = None;
            if let Some(for_page) = bench.outbox.snapshot_taken(ui.ctx(), purpose, png) {
                *snapshot_result = Some(for_page);
            }
        }
        bench.ui(ui, model, self.gpu.as_mut(), dt);
        if let Some(purpose) = bench.outbox.snapshot_wanted.take()
            && snapshot_for.is_none()
        {
            // The next painted frame, cut to where the views are (labels and overlays with
            // them), as a PNG.
            *snapshot_for = Some(purpose);
            let slot = snapshot_slot.clone();
            let views = bench.views_rect();
            let ppp = ui.ctx().pixels_per_point();
            let ctx = ui.ctx().clone();
            ui.ctx().request_screenshot(move |image| {
                let png = match views {
                    Some(rect) => crate::ui::snapshot::views_png(&image, rect, ppp),
                    None => Err(crate::ui::snapshot::PictureError::NoView),
                };
                if let Ok(mut s) = slot.lock() {
                    *s = Some(png);
                }
                ctx.request_repaint();
            });
            ui.ctx().request_repaint();
        }
        if let Some(gpu) = &mut self.gpu {
            gpu.hand_to_egui(ui.ctx());
        }
        stats.push(frame.info().cpu_usage, now_ms() - start);
        if std::mem::take(&mut bench.controls.gamepads.settings_changed)
            && let Err(why) = save_input_settings(&mut self.store, bench)
        {
            // Said once: a slider dragged changes the settings every frame.
            let notice = Notice {
                key: "controls".into(),
                message: format!("the gamepad settings cannot be kept for the next visit: {why}"),
            };
            if !bench.notices.contains(&notice) {
                bench.notices.push(notice);
            }
        }
        if !model.paused() {
            ui.ctx().request_repaint();
        }
    }

    #[cfg(target_arch = "wasm32")]
    fn as_any_mut(&mut self) -> Option<&mut dyn std::any::Any> {
        Some(&mut *self)
    }
}

/// The gamepad settings saved by an earlier run, if any; a notice when they cannot be read (from
/// another version, or edited by hand), and the defaults are used.
fn load_input_settings(store: &dyn SettingsStore) -> Result<Option<InputSettings>, Notice> {
    let Some(text) = store.get(INPUT_SETTINGS_KEY) else {
        return Ok(None);
    };
    serde_json::from_str(&text).map(Some).map_err(|e| Notice {
        key: "controls".into(),
        message: format!(
            "the saved gamepad settings ('{}') cannot be read ({e}); using the defaults",
            crate::options::quoted(&text)
        ),
    })
}

fn save_input_settings(store: &mut dyn SettingsStore, bench: &Workbench) -> Result<(), StoreError> {
    let text = serde_json::to_string(&bench.controls.gamepads.settings)
        .map_err(|e| StoreError::NotJson(e.to_string()))?;
    store.set(INPUT_SETTINGS_KEY, &text)
}

/// Opens the app in a native window (`cargo run --release`).
#[cfg(not(target_arch = "wasm32"))]
pub fn run_native(options: AppOptions, notices: Vec<Notice>) -> Result<(), String> {
    for n in &notices {
        eprintln!("stereoflight: {n}");
    }
    let shared = Rc::new(RefCell::new(Shared::new(&options, notices)));
    if let Some(path) = &options.log {
        shared
            .borrow()
            .bench
            .log_inbox
            .push(crate::ui::log_panel::LogRequest::Path(path.into()));
    }
    let native = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_title("stereoflight — extended Euler angles")
            .with_inner_size([1280.0, 760.0])
            .with_min_inner_size([360.0, 480.0]),
        ..Default::default()
    };
    eframe::run_native(
        "stereoflight",
        native,
        Box::new(move |cc| Ok(Box::new(StereoflightApp::new(cc, shared)))),
    )
    .map_err(|e| format!("cannot open the window: {e}"))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashMap;

    #[derive(Default)]
    struct Memory(HashMap<String, String>);

    impl SettingsStore for Memory {
        fn get(&self, key: &str) -> Option<String> {
            self.0.get(key).cloned()
        }
        fn set(&mut self, key: &str, value: &str) -> Result<(), StoreError> {
            self.0.insert(key.into(), value.into());
            Ok(())
        }
    }

    #[test]
    fn gamepad_settings_are_kept_and_bad_ones_are_a_notice() {
        let mut storage = Memory::default();
        assert_eq!(load_input_settings(&storage), Ok(None));
        let (options, _) = AppOptions::from_query("");
        let mut bench = Workbench::new(&options, vec![]);
        bench.controls.gamepads.settings.gamepad.pitch =
            Some(crate::input_mapping::AxisBinding::inverted(1));
        save_input_settings(&mut storage, &bench).unwrap();
        assert_eq!(
            load_input_settings(&storage),
            Ok(Some(bench.controls.gamepads.settings))
        );
        storage.set(INPUT_SETTINGS_KEY, "{\"gamepad\": 3}").unwrap();
        let notice = load_input_settings(&storage).unwrap_err();
        assert!(notice.message.contains("{\"gamepad\": 3}"), "{notice}");
        assert!(notice.message.ends_with("using the defaults"), "{notice}");
    }
}
