//! The CLI under hostile and careless input (issue 16): each case runs the binary with a timeout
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

fn printed(args: &[&str]) -> Value {
    let out = run_cli(args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("stdout is JSON")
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
    assert_eq!(first["quaternion"], second["quaternion"]);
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
