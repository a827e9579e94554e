//! Time plots (egui_plot): the Euler angles, the coordinates of the chart in use, and the
//! distance from the quaternion reference, with the switch instants marked.

use eframe::egui::{self, Color32};
use egui_plot::{Legend, Line, Plot, PlotPoints, VLine};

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
