//! `stereoflight simulate`: a flight scenario flown through the 6-DOF model, its trajectory
//! written as CSV or JSON.

use std::path::PathBuf;

use clap::Args;

use std::io::Write;

use crate::attitude::SwitchLog;
use crate::scenario::{
    FlightEnd, FlightScenario, FlightSummary, FlyError, JsonTrajectory, write_csv_header,
    write_csv_row,
};
use crate::sim::Halt;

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
    let out_json = match &args.out {
        Some(out) => output_file::is_json(out)?,
        None => false,
    };
    let text = std::fs::read_to_string(&args.scenario)
        .map_err(|e| CliError::Usage(format!("cannot read scenario '{path}': {e}")))?;
    let scenario = FlightScenario::parse(&text, is_json)
        .map_err(|e| CliError::Usage(format!("scenario '{path}': {e}")))?;
    let summary = match &args.out {
        Some(out) => output_file::write_streamed(out, |w| {
            fly_into(&scenario, out_json, w).map_err(|e| fly_error(&e, &path))
        })?,
        None => {
            let mut stdout = std::io::BufWriter::new(std::io::stdout().lock());
            let flown = fly_into(&scenario, out_json, &mut stdout).and_then(|summary| {
                stdout.flush()?;
                Ok(summary)
            });
            match flown {
                Ok(summary) => summary,
                // A reader that stops early (`| head`) is not an error.
                Err(FlyError::Write(e)) if e.kind() == std::io::ErrorKind::BrokenPipe => {
                    return Ok(String::new());
                }
                Err(e) => return Err(fly_error(&e, &path)),
            }
        }
    };
    match summary.ended {
        FlightEnd::Halted(halt @ Halt::NonFinite { .. }) => {
            eprintln!("warning: {halt}; the trajectory stops there");
        }
        FlightEnd::Halted(halt @ Halt::GroundContact { .. }) => eprintln!("note: {halt}"),
        _ => {}
    }
    if let Some(out) = &args.out {
        eprintln!(
            "wrote {} rows to {}; chart switches: {}",
            summary.rows,
            out.display(),
            describe_switches(&summary.switches)
        );
    }
    Ok(String::new())
}

/// Flies `scenario`, writing each row into `out` as it is made (CSV, or one JSON object).
fn fly_into(
    scenario: &FlightScenario,
    json: bool,
    out: &mut dyn Write,
) -> Result<FlightSummary, FlyError> {
    // The start is made first: a scenario that cannot start writes nothing.
    let sim = scenario.simulation()?;
    if json {
        let mut document = JsonTrajectory::begin(
            out,
            &scenario.aircraft.name,
            scenario.config.scheme.name(),
            scenario.config.dt,
        )?;
        let summary = scenario.fly_from(sim, None, |row| document.row(out, row))?;
        document.finish(out, &summary.switches, &summary.ended, summary.end)?;
        Ok(summary)
    } else {
        write_csv_header(out)?;
        scenario.fly_from(sim, None, |row| write_csv_row(out, row))
    }
}

/// A write error is a failure (exit 1); a flight the scenario cannot fly is bad input (exit 2).
fn fly_error(e: &FlyError, path: &impl std::fmt::Display) -> CliError {
    match e {
        FlyError::Write(_) => CliError::Failure(e.to_string()),
        FlyError::Scenario(_) | FlyError::StepLimit { .. } => {
            CliError::Usage(format!("scenario '{path}': {e}"))
        }
    }
}

/// The switches for the summary line: all of a short flight, the first ten of a long one.
fn describe_switches(log: &SwitchLog) -> String {
    const SHOWN: usize = 10;
    let kept = log.kept();
    if kept.is_empty() {
        return "none".into();
    }
    let mut text: Vec<String> = kept
        .iter()
        .take(SHOWN)
        .map(|w| format!("{} → {} at {:.2} s", w.from, w.to, w.t))
        .collect();
    if log.total() > SHOWN as u64 {
        text.push(format!("… {} in all", log.total()));
    }
    text.join(", ")
}
