//! The `stereoflight` binary as a user runs it: the JSON contract of docs/spec/interfaces.md and one-line
//! errors with exit status 2 for bad input.

mod support;

use std::process::{Command, Output, Stdio};

use serde_json::Value;
use support::*;

fn stereoflight(args: &[&str]) -> Output {
    run_cli(args)
}

fn json(args: &[&str]) -> Value {
    serde_json::from_slice(&succeeded(args).stdout).expect("stdout is JSON")
}

/// Bad input: exit status 2, nothing on stdout, one line on stderr that contains `needles`.
fn rejects(args: &[&str], needles: &[&str]) {
    let out = stereoflight(args);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
    assert!(out.stdout.is_empty(), "{args:?} printed to stdout");
    assert_eq!(
        stderr.trim_end().lines().count(),
        1,
        "{args:?}: not one line: {stderr}"
    );
    assert!(!stderr.contains("panicked"), "{stderr}");
    for needle in needles {
        assert!(
            stderr.contains(needle),
            "{args:?}: {stderr:?} lacks {needle:?}"
        );
    }
}

fn nums(v: &Value) -> Vec<f64> {
    v.as_array().unwrap().iter().map(f).collect()
}

#[test]
fn convert_prints_the_papers_figure_1_attitude() {
    let out = json(&["convert", "--from", "euler", "--deg", "15", "0", "35"]);
    let cases = load("conversions.json");
    let fig1 = cases["cases"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| {
            c["tags"]
                .as_array()
                .unwrap()
                .iter()
                .any(|t| t == "paper_fig1")
        })
        .expect("the vectors hold Fig. 1");
    assert_eq!(nums(&out["euler_deg"]), [15.0, 0.0, 35.0]);
    assert_eq!(f(&out["theta_deg"]), 0.0);
    let got = matrix(&out["matrix"]);
    assert!(max_abs_diff(&got, &matrix(&fig1["matrix"])) <= f(&fig1["tol_matrix"]));
    let nadir = nums(&out["nadir"]);
    let n = &fig1["nadir"];
    assert!((nadir[0] - f(&n["lam"])).abs() <= f(&n["tol_lam_mu"]));
    assert!((nadir[1] - f(&n["mu"])).abs() <= f(&n["tol_lam_mu"]));
    assert!(angle_err(nadir[2], f(&n["sigma"])) <= 1e-13);
    let zenith = nums(&out["zenith"]);
    assert!(angle_err(zenith[2], f(&fig1["zenith"]["delta"])) <= 1e-13);
    let q = nums(&out["quaternion"]);
    let want = vec4(&fig1["quat_wxyz"]);
    for k in 0..4 {
        assert!((q[k] - want[k]).abs() <= 1e-13);
    }
    let e = nums(&out["euler"]);
    assert!((e[0] - 15f64.to_radians()).abs() < 1e-15);
}

#[test]
fn convert_accepts_negative_values_and_reports_null_at_a_pole() {
    let out = json(&["convert", "--from", "euler", "--deg", "-30", "89.9", "-170"]);
    assert_eq!(nums(&out["euler_deg"]), [-30.0, 89.9, -170.0]);
    assert!(out["nadir"].is_array() && out["zenith"].is_array());

    let up = json(&["convert", "--from", "euler", "--deg", "30", "90", "10"]);
    assert!(
        up["nadir"].is_null(),
        "nadir is singular nose-up: {}",
        up["nadir"]
    );
    assert_eq!(
        nums(&up["euler_deg"]),
        [20.0, 90.0, 0.0],
        "φ = 0, ψ = δ at the lock"
    );
    let down = json(&["convert", "--from", "nadir", "0", "0", "0.5"]);
    assert!(down["zenith"].is_null());
    assert!((f(&down["theta_deg"]) + 90.0).abs() < 1e-12);
}

