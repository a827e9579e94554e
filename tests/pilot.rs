//! Flying by gamepad and joystick through the whole app (headless): a fake device's axes and
//! buttons, read the way the platform's are, fly the aircraft, start and leave figures, and
//! unplugging it mid-flight keeps the flight.

use std::cell::RefCell;
use std::rc::Rc;

use eframe::egui;
use stereoflight::autopilot::Figure;
use stereoflight::ui::gamepad::DeviceReading;
use stereoflight::ui::headless::{HeadlessApp, key_pressed, primary_button, touch};

/// A standard pad with these axes and these buttons down.
fn pad(axes: [f64; 4], buttons: &[usize]) -> DeviceReading {
    let mut pressed = vec![false; 17];
    for b in buttons {
        pressed[*b] = true;
    }
    DeviceReading {
        key: "0".into(),
        name: "Xbox 360 Controller (XInput STANDARD GAMEPAD)".into(),
        mapping: "standard".into(),
        axes: axes.to_vec(),
        buttons: pressed,
    }
}

/// The app with a device socket the test fills.
fn app() -> (HeadlessApp, Rc<RefCell<Vec<DeviceReading>>>) {
    let (mut app, notices) = HeadlessApp::new("", egui::vec2(1280.0, 720.0));
    assert!(notices.is_empty());
    let socket = Rc::new(RefCell::new(Vec::new()));
    let plugged = socket.clone();
    app.bench
        .controls
        .gamepads
        .set_source(Box::new(move || Ok(plugged.borrow().clone())));
    (app, socket)
}

#[test]
fn the_left_stick_pulled_back_pitches_the_nose_up() {
    let (mut app, socket) = app();
    app.idle(10);
    let level = app.model.readout().euler_deg[1];
    socket.borrow_mut().push(pad([0.0, 0.7, 0.0, 0.0], &[]));
    app.idle(90);
    let pulled = app.model.readout().euler_deg[1];
    assert!(
        pulled > level + 15.0,
        "θ {level:.1}° → {pulled:.1}° after 1.5 s of back stick"
    );
    assert!(app.rects().iter().any(|(name, _)| name == "device"));
    // Pushed forward it comes down again.
    socket.borrow_mut()[0] = pad([0.0, -0.7, 0.0, 0.0], &[]);
    app.idle(60);
    assert!(app.model.readout().euler_deg[1] < pulled - 10.0);
}

#[test]
fn buttons_start_a_figure_and_take_over_from_it() {
    let (mut app, socket) = app();
    socket.borrow_mut().push(pad([0.0; 4], &[]));
    app.idle(2);
    socket.borrow_mut()[0] = pad([0.0; 4], &[2]);
    app.idle(2);
    assert_eq!(app.model.readout().maneuver, Some(Figure::Hammerhead), "X");
    socket.borrow_mut()[0] = pad([0.0; 4], &[]);
    app.idle(60);
    assert_eq!(
        app.model.readout().maneuver,
        Some(Figure::Hammerhead),
        "centred: the autopilot flies on"
    );
    socket.borrow_mut()[0] = pad([0.0; 4], &[1]);
    app.idle(2);
    assert_eq!(app.model.readout().maneuver, None, "B: the pilot has it");
    socket.borrow_mut()[0] = pad([0.0; 4], &[9]);
    app.idle(2);
    assert!(app.model.paused(), "Start pauses");
}

#[test]
fn a_device_unplugged_mid_flight_leaves_the_flight_flying() {
    let (mut app, socket) = app();
    socket.borrow_mut().push(pad([0.0, 0.3, 0.0, 0.0], &[]));
    app.idle(30);
    socket.borrow_mut().clear();
    app.idle(1);
    let t = app.model.readout().t;
    assert!(
        app.bench
            .notices
            .iter()
            .any(|n| n.message.contains("unplugged")),
        "{:?}",
        app.bench.notices
    );
    app.idle(60);
    assert!(app.model.readout().t > t + 0.9, "the flight goes on");
    assert!(app.model.sim().halt().is_none());
    // Plugged in again, it flies again.
    socket.borrow_mut().push(pad([0.0; 4], &[]));
    app.idle(1);
    assert!(app.bench.controls.gamepads.active().is_some());
}

