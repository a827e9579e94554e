//! The `stereoflight` command line: headless conversions and integrations with a JSON contract
//! (docs/spec/interfaces.md). Bad input gives a one-line error naming the value and the valid
//! choices, and exit status 2.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Args, Parser, Subcommand, ValueEnum};
use nalgebra::Matrix3;
use serde::Serialize;

use crate::attitude::{
    Attitude, ChartSwitch, Euler, Nadir, Representations, Scheme, SwitchingConfig, Zenith,
};
use crate::scenario::{
    FlightScenario, KinematicScenario, MAX_STEPS, check_rotation, unit_quaternion, write_csv,
    write_json,
};

#[derive(Debug, Parser)]
#[command(
    name = "stereoflight",
    version,
    about = "Attitude in the extended Euler angles: Euler, nadir and zenith charts with switching",
    long_about = "Attitude in the extended Euler angles: Euler, nadir and zenith charts with \
                  switching.\n\nWithout a subcommand it opens the interactive app in a window."
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Option<Command>,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Print one attitude in every representation (JSON).
    ///
    /// Example: stereoflight convert --from euler --deg 15 0 35
    Convert(ConvertArgs),
    /// Integrate a kinematic scenario (constant body rates per segment) and print the final
    /// attitude and the chart-switch log (JSON).
    Integrate(IntegrateArgs),
    /// Fly a flight scenario (aircraft + figure or control schedule) through the 6-DOF model and
    /// write its trajectory (CSV, or JSON with the switch log).
    ///
    /// Example: stereoflight simulate assets/scenarios/hammerhead.toml --out hammerhead.csv
    Simulate(SimulateArgs),
    /// Render a view of an attitude (or of a flight scenario at time t) to a PNG, offscreen.
    ///
    /// Example (the paper's Fig. 1): stereoflight render --view sphere --deg 15 0 35 --out fig1.png
    #[cfg(feature = "app")]
    Render(RenderArgs),
    /// Open the interactive app in a window (what plain `stereoflight` does), with the page's
    /// options.
    ///
    /// Example: stereoflight app "maneuver=hammerhead&view=overview"
    #[cfg(feature = "app")]
    App(AppArgs),
}

#[cfg(feature = "app")]
#[derive(Debug, Args)]
pub struct AppArgs {
    /// The web page's URL options: maneuver, view, threshold, attitude, ui, autoplay, aircraft
    /// (e.g. "view=sphere&attitude=15,0,35"). A bad value is reported and its default used.
    #[arg(default_value = "")]
    pub options: String,
}

#[cfg(feature = "app")]
#[derive(Debug, Args)]
pub struct RenderArgs {
    /// sphere | nadir | zenith | aircraft | overview | flight
    #[arg(long, value_parser = parse_view, default_value = "sphere")]
    pub view: crate::scene::View,
    /// The attitude ψ θ φ in degrees [default: the paper's Fig. 1, 15 0 35]
    #[arg(long, num_args = 3, allow_negative_numbers = true, value_names = ["PSI", "THETA", "PHI"], value_parser = parse_finite, conflicts_with = "scenario")]
    pub deg: Option<Vec<f64>>,
    /// A flight scenario (.toml or .json) to fly up to --t, drawing its state and trails
    #[arg(long, requires = "t")]
    pub scenario: Option<PathBuf>,
    /// Time in the scenario, s
    #[arg(long, value_parser = parse_finite, requires = "scenario")]
    pub t: Option<f64>,
    /// Picture size, WIDTHxHEIGHT
    #[arg(long, default_value = "1280x720", value_parser = parse_size)]
    pub size: (u32, u32),
    /// Switching threshold Θ drawn on the sphere and planes, degrees (30–75)
    #[arg(long, value_parser = parse_finite, allow_negative_numbers = true, default_value = "60")]
    pub threshold_deg: f64,
    /// Output PNG
    #[arg(long, value_name = "FILE.png")]
    pub out: PathBuf,
}

#[cfg(feature = "app")]
fn parse_view(s: &str) -> Result<crate::scene::View, String> {
    s.parse()
}

