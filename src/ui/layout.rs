//! The views' places: the slots a view can take (each keeping its camera), the table of views
//! each page layout shows, and the views themselves with teach mode's explanations under them.

use eframe::egui::{self, RichText};
use nalgebra::{Matrix3, Vector2, Vector3};

use super::atlas::GpuViews;
use super::plots::{self, PlotKind};
use super::{EXPLANATION_ROOM, Workbench, charts, flight, readouts, teach, view_widget};
use crate::app_model::{AppModel, Command, Pose};
use crate::attitude::{Chart, Euler};
use crate::autopilot::Figure;
use crate::options::{AppView, UiMode};
use crate::scene::{self, SceneInput, View, ViewSettings};

/// The places a view can take in the layouts. Each keeps its own camera, so a view dragged in
/// one layout is where it was left when the layout comes back.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Slot {
    /// The largest view of a layout (the flight view, or a single view).
    Main,
    Sphere,
    Nadir,
    Zenith,
    /// Compare mode: the extended Euler angles' sphere, and the plain-Euler twin's.
    CompareExtended,
    CompareEuler,
}

impl Slot {
    /// Its name in the widget rectangles (`view:<name>`) the browser tests read.
    pub const fn name(self) -> &'static str {
        match self {
            Slot::Main => "main",
            Slot::Sphere => "sphere",
            Slot::Nadir => "nadir",
            Slot::Zenith => "zenith",
            Slot::CompareExtended => "compare extended",
            Slot::CompareEuler => "compare euler",
        }
    }
}

/// One view of a layout: its slot, what it shows, its size (points) and its caption.
#[derive(Debug, Clone, Copy)]
pub(super) struct Placed<'a> {
    slot: Slot,
    view: View,
    size: egui::Vec2,
    caption: &'a str,
}

/// How a layout's groups of views are arranged.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Arrangement {
    /// Each group a row, the rows stacked; `wrap`: a row that does not fit goes on below.
    Rows { wrap: bool },
    /// Each group a column, the columns side by side.
    Columns,
}

/// What one view needs from the model this frame (owned: the layout runs after the model's
/// step, and the views read the same moment the readouts do).
pub(super) struct FrameData {
    earth_from_body: Matrix3<f64>,
    chart: Chart,
    threshold: f64,
    trail_nadir: Vec<Vector2<f64>>,
    trail_zenith: Vec<Vector2<f64>>,
    position_ned: Vector3<f64>,
    flight_path: Vec<Vector3<f64>>,
}

impl FrameData {
    /// The model's shown moment, with its trails and path.
    fn of(model: &AppModel) -> Self {
        let (trail_nadir, trail_zenith) = model.trails();
        Self {
            trail_nadir,
            trail_zenith,
            flight_path: model.flight_path(),
            ..Self::moment(model.pose(), model)
        }
    }

    /// The compare twin's moment (no trails: its view is the sphere alone).
    fn of_twin(model: &AppModel) -> Option<Self> {
        Some(Self::moment(model.twin_pose()?, model))
    }

    fn moment(pose: Pose, model: &AppModel) -> Self {
        Self {
            earth_from_body: pose.earth_from_body,
            chart: pose.chart,
            threshold: model.sim().config().switching.threshold(),
            trail_nadir: vec![],
            trail_zenith: vec![],
            position_ned: pose.position_ned,
            flight_path: vec![],
        }
    }

    fn input(&self) -> SceneInput<'_> {
        SceneInput::still(self.earth_from_body, self.chart, self.threshold)
            .with_trails(&self.trail_nadir, &self.trail_zenith)
            .with_flight(self.position_ned, &self.flight_path)
    }
}

impl Workbench {
    /// One view of the model, in its slot; in teach mode with its explanation under it, in
    /// [`EXPLANATION_ROOM`] points of its own (the layouts leave that room below each view).
    fn view(
        &mut self,
        ui: &mut egui::Ui,
        model: &AppModel,
        gpu: Option<&mut GpuViews>,
        placed: Placed<'_>,
        data: &FrameData,
    ) {
        if !self.teach {
            return self.view_alone(ui, model, gpu, placed, data);
        }
        // The view and its explanation are one column of the view's width: laid out one after
        // the other in the enclosing row, the explanation would take the next view's place.
        ui.allocate_ui_with_layout(
            egui::vec2(placed.size.x, placed.size.y + EXPLANATION_ROOM),
            egui::Layout::top_down(egui::Align::Min),
            |ui| {
                ui.set_width(placed.size.x);
                self.view_alone(ui, model, gpu, placed, data);
                egui::ScrollArea::vertical()
                    .id_salt(("explanation", placed.slot))
                    .max_height(EXPLANATION_ROOM - ui.spacing().item_spacing.y)
                    .auto_shrink([false, true])
                    .show(ui, |ui| {
                        ui.add(
                            egui::Label::new(
                                RichText::new(teach::explanation(placed.view)).small(),
                            )
                            .wrap(),
                        )
                    });
            },
        );
    }

