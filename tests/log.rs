//! The log readers against files the real tools wrote (PX4, JSBSim, pyulog's reading of them,
//! this program's own `simulate`), the analysis on logs with known answers, and every kind of
//! bad file.

mod support;

use std::path::{Path, PathBuf};

use nalgebra::Vector3;
use proptest::prelude::*;
use serde_json::Value;
use stereoflight::attitude::{Chart, Euler, Quaternion, SwitchingConfig};
use stereoflight::log::analysis::DriftScheme;
use stereoflight::log::column_mapping::MappingFlags;
use stereoflight::log::{
    AnalysisConfig, FlightLog, LogAnalysis, LogError, LogFormat, ReadOptions, SkipReason,
};
use support::ulog_records::ulog_with;
use support::*;

fn fixture(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/logs")
        .join(name)
}

fn read(name: &str) -> FlightLog {
    FlightLog::read_file(&fixture(name), &ReadOptions::default(), &mut |_, _| {})
        .unwrap_or_else(|e| panic!("{name}: {e}"))
}

fn read_text(text: &str, flags: MappingFlags) -> Result<FlightLog, LogError> {
    let mapping = flags.mapping().expect("valid flags");
    FlightLog::read_bytes("test.csv", text.as_bytes(), &ReadOptions { mapping })
}

fn analyse(log: &FlightLog) -> LogAnalysis {
    LogAnalysis::of(log, AnalysisConfig::default())
}

fn drift(analysis: &LogAnalysis, scheme: DriftScheme) -> &stereoflight::log::SchemeDrift {
    analysis
        .drift
        .iter()
        .find(|d| d.scheme == scheme)
        .expect("drift of every scheme")
}

fn charts_of(analysis: &LogAnalysis) -> Vec<(Chart, Chart)> {
    analysis
        .switch_log()
        .kept()
        .iter()
        .map(|s| (s.from, s.to))
        .collect()
}

const LOOP_SWITCHES: [(Chart, Chart); 4] = [
    (Chart::Euler, Chart::Zenith),
    (Chart::Zenith, Chart::Euler),
    (Chart::Euler, Chart::Nadir),
    (Chart::Nadir, Chart::Euler),
];

#[test]
fn px4_logs_read_as_pyulog_reads_them() {
    let reference: Value =
        serde_json::from_str(&std::fs::read_to_string(fixture("reference.json")).unwrap()).unwrap();
    for (name, expected) in reference.as_object().unwrap() {
        let log = read(name);
        let count = expected["attitude_samples"].as_u64().unwrap() as usize;
        assert_eq!(log.len(), count, "{name}");
        let first_us = expected["first_timestamp_us"].as_u64().unwrap();
        let last_us = expected["last_timestamp_us"].as_u64().unwrap();
        assert_eq!(log.source.start_time_s, first_us as f64 / 1e6, "{name}");
        assert_eq!(log.duration(), (last_us - first_us) as f64 / 1e6, "{name}");
        for (key, i) in [("first_q", 0), ("last_q", count - 1)] {
            let q = vec4(&expected[key]);
            let wanted = Quaternion::new(q[0], q[1], q[2], q[3]).normalized();
            assert_eq!(log.attitudes()[i], wanted, "{name} {key}");
        }
        let rates = log.rates().expect("rates logged");
        let first_rate_us = expected["first_rate_timestamp_us"].as_u64().unwrap();
        if first_rate_us >= first_us {
            // Before the first rate sample the first one is held.
            assert_eq!(
                rates[0],
                Vector3::from(vec3(&expected["first_rate"])),
                "{name}"
            );
        }
        let instances = expected["attitude_instances"].as_array().unwrap().len();
        let notes = log.source.notes.join(" | ");
        assert_eq!(
            notes.contains("instances 0, 1"),
            instances > 1,
            "{name}: {notes}"
        );
        let dropouts = expected["dropouts"].as_array().unwrap();
        if !dropouts.is_empty() {
            let lost: u64 = dropouts.iter().map(|d| d[1].as_u64().unwrap()).sum();
            let said = format!(
                "{} dropout{} ({lost} ms of data lost)",
                dropouts.len(),
                if dropouts.len() == 1 { "" } else { "s" }
            );
            assert!(notes.contains(&said), "{name}: {notes}");
        }
        assert_eq!(log.source.format, LogFormat::Ulog);
    }
}