#[cfg(feature = "app")]
fn parse_size(s: &str) -> Result<(u32, u32), String> {
    let bad =
        || format!("'{s}' is not a size: give WIDTHxHEIGHT, each 16–8192 pixels (e.g. 1280x720)");
    let (w, h) = s.split_once(['x', 'X']).ok_or_else(bad)?;
    let (w, h): (u32, u32) = (
        w.trim().parse().map_err(|_| bad())?,
        h.trim().parse().map_err(|_| bad())?,
    );
    if !(16..=8192).contains(&w) || !(16..=8192).contains(&h) {
        return Err(bad());
    }
    Ok((w, h))
}

#[derive(Debug, Args)]
pub struct SimulateArgs {
    /// Flight scenario file (.toml or .json)
    pub scenario: PathBuf,
    /// Output file: .csv or .json [default: CSV on stdout]
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum InputChart {
    Euler,
    Nadir,
    Zenith,
    Quaternion,
    Matrix,
}

#[derive(Debug, Args)]
pub struct ConvertArgs {
    /// Representation of the values: euler ψ θ φ | nadir λ μ σ | zenith λ μ δ |
    /// quaternion w x y z | matrix a11 a12 a13 a21 … a33 (row-major)
    #[arg(long, value_enum, value_name = "CHART")]
    pub from: InputChart,
    /// Angles (ψ θ φ, σ, δ) are in degrees instead of radians
    #[arg(long)]
    pub deg: bool,
    /// The values; negative numbers need no `--`
    #[arg(required = true, allow_negative_numbers = true, value_name = "V")]
    pub values: Vec<String>,
}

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

fn parse_scheme(s: &str) -> Result<Scheme, String> {
    s.parse()
}

fn parse_finite(s: &str) -> Result<f64, String> {
    match s.trim().parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        Ok(_) => Err(format!("'{s}' is not a finite number")),
        Err(_) => Err(format!("'{s}' is not a number")),
    }
}

/// A failure reported once, here at the edge.
#[derive(Debug)]
pub enum CliError {
    /// Bad input: exit status 2.
    Usage(String),
    /// The input was fine but the computation could not finish: exit status 1.
    Failure(String),
}

/// Parses `args` and runs the command, printing JSON on stdout and errors on stderr.
pub fn main_with_args(args: impl IntoIterator<Item = std::ffi::OsString>) -> ExitCode {
    let cli = match Cli::try_parse_from(args) {
        Ok(cli) => cli,
        Err(e) => return report_clap_error(e),
    };
    let Some(command) = cli.command else {
        #[cfg(feature = "app")]
        return open_app("");
        #[cfg(not(feature = "app"))]
        {
            let _ = <Cli as clap::CommandFactory>::command().print_help();
            return ExitCode::from(2);
        }
    };
    let result = match command {
        #[cfg(feature = "app")]
        Command::App(args) => return open_app(&args.options),
        Command::Convert(args) => convert(&args),
        Command::Integrate(args) => integrate(&args),
        Command::Simulate(args) => simulate(&args),
        #[cfg(feature = "app")]
        Command::Render(args) => render(&args),
    };
    match result {
        Ok(output) => {
            if !output.is_empty() {
                println!("{output}");
            }
            ExitCode::SUCCESS
        }
        Err(CliError::Usage(message)) => {
            eprintln!("error: {message}");
            ExitCode::from(2)
        }
        Err(CliError::Failure(message)) => {
            eprintln!("error: {message}");
            ExitCode::from(1)
        }
    }
}

/// Opens the window; a bad option is reported on stderr and its default used.
#[cfg(feature = "app")]
fn open_app(query: &str) -> ExitCode {
    let (options, notices) = crate::options::AppOptions::from_query(query);
    match crate::app::run_native(options, notices) {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("error: {message}");
            ExitCode::from(1)
        }
    }
}

/// clap's messages span several lines; ours are one line (help and version print as usual).
fn report_clap_error(e: clap::Error) -> ExitCode {
    use clap::error::ErrorKind;
    match e.kind() {
        ErrorKind::DisplayHelp
        | ErrorKind::DisplayVersion
        | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
            let _ = e.print();
            if e.kind() == ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand {
                ExitCode::from(2)
            } else {
                ExitCode::SUCCESS
            }
        }
        _ => {
            let rendered = e.render().to_string();
            let line = rendered
                .lines()
                .map(str::trim)
                .filter(|l| {
                    !l.is_empty()
                        && !l.starts_with("For more information")
                        && !l.starts_with("Usage:")
                })
                .collect::<Vec<_>>()
                .join(" ");
            eprintln!("{line}");
            ExitCode::from(2)
        }
    }
}

