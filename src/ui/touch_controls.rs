//! Flying by touch on a phone or tablet: an on-screen stick (pitch and roll) at the bottom left
//! of the flight view, a throttle slider at its right edge and a rudder strip between them.
//! Each follows its own finger (the raw touch events, so the stick, the rudder and the
//! throttle can be held at once), the stick and the rudder spring back when let go, the
//! throttle stays where it was put. They show once the screen is touched (or from the start on
//! a device whose pointer is a finger) and hide when a key is pressed or a gamepad flies.
//!
//! They do not fight the views: a finger that lands on a control is the control's (its area
//! lies over the view, so egui gives it the press, not the view's drag), and while one is held
//! the views leave pinches alone ([`holds_a_finger`]), so a second finger elsewhere is not read
//! as a zoom between the two.

use eframe::egui::{self, Color32, Pos2, Rect, Stroke, TouchPhase, Vec2};

use crate::aircraft::ControlInputs;

/// The stick's travel as a fraction of the flight view's shorter side, within these radii
/// (points).
const STICK_SHARE: f32 = 0.17;
const STICK_RADIUS: std::ops::RangeInclusive<f32> = 38.0..=80.0;
/// Room left around the controls, points.
const MARGIN: f32 = 14.0;
/// The throttle slider's and the rudder strip's thickness, points.
const BAR: f32 = 30.0;
/// Room kept under the stick for the view's caption, points.
const CAPTION: f32 = 16.0;

/// Where the controls lie in a flight view.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Layout {
    pub stick_centre: Pos2,
    pub stick_radius: f32,
    pub throttle: Rect,
    pub rudder: Rect,
}

impl Layout {
    /// The controls in the flight view `view`.
    pub fn in_view(view: Rect) -> Self {
        let radius = (view.width().min(view.height()) * STICK_SHARE)
            .clamp(*STICK_RADIUS.start(), *STICK_RADIUS.end());
        let stick_centre = egui::pos2(
            view.left() + MARGIN + radius,
            view.bottom() - MARGIN - CAPTION - radius,
        );
        let throttle = Rect::from_min_max(
            egui::pos2(
                view.right() - MARGIN - BAR,
                view.bottom() - MARGIN - 2.4 * radius,
            ),
            egui::pos2(view.right() - MARGIN, view.bottom() - MARGIN),
        );
        let rudder = Rect::from_min_max(
            egui::pos2(
                stick_centre.x + radius + 2.0 * MARGIN,
                view.bottom() - MARGIN - BAR,
            ),
            egui::pos2(throttle.left() - 2.0 * MARGIN, view.bottom() - MARGIN),
        );
        Self {
            stick_centre,
            stick_radius: radius,
            throttle,
            rudder,
        }
    }

    fn stick_rect(&self) -> Rect {
        Rect::from_center_size(self.stick_centre, Vec2::splat(2.0 * self.stick_radius))
    }
}

/// Which control a finger holds.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Held {
    Stick,
    Rudder,
    Throttle,
}

/// What the touch controls ask for this frame.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct TouchFrame {
    /// Pitch (the stick pulled down is nose up), roll and yaw, −1…1: `Some` while shown.
    pub stick: Option<ControlInputs>,
    /// 0…1, while a finger is on the throttle.
    pub throttle: Option<f64>,
}

/// The touch controls' state.
#[derive(Debug, Default)]
pub struct TouchControls {
    /// Touch is the way in use (the controls are drawn and read).
    pub shown: bool,
    /// Fingers on the controls: (touch id, control, where it is now).
    fingers: Vec<(u64, Held, Pos2)>,
    /// Where the controls were laid out last frame.
    layout: Option<Layout>,
}

/// The key egui's memory keeps "a finger is on a touch control" under, for the views.
fn busy_id() -> egui::Id {
    egui::Id::unique("touch controls hold a finger")
}

