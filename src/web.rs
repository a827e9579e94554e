//! The browser entry point: [`WebHandle`] starts the app on a canvas with the page's URL
//! options and is the page's (and the tests') handle on the running model.
//!
//! One build draws through WebGPU where the browser has an adapter and through WebGL2
//! otherwise; the instances on a page share one WebGPU device ([`shared_device`]). The model lives
//! in the handle, outside the eframe app, so a lost GPU device is rebuilt from it
//! ([`WebHandle::restart`]).

mod shared_device;

use std::cell::RefCell;
use std::rc::Rc;

use wasm_bindgen::prelude::*;

use crate::app::{Shared, StereoflightApp};
use crate::attitude::Euler;
use crate::autopilot::Figure;
use crate::log::{FlightLog, ReadOptions};
use crate::notice::Notice;
use crate::options::AppOptions;

#[wasm_bindgen]
pub struct WebHandle {
    // Every method takes `&self` (an async `start` holding `&mut self` would make any other
    // call meanwhile a borrow error), so what changes sits in cells.
    runner: RefCell<eframe::WebRunner>,
    shared: Rc<RefCell<Shared>>,
    canvas: RefCell<Option<web_sys::HtmlCanvasElement>>,
}

/// The canvas at the device's pixel ratio: its pixel size set to its CSS size times
/// `devicePixelRatio` where the two disagree by more than 2% (more than rounding: eframe's size
/// from `devicePixelContentBoxSize` is exact, and kept, wherever the browser reports it right).
/// eframe reads the canvas's size each frame, so the next frame draws at it, one egui point per
/// CSS pixel, and touches land under the finger.
fn fit_canvas(canvas: &web_sys::HtmlCanvasElement) {
    let Some(ratio) = web_sys::window().map(|w| w.device_pixel_ratio()) else {
        return;
    };
    let (css_w, css_h) = (canvas.client_width(), canvas.client_height());
    if css_w <= 0 || css_h <= 0 || !ratio.is_finite() || ratio <= 0.0 {
        return;
    }
    let want_w = (f64::from(css_w) * ratio).round() as u32;
    let want_h = (f64::from(css_h) * ratio).round() as u32;
    let off = |have: u32, want: u32| (f64::from(have) / f64::from(want) - 1.0).abs() > 0.02;
    if off(canvas.width(), want_w) || off(canvas.height(), want_h) {
        canvas.set_width(want_w);
        canvas.set_height(want_h);
    }
}

async fn web_options() -> eframe::WebOptions {
    let mut options = eframe::WebOptions::default();
    options.wgpu_options.wgpu_setup = shared_device::wgpu_setup().await;
    options
}

#[wasm_bindgen]
impl WebHandle {
    /// A handle for the app with `query` (a URL query string, `?` optional). Bad values become
    /// notices shown in the app; nothing here fails.
    #[wasm_bindgen(constructor)]
    pub fn new(query: &str) -> Self {
        let _ = eframe::WebLogger::init(log::LevelFilter::Warn);
        let (options, notices) = AppOptions::from_query(query);
        let shared = Shared::new(&options, notices);
        let handle = Self {
            runner: RefCell::new(eframe::WebRunner::new()),
            shared: Rc::new(RefCell::new(shared)),
            canvas: RefCell::new(None),
        };
        // A device whose pointer is a finger gets the touch controls from the start.
        let coarse = web_sys::window()
            .and_then(|w| w.match_media("(pointer: coarse)").ok().flatten())
            .is_some_and(|m| m.matches());
        handle.shared.borrow_mut().bench.controls.touch.shown = coarse;
        // The page itself, until the page says otherwise.
        if let Some(location) = web_sys::window().map(|w| w.location())
            && let (Ok(origin), Ok(path)) = (location.origin(), location.pathname())
        {
            handle.set_link_base(&format!("{origin}{path}"));
        }
        handle
    }