#[test]
fn a_loop_logged_as_px4_would_switches_where_the_simulation_did() {
    let log = read("ulog/loop-250hz.ulg");
    let analysis = analyse(&log);
    assert_eq!(charts_of(&analysis), LOOP_SWITCHES);
    // The simulation behind the file switched at 3.02, 5.32, 10.40 and 12.53 s (from the
    // log's 5 s start, a sample of 4 ms apart at most).
    let times: Vec<f64> = analysis.switch_log().kept().iter().map(|s| s.t).collect();
    for (t, simulated) in times.iter().zip([3.02, 5.32, 10.40, 12.53]) {
        assert!((t - simulated).abs() <= 0.0081, "{times:?}");
    }
    let s = &analysis.summary;
    assert_eq!((s.vertical_excursions, s.vertical_passages), (2, 2));
    assert_eq!(s.gaps.count, 1, "the 0.1 s hole around the dropout");
    assert!((s.gaps.longest_s - 0.104).abs() < 1e-9, "{:?}", s.gaps);
    // float32 quaternions and rates: every switching scheme stays within 2e-5 rad of the log,
    // plain Euler angles drift ten times as far through the vertical.
    let three = drift(&analysis, DriftScheme::ThreeRegime).max();
    let euler = drift(&analysis, DriftScheme::EulerOnly).max();
    assert!(three < 2e-5, "{three}");
    assert!(euler > 10.0 * three, "{euler} vs {three}");
    assert!(log.positions().is_some() && log.airspeeds().is_some() && log.altitudes().is_some());
    let altitude = log.altitudes().unwrap()[0];
    assert!(
        (altitude - 1500.0).abs() < 1e-3,
        "ref_alt 0, z = −1500 m: {altitude}"
    );
}

#[test]
fn jsbsim_csv_quaternion_agrees_with_its_own_euler_columns_and_rates() {
    let log = read("jsbsim/f16-loop.csv");
    assert_eq!(log.source.format, LogFormat::JsbsimCsv);
    assert!(
        log.source.attitude_from.contains("Q(1)_{LOCAL}"),
        "{}",
        log.source.attitude_from
    );
    // JSBSim's ψ θ φ columns, read through an explicit mapping, are the same attitudes to the
    // precision it prints (its quaternion is our earth_from_body, scalar first).
    let by_euler = FlightLog::read_file(
        &fixture("jsbsim/f16-loop.csv"),
        &ReadOptions {
            mapping: MappingFlags {
                time: Some("Time".into()),
                euler_deg: Some("Psi (deg),Theta (deg),Phi (deg)".into()),
                ..Default::default()
            }
            .mapping()
            .unwrap(),
        },
        &mut |_, _| {},
    )
    .unwrap();
    assert_eq!(by_euler.len(), log.len());
    let worst = log
        .attitudes()
        .iter()
        .zip(by_euler.attitudes())
        .map(|(a, b)| a.distance(b))
        .fold(0.0, f64::max);
    assert!(worst < 1e-9, "{worst}");
    let analysis = analyse(&log);
    assert_eq!(&charts_of(&analysis)[..2], &LOOP_SWITCHES[..2]);
    // The rates are JSBSim's own body rates: integrated, they follow its attitude to 2e-3 rad
    // over the 32 s (the local frame's transport rate, v/R ≈ 1e-5 rad/s, is not in them), and
    // plain Euler angles lose ten times as much at the vertical.
    let three = drift(&analysis, DriftScheme::ThreeRegime).max();
    let euler = drift(&analysis, DriftScheme::EulerOnly).max();
    assert!(three < 2e-3, "{three}");
    assert!(euler > 10.0 * three, "{euler} vs {three}");
    let worst_euler = &analysis.summary.worst_euler;
    assert!(
        worst_euler.theta_deg > 89.9 && worst_euler.digits_lost > 5.0,
        "{worst_euler:?}"
    );
    let altitude = log.altitudes().unwrap()[0];
    assert!((altitude - 3048.0).abs() < 1e-6, "10 000 ft: {altitude}");
}

