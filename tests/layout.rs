//! The app's layout, run headless through egui (no GPU: the views draw a placeholder of the
//! same size): every layout settles within a few frames and then keeps every view and panel
//! where it is while the aircraft flies. A layout that moves a little every frame recreates the
//! views' textures every frame, and a panel sized from its own last content creeps to nothing.

#![cfg(feature = "app")]

use eframe::egui;
use stereoflight::autopilot::Figure;
use stereoflight::ui::headless::HeadlessApp;

/// Runs `frames` frames of the app at `size` points for `query`, mid-hammerhead, and returns
/// the named rectangles of each frame.
fn frames(query: &str, size: egui::Vec2, frames: usize) -> Vec<Vec<(String, egui::Rect)>> {
    let (mut app, notices) = HeadlessApp::new(query, size);
    assert!(notices.is_empty(), "{query}: {notices:?}");
    app.model.start_figure(Figure::Hammerhead);
    app.model.play();
    (0..frames)
        .map(|_| {
            app.run(vec![]);
            app.rects()
        })
        .collect()
}

/// After the first `settle` frames, every frame's rectangles equal the last frame's.
fn assert_steady(query: &str, size: egui::Vec2) -> Vec<(String, egui::Rect)> {
    let settle = 4;
    let all = frames(query, size, 40);
    let last = all.last().expect("frames").clone();
    assert!(
        last.iter().any(|(k, _)| k.starts_with("view:")),
        "{query}: no view drawn"
    );
    for (i, rects) in all.iter().enumerate().skip(settle) {
        assert_eq!(
            rects, &last,
            "{query} at {size:?}: the layout moved at frame {i}"
        );
    }
    last
}

fn rect<'a>(rects: &'a [(String, egui::Rect)], name: &str) -> &'a egui::Rect {
    &rects
        .iter()
        .find(|(k, _)| k == name)
        .unwrap_or_else(|| panic!("no rectangle '{name}' in {rects:?}"))
        .1
}

#[test]
fn the_full_layout_is_steady_and_keeps_its_plot_panel() {
    let rects = assert_steady("", egui::vec2(1280.0, 720.0));
    // The plots panel keeps its default 230 points, so the flight view ends well above the
    // bottom of the window (a panel that creeps down to its 60-point minimum fails here).
    let plots = rect(&rects, "plots");
    assert!(plots.height() >= 200.0, "the plots panel shrank: {plots:?}");
    let main = rect(&rects, "view:main");
    assert!(
        main.bottom() <= plots.top() + 1.0,
        "the flight view {main:?} runs under the plots {plots:?}"
    );
}

#[test]
fn every_view_and_ui_mode_is_steady() {
    for view in [
        "overview",
        "sphere",
        "nadir",
        "zenith",
        "flight",
        "compare",
        "threshold",
    ] {
        for ui in ["full", "minimal", "none"] {
            assert_steady(&format!("view={view}&ui={ui}"), egui::vec2(1280.0, 720.0));
        }
    }
}

#[test]
fn the_phone_layout_is_steady_and_fits_the_width() {
    for view in ["overview", "compare", "threshold", "sphere"] {
        let rects = assert_steady(&format!("view={view}"), egui::vec2(390.0, 844.0));
        // The top bar wraps its sliders onto new rows rather than running off the screen.
        assert!(rects.iter().any(|(k, _)| k == "scrub"), "no time scrubber");
        for (name, r) in &rects {
            assert!(
                r.right() <= 390.5,
                "view={view}: '{name}' runs off a 390-point screen: {r:?}"
            );
        }
    }
}

/// The views' rectangles of the layout of `query` at `size`, after it settles, with teach mode
/// on or off.
fn views_of(query: &str, size: egui::Vec2, teach: bool) -> Vec<(String, egui::Rect)> {
    let (mut app, notices) = HeadlessApp::new(query, size);
    assert!(notices.is_empty(), "{query}: {notices:?}");
    app.bench.teach = teach;
    app.idle(6);
    app.rects()
        .into_iter()
        .filter(|(k, _)| k.starts_with("view:"))
        .collect()
}

