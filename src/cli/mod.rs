//! The `stereoflight` command line: headless conversions, integrations, flights and pictures
//! with a JSON contract (docs/spec/interfaces.md), one file a subcommand. Bad input gives a
//! one-line error naming the value and the valid choices, and exit status 2.

mod bridge;
mod convert;
mod integrate;
mod json;
mod live;
mod log;
mod output_file;
#[cfg(feature = "app")]
mod render;
mod simulate;

use std::process::ExitCode;

#[cfg(feature = "app")]
use clap::Args;
use clap::{Parser, Subcommand};

use crate::attitude::Scheme;

pub use bridge::BridgeArgs;
pub use convert::{ConvertArgs, InputChart};
pub use integrate::IntegrateArgs;
pub use live::LiveArgs;
pub use log::LogArgs;
#[cfg(feature = "app")]
pub use render::RenderArgs;
pub use simulate::SimulateArgs;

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
    /// Read a flight log (PX4 ULog, JSBSim CSV, stereoflight CSV, or any CSV with the column
    /// flags), print its summary and switch log (JSON), and write the per-sample analysis.
    ///
    /// Example: stereoflight log flight.ulg --out flight-analysis.csv
    Log(Box<LogArgs>),
    /// Follow a vehicle live over MAVLink (UDP, TCP, serial or WebSocket): one JSON line per
    /// chart switch as it happens, and at the end the summary `log` gives of the same samples.
    ///
    /// Example: stereoflight live udpin:0.0.0.0:14550 --duration 60 --out flight.csv
    Live(Box<LiveArgs>),
    /// Offer a vehicle's MAVLink to pages as a read-only WebSocket (ws://127.0.0.1:8765/mavlink),
    /// and with --serve the app beside it: one command from a vehicle to a browser.
    ///
    /// Example: stereoflight bridge udpin:0.0.0.0:14550 --serve
    Bridge(Box<BridgeArgs>),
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
fn parse_scheme(s: &str) -> Result<Scheme, crate::named_enum::UnknownName> {
    s.parse()
}

fn parse_finite(s: &str) -> Result<f64, String> {
    match s.trim().parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        Ok(_) => Err(format!(
            "'{}' is not a finite number",
            crate::quoted::quoted(s)
        )),
        Err(_) => Err(format!("'{}' is not a number", crate::quoted::quoted(s))),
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

/// Parses the command line as clap does, except that any token Rust reads as a number is a
/// value, never a flag. clap's `allow_negative_numbers` knows `-1`, `-0.5` and `-1e5` only; it
/// takes `-1e-5`, `-6.4E-05`, `-inf` and `-nan` for short flags, though the CLI's own output
/// (`-6.12e-17`) is full of such numbers. A finite one is respelt without an exponent, with the
/// same value to the last bit (Rust's shortest round-trip decimal); a non-finite one is refused
/// here, by name, since no option takes it.
///
/// A negative number right after an option that takes a value (`--time -1`) is joined to it
/// (`--time=-1`), so the option gets it and says what is wrong with it, instead of clap asking
/// for `-- -1`.
pub fn parse_args(args: impl IntoIterator<Item = std::ffi::OsString>) -> Result<Cli, ParseError> {
    let takes_value = options_taking_values();
    let mut subcommand = String::new();
    let mut line: Vec<std::ffi::OsString> = Vec::new();
    let mut after_terminator = false;
    for arg in args {
        if subcommand.is_empty()
            && !line.is_empty()
            && let Some(name) = arg.to_str().filter(|n| takes_value.contains_key(*n))
        {
            subcommand = name.to_string();
        }
        let negative_number = arg
            .to_str()
            .is_some_and(|t| t.starts_with('-') && t.trim().parse::<f64>().is_ok());
        if !after_terminator
            && negative_number
            && let Some(last) = line.last_mut()
            && last
                .to_str()
                .and_then(|l| l.strip_prefix("--"))
                .is_some_and(|name| takes_value[&subcommand].contains(name))
        {
            let mut joined = last.clone();
            joined.push("=");
            joined.push(&arg);
            *last = joined;
            continue;
        }
        let respelt = match arg.to_str() {
            Some(text) if !after_terminator && text.starts_with('-') && text.len() > 1 => {
                match text.trim().parse::<f64>() {
                    Ok(v) if text.bytes().any(|b| b.is_ascii_alphabetic()) => {
                        if !v.is_finite() {
                            return Err(ParseError::NotFinite(text.to_string()));
                        }
                        Some(format!("{v}").into())
                    }
                    _ => None,
                }
            }
            Some("--") => {
                after_terminator = true;
                None
            }
            _ => None,
        };
        line.push(respelt.unwrap_or(arg));
    }
    Cli::try_parse_from(line).map_err(ParseError::Clap)
}

/// For the top level (key "") and each subcommand, the long names of its options that take
/// exactly one value.
fn options_taking_values() -> std::collections::HashMap<String, std::collections::HashSet<String>> {
    fn one_value(command: &clap::Command) -> std::collections::HashSet<String> {
        command
            .get_arguments()
            .filter(|a| {
                a.get_action().takes_values()
                    && a.get_num_args().is_none_or(|n| n.max_values() == 1)
            })
            .filter_map(|a| a.get_long().map(str::to_string))
            .collect()
    }
    let mut command = <Cli as clap::CommandFactory>::command();
    command.build();
    let mut names = std::collections::HashMap::new();
    names.insert(String::new(), one_value(&command));
    for sub in command.get_subcommands() {
        names.insert(sub.get_name().to_string(), one_value(sub));
    }
    names
}

/// Why a command line did not parse.
#[derive(Debug)]
pub enum ParseError {
    /// `-inf`, `-nan` and the like, which no option accepts.
    NotFinite(String),
    /// Everything else, as clap says it.
    Clap(clap::Error),
}

/// Parses `args` and runs the command, printing JSON on stdout and errors on stderr.
pub fn main_with_args(args: impl IntoIterator<Item = std::ffi::OsString>) -> ExitCode {
    let cli = match parse_args(args) {
        Ok(cli) => cli,
        Err(ParseError::Clap(e)) => return report_clap_error(e),
        Err(ParseError::NotFinite(value)) => {
            eprintln!(
                "error: '{}' is not a finite number: every number must be finite",
                crate::quoted::quoted(&value)
            );
            return ExitCode::from(2);
        }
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
        Command::Convert(args) => convert::run(&args),
        Command::Integrate(args) => integrate::run(&args),
        Command::Simulate(args) => simulate::run(&args),
        Command::Log(args) => log::run(&args),
        Command::Live(args) => live::run(&args),
        Command::Bridge(args) => bridge::run(&args),
        #[cfg(feature = "app")]
        Command::Render(args) => render::run(&args),
    };
    match result {
        Ok(output) => print_output(&output),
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

/// Writes a command's output to stdout. A reader that stops early (`| head`) ends the run
/// quietly, as it would end any Unix tool; another write error (a full disk behind a
/// redirection) is one line and exit status 1. `println!` would panic on either.
fn print_output(output: &str) -> ExitCode {
    use std::io::Write;
    if output.is_empty() {
        return ExitCode::SUCCESS;
    }
    let mut stdout = std::io::stdout().lock();
    match writeln!(stdout, "{output}").and_then(|()| stdout.flush()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: cannot write the output: {e}");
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
