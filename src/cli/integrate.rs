//! `stereoflight integrate`: a kinematic scenario's body rates integrated in any scheme, with
//! the final attitude and the switch log.

use std::path::PathBuf;

use clap::Args;
use serde::Serialize;

use crate::attitude::{Scheme, SwitchingConfig};
use crate::scenario::{KinematicScenario, MAX_STEPS};

use super::json::{rows, to_json};
use super::{CliError, parse_finite, parse_scheme};
use crate::log::report::SwitchRecord;

#[derive(Debug, Args)]
pub struct IntegrateArgs {
    /// Kinematic scenario file (JSON): initial attitude, dt, segments of body rates
    pub scenario: PathBuf,
    /// Integration scheme [default: the file's, else three-regime]
    #[arg(long, value_parser = parse_scheme)]
    pub scheme: Option<Scheme>,
    /// Switching threshold Θ in degrees, 30–75 [default: the file's, else 60]
    #[arg(long, value_parser = parse_finite, allow_negative_numbers = true)]
    pub threshold_deg: Option<f64>,
    /// Hysteresis in degrees, 0–10 [default: the file's, else 0]
    #[arg(long, value_parser = parse_finite, allow_negative_numbers = true)]
    pub hysteresis_deg: Option<f64>,
    /// Step in seconds [default: the file's dt]
    #[arg(long, value_parser = parse_finite, allow_negative_numbers = true)]
    pub dt: Option<f64>,
}

#[derive(Debug, Serialize)]
struct IntegrateOutput {
    #[serde(rename = "final")]
    final_attitude: FinalAttitude,
    steps: u64,
    /// Every switch of the run, kept or not.
    switch_count: u64,
    /// Switches left out of `switches` (between its first 10 000 and its latest ones).
    switches_omitted: u64,
    switches: Vec<SwitchRecord>,
}

#[derive(Debug, Serialize)]
struct FinalAttitude {
    matrix: [[f64; 3]; 3],
    euler: [f64; 3],
    quaternion: [f64; 4],
    chart: &'static str,
    state: Vec<f64>,
}

pub(super) fn run(args: &IntegrateArgs) -> Result<String, CliError> {
    let path = args.scenario.display();
    let text = std::fs::read_to_string(&args.scenario)
        .map_err(|e| CliError::Usage(format!("cannot read scenario '{path}': {e}")))?;
    let scenario = KinematicScenario::from_json(&text)
        .map_err(|e| CliError::Usage(format!("scenario '{path}': {e}")))?;
    let scheme = args
        .scheme
        .or(scenario.scheme)
        .unwrap_or(Scheme::ThreeRegime);
    let config = SwitchingConfig::from_degrees(
        args.threshold_deg
            .or(scenario.threshold_deg)
            .unwrap_or(SwitchingConfig::THRESHOLD_DEFAULT_DEG),
        args.hysteresis_deg
            .or(scenario.hysteresis_deg)
            .unwrap_or(0.0),
    )
    .map_err(|e| CliError::Usage(e.to_string()))?;
    let dt = args.dt.unwrap_or(scenario.dt);
    if dt <= 0.0 {
        return Err(CliError::Usage(format!(
            "--dt {} must be a positive number of seconds",
            crate::number_text::Shown(dt)
        )));
    }
    if let Err(i) = scenario.total_steps(dt, MAX_STEPS) {
        let segment = &scenario.segments[i];
        return Err(CliError::Usage(format!(
            "at dt = {dt} s, segment {} of {} (duration {} s) takes the run past {MAX_STEPS} steps; \
             choose a larger dt or shorter segments",
            i + 1,
            scenario.segments.len(),
            segment.duration
        )));
    }
    let integrator = scenario
        .integrate(scheme, config, dt)
        .map_err(|e| CliError::Failure(e.to_string()))?;
    let attitude = integrator.attitude();
    let euler = attitude.to_euler();
    let q = attitude.to_quaternion();
    let output = IntegrateOutput {
        final_attitude: FinalAttitude {
            matrix: rows(&attitude.earth_from_body()),
            euler: [euler.psi, euler.theta, euler.phi],
            quaternion: [q.w, q.x, q.y, q.z],
            chart: attitude.chart().name(),
            state: attitude.coordinates(),
        },
        steps: integrator.steps(),
        switch_count: integrator.switch_log().total(),
        switches_omitted: integrator.switch_log().omitted(),
        switches: integrator
            .switches()
            .iter()
            .map(SwitchRecord::from)
            .collect(),
    };
    if output.switches_omitted > 0 {
        eprintln!(
            "note: {} switches; `switches` holds the first {} and the latest {}",
            output.switch_count,
            crate::attitude::switch_log::KEEP_FIRST,
            output.switches.len() - crate::attitude::switch_log::KEEP_FIRST
        );
    }
    to_json(&output)
}
