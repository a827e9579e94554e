//! The CLI under hostile and careless input: each case runs the binary with a timeout
//! and checks the exit status, a one-line message naming the bad value, no panic and no leftover
//! file; property tests check that every number the CLI prints is accepted back.

mod support;

use proptest::prelude::*;
use serde_json::Value;
use stereoflight::cli::{Command, parse_args};
use support::*;

/// The command line's one-line error for `args`, which must exit with status 2 without a panic.
fn refused(args: &[&str]) -> String {
    let out = run_cli(args);
    let stderr = String::from_utf8_lossy(&out.stderr).to_string();
    assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
    assert!(!stderr.contains("panicked"), "{args:?} panicked: {stderr}");
    assert_eq!(stderr.trim_end().lines().count(), 1, "{args:?}: {stderr}");
    stderr
}

/// The JSON a successful run of `args` printed.
fn printed(args: &[&str]) -> Value {
    serde_json::from_slice(&succeeded(args).stdout).expect("stdout is JSON")
}

/// How the CLI prints a number: serde_json's shortest round-trip form.
fn as_printed(x: f64) -> String {
    Value::from(x).to_string()
}

/// Finite numbers of every kind: tiny, huge, subnormal, negative zero, and ordinary.
fn number() -> impl Strategy<Value = f64> {
    prop_oneof![
        any::<f64>().prop_filter("finite", |x| x.is_finite()),
        -1e3..1e3f64,
        (-300.0..300.0f64).prop_map(|e| -(10f64.powf(e))),
        Just(-0.0),
        Just(-f64::MIN_POSITIVE / 4.0),
    ]
}

proptest! {
    /// `convert` takes back any number it prints, as its values and with flags before or after.
    #[test]
    fn convert_takes_back_every_number_it_prints(a in number(), b in number(), c in number()) {
        let tokens = [a, b, c].map(as_printed);
        for flags_first in [true, false] {
            let mut line = vec!["stereoflight", "convert"];
            let values = tokens.iter().map(String::as_str);
            if flags_first {
                line.extend(["--from", "euler", "--deg"]);
                line.extend(values);
            } else {
                line.extend(values);
                line.extend(["--deg", "--from", "euler"]);
            }
            let cli = parse_args(line.iter().map(Into::into))
                .map_err(|e| TestCaseError::fail(format!("{line:?}: {e:?}")))?;
            let Some(Command::Convert(args)) = cli.command else {
                return Err(TestCaseError::fail("not convert"));
            };
            prop_assert!(args.deg);
            let back: Vec<f64> = args.values.iter().map(|v| v.parse().unwrap()).collect();
            prop_assert_eq!(back.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
                [a, b, c].iter().map(|x| x.to_bits()).collect::<Vec<_>>());
        }
    }

    /// Options that take a number take a printed negative one without `=` or `--`.
    #[test]
    fn number_options_take_back_every_number_printed(x in number()) {
        let token = as_printed(x);
        let line = ["stereoflight", "integrate", "s.json", "--dt", &token, "--threshold-deg", &token];
        let cli = parse_args(line.iter().map(Into::into))
            .map_err(|e| TestCaseError::fail(format!("{line:?}: {e:?}")))?;
        let Some(Command::Integrate(args)) = cli.command else {
            return Err(TestCaseError::fail("not integrate"));
        };
        prop_assert_eq!(args.dt.map(f64::to_bits), Some(x.to_bits()));
        prop_assert_eq!(args.threshold_deg.map(f64::to_bits), Some(x.to_bits()));
    }
}

