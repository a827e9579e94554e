//! Opening a flight log — the file picker, or a file dropped on the window or the page — and the
//! panel that sums up the log being replayed, with the way back to the live flight.
//!
//! The file is read on the user's machine (in the browser, from the bytes the page already
//! holds): nothing is uploaded. A file that cannot be read is a notice; the live flight, or the
//! log already open, stays as it was.

use std::path::PathBuf;
use std::sync::{Arc, Mutex};

use eframe::egui::{self, Color32, RichText};

use super::Workbench;
use crate::app_model::{AppModel, Command};
use crate::log::{FlightLog, LogError, ReadOptions};
use crate::notice::Notice;
use crate::recorder::{FlightRecording, Verdict, file_is_recording, starts_as_recording};

/// A log to open, as the picker or a drop delivers it.
#[derive(Debug, Clone, PartialEq)]
pub enum LogRequest {
    /// A file on disk (the native app).
    Path(PathBuf),
    /// A file's bytes (the browser; or bytes from the page's JS API).
    Bytes {
        /// The file's name, for messages.
        name: String,
        /// Its content.
        bytes: Vec<u8>,
    },
    /// A file the browser could not read.
    Unreadable {
        /// The file's name.
        name: String,
        /// Why.
        message: String,
    },
}

impl LogRequest {
    /// Reads the log.
    pub fn read(&self) -> Result<FlightLog, LogError> {
        let options = ReadOptions::default();
        match self {
            LogRequest::Path(path) => FlightLog::read_file(path, &options, &mut |_, _| {}),
            LogRequest::Bytes { name, bytes } => FlightLog::read_bytes(name, bytes, &options),
            LogRequest::Unreadable { name, message } => Err(LogError::Io {
                name: name.clone(),
                message: message.clone(),
            }),
        }
    }
}

impl LogRequest {
    /// For a flight recording: its states checked against the same controls flown again, as a
    /// sentence for the Log panel, and whether it is trouble (not checked, or different);
    /// `None` for any other log.
    fn recording_check(&self) -> Option<(String, bool)> {
        let (name, text) = match self {
            LogRequest::Path(path) => {
                if !file_is_recording(path) {
                    return None;
                }
                (
                    path.display().to_string(),
                    std::fs::read_to_string(path).ok()?,
                )
            }
            LogRequest::Bytes { name, bytes } => {
                if !starts_as_recording(bytes) {
                    return None;
                }
                (name.clone(), String::from_utf8_lossy(bytes).into_owned())
            }
            LogRequest::Unreadable { .. } => return None,
        };
        Some(match FlightRecording::read(&name, &text) {
            Err(e) => (format!("not flown again: {e}"), true),
            Ok((recording, rows)) => match recording.verify(&rows) {
                Ok(Verdict::Same { steps }) => (
                    format!(
                        "flown again from its controls: all {steps} states equal to the last bit"
                    ),
                    false,
                ),
                Ok(Verdict::Differs {
                    line,
                    column,
                    recorded,
                    flown,
                }) => (
                    format!(
                        "flown again from its controls, it differs first at line {line}, \
                         {column}: recorded {recorded}, flown {flown} (the file was changed after \
                         it was written, or another version of stereoflight recorded it)"
                    ),
                    true,
                ),
                Err(e) => (format!("not flown again: {e}"), true),
            },
        })
    }
}

/// Logs waiting to be opened at the next frame: the picker runs on its own thread (natively) or
/// task (in the browser) and leaves its file here.
#[derive(Debug, Clone, Default)]
pub struct LogInbox(Arc<Mutex<Vec<LogRequest>>>);

impl LogInbox {
    /// Leaves a log to be opened.
    pub fn push(&self, request: LogRequest) {
        if let Ok(mut queue) = self.0.lock() {
            queue.push(request);
        }
    }

    fn take(&self) -> Vec<LogRequest> {
        self.0
            .lock()
            .map(|mut queue| std::mem::take(&mut *queue))
            .unwrap_or_default()
    }
}

/// The file types the picker offers.
const EXTENSIONS: [&str; 3] = ["ulg", "csv", "txt"];

impl Workbench {
    /// Takes the files dropped on the window this frame and those the picker delivered, reads
    /// each, and queues the last good one to be opened; a bad one is a notice.
    pub(super) fn take_logs(&mut self, ctx: &egui::Context) {
        for file in ctx.input(|i| i.raw.dropped_files.clone()) {
            take_dropped(file, &self.log_inbox, ctx);
        }
        for request in self.log_inbox.take() {
            // A bad file is a notice; the flight shown stays.
            let _ = self.open_log(&request);
        }
    }

