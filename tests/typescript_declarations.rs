//! `web/stereoflight.d.ts` against the Rust it declares: every string union holds exactly the
//! names the program takes (figures, views, UI modes, charts, schemes, aircraft, lessons, goal
//! quantities), `Options` exactly the page options, and `State` exactly the fields the page's
//! `state()` writes, both ways, so a name added or renamed on one side fails here until the other
//! agrees. (tests/e2e/dist.test.mjs checks the package's methods, attributes and events.)

use std::collections::BTreeSet;
use std::path::Path;

use stereoflight::app_model::AppModel;
use stereoflight::app_model::lessons::{BUILTIN_LESSONS, Quantity};
use stereoflight::attitude::{Chart, Scheme};
use stereoflight::autopilot::Figure;
use stereoflight::options::{AppOptions, AppView, KEYS, SIZE_KEYS, UiMode};

fn declarations() -> String {
    std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("web/stereoflight.d.ts"))
        .unwrap()
}

/// The names of `export type NAME = 'a' | 'b' …;`, which may run over several lines.
fn union(text: &str, name: &str) -> BTreeSet<String> {
    let start = format!("export type {name} =");
    let at = text
        .find(&start)
        .unwrap_or_else(|| panic!("stereoflight.d.ts declares no {name}"));
    let body = &text[at + start.len()..];
    let body = &body[..body.find(';').expect("a union ends with ;")];
    body.split('|')
        .filter(|part| !part.trim().is_empty())
        .map(|part| {
            let part = part.trim();
            assert!(
                part.starts_with('\'') && part.ends_with('\''),
                "{name}: {part} is not a string literal"
            );
            part.trim_matches('\'').to_string()
        })
        .collect()
}

/// The field names of `export interface NAME { … }` at its own level (nested objects' fields
/// are not its own).
fn fields(text: &str, name: &str) -> BTreeSet<String> {
    let start = format!("export interface {name} {{");
    let at = text
        .find(&start)
        .unwrap_or_else(|| panic!("stereoflight.d.ts declares no {name}"));
    let mut depth = 0;
    let mut out = BTreeSet::new();
    for line in text[at + start.len()..].lines() {
        let trimmed = line.trim();
        if depth == 0 && trimmed.starts_with('}') {
            break;
        }
        if depth == 0
            && !trimmed.starts_with("/**")
            && !trimmed.starts_with('*')
            && let Some((field, _)) = trimmed.split_once(':')
        {
            out.insert(field.trim_end_matches('?').to_string());
        }
        depth += trimmed.matches('{').count() as i32 - trimmed.matches('}').count() as i32;
    }
    out
}

fn set<'a>(names: impl IntoIterator<Item = &'a str>) -> BTreeSet<String> {
    names.into_iter().map(str::to_string).collect()
}

/// Both ways: what only one side has, said.
fn agree(what: &str, declared: BTreeSet<String>, program: BTreeSet<String>) {
    let only_declared: Vec<_> = declared.difference(&program).collect();
    let only_program: Vec<_> = program.difference(&declared).collect();
    assert!(
        only_declared.is_empty() && only_program.is_empty(),
        "{what}: declared in stereoflight.d.ts only: {only_declared:?}; in the program only: \
         {only_program:?}"
    );
}

#[test]
fn every_union_holds_the_names_the_program_takes() {
    let d = declarations();
    agree(
        "ManeuverName",
        union(&d, "ManeuverName"),
        set(Figure::ALL.map(Figure::name)),
    );
    agree(
        "ViewName",
        union(&d, "ViewName"),
        set(AppView::ALL.map(AppView::name)),
    );
    agree(
        "UiMode",
        union(&d, "UiMode"),
        set(UiMode::ALL.map(UiMode::name)),
    );
    agree(
        "ChartName",
        union(&d, "ChartName"),
        set(Chart::ALL.map(Chart::name)),
    );
    agree(
        "SchemeName",
        union(&d, "SchemeName"),
        set(Scheme::ALL.map(Scheme::name)),
    );
    agree(
        "AircraftName",
        union(&d, "AircraftName"),
        set(stereoflight::aircraft::builtin_names()),
    );
    agree(
        "LessonId",
        union(&d, "LessonId"),
        set(BUILTIN_LESSONS.map(|(id, _)| id)),
    );
    agree(
        "GoalQuantity",
        union(&d, "GoalQuantity"),
        set(Quantity::ALL.map(|(name, _)| name)),
    );
}

#[test]
fn the_options_are_the_page_options() {
    let d = declarations();
    let keys = set(KEYS.into_iter().chain(SIZE_KEYS));
    agree("Options", fields(&d, "Options"), keys.clone());
    agree(
        "StereoFlightAttributes",
        fields(&d, "StereoFlightAttributes"),
        keys,
    );
}

/// The fields the page's `state()` adds to the model's readout (src/web.rs).
const PAGE_FIELDS: [&str; 4] = ["halt", "log", "gamepad", "touch"];

#[test]
fn state_is_the_readout_and_the_pages_own_fields() {
    let (model, _) = AppModel::new(&AppOptions::default());
    let readout = serde_json::to_value(model.readout()).unwrap();
    let mut written: BTreeSet<String> = readout.as_object().unwrap().keys().cloned().collect();
    written.extend(set(PAGE_FIELDS));
    agree("State", fields(&declarations(), "State"), written);
    // Each page field is written by src/web.rs's state().
    let web =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("src/web.rs")).unwrap();
    for field in PAGE_FIELDS {
        assert!(
            web.contains(&format!("\"{field}\".into()")),
            "src/web.rs's state() does not write {field}"
        );
    }
}
