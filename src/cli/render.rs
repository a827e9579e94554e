//! `stereoflight render`: one view drawn offscreen to a PNG, of an attitude, of a flight
//! scenario at a moment, or of a flight log at a moment.

use std::path::{Path, PathBuf};

use clap::Args;
use nalgebra::{Matrix3, Vector2, Vector3};

use crate::attitude::{Attitude, Chart, Euler, Quaternion, Scheme, SwitchingConfig};
use crate::log::{AnalysisConfig, LogAnalysis};
use crate::scenario::FlightScenario;
use crate::sphere::{Plane, Symbol};

use super::{CliError, output_file, parse_finite};

#[derive(Debug, Args)]
pub struct RenderArgs {
    /// sphere | nadir | zenith | aircraft | overview | flight | adi
    #[arg(long, value_parser = parse_view, default_value = "sphere")]
    pub view: crate::scene::View,
    /// The attitude ψ θ φ in degrees [default: the paper's Fig. 1, 15 0 35]
    #[arg(long, num_args = 3, allow_negative_numbers = true, value_names = ["PSI", "THETA", "PHI"], value_parser = parse_finite, conflicts_with_all = ["scenario", "log"])]
    pub deg: Option<Vec<f64>>,
    /// A flight scenario (.toml or .json) to fly up to --t, drawing its state and trails
    #[arg(long, requires = "t", conflicts_with = "log")]
    pub scenario: Option<PathBuf>,
    /// A flight log (ULog or CSV, as `stereoflight log` reads it) to draw at --t, with its
    /// trails (the log's column flags are not taken here: a CSV must be of a known format)
    #[arg(long, requires = "t")]
    pub log: Option<PathBuf>,
    /// Time in the scenario, or in the log from its first attitude sample, s
    #[arg(long, value_parser = parse_finite, allow_negative_numbers = true)]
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

fn parse_view(s: &str) -> Result<crate::scene::View, crate::named_enum::UnknownName> {
    s.parse()
}

fn parse_size(s: &str) -> Result<(u32, u32), String> {
    let bad = || {
        format!(
            "'{}' is not a size: give WIDTHxHEIGHT, each 16–8192 pixels (e.g. 1280x720)",
            crate::quoted::quoted(s)
        )
    };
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

pub(super) fn run(args: &RenderArgs) -> Result<String, CliError> {
    use crate::render::{Renderer, offscreen};
    use crate::scene::{SceneInput, ViewSettings};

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
    for input in [&args.scenario, &args.log].into_iter().flatten() {
        output_file::not_an_input(&args.out, input)?;
    }
    let config = SwitchingConfig::from_degrees(args.threshold_deg, 0.0)
        .map_err(|e| CliError::Usage(e.to_string()))?;
    let moment = match (&args.scenario, &args.log, args.t) {
        (Some(path), _, Some(t)) => scenario_moment(path, t)?,
        (_, Some(path), Some(t)) => log_moment(path, t, config)?,
        (None, None, Some(_)) => {
            return Err(CliError::Usage(
                "--t is a time in a flight: give --scenario FILE or --log FILE with it".into(),
            ));
        }
        _ => {
            let d = args.deg.clone().unwrap_or_else(|| vec![15.0, 0.0, 35.0]);
            let euler = Euler::from_degrees(d[0], d[1], d[2]);
            let switching = crate::attitude::ChartSwitching::new(Scheme::ThreeRegime, config);
            Moment {
                earth_from_body: euler.earth_from_body(),
                chart: switching.regime_chart(Attitude::Euler(euler).theta()),
                trail_nadir: vec![],
                trail_zenith: vec![],
                position_ned: Vector3::new(0.0, 0.0, -crate::sim::START_ALTITUDE),
                flight_path: vec![],
            }
        }
    };
    let Moment {
        earth_from_body,
        chart,
        trail_nadir,
        trail_zenith,
        position_ned,
        flight_path,
    } = moment;
    let input = SceneInput::still(earth_from_body, chart, config.threshold())
        .with_trails(&trail_nadir, &trail_zenith)
        .with_flight(position_ned, &flight_path);
    let scene = crate::scene::build(&input, &ViewSettings::new(args.view));
    let gpu = offscreen::Gpu::headless().map_err(|e| match e {
        offscreen::RenderError::BadBackend(_) => CliError::Usage(e.to_string()),
        _ => CliError::Failure(e.to_string()),
    })?;
    let mut renderer = Renderer::new(&gpu.device, &gpu.queue, offscreen::FORMAT);
    let (width, height) = args.size;
    let picture = offscreen::render_picture(&gpu, &mut renderer, &scene, width, height)
        .map_err(|e| CliError::Failure(e.to_string()))?;
    let mut png = std::io::Cursor::new(Vec::new());
    picture
        .write_to(&mut png, image::ImageFormat::Png)
        .map_err(|e| CliError::Failure(format!("cannot encode the PNG: {e}")))?;
    output_file::write_whole(&args.out, png.get_ref())?;
    eprintln!(
        "wrote {} ({width}×{height}, {} view, rendered on {} via {:?})",
        args.out.display(),
        args.view.name(),
        gpu.adapter.name,
        gpu.adapter.backend
    );
    Ok(String::new())
}

/// What a picture shows: the attitude and its chart, the trails of A on both planes and the
/// path flown.
struct Moment {
    earth_from_body: Matrix3<f64>,
    chart: Chart,
    trail_nadir: Vec<Vector2<f64>>,
    trail_zenith: Vec<Vector2<f64>>,
    position_ned: Vector3<f64>,
    flight_path: Vec<Vector3<f64>>,
}

/// The trails of A on p_n and p_z through `attitudes`, oldest first.
fn trails(attitudes: impl Iterator<Item = Matrix3<f64>>) -> (Vec<Vector2<f64>>, Vec<Vector2<f64>>) {
    let mut nadir = Vec::new();
    let mut zenith = Vec::new();
    for m in attitudes {
        let a = Symbol::from_matrix(&m).a;
        nadir.extend(Plane::Nadir.project(&a));
        zenith.extend(Plane::Zenith.project(&a));
    }
    (nadir, zenith)
}

/// A flight scenario flown up to `t`.
fn scenario_moment(path: &Path, t: f64) -> Result<Moment, CliError> {
    let shown = path.display();
    // As `simulate` reads them: .json (any case) is JSON, anything else TOML.
    let is_json = path
        .extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("json"));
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
        Quaternion::new(r.qw, r.qx, r.qy, r.qz).earth_from_body()
    };
    let (trail_nadir, trail_zenith) = trails(run.rows.iter().map(to_matrix));
    let flight_path: Vec<Vector3<f64>> = run
        .rows
        .iter()
        .map(|r| Vector3::new(r.north_m, r.east_m, r.down_m))
        .collect();
    Ok(Moment {
        earth_from_body: to_matrix(last),
        chart: Chart::ALL
            .into_iter()
            .find(|c| c.name() == last.chart)
            .unwrap_or(Chart::Euler),
        trail_nadir,
        trail_zenith,
        position_ned: flight_path.last().copied().unwrap_or_default(),
        flight_path,
    })
}