#[test]
fn convert_from_every_representation_agrees() {
    let from_euler = json(&["convert", "--from", "euler", "--deg", "123", "-71", "44"]);
    let m = matrix(&from_euler["matrix"]);
    let q: Vec<String> = nums(&from_euler["quaternion"])
        .iter()
        .map(|v| v.to_string())
        .collect();
    let n: Vec<String> = nums(&from_euler["nadir"])
        .iter()
        .map(|v| v.to_string())
        .collect();
    let z: Vec<String> = nums(&from_euler["zenith"])
        .iter()
        .map(|v| v.to_string())
        .collect();
    let flat: Vec<String> = m.transpose().iter().map(|v| v.to_string()).collect();
    let mut runs = vec![];
    for (chart, values) in [
        ("quaternion", &q),
        ("nadir", &n),
        ("zenith", &z),
        ("matrix", &flat),
    ] {
        let mut args = vec!["convert", "--from", chart];
        args.extend(values.iter().map(String::as_str));
        runs.push((chart, json(&args)));
    }
    for (chart, out) in runs {
        assert!(max_abs_diff(&matrix(&out["matrix"]), &m) < 1e-14, "{chart}");
        let e = nums(&out["euler_deg"]);
        assert!(
            (e[0] - 123.0).abs() < 1e-11
                && (e[1] + 71.0).abs() < 1e-11
                && (e[2] - 44.0).abs() < 1e-11,
            "{chart}: {e:?}"
        );
    }
}

#[test]
fn convert_rejects_bad_input_in_one_line() {
    rejects(
        &["convert", "--from", "polar", "1", "2", "3"],
        &["polar", "euler", "nadir", "zenith", "quaternion", "matrix"],
    );
    rejects(
        &["convert", "--from", "euler", "1", "2"],
        &["3 values", "got 2"],
    );
    rejects(
        &["convert", "--from", "matrix", "1", "0", "0"],
        &["9 values"],
    );
    rejects(
        &["convert", "--from", "euler", "NaN", "0", "0"],
        &["NaN", "finite"],
    );
    rejects(&["convert", "--from", "euler", "1", "inf", "0"], &["inf"]);
    rejects(&["convert", "--from", "euler", "1", "x", "0"], &["'x'"]);
    rejects(
        &[
            "convert",
            "--from",
            "quaternion",
            "--deg",
            "1",
            "0",
            "0",
            "0",
        ],
        &["--deg"],
    );
    rejects(
        &["convert", "--from", "quaternion", "2", "0", "0", "0"],
        &["norm"],
    );
    rejects(
        &[
            "convert", "--from", "matrix", "1", "0", "0", "0", "1", "0", "0", "0", "-1",
        ],
        &["reflection"],
    );
    rejects(
        &[
            "convert", "--from", "matrix", "1", "1", "0", "0", "1", "0", "0", "0", "1",
        ],
        &["orthonormal"],
    );
    rejects(&["convert", "--from", "euler"], &["V"]);
    rejects(&["rotate"], &["rotate"]);
}

#[test]
fn integrate_the_hammerhead_logs_every_switch() {
    let out = json(&["integrate", "assets/scenarios/kinematic/hammerhead.json"]);
    let charts = switch_charts(&out["switches"]);
    assert_eq!(
        charts,
        [
            ("euler", "zenith"),
            ("zenith", "euler"),
            ("euler", "nadir"),
            ("nadir", "euler")
        ]
    );
    assert_eq!(out["final"]["chart"], "euler");
    assert_eq!(out["steps"], 942);
    // Heading reversed, level: ψ = 180°, θ = 0, φ = 0 (the exact answer of this profile).
    let e = nums(&out["final"]["euler"]);
    assert!(
        angle_err(e[0], std::f64::consts::PI) < 1e-10
            && e[1].abs() < 1e-10
            && angle_err(e[2], 0.0) < 1e-10,
        "{e:?}"
    );
    for s in out["switches"].as_array().unwrap() {
        assert!(f(&s["t"]) > 0.0 && f(&s["theta_deg"]).abs() > 59.0);
    }
    assert_eq!(nums(&out["final"]["state"]).len(), 3);
    assert_eq!(nums(&out["final"]["quaternion"]).len(), 4);

    let quat = json(&[
        "integrate",
        "assets/scenarios/kinematic/hammerhead.json",
        "--scheme",
        "quaternion",
        "--dt",
        "0.005",
    ]);
    assert_eq!(quat["final"]["chart"], "quaternion");
    assert_eq!(quat["steps"], 1884);
    assert!(quat["switches"].as_array().unwrap().is_empty());
    let two = json(&[
        "integrate",
        "assets/scenarios/kinematic/hammerhead.json",
        "--scheme",
        "two-regime",
        "--threshold-deg",
        "45",
    ]);
    assert_eq!(two["switches"].as_array().unwrap().len(), 1);
}