/// The `convert` output (docs/spec/interfaces.md): radians unless the key ends in `_deg`; `null` where a chart
/// is singular.
#[derive(Debug, Serialize)]
struct ConvertOutput {
    euler: [f64; 3],
    euler_deg: [f64; 3],
    nadir: Option<[f64; 3]>,
    zenith: Option<[f64; 3]>,
    quaternion: [f64; 4],
    matrix: [[f64; 3]; 3],
    theta_deg: f64,
}

fn rows(m: &Matrix3<f64>) -> [[f64; 3]; 3] {
    [0, 1, 2].map(|i| [m[(i, 0)], m[(i, 1)], m[(i, 2)]])
}

impl From<&Representations> for ConvertOutput {
    fn from(r: &Representations) -> Self {
        let e = r.euler;
        let q = r.quaternion;
        Self {
            euler: [e.psi, e.theta, e.phi],
            euler_deg: e.to_degrees(),
            nadir: r.nadir.map(|n| [n.lambda, n.mu, n.sigma]),
            zenith: r.zenith.map(|z| [z.lambda, z.mu, z.delta]),
            quaternion: [q.w, q.x, q.y, q.z],
            matrix: rows(&r.matrix),
            theta_deg: e.theta.to_degrees(),
        }
    }
}

fn parse_values(args: &ConvertArgs) -> Result<Vec<f64>, CliError> {
    args.values
        .iter()
        .map(|s| {
            parse_finite(s).map_err(|e| {
                CliError::Usage(format!("value {e}: every value must be a finite number"))
            })
        })
        .collect()
}

fn convert(args: &ConvertArgs) -> Result<String, CliError> {
    let (expected, names) = match args.from {
        InputChart::Euler => (3, "ψ θ φ"),
        InputChart::Nadir => (3, "λ_n μ_n σ"),
        InputChart::Zenith => (3, "λ_z μ_z δ"),
        InputChart::Quaternion => (4, "w x y z"),
        InputChart::Matrix => (9, "a11 a12 a13 a21 a22 a23 a31 a32 a33"),
    };
    let name = args
        .from
        .to_possible_value()
        .map(|v| v.get_name().to_string())
        .unwrap_or_default();
    if args.values.len() != expected {
        return Err(CliError::Usage(format!(
            "--from {name} takes {expected} values ({names}), got {}: {}",
            args.values.len(),
            args.values.join(" ")
        )));
    }
    let v = parse_values(args)?;
    let angle = |x: f64| if args.deg { x.to_radians() } else { x };
    if args.deg && matches!(args.from, InputChart::Quaternion | InputChart::Matrix) {
        return Err(CliError::Usage(format!(
            "--deg applies to angles (--from euler, nadir, zenith); {name} values have no unit"
        )));
    }
    let representations = match args.from {
        InputChart::Euler => {
            Attitude::Euler(Euler::new(angle(v[0]), angle(v[1]), angle(v[2]))).representations()
        }
        InputChart::Nadir => Attitude::Nadir(Nadir::new(v[0], v[1], angle(v[2]))).representations(),
        InputChart::Zenith => {
            Attitude::Zenith(Zenith::new(v[0], v[1], angle(v[2]))).representations()
        }
        InputChart::Quaternion => {
            let q = unit_quaternion([v[0], v[1], v[2], v[3]])
                .map_err(|e| CliError::Usage(e.to_string()))?;
            Attitude::Quaternion(q).representations()
        }
        InputChart::Matrix => {
            let m = Matrix3::from_row_slice(&v);
            check_rotation(&m).map_err(|e| CliError::Usage(e.to_string()))?;
            Representations::from_matrix(&m)
        }
    };
    let mut output = ConvertOutput::from(&representations);
    if args.deg && args.from == InputChart::Euler {
        // Degrees in, degrees out exactly as typed (canonicalised in degrees, not via radians).
        output.euler_deg = Euler::canonical_degrees(v[0], v[1], v[2]);
        output.theta_deg = output.euler_deg[1];
    }
    to_json(&output)
}

fn to_json(value: &impl Serialize) -> Result<String, CliError> {
    let value = serde_json::to_value(value)
        .map_err(|e| CliError::Failure(format!("cannot write JSON: {e}")))?;
    let mut out = String::new();
    write_json_value(&mut out, &value, 0);
    Ok(out)
}

