//! `stereoflight log`: a real flight log read, analysed, summed up on stdout (JSON), and its
//! per-sample analysis written to `--out` (CSV or JSON).

use std::io::Write;
use std::path::{Path, PathBuf};

use clap::Args;

use crate::attitude::SwitchingConfig;
use crate::log::body_frame::BodyFrame;
use crate::log::column_mapping::MappingFlags;
use crate::log::export::{SampleRecord, write_csv};
use crate::log::report::AnalysisReport;
use crate::log::{AnalysisConfig, FlightLog, LogAnalysis, ReadOptions};

use super::json::to_json;
use super::{CliError, output_file, parse_finite};

/// The analysis's flags, shared by `log` and `live`.
#[derive(Debug, Args)]
pub struct AnalysisFlags {
    /// Switching threshold Θ in degrees, 30–75
    #[arg(long, value_parser = parse_finite, default_value_t = SwitchingConfig::THRESHOLD_DEFAULT_DEG)]
    pub threshold_deg: f64,
    /// Hysteresis in degrees, 0–10
    #[arg(long, value_parser = parse_finite, default_value_t = 0.0)]
    pub hysteresis_deg: f64,
    /// Report the intervals where Euler angles lose more than this many digits (0–15)
    #[arg(long, value_parser = parse_finite, default_value_t = AnalysisConfig::LOSSY_DIGITS_DEFAULT)]
    pub digits: f64,
}

impl AnalysisFlags {
    /// The parameters, checked.
    pub(super) fn config(&self) -> Result<AnalysisConfig, CliError> {
        analysis_config(self.threshold_deg, self.hysteresis_deg, self.digits)
    }
}

#[derive(Debug, Args)]
pub struct LogArgs {
    /// The log: a PX4 ULog (.ulg), a JSBSim or stereoflight CSV, or any CSV with the column flags
    pub file: PathBuf,
    /// Per-sample analysis file: .csv or .json [default: none, the summary only]
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
    #[command(flatten)]
    pub analysis: AnalysisFlags,
    /// Body frame: as-logged, tailsitter (a VTOL tailsitter's fixed-wing frame, from PX4's
    /// multicopter frame) or rotate:PSI,THETA,PHI in degrees
    #[arg(long, default_value = "as-logged")]
    pub frame: String,
    /// CSV: the time column (name, or number from 1) [default: t, time or timestamp]
    #[arg(long, value_name = "COL", help_heading = "Column mapping (CSV)")]
    pub time: Option<String>,
    /// CSV: the time column's unit: s, ms or us [default: s]
    #[arg(long, value_name = "UNIT", help_heading = "Column mapping (CSV)")]
    pub time_unit: Option<String>,
    /// CSV: ψ, θ, φ in degrees
    #[arg(
        long,
        value_name = "PSI,THETA,PHI",
        help_heading = "Column mapping (CSV)"
    )]
    pub euler_deg: Option<String>,
    /// CSV: ψ, θ, φ in radians
    #[arg(
        long,
        value_name = "PSI,THETA,PHI",
        help_heading = "Column mapping (CSV)"
    )]
    pub euler_rad: Option<String>,
    /// CSV: the earth_from_body quaternion, scalar first
    #[arg(long, value_name = "W,X,Y,Z", help_heading = "Column mapping (CSV)")]
    pub quaternion: Option<String>,
    /// CSV: the earth_from_body matrix, row by row
    #[arg(long, value_name = "R11,…,R33", help_heading = "Column mapping (CSV)")]
    pub matrix: Option<String>,
    /// CSV: body rates p, q, r in degrees per second
    #[arg(long, value_name = "P,Q,R", help_heading = "Column mapping (CSV)")]
    pub rates_deg: Option<String>,
    /// CSV: body rates p, q, r in radians per second
    #[arg(long, value_name = "P,Q,R", help_heading = "Column mapping (CSV)")]
    pub rates_rad: Option<String>,
    /// CSV: altitude in metres
    #[arg(long, value_name = "COL", help_heading = "Column mapping (CSV)")]
    pub altitude: Option<String>,
    /// CSV: airspeed in metres per second
    #[arg(long, value_name = "COL", help_heading = "Column mapping (CSV)")]
    pub airspeed: Option<String>,
}

impl LogArgs {
    fn mapping_flags(&self) -> MappingFlags {
        MappingFlags {
            time: self.time.clone(),
            time_unit: self.time_unit.clone(),
            euler_deg: self.euler_deg.clone(),
            euler_rad: self.euler_rad.clone(),
            quaternion: self.quaternion.clone(),
            matrix: self.matrix.clone(),
            rates_deg: self.rates_deg.clone(),
            rates_rad: self.rates_rad.clone(),
            altitude: self.altitude.clone(),
            airspeed: self.airspeed.clone(),
        }
    }
}

