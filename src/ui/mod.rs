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
pub mod controls;
pub mod egui_settings;
pub mod flight;
mod fonts;
pub mod gamepad;
#[cfg(not(target_arch = "wasm32"))]
pub mod headless;
pub mod input_panel;
pub mod keys;
mod layout;
pub mod lessons_panel;
pub mod live_panel;
pub mod log_panel;
pub mod outbox;
mod overlays;
pub mod plots;
pub mod readouts;
pub mod save_file;
pub mod saved_settings;
pub mod snapshot;
pub mod teach;
pub mod time;
pub mod touch_controls;
pub mod view_widget;

use std::collections::HashMap;

use eframe::egui::{self, Color32, RichText};

use crate::aircraft::ControlInputs;
use crate::app_model::{AppModel, Command};
use crate::autopilot::Figure;
use crate::input_mapping::ButtonAction;
use crate::notice::Notice;
use crate::options::{AppOptions, AppView, UiMode};
use crate::scene::ViewSettings;
use atlas::GpuViews;
pub use layout::Slot;
pub use outbox::SnapshotFor;
use plots::PlotKind;

/// Below this width (points) the side panel folds away and the views stack.
const NARROW: f32 = 720.0;

/// The strip at the right of a phone's column of views, where a finger scrolls the page (a
/// swipe on a view turns or slides the view): the scroll bar is drawn in it.
const SCROLL_GUTTER: f32 = 36.0;

/// The least height of the main view on screen that the touch controls are drawn over.
const TOUCH_CONTROLS_MIN_HEIGHT: f32 = 150.0;