    /// Reads and queues one log (the JS API's `loadLog` comes here too). Returns the error.
    pub fn open_log(&mut self, request: &LogRequest) -> Result<(), LogError> {
        match request.read() {
            Ok(mut log) => {
                if let Some((verdict, trouble)) = request.recording_check() {
                    if trouble {
                        // A recording that cannot be checked, or differs: said out loud too.
                        self.notices.push(Notice {
                            key: "recording".into(),
                            message: format!("{}: {verdict}", log.source.name),
                        });
                    }
                    log.source.notes.push(verdict);
                }
                let skipped: usize = log.source.skipped.iter().map(|s| s.count).sum();
                if skipped > 0 {
                    let reasons: Vec<String> =
                        log.source.skipped.iter().map(ToString::to_string).collect();
                    self.notices.push(Notice {
                        key: "log".into(),
                        message: format!(
                            "{}: {} samples read; {}",
                            log.source.name,
                            log.len(),
                            reasons.join("; ")
                        ),
                    });
                }
                self.send(Command::OpenLog(Box::new(log)));
                Ok(())
            }
            Err(e) => {
                let message = match &e {
                    // The CLI's flags mean nothing here.
                    LogError::UnknownColumns { name, columns } => format!(
                        "'{name}' is no log the app knows (its columns are {columns}): it reads PX4 \
                         ULogs, JSBSim's CSV and stereoflight's CSV (t, qw, qx, qy, qz, …); map \
                         any other CSV's columns with `stereoflight log FILE --time COL \
                         --euler-deg PSI,THETA,PHI`"
                    ),
                    _ => e.to_string(),
                };
                self.notices.push(Notice {
                    key: "log".into(),
                    message: format!("{message}; the flight shown is unchanged"),
                });
                Err(e)
            }
        }
    }

    /// "Open log…": the system's file dialog natively, the browser's file input on the page.
    pub(super) fn open_log_button(&mut self, ui: &mut egui::Ui) {
        let r = ui.button("Open log…").on_hover_text(
            "Replay a PX4 ULog, a JSBSim CSV or a stereoflight CSV (or drop the file here); \
                 it is read on this machine and never uploaded",
        );
        self.record_rect("open-log", r.rect);
        if r.clicked() {
            pick_file(self.log_inbox.clone(), ui.ctx().clone());
        }
    }

    /// While files are dragged over the window: what dropping them does.
    pub(super) fn drop_hint(&mut self, ctx: &egui::Context) {
        if ctx.input(|i| i.raw.hovered_files.is_empty()) {
            return;
        }
        let shown = egui::Area::new(egui::Id::unique("drop-hint"))
            .anchor(egui::Align2::CENTER_CENTER, egui::vec2(0.0, 0.0))
            .order(egui::Order::Foreground)
            .show(ctx, |ui| {
                egui::Frame::popup(ui.style())
                    .fill(Color32::from_rgb(20, 60, 90))
                    .show(ui, |ui| {
                        ui.label(
                            RichText::new("Drop a ULog or CSV to replay it")
                                .size(18.0)
                                .color(Color32::WHITE),
                        );
                    });
            });
        self.record_rect("drop-hint", shown.response.rect);
    }
}

/// A dropped file into the inbox: its path natively (read as a stream), its bytes in the
/// browser (read asynchronously, as browsers allow).
#[cfg(not(target_arch = "wasm32"))]
fn take_dropped(file: egui::DroppedFileHandle, inbox: &LogInbox, _ctx: &egui::Context) {
    inbox.push(LogRequest::Path(file.path().to_path_buf()));
}

#[cfg(target_arch = "wasm32")]
fn take_dropped(file: egui::DroppedFileHandle, inbox: &LogInbox, ctx: &egui::Context) {
    let inbox = inbox.clone();
    let ctx = ctx.clone();
    wasm_bindgen_futures::spawn_local(async move {
        let name = file
            .path()
            .file_name()
            .map_or("dropped file".to_string(), |n| {
                n.to_string_lossy().into_owned()
            });
        match file.bytes_async().await {
            Ok(bytes) => inbox.push(LogRequest::Bytes { name, bytes }),
            Err(e) => inbox.push(LogRequest::Unreadable { name, message: e }),
        }
        ctx.request_repaint();
    });
}

#[cfg(not(target_arch = "wasm32"))]
fn pick_file(inbox: LogInbox, ctx: egui::Context) {
    // The dialog blocks its thread, not the frames.
    std::thread::spawn(move || {
        if let Some(path) = rfd::FileDialog::new()
            .set_title("Open a flight log")
            .add_filter("Flight log", &EXTENSIONS)
            .pick_file()
        {
            inbox.push(LogRequest::Path(path));
            ctx.request_repaint();
        }
    });
}

#[cfg(target_arch = "wasm32")]
fn pick_file(inbox: LogInbox, ctx: egui::Context) {
    wasm_bindgen_futures::spawn_local(async move {
        if let Some(file) = rfd::AsyncFileDialog::new()
            .set_title("Open a flight log")
            .add_filter("Flight log", &EXTENSIONS)
            .pick_file()
            .await
        {
            let bytes = file.read().await;
            inbox.push(LogRequest::Bytes {
                name: file.file_name(),
                bytes,
            });
            ctx.request_repaint();
        }
    });
}

/// Room beside the Log panel's scrubber for the playhead's time (points).
const LOG_TIME_WIDTH: f32 = 84.0;