    /// Starts drawing on `canvas`. Fails (with a readable message) when the browser has
    /// neither WebGPU nor WebGL2.
    pub async fn start(&self, canvas: web_sys::HtmlCanvasElement) -> Result<(), JsValue> {
        *self.canvas.borrow_mut() = Some(canvas.clone());
        let fitted = canvas.clone();
        self.shared.borrow_mut().fit_canvas = Some(Box::new(move || fit_canvas(&fitted)));
        let shared = self.shared.clone();
        let runner = self.runner.borrow().clone();
        runner
            .start(
                canvas,
                web_options().await,
                Box::new(move |cc| Ok(Box::new(StereoflightApp::new(cc, shared)))),
            )
            .await
    }

    /// Rebuilds the app (and its GPU context) on the same canvas from the CPU state: after a
    /// lost device or context.
    pub async fn restart(&self) -> Result<(), JsValue> {
        let canvas = self
            .canvas
            .borrow()
            .clone()
            .ok_or_else(|| JsValue::from_str("restart before start"))?;
        self.attach(canvas).await
    }

    /// Moves the app to a fresh `canvas` (after [`Self::park`]), from the CPU state.
    pub async fn attach(&self, canvas: web_sys::HtmlCanvasElement) -> Result<(), JsValue> {
        self.runner.borrow().destroy();
        *self.runner.borrow_mut() = eframe::WebRunner::new();
        self.shared.borrow_mut().gpu_lost = false;
        self.start(canvas).await
    }

    /// Stops drawing and gives up the GPU context, keeping the flight, the settings and the
    /// UI state (a page with more instances than the browser has live contexts parks some).
    pub fn park(&self) {
        self.runner.borrow().destroy();
        self.shared.borrow_mut().model.pause();
    }

    /// The message of the panic that stopped the app, if one did. A panic in the wasm build
    /// aborts where it happens, so the app's state may be left borrowed and every later call
    /// that reads it fails too: the page asks this first, and shows the message instead of a
    /// frozen canvas.
    #[wasm_bindgen(js_name = panicMessage)]
    pub fn panic_message(&self) -> Option<String> {
        self.runner
            .try_borrow()
            .ok()?
            .panic_summary()
            .map(|p| p.message())
    }

    /// Whether the GPU device was lost (the page's instance then parks it and draws again on a
    /// fresh canvas with [`Self::attach`]).
    #[wasm_bindgen(js_name = gpuLost)]
    pub fn gpu_lost(&self) -> bool {
        self.shared.borrow().gpu_lost
    }

    /// The shown attitude in every chart, the phase and the clock (JSON of `model::Readout`).
    pub fn state(&self) -> Result<String, JsValue> {
        let shared = self.shared.borrow();
        let mut state =
            serde_json::to_value(shared.model.readout()).map_err(|e| not_json("the state", &e))?;
        // Why the flight stopped on its own (ground contact, a non-finite state), or null.
        let halt = shared.model.sim().halt().map(|h| h.to_string());
        // The log replayed, or null.
        let log = shared.model.replay().map(|replay| {
            serde_json::json!({
                "name": replay.log().source.name,
                "samples": replay.log().len(),
                "duration_s": replay.log().duration(),
                "time_scale": replay.time_scale(),
                "drift_progress": replay.drift_progress(),
                "notes": replay.log().source.notes,
            })
        });
        // The gamepad or joystick flying, or null.
        let gamepad = shared.bench.controls.gamepads.active().map(|a| {
            serde_json::json!({
                "name": a.reading.name,
                "mapping": a.reading.mapping,
                "axes": a.reading.axes.len(),
                "buttons": a.reading.buttons.len(),
            })
        });
        if let Some(map) = state.as_object_mut() {
            map.insert("halt".into(), serde_json::Value::from(halt));
            map.insert("log".into(), log.unwrap_or_default());
            map.insert("gamepad".into(), gamepad.unwrap_or_default());
            // The touch controls: shown, and how many fingers they hold.
            let touch = &shared.bench.controls.touch;
            map.insert(
                "touch".into(),
                serde_json::json!({"shown": touch.shown, "fingers": touch.fingers()}),
            );
        }
        Ok(state.to_string())
    }