/// Whether a finger is on a touch control (the views then leave pinches alone).
pub fn holds_a_finger(ctx: &egui::Context) -> bool {
    ctx.data(|d| d.get_temp::<bool>(busy_id()).unwrap_or(false))
}

impl TouchControls {
    /// Fingers on the controls now.
    pub fn fingers(&self) -> usize {
        self.fingers.len()
    }

    /// Reads this frame's touches and keys against last frame's layout. `device_flies`: a
    /// gamepad or joystick is in use (the controls hide).
    pub fn read(&mut self, ctx: &egui::Context, device_flies: bool) -> TouchFrame {
        let events = ctx.input(|i| i.events.clone());
        for event in &events {
            match event {
                egui::Event::Touch { id, phase, pos, .. } => {
                    self.shown = true;
                    self.touch(id.0, *phase, *pos);
                }
                egui::Event::Key { pressed: true, .. } => self.shown = false,
                _ => {}
            }
        }
        if device_flies {
            self.shown = false;
        }
        if !self.shown {
            self.fingers.clear();
        }
        ctx.data_mut(|d| d.insert_temp(busy_id(), !self.fingers.is_empty()));
        let Some(layout) = self.layout.filter(|_| self.shown) else {
            return TouchFrame::default();
        };
        let mut frame = TouchFrame {
            stick: Some(ControlInputs::default()),
            throttle: None,
        };
        for (_, held, pos) in &self.fingers {
            let stick = frame.stick.get_or_insert_with(ControlInputs::default);
            match held {
                Held::Stick => {
                    let d = stick_deflection(&layout, *pos);
                    stick.roll = f64::from(d.x);
                    stick.pitch = f64::from(d.y);
                }
                Held::Rudder => {
                    let half = (layout.rudder.width() * 0.5).max(1.0);
                    stick.yaw =
                        f64::from(((pos.x - layout.rudder.center().x) / half).clamp(-1.0, 1.0));
                }
                Held::Throttle => {
                    let r = layout.throttle;
                    frame.throttle = Some(f64::from(
                        ((r.bottom() - pos.y) / r.height().max(1.0)).clamp(0.0, 1.0),
                    ));
                }
            }
        }
        frame
    }

    fn touch(&mut self, id: u64, phase: TouchPhase, pos: Pos2) {
        match phase {
            TouchPhase::Start => {
                let Some(layout) = self.layout else {
                    return;
                };
                let held = if pos.distance(layout.stick_centre) <= layout.stick_radius * 1.15 {
                    Some(Held::Stick)
                } else if layout.rudder.expand(6.0).contains(pos) {
                    Some(Held::Rudder)
                } else if layout.throttle.expand(6.0).contains(pos) {
                    Some(Held::Throttle)
                } else {
                    None
                };
                if let Some(held) = held {
                    self.fingers.retain(|(_, h, _)| *h != held);
                    self.fingers.push((id, held, pos));
                }
            }
            TouchPhase::Move => {
                if let Some(f) = self.fingers.iter_mut().find(|(i, ..)| *i == id) {
                    f.2 = pos;
                }
            }
            TouchPhase::End | TouchPhase::Cancel => self.fingers.retain(|(i, ..)| *i != id),
        }
    }