/// The log being replayed: what it is, what the analysis found, and the way back.
pub fn log_panel(ui: &mut egui::Ui, model: &AppModel, bench: &mut Workbench) {
    let Some(replay) = model.replay() else {
        return;
    };
    let log = replay.log();
    let s = &replay.analysis().summary;
    let name = std::path::Path::new(&log.source.name)
        .file_name()
        .map_or(log.source.name.clone(), |n| {
            n.to_string_lossy().into_owned()
        });
    ui.label(RichText::new(name).strong());
    // The scrubber as wide as the panel: the top bar's is short (an hour over 100 points is
    // 36 s a point); this one shows the log's whole span at the panel's width. Beside it the
    // playhead's time, which a click makes a field to type a time into (a drag scrubs).
    let duration = log.duration();
    let mut t = replay.t();
    let mut typed = t;
    ui.horizontal(|ui| {
        ui.spacing_mut().slider_width = (ui.available_width() - LOG_TIME_WIDTH).max(100.0);
        let scrub = ui
            .add(
                egui::Slider::new(&mut t, 0.0..=duration)
                    .show_value(false)
                    .clamping(egui::SliderClamping::Always),
            )
            .on_hover_text("Scrub through the whole log");
        bench.record_rect("log-scrub", scrub.rect);
        let time = ui
            .add(
                egui::DragValue::new(&mut typed)
                    .range(0.0..=duration)
                    .speed((duration / 1000.0).max(0.001))
                    .max_decimals(3)
                    .suffix(" s"),
            )
            .on_hover_text("The playhead: click to type a time, drag to scrub");
        bench.record_rect("log-time", time.rect);
        if scrub.changed() {
            bench.send(Command::SeekLog(t));
        } else if time.changed() {
            bench.send(Command::SeekLog(typed));
        }
    });
    ui.label(
        RichText::new(format!(
            "{} · {}",
            log.source.format, log.source.attitude_from
        ))
        .small()
        .color(Color32::from_gray(180)),
    );
    let plural =
        |n: usize, one: &str, many: &str| format!("{n} {}", if n == 1 { one } else { many });
    let rate = s
        .sample_rate_hz
        .map_or(String::new(), |hz| format!(" · {hz:.0} Hz"));
    ui.label(format!(
        "{} samples · {:.1} s{rate}{}",
        s.samples,
        s.duration_s,
        if s.gaps.count > 0 {
            format!(
                " · {} gaps (longest {:.2} s)",
                s.gaps.count, s.gaps.longest_s
            )
        } else {
            String::new()
        }
    ));
    ui.label(format!(
        "{} at Θ = {}° · beyond ±Θ {:.1} s · {}",
        plural(s.switches as usize, "switch", "switches"),
        crate::number_text::Shown(s.threshold_deg),
        s.time_beyond_threshold_s,
        plural(s.vertical_passages, "vertical passage", "vertical passages")
    ));
    let worst = &s.worst_euler;
    ui.label(format!(
        "Euler angles lose {:.1} digits at worst (t = {:.2} s, θ = {:+.2}°); more than {} in {}, {:.1} s",
        worst.digits_lost,
        worst.t,
        worst.theta_deg,
        crate::number_text::Shown(s.lossy_digits),
        plural(s.lossy_intervals, "interval", "intervals"),
        s.lossy_time_s
    ));
    if let Some(progress) = replay.drift_progress() {
        ui.label(
            RichText::new(format!(
                "integrating the logged rates in five schemes… {:.0} %",
                100.0 * progress
            ))
            .small(),
        );
        ui.ctx().request_repaint();
    } else if s.drift.is_empty() {
        ui.label(
            RichText::new("no body rates logged: no drift to measure")
                .small()
                .color(Color32::from_gray(170)),
        );
    } else {
        ui.label(RichText::new("the logged rates integrated: drift from the log").small());
        egui::Grid::new("log-drift").striped(true).show(ui, |ui| {
            ui.label("scheme");
            ui.label("at the end");
            ui.label("largest");
            ui.end_row();
            for d in &s.drift {
                ui.label(d.scheme.name());
                ui.label(
                    RichText::new(
                        d.final_rad
                            .map_or("diverged".to_string(), |v| format!("{v:.2e} rad")),
                    )
                    .monospace(),
                );
                ui.label(RichText::new(format!("{:.2e} rad", d.max_rad)).monospace());
                ui.end_row();
            }
        });
    }
    for line in log
        .source
        .skipped
        .iter()
        .map(ToString::to_string)
        .chain(log.source.notes.iter().cloned())
    {
        ui.label(
            RichText::new(line)
                .small()
                .color(Color32::from_rgb(240, 200, 120)),
        );
    }
    ui.horizontal(|ui| {
        let back = ui
            .button("Back to live flight")
            .on_hover_text("Close the log; the live flight goes on from where it was paused");
        bench.record_rect("close-log", back.rect);
        if back.clicked() {
            bench.send(Command::CloseLog);
        }
        bench.open_log_button(ui);
    });
}
