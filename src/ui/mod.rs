//! The user interface: the views and panels over an [`AppModel`], laid out for the page's view
//! and UI mode, readable at 1280×720 and on a 390-pixel-wide phone (the panels collapse).
//!
//! One frame ([`Workbench::ui`]): the keys become commands and the stick moves the controls;
//! the model advances once; the layout reads the model, never changing it, while every panel
//! and view queues what the user asked as a [`Command`]; after the layout the commands are
//! applied, so they show from the next frame on. Each panel is a small module with one
//! `…_panel(ui, model, bench)` function; this module owns the UI state ([`Workbench`]), the
//! view slots and the layout.

pub mod atlas;
pub mod charts;
pub mod flight;
#[cfg(not(target_arch = "wasm32"))]
pub mod headless;
pub mod keys;
pub mod plots;
pub mod readouts;
pub mod teach;
pub mod time;
pub mod view_widget;

use std::collections::HashMap;

use eframe::egui::{self, Color32, RichText};
use nalgebra::{Matrix3, Vector2, Vector3};

use crate::app_model::{AppModel, Command};
use crate::attitude::{Chart, Euler};
use crate::autopilot::Figure;
use crate::options::{AppOptions, AppView, Notice, UiMode};
use crate::scene::{self, SceneInput, View, ViewSettings};
use crate::sim::Sample;
use atlas::GpuViews;
use plots::PlotKind;

/// Below this width (points) the side panel folds away and the views stack.
const NARROW: f32 = 720.0;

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
struct Placed<'a> {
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
struct FrameData {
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
            ..Self::moment(model.shown(), model)
        }
    }

    /// The compare twin's moment (no trails: its view is the sphere alone).
    fn of_twin(model: &AppModel) -> Option<Self> {
        Some(Self::moment(model.twin_shown()?, model))
    }

    fn moment(sample: &Sample, model: &AppModel) -> Self {
        Self {
            earth_from_body: sample.state.attitude.earth_from_body(),
            chart: sample.chart,
            threshold: model.sim().config().switching.threshold(),
            trail_nadir: vec![],
            trail_zenith: vec![],
            position_ned: sample.state.position_ned,
            flight_path: vec![],
        }
    }

    fn input(&self) -> SceneInput<'_> {
        SceneInput::still(self.earth_from_body, self.chart, self.threshold)
            .with_trails(&self.trail_nadir, &self.trail_zenith)
            .with_flight(self.position_ned, &self.flight_path)
    }
}

/// The UI's own state (what is open, where the cameras are), apart from the model.
pub struct Workbench {
    pub view: AppView,
    pub mode: UiMode,
    pub notices: Vec<Notice>,
    /// The last refused command (a settings change the model would not take).
    pub error: Option<String>,
    pub panels_open: Option<bool>,
    pub help_open: bool,
    pub teach: bool,
    pub plot_kind: PlotKind,
    views: HashMap<Slot, ViewSettings>,
    stick: keys::Stick,
    /// What the user asked this frame, applied after the layout.
    commands: Vec<Command>,
    /// Where named widgets were drawn last frame (the browser tests click them).
    pub rects: HashMap<String, egui::Rect>,
}

impl Workbench {
    pub fn new(options: &AppOptions, notices: Vec<Notice>) -> Self {
        Self {
            view: options.view,
            mode: options.ui,
            notices,
            error: None,
            panels_open: None,
            help_open: false,
            teach: false,
            plot_kind: if matches!(options.view, AppView::Compare | AppView::Threshold) {
                PlotKind::Error
            } else {
                PlotKind::Angles
            },
            views: HashMap::new(),
            stick: keys::Stick::default(),
            commands: Vec::new(),
            rects: HashMap::new(),
        }
    }

    /// The camera settings of one view slot, once it has drawn.
    pub fn view_settings(&self, slot: Slot) -> Option<&ViewSettings> {
        self.views.get(&slot)
    }

    pub fn record_rect(&mut self, name: &str, rect: egui::Rect) {
        self.rects.insert(name.to_string(), rect);
    }

    /// Queues `command` for the end of the frame's layout.
    pub fn send(&mut self, command: Command) {
        self.commands.push(command);
    }

    /// Applies the queued commands in order. A refused one is kept in [`Workbench::error`]; a
    /// settings change that is taken clears it.
    pub fn apply_commands(&mut self, model: &mut AppModel) {
        for command in std::mem::take(&mut self.commands) {
            let is_settings = matches!(command, Command::Apply(_));
            match model.execute(command) {
                Ok(()) if is_settings => self.error = None,
                Ok(()) => {}
                Err(e) => self.error = Some(e.to_string()),
            }
        }
    }