/// The numbers of a real output (a matrix with −6.12e-17 in it) go back in as a matrix and give
/// the same attitude.
#[test]
fn convert_output_goes_back_in() {
    let first = printed(&["convert", "--from", "euler", "--deg", "90", "-30", "180"]);
    let matrix: Vec<String> = first["matrix"]
        .as_array()
        .unwrap()
        .iter()
        .flat_map(|row| row.as_array().unwrap().iter().map(Value::to_string))
        .collect();
    assert!(
        matrix
            .iter()
            .any(|v| v.starts_with('-') && v.contains("e-")),
        "the case has a tiny negative entry: {matrix:?}"
    );
    let mut line = vec!["convert", "--from", "matrix"];
    line.extend(matrix.iter().map(String::as_str));
    let second = printed(&line);
    // Euler → quaternion and matrix → quaternion are two roundings of one value.
    let components = |v: &Value| -> Vec<f64> {
        v.as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect()
    };
    for (a, b) in components(&first["quaternion"])
        .iter()
        .zip(components(&second["quaternion"]))
    {
        assert!((a - b).abs() <= 2.0 * f64::EPSILON, "{a} vs {b}");
    }
    let q: Vec<String> = first["quaternion"]
        .as_array()
        .unwrap()
        .iter()
        .map(Value::to_string)
        .collect();
    let mut line = vec!["convert"];
    line.extend(q.iter().map(String::as_str));
    line.extend(["--from", "quaternion"]);
    let third = printed(&line);
    let entries = |v: &Value| -> Vec<f64> {
        v.as_array()
            .unwrap()
            .iter()
            .flat_map(|row| row.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()))
            .collect()
    };
    for (a, b) in entries(&third["matrix"])
        .iter()
        .zip(entries(&first["matrix"]))
    {
        assert!((a - b).abs() <= 4e-16, "{a} vs {b}");
    }
}

/// Negative numbers the shell passes as they are reach the project's own messages, which name
/// them, instead of clap's "unexpected argument '-1'".
#[test]
fn negative_numbers_reach_the_projects_messages() {
    let euler = printed(&["convert", "--from", "euler", "0.1", "-1e-5", "0.2"]);
    assert_eq!(euler["euler"][1].as_f64(), Some(-1e-5));
    let upper = printed(&["convert", "--from", "euler", "--deg", "-6.4E-05", "0", "0"]);
    assert_eq!(upper["euler_deg"][0].as_f64(), Some(-6.4e-5));
    for (args, needle) in [
        (
            &["convert", "--from", "euler", "0", "-inf", "0"][..],
            "'-inf' is not a finite number",
        ),
        (&["convert", "--from", "euler", "0", "-nan", "0"], "'-nan'"),
        (
            &[
                "integrate",
                "assets/scenarios/kinematic/hammerhead.json",
                "--dt",
                "-inf",
            ],
            "'-inf' is not a finite number",
        ),
        (
            &[
                "integrate",
                "assets/scenarios/kinematic/hammerhead.json",
                "--dt",
                "-1e-3",
            ],
            "--dt -0.001 must be a positive",
        ),
        (
            &[
                "render",
                "--deg",
                "-1e-5",
                "-nan",
                "0",
                "--out",
                "never.png",
            ],
            "'-nan'",
        ),
        (
            &[
                "render",
                "--scenario",
                "assets/scenarios/hammerhead.toml",
                "--t",
                "-1",
                "--out",
                "never.png",
            ],
            "--t -1",
        ),
    ] {
        let message = refused(args);
        assert!(message.contains(needle), "{args:?}: {message}");
        assert!(
            !message.contains("unexpected argument"),
            "{args:?}: {message}"
        );
    }
    assert!(
        !std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("never.png")
            .exists()
    );
}

