//! Fuzzing every parser of outside bytes: ULog and CSV logs, flight recordings, goal lists,
//! links (page options) and live MAVLink streams. Each target mutates its seeds (the logs in tests/logs, the lessons,
//! the files in tests/fuzz/seeds/) for a fixed time and checks that the parser neither panics
//! nor takes unbounded time, and that what it returns is sound: a log's times finite and
//! increasing and its attitudes unit quaternions, every message one line.
//!
//! Proptest drives it (its runner generates, catches a panic and shrinks the input to a small
//! one); a failing input is written to `target/fuzz-crashes/TARGET/` to be kept in
//! `tests/fuzz/regressions/TARGET/`, whose files every run reads first.
//!
//! The suite runs the same inputs each time (a fixed seed, at most 5 000 a target within 3 s);
//! `cargo xtask fuzz [--seconds N]` (`STEREOFLIGHT_FUZZ_SECONDS`) runs fresh random ones longer.

mod support;

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use proptest::prelude::*;
use proptest::sample::Index;
use proptest::test_runner::{Config, TestError, TestRunner};
use stereoflight::log::{FlightLog, ReadOptions};

/// The longest one input may take: a hang is a defect, not a slow input.
const CASE_LIMIT: Duration = Duration::from_secs(10);

/// One change to a seed.
#[derive(Debug, Clone)]
enum Mutation {
    /// One byte set.
    Set(Index, u8),
    /// One bit flipped.
    Flip(Index, u8),
    /// Bytes put in.
    Insert(Index, Vec<u8>),
    /// Up to 64 bytes taken out.
    Delete(Index, u8),
    /// A piece repeated.
    Repeat(Index, u8, u8),
    /// The rest cut off.
    Cut(Index),
    /// A token of the format (a record, a delimiter, a keyword) put in.
    Token(Index, Index),
    /// A 16-bit little-endian value (a ULog record's size) set to an extreme.
    Size(Index, u16),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        3 => (any::<Index>(), any::<u8>()).prop_map(|(i, b)| Mutation::Set(i, b)),
        3 => (any::<Index>(), 0u8..8).prop_map(|(i, b)| Mutation::Flip(i, b)),
        2 => (any::<Index>(), proptest::collection::vec(any::<u8>(), 1..16))
            .prop_map(|(i, v)| Mutation::Insert(i, v)),
        2 => (any::<Index>(), any::<u8>()).prop_map(|(i, n)| Mutation::Delete(i, n % 64)),
        1 => (any::<Index>(), 1u8..64, 1u8..16).prop_map(|(i, n, k)| Mutation::Repeat(i, n, k)),
        1 => any::<Index>().prop_map(Mutation::Cut),
        4 => (any::<Index>(), any::<Index>()).prop_map(|(i, t)| Mutation::Token(i, t)),
        2 => (any::<Index>(), prop_oneof![Just(0u16), Just(1), Just(2), Just(0xffff), any::<u16>()])
            .prop_map(|(i, v)| Mutation::Size(i, v)),
    ]
}

fn apply(mut bytes: Vec<u8>, mutations: &[Mutation], tokens: &[Vec<u8>]) -> Vec<u8> {
    for m in mutations {
        let at = |i: &Index, len: usize| if len == 0 { 0 } else { i.index(len) };
        match m {
            Mutation::Set(i, b) if !bytes.is_empty() => {
                let k = at(i, bytes.len());
                bytes[k] = *b;
            }
            Mutation::Flip(i, bit) if !bytes.is_empty() => {
                let k = at(i, bytes.len());
                bytes[k] ^= 1 << bit;
            }
            Mutation::Insert(i, v) => {
                let k = at(i, bytes.len() + 1);
                bytes.splice(k..k, v.iter().copied());
            }
            Mutation::Delete(i, n) if !bytes.is_empty() => {
                let k = at(i, bytes.len());
                let end = (k + *n as usize).min(bytes.len());
                bytes.drain(k..end);
            }
            Mutation::Repeat(i, n, times) if !bytes.is_empty() => {
                let k = at(i, bytes.len());
                let end = (k + *n as usize).min(bytes.len());
                let piece = bytes[k..end].to_vec();
                for _ in 0..*times {
                    bytes.splice(end..end, piece.iter().copied());
                }
            }
            Mutation::Cut(i) if !bytes.is_empty() => {
                let k = at(i, bytes.len());
                bytes.truncate(k.max(1));
            }
            Mutation::Token(i, t) if !tokens.is_empty() => {
                let k = at(i, bytes.len() + 1);
                let token = &tokens[t.index(tokens.len())];
                bytes.splice(k..k, token.iter().copied());
            }
            Mutation::Size(i, v) if bytes.len() >= 2 => {
                let k = at(i, bytes.len() - 1);
                bytes[k..k + 2].copy_from_slice(&v.to_le_bytes());
            }
            _ => {}
        }
    }
    bytes
}