/// The analysis parameters, checked.
pub(super) fn analysis_config(
    threshold_deg: f64,
    hysteresis_deg: f64,
    digits: f64,
) -> Result<AnalysisConfig, CliError> {
    let switching = SwitchingConfig::from_degrees(threshold_deg, hysteresis_deg)
        .map_err(|e| CliError::Usage(e.to_string()))?;
    if !(0.0..=15.0).contains(&digits) {
        return Err(CliError::Usage(format!(
            "--digits {} is out of range (allowed 0–15: a float64 has 15.95 digits)",
            crate::number_text::Shown(digits)
        )));
    }
    Ok(AnalysisConfig {
        switching,
        lossy_digits: digits,
    })
}

/// A progress bar on stderr, drawn only once its total is large enough to take a while and
/// only on a terminal (indicatif draws nothing otherwise).
fn progress_bar(template: &str, what: String) -> indicatif::ProgressBar {
    let bar = indicatif::ProgressBar::hidden();
    bar.set_style(
        indicatif::ProgressStyle::with_template(template)
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    bar.set_message(what);
    bar
}

/// Moves `bar` to `done` of `total`, showing it the first time if `total` is at least `large`.
fn advance(bar: &indicatif::ProgressBar, done: u64, total: u64, large: u64) {
    if total >= large && bar.length().is_none() {
        bar.set_length(total);
        bar.set_draw_target(indicatif::ProgressDrawTarget::stderr());
    }
    bar.set_position(done);
}

/// Reads `path` with the mapping flags, a progress bar on a terminal's stderr.
pub(super) fn read_log(path: &Path, flags: &MappingFlags) -> Result<FlightLog, CliError> {
    let mapping = flags
        .mapping()
        .map_err(|e| CliError::Usage(e.to_string()))?;
    let options = ReadOptions { mapping };
    let bar = progress_bar(
        "reading {msg} {bar:30} {bytes}/{total_bytes} ({eta})",
        path.display().to_string(),
    );
    let log = FlightLog::read_path(path, &options, &mut |done, total| {
        // A small file reads before a bar would be seen.
        advance(&bar, done, total, 16 << 20);
    });
    bar.finish_and_clear();
    log.map_err(|e| CliError::Usage(e.to_string()))
}

pub(super) fn run(args: &LogArgs) -> Result<String, CliError> {
    let out_json = match &args.out {
        None => None,
        Some(out) => {
            output_file::not_an_input(out, &args.file)?;
            Some(output_file::is_json(out)?)
        }
    };
    let config = args.analysis.config()?;
    let frame: BodyFrame = args
        .frame
        .parse()
        .map_err(|e: crate::log::body_frame::FrameError| CliError::Usage(e.to_string()))?;
    let log = read_log(&args.file, &args.mapping_flags())?.in_frame(frame);
    for skipped in &log.source.skipped {
        eprintln!("note: {skipped}");
    }
    for note in &log.source.notes {
        eprintln!("note: {note}");
    }
    let analysis = LogAnalysis::of(&log, config);
    let head_json = to_json(&AnalysisReport::of(&log, &analysis))?;
    if let (Some(out), Some(json)) = (&args.out, out_json) {
        let bar = progress_bar(
            "writing {msg} {bar:30} {pos}/{len} samples ({eta})",
            out.display().to_string(),
        );
        let total = log.len() as u64;
        let mut progress = |done: usize| advance(&bar, done as u64, total, 100_000);
        output_file::write_streamed(out, |w| {
            let written = if json {
                write_json(w, &head_json, &log, &analysis, &mut progress)
            } else {
                write_csv(w, &log, &analysis, &mut progress)
            };
            written.map_err(|e| CliError::Failure(format!("cannot write '{}': {e}", out.display())))
        })?;
        bar.finish_and_clear();
        eprintln!("wrote {} samples to {}", log.len(), out.display());
    }
    Ok(head_json)
}

/// The contract's document: the head, then the samples one a line.
fn write_json(
    w: &mut dyn Write,
    head_json: &str,
    log: &FlightLog,
    analysis: &LogAnalysis,
    progress: &mut dyn FnMut(usize),
) -> std::io::Result<()> {
    let open = head_json
        .trim_end()
        .strip_suffix('}')
        .unwrap_or(head_json)
        .trim_end();
    writeln!(w, "{open},\n  \"samples\": [")?;
    for i in 0..log.len() {
        let record = serde_json::to_string(&SampleRecord::of(log, analysis, i))
            .map_err(std::io::Error::other)?;
        let separator = if i + 1 < log.len() { "," } else { "" };
        writeln!(w, "    {record}{separator}")?;
        if i % 10_000 == 9_999 {
            progress(i + 1);
        }
    }
    writeln!(w, "  ]\n}}")
}