/// Huge finite angles are reduced exactly (degrees) or to the last ulp (radians), never folded
/// into a wrong vertical.
#[test]
fn huge_angles_are_reduced_exactly() {
    let deg = printed(&["convert", "--from", "euler", "--deg", "0", "1e20", "0"]);
    assert_eq!(deg["euler_deg"][1].as_f64(), Some(-80.0));
    assert_eq!(deg["theta_deg"].as_f64(), Some(-80.0));
    let plain = printed(&["convert", "--from", "euler", "--deg", "0", "-80", "0"]);
    assert_eq!(deg["matrix"], plain["matrix"]);
    assert_eq!(deg["nadir"], plain["nadir"]);

    let rad = printed(&["convert", "--from", "euler", "1e308", "1e308", "1e308"]);
    for key in ["euler", "nadir", "zenith", "quaternion"] {
        let values = rad[key]
            .as_array()
            .unwrap_or_else(|| panic!("{key}: {rad}"));
        assert!(values.iter().all(|v| v.as_f64().is_some()), "{key}: {rad}");
    }
    // 1e308 rad ≡ 2.6710203145624654 rad (mpmath, 400 digits).
    let reduced = printed(&[
        "convert",
        "--from",
        "euler",
        "2.6710203145624654",
        "2.6710203145624654",
        "2.6710203145624654",
    ]);
    let nums = |v: &Value| -> Vec<f64> {
        v.as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect()
    };
    for key in ["euler", "nadir", "zenith", "quaternion"] {
        for (a, b) in nums(&rad[key]).iter().zip(nums(&reduced[key])) {
            assert!((a - b).abs() <= 1e-14, "{key}: {a} vs {b}");
        }
    }
}

/// A file in `dir` with `text`, its path as a string.
fn file(dir: &TempDir, name: &str, text: &str) -> String {
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path.to_string_lossy().into_owned()
}

/// Only the files the test wrote itself are in `dir`: no partial output was left behind.
fn nothing_left_but(dir: &TempDir, inputs: &[&str]) {
    for entry in std::fs::read_dir(dir.path()).unwrap() {
        let name = entry.unwrap().file_name().to_string_lossy().into_owned();
        assert!(inputs.contains(&name.as_str()), "left behind: {name}");
    }
}

/// A flight of more steps than the limit (`dt = 1e-7` over 20 s: 2e8 steps, the memory
/// growing 95 MB/s while it flew) is refused at once with the limit, and nothing is written.
#[test]
fn a_flight_with_too_many_steps_is_refused_with_the_limit() {
    let dir = TempDir::new("hostile-steps");
    let f = file(
        &dir,
        "fast.toml",
        "aircraft = \"extra300\"\nduration = 20\ndt = 1e-7\n[[inputs]]\nt = 0\n",
    );
    let out = dir.join("out.csv").to_string_lossy().into_owned();
    let message = refused(&["simulate", &f, "--out", &out]);
    assert!(
        message.contains("2.000e8 steps") && message.contains("limit is 2e7"),
        "{message}"
    );
    nothing_left_but(&dir, &["fast.toml"]);
}

/// Absurd initial states are refused against stated physical ranges, naming the value.
#[test]
fn absurd_initial_states_are_refused() {
    let dir = TempDir::new("hostile-initial");
    for (name, initial, needles) in [
        (
            "fast.toml",
            "velocity_body = [1e300, 0, 0]",
            &["1e300", "0…300 m/s"][..],
        ),
        (
            "deep.toml",
            "altitude_m = -50000\ntrim_speed = 60",
            &["-50000", "0…20000 m"],
        ),
        (
            "spin.toml",
            "omega_body_deg_s = [0, 5000, 0]",
            &["5000", "±2000 °/s"],
        ),
    ] {
        let f = file(
            &dir,
            name,
            &format!("aircraft = \"extra300\"\nduration = 2\n[initial]\n{initial}\n"),
        );
        let message = refused(&["simulate", &f]);
        for needle in needles {
            assert!(message.contains(needle), "{name}: {message}");
        }
    }
    // Huge values are named in exponent form, not as 301 digits.
    let f = file(
        &dir,
        "coarse.toml",
        "aircraft = \"extra300\"\nmaneuver = \"loop\"\ndt = 1e300\n",
    );
    let message = refused(&["simulate", &f]);
    assert!(
        message.contains("dt = 1e300 s") && message.len() < 200,
        "{message}"
    );
}

