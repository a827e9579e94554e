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