    /// One frame: the keys, the model's step, the layout, then what the user asked.
    pub fn ui(
        &mut self,
        ui: &mut egui::Ui,
        model: &mut AppModel,
        gpu: Option<&mut GpuViews>,
        dt: f64,
    ) {
        self.rects.clear();
        self.read_keys(ui.ctx(), model, dt);
        model.advance(dt);
        self.layout(ui, model, gpu);
        if !self.commands.is_empty() {
            self.apply_commands(model);
            // Show what changed even when the simulation is paused.
            ui.ctx().request_repaint();
        }
    }

    /// Lays out every panel and view for the UI mode, reading the model.
    fn layout(&mut self, ui: &mut egui::Ui, model: &AppModel, mut gpu: Option<&mut GpuViews>) {
        let narrow = ui.available_width() < NARROW;
        let panels_open = *self.panels_open.get_or_insert(!narrow);
        match self.mode {
            UiMode::Full => {
                egui::Panel::top("top").show(ui, |ui| self.top_bar(ui, model, narrow));
                if panels_open {
                    let panel = if narrow {
                        egui::Panel::top("controls narrow").resizable(false)
                    } else {
                        egui::Panel::left("controls")
                            .resizable(true)
                            .default_size(330.0)
                    };
                    panel.show(ui, |ui| {
                        egui::ScrollArea::vertical()
                            .max_height(if narrow { 300.0 } else { f32::INFINITY })
                            .show(ui, |ui| self.side_panel(ui, model));
                    });
                }
                if !narrow {
                    let plots = egui::Panel::bottom("plots")
                        .resizable(true)
                        .default_size(230.0)
                        .show(ui, |ui| {
                            plots::plots_panel(ui, model, &mut self.plot_kind, None)
                        });
                    self.record_rect("plots", plots.response.rect);
                }
                egui::CentralPanel::no_frame().show(ui, |ui| {
                    egui::ScrollArea::vertical().show(ui, |ui| {
                        self.central(ui, model, gpu.as_deref_mut(), narrow);
                        if narrow {
                            plots::plots_panel(ui, model, &mut self.plot_kind, Some(160.0));
                        }
                    });
                });
            }
            UiMode::Minimal | UiMode::None => {
                egui::CentralPanel::no_frame().show(ui, |ui| {
                    let rect = ui.max_rect();
                    self.central(ui, model, gpu, narrow);
                    if self.mode == UiMode::Minimal {
                        let mut overlay =
                            ui.new_child(egui::UiBuilder::new().max_rect(rect.shrink(6.0)).layout(
                                egui::Layout::left_to_right(egui::Align::Min).with_main_wrap(true),
                            ));
                        self.minimal_overlay(&mut overlay, model);
                    }
                });
            }
        }
        self.notices_overlay(ui.ctx());
        if self.help_open {
            self.help_window(ui.ctx());
        }
    }

    /// The shortcut keys become commands (applied with the layout's); the stick moves the
    /// controls now, before the step, so a held key flies without a frame's delay.
    fn read_keys(&mut self, ctx: &egui::Context, model: &mut AppModel, dt: f64) {
        let s = keys::shortcuts(ctx);
        if s.toggle_pause {
            self.send(Command::TogglePause);
        }
        if s.step {
            self.send(Command::SingleStep);
        }
        if s.reset {
            self.send(Command::Reset);
        }
        if s.help {
            self.help_open = !self.help_open;
        }
        if let Some(i) = s.figure {
            self.send(Command::StartFigure(Figure::ALL[i]));
        }
        let was_active = self.stick.active;
        let (stick, throttle) = self.stick.update(ctx, dt);
        // A held key takes the controls from a figure; the stick springing back after a
        // release only moves the controls of a manual flight (not a figure just started).
        let manual = model.sim().maneuver().is_none();
        if self.stick.held || ((self.stick.active || was_active) && manual) {
            model.fly_manual(stick, throttle);
        }
    }

    fn top_bar(&mut self, ui: &mut egui::Ui, model: &AppModel, narrow: bool) {
        ui.horizontal_wrapped(|ui| {
            ui.label(RichText::new("stereoflight").strong().size(16.0));
            let open = self.panels_open.unwrap_or(!narrow);
            if ui
                .selectable_label(open, "Panels")
                .on_hover_text("Show or hide the control panels")
                .clicked()
            {
                self.panels_open = Some(!open);
            }
            ui.separator();
            let r = model.readout();
            let indicator = ui.horizontal(|ui| readouts::chart_indicator(ui, r.chart));
            self.record_rect("chart-indicator", indicator.response.rect);
            ui.separator();
            time::time_bar(ui, model, self);
            ui.separator();
            if ui.selectable_label(self.teach, "Teach").clicked() {
                self.teach = !self.teach;
                if self.teach {
                    self.send(Command::Pause);
                }
            }
            if ui.button("?").on_hover_text("Keys (H)").clicked() {
                self.help_open = !self.help_open;
            }
        });
    }

