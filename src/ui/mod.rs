//! The user interface: the views and panels over a [`Lab`], laid out for the page's view and
//! UI mode, readable at 1280×720 and on a 390-pixel-wide phone (the panels collapse).
//!
//! Each panel is a small module with one `…_panel(ui, lab, …)` function; this module owns the
//! UI state ([`Workbench`]) and the layout.

pub mod charts;
pub mod flight;
pub mod keys;
pub mod plots;
pub mod readouts;
pub mod teach;
pub mod time;
pub mod viewport;

use std::collections::HashMap;

use eframe::egui::{self, Color32, RichText};
use nalgebra::{Matrix3, Vector2, Vector3};

use crate::attitude::{Chart, Euler};
use crate::autopilot::Figure;
use crate::lab::{Lab, LabSettings};
use crate::options::{AppOptions, AppView, Notice, UiMode};
use crate::scene::{self, SceneInput, View, ViewSettings};
use crate::sim::Sample;
use plots::PlotKind;
use viewport::GpuViews;

/// Below this width (points) the side panel folds away and the views stack.
const NARROW: f32 = 720.0;

/// What one view needs from the lab this frame (owned, so the lab can change meanwhile).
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
    /// The lab's shown moment, with its trails and path.
    fn of(lab: &Lab) -> Self {
        let (trail_nadir, trail_zenith) = lab.trails();
        Self {
            trail_nadir,
            trail_zenith,
            flight_path: lab.flight_path(),
            ..Self::moment(lab.shown(), lab)
        }
    }

    /// The compare twin's moment (no trails: its view is the sphere alone).
    fn of_twin(lab: &Lab) -> Option<Self> {
        Some(Self::moment(lab.twin_shown()?, lab))
    }

    fn moment(sample: &Sample, lab: &Lab) -> Self {
        Self {
            earth_from_body: sample.state.attitude.earth_from_body(),
            chart: sample.chart,
            threshold: lab.sim().config().switching.threshold(),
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

/// The UI's own state (what is open, where the cameras are), apart from the lab.
pub struct Workbench {
    pub view: AppView,
    pub mode: UiMode,
    pub notices: Vec<Notice>,
    /// The last refused settings change.
    pub error: Option<String>,
    pub panels_open: Option<bool>,
    pub help_open: bool,
    pub teach: bool,
    pub plot_kind: PlotKind,
    views: HashMap<&'static str, ViewSettings>,
    stick: keys::Stick,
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
            rects: HashMap::new(),
        }
    }

    /// The camera settings of one view slot ("main", "sphere", "nadir", …), once it has drawn.
    pub fn view_settings(&self, slot: &str) -> Option<&ViewSettings> {
        self.views.get(slot)
    }

    pub fn record_rect(&mut self, name: &str, rect: egui::Rect) {
        self.rects.insert(name.to_string(), rect);
    }

    /// Applies settings, keeping the refusal to show it.
    pub fn apply(&mut self, lab: &mut Lab, settings: LabSettings) {
        self.error = lab.apply(settings).err().map(|e| e.to_string());
    }

    /// Keys, then the clock, then the layout.
    pub fn ui(
        &mut self,
        ui: &mut egui::Ui,
        lab: &mut Lab,
        mut gpu: Option<&mut GpuViews>,
        dt: f64,
    ) {
        self.rects.clear();
        self.handle_keys(ui.ctx(), lab, dt);
        lab.advance(dt);
        let narrow = ui.available_width() < NARROW;
        let panels_open = *self.panels_open.get_or_insert(!narrow);
        match self.mode {
            UiMode::Full => {
                egui::Panel::top("top").show(ui, |ui| self.top_bar(ui, lab, narrow));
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
                            .show(ui, |ui| self.side_panel(ui, lab));
                    });
                }
                if !narrow {
                    let plots = egui::Panel::bottom("plots")
                        .resizable(true)
                        .default_size(230.0)
                        .show(ui, |ui| {
                            plots::plots_panel(ui, lab, &mut self.plot_kind, None)
                        });
                    self.record_rect("plots", plots.response.rect);
                }
                egui::CentralPanel::no_frame().show(ui, |ui| {
                    egui::ScrollArea::vertical().show(ui, |ui| {
                        self.central(ui, lab, gpu.as_deref_mut(), narrow);
                        if narrow {
                            plots::plots_panel(ui, lab, &mut self.plot_kind, Some(160.0));
                        }
                    });
                });
            }
            UiMode::Minimal | UiMode::None => {
                egui::CentralPanel::no_frame().show(ui, |ui| {
                    let rect = ui.max_rect();
                    self.central(ui, lab, gpu, narrow);
                    if self.mode == UiMode::Minimal {
                        let mut overlay =
                            ui.new_child(egui::UiBuilder::new().max_rect(rect.shrink(6.0)).layout(
                                egui::Layout::left_to_right(egui::Align::Min).with_main_wrap(true),
                            ));
                        self.minimal_overlay(&mut overlay, lab);
                    }
                });
            }
        }
        self.notices_overlay(ui.ctx());
        if self.help_open {
            self.help_window(ui.ctx());
        }
    }

    fn handle_keys(&mut self, ctx: &egui::Context, lab: &mut Lab, dt: f64) {
        let s = keys::shortcuts(ctx);
        if s.toggle_pause {
            if lab.paused() {
                lab.play();
            } else {
                lab.pause();
            }
        }
        if s.step {
            lab.single_step();
        }
        if s.reset {
            lab.reset();
        }
        if s.help {
            self.help_open = !self.help_open;
        }
        if let Some(i) = s.figure {
            lab.start_figure(Figure::ALL[i]);
            lab.play();
        }
        let was_active = self.stick.active;
        let (stick, throttle) = self.stick.update(ctx, dt);
        // A held key takes the controls from a figure; the stick springing back after a
        // release only moves the controls of a manual flight (not a figure just started).
        let manual = lab.sim().maneuver().is_none();
        if self.stick.held || ((self.stick.active || was_active) && manual) {
            lab.fly_manual(stick, throttle);
        }
    }

    fn top_bar(&mut self, ui: &mut egui::Ui, lab: &mut Lab, narrow: bool) {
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
            let r = lab.readout();
            let indicator = ui.horizontal(|ui| readouts::chart_indicator(ui, r.chart));
            self.record_rect("chart-indicator", indicator.response.rect);
            ui.separator();
            time::time_bar(ui, lab, self);
            ui.separator();
            if ui.selectable_label(self.teach, "Teach").clicked() {
                self.teach = !self.teach;
                if self.teach {
                    lab.pause();
                }
            }
            if ui.button("?").on_hover_text("Keys (H)").clicked() {
                self.help_open = !self.help_open;
            }
        });
    }

    fn side_panel(&mut self, ui: &mut egui::Ui, lab: &mut Lab) {
        egui::CollapsingHeader::new("Figures")
            .default_open(true)
            .show(ui, |ui| flight::figures_panel(ui, lab, self));
        egui::CollapsingHeader::new("Attitude")
            .default_open(true)
            .show(ui, |ui| readouts::attitude_panel(ui, lab));
        egui::CollapsingHeader::new("Charts")
            .default_open(true)
            .show(ui, |ui| charts::charts_panel(ui, lab, self));
        egui::CollapsingHeader::new("Switch log")
            .default_open(true)
            .show(ui, |ui| readouts::switch_log(ui, lab));
        egui::CollapsingHeader::new("Flight")
            .default_open(true)
            .show(ui, |ui| flight::flight_panel(ui, lab, self));
        egui::CollapsingHeader::new("Teach")
            .default_open(self.teach)
            .open(self.teach.then_some(true))
            .show(ui, |ui| {
                ui.checkbox(&mut self.teach, "teach mode");
                teach::teach_panel(ui, lab);
            });
        if let Some(e) = &self.error {
            ui.colored_label(Color32::from_rgb(255, 140, 110), e);
        }
    }

    fn minimal_overlay(&mut self, ui: &mut egui::Ui, lab: &mut Lab) {
        let r = lab.readout();
        egui::Frame::new()
            .fill(Color32::from_black_alpha(150))
            .corner_radius(6.0)
            .inner_margin(6.0)
            .show(ui, |ui| {
                ui.horizontal(|ui| {
                    readouts::chart_indicator(ui, r.chart);
                    time::play_pause(ui, lab, self);
                    let e = r.euler_deg;
                    ui.label(
                        RichText::new(format!("ψ {:+.1}° θ {:+.1}° φ {:+.1}°", e[0], e[1], e[2]))
                            .monospace()
                            .color(Color32::from_gray(230)),
                    );
                    if let Some((name, _)) = lab.sim().maneuver() {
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

    /// One view of the lab at `size`.
    #[allow(clippy::too_many_arguments)]
    fn view(
        &mut self,
        ui: &mut egui::Ui,
        lab: &mut Lab,
        gpu: Option<&mut GpuViews>,
        slot: &'static str,
        view: View,
        data: &FrameData,
        size: egui::Vec2,
        caption: &str,
    ) {
        let settings = self
            .views
            .entry(slot)
            .or_insert_with(|| ViewSettings::new(view));
        let input = data.input();
        let teach = self.teach;
        let response = viewport::show(
            ui,
            gpu,
            settings,
            |s| {
                let mut scene = scene::build(&input, s);
                scene.draw_labels = false;
                scene
            },
            size,
            teach,
            caption,
        );
        self.record_rect(&format!("view:{slot}"), response.rect);
        if teach && response.hovered {
            ui.ctx().set_cursor_icon(egui::CursorIcon::Crosshair);
        }
        if let Some(turn) = response.turn_u {
            let [psi, theta, phi] = lab.readout().euler_deg.map(f64::to_radians);
            lab.pause();
            lab.set_attitude(Euler {
                psi,
                theta,
                phi: phi + turn,
            });
        }
        if let Some((psi, theta)) = response.nose_to {
            let phi = lab.readout().euler_deg[2].to_radians();
            lab.pause();
            lab.set_attitude(Euler { psi, theta, phi });
        }
        if self.teach {
            ui.label(RichText::new(teach::explanation(view)).small());
        }
    }

    fn central(
        &mut self,
        ui: &mut egui::Ui,
        lab: &mut Lab,
        mut gpu: Option<&mut GpuViews>,
        narrow: bool,
    ) {
        let data = FrameData::of(lab);
        let avail = ui.available_size();
        let w = avail.x;
        let explanation_room = if self.teach { 40.0 } else { 0.0 };
        let single = |view| match view {
            AppView::Sphere => Some(View::Sphere),
            AppView::Nadir => Some(View::Nadir),
            AppView::Zenith => Some(View::Zenith),
            AppView::Overview => Some(View::Overview),
            AppView::Flight => Some(View::Flight),
            _ => None,
        };
        if let Some(view) = single(self.view) {
            let h = if self.mode == UiMode::Full && narrow {
                w * 0.8
            } else {
                avail.y - explanation_room
            };
            self.view(ui, lab, gpu, "main", view, &data, egui::vec2(w, h), "");
            return;
        }
        match self.view {
            AppView::Compare => self.compare(ui, lab, gpu, &data, narrow),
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
                ui.horizontal_wrapped(|ui| {
                    self.view(
                        ui,
                        lab,
                        gpu.as_deref_mut(),
                        "sphere",
                        View::Sphere,
                        &data,
                        size,
                        "S with ±Θ",
                    );
                    self.view(
                        ui,
                        lab,
                        gpu.as_deref_mut(),
                        "nadir",
                        View::Nadir,
                        &data,
                        size,
                        "p_n with ±Θ",
                    );
                });
                ui.horizontal_wrapped(|ui| {
                    charts::threshold_slider(ui, lab, self);
                    let r = lab.readout();
                    ui.label(format!(
                        "chart {} · error vs quaternion {:.1e} rad",
                        r.chart, r.shadow_error
                    ));
                });
                if self.mode != UiMode::Full {
                    plots::plot(ui, lab, PlotKind::Error, 80.0);
                }
            }
            _ => {
                if narrow {
                    let size = egui::vec2(w, w * 0.72);
                    self.view(
                        ui,
                        lab,
                        gpu.as_deref_mut(),
                        "main",
                        View::Flight,
                        &data,
                        size,
                        "flight",
                    );
                    let small = egui::vec2(w, w * 0.8);
                    self.view(
                        ui,
                        lab,
                        gpu.as_deref_mut(),
                        "sphere",
                        View::Sphere,
                        &data,
                        small,
                        "sphere S",
                    );
                    let half = egui::vec2(w / 2.0 - 4.0, w / 2.0);
                    ui.horizontal(|ui| {
                        self.view(
                            ui,
                            lab,
                            gpu.as_deref_mut(),
                            "nadir",
                            View::Nadir,
                            &data,
                            half,
                            "nadir p_n",
                        );
                        self.view(
                            ui,
                            lab,
                            gpu.as_deref_mut(),
                            "zenith",
                            View::Zenith,
                            &data,
                            half,
                            "zenith p_z",
                        );
                    });
                } else {
                    let h = avail.y - explanation_room;
                    let side_w = (w * 0.36).clamp(160.0, 520.0);
                    let main = egui::vec2(w - side_w - 6.0, h);
                    ui.horizontal_top(|ui| {
                        self.view(
                            ui,
                            lab,
                            gpu.as_deref_mut(),
                            "main",
                            View::Flight,
                            &data,
                            main,
                            "flight",
                        );
                        ui.vertical(|ui| {
                            let each = egui::vec2(side_w, h / 3.0 - 6.0 - explanation_room);
                            self.view(
                                ui,
                                lab,
                                gpu.as_deref_mut(),
                                "sphere",
                                View::Sphere,
                                &data,
                                each,
                                "sphere S",
                            );
                            self.view(
                                ui,
                                lab,
                                gpu.as_deref_mut(),
                                "nadir",
                                View::Nadir,
                                &data,
                                each,
                                "nadir plane p_n",
                            );
                            self.view(
                                ui,
                                lab,
                                gpu,
                                "zenith",
                                View::Zenith,
                                &data,
                                each,
                                "zenith plane p_z",
                            );
                        });
                    });
                }
            }
        }
    }

    fn compare(
        &mut self,
        ui: &mut egui::Ui,
        lab: &mut Lab,
        mut gpu: Option<&mut GpuViews>,
        data: &FrameData,
        narrow: bool,
    ) {
        let avail = ui.available_size();
        let twin = FrameData::of_twin(lab);
        let col = if narrow { avail.x } else { avail.x / 2.0 - 6.0 };
        let h = if narrow {
            col * 0.7
        } else {
            (avail.y - 200.0).max(140.0)
        };
        let scheme = lab.settings().scheme.name();
        // Side by side, or stacked on a phone (a wrapping row cannot wrap whole columns).
        let layout = if narrow {
            egui::Layout::top_down(egui::Align::Min)
        } else {
            egui::Layout::left_to_right(egui::Align::Min)
        };
        ui.with_layout(layout, |ui| {
            ui.vertical(|ui| {
                ui.set_width(col);
                self.view(
                    ui,
                    lab,
                    gpu.as_deref_mut(),
                    "compare extended",
                    View::Sphere,
                    data,
                    egui::vec2(col, h),
                    &format!("extended Euler ({scheme})"),
                );
                readouts::compact(ui, &lab.readout());
            });
            ui.vertical(|ui| {
                ui.set_width(col);
                if let Some(twin) = &twin {
                    self.view(
                        ui,
                        lab,
                        gpu,
                        "compare euler",
                        View::Sphere,
                        twin,
                        egui::vec2(col, h),
                        "plain Euler angles",
                    );
                }
                if let Some(r) = lab.twin_readout() {
                    readouts::compact(ui, &r);
                }
            });
        });
        let main = lab.readout();
        let line = match (lab.twin_readout(), lab.divergence()) {
            (Some(t), Some(d)) => format!(
                "error vs quaternion: extended {:.2e} rad, plain Euler {:.2e} rad · the two runs differ by {:.3e} rad ({:.4}°) · step {:.4} s",
                main.shadow_error,
                t.shadow_error,
                d,
                d.to_degrees(),
                lab.sim().config().dt
            ),
            _ => "compare mode is off".into(),
        };
        ui.label(line);
        if self.mode != UiMode::Full {
            ui.horizontal(|ui| {
                for figure in [Figure::Hammerhead, Figure::VerticalRoll, Figure::Loop] {
                    if ui.button(flight::figure_title(figure)).clicked() {
                        lab.start_figure(figure);
                        lab.play();
                    }
                }
            });
            plots::plot(
                ui,
                lab,
                PlotKind::Error,
                (ui.available_height() - 8.0).max(80.0),
            );
        }
    }
}
