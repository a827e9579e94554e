//! The flight panel (aircraft, trim speed, reset, keys) and the figure buttons.

use eframe::egui;

use super::Workbench;
use crate::aircraft::builtin_names;
use crate::app_model::{AppModel, Command};
use crate::autopilot::Figure;

/// A figure's button label.
pub fn figure_title(figure: Figure) -> &'static str {
    match figure {
        Figure::Loop => "Loop",
        Figure::Hammerhead => "Hammerhead",
        Figure::VerticalRoll => "Vertical roll",
        Figure::Immelmann => "Immelmann",
        Figure::SplitS => "Split-S",
        Figure::CubanEight => "Cuban eight",
    }
}

pub fn flight_panel(ui: &mut egui::Ui, model: &AppModel, bench: &mut Workbench) {
    let mut settings = model.settings().clone();
    egui::ComboBox::from_label("aircraft")
        .selected_text(model.sim().aircraft().title.clone())
        .show_ui(ui, |ui| {
            for name in builtin_names() {
                ui.selectable_value(&mut settings.aircraft, name.to_string(), name);
            }
        });
    let (lo, hi) = model.trim_speed_range();
    let mut speed = settings.trim_speed;
    let slider = ui.add(
        egui::Slider::new(&mut speed, lo..=hi)
            .text("trim speed")
            .suffix(" m/s")
            .fixed_decimals(0),
    );
    if slider.drag_stopped() || (slider.changed() && !slider.dragged()) {
        settings.trim_speed = speed.round();
    }
    if &settings != model.settings() {
        bench.send(Command::Apply(settings));
    }
    ui.horizontal(|ui| {
        if ui
            .button("Reset")
            .on_hover_text("Trimmed level flight again (R)")
            .clicked()
        {
            bench.send(Command::Reset);
        }
        if ui
            .button("Keys")
            .on_hover_text("The keyboard controls (H)")
            .clicked()
        {
            bench.help_open = !bench.help_open;
        }
    });
    let r = model.readout();
    let inputs = model.sim().inputs();
    ui.label(format!(
        "{:.1} m/s · {:.0} m · throttle {:.0} %",
        r.airspeed,
        r.altitude,
        inputs.throttle * 100.0
    ));
    ui.label(format!(
        "stick: pitch {:+.2} roll {:+.2} rudder {:+.2}",
        inputs.pitch, inputs.roll, inputs.yaw
    ));
    recorder_row(ui, model, bench);
}

/// The recorder: how much of the flight it holds, and saving it.
fn recorder_row(ui: &mut egui::Ui, model: &AppModel, bench: &mut Workbench) {
    let recording = model.recording();
    let steps = recording.steps();
    let seconds = steps as f64 * model.sim().config().dt;
    ui.horizontal_wrapped(|ui| {
        let segments = recording
            .segments
            .iter()
            .filter(|s| !s.inputs.is_empty())
            .count();
        ui.label(format!(
            "recorded {}{}",
            duration_text(seconds),
            match segments {
                0 | 1 => String::new(),
                n => format!(" in {n} stretches"),
            }
        ))
        .on_hover_text(
            "Every step since the start or the last reset: the controls and the states. A \
             jump (a figure's entry, teach mode, a change of scheme, a look back) starts a \
             new stretch.",
        );
        if recording.full {
            ui.colored_label(
                egui::Color32::from_rgb(255, 180, 120),
                "full (20 min): reset to record again",
            );
        }
    });
    ui.horizontal(|ui| {
        let enabled = steps > 0;
        let save = ui
            .add_enabled(enabled, egui::Button::new("Save flight…"))
            .on_hover_text(
                "A file of every step with its controls: open it again (Open log…) to replay \
                 it, and the app flies it again from its controls to check every state",
            );
        bench.record_rect("save-flight", save.rect);
        let export = ui
            .add_enabled(enabled, egui::Button::new("Export CSV…"))
            .on_hover_text("The states of every step, as `stereoflight simulate` writes them");
        bench.record_rect("export-csv", export.rect);
        if save.clicked() {
            bench.outbox.save_recording(ui.ctx(), model, false);
        }
        if export.clicked() {
            bench.outbox.save_recording(ui.ctx(), model, true);
        }
    });
    if let Some(outcome) = bench.outbox.save_status.get() {
        match outcome {
            Ok(text) => ui.label(egui::RichText::new(text).small()),
            Err(e) => ui.colored_label(egui::Color32::from_rgb(255, 140, 110), e.to_string()),
        };
    }
}

/// "12.5 s", "3 min 04 s".
fn duration_text(seconds: f64) -> String {
    if seconds < 60.0 {
        format!("{seconds:.1} s")
    } else {
        let whole = seconds.round() as u64;
        format!("{} min {:02} s", whole / 60, whole % 60)
    }
}

pub fn figures_panel(ui: &mut egui::Ui, model: &AppModel, bench: &mut Workbench) {
    ui.horizontal_wrapped(|ui| {
        for figure in Figure::ALL {
            let active = model.sim().maneuver().map(|(f, _)| f) == Some(figure);
            let response = ui.selectable_label(active, figure_title(figure));
            bench.record_rect(&format!("figure:{}", figure.name()), response.rect);
            if response.clicked() {
                bench.send(Command::StartFigure(figure));
            }
        }
    });
    let r = model.readout();
    match model.sim().maneuver() {
        Some((name, done)) => {
            ui.label(format!(
                "{name}: {}",
                if done { "done (flying on)" } else { r.phase }
            ));
        }
        None => {
            ui.label("manual flight");
        }
    }
}