    fn side_panel(&mut self, ui: &mut egui::Ui, model: &AppModel) {
        egui::CollapsingHeader::new("Figures")
            .default_open(true)
            .show(ui, |ui| flight::figures_panel(ui, model, self));
        egui::CollapsingHeader::new("Attitude")
            .default_open(true)
            .show(ui, |ui| readouts::attitude_panel(ui, model));
        egui::CollapsingHeader::new("Charts")
            .default_open(true)
            .show(ui, |ui| charts::charts_panel(ui, model, self));
        egui::CollapsingHeader::new("Switch log")
            .default_open(true)
            .show(ui, |ui| readouts::switch_log(ui, model));
        egui::CollapsingHeader::new("Flight")
            .default_open(true)
            .show(ui, |ui| flight::flight_panel(ui, model, self));
        egui::CollapsingHeader::new("Teach")
            .default_open(self.teach)
            .open(self.teach.then_some(true))
            .show(ui, |ui| {
                ui.checkbox(&mut self.teach, "teach mode");
                teach::teach_panel(ui, model, self);
            });
        if let Some(e) = &self.error {
            ui.colored_label(Color32::from_rgb(255, 140, 110), e);
        }
    }

    fn minimal_overlay(&mut self, ui: &mut egui::Ui, model: &AppModel) {
        let r = model.readout();
        egui::Frame::new()
            .fill(Color32::from_black_alpha(150))
            .corner_radius(6.0)
            .inner_margin(6.0)
            .show(ui, |ui| {
                ui.horizontal(|ui| {
                    readouts::chart_indicator(ui, r.chart);
                    time::play_pause(ui, model, self);
                    let e = r.euler_deg;
                    ui.label(
                        RichText::new(format!("ψ {:+.1}° θ {:+.1}° φ {:+.1}°", e[0], e[1], e[2]))
                            .monospace()
                            .color(Color32::from_gray(230)),
                    );
                    if let Some((name, _)) = model.sim().maneuver() {
                        ui.label(
                            RichText::new(format!("{name}: {}", r.phase))
                                .color(Color32::from_gray(200)),
                        );
                    }
                });
            });
    }

    fn notices_overlay(&mut self, ctx: &egui::Context) {
        if self.notices.is_empty() {
            return;
        }
        let mut dismiss = false;
        egui::Area::new(egui::Id::unique("notices"))
            .anchor(egui::Align2::CENTER_TOP, egui::vec2(0.0, 40.0))
            .order(egui::Order::Foreground)
            .show(ctx, |ui| {
                egui::Frame::popup(ui.style())
                    .fill(Color32::from_rgb(90, 50, 20))
                    .show(ui, |ui| {
                        ui.set_max_width(520.0);
                        for n in &self.notices {
                            ui.label(
                                RichText::new(format!("{}: {}", n.key, n.message))
                                    .color(Color32::from_rgb(255, 225, 190)),
                            );
                        }
                        dismiss = ui.button("OK").clicked();
                    });
            });
        if dismiss {
            self.notices.clear();
        }
    }

    fn help_window(&mut self, ctx: &egui::Context) {
        let mut open = true;
        egui::Window::new("Keys")
            .open(&mut open)
            .collapsible(false)
            .resizable(false)
            .anchor(egui::Align2::CENTER_CENTER, egui::vec2(0.0, 0.0))
            .show(ctx, |ui| {
                egui::Grid::new("keys").striped(true).show(ui, |ui| {
                    for (key, what) in keys::HELP {
                        ui.label(RichText::new(key).monospace().strong());
                        ui.label(what);
                        ui.end_row();
                    }
                });
                ui.label("Click a view first so the page has the keyboard.");
            });
        self.help_open = open;
    }

    /// One view of the model, in its slot.
    fn view(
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
        if self.teach {
            ui.label(RichText::new(teach::explanation(placed.view)).small());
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
    fn central(
        &mut self,
        ui: &mut egui::Ui,
        model: &AppModel,
        gpu: Option<&mut GpuViews>,
        narrow: bool,
    ) {
        let data = FrameData::of(model);
        let avail = ui.available_size();
        let w = avail.x;
        let explanation_room = if self.teach { 40.0 } else { 0.0 };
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
                    (avail.y - 90.0).max(120.0)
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
                let each = egui::vec2(side_w, h / 3.0 - 6.0 - explanation_room);
                let groups = [
                    vec![place(
                        Slot::Main,
                        View::Flight,
                        egui::vec2(w - side_w - 6.0, h),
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
        let h = if narrow {
            col * 0.7
        } else {
            (avail.y - 200.0).max(140.0)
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
