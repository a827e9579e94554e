//! `stereoflight render`: one view drawn offscreen to a PNG, of an attitude or of a flight
//! scenario at a moment.

use std::path::PathBuf;

use clap::Args;

use crate::attitude::{Attitude, Euler, Scheme, SwitchingConfig};
use crate::scenario::FlightScenario;

use super::{CliError, output_file, parse_finite};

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
    #[arg(long, value_parser = parse_finite, allow_negative_numbers = true, requires = "scenario")]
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

fn parse_view(s: &str) -> Result<crate::scene::View, String> {
    s.parse()
}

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

pub(super) fn run(args: &RenderArgs) -> Result<String, CliError> {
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
    if let Some(scenario) = &args.scenario {
        output_file::not_an_input(&args.out, scenario)?;
    }
    let config = SwitchingConfig::from_degrees(args.threshold_deg, 0.0)
        .map_err(|e| CliError::Usage(e.to_string()))?;
    let (earth_from_body, chart, trail_nadir, trail_zenith, position_ned, flight_path) =
        match (&args.scenario, args.t) {
            (Some(path), Some(t)) => {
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