/// The height (points) under each view that teach mode gives its explanation: two or three
/// lines of small text, the rest scrolls.
pub const EXPLANATION_ROOM: f32 = 40.0;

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
    /// The keyboard's stick, the gamepads and the touch controls.
    pub controls: controls::Controls,
    /// What the user asked this frame, applied after the layout.
    commands: Vec<Command>,
    /// Where named widgets were drawn last frame (the browser tests click them).
    pub rects: HashMap<String, egui::Rect>,
    /// Logs the file picker or the page delivered, opened at the next frame.
    pub log_inbox: log_panel::LogInbox,
    /// The Live panel's address field.
    pub connect: live_panel::ConnectForm,
    /// What the app hands out: saved files, copied links, pictures of the views.
    pub outbox: outbox::Outbox,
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
            controls: controls::Controls::default(),
            commands: Vec::new(),
            rects: HashMap::new(),
            log_inbox: log_panel::LogInbox::default(),
            connect: live_panel::ConnectForm::default(),
            outbox: outbox::Outbox::default(),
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
        self.take_logs(ui.ctx());
        self.read_keys(ui.ctx(), model, dt);
        model.advance(dt);
        if model.lessons().holding() {
            // A goal's hold runs on frames, which a paused flight does not otherwise ask for.
            ui.ctx().request_repaint();
        }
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
                    // On a phone the panels open as a strip of almost half the screen (a
                    // scroll area alone is as short as egui's minimum, 64 points).
                    let strip = (ui.available_height() * 0.45).clamp(120.0, 360.0);
                    panel.show(ui, |ui| {
                        self.pinned_goal(ui, model);
                        egui::ScrollArea::vertical()
                            .max_height(if narrow { strip } else { f32::INFINITY })
                            .min_scrolled_height(if narrow { strip } else { 64.0 })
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
                let central = egui::CentralPanel::no_frame().show(ui, |ui| {
                    if narrow {
                        self.narrow_column(ui, model, gpu.as_deref_mut());
                    } else {
                        egui::ScrollArea::vertical().show(ui, |ui| {
                            self.central(ui, model, gpu.as_deref_mut(), narrow);
                        });
                    }
                });
                self.record_rect("central", central.response.rect);
            }
            UiMode::Minimal | UiMode::None => {
                let central = egui::CentralPanel::no_frame().show(ui, |ui| {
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
                self.record_rect("central", central.response.rect);
            }
        }
        if model.replay().is_none() && !self.help_open {
            // The controls lie over the part of the main view that is on screen, below the top
            // bar and the panels; a view mostly scrolled away has none, and the keys' window,
            // read rather than flown through, hides them.
            let central = self.rects.get("central").copied();
            let view = self
                .rects
                .get("view:main")
                .copied()
                .map(|v| central.map_or(v, |c| v.intersect(c)))
                .filter(|v| v.height() >= TOUCH_CONTROLS_MIN_HEIGHT && v.width() > 0.0);
            if let Some(layout) =
                self.controls
                    .touch
                    .draw(ui.ctx(), view, model.sim().inputs().throttle)
            {
                self.record_rect(
                    "touch-stick",
                    egui::Rect::from_center_size(
                        layout.stick_centre,
                        egui::Vec2::splat(2.0 * layout.stick_radius),
                    ),
                );
                self.record_rect("touch-throttle", layout.throttle);
                self.record_rect("touch-rudder", layout.rudder);
            }
        }
        self.halt_overlay(ui.ctx(), model);
        self.drop_hint(ui.ctx());
        self.notices_overlay(ui.ctx());
        if self.help_open {
            self.help_window(ui.ctx());
        }
    }

    /// A phone's page: the views and the plot in one column that scrolls, with a gutter at its
    /// right where a finger scrolls it (over a view, a swipe is the view's own).
    fn narrow_column(&mut self, ui: &mut egui::Ui, model: &AppModel, gpu: Option<&mut GpuViews>) {
        let outer = ui.max_rect();
        let gutter = egui::Rect::from_min_max(
            egui::pos2(outer.right() - SCROLL_GUTTER, outer.top()),
            outer.right_bottom(),
        );
        ui.painter()
            .rect_filled(gutter, 0.0, egui::Color32::from_gray(22));
        self.record_rect("scroll gutter", gutter);
        ui.style_mut().spacing.scroll = egui::style::ScrollStyle {
            bar_width: 10.0,
            floating: false,
            ..egui::style::ScrollStyle::solid()
        };
        // Drags scroll from the first touch (egui's default waits until it has seen one).
        egui::ScrollArea::vertical()
            .scroll_source(egui::scroll_area::ScrollSource::ALL)
            .auto_shrink([false, false])
            .scroll_bar_visibility(egui::scroll_area::ScrollBarVisibility::AlwaysVisible)
            .show(ui, |ui| {
                let width = (ui.available_width() - SCROLL_GUTTER + 10.0).max(120.0);
                ui.set_max_width(width);
                self.central(ui, model, gpu, true);
                let plots = ui.scope(|ui| {
                    plots::plots_panel(ui, model, &mut self.plot_kind, Some(160.0));
                });
                self.record_rect("plots", plots.response.rect);
            });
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
        let mut input = self.controls.read(ctx, dt);
        self.notices.append(&mut input.notices);
        for action in std::mem::take(&mut input.actions) {
            match action {
                ButtonAction::Figure(f) => self.send(Command::StartFigure(f)),
                ButtonAction::TogglePause => self.send(Command::TogglePause),
                ButtonAction::Reset => self.send(Command::Reset),
                ButtonAction::TakeOver => {
                    if model.sim().maneuver().is_some() {
                        model.fly_manual(ControlInputs::default(), 0.0);
                    }
                }
            }
        }
        let figure_flying = model.sim().maneuver().is_some();
        let now = model.sim().inputs().throttle;
        if let Some((deflection, throttle)) = input.fused(figure_flying, now, dt) {
            model.fly_manual(deflection, throttle);
        }
    }

    fn top_bar(&mut self, ui: &mut egui::Ui, model: &AppModel, narrow: bool) {
        ui.horizontal_wrapped(|ui| {
            ui.label(RichText::new("stereoflight").strong().size(16.0));
            let open = self.panels_open.unwrap_or(!narrow);
            let panels = ui
                .selectable_label(open, "Panels")
                .on_hover_text("Show or hide the control panels");
            self.record_rect("panels", panels.rect);
            if panels.clicked() {
                self.panels_open = Some(!open);
            }
            ui.separator();
            let r = model.readout();
            let indicator = ui.horizontal(|ui| readouts::chart_indicator(ui, r.chart));
            self.record_rect("chart-indicator", indicator.response.rect);
            ui.separator();
            time::time_bar(ui, model, self);
            ui.separator();
            let teach = ui.selectable_label(self.teach, "Teach");
            self.record_rect("teach", teach.rect);
            if teach.clicked() {
                self.teach = !self.teach;
                if self.teach {
                    self.send(Command::Pause);
                }
            }
            let help = ui.button("?").on_hover_text("Keys (H)");
            self.record_rect("help", help.rect);
            if help.clicked() {
                self.help_open = !self.help_open;
            }
            if model.replay().is_none() {
                self.copy_link_button(ui, model);
            }
            let picture = ui
                .button("Save picture…")
                .on_hover_text("The views as they are now, as one PNG");
            self.record_rect("save-picture", picture.rect);
            if picture.clicked() {
                self.outbox.snapshot_wanted = Some(SnapshotFor::Save);
            }
            self.device_label(ui);
            ui.separator();
            match model.replay() {
                Some(replay) => {
                    // The log's name heads the Log panel; here it is the button's hover text,
                    // so the bar keeps to one row at 1280 points.
                    let name = short_name(&replay.log().source.name);
                    let back = ui
                        .button("Back to live flight")
                        .on_hover_text(format!("Replaying {name}; back to the live flight"));
                    self.record_rect("close-log-top", back.rect);
                    if back.clicked() {
                        self.send(Command::CloseLog);
                    }
                }
                None => self.open_log_button(ui),
            }
        });
    }

    /// "Copy link": the moment's link to the clipboard.
    fn copy_link_button(&mut self, ui: &mut egui::Ui, model: &AppModel) {
        let copy = ui.button("Copy link").on_hover_text(
            "A link that opens this moment again, paused: the figure and how far into it (or \
             the attitude), the view, Θ and the scheme",
        );
        self.record_rect("copy-link", copy.rect);
        if copy.clicked() {
            ui.ctx()
                .copy_text(self.outbox.share_link(model, self.view, self.mode));
            self.outbox.link_copied();
        }
        if self
            .outbox
            .show_link_copied(f64::from(ui.input(|i| i.unstable_dt)))
        {
            ui.label(RichText::new("copied").small());
            ui.ctx().request_repaint();
        }
    }

    /// Where the views were laid out this frame, together (points).
    pub fn views_rect(&self) -> Option<egui::Rect> {
        self.rects
            .iter()
            .filter(|(name, _)| name.starts_with("view:"))
            .map(|(_, r)| *r)
            .reduce(|a, b| a.union(b))
    }

    /// The gamepad or joystick flying, or the one just unplugged.
    fn device_label(&mut self, ui: &mut egui::Ui) {
        let (text, colour) = match (
            self.controls.gamepads.active(),
            self.controls.gamepads.unplugged(),
        ) {
            (Some(a), _) => (
                format!("pad: {}", short_device_name(&a.reading.name)),
                Color32::from_rgb(150, 220, 150),
            ),
            (None, Some(name)) => (
                format!("pad: {} unplugged", short_device_name(name)),
                Color32::from_rgb(255, 180, 120),
            ),
            (None, None) => return,
        };
        ui.separator();
        let full = self
            .controls
            .gamepads
            .active()
            .map(|a| a.reading.name.clone())
            .or_else(|| self.controls.gamepads.unplugged().map(str::to_string))
            .unwrap_or_default();
        let label = ui
            .label(RichText::new(text).color(colour))
            .on_hover_text(format!(
                "{full}: the gamepad or joystick flying (Controls panel: its axes and settings)"
            ));
        self.record_rect("device", label.rect);
    }

    fn side_panel(&mut self, ui: &mut egui::Ui, model: &AppModel) {
        if model.live().is_some() {
            egui::CollapsingHeader::new("Live")
                .id_salt("live")
                .default_open(true)
                .show(ui, |ui| live_panel::live_panel(ui, model, self));
        } else if model.replay().is_some() {
            egui::CollapsingHeader::new("Log")
                .default_open(true)
                .show(ui, |ui| log_panel::log_panel(ui, model, self));
        }
        // In teach mode its sliders come first, where they are seen at 1280 × 720 (at the end
        // of the panel they opened below the fold).
        if self.teach {
            self.teach_section(ui, model);
        }
        let lesson_open = model.lessons().followed().is_some();
        egui::CollapsingHeader::new("Lessons")
            .id_salt("lessons")
            .default_open(lesson_open)
            .show(ui, |ui| lessons_panel::lessons_panel(ui, model, self));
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
        let device = self.controls.gamepads.active().is_some();
        let controls = egui::CollapsingHeader::new("Controls")
            .id_salt("controls")
            .default_open(device)
            .show(ui, |ui| input_panel::input_panel(ui, self));
        self.record_rect("controls-header", controls.header_response.rect);
        if model.live().is_none() {
            let live = egui::CollapsingHeader::new("Live")
                .id_salt("live")
                .default_open(false)
                .show(ui, |ui| live_panel::live_panel(ui, model, self));
            self.record_rect("live-header", live.header_response.rect);
        }
        if !self.teach {
            self.teach_section(ui, model);
        }
        if let Some(e) = &self.error {
            ui.colored_label(Color32::from_rgb(255, 140, 110), e);
        }
    }
}