/// An hour of random stick once ended 233 km below the ground without a word; now the flight
/// ends at the ground, and says so, unless the scenario asks to fly on.
#[test]
fn a_flight_ends_at_the_ground() {
    let dir = TempDir::new("hostile-ground");
    let mut text = String::from("aircraft = \"extra300\"\nduration = 3600\n");
    let mut seed = 7u32;
    for t in 0..3600 {
        seed = seed.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
        let pitch = (seed >> 8) as f64 / (1u32 << 24) as f64 * 2.0 - 1.0;
        text.push_str(&format!(
            "[[inputs]]\nt = {t}\npitch = {pitch:.3}\nthrottle = 1.0\n"
        ));
    }
    let f = file(&dir, "random.toml", &text);
    let out = dir.join("random.json").to_string_lossy().into_owned();
    let run = succeeded(&["simulate", &f, "--out", &out]);
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert!(stderr.contains("ground contact at t = "), "{stderr}");
    let doc: Value = serde_json::from_slice(&std::fs::read(&out).unwrap()).unwrap();
    assert_eq!(doc["end"]["reason"], "ground-contact", "{}", doc["end"]);
    let t_end = doc["end"]["t"].as_f64().unwrap();
    assert!(t_end < 3600.0, "{t_end}");
    let last = doc["samples"].as_array().unwrap().last().unwrap().clone();
    assert!(last["altitude_m"].as_f64().unwrap() <= 0.0, "{last}");
    assert!(last["altitude_m"].as_f64().unwrap() > -10.0, "{last}");

    let on = file(
        &dir,
        "on.toml",
        &text.replacen(
            "duration = 3600\n",
            "duration = 60\nground = false\noutput_interval = 1\n",
            1,
        ),
    );
    let out = dir.join("on.json").to_string_lossy().into_owned();
    succeeded(&["simulate", &on, "--out", &out]);
    let doc: Value = serde_json::from_slice(&std::fs::read(&out).unwrap()).unwrap();
    assert_eq!(doc["end"]["reason"], "duration");
}

/// A billion allowed steps of a fast loop once aborted out of memory keeping every switch; the
/// log keeps the first and latest switches and counts them all.
#[test]
fn integrate_keeps_a_bounded_switch_log() {
    let dir = TempDir::new("hostile-switches");
    let f = file(
        &dir,
        "fast-loop.json",
        r#"{"initial": {"euler_deg": [0, 0, 0]}, "dt": 0.001,
            "segments": [{"duration": 2000, "body_rates": [0, 60, 0]}]}"#,
    );
    let out = succeeded(&["integrate", &f]);
    let doc: Value = serde_json::from_slice(&out.stdout).unwrap();
    let kept = doc["switches"].as_array().unwrap().len() as u64;
    let total = doc["switch_count"].as_u64().unwrap();
    let omitted = doc["switches_omitted"].as_u64().unwrap();
    // 60 rad/s for 2000 s is 19 099 turns, four switches each.
    assert!(total > 70_000, "{total}");
    assert_eq!(kept + omitted, total);
    assert!(kept <= 30_000, "{kept}");
    assert!(String::from_utf8_lossy(&out.stderr).contains("switches"));
}

/// A UTF-8 byte-order mark, as some editors write, is not a syntax error.
#[test]
fn a_byte_order_mark_is_ignored() {
    let dir = TempDir::new("hostile-bom");
    let f = file(
        &dir,
        "bom.toml",
        "\u{feff}aircraft = \"extra300\"\nmaneuver = \"loop\"\noutput_interval = 1\n",
    );
    succeeded(&["simulate", &f]);
    let f = file(
        &dir,
        "bom.json",
        "\u{feff}{\"initial\": {\"euler_deg\": [0, 0, 0]}, \"dt\": 0.01, \"segments\": [{\"duration\": 1, \"body_rates\": [0, 0.5, 0]}]}",
    );
    succeeded(&["integrate", &f]);
}

/// A misspelt `WGPU_BACKEND` is named as such, not answered with "install lavapipe".
#[cfg(feature = "app")]
#[test]
fn a_bogus_wgpu_backend_is_named() {
    let out = run_cli_with_env(
        &["render", "--out", "/tmp/stereoflight-never.png"],
        &[("WGPU_BACKEND", "bogus")],
    );
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("'bogus'") && stderr.contains("valid: vulkan"),
        "{stderr}"
    );
    assert!(!stderr.contains("lavapipe"), "{stderr}");
    assert!(!std::path::Path::new("/tmp/stereoflight-never.png").exists());
}