#[test]
fn integrate_rejects_bad_input_in_one_line() {
    let hh = "assets/scenarios/kinematic/hammerhead.json";
    rejects(
        &["integrate", hh, "--threshold-deg", "80"],
        &["80", "30°–75°"],
    );
    rejects(&["integrate", hh, "--threshold-deg", "NaN"], &["NaN"]);
    rejects(
        &["integrate", hh, "--hysteresis-deg", "-1"],
        &["-1", "0°–10°"],
    );
    rejects(
        &["integrate", hh, "--scheme", "rk45"],
        &["rk45", "three-regime", "two-regime", "euler", "quaternion"],
    );
    rejects(&["integrate", hh, "--dt", "0"], &["dt"]);
    rejects(&["integrate", hh, "--dt", "1e-12"], &["steps"]);
    rejects(&["integrate", "no/such/file.json"], &["no/such/file.json"]);

    let dir = TempDir::new("cli");
    let write = |name: &str, text: &str| {
        let path = dir.join(name);
        std::fs::write(&path, text).unwrap();
        path.to_string_lossy().into_owned()
    };
    let malformed = write(
        "malformed.json",
        "{\n  \"initial\": {\"euler_deg\": [0, 0, 0]},\n  \"dt\": 0.01,\n  \"segments\": [ {\"duration\": 1, \"body_rates\": [0, 1 0]} ]\n}\n",
    );
    rejects(
        &["integrate", &malformed],
        &["line 4, column", "malformed.json"],
    );
    let unknown = write(
        "unknown.json",
        r#"{"initial": {"euler_deg": [0, 0, 0]}, "dt": 0.01, "segmnts": []}"#,
    );
    rejects(&["integrate", &unknown], &["segmnts", "segments", "line 1"]);
    let both = write(
        "both.json",
        r#"{"initial": {"euler_deg": [0, 0, 0], "quaternion": [1, 0, 0, 0]}, "dt": 0.01, "segments": [{"duration": 1, "body_rates": [0, 0, 0]}]}"#,
    );
    rejects(
        &["integrate", &both],
        &["exactly one of euler_deg, matrix, quaternion"],
    );
    let rates = write(
        "rates.json",
        r#"{"initial": {"euler_deg": [0, 0, 0]}, "dt": 0.01, "segments": [{"duration": -1, "body_rates": [0, 0, 0]}]}"#,
    );
    rejects(&["integrate", &rates], &["segments[0].duration = -1"]);
    let scheme = write(
        "scheme.json",
        r#"{"initial": {"euler_deg": [0, 0, 0]}, "dt": 0.01, "scheme": "rk", "segments": [{"duration": 1, "body_rates": [0, 0, 0]}]}"#,
    );
    rejects(&["integrate", &scheme], &["'rk'", "three-regime"]);
    let file_threshold = write(
        "threshold.json",
        r#"{"initial": {"matrix": [[1,0,0],[0,1,0],[0,0,1]]}, "dt": 0.01, "threshold_deg": 20, "segments": [{"duration": 1, "body_rates_deg_s": [0, 10, 0]}]}"#,
    );
    rejects(&["integrate", &file_threshold], &["20°"]);
    // Two segments whose step counts saturate wrapped an unchecked sum below the limit: the run
    // never ended.
    let huge = write(
        "huge.json",
        r#"{"initial": {"euler_deg": [0, 0, 0]}, "dt": 0.01, "segments": [{"duration": 1e20, "body_rates": [0, 0, 0]}, {"duration": 1, "body_rates": [0, 0, 0]}]}"#,
    );
    rejects(&["integrate", &huge], &["segment 1 of 2", "1000000000"]);
    // ...and a flag overrides the file.
    let ok = json(&["integrate", &file_threshold, "--threshold-deg", "45"]);
    assert_eq!(ok["steps"], 100);
}

