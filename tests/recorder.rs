//! The flight recorder: every step of the live flight is recorded, whatever moves
//! the aircraft between steps (figures' entries, teach mode, a change of scheme, a rewind); its
//! file is read back and the same inputs fly the same states to the last bit; the log reader
//! replays the file; and damaged files are refused with a message naming what is wrong.

use stereoflight::app_model::{AppModel, Command};
use stereoflight::attitude::{Euler, Scheme};
use stereoflight::autopilot::Figure;
use stereoflight::options::AppOptions;
use stereoflight::recorder::{FlightRecording, RecordingError, Verdict};

/// A flight with every kind of jump in it: level flight, a hammerhead (a trimmed entry), a
/// take-over by hand, teach mode's attitude, the scheme changed in flight, a look back and a
/// resume from there.
fn eventful_flight() -> AppModel {
    let (mut model, notices) = AppModel::new(&AppOptions::default());
    assert!(notices.is_empty());
    let frame = 1.0 / 60.0;
    let fly = |model: &mut AppModel, seconds: f64| {
        for _ in 0..(seconds / frame) as usize {
            model.advance(frame);
        }
    };
    fly(&mut model, 1.0);
    model
        .execute(Command::StartFigure(Figure::Hammerhead))
        .unwrap();
    fly(&mut model, 9.0);
    model.fly_manual(
        stereoflight::aircraft::ControlInputs {
            pitch: 0.1,
            roll: 0.2,
            yaw: 0.0,
            throttle: 0.0,
        },
        -0.1,
    );
    fly(&mut model, 1.0);
    // Teach mode pauses on setting an attitude; play flies on from it.
    model
        .execute(Command::SetAttitude(Euler::from_degrees(30.0, 89.9, 10.0)))
        .unwrap();
    model.execute(Command::Play).unwrap();
    fly(&mut model, 1.0);
    let mut settings = model.settings().clone();
    settings.scheme = Scheme::Quaternion;
    model.execute(Command::Apply(settings)).unwrap();
    fly(&mut model, 1.0);
    let back = model.sim().history().len() - 60;
    model.execute(Command::ScrubTo(Some(back))).unwrap();
    model.execute(Command::Play).unwrap();
    fly(&mut model, 1.0);
    model.execute(Command::SingleStep).unwrap();
    model
}

fn file_of(recording: &FlightRecording) -> String {
    let mut out = Vec::new();
    recording.write(&mut out, |_, _| {}).unwrap();
    String::from_utf8(out).unwrap()
}

#[test]
fn a_recorded_flight_flies_again_to_the_last_bit_from_its_file() {
    let model = eventful_flight();
    let recording = model.recording();
    assert!(
        recording.segments.len() >= 5,
        "a segment per jump: {}",
        recording.segments.len()
    );
    // 14 s of flying at 240 Hz, and the single step.
    assert_eq!(recording.steps(), 14 * 240 + 1);
    let text = file_of(recording);
    let (read, rows) = FlightRecording::read("flight.csv", &text).unwrap();
    assert_eq!(read.segments.len(), recording.segments.len());
    for (a, b) in read.segments.iter().zip(&recording.segments) {
        assert_eq!(
            (a.start, a.start_surfaces, a.start_t),
            (b.start, b.start_surfaces, b.start_t)
        );
        assert_eq!(a.config, b.config);
        assert_eq!(a.inputs, b.inputs, "the controls read back to the bit");
    }
    assert_eq!(
        read.verify(&rows).unwrap(),
        Verdict::Same {
            steps: 14 * 240 + 1
        }
    );
    // The live flight's last state is the recording's last row.
    let last = rows.lines.last().unwrap();
    let t: f64 = last.1.split(',').next().unwrap().parse().unwrap();
    assert_eq!(t, model.sim().t());
    // Writing it again from what was read gives the same file, byte for byte.
    assert_eq!(file_of(&read), text);
}