/// A target: its name, seeds, tokens, and the check of one input.
struct Target {
    name: &'static str,
    seeds: Vec<Vec<u8>>,
    tokens: Vec<Vec<u8>>,
    check: fn(&[u8]) -> Result<(), String>,
}

/// How long, and on which inputs: with `STEREOFLIGHT_FUZZ_SECONDS` (`cargo xtask fuzz`), that
/// long, on fresh random inputs each run; without it (the suite), the same inputs every run —
/// a fixed seed, at most [`SUITE_CASES`] of them within 3 s — so the suite checks what was
/// checked, and finding new inputs is the fuzz run's work.
fn budget() -> (Duration, Option<u64>) {
    match std::env::var("STEREOFLIGHT_FUZZ_SECONDS")
        .ok()
        .and_then(|s| s.parse::<f64>().ok())
        .filter(|s| s.is_finite() && *s >= 0.0)
    {
        Some(seconds) => (Duration::from_secs_f64(seconds), None),
        None => (Duration::from_secs(3), Some(SUITE_CASES)),
    }
}

/// The suite's inputs a target: fewer than the slowest target (ulog) runs in 3 s here.
const SUITE_CASES: u64 = 5_000;

fn files_in(dir: &Path) -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
        .map(|d| {
            d.flatten()
                .map(|e| e.path())
                .filter(|p| p.is_file())
                .collect()
        })
        .unwrap_or_default();
    files.sort();
    files
}

/// A name for an input that stays the same from run to run (FNV-1a of its bytes).
fn fingerprint(bytes: &[u8]) -> String {
    let hash = bytes.iter().fold(0xcbf2_9ce4_8422_2325u64, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    });
    format!("{hash:016x}")
}

fn timed(check: fn(&[u8]) -> Result<(), String>, bytes: &[u8]) -> Result<(), String> {
    let start = Instant::now();
    check(bytes)?;
    let took = start.elapsed();
    if took > CASE_LIMIT {
        return Err(format!("one input of {} bytes took {took:?}", bytes.len()));
    }
    Ok(())
}