#[test]
fn a_simulated_trajectory_round_trips_through_its_own_csv() {
    let dir = TempDir::new("log-roundtrip");
    let csv = dir.join("loop.csv");
    succeeded(&[
        "simulate",
        "assets/scenarios/loop.toml",
        "--out",
        csv.to_str().unwrap(),
    ]);
    let log = FlightLog::read_file(&csv, &ReadOptions::default(), &mut |_, _| {}).unwrap();
    assert_eq!(log.source.format, LogFormat::StereoflightCsv);
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut rows = csv_rows(&text);
    let header = rows.remove(0);
    let col = |name: &str| header.iter().position(|h| h == name).unwrap();
    assert_eq!(log.len(), rows.len());
    for (i, row) in rows.iter().enumerate() {
        let v = |name: &str| row[col(name)].parse::<f64>().unwrap();
        assert_eq!(log.times()[i], v("t"));
        let q = Quaternion::new(v("qw"), v("qx"), v("qy"), v("qz"));
        assert!(log.attitudes()[i].distance(&q) < 1e-15, "row {i}");
        assert_eq!(
            log.rates().unwrap()[i],
            Vector3::new(v("p"), v("q"), v("r"))
        );
        assert_eq!(log.altitudes().unwrap()[i], v("altitude_m"));
    }
    // The chart each row was in, and the switches, are the simulation's own.
    let analysis = analyse(&log);
    let charts: Vec<&str> = rows.iter().map(|r| r[col("chart")].as_str()).collect();
    let agreeing = analysis
        .charts()
        .iter()
        .zip(&charts)
        .filter(|(a, b)| a.name() == **b)
        .count();
    assert_eq!(agreeing, charts.len());
    assert_eq!(charts_of(&analysis), LOOP_SWITCHES);
}

fn csv_rows(text: &str) -> Vec<Vec<String>> {
    text.lines()
        .map(|l| l.split(',').map(str::to_string).collect())
        .collect()
}

/// A constant-rate rotation sampled at 250 Hz, as CSV with the quaternion to the last digit.
fn constant_rate_csv(omega: Vector3<f64>, seconds: f64) -> String {
    let q0 = Quaternion::from_euler(&Euler::from_degrees(30.0, 20.0, -10.0));
    let mut text = String::from("time,qw,qx,qy,qz,p,q,r\n");
    let n = (seconds * 250.0) as usize;
    for i in 0..=n {
        let t = i as f64 / 250.0;
        let q = q0.mul(&Quaternion::body_rotation(&omega, t));
        text += &format!(
            "{t:?},{:?},{:?},{:?},{:?},{:?},{:?},{:?}\n",
            q.w, q.x, q.y, q.z, omega.x, omega.y, omega.z
        );
    }
    text
}

#[test]
fn a_constant_rate_rotation_has_zero_drift_for_the_exact_integration() {
    let omega = Vector3::new(0.4, 1.1, -0.3);
    let text = constant_rate_csv(omega, 20.0);
    let log = read_text(
        &text,
        MappingFlags {
            quaternion: Some("qw,qx,qy,qz".into()),
            rates_rad: Some("p,q,r".into()),
            ..Default::default()
        },
    )
    .unwrap();
    assert_eq!(log.len(), 5001);
    let analysis = analyse(&log);
    let exact = drift(&analysis, DriftScheme::Exact).max();
    assert!(exact < 1e-13, "exact to rounding: {exact}");
    // RK4 at 4 ms: a truncation error far below a microradian, in every switching scheme.
    for scheme in [
        DriftScheme::ThreeRegime,
        DriftScheme::TwoRegime,
        DriftScheme::Quaternion,
    ] {
        let d = drift(&analysis, scheme).max();
        assert!(d < 1e-9, "{scheme}: {d}");
    }
}

