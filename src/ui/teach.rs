//! Teach mode: set the attitude by hand (sliders, or drag A on the sphere), paused, with a
//! short explanation of each view and the paper's equation behind it.

use eframe::egui;

use super::Workbench;
use crate::app_model::{AppModel, Command};
use crate::attitude::Euler;
use crate::scene::View;

/// What a view shows, and which equations of the paper it draws.
pub fn explanation(view: View) -> &'static str {
    match view {
        View::Sphere => {
            "The sphere S of unit diameter around the c.g. The nose point A sits at longitude ψ and \
             latitude θ; the wing vector u is tangent at A at the bank angle φ. The ray from the \
             zenith Z through A meets the plane p_n at A_n (Eq. (8))."
        }
        View::Nadir => {
            "The plane p_n tangent at the nadir, north up. A_n = (λ_n, μ_n) = f_n(cos ψ, sin ψ) with \
             f_n = tan(θ/2 + π/4); the glyph's wing points at σ + 90° (σ = ψ + φ). The unit circle \
             is the horizon; nose-down is the origin, nose-up is at infinity (Eqs. (8)–(13))."
        }
        View::Zenith => {
            "The plane p_z tangent at the zenith: projection from the nadir N. A_z = f_z(cos ψ, sin ψ), \
             f_z = 1/f_n, wing at δ + 90° (δ = ψ − φ). Singular only nose-down; A_z is A_n \
             inverted in the unit circle (Eqs. (14)–(19))."
        }
        View::Overview => {
            "S with both planes and both rays: the same attitude as two glyphs. The ±Θ circles \
             mark where the state switches chart; the lit plane holds the state now."
        }
        View::Flight => {
            "The aircraft in the world, from a chase camera. Fly it with the keys, or press a \
             figure and watch the chart indicator as θ crosses ±Θ."
        }
        View::Aircraft => "The aircraft and its body axes x (nose), y (starboard), z (floor).",
        View::Adi => {
            "The attitude indicator, drawn from the rotation itself: the sky's and the ground's \
             circles of elevation as seen from the cockpit around the nose, the headings on the \
             horizon, Z and N. Through the vertical nothing flips: the circles become rings around \
             Z, and the roll shown is the held chart's, δ or σ (the roll about the vertical) \
             instead of φ, which is undefined there."
        }
    }
}

/// A slider's digits as egui writes them, without the minus of a shown zero: an angle a hair
/// below zero reads "0°", not "-0°".
fn signless(value: f64, decimals: std::ops::RangeInclusive<usize>) -> String {
    crate::number_text::signless_zero_text(egui::emath::format_with_decimals_in_range(
        value, decimals,
    ))
}

/// Sliders for ψ θ φ; moving one pauses the simulation and puts the aircraft there.
pub fn teach_panel(ui: &mut egui::Ui, model: &AppModel, bench: &mut Workbench) {
    ui.label(
        "Set the attitude (the simulation pauses). On the sphere: drag A to move the nose, \
         Shift-drag or right-drag to turn u.",
    );
    let [mut psi, mut theta, mut phi] = model.readout().euler_deg;
    let mut changed = false;
    changed |= ui
        .add(
            egui::Slider::new(&mut psi, -180.0..=180.0)
                .text("ψ")
                .suffix("°")
                .custom_formatter(signless),
        )
        .changed();
    changed |= ui
        .add(
            egui::Slider::new(&mut theta, -90.0..=90.0)
                .text("θ")
                .suffix("°")
                .max_decimals(3)
                .custom_formatter(signless),
        )
        .changed();
    changed |= ui
        .add(
            egui::Slider::new(&mut phi, -180.0..=180.0)
                .text("φ")
                .suffix("°")
                .custom_formatter(signless),
        )
        .changed();
    ui.horizontal_wrapped(|ui| {
        for (label, t) in [
            ("θ = 89.9°", 89.9),
            ("θ = 90°", 90.0),
            ("θ = −89.9°", -89.9),
        ] {
            if ui.button(label).clicked() {
                theta = t;
                changed = true;
            }
        }
    });
    if changed {
        bench.send(Command::SetAttitude(Euler::from_degrees(psi, theta, phi)));
    }
    let r = model.readout();
    ui.label(format!(
        "σ = ψ + φ = {}   δ = ψ − φ = {}",
        r.nadir.map_or("—".into(), |n| {
            format!("{:+.4}°", crate::number_text::zero_signless(n[2], 4))
        }),
        r.zenith.map_or("—".into(), |z| {
            format!("{:+.4}°", crate::number_text::zero_signless(z[2], 4))
        }),
    ))
    .on_hover_text(
        "Near θ = ±90° ψ and φ fall apart (one alone is indeterminate) while δ (nose-up) or σ \
         (nose-down) stays fixed: that is what the zenith and nadir charts keep.",
    );
}
