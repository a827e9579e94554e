//! The live attitude readouts: the same moment in every chart, with the chart in use
//! highlighted, the Euler chart's error amplification, and the switch log.

use eframe::egui::{self, Color32, RichText};

use crate::app_model::{AppModel, Readout, Replay};
use crate::attitude::Chart;
use crate::number_text::zero_signless as z;
use crate::scene::chart_color;

pub fn color(chart: Chart) -> Color32 {
    let c = chart_color(chart);
    Color32::from_rgb(
        (c[0] * 255.0) as u8,
        (c[1] * 255.0) as u8,
        (c[2] * 255.0) as u8,
    )
}

/// EULER · ZENITH · NADIR, the active one lit.
pub fn chart_indicator(ui: &mut egui::Ui, active: Chart) {
    for chart in [Chart::Euler, Chart::Zenith, Chart::Nadir, Chart::Quaternion] {
        if chart == Chart::Quaternion && active != Chart::Quaternion {
            continue;
        }
        let on = chart == active;
        let text = RichText::new(chart.name().to_uppercase())
            .strong()
            .monospace();
        let (fill, text) = if on {
            (color(chart), text.color(Color32::BLACK))
        } else {
            (Color32::from_gray(40), text.color(Color32::from_gray(120)))
        };
        egui::Frame::new()
            .fill(fill)
            .corner_radius(4.0)
            .inner_margin(egui::Margin::symmetric(6, 2))
            .show(ui, |ui| ui.label(text));
    }
}

/// The digits a chart has lost, as its column shows them: plain below one digit, amber from one,
/// red from four (a coordinate with twelve good digits left is still fine for a plot, one with
/// two is not).
fn digits_label(ui: &mut egui::Ui, lost: Option<f64>) {
    let Some(lost) = lost else {
        ui.label(RichText::new("—").weak());
        return;
    };
    let text = RichText::new(format!("{lost:5.2}")).monospace();
    ui.label(if lost >= 4.0 {
        text.color(Color32::from_rgb(255, 110, 90)).strong()
    } else if lost >= 1.0 {
        text.color(Color32::from_rgb(240, 190, 80))
    } else {
        text.weak()
    });
}

/// One row of the grid: the chart's name, its three values in one monospace label (one text
/// layout a frame instead of three: each changed text is shaped anew), and its digits lost.
fn row(
    ui: &mut egui::Ui,
    on: bool,
    chart: Chart,
    name: &str,
    values: Option<String>,
    lost: Option<f64>,
) {
    let lit = |text: RichText| {
        if on {
            text.color(color(chart)).strong()
        } else {
            text
        }
    };
    ui.label(lit(RichText::new(name).monospace()));
    match values {
        Some(v) => ui.label(lit(RichText::new(v).monospace())),
        None => ui.label(RichText::new("singular").weak()),
    };
    digits_label(ui, lost);
    ui.end_row();
}

/// The grid of ψθφ, λμσ, λμδ and the quaternion.
pub fn readout_grid(ui: &mut egui::Ui, r: &Readout, id: &str) {
    let active = r.chart;
    egui::Grid::new(id)
        .num_columns(3)
        .striped(true)
        .show(ui, |ui| {
            ui.label("");
            ui.label("");
            ui.label(RichText::new("digits lost").small().weak())
                .on_hover_text(
                    "Decimal digits of the 15.95 a float64 holds that this chart has lost here: \
                     log₁₀ of how much its equations amplify an attitude error (sec²θ for Euler \
                     angles, D/2 for nadir and zenith coordinates). — where the chart is singular.",
                );
            ui.end_row();
            let e = r.euler_deg;
            row(
                ui,
                active == Chart::Euler,
                Chart::Euler,
                "ψ θ φ °",
                Some(format!(
                    "{:+9.4} {:+9.4} {:+9.4}",
                    z(e[0], 4),
                    z(e[1], 4),
                    z(e[2], 4)
                )),
                Some(r.digits_lost),
            );
            row(
                ui,
                active == Chart::Nadir,
                Chart::Nadir,
                "λn μn σ",
                r.nadir.map(|n| {
                    format!(
                        "{:+9.5} {:+9.5} {:+8.3}°",
                        z(n[0], 5),
                        z(n[1], 5),
                        z(n[2], 3)
                    )
                }),
                r.nadir_digits_lost,
            );
            row(
                ui,
                active == Chart::Zenith,
                Chart::Zenith,
                "λz μz δ",
                r.zenith.map(|c| {
                    format!(
                        "{:+9.5} {:+9.5} {:+8.3}°",
                        z(c[0], 5),
                        z(c[1], 5),
                        z(c[2], 3)
                    )
                }),
                r.zenith_digits_lost,
            );
        });
    // The quaternion below the grid: its four numbers would widen the grid's middle column
    // past the side panel, cutting off the digits-lost column (seen in a 1280-px screenshot),
    // and a unit quaternion loses no digits anywhere.
    let q = r.quaternion;
    ui.horizontal(|ui| {
        let label = RichText::new("q w x y z").monospace();
        ui.label(if active == Chart::Quaternion {
            label.strong()
        } else {
            label
        });
        ui.label(
            RichText::new(format!(
                "{:+.5} {:+.5} {:+.5} {:+.5}",
                z(q[0], 5),
                z(q[1], 5),
                z(q[2], 5),
                z(q[3], 5)
            ))
            .monospace(),
        )
        .on_hover_text("A unit quaternion is conditioned alike everywhere: 0 digits lost");
    });
}