    /// The page options that show this moment again (without `?`): the figure, its entry and
    /// how far into it, or the attitude; the view, Θ, the scheme; paused.
    #[wasm_bindgen(js_name = momentQuery)]
    pub fn moment_query(&self) -> String {
        let shared = self.shared.borrow();
        shared
            .model
            .moment_query(shared.bench.view, shared.bench.mode)
    }

    /// A link to this moment (what "Copy link" copies): `base` with the moment's options.
    pub fn link(&self) -> String {
        let shared = self.shared.borrow();
        shared
            .bench
            .outbox
            .share_link(&shared.model, shared.bench.view, shared.bench.mode)
    }

    /// Asks for a picture of the views (the next frame's); [`Self::take_snapshot`] gives it.
    #[wasm_bindgen(js_name = requestSnapshot)]
    pub fn request_snapshot(&self) {
        let mut shared = self.shared.borrow_mut();
        shared.snapshot_result = None;
        shared.bench.outbox.snapshot_wanted = Some(crate::ui::SnapshotFor::Page);
        if let Some(ctx) = &shared.egui_ctx {
            ctx.request_repaint();
        }
    }

    /// The requested picture as PNG bytes once taken (undefined until then); throws why
    /// there is none.
    #[wasm_bindgen(js_name = takeSnapshot)]
    pub fn take_snapshot(&self) -> Result<Option<Vec<u8>>, JsValue> {
        match self.shared.borrow_mut().snapshot_result.take() {
            None => Ok(None),
            Some(Ok(png)) => Ok(Some(png)),
            Some(Err(e)) => Err(JsValue::from_str(&e.to_string())),
        }
    }

    /// Replaces the page's exercises with `goals` (their JSON: a list of goals, or
    /// `{title, goals, chained}`); returns the notices for the goals that could not be used,
    /// `[{"key", "message"}]` (the others still work).
    #[wasm_bindgen(js_name = setGoals)]
    pub fn set_goals(&self, goals: &str) -> Result<String, JsValue> {
        let notices = self.shared.borrow_mut().model.set_goals(goals);
        let list: Vec<_> = notices
            .iter()
            .map(|n| serde_json::json!({"key": n.key, "message": n.message}))
            .collect();
        json_text("the list", &list)
    }

    /// The lesson followed: `{title, goals: [{id, prompt, hint, done, open}]}`, or null.
    pub fn goals(&self) -> String {
        let shared = self.shared.borrow();
        let lesson = shared.model.lessons().followed_lesson().map(|l| {
            serde_json::json!({
                "title": l.title,
                "goals": l.goals.iter().enumerate().map(|(i, g)| serde_json::json!({
                    "id": g.id, "prompt": g.prompt, "hint": g.hint,
                    "done": l.is_done(i), "open": l.is_open(i),
                })).collect::<Vec<_>>(),
            })
        });
        lesson.unwrap_or_default().to_string()
    }

    /// The goals done since the last call: `[{lesson, index, id, prompt}]`.
    #[wasm_bindgen(js_name = takeGoalsDone)]
    pub fn take_goals_done(&self) -> Result<String, JsValue> {
        let done = self.shared.borrow_mut().model.take_goals_done();
        let list: Vec<_> = done
            .iter()
            .map(|g| serde_json::json!({"lesson": g.lesson, "index": g.index, "id": g.id, "prompt": g.prompt}))
            .collect();
        json_text("the list", &list)
    }

    /// The page a link opens (an embed's: the web app's `index.html` beside its script).
    #[wasm_bindgen(js_name = setLinkBase)]
    pub fn set_link_base(&self, base: &str) {
        self.shared.borrow_mut().bench.outbox.link_base = Some(base.to_string());
    }

