//! Exercises that check themselves, through the whole app (headless): a built-in
//! lesson completed by driving the teach mode's attitude and a figure, each goal marked done in
//! order; a page's own goals with a bad one, which is named while the others work.

use eframe::egui;
use stereoflight::app_model::Command;
use stereoflight::attitude::Euler;
use stereoflight::ui::headless::HeadlessApp;

fn app(query: &str) -> HeadlessApp {
    HeadlessApp::new(query, egui::vec2(1280.0, 720.0)).0
}

/// Sets the attitude as the teach sliders do, and holds it two and a half seconds (goals hold for
/// wall time: teach mode pauses the flight).
fn hold(app: &mut HeadlessApp, psi: f64, theta: f64, phi: f64) {
    app.bench
        .send(Command::SetAttitude(Euler::from_degrees(psi, theta, phi)));
    app.idle(150);
}

#[test]
fn the_vertical_lesson_is_completed_step_by_step() {
    // Chosen by the page's option, beside a page's own exercises (listed first).
    let mut app = app(
        "lesson=vertical-breaks-euler&goals=[{\"prompt\":\"later\",\"when\":{\"quantity\":\"t\",\"op\":\">\",\"value\":1e9}}]",
    );
    let index = app
        .bench
        .lesson
        .expect("the lesson= option chooses a lesson");
    assert_eq!(
        app.bench.lessons[index].title,
        "Why the vertical breaks Euler angles"
    );
    hold(&mut app, 0.0, 85.0, 0.0);
    let lesson = &app.bench.lessons[index];
    assert!(
        lesson.is_done(0) && !lesson.is_done(1),
        "θ ≥ 80° done, the digits not yet"
    );
    hold(&mut app, 0.0, 89.9, 0.0);
    let lesson = &app.bench.lessons[index];
    let r = app.model.readout();
    assert!(
        lesson.is_done(1) && lesson.is_done(2),
        "2.5 digits lost, and the zenith chart: {} {} {:?} {:?} {} {}",
        lesson.is_done(1),
        lesson.is_done(2),
        r.chart,
        r.zenith_digits_lost,
        r.digits_lost,
        lesson.held_s(2)
    );
    // δ = ψ − φ = 30°.
    hold(&mut app, 40.0, 89.9, 10.0);
    let lesson = &app.bench.lessons[index];
    assert_eq!(lesson.done_count(), 4);
    let ids: Vec<&str> = app.bench.goals_done.iter().map(|g| g.id.as_str()).collect();
    assert_eq!(ids, ["steep", "digits", "zenith", "delta"]);
}

#[test]
fn the_hammerhead_lesson_follows_the_figure() {
    let mut app = app("");
    let index = app
        .bench
        .lessons
        .iter()
        .position(|l| l.title == "Switching charts through a hammerhead")
        .unwrap();
    app.bench.lesson = Some(index);
    app.bench.send(Command::StartFigure(
        stereoflight::autopilot::Figure::Hammerhead,
    ));
    for _ in 0..(40 * 60) {
        app.idle(1);
        if app.bench.lessons[index].done_count() == 4 {
            break;
        }
    }
    assert_eq!(
        app.bench.lessons[index].done_count(),
        4,
        "t = {}",
        app.model.readout().t
    );
}

#[test]
fn a_pages_goals_are_followed_and_a_bad_one_is_named() {
    let goals = r#"[{"id":"zen","prompt":"Into the zenith chart","when":{"quantity":"chart","op":"is","value":"zenith"}},
        {"prompt":"x","when":{"quantity":"gamma","op":">","value":1}},
        {"id":"steep","prompt":"Steeper than 80°","when":{"quantity":"abs_theta_deg","op":">","value":80}}]"#;
    let query = format!("goals={}", goals.replace('%', "%25").replace('&', "%26"));
    let (mut app, notices) = HeadlessApp::new(&query, egui::vec2(1280.0, 720.0));
    assert!(notices.is_empty(), "the options read: {notices:?}");
    assert_eq!(
        app.bench.lesson,
        Some(0),
        "the page's exercises are followed"
    );
    assert_eq!(app.bench.lessons[0].goals.len(), 2);
    let named: Vec<_> = app
        .bench
        .notices
        .iter()
        .filter(|n| n.key == "goals")
        .map(|n| n.message.clone())
        .collect();
    assert_eq!(named.len(), 1, "{named:?}");
    assert!(
        named[0].starts_with("goal 2, when: unknown quantity \"gamma\""),
        "{}",
        named[0]
    );
    hold(&mut app, 0.0, 88.0, 0.0);
    let ids: Vec<&str> = app.bench.goals_done.iter().map(|g| g.id.as_str()).collect();
    assert_eq!(ids, ["zen", "steep"]);
}