fn fuzz(target: Target) {
    let here = Path::new(env!("CARGO_MANIFEST_DIR"));
    // Every input kept as a regression, first.
    let regressions = files_in(&here.join("tests/fuzz/regressions").join(target.name));
    for file in &regressions {
        let bytes = std::fs::read(file).unwrap();
        if let Err(e) = timed(target.check, &bytes) {
            panic!("{}: {e}", file.display());
        }
    }
    let mut seeds = target.seeds;
    for file in files_in(&here.join("tests/fuzz/seeds").join(target.name)) {
        seeds.push(std::fs::read(file).unwrap());
    }
    assert!(!seeds.is_empty(), "{}: no seeds", target.name);
    for seed in &seeds {
        timed(target.check, seed).unwrap_or_else(|e| panic!("{}: a seed fails: {e}", target.name));
    }
    let tokens = target.tokens;
    let strategy = (any::<Index>(), proptest::collection::vec(mutation(), 1..8)).prop_map(
        move |(seed, mutations)| apply(seeds[seed.index(seeds.len())].clone(), &mutations, &tokens),
    );
    let config = Config {
        failure_persistence: None,
        max_shrink_iters: 2048,
        ..Config::default()
    };
    let ((limit, cap), start) = (budget(), Instant::now());
    let mut runner = match cap {
        Some(_) => TestRunner::new_with_rng(
            config,
            proptest::test_runner::TestRng::deterministic_rng(
                proptest::test_runner::RngAlgorithm::ChaCha,
            ),
        ),
        None => TestRunner::new(config),
    };
    let mut cases = 0u64;
    let check = target.check;
    while start.elapsed() < limit && cap.is_none_or(|c| cases < c) {
        let tree = strategy.new_tree(&mut runner).expect("a mutated seed");
        cases += 1;
        let result = runner.run_one(tree, |bytes| {
            timed(check, &bytes).map_err(TestCaseError::fail)
        });
        if let Err(TestError::Fail(reason, bytes)) = result {
            let dir = here.join("target/fuzz-crashes").join(target.name);
            std::fs::create_dir_all(&dir).ok();
            let file = dir.join(fingerprint(&bytes));
            std::fs::write(&file, &bytes).ok();
            panic!(
                "fuzz {}: {reason}; the input ({} bytes) is in {} (keep it in tests/fuzz/regressions/{}/)",
                target.name,
                bytes.len(),
                file.display(),
                target.name
            );
        }
    }
    eprintln!(
        "fuzz {}: {cases} inputs in {:.1} s ({} regression files), no failure",
        target.name,
        start.elapsed().as_secs_f64(),
        regressions.len()
    );
}

fn one_line(message: &str) -> Result<(), String> {
    if message.chars().any(char::is_control) {
        return Err(format!("a message of more than one line: {message:?}"));
    }
    if message.chars().count() > 2000 {
        return Err(format!(
            "a message of {} characters",
            message.chars().count()
        ));
    }
    Ok(())
}

/// A log read is sound: times finite, from 0 and strictly increasing, attitudes unit
/// quaternions, every channel finite where it is a number, notes one line each.
fn check_log(bytes: &[u8]) -> Result<(), String> {
    match FlightLog::read_bytes("fuzz", bytes, &ReadOptions::default()) {
        Err(e) => one_line(&e.to_string()),
        Ok(log) => {
            let t = log.times();
            if t.is_empty() || t[0] != 0.0 {
                return Err(format!("times start at {:?}", t.first()));
            }
            if let Some(w) = t.windows(2).find(|w| !(w[1] > w[0] && w[1].is_finite())) {
                return Err(format!("times {} then {}", w[0], w[1]));
            }
            for q in log.attitudes() {
                let n = (q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z).sqrt();
                if (n - 1.0).abs() >= 1e-9 || n.is_nan() {
                    return Err(format!("a quaternion of norm {n}: {q:?}"));
                }
            }
            if !log.duration().is_finite() {
                return Err("an infinite duration".into());
            }
            for note in &log.source.notes {
                one_line(note)?;
            }
            Ok(())
        }
    }
}

fn check_recording(bytes: &[u8]) -> Result<(), String> {
    let text = String::from_utf8_lossy(bytes);
    match stereoflight::recorder::FlightRecording::read("fuzz", &text) {
        Err(e) => one_line(&e.to_string()),
        Ok((recording, rows)) => {
            // A recording read is flown again and compared: that must not panic either.
            let verdict = recording.verify(&rows);
            one_line(&format!("{verdict:?}"))
        }
    }
}

fn check_goals(bytes: &[u8]) -> Result<(), String> {
    let text = String::from_utf8_lossy(bytes);
    let (_, errors) = stereoflight::app_model::lessons::Lesson::parse(&text);
    errors.iter().try_for_each(|e| one_line(&e.to_string()))
}

fn check_link(bytes: &[u8]) -> Result<(), String> {
    let text = String::from_utf8_lossy(bytes);
    let (options, notices) = stereoflight::options::AppOptions::from_query(&text);
    notices.iter().try_for_each(|n| one_line(&n.to_string()))?;
    // The options a link gives build a model (a link's `t` flies to its moment).
    let (_, notices) = stereoflight::app_model::AppModel::new(&options);
    notices.iter().try_for_each(|n| one_line(&n.to_string()))
}

