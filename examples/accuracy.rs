//! Final-attitude error of every scheme against the exact solution R0·exp(t[ω]×), on the
//! kinematic scenarios in `assets/scenarios/kinematic/`.
//!
//! cargo run --release --example accuracy [-- SCENARIO.json ...]

use std::path::{Path, PathBuf};

use stereoflight::attitude::{Scheme, SwitchingConfig, exact::geodesic_distance};
use stereoflight::scenario::KinematicScenario;

fn main() {
    let mut files: Vec<PathBuf> = std::env::args().skip(1).map(PathBuf::from).collect();
    if files.is_empty() {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenarios/kinematic");
        files = std::fs::read_dir(&dir)
            .expect("assets/scenarios/kinematic")
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.extension().is_some_and(|x| x == "json"))
            .collect();
        files.sort();
    }
    let config = SwitchingConfig::default();
    println!("Final-attitude geodesic error (rad) vs the exact solution, Θ = 60°, no hysteresis");
    println!(
        "{:<26} {:>6} {:>11} {:>11} {:>11} {:>11} {:>9}",
        "scenario", "dt", "euler", "two-regime", "three-reg.", "quaternion", "3R/quat"
    );
    for path in files {
        let text = std::fs::read_to_string(&path).expect("readable scenario");
        let scenario = KinematicScenario::from_json(&text).expect("valid scenario");
        let exact = scenario.exact_final_matrix();
        for dt in [0.01, 0.005] {
            let error = |scheme| match scenario.integrate(scheme, config, dt) {
                Ok(run) => geodesic_distance(&run.attitude().earth_from_body(), &exact),
                Err(_) => f64::NAN,
            };
            let [euler, two, three, quat] = [
                Scheme::EulerOnly,
                Scheme::TwoRegime,
                Scheme::ThreeRegime,
                Scheme::Quaternion,
            ]
            .map(error);
            let ratio = three / quat;
            let ratio = if ratio < 0.01 {
                format!("{ratio:.1e}")
            } else {
                format!("{ratio:.2}")
            };
            println!(
                "{:<26} {:>6} {:>11.2e} {:>11.2e} {:>11.2e} {:>11.2e} {:>9}",
                path.file_name().unwrap().to_string_lossy(),
                dt,
                euler,
                two,
                three,
                quat,
                ratio
            );
        }
    }
}
