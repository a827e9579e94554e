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