#[test]
fn a_sprung_throttle_stick_moves_the_throttle_and_letting_go_keeps_it() {
    let (mut app, socket) = app();
    socket.borrow_mut().push(pad([0.0; 4], &[]));
    app.idle(2);
    let before = app.model.sim().inputs().throttle;
    // Right stick pushed up (−1 on axis 3) for half a second: +0.25 at the + key's rate.
    socket.borrow_mut()[0] = pad([0.0, 0.0, 0.0, -1.0], &[]);
    app.idle(30);
    let pushed = app.model.sim().inputs().throttle;
    assert!(
        (pushed - (before + 0.25).min(1.0)).abs() < 0.02,
        "{before} → {pushed}"
    );
    socket.borrow_mut()[0] = pad([0.0; 4], &[]);
    app.idle(30);
    assert_eq!(app.model.sim().inputs().throttle, pushed);
}

#[test]
fn the_controls_panel_shows_the_device_and_its_settings() {
    let (mut app, socket) = app();
    socket.borrow_mut().push(DeviceReading {
        key: "3".into(),
        name: "Thrustmaster T.16000M".into(),
        mapping: String::new(),
        axes: vec![0.0, 0.0, 0.0, 1.0, f64::NAN],
        buttons: vec![false; 16],
    });
    app.idle(3);
    assert!(app.rects().iter().any(|(n, _)| n == "controls-header"));
    let active = app.bench.controls.gamepads.active().unwrap();
    // The joystick layout: the lever on axis 3, pulled back (+1) is idle; axis 4 is bound to
    // nothing, so its NaN goes unsaid.
    assert_eq!(active.controls.throttle, Some(0.0));
    assert!(app.bench.notices.is_empty(), "{:?}", app.bench.notices);
}

#[test]
fn on_a_phone_the_touch_stick_pitches_up_and_the_throttle_stays_where_put() {
    let (mut app, _) = HeadlessApp::new("", egui::vec2(390.0, 800.0));
    app.bench.controls.touch.shown = true;
    app.idle(3);
    let rect =
        |app: &HeadlessApp, name: &str| app.rect(name).unwrap_or_else(|| panic!("no {name}"));
    let stick = rect(&app, "touch-stick");
    let view = rect(&app, "view:main");
    assert!(
        view.contains_rect(stick),
        "the stick lies over the flight view"
    );
    let level = app.model.readout().euler_deg[1];
    let centre = stick.center();
    app.run(vec![touch(7, egui::TouchPhase::Start, centre)]);
    // Pulled toward the pilot, two thirds of the travel.
    let pulled = centre + egui::vec2(0.0, stick.height() / 3.0);
    app.run(vec![touch(7, egui::TouchPhase::Move, pulled)]);
    app.idle(90);
    let up = app.model.readout().euler_deg[1];
    assert!(up > level + 15.0, "θ {level:.1}° → {up:.1}°");
    let held_pitch = app.model.sim().inputs().pitch;
    // A second finger on the throttle while the stick is held: near idle.
    let throttle = rect(&app, "touch-throttle");
    let low = egui::pos2(
        throttle.center().x,
        throttle.bottom() - 0.1 * throttle.height(),
    );
    app.run(vec![touch(8, egui::TouchPhase::Start, low)]);
    app.idle(2);
    let set = app.model.sim().inputs().throttle;
    assert!((set - 0.1).abs() < 0.02, "throttle {set}");
    app.run(vec![
        touch(8, egui::TouchPhase::End, low),
        touch(7, egui::TouchPhase::End, pulled),
    ]);
    app.idle(30);
    assert_eq!(app.model.sim().inputs().throttle, set, "the throttle stays");
    assert!(
        app.model.sim().inputs().pitch < held_pitch - 0.5,
        "the stick springs back: {held_pitch} → {}",
        app.model.sim().inputs().pitch
    );
    // A key hides them.
    app.run(vec![key_pressed(egui::Key::ArrowUp)]);
    app.idle(1);
    assert!(!app.rects().iter().any(|(n, _)| n == "touch-stick"));
}