/// Pretty JSON, but with arrays of numbers (and arrays of those: matrices) and records of
/// scalars on one line each, so that a vector or a logged switch reads as one.
fn write_json_value(out: &mut String, value: &serde_json::Value, indent: usize) {
    use serde_json::Value;
    fn is_flat(v: &Value) -> bool {
        match v {
            Value::Array(items) => items
                .iter()
                .all(|i| !i.is_object() && (!i.is_array() || is_flat(i))),
            _ => !v.is_object(),
        }
    }
    let scalars_only = |map: &serde_json::Map<String, Value>| {
        map.values().all(|v| !v.is_object() && !v.is_array())
    };
    match value {
        Value::Object(map) if !map.is_empty() && scalars_only(map) => {
            // A small record (a switch of the log): one line.
            out.push('{');
            for (k, (key, item)) in map.iter().enumerate() {
                if k > 0 {
                    out.push_str(", ");
                }
                out.push_str(&Value::String(key.clone()).to_string());
                out.push_str(": ");
                out.push_str(&item.to_string());
            }
            out.push('}');
        }
        Value::Object(map) if !map.is_empty() => {
            out.push_str("{\n");
            for (k, (key, item)) in map.iter().enumerate() {
                out.push_str(&"  ".repeat(indent + 1));
                out.push_str(&Value::String(key.clone()).to_string());
                out.push_str(": ");
                write_json_value(out, item, indent + 1);
                if k + 1 < map.len() {
                    out.push(',');
                }
                out.push('\n');
            }
            out.push_str(&"  ".repeat(indent));
            out.push('}');
        }
        Value::Array(items) if !items.is_empty() && !is_flat(value) => {
            out.push_str("[\n");
            for (k, item) in items.iter().enumerate() {
                out.push_str(&"  ".repeat(indent + 1));
                write_json_value(out, item, indent + 1);
                if k + 1 < items.len() {
                    out.push(',');
                }
                out.push('\n');
            }
            out.push_str(&"  ".repeat(indent));
            out.push(']');
        }
        Value::Array(items) => {
            out.push('[');
            for (k, item) in items.iter().enumerate() {
                if k > 0 {
                    out.push_str(", ");
                }
                write_json_value(out, item, indent);
            }
            out.push(']');
        }
        other => out.push_str(&other.to_string()),
    }
}

#[derive(Debug, Serialize)]
struct IntegrateOutput {
    #[serde(rename = "final")]
    final_attitude: FinalAttitude,
    steps: u64,
    switches: Vec<SwitchOutput>,
}

#[derive(Debug, Serialize)]
struct FinalAttitude {
    matrix: [[f64; 3]; 3],
    euler: [f64; 3],
    quaternion: [f64; 4],
    chart: &'static str,
    state: Vec<f64>,
}

#[derive(Debug, Serialize)]
struct SwitchOutput {
    t: f64,
    from: &'static str,
    to: &'static str,
    theta_deg: f64,
}

impl From<&ChartSwitch> for SwitchOutput {
    fn from(s: &ChartSwitch) -> Self {
        Self {
            t: s.t,
            from: s.from.name(),
            to: s.to.name(),
            theta_deg: s.theta.to_degrees(),
        }
    }
}