#[test]
fn a_log_through_exactly_ninety_degrees_loses_every_euler_digit_there() {
    // Pitch up through θ = 90° exactly, over the top as a loop: ψ and φ turn by 180°.
    let mut text = String::from("t;yaw;pitch;roll\n");
    for i in 0..=180 {
        let climb = i as f64; // degrees of pitch change, 0…180
        let (psi, theta, phi) = if climb <= 90.0 {
            (10.0, climb, 0.0)
        } else {
            (190.0, 180.0 - climb, 180.0)
        };
        text += &format!("{};{psi};{theta};{phi}\n", i * 20);
    }
    let log = read_text(
        &text,
        MappingFlags {
            time_unit: Some("ms".into()),
            euler_deg: Some("yaw,pitch,roll".into()),
            ..Default::default()
        },
    )
    .unwrap();
    assert_eq!(log.duration(), 3.6);
    let analysis = analyse(&log);
    let at = log.index_at(1.8);
    let view = analysis.sample(&log, at);
    assert_eq!(view.t, 1.8);
    assert_eq!(view.chart, Chart::Zenith);
    assert_eq!(
        view.digits_lost.euler,
        stereoflight::attitude::conditioning::F64_DIGITS
    );
    assert_eq!(
        view.digits_lost.nadir, None,
        "the nadir chart is singular nose-up"
    );
    assert_eq!(view.digits_lost.zenith, Some(0.0));
    assert_eq!(
        charts_of(&analysis),
        [(Chart::Euler, Chart::Zenith), (Chart::Zenith, Chart::Euler)]
    );
    assert_eq!(analysis.lossy.len(), 1);
    let lossy = analysis.lossy[0];
    assert_eq!(lossy.max_at, 1.8);
    // More than 2 digits beyond 84.26°: samples 85°…95° of climb.
    assert_eq!((lossy.start, lossy.end), (1.7, 1.9));
    assert_eq!(analysis.summary.vertical_passages, 1);
}

#[test]
fn any_csv_maps_by_name_or_number_with_any_delimiter() {
    // Headerless, tab-separated, microseconds, matrix columns by number.
    let r = Euler::from_degrees(40.0, 75.0, 10.0).earth_from_body();
    let mut text = String::new();
    for i in 0..5 {
        let cells: Vec<String> = std::iter::once(format!("{}", 1_000_000 + i * 4000))
            .chain((0..9).map(|k| format!("{:?}", r[(k / 3, k % 3)])))
            .collect();
        text += &(cells.join("\t") + "\n");
    }
    let log = read_text(
        &text,
        MappingFlags {
            time: Some("1".into()),
            time_unit: Some("us".into()),
            matrix: Some("2,3,4,5,6,7,8,9,10".into()),
            ..Default::default()
        },
    )
    .unwrap();
    assert_eq!(log.times(), [0.0, 0.004, 0.008, 0.012, 0.016]);
    assert_eq!(log.source.start_time_s, 1.0);
    let e = Quaternion::from_euler(&Euler::from_degrees(40.0, 75.0, 10.0));
    assert!(log.attitudes()[0].distance(&e) < 1e-15);
}

#[test]
fn an_unknown_csv_says_which_columns_it_has_and_how_to_map_them() {
    let e = read_text("when,a,b,c\n0,1,2,3\n", MappingFlags::default())
        .unwrap_err()
        .to_string();
    assert!(e.contains("'when', 'a', 'b', 'c'"), "{e}");
    assert!(e.contains("--euler-deg PSI,THETA,PHI"), "{e}");
    let flags = MappingFlags {
        euler_deg: Some("a,b,nope".into()),
        ..Default::default()
    };
    let e = read_text("time,a,b,c\n0,1,2,3\n", flags)
        .unwrap_err()
        .to_string();
    assert_eq!(
        e,
        "'test.csv': no column 'nope' (for φ); the columns are 'time', 'a', 'b', 'c'"
    );
    let no_time = MappingFlags {
        euler_deg: Some("a,b,c".into()),
        ..Default::default()
    };
    let e = read_text("when,a,b,c\n0,1,2,3\n", no_time)
        .unwrap_err()
        .to_string();
    assert!(e.contains("no time column (t, time or timestamp)"), "{e}");
}