/// Every chart value comes with the digits that chart has lost there, and `null` only where the
/// chart is singular.
#[test]
fn convert_says_how_many_digits_each_chart_has_lost() {
    let level = printed(&["convert", "--from", "euler", "--deg", "10", "0", "20"]);
    assert_eq!(level["digits_lost"]["euler"].as_f64(), Some(0.0));
    assert_eq!(level["digits_lost"]["nadir"].as_f64(), Some(0.0));
    let near = printed(&[
        "convert",
        "--from",
        "euler",
        "--deg",
        "10",
        "89.999999",
        "20",
    ]);
    let lost = &near["digits_lost"];
    assert!(lost["euler"].as_f64().unwrap() > 15.0, "{lost}");
    assert!(lost["nadir"].as_f64().unwrap() > 15.0, "{lost}");
    assert_eq!(lost["zenith"].as_f64(), Some(0.0));
    let down = printed(&["convert", "--from", "euler", "--deg", "10", "-90", "20"]);
    assert!(
        down["zenith"].is_null() && down["digits_lost"]["zenith"].is_null(),
        "{down}"
    );
    assert!(down["digits_lost"]["nadir"].as_f64() == Some(0.0));
}

/// Every bad log and bad flag of `stereoflight log` and `render --log` is one line, exit 2,
/// naming the file, the row, column or topic, or the flag and its valid values; no output file is
/// left behind.
#[test]
fn bad_logs_and_log_flags_are_refused_in_one_line() {
    let dir = TempDir::new("hostile-logs");
    let empty = file(&dir, "empty.csv", "");
    assert!(refused(&["log", &empty]).contains("is empty"));
    let unknown = file(&dir, "unknown.csv", "when,a,b,c\n0,1,2,3\n");
    let e = refused(&["log", &unknown]);
    assert!(
        e.contains("'when', 'a', 'b', 'c'") && e.contains("--quaternion W,X,Y,Z"),
        "{e}"
    );
    let e = refused(&["log", &unknown, "--euler-deg", "a,b"]);
    assert!(
        e.contains("--euler-deg 'a,b' names 2 column(s); it takes 3"),
        "{e}"
    );
    let e = refused(&[
        "log",
        &unknown,
        "--euler-deg",
        "a,b,c",
        "--time",
        "when",
        "--time-unit",
        "h",
    ]);
    assert!(
        e.contains("unknown time unit 'h' (valid: s, ms, us)"),
        "{e}"
    );
    let e = refused(&["log", &unknown, "--euler-deg", "a,b,zz", "--time", "when"]);
    assert!(e.contains("no column 'zz' (for φ)"), "{e}");
    let zeros = file(&dir, "zeros.csv", "t,qw,qx,qy,qz\n0,0,0,0,0\n1,0,0,0,0\n");
    let e = refused(&["log", &zeros]);
    assert!(e.contains("no usable attitude samples (2 skipped for a quaternion of zero length (first at row 2))"), "{e}");
    let binary = dir.join("noise.ulg");
    std::fs::write(
        &binary,
        [
            0x55, 0x4c, 0x6f, 0x67, 0x01, 0x12, 0x35, 0x01, 0xff, 0xff, 0xff,
        ],
    )
    .unwrap();
    let e = refused(&["log", binary.to_str().unwrap()]);
    assert!(e.contains("noise.ulg"), "{e}");
    let huge = dir.join("huge.ulg");
    std::fs::File::create(&huge)
        .unwrap()
        .set_len(1 << 30)
        .unwrap();
    assert!(refused(&["log", huge.to_str().unwrap()]).contains("the largest log read is"));
    let missing = dir.join("missing.ulg");
    assert!(refused(&["log", missing.to_str().unwrap()]).contains("cannot read"));
    let good = "tests/logs/ulog/loop-250hz.ulg";
    let e = refused(&["log", good, "--threshold-deg", "89"]);
    assert!(
        e.contains("threshold Θ = 89° is out of range (allowed 30°–75°"),
        "{e}"
    );
    assert!(refused(&["log", good, "--digits", "16"]).contains("--digits 16 is out of range"));
    let e = refused(&[
        "log",
        good,
        "--out",
        &dir.join("a.txt").display().to_string(),
    ]);
    assert!(e.contains("valid: .csv, .json"), "{e}");
    let e = refused(&[
        "render",
        "--log",
        good,
        "--t",
        "-1",
        "--out",
        &dir.join("a.png").display().to_string(),
    ]);
    assert!(
        e.contains("--t -1 is outside log") && e.contains("0 to 21.06 s"),
        "{e}"
    );
    nothing_left_but(
        &dir,
        &[
            "empty.csv",
            "unknown.csv",
            "zeros.csv",
            "noise.ulg",
            "huge.ulg",
        ],
    );
}