/// A phone's page, 390 × 844 points: a one-finger swipe in the gutter beside the views scrolls
/// the column until every view and the plot have been on screen; the touch controls never lie
/// over the top bar, however far it is scrolled; Panels opens a strip of almost half the screen.
#[test]
fn on_a_phone_a_swipe_beside_the_views_scrolls_to_every_view_and_the_plot() {
    let (mut app, _) = HeadlessApp::new("", egui::vec2(390.0, 844.0));
    app.bench.controls.touch.shown = true;
    app.idle(3);
    let gutter = app.rect("scroll gutter").expect("a scroll gutter");
    let central = app.rect("central").expect("the central area");
    assert!(
        gutter.width() >= 30.0 && gutter.height() > 600.0,
        "{gutter:?}"
    );
    let mut seen: std::collections::BTreeSet<String> = Default::default();
    let x = gutter.center().x;
    for swipe in 0..12 {
        for (name, r) in app.rects() {
            if (name.starts_with("view:") || name == "plots") && central.intersects(r) {
                seen.insert(name);
            }
        }
        if let Some(stick) = app.rect("touch-stick") {
            assert!(
                stick.top() >= central.top(),
                "swipe {swipe}: the stick {stick:?} lies over the top bar (central {central:?})"
            );
        }
        let before = app.rect("view:main").unwrap();
        let id = 20 + swipe;
        let (from, to) = (egui::pos2(x, 700.0), egui::pos2(x, 300.0));
        // As the browser's touch events reach egui: the touch, and the primary pointer with it.
        let button = primary_button;
        app.run(vec![
            touch(id, egui::TouchPhase::Start, from),
            egui::Event::PointerMoved(from),
            button(from, true),
        ]);
        for k in 1..=8 {
            let p = from + (to - from) * (k as f32 / 8.0);
            app.run(vec![
                touch(id, egui::TouchPhase::Move, p),
                egui::Event::PointerMoved(p),
            ]);
        }
        app.run(vec![
            touch(id, egui::TouchPhase::End, to),
            button(to, false),
            egui::Event::PointerGone,
        ]);
        app.idle(2);
        let after = app.rect("view:main").unwrap();
        if swipe == 0 {
            assert!(
                after.top() < before.top() - 100.0,
                "the swipe did not scroll: {before:?} → {after:?}"
            );
        }
    }
    for name in [
        "view:main",
        "view:sphere",
        "view:nadir",
        "view:zenith",
        "plots",
    ] {
        assert!(seen.contains(name), "{name} was never on screen: {seen:?}");
    }
    // The Panels strip.
    app.bench.panels_open = Some(true);
    app.idle(3);
    let top = app.rect("central").unwrap().top();
    assert!(top > 844.0 * 0.4, "the panels strip ends at {top} of 844");
}

