//! The Live panel: connecting to a vehicle (an address natively, a `ws://` URL in the page),
//! and while one is followed its link's state, the systems heard (one to pick), the counts of
//! what came and what was passed over, each scheme's drift on the received rates, the body
//! frame, the stream's notes, saving what came, and the way back to the simulation.

use eframe::egui::{self, Color32, RichText};

use crate::app_model::{AppModel, Command};
use crate::live::{LiveAddress, LiveStatus};
use crate::log::body_frame::BodyFrame;

use super::Workbench;

/// What the address field holds before the user types: where SITL and routers send.
#[cfg(not(target_arch = "wasm32"))]
pub const ADDRESS_HINT: &str = "udpin:0.0.0.0:14550";
/// In the page: the bridge's WebSocket.
#[cfg(target_arch = "wasm32")]
pub const ADDRESS_HINT: &str = "ws://127.0.0.1:8765/mavlink";

/// The address typed into the Connect field, and its last problem.
#[derive(Debug, Clone, Default)]
pub struct ConnectForm {
    pub address: String,
    pub problem: Option<String>,
}

/// The panel's body.
pub fn live_panel(ui: &mut egui::Ui, model: &AppModel, bench: &mut Workbench) {
    let now = ui.input(|i| i.time);
    match model.live() {
        None => connect_form(ui, bench),
        Some(live) => {
            let stream = live.stream();
            ui.label(RichText::new(live.address()).strong());
            let status = model
                .live_status(now)
                .unwrap_or(LiveStatus::Connecting { after: None });
            let colour = match status {
                LiveStatus::Live { .. } => Color32::from_rgb(150, 220, 150),
                LiveStatus::Closed { .. } => Color32::from_rgb(255, 150, 120),
                _ => Color32::from_rgb(240, 200, 120),
            };
            let line = ui.label(RichText::new(status.to_string()).color(colour));
            bench.record_rect("live-status", line.rect);
            if let Some(v) = stream.vehicle() {
                ui.label(v.describe());
            }
            let others: Vec<_> = stream
                .vehicles()
                .iter()
                .filter(|v| Some(v.system) != stream.followed())
                .copied()
                .collect();
            if !others.is_empty() {
                let mut picked = stream.followed();
                egui::ComboBox::from_label("follow")
                    .selected_text(picked.map_or("—".to_string(), |s| format!("system {s}")))
                    .show_ui(ui, |ui| {
                        for v in stream.vehicles() {
                            ui.selectable_value(&mut picked, Some(v.system), v.describe());
                        }
                    });
                if picked != stream.followed()
                    && let Some(system) = picked
                {
                    bench.send(Command::FollowLiveSystem(system));
                }
            }
            let counts = stream.counts();
            let age = live
                .last_message_age(now)
                .map_or("—".to_string(), |a| format!("{a:.1} s ago"));
            egui::Grid::new("live-counts")
                .num_columns(2)
                .show(ui, |ui| {
                    for (what, value) in [
                        ("last message", age),
                        ("frames", counts.link.frames.to_string()),
                        ("lost frames", counts.link.lost_frames.to_string()),
                        (
                            "bytes in no frame",
                            counts.link.bytes_outside_frames.to_string(),
                        ),
                        (
                            "samples",
                            format!("{} ({} skipped)", counts.samples, counts.skipped),
                        ),
                        ("dropouts", live.dropouts().to_string()),
                    ] {
                        ui.label(what);
                        ui.monospace(value);
                        ui.end_row();
                    }
                });
            if !stream.has_quaternion() && counts.attitude_euler > 0 {
                ui.label(
                    RichText::new("from ATTITUDE: Euler angles, singular at θ = ±90°")
                        .small()
                        .color(Color32::from_rgb(255, 180, 120)),
                );
            }
            live_drift(ui, model);
            frame_choice(ui, stream.frame(), bench);
            for note in stream.notes() {
                ui.label(
                    RichText::new(note)
                        .small()
                        .color(Color32::from_rgb(240, 200, 120)),
                );
            }
            ui.horizontal(|ui| {
                let save = ui
                    .add_enabled(!stream.is_empty(), egui::Button::new("Record…"))
                    .on_hover_text(
                        "Save what came so far as a CSV that stereoflight log and Open log… read",
                    );
                if save.clicked() {
                    bench.outbox.save_live_recording(ui.ctx(), model);
                }
                let back = ui.button("Back to live flight").on_hover_text(
                    "Stop following the vehicle; the simulation goes on from where it was",
                );
                bench.record_rect("close-live", back.rect);
                if back.clicked() {
                    bench.send(Command::DisconnectLive);
                }
            });
        }
    }
}