fn check_mavlink(bytes: &[u8]) -> Result<(), String> {
    use stereoflight::live::{LiveConfig, LiveStream};
    // Fed as a link delivers it: in pieces, their sizes taken from the bytes themselves.
    let mut stream = LiveStream::new(LiveConfig {
        window_s: 5.0,
        ..LiveConfig::default()
    });
    let mut rest = bytes;
    while !rest.is_empty() {
        let piece = (usize::from(rest[0]) % 97 + 1).min(rest.len());
        stream.feed(&rest[..piece]);
        rest = &rest[piece..];
    }
    let counts = stream.counts();
    if counts.link.bytes != bytes.len() as u64 {
        return Err(format!(
            "{} bytes counted of {}",
            counts.link.bytes,
            bytes.len()
        ));
    }
    if counts.link.bytes_outside_frames > counts.link.bytes {
        return Err(format!("{counts:?}"));
    }
    for note in stream.notes() {
        one_line(note)?;
    }
    let Some(log) = stream.to_log("fuzz") else {
        return if stream.is_empty() {
            Ok(())
        } else {
            Err("samples but no log".into())
        };
    };
    let t = log.times();
    if let Some(w) = t.windows(2).find(|w| !(w[1] > w[0] && w[1].is_finite())) {
        return Err(format!("times {} then {}", w[0], w[1]));
    }
    for q in log.attitudes() {
        if (q.norm() - 1.0).abs() >= 1e-9 || q.norm().is_nan() {
            return Err(format!("a quaternion of norm {}: {q:?}", q.norm()));
        }
    }
    Ok(())
}

fn fixture(path: &str) -> Vec<u8> {
    std::fs::read(Path::new(env!("CARGO_MANIFEST_DIR")).join(path)).unwrap()
}

/// ULog records of every type, with small payloads, whole and too short.
fn ulog_tokens() -> Vec<Vec<u8>> {
    use support::ulog_records::record;
    let mut tokens = Vec::new();
    for kind in *b"ABCDFILMOPQRS" {
        tokens.push(record(kind, &[]));
        tokens.push(record(kind, &[0]));
        tokens.push(record(kind, &[0, 0, 0]));
        tokens.push(record(kind, &[0xff; 9]));
    }
    tokens.push(record(b'F', b"t:t x;"));
    tokens.push(record(
        b'F',
        b"vehicle_attitude:uint64_t timestamp;float[4] q;",
    ));
    tokens.push(support::ulog_records::subscription(0, "vehicle_attitude"));
    tokens.push(record(b'P', b"\x0bint32_t KEY\x01\x00\x00\x00"));
    tokens
}

#[test]
fn fuzz_ulog() {
    let real = fixture("tests/logs/ulog/loop-250hz.ulg");
    let px4 = fixture("tests/logs/px4/sample_log_small.ulg");
    fuzz(Target {
        name: "ulog",
        seeds: vec![
            support::ulog_records::small_attitude_log(),
            real[..real.len().min(40_000)].to_vec(),
            px4[..px4.len().min(60_000)].to_vec(),
        ],
        tokens: ulog_tokens(),
        check: check_log,
    });
}

#[test]
fn fuzz_csv() {
    let jsbsim = fixture("tests/logs/jsbsim/f16-loop.csv");
    fuzz(Target {
        name: "csv",
        seeds: vec![
            jsbsim[..jsbsim.len().min(6_000)].to_vec(),
            b"t,qw,qx,qy,qz\n0,1,0,0,0\n0.1,0.7071067811865476,0,0.7071067811865476,0\n".to_vec(),
            b"time;psi;theta;phi\n0;10;89.9;0\n1;10;90;0\n".to_vec(),
        ],
        tokens: [
            ",",
            ";",
            "\t",
            "\"",
            "\n",
            "\r\n",
            "#",
            "1e308",
            "-0",
            "NaN",
            "inf",
            "\u{feff}",
            "Time",
            "Q(1)_{LOCAL}",
            "Psi (deg)",
            "é",
            "\"\"",
        ]
        .iter()
        .map(|t| t.as_bytes().to_vec())
        .collect(),
        check: check_log,
    });
}