    /// The view itself, with its pointer and camera.
    fn view_alone(
        &mut self,
        ui: &mut egui::Ui,
        model: &AppModel,
        gpu: Option<&mut GpuViews>,
        placed: Placed<'_>,
        data: &FrameData,
    ) {
        let settings = self
            .views
            .entry(placed.slot)
            .or_insert_with(|| ViewSettings::new(placed.view));
        let input = data.input();
        let teach = self.teach;
        let response = view_widget::show(
            ui,
            gpu,
            settings,
            |s| {
                let mut scene = scene::build(&input, s);
                scene.draw_labels = false;
                scene
            },
            placed.size,
            teach,
            placed.caption,
        );
        self.record_rect(&format!("view:{}", placed.slot.name()), response.rect);
        if teach && response.hovered {
            ui.ctx().set_cursor_icon(egui::CursorIcon::Crosshair);
        }
        if let Some(turn) = response.turn_u {
            let [psi, theta, phi] = model.readout().euler_deg.map(f64::to_radians);
            self.send(Command::SetAttitude(Euler {
                psi,
                theta,
                phi: phi + turn,
            }));
        }
        if let Some((psi, theta)) = response.nose_to {
            let phi = model.readout().euler_deg[2].to_radians();
            self.send(Command::SetAttitude(Euler { psi, theta, phi }));
        }
    }

