//! A flight log replayed in the app: opened by a drop on the window or the picker's
//! inbox, shown in every view and readout, played, scrubbed over the whole log, and closed
//! again to the live flight as it was; a bad file is a notice and changes nothing.
#![cfg(feature = "app")]

mod support;

use std::path::{Path, PathBuf};

use eframe::egui;
use serde_json::Value;
use stereoflight::app_model::Command;
use stereoflight::attitude::Chart;
use stereoflight::ui::headless::{HeadlessApp, key_pressed};
use stereoflight::ui::log_panel::LogRequest;
use support::*;

fn fixture(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/logs")
        .join(name)
}

/// A file dropped on the window, as egui-winit delivers one.
#[derive(Debug)]
struct Dropped(PathBuf);

impl egui::DroppedFile for Dropped {
    fn path(&self) -> &Path {
        &self.0
    }

    fn bytes(&self) -> Result<Vec<u8>, String> {
        std::fs::read(&self.0).map_err(|e| e.to_string())
    }
}

fn app() -> HeadlessApp {
    HeadlessApp::new("", egui::vec2(1280.0, 720.0)).0
}

#[test]
fn a_dropped_log_replaces_the_live_flight_until_closed() {
    let mut app = app();
    app.idle(30);
    let live_t = app.model.readout().t;
    app.model.pause();
    app.drop_file(std::sync::Arc::new(Dropped(fixture("jsbsim/f16-loop.csv"))));
    app.idle(2);
    let replay = app.model.replay().expect("the dropped log is replayed");
    assert_eq!(replay.log().len(), 1921);
    let r = app.model.readout();
    assert_eq!(r.phase, "log");
    assert!(r.t > 0.0 && r.t < 0.1, "playing from the start: {}", r.t);
    // Over the top: held in zenith coordinates, one switch so far, the log's altitude.
    app.bench.send(Command::SeekLog(10.4));
    app.idle(1);
    let r = app.model.readout();
    assert_eq!(r.t, 10.4);
    assert_eq!(r.chart, Chart::Zenith);
    assert!(r.euler_deg[1] > 85.0, "{:?}", r.euler_deg);
    assert!(r.digits_lost > 2.0);
    assert_eq!(app.model.switches().count(), 1);
    assert!(
        (r.altitude - 13_583.136_076_178 * 0.3048).abs() < 1e-6, // the CSV's 13 583 ft at 10.4 s
        "{}",
        r.altitude
    );
    let (nadir, zenith) = app.model.trails();
    assert!(!zenith.is_empty() && !nadir.is_empty());
    assert!(!app.model.plot_points().is_empty());
    // Paused after the seek; Play runs on at the chosen speed, over the whole log.
    assert!(app.model.paused());
    app.bench.send(Command::SetTimeScale(8.0));
    app.bench.send(Command::Play);
    app.idle(61);
    let t = app.model.readout().t;
    assert!((t - (10.4 + 8.0)).abs() < 0.2, "{t}");
    // The end of the log stops the playhead there.
    app.bench.send(Command::SetTimeScale(64.0));
    app.idle(60);
    assert_eq!(app.model.readout().t, 32.0);
    assert!(app.model.paused());
    assert_eq!(app.model.switches().count(), 3);
    // Back to the live flight, where it was and as it was: paused before the log, paused now.
    app.bench.send(Command::CloseLog);
    app.idle(1);
    assert!(app.model.replay().is_none());
    let r = app.model.readout();
    assert_ne!(r.phase, "log");
    assert_eq!(r.t, live_t);
    assert!(app.model.paused(), "it was paused: it stays paused");
    // A live flight running when a log opens runs on when it closes.
    app.bench.send(Command::Play);
    app.idle(2);
    app.bench
        .log_inbox
        .push(LogRequest::Path(fixture("jsbsim/f16-loop.csv")));
    app.idle(3);
    assert!(app.model.replay().is_some());
    app.bench.send(Command::CloseLog);
    app.idle(2);
    assert!(!app.model.paused(), "it was running: it runs again");
}

