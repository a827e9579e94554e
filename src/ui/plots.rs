//! Time plots (egui_plot): the Euler angles, the coordinates of the chart in use, and the
//! distance from the quaternion reference, with the switch instants marked.

use eframe::egui::{self, Color32};
use egui_plot::{GridInput, Legend, Line, Plot, PlotPoints, VLine, uniform_grid_spacer};

use super::readouts::color;
use crate::app_model::{AppModel, PlotPoint};

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PlotKind {
    Angles,
    ChartCoordinates,
    Error,
}

impl PlotKind {
    pub const ALL: [PlotKind; 3] = [
        PlotKind::Angles,
        PlotKind::ChartCoordinates,
        PlotKind::Error,
    ];

    pub fn title(self) -> &'static str {
        match self {
            PlotKind::Angles => "ψ θ φ",
            PlotKind::ChartCoordinates => "chart coordinates",
            PlotKind::Error => "error vs quaternion",
        }
    }
}

const SERIES: [Color32; 3] = [
    Color32::from_rgb(250, 200, 90),
    Color32::from_rgb(120, 200, 255),
    Color32::from_rgb(240, 120, 170),
];

/// The y grid in steps of 1, 2 or 5 times a power of ten. egui_plot's own grid steps by powers
/// of ten only: on a 0–90° axis in a short plot its 10° marks were too close for their labels
/// and its 100° marks left one in range, so the axis showed no numbers at all.
fn one_two_five(input: GridInput) -> [f64; 3] {
    let at_least = |s: f64| {
        let decade = 10f64.powf(s.log10().floor());
        [1.0, 2.0, 5.0, 10.0]
            .into_iter()
            .map(|m| m * decade)
            .find(|&step| step >= s * (1.0 - 1e-9))
            .unwrap_or(10.0 * decade)
    };
    let smallest = at_least(input.base_step_size.abs().max(1e-300));
    let middle = at_least(smallest * 1.5);
    [smallest, middle, at_least(middle * 1.5)]
}

fn series(points: &[PlotPoint], f: impl Fn(&PlotPoint) -> f64) -> PlotPoints<'static> {
    points.iter().map(|p| [p.t, f(p)]).collect()
}

pub fn plot(ui: &mut egui::Ui, model: &AppModel, kind: PlotKind, height: f32) {
    let points = model.plot_points();
    let twin = model.twin_plot_points();
    let mut plot = Plot::new(("plot", kind as u8))
        .height(height)
        .legend(Legend::default())
        .allow_scroll(false)
        .y_grid_spacer(uniform_grid_spacer(one_two_five))
        .x_axis_label("t (s)");
    plot = match kind {
        PlotKind::Angles => plot.y_axis_label("degrees"),
        PlotKind::ChartCoordinates => plot.y_axis_label("λ μ, angle/100°"),
        PlotKind::Error => plot.y_axis_label("log₁₀ rad"),
    };
    let switches: Vec<_> = model.switches().map(|s| (s.t, s.to)).collect();
    plot.show(ui, |p| {
        match kind {
            PlotKind::Angles => {
                for (i, name) in ["ψ", "θ", "φ"].into_iter().enumerate() {
                    p.line(Line::new(name, series(&points, |q| q.euler_deg[i])).color(SERIES[i]));
                }
            }
            PlotKind::ChartCoordinates => {
                // The third coordinate is an angle: scaled so it shares the axis with λ, μ.
                for (i, name) in ["λ", "μ", "angle/100°"].into_iter().enumerate() {
                    let scale = if i == 2 { 0.01 } else { 1.0 };
                    p.line(
                        Line::new(name, series(&points, |q| q.chart_coordinates[i] * scale))
                            .color(SERIES[i]),
                    );
                }
            }
            PlotKind::Error => {
                p.line(
                    Line::new(
                        model.settings().scheme.name(),
                        series(&points, |q| q.log_error),
                    )
                    .color(SERIES[1]),
                );
                if !twin.is_empty() {
                    p.line(
                        Line::new("plain Euler", series(&twin, |q| q.log_error))
                            .color(Color32::from_rgb(255, 110, 90)),
                    );
                }
            }
        }
        for (t, to) in switches {
            p.vline(VLine::new(format!("to {}", to.name()), t).color(color(to)));
        }
    });
}

/// The plot chooser and the plot, `height` high, or filling the rest of the panel when `None`.
///
/// Filling exactly matters in a resizable panel: egui keeps a panel's size from its content,
/// so a plot a few points shorter than the room left shrank the panel every frame.
pub fn plots_panel(ui: &mut egui::Ui, model: &AppModel, kind: &mut PlotKind, height: Option<f32>) {
    ui.horizontal(|ui| {
        for k in PlotKind::ALL {
            ui.selectable_value(kind, k, k.title());
        }
    });
    let height = height.unwrap_or_else(|| ui.available_height()).max(60.0);
    plot(ui, model, *kind, height);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grid_steps_are_one_two_five_times_a_power_of_ten() {
        let steps = |base_step_size| {
            one_two_five(GridInput {
                bounds: (0.0, 90.0),
                base_step_size,
            })
        };
        assert_eq!(steps(3.0), [5.0, 10.0, 20.0]);
        assert_eq!(steps(1.0), [1.0, 2.0, 5.0]);
        assert_eq!(steps(0.013), [0.02, 0.05, 0.1]);
        assert_eq!(steps(60.0), [100.0, 200.0, 500.0]);
    }
}
