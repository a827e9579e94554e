//! The chart settings: Θ, hysteresis, the integration scheme, and compare mode.

use eframe::egui;

use super::Workbench;
use crate::app_model::{AppModel, COMPARE_STEPS, Command};
use crate::attitude::{Scheme, SwitchingConfig};

fn scheme_title(scheme: Scheme) -> &'static str {
    match scheme {
        Scheme::ThreeRegime => "three-regime (Euler / zenith / nadir)",
        Scheme::TwoRegime => "two-regime (zenith / nadir)",
        Scheme::EulerOnly => "Euler angles only",
        Scheme::Quaternion => "quaternion",
    }
}

fn step_title(dt: f64) -> String {
    format!("1/{:.0} s", 1.0 / dt)
}

/// Θ alone (the threshold view and the minimal UI use it).
pub fn threshold_slider(ui: &mut egui::Ui, model: &AppModel, bench: &mut Workbench) {
    let mut settings = model.settings().clone();
    let r = ui
        .add(
            egui::Slider::new(
                &mut settings.threshold_deg,
                SwitchingConfig::THRESHOLD_MIN_DEG..=SwitchingConfig::THRESHOLD_MAX_DEG,
            )
            .text("Θ")
            .suffix("°")
            .fixed_decimals(1),
        )
        .on_hover_text("The chart switches where |θ| crosses Θ");
    bench.record_rect("threshold", r.rect);
    if r.changed() {
        bench.send(Command::Apply(settings));
    }
}

pub fn charts_panel(ui: &mut egui::Ui, model: &AppModel, bench: &mut Workbench) {
    threshold_slider(ui, model, bench);
    let mut settings = model.settings().clone();
    ui.add(
        egui::Slider::new(
            &mut settings.hysteresis_deg,
            0.0..=SwitchingConfig::HYSTERESIS_MAX_DEG,
        )
        .text("hysteresis")
        .suffix("°")
        .fixed_decimals(1),
    )
    .on_hover_text("A vertical regime is left only when |θ| falls below Θ − h");
    egui::ComboBox::from_label("scheme")
        .selected_text(scheme_title(settings.scheme))
        .show_ui(ui, |ui| {
            for scheme in Scheme::ALL {
                ui.selectable_value(&mut settings.scheme, scheme, scheme_title(scheme));
            }
        });
    ui.checkbox(&mut settings.compare, "compare with plain Euler angles")
        .on_hover_text(
            "Flies a twin in plain Euler angles from the same inputs; the error plot shows both",
        );
    if settings.compare {
        egui::ComboBox::from_label("step of both runs")
            .selected_text(step_title(settings.compare_dt))
            .show_ui(ui, |ui| {
                for dt in COMPARE_STEPS {
                    ui.selectable_value(&mut settings.compare_dt, dt, step_title(dt));
                }
            })
            .response
            .on_hover_text("Coarser steps show plain Euler integration failing near the vertical");
    }
    if &settings != model.settings() {
        bench.send(Command::Apply(settings));
    }
}
