//! `stereoflight simulate`: a flight scenario flown through the 6-DOF model, its trajectory
//! written as CSV or JSON.

use std::path::PathBuf;

use clap::Args;

use crate::scenario::{FlightScenario, write_csv, write_json};

use super::{CliError, output_file};

#[derive(Debug, Args)]
pub struct SimulateArgs {
    /// Flight scenario file (.toml or .json)
    pub scenario: PathBuf,
    /// Output file: .csv or .json [default: CSV on stdout]
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
}

pub(super) fn run(args: &SimulateArgs) -> Result<String, CliError> {
    if let Some(out) = &args.out {
        output_file::not_an_input(out, &args.scenario)?;
    }
    let path = args.scenario.display();
    let extension = |p: &std::path::Path| {
        p.extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase)
    };
    let is_json = match extension(&args.scenario).as_deref() {
        Some("json") => true,
        Some("toml") => false,
        other => {
            return Err(CliError::Usage(format!(
                "scenario '{path}' has extension {:?}; valid: .toml, .json",
                other.unwrap_or("")
            )));
        }
    };
    let out_json = match args.out.as_deref().map(extension) {
        None => false,
        Some(Some(e)) if e == "csv" => false,
        Some(Some(e)) if e == "json" => true,
        Some(other) => {
            return Err(CliError::Usage(format!(
                "--out '{}' has extension {:?}; valid: .csv, .json",
                args.out
                    .as_deref()
                    .map(|p| p.display().to_string())
                    .unwrap_or_default(),
                other.unwrap_or_default()
            )));
        }
    };
    let text = std::fs::read_to_string(&args.scenario)
        .map_err(|e| CliError::Usage(format!("cannot read scenario '{path}': {e}")))?;
    let scenario = FlightScenario::parse(&text, is_json)
        .map_err(|e| CliError::Usage(format!("scenario '{path}': {e}")))?;
    let run = scenario
        .run()
        .map_err(|e| CliError::Usage(format!("scenario '{path}': {e}")))?;
    if run.blew_up {
        eprintln!(
            "warning: the state became non-finite at t = {:.3} s (plain Euler angles at the vertical); the trajectory stops there",
            run.rows.last().map_or(0.0, |r| r.t)
        );
    }
    let mut buffer = Vec::new();
    let written = if out_json {
        write_json(
            &mut buffer,
            &scenario.aircraft.name,
            scenario.config.scheme.name(),
            scenario.config.dt,
            &run.switches,
            &run.rows,
        )
    } else {
        write_csv(&mut buffer, &run.rows)
    };
    written.map_err(|e| CliError::Failure(format!("cannot write the trajectory: {e}")))?;
    match &args.out {
        Some(out) => {
            output_file::write_whole(out, &buffer)?;
            let charts: Vec<String> = run
                .switches
                .iter()
                .map(|w| format!("{} → {} at {:.2} s", w.from, w.to, w.t))
                .collect();
            eprintln!(
                "wrote {} rows to {}; chart switches: {}",
                run.rows.len(),
                out.display(),
                if charts.is_empty() {
                    "none".into()
                } else {
                    charts.join(", ")
                }
            );
            Ok(String::new())
        }
        None => {
            use std::io::Write;
            match std::io::stdout().write_all(&buffer) {
                // A reader that stops early (`| head`) is not an error.
                Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => Err(CliError::Failure(
                    format!("cannot write the trajectory: {e}"),
                )),
                _ => Ok(String::new()),
            }
        }
    }
}
