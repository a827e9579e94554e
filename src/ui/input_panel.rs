//! The Controls panel: the gamepad or joystick flying, its axes as they read, and the user's
//! choice of axis, direction, dead zone, expo and throttle kind for each control (kept across
//! runs by the app).

use eframe::egui::{self, Color32, RichText};

use super::Workbench;
use crate::input_mapping::{
    AxisBinding, ButtonMapping, InputSettings, MAX_DEAD_ZONE, ThrottleMode,
};

/// Standard-layout button names (Xbox's; PlayStation's face buttons are ✕ ○ □ △).
const STANDARD_BUTTON_NAMES: [&str; 17] = [
    "A",
    "B",
    "X",
    "Y",
    "LB",
    "RB",
    "LT",
    "RT",
    "Back",
    "Start",
    "L3",
    "R3",
    "D-pad up",
    "D-pad down",
    "D-pad left",
    "D-pad right",
    "Home",
];

pub fn input_panel(ui: &mut egui::Ui, bench: &mut Workbench) {
    let Some(active) = bench.controls.gamepads.active().cloned() else {
        match &bench.controls.gamepads.unavailable {
            Some(why) => ui.label(why.as_str()),
            None => ui.label(
                "No gamepad or joystick. Plug one in and press any of its buttons (a browser \
                 shows a device only after that).",
            ),
        };
        ui.label(
            RichText::new("Keys fly too: a held key ramps its control (H lists them).").small(),
        );
        return;
    };
    let reading = &active.reading;
    let standard = reading.mapping == "standard";
    ui.label(RichText::new(&reading.name).strong());
    ui.label(if standard {
        "standard layout".to_string()
    } else {
        format!(
            "joystick layout ({} axes, {} buttons as the device numbers them)",
            reading.axes.len(),
            reading.buttons.len()
        )
    });
    axis_bars(ui, &reading.axes);

    let before = bench.controls.gamepads.settings;
    let axes = reading.axes.len();
    let mapping = bench
        .controls
        .gamepads
        .settings
        .for_kind_mut(&reading.mapping);
    egui::Grid::new("axis bindings")
        .num_columns(3)
        .show(ui, |ui| {
            let mut bindings = mapping.bindings_mut();
            for (control, binding) in bindings.iter_mut() {
                ui.label(*control);
                binding_editor(ui, control, binding, axes);
                ui.end_row();
            }
        });
    ui.horizontal(|ui| {
        let label = ui.label("dead zone");
        ui.add(
            egui::Slider::new(&mut mapping.shape.dead_zone, 0.0..=MAX_DEAD_ZONE).fixed_decimals(2),
        )
        .labelled_by(label.id);
    });
    ui.horizontal(|ui| {
        let label = ui.label("expo");
        ui.add(egui::Slider::new(&mut mapping.shape.expo, 0.0..=1.0).fixed_decimals(2))
            .labelled_by(label.id)
            .on_hover_text("0 linear, 1 cubic: finer control about the centre");
    });
    ui.horizontal(|ui| {
        ui.label("throttle");
        ui.radio_value(&mut mapping.throttle_mode, ThrottleMode::Position, "lever")
            .on_hover_text("the axis's position is the throttle");
        ui.radio_value(
            &mut mapping.throttle_mode,
            ThrottleMode::Rate,
            "sprung stick",
        )
        .on_hover_text("pushing the stick moves the throttle; letting go keeps it");
    });
    if ui.button("Defaults for this layout").clicked() {
        let defaults = InputSettings::default();
        *mapping = if standard {
            defaults.gamepad
        } else {
            defaults.joystick
        };
    }
    if bench.controls.gamepads.settings != before {
        bench.controls.gamepads.settings_changed = true;
        bench.controls.gamepads.settings_seen = true;
    }
    if !active.suspended.is_empty() {
        ui.colored_label(
            Color32::from_rgb(255, 180, 120),
            format!(
                "left out: axis {} (rests at an end: a trigger?); choose the axes above",
                active
                    .suspended
                    .iter()
                    .map(ToString::to_string)
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        );
    }

    ui.add_space(4.0);
    let buttons = ButtonMapping::for_device(&reading.mapping);
    let names: Vec<String> = buttons
        .actions
        .iter()
        .map(|(b, action)| {
            let name = if standard {
                STANDARD_BUTTON_NAMES
                    .get(*b)
                    .map_or_else(|| format!("button {b}"), |n| n.to_string())
            } else {
                format!("button {b}")
            };
            format!("{name}: {}", action.label())
        })
        .collect();
    ui.label(RichText::new(names.join(" · ")).small());
}

/// One control's axis (or none) and direction.
fn binding_editor(
    ui: &mut egui::Ui,
    control: &str,
    binding: &mut Option<AxisBinding>,
    axes: usize,
) {
    let text = |b: &Option<AxisBinding>| match b {
        Some(b) if b.axis >= axes => format!("axis {} (not on this device)", b.axis),
        Some(b) => format!("axis {}", b.axis),
        None => "none (keys)".to_string(),
    };
    egui::ComboBox::from_id_salt(("axis", control))
        .selected_text(text(binding))
        .show_ui(ui, |ui| {
            let invert = binding.is_some_and(|b| b.invert);
            ui.selectable_value(binding, None, "none (keys)");
            for axis in 0..axes {
                ui.selectable_value(
                    binding,
                    Some(AxisBinding { axis, invert }),
                    format!("axis {axis}"),
                );
            }
        });
    let mut invert = binding.is_some_and(|b| b.invert);
    let enabled = binding.is_some();
    if ui
        .add_enabled(enabled, egui::Checkbox::new(&mut invert, "invert"))
        .changed()
        && let Some(b) = binding
    {
        b.invert = invert;
    }
}

/// Each axis as a bar from −1 to 1, with its number.
fn axis_bars(ui: &mut egui::Ui, axes: &[f64]) {
    ui.horizontal_wrapped(|ui| {
        for (i, v) in axes.iter().enumerate() {
            let (rect, _) = ui.allocate_exact_size(egui::vec2(54.0, 14.0), egui::Sense::hover());
            let painter = ui.painter();
            painter.rect_filled(rect, 2.0, Color32::from_gray(40));
            if v.is_finite() {
                let x = rect.center().x + (v.clamp(-1.0, 1.0) as f32) * rect.width() * 0.5;
                let bar = egui::Rect::from_x_y_ranges(
                    rect.center().x.min(x)..=rect.center().x.max(x),
                    rect.y_range(),
                );
                painter.rect_filled(bar, 2.0, Color32::from_rgb(120, 180, 240));
            }
            painter.text(
                rect.left_center() + egui::vec2(3.0, 0.0),
                egui::Align2::LEFT_CENTER,
                if v.is_finite() {
                    format!("{i}")
                } else {
                    format!("{i} NaN")
                },
                egui::FontId::proportional(10.0),
                Color32::WHITE,
            );
        }
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_standard_button_the_layout_uses_has_a_name() {
        for (b, _) in ButtonMapping::standard_gamepad().actions {
            assert!(b < STANDARD_BUTTON_NAMES.len());
        }
    }
}