#[test]
fn bad_rows_are_skipped_and_counted_with_their_first_place() {
    let text = "t,qw,qx,qy,qz\n\
                0,1,0,0,0\n\
                0.1,abc,0,0,0\n\
                0.2,NaN,0,0,0\n\
                0.3,0,0,0,0\n\
                0.3,1,0,0,0\n\
                0.4,1,0,0,0\n\
                0.4,1,0,0,0\n\
                0.35,1,0,0,0\n\
                0.5,1,0,0,0\n";
    let log = read_text(text, MappingFlags::default()).unwrap();
    assert_eq!(log.times(), [0.0, 0.3, 0.4, 0.5]);
    let skipped: Vec<(SkipReason, usize, &str)> = log
        .source
        .skipped
        .iter()
        .map(|s| (s.reason, s.count, s.first.as_str()))
        .collect();
    assert_eq!(
        skipped,
        [
            (SkipReason::NotNumeric, 1, "row 3, column 'qw'"),
            (SkipReason::NotFinite, 1, "row 4, column 'qw'"),
            (SkipReason::ZeroQuaternion, 1, "row 5"),
            (SkipReason::RepeatedTime, 1, "row 8"),
            (SkipReason::TimeBackwards, 1, "row 9"),
        ]
    );
    let all_bad = read_text("t,qw,qx,qy,qz\n0,0,0,0,0\n", MappingFlags::default()).unwrap_err();
    assert!(matches!(all_bad, LogError::NoSamples { .. }), "{all_bad}");
    let header_only = read_text("t,qw,qx,qy,qz\n", MappingFlags::default()).unwrap_err();
    assert_eq!(
        header_only.to_string(),
        "'test.csv' has no usable attitude samples (it holds none)"
    );
    // A spreadsheet's UTF-16 export, and bytes that are no text.
    let utf16 = refused("sheet.csv", &[0xff, 0xfe, b't', 0, b',', 0]);
    assert_eq!(
        utf16,
        "'sheet.csv': is UTF-16 text (as some spreadsheets save it); save it as a UTF-8 CSV"
    );
    let junk = refused("junk.csv", &[b'a', 0xc3, 0x28, b'\n']);
    assert!(junk.contains("is neither a PX4 ULog"), "{junk}");
}

#[test]
fn broken_ulogs_say_what_is_wrong_and_keep_what_was_read() {
    let good = std::fs::read(fixture("ulog/loop-250hz.ulg")).unwrap();
    let options = ReadOptions::default();
    // Cut in the middle of a record: the samples before it are kept, and the note says so.
    let cut = &good[..good.len() / 2 + 3];
    let log = FlightLog::read_bytes("cut.ulg", cut, &options).unwrap();
    assert!(log.len() > 2000 && log.len() < 3000, "{}", log.len());
    assert!(
        log.source.notes.iter().any(|n| n.contains("truncated")),
        "{:?}",
        log.source.notes
    );
    // A corrupt record (a data message of a wrong size) ends the readable part.
    let mut corrupt = good.clone();
    let middle = find_data_message(&corrupt, good.len() / 2);
    corrupt[middle] = corrupt[middle].wrapping_add(1);
    let log = FlightLog::read_bytes("corrupt.ulg", &corrupt, &options).unwrap();
    assert!(log.len() > 2000, "{}", log.len());
    assert!(
        log.source
            .notes
            .iter()
            .any(|n| n.contains("corrupt record at byte")),
        "{:?}",
        log.source.notes
    );
    // Broken definitions: nothing to read.
    let mut header = good.clone();
    header[16..60].fill(0xff);
    let e = refused("header.ulg", &header);
    assert!(
        e.starts_with("'header.ulg' is not a readable ULog: "),
        "{e}"
    );
    // No attitude topic.
    let other = ulog_with(&[(
        "sensor_baro",
        "uint64_t timestamp;float pressure;",
        vec![0; 12],
    )]);
    let e = refused("baro.ulg", &other);
    assert_eq!(
        e,
        "'baro.ulg' has no vehicle_attitude messages (topics logged: sensor_baro)"
    );
    // Only zero quaternions.
    let zero = ulog_with(&[(
        "vehicle_attitude",
        "uint64_t timestamp;float[4] q;",
        vec![0; 24],
    )]);
    let e = refused("zero.ulg", &zero);
    assert!(
        e.contains("a quaternion of zero length (first at vehicle_attitude message 1"),
        "{e}"
    );
}