#[test]
fn teach_mode_puts_each_explanation_under_its_view_and_keeps_every_view() {
    let room = stereoflight::ui::EXPLANATION_ROOM;
    let layouts = [
        ("", egui::vec2(1280.0, 720.0)),
        ("", egui::vec2(1600.0, 1000.0)),
        ("", egui::vec2(390.0, 844.0)),
        ("view=sphere", egui::vec2(1280.0, 720.0)),
        ("view=threshold", egui::vec2(1280.0, 720.0)),
        ("view=compare", egui::vec2(1280.0, 720.0)),
        ("view=overview&ui=minimal", egui::vec2(1280.0, 720.0)),
    ];
    for (query, size) in layouts {
        let plain = views_of(query, size, false);
        let taught = views_of(query, size, true);
        let names =
            |v: &[(String, egui::Rect)]| v.iter().map(|(k, _)| k.clone()).collect::<Vec<_>>();
        assert_eq!(
            names(&taught),
            names(&plain),
            "{query} at {size:?}: teach mode lost a view"
        );
        for ((name, t), (_, p)) in taught.iter().zip(&plain) {
            assert!(
                t.width() >= p.width() - 1.0 && t.height() >= p.height() - room - 1.0,
                "{query} at {size:?}: in teach mode '{name}' is {t:?}, outside it {p:?}"
            );
            // On the screen (the phone's views stack in a scrolling column: there only across).
            let on_screen = if size.x < 720.0 {
                t.left() >= -0.5 && t.right() <= size.x + 0.5
            } else {
                egui::Rect::from_min_size(egui::Pos2::ZERO, size)
                    .expand(0.5)
                    .contains_rect(*t)
            };
            assert!(
                on_screen,
                "{query} at {size:?}: '{name}' {t:?} is off the screen"
            );
        }
        for (i, (a, ra)) in taught.iter().enumerate() {
            for (b, rb) in &taught[i + 1..] {
                assert!(
                    ra.intersect(*rb).area() < 1.0,
                    "{query} at {size:?}: in teach mode '{a}' {ra:?} and '{b}' {rb:?} overlap"
                );
            }
        }
    }
}

/// A dive into the ground ends the flight there, and the app says so over the views with a way
/// on (Reset), instead of flying on below the ground.
#[test]
fn a_flight_into_the_ground_stops_there_and_says_so() {
    use stereoflight::attitude::Euler;
    use stereoflight::sim::Halt;
    let (mut app, _) = HeadlessApp::new("", egui::vec2(1280.0, 720.0));
    app.model.set_attitude(Euler::from_degrees(0.0, -80.0, 0.0));
    app.model.set_time_scale(4.0).unwrap();
    app.model.play();
    let mut frames = 0;
    while app.model.sim().halt().is_none() && frames < 2000 {
        app.run(vec![]);
        frames += 1;
    }
    let halt = app.model.sim().halt();
    assert!(
        matches!(halt, Some(Halt::GroundContact { .. })),
        "{halt:?} after {frames} frames"
    );
    let t = app.model.sim().t();
    assert!(app.model.sim().state().altitude() <= 0.0);
    app.idle(3);
    assert_eq!(app.model.sim().t(), t, "the flight stays stopped");
    assert!(
        app.rects().iter().any(|(k, _)| k == "halt"),
        "no notice of the halt"
    );
    app.model.reset();
    app.idle(2);
    assert!(app.model.sim().halt().is_none());
    assert!(!app.rects().iter().any(|(k, _)| k == "halt"));
}

/// The characters of every line of code in `dir` (comments left out), recursively.
fn characters_of_code(dir: &std::path::Path, into: &mut std::collections::BTreeSet<char>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            characters_of_code(&path, into);
        } else if path.extension().is_some_and(|e| e == "rs") {
            let text = std::fs::read_to_string(&path).unwrap();
            for line in text.lines().filter(|l| !l.trim_start().starts_with("//")) {
                into.extend(line.chars());
            }
        }
    }
}

/// Every character the UI can write (those of the code's lines, which hold its text, and of
/// the built-in lessons) has a glyph in both of the app's font families: nothing is drawn as a
/// box. (Each headless test also fails on a missing glyph as it draws: `HeadlessApp` sets
/// egui's `MissingGlyphPolicy::Panic`.)
#[test]
fn every_character_the_ui_writes_has_a_glyph_in_both_families() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut chars: std::collections::BTreeSet<char> = (' '..='~').collect();
    characters_of_code(&root.join("src"), &mut chars);
    for entry in std::fs::read_dir(root.join("assets/lessons")).unwrap() {
        chars.extend(
            std::fs::read_to_string(entry.unwrap().path())
                .unwrap()
                .chars(),
        );
    }
    chars.retain(|c| !c.is_control());
    assert!(
        chars.contains(&'✔') && chars.contains(&'ψ'),
        "the scan reads the UI's text"
    );
    let (mut app, _) = HeadlessApp::new("", egui::vec2(1280.0, 720.0));
    app.run(vec![]);
    let mut missing = Vec::new();
    for family in [egui::FontFamily::Proportional, egui::FontFamily::Monospace] {
        let font = egui::FontId::new(14.0, family.clone());
        for &c in &chars {
            if !app.ctx.fonts_mut(|f| f.has_glyph(&font, c)) {
                missing.push(format!("{c:?} (U+{:04X}) in {family:?}", c as u32));
            }
        }
    }
    assert!(missing.is_empty(), "no glyph for {}", missing.join(", "));
}