fn integrate(args: &IntegrateArgs) -> Result<String, CliError> {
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
            "--dt {dt} must be a positive number of seconds"
        )));
    }
    let steps = scenario.total_steps(dt);
    if steps > MAX_STEPS {
        return Err(CliError::Usage(format!(
            "dt = {dt} s over {} s would take {steps} steps (at most {MAX_STEPS}); choose a larger dt",
            scenario.duration()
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
        switches: integrator
            .switches()
            .iter()
            .map(SwitchOutput::from)
            .collect(),
    };
    to_json(&output)
}

fn simulate(args: &SimulateArgs) -> Result<String, CliError> {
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
            std::fs::write(out, &buffer)
                .map_err(|e| CliError::Failure(format!("cannot write '{}': {e}", out.display())))?;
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

#[cfg(feature = "app")]
fn render(args: &RenderArgs) -> Result<String, CliError> {
    use crate::render::{Renderer, offscreen};
    use crate::scene::{SceneInput, ViewSettings};
    use crate::sphere::{Plane, Symbol};

    if args
        .out
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase)
        .as_deref()
        != Some("png")
    {
        return Err(CliError::Usage(format!(
            "--out '{}' must name a .png file",
            args.out.display()
        )));
    }
    let config = SwitchingConfig::from_degrees(args.threshold_deg, 0.0)
        .map_err(|e| CliError::Usage(e.to_string()))?;
    let (earth_from_body, chart, trail_nadir, trail_zenith, position_ned, flight_path) =
        match (&args.scenario, args.t) {
            (Some(path), Some(t)) => {
                let shown = path.display();
                let is_json = path.extension().and_then(|e| e.to_str()) == Some("json");
                let text = std::fs::read_to_string(path)
                    .map_err(|e| CliError::Usage(format!("cannot read scenario '{shown}': {e}")))?;
                let mut scenario = FlightScenario::parse(&text, is_json)
                    .map_err(|e| CliError::Usage(format!("scenario '{shown}': {e}")))?;
                if t < 0.0 {
                    return Err(CliError::Usage(format!(
                        "--t {t} must be a time in the scenario, at least 0 s"
                    )));
                }
                scenario.output_interval = 0.05;
                let run = scenario
                    .run_until(Some(t))
                    .map_err(|e| CliError::Usage(format!("scenario '{shown}': {e}")))?;
                if run.end + scenario.config.dt < t {
                    return Err(CliError::Usage(format!(
                        "--t {t} is after the end of scenario '{shown}' (it ends at {:.2} s)",
                        run.end
                    )));
                }
                let last = run
                    .rows
                    .last()
                    .ok_or_else(|| CliError::Failure("the scenario produced no state".into()))?;
                let to_matrix = |r: &crate::scenario::TrajectoryRow| {
                    crate::attitude::Quaternion::new(r.qw, r.qx, r.qy, r.qz).earth_from_body()
                };
                let trail = |plane: Plane| -> Vec<nalgebra::Vector2<f64>> {
                    run.rows
                        .iter()
                        .filter_map(|r| plane.project(&Symbol::from_matrix(&to_matrix(r)).a))
                        .collect()
                };
                let chart = crate::attitude::Chart::ALL
                    .into_iter()
                    .find(|c| c.name() == last.chart)
                    .unwrap_or(crate::attitude::Chart::Euler);
                let path: Vec<nalgebra::Vector3<f64>> = run
                    .rows
                    .iter()
                    .map(|r| nalgebra::Vector3::new(r.north_m, r.east_m, r.down_m))
                    .collect();
                let position = path.last().copied().unwrap_or_default();
                (
                    to_matrix(last),
                    chart,
                    trail(Plane::Nadir),
                    trail(Plane::Zenith),
                    position,
                    path,
                )
            }
            _ => {
                let d = args.deg.clone().unwrap_or_else(|| vec![15.0, 0.0, 35.0]);
                let euler = Euler::from_degrees(d[0], d[1], d[2]);
                let switching = crate::attitude::ChartSwitching::new(Scheme::ThreeRegime, config);
                let chart = switching.regime_chart(Attitude::Euler(euler).theta());
                let position = nalgebra::Vector3::new(0.0, 0.0, -crate::sim::START_ALTITUDE);
                (
                    euler.earth_from_body(),
                    chart,
                    vec![],
                    vec![],
                    position,
                    vec![],
                )
            }
        };
    let input = SceneInput {
        earth_from_body,
        chart,
        threshold: config.threshold(),
        trail_nadir: &trail_nadir,
        trail_zenith: &trail_zenith,
        position_ned,
        flight_path: &flight_path,
    };
    let scene = crate::scene::build(&input, &ViewSettings::new(args.view));
    let gpu = offscreen::Gpu::headless().map_err(|e| CliError::Failure(e.to_string()))?;
    let mut renderer = Renderer::new(&gpu.device, &gpu.queue, offscreen::FORMAT);
    let (width, height) = args.size;
    let picture = offscreen::render_picture(&gpu, &mut renderer, &scene, width, height)
        .map_err(|e| CliError::Failure(e.to_string()))?;
    picture
        .save(&args.out)
        .map_err(|e| CliError::Failure(format!("cannot write '{}': {e}", args.out.display())))?;
    eprintln!(
        "wrote {} ({width}×{height}, {} view, rendered on {} via {:?})",
        args.out.display(),
        args.view.name(),
        gpu.adapter.name,
        gpu.adapter.backend
    );
    Ok(String::new())
}