/// A negative number after an option that takes one reaches the option, which names what is
/// wrong with it (clap alone asked for `-- -1`).
#[test]
fn a_negative_value_reaches_its_option() {
    let dir = TempDir::new("hostile-negative-option");
    let csv = file(&dir, "plain.csv", "a,b,c,d,e\n0,1,0,0,0\n");
    let e = refused(&["log", &csv, "--time", "-1", "--quaternion", "b,c,d,e"]);
    assert!(!e.contains("-- -1"), "{e}");
    assert!(e.contains("-1"), "{e}");
    // A flag that takes no value still leaves a negative number to the positional values.
    let out = printed(&["convert", "--from", "euler", "--deg", "-30", "89.9", "-170"]);
    assert!(out["quaternion"].is_array());
}

/// Every number printed is finite, or the command refuses: a plane point so far out that its
/// square overflows is taken through the other chart, exactly.
#[test]
fn convert_of_a_point_at_the_edge_of_f64_is_finite_or_refused() {
    let out = printed(&["convert", "--from", "nadir", "1e200", "0", "0"]);
    let q = out["quaternion"].as_array().unwrap();
    assert!(
        q.iter().all(|c| c.as_f64().is_some_and(f64::is_finite)),
        "{out}"
    );
    assert!(
        out["nadir"].is_null(),
        "nose up: the nadir chart is singular there: {out}"
    );
    assert_eq!(out["zenith"][0].as_f64(), Some(1e-200));
    assert!(
        (out["theta_deg"].as_f64().unwrap() - 90.0).abs() < 1e-12,
        "{out}"
    );
    let out = printed(&["convert", "--from", "zenith", "-1e300", "1e300", "0"]);
    assert!(out["zenith"].is_null() && out["nadir"].is_array(), "{out}");
    assert!(!out.to_string().contains("null,") || out["zenith"].is_null());
}

/// A log's huge quaternion components are scaled before they are squared; a time whose
/// distance from the first overflows is skipped with its reason.
#[test]
fn huge_log_values_are_normalised_exactly_or_skipped_with_a_reason() {
    let dir = TempDir::new("hostile-huge-values");
    let csv = file(
        &dir,
        "huge.csv",
        "t,qw,qx,qy,qz\n-1.7e308,1,0,0,0\n0,3e200,0,4e200,0\n1.7e308,1,0,0,0\n",
    );
    let out = printed(&["log", &csv]);
    assert_eq!(out["summary"]["samples"], 2, "{out}");
    assert!(
        out["summary"]["duration_s"]
            .as_f64()
            .is_some_and(f64::is_finite),
        "{out}"
    );
    let skipped = out["source"]["skipped"].to_string();
    assert!(skipped.contains("time-out-of-range"), "{skipped}");
    let json = dir.join("huge.json");
    succeeded(&["log", &csv, "--out", json.to_str().unwrap()]);
    let doc: Value = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    let q = &doc["samples"][1]["quaternion"];
    assert!((q[0].as_f64().unwrap() - 0.6).abs() < 2e-16, "{q}");
    assert!((q[2].as_f64().unwrap() - 0.8).abs() < 2e-16, "{q}");
}