#[test]
fn simulate_the_hammerhead_writes_a_trajectory_with_the_chart_switching() {
    let dir = TempDir::new("sim");
    let csv = dir.join("hammerhead.csv");
    succeeded(&[
        "simulate",
        "assets/scenarios/hammerhead.toml",
        "--out",
        csv.to_str().unwrap(),
    ]);
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    for column in [
        "t",
        "altitude_m",
        "airspeed",
        "alpha_deg",
        "beta_deg",
        "psi_deg",
        "theta_deg",
        "phi_deg",
        "chart",
        "chart_1",
        "qw",
        "p",
        "q",
        "r",
        "elevator_deg",
        "throttle",
        "phase",
    ] {
        assert!(header.contains(&column), "missing column {column}");
    }
    let chart = header.iter().position(|c| *c == "chart").unwrap();
    let mut sequence: Vec<String> = vec![];
    let mut rows = 0;
    for line in lines {
        let fields: Vec<&str> = line.split(',').collect();
        assert_eq!(fields.len(), header.len(), "{line}");
        if sequence.last().map(String::as_str) != Some(fields[chart]) {
            sequence.push(fields[chart].to_string());
        }
        rows += 1;
    }
    assert!(rows > 100);
    assert_eq!(sequence, ["euler", "zenith", "euler", "nadir", "euler"]);

    let json_path = dir.join("hammerhead.json");
    let out = stereoflight(&[
        "simulate",
        "assets/scenarios/hammerhead.toml",
        "--out",
        json_path.to_str().unwrap(),
    ]);
    assert!(out.status.success());
    let doc: Value = serde_json::from_str(&std::fs::read_to_string(&json_path).unwrap()).unwrap();
    assert_eq!(doc["aircraft"], "extra300");
    assert_eq!(doc["switches"].as_array().unwrap().len(), 4);
    assert!(doc["samples"].as_array().unwrap().len() > 100);

    // A schedule of inputs instead of a figure, to stdout.
    let out = stereoflight(&["simulate", "assets/scenarios/stall-spin.toml"]);
    assert!(out.status.success());
    assert!(String::from_utf8_lossy(&out.stdout).lines().count() > 500);
}