#[test]
fn a_bad_file_is_a_notice_and_changes_nothing() {
    let mut app = app();
    app.idle(10);
    let dir = TempDir::new("replay-bad");
    let bad = dir.join("columns.csv");
    std::fs::write(&bad, "when,a,b\n1,2,3\n").unwrap();
    app.drop_file(std::sync::Arc::new(Dropped(bad)));
    app.idle(1);
    assert!(app.model.replay().is_none());
    let notice = app.bench.notices.last().expect("a notice");
    assert_eq!(notice.key, "log");
    assert!(
        notice.message.contains("columns.csv")
            && notice.message.contains("'when', 'a', 'b'")
            && notice.message.contains("stereoflight log FILE"),
        "{}",
        notice.message
    );
    assert!(notice.message.ends_with("the flight shown is unchanged"));
    // With a log open, a bad one leaves it open.
    app.bench
        .log_inbox
        .push(LogRequest::Path(fixture("ulog/loop-250hz.ulg")));
    app.idle(1);
    assert!(app.model.replay().is_some());
    app.bench.log_inbox.push(LogRequest::Bytes {
        name: "empty.ulg".into(),
        bytes: vec![],
    });
    app.idle(1);
    assert_eq!(app.model.replay().unwrap().log().len(), 5241);
    assert!(
        app.bench
            .notices
            .last()
            .unwrap()
            .message
            .contains("'empty.ulg' is empty")
    );
}

#[test]
fn the_app_and_the_cli_give_the_same_switch_log() {
    let mut app = app();
    app.bench
        .log_inbox
        .push(LogRequest::Path(fixture("ulog/loop-250hz.ulg")));
    app.idle(1);
    app.bench.send(Command::SeekLog(1e9));
    app.idle(1);
    let in_app: Vec<(f64, &str, &str)> = app
        .model
        .switches()
        .map(|s| (s.t, s.from.name(), s.to.name()))
        .collect();
    let out = succeeded(&["log", "tests/logs/ulog/loop-250hz.ulg"]);
    let cli: Value = serde_json::from_slice(&out.stdout).unwrap();
    let from_cli: Vec<(f64, &str, &str)> = cli["switches"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| {
            (
                s["t"].as_f64().unwrap(),
                s["from"].as_str().unwrap(),
                s["to"].as_str().unwrap(),
            )
        })
        .collect();
    assert_eq!(in_app, from_cli);
    // Θ changed in the app analyses the log again.
    let mut settings = app.model.settings().clone();
    settings.threshold_deg = 45.0;
    app.bench.send(Command::Apply(settings));
    app.idle(1);
    let first = app.model.switches().next().unwrap();
    assert!((first.theta.to_degrees() - 45.0).abs() < 0.5, "{first:?}");
}

#[test]
fn the_log_panel_and_the_way_back_are_laid_out() {
    let mut app = app();
    app.bench
        .log_inbox
        .push(LogRequest::Path(fixture("jsbsim/f16-loop.csv")));
    app.idle(3);
    let rects: Vec<String> = app.rects().into_iter().map(|(name, _)| name).collect();
    for name in ["close-log", "close-log-top", "scrub", "play", "log-scrub"] {
        assert!(rects.iter().any(|r| r == name), "{name} in {rects:?}");
    }
    // The Log panel's scrubber spans the panel.
    let panel_scrub = app.rect("log-scrub").unwrap();
    assert!(panel_scrub.width() > 250.0, "{panel_scrub:?}");
    // A click on the playhead's time beside it makes a field: a time typed there is sought.
    app.model.pause();
    let time = app.rect("log-time").expect("the playhead's time");
    assert!(
        time.left() >= panel_scrub.right(),
        "{time:?} beside {panel_scrub:?}"
    );
    app.click(time.center());
    // The field opens with the time selected: typing replaces it.
    app.run(vec![egui::Event::Text("12.5".into())]);
    app.run(vec![key_pressed(egui::Key::Enter)]);
    app.idle(2);
    assert_eq!(app.model.readout().t, 12.5);
    app.bench.send(Command::CloseLog);
    app.idle(2);
    let rects: Vec<String> = app.rects().into_iter().map(|(name, _)| name).collect();
    assert!(rects.iter().any(|r| r == "open-log"), "{rects:?}");
}

/// The app integrates a log's rates a slice a frame and ends with the drift the CLI computes
/// in one go, to the bit.
#[test]
fn the_drift_arrives_in_slices_and_equals_the_whole_analysis() {
    use stereoflight::app_model::Replay;
    use stereoflight::log::{AnalysisConfig, LogAnalysis};
    let log = LogRequest::Path(fixture("ulog/loop-250hz.ulg"))
        .read()
        .unwrap();
    let whole = LogAnalysis::of(&log, AnalysisConfig::default());
    let mut replay = Replay::new(log, AnalysisConfig::default().switching);
    assert!(replay.analysis().drift.is_empty());
    let mut progress = vec![];
    while let Some(p) = replay.drift_progress() {
        progress.push(p);
        replay.work(5000);
        assert!(progress.len() < 100, "the drift never finishes");
    }
    assert!(
        progress.len() > 3 && progress.windows(2).all(|w| w[1] > w[0]),
        "{progress:?}"
    );
    assert_eq!(replay.analysis().drift, whole.drift);
    assert_eq!(replay.analysis().summary, whole.summary);
}