/// The message for bytes that must not read as a log.
fn refused(name: &str, bytes: &[u8]) -> String {
    match FlightLog::read_bytes(name, bytes, &ReadOptions::default()) {
        Ok(log) => panic!("{name} read as {} samples", log.len()),
        Err(e) => e.to_string(),
    }
}

/// The offset of the size field of the first data message at or after `from`.
fn find_data_message(bytes: &[u8], from: usize) -> usize {
    // Walk the messages from the header to find a record boundary.
    let mut at = 16;
    while at + 3 <= bytes.len() {
        let size = u16::from_le_bytes([bytes[at], bytes[at + 1]]) as usize;
        if bytes[at + 2] == b'D' && at >= from {
            return at;
        }
        at += 3 + size;
    }
    panic!("no data message after {from}");
}

#[test]
fn empty_huge_and_binary_files_are_refused_before_reading() {
    let dir = TempDir::new("log-bad-files");
    let empty = dir.join("empty.csv");
    std::fs::write(&empty, "").unwrap();
    let e = FlightLog::read_file(&empty, &ReadOptions::default(), &mut |_, _| {}).unwrap_err();
    assert!(matches!(e, LogError::Empty(_)), "{e}");
    let huge = dir.join("huge.ulg");
    std::fs::File::create(&huge)
        .unwrap()
        .set_len(1_000_000_000)
        .unwrap();
    let e = FlightLog::read_file(&huge, &ReadOptions::default(), &mut |_, _| {}).unwrap_err();
    assert!(
        e.to_string()
            .contains("is 1000000000 bytes; the largest log read is"),
        "{e}"
    );
    let e = refused("x.bin", &[0x7f, 0, 1, 2, 3]);
    assert_eq!(
        e,
        "'x.bin' is neither a PX4 ULog (it does not start with \"ULog\") nor a CSV text file"
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Whatever the times, the kept ones increase strictly and every sample is kept or counted.
    #[test]
    fn timestamps_that_repeat_or_go_back_are_skipped_and_counted(
        times in proptest::collection::vec(0u32..50, 1..60)
    ) {
        let mut text = String::from("t,qw,qx,qy,qz\n");
        for t in &times {
            text += &format!("{t},1,0,0,0\n");
        }
        let log = read_text(&text, MappingFlags::default()).unwrap();
        prop_assert!(log.times().windows(2).all(|w| w[1] > w[0]));
        let skipped: usize = log.source.skipped.iter().map(|s| s.count).sum();
        prop_assert_eq!(log.len() + skipped, times.len());
        // The kept times are the running maxima that rose.
        let mut expected = Vec::new();
        for &t in &times {
            if expected.last().is_none_or(|&last| t > last) {
                expected.push(t);
            }
        }
        let t0 = f64::from(expected[0]);
        let expected: Vec<f64> = expected.iter().map(|&t| f64::from(t) - t0).collect();
        prop_assert_eq!(log.times(), expected.as_slice());
    }

    /// No cut or corruption of a real ULog makes the reader panic.
    #[test]
    fn a_damaged_ulog_never_panics(cut in 0usize..518_067, flips in proptest::collection::vec((0usize..518_067, any::<u8>()), 0..4)) {
        let mut bytes = std::fs::read(fixture("ulog/loop-250hz.ulg")).unwrap();
        bytes.truncate(cut.max(1));
        for (at, value) in flips {
            if at < bytes.len() {
                bytes[at] = value;
            }
        }
        let _ = FlightLog::read_bytes("damaged.ulg", &bytes, &ReadOptions::default());
    }
}

#[test]
fn the_threshold_and_hysteresis_change_the_switch_log() {
    let log = read("ulog/loop-250hz.ulg");
    let wide = LogAnalysis::of(
        &log,
        AnalysisConfig {
            switching: SwitchingConfig::from_degrees(45.0, 5.0).unwrap(),
            ..AnalysisConfig::default()
        },
    );
    assert_eq!(charts_of(&wide), LOOP_SWITCHES);
    let s = wide.switch_log().kept();
    assert!((s[0].theta.to_degrees() - 45.0).abs() < 0.2, "{s:?}");
    assert!(
        (s[1].theta.to_degrees() - 40.0).abs() < 0.2,
        "hysteresis: out at Θ − h: {s:?}"
    );
    assert!(wide.summary.time_beyond_threshold_s > analyse(&log).summary.time_beyond_threshold_s);
}

/// The CLI's JSON contract (docs/spec/interfaces.md) and its CSV, from the same analysis.
#[test]
fn the_log_command_writes_the_contract() {
    let dir = TempDir::new("log-cli");
    let json_path = dir.join("loop.json");
    let out = succeeded(&[
        "log",
        "tests/logs/ulog/loop-250hz.ulg",
        "--out",
        json_path.to_str().unwrap(),
    ]);
    let summary: Value = serde_json::from_slice(&out.stdout).unwrap();
    let doc: Value = serde_json::from_str(&std::fs::read_to_string(&json_path).unwrap()).unwrap();
    assert_eq!(doc["source"]["format"], "ulog");
    assert_eq!(
        doc["summary"], summary["summary"],
        "stdout has the file's summary"
    );
    assert_eq!(doc["summary"]["samples"], 5241);
    assert_eq!(doc["summary"]["switches"], 4);
    assert_eq!(doc["summary"]["duration_s"], 21.06);
    let switches = doc["switches"].as_array().unwrap();
    let charts = switch_charts(&doc["switches"]);
    assert_eq!(
        charts,
        [
            ("euler", "zenith"),
            ("zenith", "euler"),
            ("euler", "nadir"),
            ("nadir", "euler")
        ]
    );
    assert!(
        switches
            .iter()
            .all(|s| s["t"].is_f64() && s["theta_deg"].is_f64())
    );
    let samples = doc["samples"].as_array().unwrap();
    assert_eq!(samples.len(), 5241);
    let first = &samples[0];
    assert_eq!(first["t"], 0.0);
    assert_eq!(first["chart"], "euler");
    assert_eq!(first["quaternion"].as_array().unwrap().len(), 4);
    assert_eq!(first["euler_deg"].as_array().unwrap().len(), 3);
    assert!(first["digits_lost"].is_f64());
    assert!(first["drift"]["three-regime"].is_f64());
    // The sample held in zenith coordinates right after the first switch.
    let t_switch = switches[0]["t"].as_f64().unwrap();
    let after = samples
        .iter()
        .find(|s| s["t"].as_f64().unwrap() >= t_switch)
        .unwrap();
    assert_eq!(after["chart"], "zenith");
    // The CSV: the same samples, the same columns.
    let csv_path = dir.join("loop.csv");
    succeeded(&[
        "log",
        "tests/logs/ulog/loop-250hz.ulg",
        "--out",
        csv_path.to_str().unwrap(),
    ]);
    let text = std::fs::read_to_string(&csv_path).unwrap();
    let rows = csv_rows(&text);
    assert_eq!(rows.len(), 5242);
    let header = &rows[0];
    for column in [
        "t",
        "qw",
        "psi_deg",
        "theta_deg",
        "phi_deg",
        "chart",
        "digits_lost",
        "p",
        "drift_exact",
        "drift_three_regime",
    ] {
        assert!(header.iter().any(|h| h == column), "{column} in {header:?}");
    }
    let chart = header.iter().position(|h| h == "chart").unwrap();
    let in_zenith = rows[1..].iter().filter(|r| r[chart] == "zenith").count();
    let json_zenith = samples.iter().filter(|s| s["chart"] == "zenith").count();
    assert_eq!(in_zenith, json_zenith);
    // Reading the analysis CSV back as a mapped log gives the same attitudes.
    let back = FlightLog::read_file(
        &csv_path,
        &ReadOptions {
            mapping: MappingFlags {
                quaternion: Some("qw,qx,qy,qz".into()),
                ..Default::default()
            }
            .mapping()
            .unwrap(),
        },
        &mut |_, _| {},
    )
    .unwrap();
    let original = read("ulog/loop-250hz.ulg");
    assert_eq!(back.times(), original.times());
    assert!(
        back.attitudes()
            .iter()
            .zip(original.attitudes())
            .all(|(a, b)| a.distance(b) < 1e-15)
    );
}

/// PX4's quaternion convention, checked on PX4's own data: the heading the logged attitude turns
/// through agrees with the logged yaw rate in sign and size (were `q` earth-to-body, ψ would
/// turn against the gyro).
#[test]
fn px4s_attitude_turns_the_way_its_gyro_says() {
    let log = read("px4/sample_log_small.ulg");
    let end = log.index_at(0.5);
    let heading = |i: usize| {
        stereoflight::attitude::Attitude::Quaternion(log.attitudes()[i])
            .to_euler()
            .psi
    };
    let turned = heading(end) - heading(0);
    let rates = log.rates().unwrap();
    let integrated: f64 = (1..=end)
        .map(|i| 0.5 * (rates[i - 1].z + rates[i].z) * (log.times()[i] - log.times()[i - 1]))
        .sum();
    let ratio = turned / integrated;
    assert!(
        integrated.abs() > 0.02,
        "the vehicle turns: {integrated} rad"
    );
    assert!(
        (0.7..1.3).contains(&ratio),
        "turned {turned} rad, the gyro says {integrated} rad"
    );
}

#[test]
fn a_log_written_as_csv_reads_back_to_the_bit_and_a_frame_turns_it() {
    use stereoflight::log::body_frame::BodyFrame;
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/logs/ulog/loop-250hz.ulg");
    let log = FlightLog::read_file(&path, &ReadOptions::default(), &mut |_, _| {}).unwrap();
    let mut text = Vec::new();
    stereoflight::log::csv_file::write(&log, &["a comment".to_string()], &mut text).unwrap();
    let back = FlightLog::read_bytes("back.csv", &text, &ReadOptions::default()).unwrap();
    assert_eq!(back.times(), log.times());
    assert_eq!(back.rates(), log.rates());
    assert_eq!(back.altitudes(), log.altitudes());
    assert_eq!(back.airspeeds(), log.airspeeds());
    for (a, b) in back.attitudes().iter().zip(log.attitudes()) {
        // Read back and normalised again: within an ulp of the written unit quaternion.
        assert!(a.distance(b) < 1e-15, "{a:?} {b:?}");
    }
    // The tailsitter frame turns every attitude by +90° about the body's pitch axis.
    let turned = log.clone().in_frame(BodyFrame::Tailsitter);
    let (q0, t0) = (log.attitudes()[0], turned.attitudes()[0]);
    let nose = t0.earth_from_body() * nalgebra::Vector3::x();
    let up = q0.earth_from_body() * nalgebra::Vector3::new(0.0, 0.0, -1.0);
    assert!(
        (nose - up).norm() < 1e-12,
        "the fixed-wing nose is the multicopter's up"
    );
    assert!(turned.source.notes.iter().any(|n| n.contains("tailsitter")));
}