#[test]
fn simulate_rejects_bad_scenarios_in_one_line() {
    let dir = TempDir::new("simbad");
    let write = |name: &str, text: &str| {
        let path = dir.join(name);
        std::fs::write(&path, text).unwrap();
        path.to_string_lossy().into_owned()
    };
    let f = write("plane.toml", "aircraft = \"cessna\"\nmaneuver = \"loop\"\n");
    rejects(&["simulate", &f], &["cessna", "extra300", "aerosonde"]);
    let f = write(
        "figure.toml",
        "aircraft = \"extra300\"\nmaneuver = \"barrel-roll\"\n",
    );
    rejects(
        &["simulate", &f],
        &[
            "barrel-roll",
            "loop",
            "hammerhead",
            "vertical-roll",
            "immelmann",
            "split-s",
            "cuban-eight",
        ],
    );
    let f = write(
        "syntax.toml",
        "aircraft = \"extra300\"\nmaneuver = \"loop\"\ndt = [\n",
    );
    rejects(&["simulate", &f], &["line 3", "syntax.toml"]);
    let f = write(
        "typo.toml",
        "aircraft = \"extra300\"\nmaneuvre = \"loop\"\n",
    );
    rejects(&["simulate", &f], &["maneuvre"]);
    let f = write(
        "nan.toml",
        "aircraft = \"extra300\"\nmaneuver = \"loop\"\ndt = nan\n",
    );
    rejects(&["simulate", &f], &["dt = NaN"]);
    let f = write(
        "duration.toml",
        "aircraft = \"extra300\"\n[[inputs]]\nt = 0.0\npitch = 0.1\n",
    );
    rejects(&["simulate", &f], &["duration"]);
    let f = write(
        "stick.toml",
        "aircraft = \"extra300\"\nduration = 5.0\n[[inputs]]\nt = 0.0\npitch = 3.0\n",
    );
    rejects(&["simulate", &f], &["pitch = 3", "−1…1"]);
    let f = write(
        "slow.toml",
        "aircraft = \"extra300\"\nmaneuver = \"loop\"\n[initial]\ntrim_speed = 20.0\n",
    );
    rejects(&["simulate", &f], &["20 m/s", "stall"]);
    let f = write(
        "threshold.toml",
        "aircraft = \"extra300\"\nmaneuver = \"loop\"\nthreshold_deg = 85.0\n",
    );
    rejects(&["simulate", &f], &["85", "30°–75°"]);
    let f = write("scenario.yaml", "aircraft: extra300\n");
    rejects(&["simulate", &f], &[".toml", ".json"]);
    rejects(
        &[
            "simulate",
            "assets/scenarios/hammerhead.toml",
            "--out",
            "x.png",
        ],
        &[".csv", ".json"],
    );
    let f = write(
        "json.json",
        "{\"aircraft\": \"extra300\", \"maneuver\": \"loop\", \"dt\": -1}",
    );
    rejects(&["simulate", &f], &["dt = -1"]);
}

