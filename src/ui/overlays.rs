//! What floats over the layout: the minimal UI's readout, the notices of bad options, and the
//! window of keys.

use crate::number_text::zero_signless;
use eframe::egui::{self, Color32, RichText};

use super::{Workbench, keys, readouts, time};
use crate::app_model::{AppModel, Command};
use crate::sim::Halt;

/// Below this screen width (points) the keys' window lists each key above its meaning: two
/// columns of the longest lines need about 560 points.
const KEYS_TWO_COLUMNS_MIN_WIDTH: f32 = 600.0;

/// On a phone the keys' list scrolls within this share of the screen's height, so the window
/// stays below the top bar.
const KEYS_NARROW_HEIGHT: f32 = 0.55;

impl Workbench {
    pub(super) fn minimal_overlay(&mut self, ui: &mut egui::Ui, model: &AppModel) {
        let r = model.readout();
        egui::Frame::new()
            .fill(Color32::from_black_alpha(150))
            .corner_radius(6.0)
            .inner_margin(6.0)
            .show(ui, |ui| {
                ui.vertical(|ui| {
                    ui.horizontal(|ui| {
                        readouts::chart_indicator(ui, r.chart);
                        time::play_pause(ui, model, self);
                        let e = r.euler_deg;
                        ui.label(
                            RichText::new(format!(
                                "ψ {:+.1}° θ {:+.1}° φ {:+.1}°",
                                zero_signless(e[0], 1),
                                zero_signless(e[1], 1),
                                zero_signless(e[2], 1)
                            ))
                            .monospace()
                            .color(Color32::from_gray(230)),
                        );
                        if let Some(replay) = model.replay() {
                            let name = super::short_name(&replay.log().source.name);
                            ui.label(
                                RichText::new(format!(
                                    "log {name}: t = {:.1} of {:.1} s",
                                    r.t,
                                    replay.log().duration()
                                ))
                                .color(Color32::from_rgb(140, 200, 255)),
                            );
                        } else if let Some((name, _)) = model.sim().maneuver() {
                            ui.label(
                                RichText::new(format!("{name}: {}", r.phase))
                                    .color(Color32::from_gray(200)),
                            );
                        }
                    });
                    // A page's exercise: the goal at hand, and how many are done.
                    if let Some(text) = Self::goal_at_hand(model) {
                        let shown =
                            ui.label(RichText::new(text).color(Color32::from_rgb(255, 225, 160)));
                        self.record_rect("goal", shown.rect);
                    }
                });
            });
    }

    /// Why the flight stopped on its own (ground contact, a non-finite state), with the way on:
    /// reset, or rewind with the scrub bar.
    pub(super) fn halt_overlay(&mut self, ctx: &egui::Context, model: &AppModel) {
        let Some(halt) = model.sim().halt().filter(|_| model.replay().is_none()) else {
            return;
        };
        let title = match halt {
            Halt::GroundContact { .. } => "Ground contact",
            Halt::NonFinite { .. } => "The state left the finite numbers",
        };
        let mut reset = false;
        let shown = egui::Area::new(egui::Id::unique("halt"))
            .anchor(egui::Align2::CENTER_TOP, egui::vec2(0.0, 90.0))
            .order(egui::Order::Foreground)
            .show(ctx, |ui| {
                egui::Frame::popup(ui.style())
                    .fill(Color32::from_rgb(110, 30, 30))
                    .show(ui, |ui| {
                        ui.set_max_width(520.0);
                        ui.label(RichText::new(title).strong().color(Color32::WHITE));
                        ui.label(
                            RichText::new(format!("{halt}."))
                                .color(Color32::from_rgb(255, 220, 220)),
                        );
                        ui.horizontal(|ui| {
                            reset = ui.button("Reset (R)").clicked();
                            ui.label(
                                RichText::new("or drag the time bar back to fly on from earlier")
                                    .color(Color32::from_rgb(255, 220, 220)),
                            );
                        });
                    });
            });
        self.record_rect("halt", shown.response.rect);
        if reset {
            self.send(Command::Reset);
        }
    }

    pub(super) fn notices_overlay(&mut self, ctx: &egui::Context) {
        if self.notices.is_empty() {
            return;
        }
        let mut dismiss = false;
        let shown = egui::Area::new(egui::Id::unique("notices"))
            .anchor(egui::Align2::CENTER_TOP, egui::vec2(0.0, 40.0))
            .order(egui::Order::Foreground)
            .show(ctx, |ui| {
                egui::Frame::popup(ui.style())
                    .fill(Color32::from_rgb(90, 50, 20))
                    .show(ui, |ui| {
                        ui.set_max_width(520.0);
                        // However many there are, the OK button stays on the screen.
                        egui::ScrollArea::vertical()
                            .max_height(0.5 * ctx.content_rect().height())
                            .show(ui, |ui| {
                                for n in &self.notices {
                                    ui.label(
                                        RichText::new(format!("{}: {}", n.key, n.message))
                                            .color(Color32::from_rgb(255, 225, 190)),
                                    );
                                }
                            });
                        dismiss = ui.button("OK").clicked();
                    });
            });
        self.record_rect("notices", shown.response.rect);
        if dismiss {
            self.notices.clear();
        }
    }

    pub(super) fn help_window(&mut self, ctx: &egui::Context) {
        let mut open = true;
        // On a phone the window is as wide as the screen allows, each key's line wraps under
        // it, and the list scrolls in the lower part of the screen: nothing is cut at the
        // screen's edges and the top bar, with its "?" that closes it, stays in sight.
        let screen = ctx.content_rect();
        let narrow = screen.width() < KEYS_TWO_COLUMNS_MIN_WIDTH;
        let (anchor, offset) = if narrow {
            (egui::Align2::CENTER_BOTTOM, egui::vec2(0.0, -8.0))
        } else {
            (egui::Align2::CENTER_CENTER, egui::vec2(0.0, 0.0))
        };
        let shown = egui::Window::new("Keys")
            .open(&mut open)
            .collapsible(false)
            .resizable(false)
            .max_width(screen.width() - 24.0)
            .anchor(anchor, offset)
            .show(ctx, |ui| {
                if narrow {
                    egui::ScrollArea::vertical()
                        .max_height(KEYS_NARROW_HEIGHT * screen.height())
                        .show(ui, |ui| {
                            for (key, what) in keys::HELP {
                                ui.label(RichText::new(key).monospace().strong());
                                ui.add(egui::Label::new(what).wrap());
                                ui.add_space(4.0);
                            }
                        });
                } else {
                    egui::Grid::new("keys").striped(true).show(ui, |ui| {
                        for (key, what) in keys::HELP {
                            ui.label(RichText::new(key).monospace().strong());
                            ui.label(what);
                            ui.end_row();
                        }
                    });
                }
                ui.add(egui::Label::new("Click a view first so the page has the keyboard.").wrap());
            });
        if let Some(shown) = shown {
            self.record_rect("help-window", shown.response.rect);
        }
        self.help_open = open;
    }
}
