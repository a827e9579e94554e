//! Final-attitude error of every scheme against the exact solution R0·exp(t[ω]×), on the
//! kinematic scenarios in `assets/scenarios/kinematic/`: a table at dt = 0.01 s and 0.005 s,
//! and with `--plot FILE.svg` the error of each scheme against dt (0.04 s down to 1/800 s) on
//! four of them, the plot of docs/accuracy.md.
//!
//! cargo run --release --example accuracy [-- [--plot FILE.svg] [SCENARIO.json ...]]

use std::path::{Path, PathBuf};

use plotters::prelude::*;
use stereoflight::attitude::{Scheme, SwitchingConfig, exact::geodesic_distance};
use stereoflight::scenario::KinematicScenario;

const SCHEMES: [(Scheme, &str); 4] = [
    (Scheme::EulerOnly, "plain Euler"),
    (Scheme::TwoRegime, "two-regime"),
    (Scheme::ThreeRegime, "three-regime"),
    (Scheme::Quaternion, "quaternion"),
];

/// The scenarios of the plot, with their titles.
const PLOTTED: [(&str, &str); 4] = [
    ("tilted-loop.json", "loop tilted 0.1°"),
    ("hammerhead.json", "hammerhead (yaw pivot at θ = 90°)"),
    (
        "tilted-vertical-roll.json",
        "vertical roll, 0.2° off, tilted",
    ),
    ("tumble-1.json", "random tumble (±1.5 rad/s)"),
];

fn kinematic_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("assets/scenarios/kinematic")
}

fn load(path: &Path) -> KinematicScenario {
    let text = std::fs::read_to_string(path)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
    KinematicScenario::from_json(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// The final-attitude error of `scheme` at step `dt` (NaN where the integration blew up).
fn error(scenario: &KinematicScenario, scheme: Scheme, dt: f64) -> f64 {
    let exact = scenario.exact_final_matrix();
    match scenario.integrate(scheme, SwitchingConfig::default(), dt) {
        Ok(run) => geodesic_distance(&run.attitude().earth_from_body(), &exact),
        Err(_) => f64::NAN,
    }
}

fn table(files: &[PathBuf]) {
    println!("Final-attitude geodesic error (rad) vs the exact solution, Θ = 60°, no hysteresis");
    println!(
        "{:<26} {:>6} {:>11} {:>11} {:>11} {:>11} {:>9}",
        "scenario", "dt", "euler", "two-regime", "three-reg.", "quaternion", "3R/quat"
    );
    for path in files {
        let scenario = load(path);
        for dt in [0.01, 0.005] {
            let [euler, two, three, quat] = SCHEMES.map(|(scheme, _)| error(&scenario, scheme, dt));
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

/// Error against dt for every scheme on the plotted scenarios, as a 2 × 2 SVG.
fn plot(out: &Path) -> Result<(), Box<dyn std::error::Error>> {
    let steps: Vec<f64> = (0..6).map(|k| 0.04 / 2f64.powi(k)).collect();
    let colours = [
        RGBColor(200, 60, 60),
        RGBColor(140, 90, 200),
        RGBColor(30, 120, 220),
        RGBColor(90, 90, 90),
    ];
    let root = SVGBackend::new(out, (1200, 860)).into_drawing_area();
    root.fill(&WHITE)?;
    let (title, body) = root.split_vertically(40);
    title.draw_text(
        "Final-attitude error against dt (Θ = 60°): RK4 in each scheme vs the exact solution",
        &("sans-serif", 20).into_font().color(&BLACK),
        (20, 12),
    )?;
    for (area, (file, caption)) in body.split_evenly((2, 2)).iter().zip(PLOTTED) {
        let scenario = load(&kinematic_dir().join(file));
        let mut chart = ChartBuilder::on(area)
            .caption(caption, ("sans-serif", 17))
            .margin(12)
            .x_label_area_size(38)
            .y_label_area_size(62)
            .build_cartesian_2d((0.001f64..0.05).log_scale(), (1e-16f64..1.0).log_scale())?;
        chart
            .configure_mesh()
            .x_desc("dt (s)")
            .y_desc("error (rad)")
            .x_label_formatter(&|v| format!("{v:.3}"))
            .y_label_formatter(&|v| format!("{v:.0e}"))
            .draw()?;
        for ((scheme, name), colour) in SCHEMES.into_iter().zip(colours) {
            // Errors at rounding level are floored at 1e-16 to stay on the log axis.
            let points: Vec<(f64, f64)> = steps
                .iter()
                .map(|&dt| (dt, error(&scenario, scheme, dt)))
                .filter(|(_, e)| e.is_finite())
                .map(|(dt, e)| (dt, e.max(1e-16)))
                .collect();
            chart
                .draw_series(LineSeries::new(points.clone(), colour.stroke_width(2)))?
                .label(name)
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(2))
                });
            chart.draw_series(
                points
                    .into_iter()
                    .map(|p| Circle::new(p, 3, colour.filled())),
            )?;
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::LowerRight)
            .border_style(BLACK)
            .background_style(WHITE.mix(0.85))
            .draw()?;
    }
    root.present()?;
    Ok(())
}

fn main() {
    let mut args: Vec<String> = std::env::args().skip(1).collect();
    let plot_to = args.iter().position(|a| a == "--plot").map(|i| {
        args.remove(i);
        if i < args.len() {
            PathBuf::from(args.remove(i))
        } else {
            eprintln!("--plot needs a file name (e.g. --plot docs/accuracy-vs-dt.svg)");
            std::process::exit(2);
        }
    });
    let mut files: Vec<PathBuf> = args.iter().map(PathBuf::from).collect();
    if files.is_empty() {
        files = std::fs::read_dir(kinematic_dir())
            .expect("assets/scenarios/kinematic")
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.extension().is_some_and(|x| x == "json"))
            .collect();
        files.sort();
    }
    table(&files);
    if let Some(out) = plot_to {
        match plot(&out) {
            Ok(()) => eprintln!("wrote {}", out.display()),
            Err(e) => {
                eprintln!("cannot draw {}: {e}", out.display());
                std::process::exit(1);
            }
        }
    }
}
