//! The views' cameras under the pointer and the keyboard, run headless through egui: a drag on a
//! plane view slides the plane like a map, so the point under the pointer stays under it; the
//! pan stops at its limit; Shift + arrows move the plane; a double click puts it back.

#![cfg(feature = "app")]

use eframe::egui;
use glam::Vec3;
use stereoflight::attitude::{Chart, Euler};
use stereoflight::scene::{self, Orbit, SceneInput, ViewSettings};
use stereoflight::sphere::Plane;
use stereoflight::ui::Slot;
use stereoflight::ui::headless::HeadlessApp;

const SIZE: egui::Vec2 = egui::vec2(1280.0, 720.0);

/// The app for `query` at 1280×720 points, one point a pixel, fed one frame at a time.
struct App(HeadlessApp);

impl App {
    fn new(query: &str) -> Self {
        let (app, notices) = HeadlessApp::new(query, SIZE);
        assert!(notices.is_empty(), "{query}: {notices:?}");
        Self(app)
    }

    fn run(&mut self, events: Vec<egui::Event>) {
        self.0.run(events);
    }

    fn idle(&mut self, frames: usize) {
        self.0.idle(frames);
    }

    fn pointer(&mut self, at: egui::Pos2, pressed: Option<bool>) {
        let mut events = vec![egui::Event::PointerMoved(at)];
        if let Some(pressed) = pressed {
            events.push(egui::Event::PointerButton {
                pos: at,
                button: egui::PointerButton::Primary,
                pressed,
                modifiers: egui::Modifiers::NONE,
            });
        }
        self.run(events);
    }

    fn main_view(&self) -> (egui::Rect, ViewSettings) {
        let rect = self.0.bench.rects["view:main"];
        let settings = *self
            .0
            .bench
            .view_settings(Slot::Main)
            .expect("the main view drew");
        (rect, settings)
    }

    fn orbit(&self) -> Orbit {
        let (_, settings) = self.main_view();
        settings
            .orbit
            .unwrap_or_else(|| ViewSettings::default_orbit(settings.view))
    }
}

/// Where a point of p_n lands in the view's picture with these settings.
fn pixel_of(world: Vec3, settings: &ViewSettings, rect: egui::Rect) -> glam::Vec2 {
    let input = SceneInput::still(
        Euler {
            psi: 0.4,
            theta: 0.3,
            phi: 0.1,
        }
        .earth_from_body(),
        Chart::Euler,
        60f64.to_radians(),
    );
    let camera = scene::build(&input, settings).camera;
    camera
        .to_pixels(world, rect.width() as u32, rect.height() as u32)
        .expect("in front of the camera")
}

#[test]
fn a_drag_slides_the_nadir_plane_under_the_pointer() {
    let mut app = App::new("view=nadir&ui=none&autoplay=0");
    app.idle(3);
    let (rect, _) = app.main_view();
    let start = rect.center();
    // Press, then move far enough that egui calls it a drag; the motion before that is not
    // the view's. From here on the plane must follow the pointer exactly.
    app.pointer(start, Some(true));
    app.pointer(start + egui::vec2(12.0, 0.0), None);
    let (_, before) = app.main_view();
    let moves = [(30.0, 10.0), (25.0, 15.0), (-5.0, 20.0), (10.0, -5.0)];
    let mut at = start + egui::vec2(12.0, 0.0);
    for (dx, dy) in moves {
        at += egui::vec2(dx, dy);
        app.pointer(at, None);
    }
    app.pointer(at, Some(false));
    let (_, after) = app.main_view();
    let z = Plane::Nadir.height() as f32;
    for world in [Vec3::new(0.0, 0.0, z), Vec3::new(1.0, -0.5, z)] {
        let moved = pixel_of(world, &after, rect) - pixel_of(world, &before, rect);
        let want = glam::Vec2::new(60.0, 40.0);
        assert!(
            (moved - want).length() < 0.5,
            "a point of p_n moved {moved:?} pixels under a drag of {want:?}"
        );
    }
    // The sliding is a pan, not an orbit: the view still looks straight down on the map.
    let orbit = app.orbit();
    assert_eq!(orbit.azimuth, 0.0);
    assert_eq!(orbit.elevation, 90f32.to_radians());
    assert_eq!(orbit.zoom, 1.0);
}