#[cfg(feature = "app")]
#[test]
fn render_writes_the_papers_figure_1_and_rejects_bad_input() {
    let dir = TempDir::new("render");
    let out = dir.join("fig1.png");
    let run = stereoflight(&[
        "render",
        "--view",
        "sphere",
        "--deg",
        "15",
        "0",
        "35",
        "--size",
        "320x180",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let picture = image::open(&out).unwrap().to_rgba8();
    assert_eq!(picture.dimensions(), (320, 180));
    let first = *picture.get_pixel(0, 0);
    assert!(
        picture.pixels().filter(|p| **p != first).count() > 5000,
        "the picture is not blank"
    );
    // Negative angles, another view, and a flight scenario at a time.
    let run = stereoflight(&[
        "render",
        "--view",
        "zenith",
        "--deg",
        "-30",
        "89.9",
        "-170",
        "--size",
        "200x200",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let run = stereoflight(&[
        "render",
        "--view",
        "overview",
        "--scenario",
        "assets/scenarios/hammerhead.toml",
        "--t",
        "6",
        "--size",
        "200x120",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );

    let png = out.to_str().unwrap();
    rejects(
        &["render", "--view", "side", "--out", png],
        &["side", "sphere", "nadir", "zenith", "aircraft", "overview"],
    );
    rejects(&["render", "--deg", "1", "2", "--out", png], &["--deg"]);
    rejects(
        &["render", "--deg", "1", "nan", "3", "--out", png],
        &["nan"],
    );
    rejects(
        &["render", "--size", "12x9000", "--out", png],
        &["12x9000", "WIDTHxHEIGHT"],
    );
    rejects(&["render", "--out", "picture.jpg"], &[".png"]);
    rejects(
        &["render", "--threshold-deg", "20", "--out", png],
        &["20", "30°–75°"],
    );
    rejects(
        &[
            "render",
            "--scenario",
            "assets/scenarios/hammerhead.toml",
            "--t",
            "9999",
            "--out",
            png,
        ],
        &["9999"],
    );
}

#[cfg(feature = "app")]
#[test]
fn render_without_an_adapter_says_how_to_get_one() {
    // Asking for a backend this platform does not have leaves no adapter at all.
    let out = run_cli_with_env(
        &["render", "--out", "/tmp/never-written.png"],
        &[("WGPU_BACKEND", "dx12")],
    );
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains("no GPU adapter") && stderr.contains("apt-get install mesa-vulkan-drivers"),
        "{stderr}"
    );
    assert!(!stderr.contains("panicked"));
}

/// A reader that has gone (`| head`) or a full disk behind stdout: `convert` and `integrate`
/// end with a quiet exit or one line, never a panic (`println!` would panic with exit status
/// 101, "failed printing to stdout").
#[test]
fn a_closed_or_full_stdout_is_no_panic() {
    let hh = "assets/scenarios/kinematic/hammerhead.json";
    for args in [
        &["convert", "--from", "euler", "--deg", "15", "0", "35"][..],
        &["integrate", hh][..],
    ] {
        let run = |stdout: Stdio| {
            Command::new(env!("CARGO_BIN_EXE_stereoflight"))
                .args(args)
                .current_dir(env!("CARGO_MANIFEST_DIR"))
                .stdout(stdout)
                .stderr(Stdio::piped())
                .output()
                .expect("the binary runs")
        };
        // The read end closed before the program starts: every write meets a broken pipe.
        let (reader, writer) = std::io::pipe().expect("a pipe");
        drop(reader);
        let closed = run(Stdio::from(writer));
        let stderr = String::from_utf8_lossy(&closed.stderr);
        assert_eq!(
            closed.status.code(),
            Some(0),
            "{args:?} into a closed pipe: {stderr}"
        );
        assert!(
            stderr.is_empty(),
            "{args:?} into a closed pipe said: {stderr}"
        );
        let full = std::fs::OpenOptions::new()
            .write(true)
            .open("/dev/full")
            .expect("/dev/full");
        let out = run(Stdio::from(full));
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(
            out.status.code(),
            Some(1),
            "{args:?} into a full disk: {stderr}"
        );
        assert_eq!(stderr.trim_end().lines().count(), 1, "{args:?}: {stderr}");
        assert!(
            stderr.contains("cannot write") && !stderr.contains("panicked"),
            "{args:?}: {stderr}"
        );
    }
}

/// Output files are written whole or not at all: an output that cannot be
/// put in place leaves nothing behind, and an output named like the input is refused before
/// anything is written.
#[test]
fn outputs_are_whole_or_absent_and_never_the_input() {
    let dir = TempDir::new("outputs");
    let scenario = dir.join("hammerhead.toml");
    let original = std::fs::read_to_string("assets/scenarios/hammerhead.toml").unwrap();
    std::fs::write(&scenario, &original).unwrap();
    let scenario_arg = scenario.to_string_lossy().into_owned();
    rejects(
        &["simulate", &scenario_arg, "--out", &scenario_arg],
        &["is the input file"],
    );
    assert_eq!(std::fs::read_to_string(&scenario).unwrap(), original);
    // A folder where the file should go: the rename fails, and no partial file is left.
    let blocked = dir.join("blocked.csv");
    std::fs::create_dir(&blocked).unwrap();
    let out = stereoflight(&[
        "simulate",
        &scenario_arg,
        "--out",
        &blocked.to_string_lossy(),
    ]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains("cannot write") && stderr.contains("blocked.csv"),
        "{stderr}"
    );
    let leftovers: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .filter_map(|e| e.ok())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.contains("partial"))
        .collect();
    assert!(leftovers.is_empty(), "left behind: {leftovers:?}");
    assert!(blocked.is_dir());
}