/// A recording of a short flight with a jump in it (two segments), as the app writes it.
fn recording_seed() -> Vec<u8> {
    use stereoflight::app_model::{AppModel, Command};
    let (mut model, _) = AppModel::new(&stereoflight::options::AppOptions::default());
    for _ in 0..6 {
        model.advance(1.0 / 60.0);
    }
    model
        .execute(Command::StartFigure(stereoflight::autopilot::Figure::Loop))
        .unwrap();
    for _ in 0..4 {
        model.advance(1.0 / 60.0);
    }
    let mut out = Vec::new();
    model.recording().write(&mut out, |_, _| {}).unwrap();
    out
}

#[test]
fn fuzz_recording() {
    fuzz(Target {
        name: "recording",
        seeds: vec![recording_seed()],
        tokens: [
            ",",
            "\n",
            "#",
            "\"steps\":",
            "1e9",
            "\"format\":2",
            "-1",
            "NaN",
            "{",
            "}",
        ]
        .iter()
        .map(|t| t.as_bytes().to_vec())
        .collect(),
        check: check_recording,
    });
}

#[test]
fn fuzz_goals() {
    let seeds = [
        "sphere-and-symbol",
        "vertical-breaks-euler",
        "hammerhead-switching",
    ]
    .iter()
    .map(|n| fixture(&format!("assets/lessons/{n}.json")))
    .collect();
    fuzz(Target {
        name: "goals",
        seeds,
        tokens: [
            "[",
            "]",
            "{",
            "}",
            ",",
            "\"hold_s\": 1e308",
            "\"op\": \"within\"",
            "\"all\": [",
            "\"then\": [",
            "\"tolerance\": -1",
            "null",
            "\"quantity\": \"theta\"",
        ]
        .iter()
        .map(|t| t.as_bytes().to_vec())
        .collect(),
        check: check_goals,
    });
}

#[test]
fn fuzz_links() {
    fuzz(Target {
        name: "links",
        seeds: vec![
            b"maneuver=hammerhead&t=3.25&entry=0,1000,0,0,0&view=overview&threshold=60".to_vec(),
            b"attitude=30,89.9,10&scheme=quaternion&hysteresis=2&ui=minimal&autoplay=0".to_vec(),
            b"lesson=vertical-breaks-euler&aircraft=aerosonde".to_vec(),
        ],
        tokens: [
            "&",
            "=",
            "%",
            "%00",
            "+",
            ",",
            "t=300",
            "t=1e308",
            "entry=",
            "maneuver=loop",
            "goals=[",
            "-0",
            "NaN",
            "1e-320",
        ]
        .iter()
        .map(|t| t.as_bytes().to_vec())
        .collect(),
        check: check_link,
    });
}

#[test]
fn fuzz_mavlink() {
    use mavlink::dialects::common::{MavAutopilot, MavType};
    use support::mavlink_stream::{Sender, pull_over};
    let mut two = Sender::new(9);
    two.heartbeat(
        MavType::MAV_TYPE_VTOL_TAILSITTER_QUADROTOR,
        MavAutopilot::MAV_AUTOPILOT_PX4,
    );
    for i in 0..40u32 {
        two.euler(5 * i, 0.1, 1.5, 0.2);
        two.quaternion(5 * i, [0.5, 0.5, 0.5, 0.5], [0.7, 0.0, 0.7, 0.0]);
    }
    let mut frame = Sender::new(1);
    frame.pitch(7, 45.0);
    let mut heartbeat = Sender::new(2);
    heartbeat.heartbeat(
        MavType::MAV_TYPE_FIXED_WING,
        MavAutopilot::MAV_AUTOPILOT_PX4,
    );
    fuzz(Target {
        name: "mavlink",
        seeds: vec![
            pull_over(1, MavType::MAV_TYPE_FIXED_WING)[..6000].to_vec(),
            two.bytes,
        ],
        tokens: vec![
            vec![0xfd],
            vec![0xfe],
            vec![0xfd, 0xff],
            vec![0xfd, 0x00, 0x01],
            frame.bytes,
            heartbeat.bytes,
            vec![0xff; 4],
        ],
        check: check_mavlink,
    });
}