/// A flight log at `t` seconds from its first attitude sample: the attitude between the samples
/// around `t`, the chart the three-regime scheme holds it in, the trails of the last 30 s (as the
/// app draws them) and the path flown, where the log has positions.
fn log_moment(path: &Path, t: f64, config: SwitchingConfig) -> Result<Moment, CliError> {
    const TRAIL_SECONDS: f64 = 30.0;
    const MOST_POINTS: usize = 4000;
    let log = super::log::read_log(path, &Default::default())?;
    if !(0.0..=log.duration()).contains(&t) {
        return Err(CliError::Usage(format!(
            "--t {} is outside log '{}': it runs from 0 to {} s",
            crate::number_text::Shown(t),
            path.display(),
            crate::number_text::Shown(log.duration())
        )));
    }
    // The chart at t is all it needs: not the drift of the logged rates.
    let analysis = LogAnalysis::without_drift(
        &log,
        AnalysisConfig {
            switching: config,
            ..AnalysisConfig::default()
        },
    );
    let now = log.index_at(t);
    let from = log.index_at(t - TRAIL_SECONDS);
    let stride = (now - from).div_ceil(MOST_POINTS).max(1);
    let attitude = log.attitude_at(t);
    let picks = (from..=now)
        .step_by(stride)
        .map(|i| log.attitudes()[i].earth_from_body())
        .chain(std::iter::once(attitude.earth_from_body()));
    let (trail_nadir, trail_zenith) = trails(picks);
    let altitude_only = |i: usize| log.altitudes().map_or(crate::sim::START_ALTITUDE, |a| a[i]);
    let (position_ned, flight_path) = match log.positions() {
        Some(p) => {
            let path: Vec<Vector3<f64>> = (0..=now).step_by(stride).map(|i| p[i]).collect();
            (p[now], path)
        }
        None => (Vector3::new(0.0, 0.0, -altitude_only(now)), vec![]),
    };
    Ok(Moment {
        earth_from_body: attitude.earth_from_body(),
        chart: analysis.charts()[now],
        trail_nadir,
        trail_zenith,
        position_ned,
        flight_path,
    })
}
