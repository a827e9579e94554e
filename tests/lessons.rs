//! Exercises that check themselves, on the model alone (no UI): a built-in lesson completed by
//! setting the attitude as teach mode does and by flying a figure, each goal done in order and
//! reported once; a page's own goals with a bad one, which is named while the others work; an
//! unknown lesson named with the valid ones.

use stereoflight::app_model::{AppModel, Command};
use stereoflight::attitude::Euler;
use stereoflight::autopilot::Figure;
use stereoflight::options::AppOptions;

fn model(query: &str) -> AppModel {
    let (options, notices) = AppOptions::from_query(query);
    assert!(notices.is_empty(), "the options read: {notices:?}");
    AppModel::new(&options).0
}

/// Frames of 1/60 s of wall time, as the app advances the model.
fn frames(model: &mut AppModel, n: usize) {
    for _ in 0..n {
        model.advance(1.0 / 60.0);
    }
}

/// Sets the attitude as the teach sliders do (paused), and holds it two and a half seconds
/// (goals hold for wall time, paused or not).
fn hold(model: &mut AppModel, psi: f64, theta: f64, phi: f64) {
    model
        .execute(Command::SetAttitude(Euler::from_degrees(psi, theta, phi)))
        .unwrap();
    frames(model, 150);
}

fn done_ids(model: &mut AppModel) -> Vec<String> {
    model.take_goals_done().into_iter().map(|g| g.id).collect()
}

#[test]
fn the_vertical_lesson_is_completed_step_by_step() {
    // Chosen by the page's option, beside a page's own exercises (listed first).
    let mut m = model(
        "lesson=vertical-breaks-euler&goals=[{\"prompt\":\"later\",\"when\":{\"quantity\":\"t\",\"op\":\">\",\"value\":1e9}}]",
    );
    let lesson = m.lessons().followed_lesson().expect("lesson= chooses one");
    assert_eq!(lesson.title, "Why the vertical breaks Euler angles");
    assert_eq!(
        m.lessons().followed(),
        Some(2),
        "the second built-in, after the page's own"
    );
    hold(&mut m, 0.0, 85.0, 0.0);
    let lesson = m.lessons().followed_lesson().unwrap();
    assert!(
        lesson.is_done(0) && !lesson.is_done(1),
        "θ ≥ 80° done, the digits not yet"
    );
    assert!(
        m.paused(),
        "teach mode's attitude pauses; the hold ran anyway"
    );
    hold(&mut m, 0.0, 89.9, 0.0);
    let lesson = m.lessons().followed_lesson().unwrap();
    let r = m.readout();
    assert!(
        lesson.is_done(1) && lesson.is_done(2),
        "2.5 digits lost, and the zenith chart: {:?} {:?} {}",
        r.chart,
        r.zenith_digits_lost,
        r.digits_lost
    );
    // δ = ψ − φ = 30°.
    hold(&mut m, 40.0, 89.9, 10.0);
    assert_eq!(m.lessons().followed_lesson().unwrap().done_count(), 4);
    assert_eq!(done_ids(&mut m), ["steep", "digits", "zenith", "delta"]);
    assert!(done_ids(&mut m).is_empty(), "each goal is reported once");
    // Start again: every goal open to be done again, the first first.
    m.execute(Command::RestartLesson).unwrap();
    let lesson = m.lessons().followed_lesson().unwrap();
    assert_eq!(lesson.done_count(), 0);
    assert_eq!(lesson.current(), Some(0));
}

#[test]
fn the_hammerhead_lesson_follows_the_figure() {
    let mut m = model("");
    let index = m
        .lessons()
        .list()
        .iter()
        .position(|l| l.title == "Switching charts through a hammerhead")
        .unwrap();
    m.execute(Command::FollowLesson(Some(index))).unwrap();
    m.execute(Command::StartFigure(Figure::Hammerhead)).unwrap();
    for _ in 0..(40 * 60) {
        frames(&mut m, 1);
        if m.lessons().followed_lesson().unwrap().done_count() == 4 {
            break;
        }
    }
    assert_eq!(
        m.lessons().followed_lesson().unwrap().done_count(),
        4,
        "t = {}",
        m.readout().t
    );
    m.execute(Command::FollowLesson(None)).unwrap();
    assert!(m.lessons().followed_lesson().is_none());
}

#[test]
fn a_pages_goals_are_followed_and_a_bad_one_is_named() {
    let goals = r#"[{"id":"zen","prompt":"Into the zenith chart","when":{"quantity":"chart","op":"is","value":"zenith"}},
        {"prompt":"x","when":{"quantity":"gamma","op":">","value":1}},
        {"id":"steep","prompt":"Steeper than 80°","when":{"quantity":"abs_theta_deg","op":">","value":80}}]"#;
    let query = format!("goals={}", goals.replace('%', "%25").replace('&', "%26"));
    let (options, option_notices) = AppOptions::from_query(&query);
    assert!(option_notices.is_empty(), "{option_notices:?}");
    let (mut m, notices) = AppModel::new(&options);
    assert_eq!(
        m.lessons().followed(),
        Some(0),
        "the page's exercises are followed"
    );
    assert_eq!(m.lessons().list()[0].goals.len(), 2);
    let named: Vec<_> = notices
        .iter()
        .filter(|n| n.key == "goals")
        .map(|n| n.message.clone())
        .collect();
    assert_eq!(named.len(), 1, "{named:?}");
    assert!(
        named[0].starts_with("goal 2, when: unknown quantity 'gamma'")
            && named[0].ends_with("; the other 2 goals still work"),
        "{}",
        named[0]
    );
    hold(&mut m, 0.0, 88.0, 0.0);
    assert_eq!(done_ids(&mut m), ["zen", "steep"]);
    // New goals replace the page's own; the built-in lessons stay.
    let builtin = m.lessons().list().len() - 1;
    let notices = m.set_goals("[1]");
    assert_eq!(m.lessons().list().len(), builtin, "no goal could be used");
    assert_eq!(m.lessons().followed(), None);
    assert!(
        notices[0].message.ends_with("; no goal could be used"),
        "{notices:?}"
    );
}

#[test]
fn an_unknown_lesson_is_named_with_the_valid_ones() {
    let (options, _) = AppOptions::from_query("lesson=loops");
    let (m, notices) = AppModel::new(&options);
    assert_eq!(m.lessons().followed(), None);
    let text: Vec<String> = notices.iter().map(ToString::to_string).collect();
    assert_eq!(
        text,
        [
            "lesson: unknown lesson 'loops' (valid: sphere-and-symbol, vertical-breaks-euler, hammerhead-switching); no lesson chosen"
        ]
    );
}