/// Three short lines for narrow columns (compare mode): the chart in use lit.
pub fn compact(ui: &mut egui::Ui, r: &Readout) {
    let active = r.chart;
    let line = |ui: &mut egui::Ui, chart: Chart, text: String| {
        let t = RichText::new(text).monospace().size(11.0);
        ui.label(if chart == active {
            t.color(color(chart)).strong()
        } else {
            t
        });
    };
    let e = r.euler_deg;
    line(
        ui,
        Chart::Euler,
        format!(
            "ψ θ φ  {:+8.3}° {:+8.3}° {:+8.3}°  −{:.1}d",
            z(e[0], 3),
            z(e[1], 3),
            z(e[2], 3),
            r.digits_lost
        ),
    );
    line(
        ui,
        Chart::Zenith,
        r.zenith.map_or("λz μz δ  singular".into(), |c| {
            format!(
                "λz μz δ {:+8.4} {:+8.4} {:+8.3}°  −{:.1}d",
                z(c[0], 4),
                z(c[1], 4),
                z(c[2], 3),
                r.zenith_digits_lost.unwrap_or(0.0)
            )
        }),
    );
    line(
        ui,
        Chart::Nadir,
        r.nadir.map_or("λn μn σ  singular".into(), |n| {
            format!(
                "λn μn σ {:+8.4} {:+8.4} {:+8.3}°  −{:.1}d",
                z(n[0], 4),
                z(n[1], 4),
                z(n[2], 3),
                r.nadir_digits_lost.unwrap_or(0.0)
            )
        }),
    );
}

pub fn attitude_panel(ui: &mut egui::Ui, model: &AppModel) {
    let r = model.readout();
    readout_grid(ui, &r, "readouts");
    ui.add_space(4.0);
    let amp = if r.amplification.is_finite() {
        format!("{:.3e}", r.amplification)
    } else {
        "∞".into()
    };
    // The words and the numbers are separate labels: a text that changes is laid out (shaped
    // and wrapped) anew each frame, and a text that does not is taken from egui's cache.
    ui.label("Euler error amplification max(sec²θ, |tan θ sec θ|)")
        .on_hover_text(
            "In the Euler chart an error in θ is multiplied by these factors on its way into ψ̇ \
             and φ̇: one decimal digit is lost at |θ| ≈ 72°, two at ≈ 84°, all of them at 90°.",
        );
    ui.horizontal(|ui| {
        ui.label(RichText::new(format!("= {amp}: {:.2} digits lost", r.digits_lost)).monospace());
        ui.label("(Eqs. (3), (5))");
    });
    ui.horizontal(|ui| {
        let words = ui.label(match model.replay() {
            Some(replay) if replay.is_live() => {
                "the received rates integrated (three-regime), off the stream by:"
            }
            Some(replay) if replay.log().rates().is_some() => {
                "the logged rates integrated (three-regime), off the log by:"
            }
            Some(_) => "no body rates logged: nothing to integrate",
            None => "distance from the quaternion reference:",
        });
        if model.replay().is_some_and(Replay::is_live) {
            words.on_hover_text(
                "From the first sample in view; the Live panel has every scheme's drift",
            );
        }
        if model.replay().is_none_or(|r| r.log().rates().is_some()) {
            ui.label(RichText::new(format!("{:.2e} rad", r.shadow_error)).monospace());
        }
    });
}

pub fn switch_log(ui: &mut egui::Ui, model: &AppModel) {
    let switches: Vec<_> = model.switches().collect();
    if switches.is_empty() {
        ui.label(RichText::new("no switch yet: fly through ±Θ").weak());
        return;
    }
    egui::ScrollArea::vertical()
        .max_height(140.0)
        .stick_to_bottom(true)
        .show(ui, |ui| {
            egui::Grid::new("switch log").striped(true).show(ui, |ui| {
                for s in switches {
                    ui.label(RichText::new(format!("{:7.3} s", s.t)).monospace());
                    ui.label(RichText::new(s.from.name()).color(color(s.from)));
                    ui.label("to");
                    ui.label(RichText::new(s.to.name()).color(color(s.to)));
                    ui.label(
                        RichText::new(format!("θ {:+.2}°", z(s.theta.to_degrees(), 2))).monospace(),
                    );
                    ui.end_row();
                }
            });
        });
}
