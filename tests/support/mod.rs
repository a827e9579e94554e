//! Helpers shared by the integration tests: reading the reference vectors, comparing
//! attitudes, and a temporary folder that is removed whatever the test's outcome. (The app's
//! headless frame runner, which the benches share, is `stereoflight::ui::headless`.)
#![allow(dead_code)]

pub mod mavlink_stream;
pub mod ulog_records;

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

use nalgebra::Matrix3;
use serde_json::Value;

/// The reference vectors (docs/spec/formulas.md §6), committed under `tests/vectors/`.
pub fn vectors_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/vectors")
}

/// Where the project's upstream copy of the vectors sits beside a development checkout, if
/// anywhere: `vectors_match_the_shared_originals` compares with it when it is there (optional;
/// a plain clone tests its committed copy only).
pub fn shared_vectors_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../shared/vectors")
}

pub fn load(name: &str) -> Value {
    let path = vectors_dir().join(name);
    let text = std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

pub fn f(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

pub fn vec3(v: &Value) -> [f64; 3] {
    let a = v.as_array().expect("array");
    assert_eq!(a.len(), 3, "{v}");
    [f(&a[0]), f(&a[1]), f(&a[2])]
}

pub fn vec4(v: &Value) -> [f64; 4] {
    let a = v.as_array().expect("array");
    assert_eq!(a.len(), 4, "{v}");
    [f(&a[0]), f(&a[1]), f(&a[2]), f(&a[3])]
}

/// Row-major 3×3 from nested arrays.
pub fn matrix(v: &Value) -> Matrix3<f64> {
    let rows = v.as_array().expect("rows");
    Matrix3::from_fn(|i, j| f(&rows[i][j]))
}

pub fn max_abs_diff(a: &Matrix3<f64>, b: &Matrix3<f64>) -> f64 {
    (a - b).abs().max()
}

/// |a − b| modulo 2π.
pub fn angle_err(a: f64, b: f64) -> f64 {
    stereoflight::attitude::angle::angle_difference(a, b).abs()
}

use stereoflight::attitude::{Scheme, SwitchingConfig, exact::geodesic_distance};
use stereoflight::scenario::KinematicScenario;

pub fn scenario(name: &str) -> KinematicScenario {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("assets/scenarios/kinematic")
        .join(name);
    let text = std::fs::read_to_string(&path)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
    KinematicScenario::from_json(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// Geodesic error of the final attitude of `scheme` at step `dt` against the exact solution.
pub fn final_error(s: &KinematicScenario, scheme: Scheme, dt: f64) -> f64 {
    final_error_with(s, scheme, SwitchingConfig::default(), dt)
}

pub fn final_error_with(
    s: &KinematicScenario,
    scheme: Scheme,
    config: SwitchingConfig,
    dt: f64,
) -> f64 {
    let run = s
        .integrate(scheme, config, dt)
        .unwrap_or_else(|e| panic!("{scheme}: {e}"));
    geodesic_distance(&run.attitude().earth_from_body(), &s.exact_final_matrix())
}

/// A fresh folder under the system's temporary folder, removed when dropped (also when the
/// test fails).
pub struct TempDir(PathBuf);

impl TempDir {
    /// `stereoflight-<name>-<process id>`, emptied if it was left behind.
    pub fn new(name: &str) -> Self {
        let path = std::env::temp_dir().join(format!("stereoflight-{name}-{}", std::process::id()));
        std::fs::remove_dir_all(&path).ok();
        std::fs::create_dir_all(&path)
            .unwrap_or_else(|e| panic!("cannot create {}: {e}", path.display()));
        Self(path)
    }

    pub fn path(&self) -> &Path {
        &self.0
    }

    /// The path of `name` inside it.
    pub fn join(&self, name: &str) -> PathBuf {
        self.0.join(name)
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        std::fs::remove_dir_all(&self.0).ok();
    }
}

/// Runs the binary; a run that has not ended after a minute is killed and fails the test (a
/// hang is a defect, not a slow test).
pub fn run_cli(args: &[&str]) -> Output {
    run_cli_with_env(args, &[])
}

/// The (from, to) charts of a JSON switch log, `[{"t", "from", "to", "theta_deg"}, …]`.
pub fn switch_charts(switches: &Value) -> Vec<(&str, &str)> {
    switches
        .as_array()
        .expect("a switch log is an array")
        .iter()
        .map(|s| (s["from"].as_str().unwrap(), s["to"].as_str().unwrap()))
        .collect()
}

/// The run of `args`, which must succeed (its stderr is the failure's message).
pub fn succeeded(args: &[&str]) -> Output {
    let out = run_cli(args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

/// [`run_cli`] with environment variables set for the child.
pub fn run_cli_with_env(args: &[&str], env: &[(&str, &str)]) -> Output {
    use std::io::Read;
    let mut child = Command::new(env!("CARGO_BIN_EXE_stereoflight"))
        .args(args)
        .envs(env.iter().copied())
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the binary runs");
    // Read both pipes while waiting, so a long output cannot block the child.
    let drain = |mut pipe: Box<dyn Read + Send>| {
        std::thread::spawn(move || {
            let mut bytes = Vec::new();
            pipe.read_to_end(&mut bytes).ok();
            bytes
        })
    };
    let stdout = drain(Box::new(child.stdout.take().expect("piped")));
    let stderr = drain(Box::new(child.stderr.take().expect("piped")));
    let start = Instant::now();
    let status = loop {
        if let Some(status) = child.try_wait().expect("the binary can be waited for") {
            break status;
        }
        if start.elapsed() > Duration::from_secs(60) {
            child.kill().ok();
            panic!("stereoflight {args:?} did not end within 60 s");
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    Output {
        status,
        stdout: stdout.join().expect("stdout read"),
        stderr: stderr.join().expect("stderr read"),
    }
}