    /// Draws the controls over the flight view `view` (when shown), `throttle` the model's,
    /// and keeps their layout for the next frame's touches. Their areas take the pointer, so
    /// a finger landing on one does not drag the view under it.
    pub fn draw(
        &mut self,
        ctx: &egui::Context,
        view: Option<Rect>,
        throttle: f64,
    ) -> Option<Layout> {
        let view = view.filter(|_| self.shown)?;
        let layout = Layout::in_view(view);
        self.layout = Some(layout);
        let held = |h: Held| {
            self.fingers
                .iter()
                .find(|(_, held, _)| *held == h)
                .map(|f| f.2)
        };
        egui::Area::new(egui::Id::unique("touch controls"))
            .order(egui::Order::Foreground)
            .fixed_pos(view.min)
            .interactable(true)
            .show(ctx, |ui| {
                for (name, rect) in [
                    ("touch stick", layout.stick_rect()),
                    ("touch rudder", layout.rudder),
                    ("touch throttle", layout.throttle),
                ] {
                    ui.interact(rect, egui::Id::unique(name), egui::Sense::click_and_drag());
                }
                let painter = ui.painter();
                let ground = Color32::from_rgba_unmultiplied(20, 28, 40, 150);
                let line = Stroke::new(1.5, Color32::from_rgba_unmultiplied(220, 230, 245, 170));
                let knob = Color32::from_rgba_unmultiplied(120, 180, 240, 210);
                // The stick: its travel, and the knob where the finger has it.
                painter.circle(layout.stick_centre, layout.stick_radius, ground, line);
                let d = held(Held::Stick).map_or(Vec2::ZERO, |p| stick_deflection(&layout, p));
                painter.circle_filled(
                    layout.stick_centre + d * layout.stick_radius,
                    layout.stick_radius * 0.36,
                    knob,
                );
                painter.text(
                    layout.stick_centre - Vec2::new(0.0, layout.stick_radius + 4.0),
                    egui::Align2::CENTER_BOTTOM,
                    "pitch · roll",
                    egui::FontId::proportional(11.0),
                    line.color,
                );
                // The rudder: a strip whose marker follows the finger and springs back.
                let r = layout.rudder;
                if r.width() > 2.0 * BAR {
                    painter.rect(r, 6.0, ground, line, egui::StrokeKind::Inside);
                    let x =
                        held(Held::Rudder).map_or(r.center().x, |p| p.x.clamp(r.left(), r.right()));
                    painter.rect_filled(
                        Rect::from_center_size(
                            egui::pos2(x, r.center().y),
                            Vec2::new(12.0, r.height() - 6.0),
                        ),
                        4.0,
                        knob,
                    );
                    painter.text(
                        r.center_top() - Vec2::new(0.0, 3.0),
                        egui::Align2::CENTER_BOTTOM,
                        "rudder",
                        egui::FontId::proportional(11.0),
                        line.color,
                    );
                }
                // The throttle: filled to the model's throttle.
                let t = layout.throttle;
                painter.rect(t, 6.0, ground, line, egui::StrokeKind::Inside);
                let level = t.bottom() - t.height() * throttle.clamp(0.0, 1.0) as f32;
                painter.rect_filled(
                    Rect::from_min_max(
                        egui::pos2(t.left() + 3.0, level),
                        t.right_bottom() - Vec2::new(3.0, 3.0),
                    ),
                    4.0,
                    knob,
                );
                painter.text(
                    t.center_top() - Vec2::new(0.0, 3.0),
                    egui::Align2::CENTER_BOTTOM,
                    "thr",
                    egui::FontId::proportional(11.0),
                    line.color,
                );
            });
        Some(layout)
    }
}

/// The stick's deflection for a finger at `pos`: within the unit disc, +x right, +y down
/// (pulled toward the pilot: nose up).
fn stick_deflection(layout: &Layout, pos: Pos2) -> Vec2 {
    let d = (pos - layout.stick_centre) / layout.stick_radius;
    if d.length() > 1.0 { d.normalized() } else { d }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_controls_fit_a_phones_flight_view_apart() {
        let view = Rect::from_min_size(egui::pos2(0.0, 100.0), egui::vec2(390.0, 300.0));
        let l = Layout::in_view(view);
        assert!(
            view.contains_rect(l.stick_rect())
                && view.contains_rect(l.throttle)
                && view.contains_rect(l.rudder)
        );
        assert!(!l.stick_rect().intersects(l.rudder) && !l.rudder.intersects(l.throttle));
        let full = stick_deflection(&l, l.stick_centre + egui::vec2(0.0, 3.0 * l.stick_radius));
        assert_eq!(full, egui::vec2(0.0, 1.0), "past the edge is full travel");
    }
}