#[test]
fn a_state_changed_in_the_file_is_found_to_the_column() {
    let model = eventful_flight();
    let text = file_of(model.recording());
    // Line 200's altitude, one unit in the last place further up.
    let mut lines: Vec<String> = text.lines().map(String::from).collect();
    let mut fields: Vec<String> = lines[199].split(',').map(String::from).collect();
    let altitude: f64 = fields[4].parse().unwrap();
    fields[4] = format!("{:?}", f64::from_bits(altitude.to_bits() + 1));
    lines[199] = fields.join(",");
    let (read, rows) = FlightRecording::read("flight.csv", &(lines.join("\n") + "\n")).unwrap();
    match read.verify(&rows).unwrap() {
        Verdict::Differs { line, column, .. } => {
            assert_eq!((line, column.as_str()), (200, "altitude_m"))
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn damaged_files_are_refused_with_what_is_wrong() {
    let model = eventful_flight();
    let text = file_of(model.recording());
    let err = |t: &str| FlightRecording::read("flight.csv", t).unwrap_err();
    assert!(matches!(
        err("t,qw\n1,1\n"),
        RecordingError::NotARecording(_)
    ));
    let lines: Vec<&str> = text.lines().collect();
    // Cut off part-way.
    let truncated = lines[..lines.len() / 2].join("\n");
    let e = err(&truncated);
    assert!(matches!(e, RecordingError::Truncated { .. }), "{e}");
    assert!(e.to_string().contains("truncated"), "{e}");
    // From another version.
    let newer = text.replacen("{\"format\":1,", "{\"format\":2,", 1);
    assert_eq!(
        err(&newer).to_string(),
        "flight.csv is a flight recording of format 2; this build reads format 1 (a newer stereoflight wrote it)"
    );
    // A header that is not JSON, a control that is not a number, a row too many.
    assert!(
        err(&text.replacen("{\"format\"", "{format", 1))
            .to_string()
            .contains("header is not readable")
    );
    let mut bad_control: Vec<String> = lines.iter().map(|l| l.to_string()).collect();
    let row = &mut bad_control[10];
    *row = format!("{},NaN", row.rsplit_once(',').unwrap().0);
    let e = err(&bad_control.join("\n"));
    assert_eq!(
        e.to_string(),
        "flight.csv: line 11: 'NaN' is not a control's value"
    );
    let e = err(&format!("{text}{}\n", lines[5]));
    assert!(e.to_string().contains("past the last segment"), "{e}");
}

#[test]
fn the_log_reader_replays_a_recording_and_its_export_is_simulates_csv() {
    let model = eventful_flight();
    let recording = model.recording();
    let text = file_of(recording);
    let log = stereoflight::log::FlightLog::read_bytes(
        "flight.csv",
        text.as_bytes(),
        &stereoflight::log::ReadOptions::default(),
    )
    .unwrap();
    // The look back flew a quarter of a second again: the reader keeps the first pass and
    // counts the times that went back.
    let skipped: usize = log.source.skipped.iter().map(|s| s.count).sum();
    assert_eq!(log.len() + skipped, recording.steps());
    assert!(skipped > 0 && skipped < 240, "{:?}", log.source.skipped);
    assert!(
        log.source
            .notes
            .iter()
            .any(|n| n.contains("flight recording")),
        "{:?}",
        log.source.notes
    );
    let mut export = Vec::new();
    recording.write_simulate_csv(&mut export).unwrap();
    let export = String::from_utf8(export).unwrap();
    assert_eq!(export.lines().count(), recording.steps() + 1);
    // The export is the recording's file without its comment and control columns.
    for (e, r) in export.lines().skip(1).zip(text.lines().skip(3)).step_by(97) {
        assert!(r.starts_with(e), "{e}\n{r}");
        assert_eq!(r[e.len()..].matches(',').count(), 5);
    }
    assert_eq!(
        export.lines().next(),
        Some(stereoflight::scenario::trajectory::CSV_HEADER)
    );
}

#[test]
fn a_reset_starts_a_new_recording() {
    let mut model = eventful_flight();
    model.execute(Command::Reset).unwrap();
    model.execute(Command::Play).unwrap();
    model.advance(0.5);
    // Half a second asks for 120 steps; one advance takes at most 64.
    assert_eq!(model.recording().steps(), 64);
    assert_eq!(model.recording().segments.len(), 1);
}

#[test]
fn a_saved_flight_opened_in_the_app_is_replayed_and_checked() {
    use stereoflight::ui::headless::HeadlessApp;
    use stereoflight::ui::log_panel::LogRequest;
    let (mut app, _) = HeadlessApp::new("maneuver=hammerhead", eframe::egui::vec2(1280.0, 720.0));
    app.idle(120);
    let text = file_of(app.model.recording());
    let steps = app.model.recording().steps();
    assert!(steps >= 119 * 4, "two seconds at 240 Hz: {steps}");
    app.bench
        .open_log(&LogRequest::Bytes {
            name: "friend.csv".into(),
            bytes: text.clone().into_bytes(),
        })
        .unwrap();
    app.idle(2);
    let replay = app
        .model
        .replay()
        .expect("the recording is replayed like a log");
    assert_eq!(replay.log().len(), steps);
    let notes = &replay.log().source.notes;
    assert!(
        notes.iter().any(|n| n
            == &format!("flown again from its controls: all {steps} states equal to the last bit")),
        "{notes:?}"
    );
    assert!(app.bench.notices.is_empty(), "{:?}", app.bench.notices);
    // Cut short in transit: replayed as far as it goes, and said so.
    let cut = &text[..text.len() * 2 / 3];
    app.bench
        .open_log(&LogRequest::Bytes {
            name: "cut.csv".into(),
            bytes: cut.as_bytes().to_vec(),
        })
        .unwrap();
    app.idle(2);
    let notes = &app.model.replay().unwrap().log().source.notes;
    assert!(
        notes
            .iter()
            .any(|n| n.starts_with("not flown again: cut.csv is truncated")),
        "{notes:?}"
    );
    // Said out loud too, unlike a recording that checks out.
    assert!(
        app.bench
            .notices
            .iter()
            .any(|n| n.key == "recording" && n.message.contains("truncated")),
        "{:?}",
        app.bench.notices
    );
}