    /// The switch log: `[{"t", "from", "to", "theta_deg"}]`.
    pub fn switches(&self) -> Result<String, JsValue> {
        let shared = self.shared.borrow();
        let log: Vec<_> = shared
            .model
            .switches()
            .map(|s| {
                serde_json::json!({
                    "t": s.t, "from": s.from.name(), "to": s.to.name(),
                    "theta_deg": s.theta.to_degrees()
                })
            })
            .collect();
        json_text("the switch log", &log)
    }

    /// The notices about bad options, `[{"key", "message"}]` (also shown in the app).
    pub fn notices(&self) -> Result<String, JsValue> {
        let shared = self.shared.borrow();
        let list: Vec<_> = shared
            .bench
            .notices
            .iter()
            .map(|n| serde_json::json!({"key": n.key, "message": n.message}))
            .collect();
        json_text("the list", &list)
    }

    /// The notices, taken out of the app (an embedding page shows them itself).
    #[wasm_bindgen(js_name = takeNotices)]
    pub fn take_notices(&self) -> Result<String, JsValue> {
        let list = self.notices()?;
        self.shared.borrow_mut().bench.notices.clear();
        Ok(list)
    }

    /// Where a named widget was drawn last frame, `[x, y, w, h]` in CSS pixels of the canvas
    /// ("figure:hammerhead", "play", "threshold", "chart-indicator").
    #[wasm_bindgen(js_name = widgetRect)]
    pub fn widget_rect(&self, name: &str) -> Option<Vec<f32>> {
        let shared = self.shared.borrow();
        let r = shared.bench.rects.get(name)?;
        Some(vec![r.min.x, r.min.y, r.width(), r.height()])
    }

    /// "WebGPU" or "WebGL2" once running.
    pub fn backend(&self) -> String {
        self.shared.borrow().backend.clone()
    }

    /// `{"mean_ms", "app_ms", "frames", "samples"}`: eframe's CPU time per frame (the whole
    /// frame, egui's tessellation and painting included) and the app's own part of it, over the
    /// last frames, and the samples a pixel of the views.
    #[wasm_bindgen(js_name = frameStats)]
    pub fn frame_stats(&self) -> String {
        let shared = self.shared.borrow();
        serde_json::json!({
            "mean_ms": shared.stats.mean_ms(),
            "app_ms": shared.stats.mean_app_ms(),
            "frames": shared.stats.frames,
            "samples": shared.samples
        })
        .to_string()
    }

    #[wasm_bindgen(js_name = resetFrameStats)]
    pub fn reset_frame_stats(&self) {
        self.shared.borrow_mut().stats.clear();
    }

    pub fn play(&self) {
        self.shared.borrow_mut().model.play();
        self.repaint();
    }

    pub fn pause(&self) {
        self.shared.borrow_mut().model.pause();
    }

    /// Starts a figure by name; an unknown name is an error naming the valid ones.
    #[wasm_bindgen(js_name = runManeuver)]
    pub fn run_maneuver(&self, name: &str) -> Result<(), JsValue> {
        let figure: Figure = name
            .parse()
            .map_err(|e: crate::named_enum::UnknownName| JsValue::from_str(&e.to_string()))?;
        {
            let mut shared = self.shared.borrow_mut();
            shared.model.start_figure(figure);
            shared.model.play();
        }
        self.repaint();
        Ok(())
    }

    /// Teach mode from the page: puts the aircraft at ψ θ φ (degrees).
    #[wasm_bindgen(js_name = setAttitude)]
    pub fn set_attitude(&self, psi_deg: f64, theta_deg: f64, phi_deg: f64) -> Result<(), JsValue> {
        if ![psi_deg, theta_deg, phi_deg].iter().all(|v| v.is_finite()) {
            return Err(JsValue::from_str(&format!(
                "attitude ({psi_deg}, {theta_deg}, {phi_deg}) must be three finite angles in degrees"
            )));
        }
        self.shared
            .borrow_mut()
            .model
            .set_attitude(Euler::from_degrees(psi_deg, theta_deg, phi_deg));
        self.repaint();
        Ok(())
    }