    /// Lays out `groups` of views as rows or columns.
    fn views(
        &mut self,
        ui: &mut egui::Ui,
        model: &AppModel,
        mut gpu: Option<&mut GpuViews>,
        data: &FrameData,
        arrangement: Arrangement,
        groups: &[Vec<Placed<'_>>],
    ) {
        let mut group = |ui: &mut egui::Ui, views: &[Placed<'_>]| {
            for &placed in views {
                self.view(ui, model, gpu.as_deref_mut(), placed, data);
            }
        };
        match arrangement {
            Arrangement::Rows { wrap } => {
                for views in groups {
                    if views.len() == 1 {
                        group(ui, views);
                    } else if wrap {
                        ui.horizontal_wrapped(|ui| group(ui, views));
                    } else {
                        ui.horizontal(|ui| group(ui, views));
                    }
                }
            }
            Arrangement::Columns => {
                ui.horizontal_top(|ui| {
                    for views in groups {
                        if views.len() == 1 {
                            group(ui, views);
                        } else {
                            ui.vertical(|ui| group(ui, views));
                        }
                    }
                });
            }
        }
    }

    /// The views of the page's layout, and what goes with them.
    pub(super) fn central(
        &mut self,
        ui: &mut egui::Ui,
        model: &AppModel,
        gpu: Option<&mut GpuViews>,
        narrow: bool,
    ) {
        let data = FrameData::of(model);
        let avail = ui.available_size();
        let w = avail.x;
        let explanation_room = if self.teach { EXPLANATION_ROOM } else { 0.0 };
        let place = |slot, view, size, caption| Placed {
            slot,
            view,
            size,
            caption,
        };
        let single = match self.view {
            AppView::Sphere => Some(View::Sphere),
            AppView::Nadir => Some(View::Nadir),
            AppView::Zenith => Some(View::Zenith),
            AppView::Overview => Some(View::Overview),
            AppView::Flight => Some(View::Flight),
            AppView::Adi => Some(View::Adi),
            AppView::Full | AppView::Compare | AppView::Threshold => None,
        };
        if let Some(view) = single {
            let h = if self.mode == UiMode::Full && narrow {
                w * 0.8
            } else {
                avail.y - explanation_room
            };
            let groups = [vec![place(Slot::Main, view, egui::vec2(w, h), "")]];
            self.views(
                ui,
                model,
                gpu,
                &data,
                Arrangement::Rows { wrap: false },
                &groups,
            );
            return;
        }
        match self.view {
            AppView::Compare => self.compare(ui, model, gpu, &data, narrow),
            AppView::Threshold => {
                let h = if narrow {
                    w * 0.8
                } else {
                    (avail.y - 90.0 - explanation_room).max(120.0)
                };
                let size = if narrow {
                    egui::vec2(w, h)
                } else {
                    egui::vec2(w / 2.0 - 4.0, h)
                };
                let groups = [vec![
                    place(Slot::Sphere, View::Sphere, size, "S with ±Θ"),
                    place(Slot::Nadir, View::Nadir, size, "p_n with ±Θ"),
                ]];
                self.views(
                    ui,
                    model,
                    gpu,
                    &data,
                    Arrangement::Rows { wrap: true },
                    &groups,
                );
                ui.horizontal_wrapped(|ui| {
                    charts::threshold_slider(ui, model, self);
                    let r = model.readout();
                    ui.label(format!(
                        "chart {} · error vs quaternion {:.1e} rad",
                        r.chart, r.shadow_error
                    ));
                });
                if self.mode != UiMode::Full {
                    plots::plot(ui, model, PlotKind::Error, 80.0);
                }
            }
            _ if narrow => {
                let half = egui::vec2(w / 2.0 - 4.0, w / 2.0);
                let groups = [
                    vec![place(
                        Slot::Main,
                        View::Flight,
                        egui::vec2(w, w * 0.72),
                        "flight",
                    )],
                    vec![place(
                        Slot::Sphere,
                        View::Sphere,
                        egui::vec2(w, w * 0.8),
                        "sphere S",
                    )],
                    vec![
                        place(Slot::Nadir, View::Nadir, half, "nadir p_n"),
                        place(Slot::Zenith, View::Zenith, half, "zenith p_z"),
                    ],
                ];
                self.views(
                    ui,
                    model,
                    gpu,
                    &data,
                    Arrangement::Rows { wrap: false },
                    &groups,
                );
            }
            _ => {
                let h = avail.y - explanation_room;
                let side_w = (w * 0.36).clamp(160.0, 520.0);
                // Three views stacked, each with its explanation's room under it in teach mode.
                let each = egui::vec2(side_w, avail.y / 3.0 - 6.0 - explanation_room);
                let groups = [
                    vec![place(
                        Slot::Main,
                        View::Flight,
                        egui::vec2(w - side_w - ui.spacing().item_spacing.x, h),
                        "flight",
                    )],
                    vec![
                        place(Slot::Sphere, View::Sphere, each, "sphere S"),
                        place(Slot::Nadir, View::Nadir, each, "nadir plane p_n"),
                        place(Slot::Zenith, View::Zenith, each, "zenith plane p_z"),
                    ],
                ];
                self.views(ui, model, gpu, &data, Arrangement::Columns, &groups);
            }
        }
    }

    fn compare(
        &mut self,
        ui: &mut egui::Ui,
        model: &AppModel,
        mut gpu: Option<&mut GpuViews>,
        data: &FrameData,
        narrow: bool,
    ) {
        let avail = ui.available_size();
        let twin = FrameData::of_twin(model);
        let col = if narrow { avail.x } else { avail.x / 2.0 - 6.0 };
        let explanation_room = if self.teach { EXPLANATION_ROOM } else { 0.0 };
        let h = if narrow {
            col * 0.7
        } else {
            (avail.y - 200.0 - explanation_room).max(140.0)
        };
        let scheme = model.settings().scheme.name();
        let extended_caption = format!("extended Euler ({scheme})");
        // Side by side, or stacked on a phone (a wrapping row cannot wrap whole columns).
        let layout = if narrow {
            egui::Layout::top_down(egui::Align::Min)
        } else {
            egui::Layout::left_to_right(egui::Align::Min)
        };
        ui.with_layout(layout, |ui| {
            ui.vertical(|ui| {
                ui.set_width(col);
                let placed = Placed {
                    slot: Slot::CompareExtended,
                    view: View::Sphere,
                    size: egui::vec2(col, h),
                    caption: &extended_caption,
                };
                self.view(ui, model, gpu.as_deref_mut(), placed, data);
                readouts::compact(ui, &model.readout());
            });
            ui.vertical(|ui| {
                ui.set_width(col);
                if let Some(twin) = &twin {
                    let placed = Placed {
                        slot: Slot::CompareEuler,
                        view: View::Sphere,
                        size: egui::vec2(col, h),
                        caption: "plain Euler angles",
                    };
                    self.view(ui, model, gpu, placed, twin);
                }
                if let Some(r) = model.twin_readout() {
                    readouts::compact(ui, &r);
                }
            });
        });
        let main = model.readout();
        let line = match (model.twin_readout(), model.divergence()) {
            (Some(t), Some(d)) => format!(
                "error vs quaternion: extended {:.2e} rad, plain Euler {:.2e} rad · the two runs differ by {:.3e} rad ({:.4}°) · step {:.4} s",
                main.shadow_error,
                t.shadow_error,
                d,
                d.to_degrees(),
                model.sim().config().dt
            ),
            _ => "compare mode is off".into(),
        };
        ui.label(line);
        if self.mode != UiMode::Full {
            ui.horizontal(|ui| {
                for figure in [Figure::Hammerhead, Figure::VerticalRoll, Figure::Loop] {
                    if ui.button(flight::figure_title(figure)).clicked() {
                        self.send(Command::StartFigure(figure));
                    }
                }
            });
            plots::plot(
                ui,
                model,
                PlotKind::Error,
                (ui.available_height() - 8.0).max(80.0),
            );
        }
    }
}