/// Each scheme's drift from the received attitude, its received rates integrated from the first
/// sample in view: the paper's question asked of the vehicle as it flies.
fn live_drift(ui: &mut egui::Ui, model: &AppModel) {
    let drift = model.replay().map(|r| r.live_drift()).unwrap_or_default();
    if drift.is_empty() {
        return;
    }
    ui.label(RichText::new("the received rates integrated: drift from the stream").small());
    let shown = |v: f64| {
        if v.is_finite() {
            format!("{v:.2e} rad")
        } else {
            "diverged".to_string()
        }
    };
    egui::Grid::new("live-drift").striped(true).show(ui, |ui| {
        ui.label("scheme");
        ui.label("now");
        ui.label("largest in view");
        ui.end_row();
        for d in drift {
            ui.label(d.scheme.name());
            ui.monospace(shown(d.latest));
            ui.monospace(shown(d.largest));
            ui.end_row();
        }
    });
}

/// The frame: chosen by the vehicle's type, or one of the two named ones; a change turns the
/// samples so far into that frame and goes on, on the same link.
fn frame_choice(ui: &mut egui::Ui, frame: BodyFrame, bench: &mut Workbench) {
    let mut chosen = frame;
    egui::ComboBox::from_label("body frame")
        .selected_text(frame.name())
        .show_ui(ui, |ui| {
            ui.selectable_value(&mut chosen, BodyFrame::AsLogged, "as-logged: as the vehicle reports");
            ui.selectable_value(&mut chosen, BodyFrame::Tailsitter, "tailsitter: the fixed-wing frame");
        })
        .response
        .on_hover_text("A tailsitter reports its multicopter frame; its fixed-wing frame is that turned +90° about the pitch axis");
    if chosen != frame {
        bench.send(Command::SetLiveFrame(Some(chosen)));
    }
}

fn connect_form(ui: &mut egui::Ui, bench: &mut Workbench) {
    ui.label("Follow a vehicle over MAVLink:");
    let field = ui.add(
        egui::TextEdit::singleline(&mut bench.connect.address)
            .hint_text(ADDRESS_HINT)
            .desired_width(f32::INFINITY),
    );
    bench.record_rect("live-address", field.rect);
    let enter = field.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter));
    let button = ui.button("Connect").on_hover_text(
        "udpin:HOST:PORT, udpout:HOST:PORT, tcp:HOST:PORT, tcpin:HOST:PORT, serial:DEVICE:BAUD, or a WebSocket ws://HOST:PORT/PATH (in the page: stereoflight bridge's)",
    );
    bench.record_rect("live-connect", button.rect);
    if button.clicked() || enter {
        let typed = bench.connect.address.trim();
        let typed = if typed.is_empty() {
            ADDRESS_HINT
        } else {
            typed
        };
        match typed.parse::<LiveAddress>() {
            Ok(address)
                if cfg!(target_arch = "wasm32")
                    && !matches!(address, LiveAddress::WebSocket(_)) =>
            {
                bench.connect.problem = Some(format!(
                    "a page reads a vehicle through a WebSocket: run `stereoflight bridge {address}` and connect to ws://127.0.0.1:8765/mavlink"
                ));
            }
            Ok(address) => {
                bench.connect.problem = None;
                bench.send(Command::ConnectLive(address, None));
            }
            Err(e) => bench.connect.problem = Some(e.to_string()),
        }
    }
    if let Some(problem) = &bench.connect.problem {
        ui.label(
            RichText::new(problem)
                .small()
                .color(Color32::from_rgb(255, 150, 120)),
        );
    }
}