    /// Whether the simulation is paused.
    pub fn paused(&self) -> bool {
        self.shared.borrow().model.paused()
    }

    /// The number of chart switches so far (cheap; the JS module polls it for its events).
    #[wasm_bindgen(js_name = switchCount)]
    pub fn switch_count(&self) -> usize {
        self.shared.borrow().model.switches().count()
    }

    /// Θ in degrees (30–75); out of range is an error naming the range.
    #[wasm_bindgen(js_name = setThreshold)]
    pub fn set_threshold(&self, deg: f64) -> Result<(), JsValue> {
        let mut shared = self.shared.borrow_mut();
        let mut settings = shared.model.settings().clone();
        settings.threshold_deg = deg;
        shared
            .model
            .apply(settings)
            .map_err(|e| JsValue::from_str(&e.to_string()))
    }

    /// Replays a flight log — a ULog or a CSV, as bytes the page holds — instead of the live
    /// flight, from its start. Returns `{"source", "summary"}` (JSON, as `stereoflight log`
    /// prints them), or an error naming what is wrong with the file; then the flight shown is
    /// unchanged.
    #[wasm_bindgen(js_name = loadLog)]
    pub fn load_log(&self, name: &str, bytes: &[u8]) -> Result<String, JsValue> {
        let log = FlightLog::read_bytes(name, bytes, &ReadOptions::default())
            .map_err(|e| JsValue::from_str(&e.to_string()))?;
        let summary = {
            let mut shared = self.shared.borrow_mut();
            // A short log's drift is integrated now, so the summary has it; a long one's in
            // slices over the next frames (state().log.drift_progress says how far).
            let short = log.len() <= 200_000;
            shared.model.open_log(log);
            if short {
                shared.model.finish_log_drift();
            }
            shared.model.replay().map(|replay| {
                #[derive(serde::Serialize)]
                struct Opened<'a> {
                    source: &'a crate::log::LogSource,
                    summary: &'a crate::log::Summary,
                }
                json_text(
                    "the log's summary",
                    &Opened {
                        source: &replay.log().source,
                        summary: &replay.analysis().summary,
                    },
                )
            })
        };
        self.repaint();
        summary.unwrap_or_else(|| Err(JsValue::from_str("the log was read but did not open")))
    }

    /// Back to the live flight, as it was.
    #[wasm_bindgen(js_name = closeLog)]
    pub fn close_log(&self) {
        self.shared.borrow_mut().model.close_log();
        self.repaint();
    }

    /// Follows a live vehicle through the WebSocket at `url` (the page opens it and feeds its
    /// bytes with [`Self::feed_live`]); a log or another source shown before is closed. Fails
    /// naming a URL that is not a WebSocket's.
    #[wasm_bindgen(js_name = connectLive)]
    pub fn connect_live(&self, url: &str, frame: Option<String>) -> Result<(), JsValue> {
        let address: crate::live::LiveAddress = url
            .parse()
            .map_err(|e: crate::live::AddressError| JsValue::from_str(&e.to_string()))?;
        if !matches!(address, crate::live::LiveAddress::WebSocket(_)) {
            return Err(JsValue::from_str(&format!(
                "'{}': a page reads a live vehicle through a WebSocket (ws://HOST:PORT/PATH, e.g. stereoflight bridge's)",
                crate::quoted::quoted(url)
            )));
        }
        let frame = frame
            .map(|f| f.parse::<crate::log::body_frame::BodyFrame>())
            .transpose()
            .map_err(|e| JsValue::from_str(&e.to_string()))?;
        self.shared.borrow_mut().model.connect_live(
            &address.to_string(),
            crate::live::LiveConfig {
                frame,
                ..Default::default()
            },
        );
        self.repaint();
        Ok(())
    }

    /// Stops following the live vehicle: back to the simulation.
    #[wasm_bindgen(js_name = disconnectLive)]
    pub fn disconnect_live(&self) {
        self.shared.borrow_mut().model.disconnect_live();
        self.repaint();
    }

    /// The WebSocket URL the app follows now (the page keeps a socket open to it), or none.
    #[wasm_bindgen(js_name = liveAddress)]
    pub fn live_address(&self) -> Option<String> {
        let shared = self.shared.borrow();
        shared.model.live().map(|l| l.address().to_string())
    }

    /// Bytes that arrived on the live WebSocket (a binary message), taken in at the next frame.
    #[wasm_bindgen(js_name = feedLive)]
    pub fn feed_live(&self, bytes: &[u8]) {
        self.shared
            .borrow_mut()
            .live_feed
            .push(crate::app::LiveInput::Bytes(bytes.to_vec()));
        self.repaint();
    }

    /// The live WebSocket's state: "connecting", "open" or "closed" (with `reason`).
    #[wasm_bindgen(js_name = liveLinkState)]
    pub fn live_link_state(&self, state: &str, reason: &str) {
        let state = match state {
            "open" => crate::live::LinkState::Open,
            "connecting" => crate::live::LinkState::Connecting,
            _ => crate::live::LinkState::Closed {
                reason: reason.to_string(),
            },
        };
        self.shared
            .borrow_mut()
            .live_feed
            .push(crate::app::LiveInput::State(state));
        self.repaint();
    }

    /// The live source: its URL, the link's status, the system followed and those heard, the
    /// frame, the counts, the dropouts and the last message's age (JSON), or null.
    #[wasm_bindgen(js_name = liveStatus)]
    pub fn live_status(&self) -> Result<String, JsValue> {
        let shared = self.shared.borrow();
        let Some(live) = shared.model.live() else {
            return Ok("null".to_string());
        };
        let now = shared
            .egui_ctx
            .as_ref()
            .map_or(0.0, |ctx| ctx.input(|i| i.time));
        let stream = live.stream();
        json_text(
            "the live status",
            &serde_json::json!({
                "url": live.address(),
                "status": shared.model.live_status(now),
                "followed": stream.followed(),
                "vehicles": stream.vehicles(),
                "frame": stream.frame(),
                "counts": stream.counts(),
                "dropouts": live.dropouts(),
                "last_message_age_s": live.last_message_age(now),
                "quaternion": stream.has_quaternion(),
                "notes": stream.notes(),
                "dropped_bytes": shared.live_feed.dropped_bytes,
            }),
        )
    }

    /// Shows a notice in the app (the page's own messages, such as a log it could not fetch).
    #[wasm_bindgen(js_name = addNotice)]
    pub fn add_notice(&self, key: &str, message: &str) {
        self.shared.borrow_mut().bench.notices.push(Notice {
            key: key.to_string(),
            message: message.to_string(),
        });
        self.repaint();
    }

    /// Stops drawing and frees the canvas's resources.
    pub fn destroy(&self) {
        self.runner.borrow().destroy();
    }

    fn repaint(&self) {
        if let Some(ctx) = &self.shared.borrow().egui_ctx {
            ctx.request_repaint();
        }
    }
}

/// A value as JSON text for the page, or an error naming what could not be written (never a
/// null or an empty string in its place).
fn json_text(what: &str, value: &impl serde::Serialize) -> Result<String, JsValue> {
    serde_json::to_string(value).map_err(|e| not_json(what, &e))
}

fn not_json(what: &str, e: &serde_json::Error) -> JsValue {
    JsValue::from_str(&format!("{what} cannot be written as JSON: {e}"))
}
