//! `stereoflight convert`: one attitude in every representation.

use clap::{Args, ValueEnum};
use nalgebra::Matrix3;
use serde::Serialize;

use crate::attitude::angle::wrap_degrees;
use crate::attitude::{Attitude, ChartDigitsLost, Euler, Nadir, Representations, Zenith};
use crate::scenario::{check_rotation, unit_quaternion};

use super::json::{rows, to_json};
use super::{CliError, parse_finite};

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
    /// The values; negative numbers (-1e-5, -inf) need no `--`
    #[arg(required = true, allow_negative_numbers = true, value_name = "V")]
    pub values: Vec<String>,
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
    /// Decimal digits each chart has lost at this attitude (`null` where it is singular).
    digits_lost: DigitsLostOutput,
}

#[derive(Debug, Serialize)]
struct DigitsLostOutput {
    euler: f64,
    nadir: Option<f64>,
    zenith: Option<f64>,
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
            digits_lost: {
                let lost = ChartDigitsLost::of(r);
                DigitsLostOutput {
                    euler: lost.euler,
                    nadir: lost.nadir,
                    zenith: lost.zenith,
                }
            },
        }
    }
}

fn singular(e: crate::attitude::ChartSingular) -> CliError {
    CliError::Usage(e.to_string())
}

impl ConvertOutput {
    /// The name of the first number that is not finite, if any: nothing is printed then.
    fn first_not_finite(&self) -> Option<&'static str> {
        let finite = |xs: &[f64]| xs.iter().all(|x| x.is_finite());
        [
            (
                "Euler angles",
                finite(&self.euler) && finite(&self.euler_deg),
            ),
            ("nadir coordinates", self.nadir.is_none_or(|n| finite(&n))),
            ("zenith coordinates", self.zenith.is_none_or(|z| finite(&z))),
            ("quaternion", finite(&self.quaternion)),
            ("matrix", self.matrix.iter().all(|r| finite(r))),
            ("digits lost", self.digits_lost.euler.is_finite()),
        ]
        .into_iter()
        .find(|(_, ok)| !ok)
        .map(|(name, _)| name)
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

pub(super) fn run(args: &ConvertArgs) -> Result<String, CliError> {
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
    // Degrees are reduced exactly before they become radians (1e20° is −80°).
    let angle = |x: f64| {
        if args.deg {
            wrap_degrees(x).to_radians()
        } else {
            x
        }
    };
    if args.deg && matches!(args.from, InputChart::Quaternion | InputChart::Matrix) {
        return Err(CliError::Usage(format!(
            "--deg applies to angles (--from euler, nadir, zenith); {name} values have no unit"
        )));
    }
    let representations = match args.from {
        InputChart::Euler => {
            Attitude::Euler(Euler::new(angle(v[0]), angle(v[1]), angle(v[2]))).representations()
        }
        // A plane point so far out that its square overflows is the other chart's point near
        // its centre, exactly: the attitude is taken from there.
        InputChart::Nadir => {
            let n = Nadir::new(v[0], v[1], angle(v[2]));
            match n.f_squared().is_finite() {
                true => Attitude::Nadir(n),
                false => Attitude::Zenith(n.to_zenith().map_err(singular)?),
            }
            .representations()
        }
        InputChart::Zenith => {
            let z = Zenith::new(v[0], v[1], angle(v[2]));
            match z.f_squared().is_finite() {
                true => Attitude::Zenith(z),
                false => Attitude::Nadir(z.to_nadir().map_err(singular)?),
            }
            .representations()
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
    if let Some(bad) = output.first_not_finite() {
        return Err(CliError::Usage(format!(
            "--from {name} {}: the attitude's {bad} is not a finite number in f64; no output",
            args.values.join(" ")
        )));
    }
    if args.deg && args.from == InputChart::Euler {
        // Degrees in, degrees out exactly as typed (canonicalised in degrees, not via radians).
        output.euler_deg = Euler::canonical_degrees(v[0], v[1], v[2]);
        output.theta_deg = output.euler_deg[1];
    }
    to_json(&output)
}