/// At 1280 points the top bar keeps to one row with a pad plugged in, and replaying a log with a
/// long file name (the names are cut, the whole one in the hover text).
#[test]
fn the_top_bar_keeps_to_one_row_at_1280_with_a_pad_and_a_long_log_name() {
    let (mut app, socket) = app();
    socket.borrow_mut().push(DeviceReading {
        name: "Logitech Extreme 3D Pro Flight Stick With Twist Rudder (Vendor: 046d Product: c215)"
            .into(),
        ..pad([0.0; 4], &[])
    });
    app.idle(3);
    let one_row = |app: &HeadlessApp, what: &str, names: [&str; 2]| {
        let panels = app.rect("panels").unwrap();
        let below = app
            .rects()
            .into_iter()
            .filter(|(n, _)| names.contains(&n.as_str()))
            .map(|(_, r)| r)
            .collect::<Vec<_>>();
        assert!(!below.is_empty(), "{what}: no device label or log button");
        for r in below {
            assert!(
                (r.center().y - panels.center().y).abs() < 4.0,
                "{what}: the top bar wrapped: {r:?} below Panels {panels:?}; the bar: {:?}",
                app.rects()
                    .into_iter()
                    .filter(|(_, r)| r.top() < 50.0)
                    .map(|(n, r)| format!("{n} {:.0}-{:.0}@{:.0}", r.left(), r.right(), r.top()))
                    .collect::<Vec<_>>()
            );
        }
    };
    one_row(&app, "with a pad", ["device", "open-log"]);
    let dir = std::env::temp_dir().join(format!("stereoflight-long-name-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let long = dir.join("a-very-long-flight-log-name-from-the-flight-test-campaign-2026-12-21.csv");
    std::fs::copy(
        concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/tests/logs/jsbsim/f16-loop.csv"
        ),
        &long,
    )
    .unwrap();
    app.bench
        .log_inbox
        .push(stereoflight::ui::log_panel::LogRequest::Path(long.clone()));
    app.idle(3);
    assert!(app.model.replay().is_some());
    one_row(
        &app,
        "replaying a log with a long name",
        ["device", "close-log-top"],
    );
    std::fs::remove_dir_all(&dir).ok();
}

/// At 1280 × 720, teach mode's section comes first in the panel (its sliders in sight), and a
/// lesson's goal at hand stays pinned above the panels however far they are scrolled.
#[test]
fn teach_comes_first_and_the_goal_at_hand_stays_in_sight() {
    let (mut app, _) = HeadlessApp::new("lesson=vertical-breaks-euler", egui::vec2(1280.0, 720.0));
    app.idle(3);
    let goal = app
        .rect("pinned-goal")
        .expect("the goal at hand over the panels");
    // Scroll the panels down: the goal stays where it is.
    let over_panel = egui::pos2(150.0, 400.0);
    for _ in 0..6 {
        app.run(vec![
            egui::Event::PointerMoved(over_panel),
            egui::Event::MouseWheel {
                unit: egui::MouseWheelUnit::Point,
                delta: egui::vec2(0.0, -200.0),
                modifiers: egui::Modifiers::NONE,
                phase: egui::TouchPhase::Move,
                source: egui::MouseWheelSource::Unknown,
            },
        ]);
    }
    app.idle(3);
    assert_eq!(
        app.rect("pinned-goal"),
        Some(goal),
        "the goal scrolled away"
    );
    // Teach mode: its section at the top of the panel.
    app.bench.teach = true;
    app.idle(3);
    let teach = app.rect("teach-section").expect("the teach section");
    assert!(
        teach.top() < 200.0,
        "the teach section starts at {}",
        teach.top()
    );
}

/// On a phone the keys' window fits the screen (each key over its meaning) and the touch
/// controls, which would lie over it, are hidden while it is open.
#[test]
fn on_a_phone_the_keys_window_fits_the_screen_and_hides_the_touch_controls() {
    // iPhone 14's viewport in Playwright's descriptor, the shorter of the phones tested.
    let size = egui::vec2(390.0, 664.0);
    let (mut app, _) = HeadlessApp::new("", size);
    app.bench.controls.touch.shown = true;
    app.idle(3);
    assert!(app.rect("touch-stick").is_some(), "the stick before");
    let help = app.rect("help").expect("the ? button");
    app.tap(3, help.center());
    let window = app.rect("help-window").expect("the keys' window opens");
    let screen = egui::Rect::from_min_size(egui::Pos2::ZERO, size);
    assert!(
        screen.contains_rect(window),
        "the keys' window {window:?} lies off the screen {screen:?}"
    );
    assert!(
        app.rect("touch-stick").is_none(),
        "the stick lies over the keys' window"
    );
    assert!(
        !window.intersects(help),
        "the keys' window {window:?} covers the ? that closes it"
    );
    app.tap(4, help.center());
    assert!(app.rect("help-window").is_none(), "a second tap closes it");
    assert!(app.rect("touch-stick").is_some(), "the stick again");
}

/// A quick tap is a tap however slowly the frames around it are drawn: its press and release
/// reach egui in frames 1.5 s apart (a phone drawing four views at its device scale, or a
/// software renderer), and Play still plays.
#[test]
fn a_tap_between_slow_frames_still_clicks() {
    let (mut app, _) = HeadlessApp::new("autoplay=0", egui::vec2(390.0, 844.0));
    app.idle(3);
    assert!(app.model.paused());
    let play = app.rect("play").expect("the Play button").center();
    app.run(vec![
        egui::Event::PointerMoved(play),
        primary_button(play, true),
    ]);
    app.stall(1.5);
    app.run(vec![primary_button(play, false), egui::Event::PointerGone]);
    app.idle(2);
    assert!(!app.model.paused(), "the tap did not play");
}