#[test]
fn the_pan_stops_at_its_limit_and_a_double_click_resets_it() {
    let mut app = App::new("view=zenith&ui=none&autoplay=0");
    app.idle(3);
    let (rect, _) = app.main_view();
    // One stroke from corner to corner: north and west, each past the limit (a picture's
    // height is 3.8 plane units).
    let (from, to) = (
        rect.left_top() + egui::vec2(20.0, 20.0),
        rect.right_bottom() - egui::vec2(20.0, 20.0),
    );
    app.pointer(from, Some(true));
    for i in 1..=10 {
        app.pointer(from + (to - from) * (i as f32 / 10.0), None);
    }
    app.pointer(to, Some(false));
    let pan = app.orbit().pan;
    assert_eq!(pan, glam::Vec2::new(Orbit::PAN_LIMIT, -Orbit::PAN_LIMIT));

    app.idle(30);
    let centre = rect.center();
    for _ in 0..2 {
        app.pointer(centre, Some(true));
        app.pointer(centre, Some(false));
    }
    app.idle(2);
    let (_, settings) = app.main_view();
    assert_eq!(settings.orbit, None, "a double click keeps the pan");
}

#[test]
fn shift_and_arrows_move_a_plane_view_and_orbit_the_sphere() {
    let mut app = App::new("view=nadir&ui=none&autoplay=0");
    app.idle(3);
    let (rect, _) = app.main_view();
    app.pointer(rect.center(), None);
    let key = |key, pressed| egui::Event::Key {
        key,
        physical_key: None,
        pressed,
        repeat: false,
        modifiers: egui::Modifiers::SHIFT,
    };
    app.run(vec![
        egui::Event::ModifiersChanged(egui::Modifiers::SHIFT),
        key(egui::Key::ArrowRight, true),
    ]);
    app.idle(10);
    app.run(vec![key(egui::Key::ArrowRight, false)]);
    let orbit = app.orbit();
    assert!(
        orbit.pan.x == 0.0 && orbit.pan.y > 0.05,
        "Shift + Right should move the picture east: {orbit:?}"
    );
    assert_eq!(orbit.azimuth, 0.0);

    let mut app = App::new("view=sphere&ui=none&autoplay=0");
    app.idle(3);
    let (rect, _) = app.main_view();
    app.pointer(rect.center(), None);
    let azimuth = app.orbit().azimuth;
    app.run(vec![
        egui::Event::ModifiersChanged(egui::Modifiers::SHIFT),
        key(egui::Key::ArrowRight, true),
    ]);
    app.idle(10);
    let orbit = app.orbit();
    assert!(
        orbit.azimuth < azimuth,
        "Shift + Right should orbit S: {orbit:?}"
    );
    assert_eq!(orbit.pan, glam::Vec2::ZERO);
}