/// `--out` through a symbolic link writes the file it names and keeps the link; a device is
/// written to, never replaced by a regular file.
#[test]
fn out_follows_a_link_and_writes_to_a_device_in_place() {
    let dir = TempDir::new("hostile-out-kinds");
    let target = dir.join("target.json");
    std::fs::write(&target, "old").unwrap();
    let link = dir.join("link.json");
    std::os::unix::fs::symlink(&target, &link).unwrap();
    let log = "tests/logs/ulog/loop-250hz.ulg";
    succeeded(&["log", log, "--out", link.to_str().unwrap()]);
    assert!(
        std::fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink()
    );
    let written = std::fs::read_to_string(&target).unwrap();
    assert!(written.starts_with('{') && written.contains("\"samples\""));
    // A named pipe stays a pipe, and what is written reaches its reader.
    let fifo = dir.join("pipe.csv");
    assert!(
        std::process::Command::new("mkfifo")
            .arg(&fifo)
            .status()
            .unwrap()
            .success()
    );
    let reader = {
        let fifo = fifo.clone();
        std::thread::spawn(move || std::fs::read_to_string(&fifo).unwrap_or_default())
    };
    succeeded(&[
        "simulate",
        "assets/scenarios/loop.toml",
        "--out",
        fifo.to_str().unwrap(),
    ]);
    let text = reader.join().unwrap();
    assert!(text.starts_with("t,"), "{}", &text[..text.len().min(80)]);
    use std::os::unix::fs::FileTypeExt;
    assert!(
        std::fs::metadata(&fifo).unwrap().file_type().is_fifo(),
        "the pipe was replaced"
    );
}

/// Ctrl-C during `simulate --out` leaves no temporary file behind.
#[test]
fn an_interrupted_simulate_leaves_nothing_behind() {
    let dir = TempDir::new("hostile-interrupt");
    let scenario = file(
        &dir,
        "long.toml",
        "aircraft = \"extra300\"\nmaneuver = \"loop\"\nduration = 3000.0\ndt = 0.0005\n",
    );
    let out = dir.join("long.csv");
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_stereoflight"))
        .args(["simulate", &scenario, "--out", out.to_str().unwrap()])
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    // Wait for the temporary file to appear, then interrupt.
    let start = std::time::Instant::now();
    let partial = || {
        std::fs::read_dir(dir.path())
            .unwrap()
            .flatten()
            .any(|e| e.file_name().to_string_lossy().contains(".partial-"))
    };
    while !partial() && start.elapsed() < std::time::Duration::from_secs(30) {
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    assert!(partial(), "the run never started writing");
    // SAFETY: a signal to our own child.
    unsafe { libc::kill(child.id() as libc::pid_t, libc::SIGINT) };
    let status = child.wait().unwrap();
    assert_eq!(status.code(), Some(130));
    nothing_left_but(&dir, &["long.toml"]);
}

/// A figure flown to its end at a dt too fine to finish is refused at once, with the smallest
/// dt it takes.
#[test]
fn a_figure_at_a_hopeless_dt_is_refused_at_once() {
    let dir = TempDir::new("hostile-fine-dt");
    let scenario = file(
        &dir,
        "fine.toml",
        "aircraft = \"extra300\"\nmaneuver = \"hammerhead\"\ndt = 1e-8\n",
    );
    let start = std::time::Instant::now();
    let e = refused(&["simulate", &scenario]);
    assert!(
        e.contains("the smallest dt for a figure without a duration is 6e-6 s"),
        "{e}"
    );
    assert!(start.elapsed() < std::time::Duration::from_secs(20));
}

/// `stereoflight log` refuses a tampered recording as the app does.
#[test]
fn the_log_command_refuses_a_damaged_recording() {
    let dir = TempDir::new("hostile-recording");
    let header = format!(
        "{}\n# {{\"format\":2,\"program\":\"x\",\"segments\":[]}}\n",
        stereoflight::recorder::MAGIC
    );
    let path = file(&dir, "newer.csv", &header);
    let e = refused(&["log", &path]);
    assert!(e.contains("format 2") || e.contains("newer"), "{e}");
}