impl Workbench {
    fn teach_section(&mut self, ui: &mut egui::Ui, model: &AppModel) {
        let section = egui::CollapsingHeader::new("Teach")
            .default_open(self.teach)
            .open(self.teach.then_some(true))
            .show(ui, |ui| {
                ui.checkbox(&mut self.teach, "teach mode");
                teach::teach_panel(ui, model, self);
            });
        self.record_rect("teach-section", section.header_response.rect);
    }

    /// The goal at hand of the lesson followed, and how many are done ("2/4 ✔  prompt").
    pub(super) fn goal_at_hand(model: &AppModel) -> Option<String> {
        let lesson = model.lessons().followed_lesson()?;
        let done = lesson.done_count();
        Some(match lesson.current() {
            Some(i) => format!(
                "{done}/{} ✔  {}",
                lesson.goals.len(),
                lesson.goals[i].prompt
            ),
            None => format!("{done}/{} ✔  all done", lesson.goals.len()),
        })
    }

    /// The lesson's goal at hand, over the panels and outside their scrolling, so it stays in
    /// sight while the controls it asks for are used further down.
    fn pinned_goal(&mut self, ui: &mut egui::Ui, model: &AppModel) {
        let Some(text) = Self::goal_at_hand(model) else {
            return;
        };
        let shown = ui.add(
            egui::Label::new(RichText::new(text).color(Color32::from_rgb(255, 225, 160))).wrap(),
        );
        self.record_rect("pinned-goal", shown.rect);
        ui.separator();
    }
}

/// A device's name without the browser's vendor and product codes ("Xbox 360 Controller
/// (XInput STANDARD GAMEPAD)" → "Xbox 360 Contr…"), at most 14 characters: the top bar keeps
/// to its row at 1280 points.
fn short_device_name(name: &str) -> String {
    let name = name.split(" (").next().unwrap_or(name).trim();
    let name = if name.is_empty() { "gamepad" } else { name };
    if name.chars().count() > 14 {
        format!("{}…", name.chars().take(13).collect::<String>())
    } else {
        name.to_string()
    }
}

/// A file's name without its folders.
pub(crate) fn short_name(path: &str) -> String {
    std::path::Path::new(path)
        .file_name()
        .map_or(path.to_string(), |n| n.to_string_lossy().into_owned())
}