/// Pitching over the top through θ = 90° (and with the nose a little off the pitch plane),
/// every element of the attitude indicator moves between two frames by no more than the
/// attitude's change warrants: no ring, bar, mark, roll angle or inset point jumps.
#[test]
fn the_attitude_indicator_moves_continuously_through_the_vertical() {
    use stereoflight::attitude::{Attitude, Chart, Euler, Quaternion};
    use stereoflight::scene::adi::{AdiPicture, VISIBLE, picture};
    let step = 0.05f64.to_radians();
    // Body-frame pitch steps from θ = 80° at ψ = 30°: wings level the nose goes up through the
    // vertical and over onto its back; banked 2° it passes just beside Z.
    let threshold = 60f64.to_radians();
    for bank in [0.0, 2.0] {
        let start = Euler::from_degrees(30.0, 80.0, bank).earth_from_body();
        let frames: Vec<(f64, AdiPicture)> = (0..=400)
            .map(|k| {
                let turn = Quaternion::from_euler(&Euler::new(0.0, step * f64::from(k), 0.0));
                let r = start * turn.earth_from_body();
                let theta = Attitude::Quaternion(Quaternion::from_matrix(&r))
                    .to_euler()
                    .theta;
                (theta, picture(&r, Chart::Zenith, threshold))
            })
            .collect();
        if bank == 0.0 {
            let top = frames
                .iter()
                .map(|(t, _)| t.to_degrees())
                .fold(0.0, f64::max);
            assert!(top > 89.99, "the sweep goes through the vertical ({top}°)");
        }
        // A direction moves by at most the attitude's change on S; on the ball that is at most
        // 1.2 × its angle over VISIBLE (the projection stretches 14% at its edge).
        let most = 1.2 * step / VISIBLE + 1e-12;
        let moved = |a: &nalgebra::Vector2<f64>, b: &nalgebra::Vector2<f64>| (a - b).norm();
        for (k, pair) in frames.windows(2).enumerate() {
            let ((_, a), (_, b)) = (&pair[0], &pair[1]);
            let lines = a
                .rings
                .iter()
                .zip(&b.rings)
                .chain(a.meridians.iter().zip(&b.meridians));
            for ((deg, pa), (_, pb)) in lines {
                for (i, (p, q)) in pa.iter().zip(pb).enumerate() {
                    if let (Some(p), Some(q)) = (p, q) {
                        assert!(
                            moved(p, q) <= most,
                            "bank {bank}, frame {k}: line {deg} sample {i} moved {}",
                            moved(p, q)
                        );
                    }
                }
            }
            for bar in &a.bars {
                let next = b
                    .bars
                    .iter()
                    .find(|c| c.elevation_deg == bar.elevation_deg && c.side == bar.side);
                if let Some(next) = next {
                    let d = moved(&bar.centre, &next.centre);
                    assert!(
                        d <= most,
                        "bank {bank}, frame {k}: bar {} {} moved {d}",
                        bar.elevation_deg,
                        bar.side
                    );
                }
            }
            for mark in &a.marks {
                if let Some(next) = b.marks.iter().find(|m| m.name == mark.name) {
                    assert!(
                        moved(&mark.at, &next.at) <= most,
                        "bank {bank}, frame {k}: {} moved",
                        mark.name
                    );
                }
            }
            assert_eq!(a.roll.chart, b.roll.chart);
            let turned = stereoflight::attitude::angle::wrap_pi(b.roll.angle - a.roll.angle).abs();
            assert!(
                turned <= 2.0 * step,
                "bank {bank}, frame {k}: {} moved {turned} rad",
                a.roll.symbol
            );
            let (ia, ib) = (a.inset.unwrap(), b.inset.unwrap());
            // On p_z near its centre a step of the nose moves A_z by about half the step.
            assert!(
                moved(&ia.at, &ib.at) <= step,
                "bank {bank}, frame {k}: A_z moved {}",
                moved(&ia.at, &ib.at)
            );
        }
    }
    let start = Euler::from_degrees(30.0, 80.0, 0.0).earth_from_body();
    // Euler angles, for contrast, jump there: φ turns by 180° between two of these frames.
    let phis: Vec<f64> = (0..=400)
        .map(|k| {
            let turn = Quaternion::from_euler(&Euler::new(0.0, step * f64::from(k), 0.0));
            Attitude::Quaternion(Quaternion::from_matrix(&(start * turn.earth_from_body())))
                .to_euler()
                .phi
        })
        .collect();
    let jump = phis
        .windows(2)
        .map(|w| stereoflight::attitude::angle::wrap_pi(w[1] - w[0]).abs())
        .fold(0.0, f64::max);
    assert!(jump > 3.0, "φ jumps by {jump} rad through the vertical");
}
