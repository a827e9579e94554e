//! The per-sample analysis as records: one JSON object or one CSV row a sample, the same
//! fields in both (docs/spec/interfaces.md, `stereoflight log`).

use std::io::{self, Write};

use serde::Serialize;

use super::FlightLog;
use super::analysis::{DriftScheme, LogAnalysis};

/// One sample of the analysis. Angles in degrees where the name says `_deg`, else radians.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SampleRecord {
    /// Seconds from the first attitude sample.
    pub t: f64,
    /// w, x, y, z: body (FRD) to NED.
    pub quaternion: [f64; 4],
    /// ψ, θ, φ, degrees.
    pub euler_deg: [f64; 3],
    /// λ_n, μ_n, σ; null nose-up.
    pub nadir: Option<[f64; 3]>,
    /// λ_z, μ_z, δ; null nose-down.
    pub zenith: Option<[f64; 3]>,
    /// The chart the three-regime scheme holds it in.
    pub chart: &'static str,
    /// Digits the Euler chart loses here.
    pub digits_lost: f64,
    /// Digits the nadir chart loses (null nose-up).
    pub nadir_digits_lost: Option<f64>,
    /// Digits the zenith chart loses (null nose-down).
    pub zenith_digits_lost: Option<f64>,
    /// p, q, r in rad/s, if logged.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rates: Option<[f64; 3]>,
    /// Altitude, m, if logged.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub altitude_m: Option<f64>,
    /// Airspeed, m/s, if logged.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub airspeed: Option<f64>,
    /// Each scheme's drift from this attitude, rad (null after a divergence), if rates are
    /// logged.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub drift: Option<DriftAt>,
}

/// Each scheme's drift at one sample, rad; `None` (null) after the scheme diverged.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct DriftAt {
    /// The exact rotation at the mean rates.
    pub exact: Option<f64>,
    /// RK4, three-regime switching.
    #[serde(rename = "three-regime")]
    pub three_regime: Option<f64>,
    /// RK4, two-regime switching.
    #[serde(rename = "two-regime")]
    pub two_regime: Option<f64>,
    /// RK4 in Euler angles.
    pub euler: Option<f64>,
    /// RK4 on the quaternion.
    pub quaternion: Option<f64>,
}

impl DriftAt {
    fn of(analysis: &LogAnalysis, i: usize) -> Option<Self> {
        if analysis.drift.is_empty() {
            return None;
        }
        let mut at = Self::default();
        for d in &analysis.drift {
            let value = Some(d.values[i]).filter(|v| v.is_finite());
            match d.scheme {
                DriftScheme::Exact => at.exact = value,
                DriftScheme::ThreeRegime => at.three_regime = value,
                DriftScheme::TwoRegime => at.two_regime = value,
                DriftScheme::EulerOnly => at.euler = value,
                DriftScheme::Quaternion => at.quaternion = value,
            }
        }
        Some(at)
    }
}

impl SampleRecord {
    /// Sample `i`.
    pub fn of(log: &FlightLog, analysis: &LogAnalysis, i: usize) -> Self {
        let view = analysis.sample(log, i);
        let r = &view.representations;
        let q = log.attitudes()[i];
        let drift = DriftAt::of(analysis, i);
        Self {
            t: view.t,
            quaternion: [q.w, q.x, q.y, q.z],
            euler_deg: r.euler.to_degrees(),
            nadir: r.nadir.map(|n| [n.lambda, n.mu, n.sigma]),
            zenith: r.zenith.map(|z| [z.lambda, z.mu, z.delta]),
            chart: view.chart.name(),
            digits_lost: view.digits_lost.euler,
            nadir_digits_lost: view.digits_lost.nadir,
            zenith_digits_lost: view.digits_lost.zenith,
            rates: log.rates().map(|r| [r[i].x, r[i].y, r[i].z]),
            altitude_m: log.altitudes().map(|a| a[i]),
            airspeed: log.airspeeds().map(|a| a[i]),
            drift,
        }
    }
}

/// The CSV header for `log`'s samples (its optional columns only where logged).
pub fn csv_header(log: &FlightLog, analysis: &LogAnalysis) -> String {
    let mut columns = vec![
        "t",
        "qw",
        "qx",
        "qy",
        "qz",
        "psi_deg",
        "theta_deg",
        "phi_deg",
        "lambda_n",
        "mu_n",
        "sigma",
        "lambda_z",
        "mu_z",
        "delta",
        "chart",
        "digits_lost",
        "nadir_digits_lost",
        "zenith_digits_lost",
    ]
    .into_iter()
    .map(str::to_string)
    .collect::<Vec<_>>();
    if log.rates().is_some() {
        columns.extend(["p", "q", "r"].map(str::to_string));
    }
    if log.altitudes().is_some() {
        columns.push("altitude_m".to_string());
    }
    if log.airspeeds().is_some() {
        columns.push("airspeed".to_string());
    }
    for d in &analysis.drift {
        columns.push(format!("drift_{}", d.scheme.name().replace('-', "_")));
    }
    columns.join(",")
}

/// Writes every sample as CSV, with the header: numbers in the shortest text that reads back to
/// the same f64 (ryu's, as the JSON has them), empty cells where a chart is singular. `progress` hears the samples
/// written, every 10 000.
pub fn write_csv(
    out: &mut dyn Write,
    log: &FlightLog,
    analysis: &LogAnalysis,
    progress: &mut dyn FnMut(usize),
) -> io::Result<()> {
    writeln!(out, "{}", csv_header(log, analysis))?;
    let mut line = String::with_capacity(512);
    let mut number = ryu::Buffer::new();
    for i in 0..log.len() {
        line.clear();
        let rec = SampleRecord::of(log, analysis, i);
        let mut cells: Vec<Option<f64>> = Vec::with_capacity(32);
        cells.push(Some(rec.t));
        cells.extend(rec.quaternion.map(Some));
        cells.extend(rec.euler_deg.map(Some));
        cells.extend((0..3).map(|k| rec.nadir.map(|n| n[k])));
        cells.extend((0..3).map(|k| rec.zenith.map(|z| z[k])));
        let chart_column = cells.len();
        cells.extend([
            Some(rec.digits_lost),
            rec.nadir_digits_lost,
            rec.zenith_digits_lost,
        ]);
        if let Some(r) = rec.rates {
            cells.extend(r.map(Some));
        }
        if log.altitudes().is_some() {
            cells.push(rec.altitude_m);
        }
        if log.airspeeds().is_some() {
            cells.push(rec.airspeed);
        }
        cells.extend(analysis.drift.iter().map(|d| Some(d.values[i])));
        for (k, cell) in cells.into_iter().enumerate() {
            if k == chart_column {
                line.push_str(rec.chart);
                line.push(',');
            }
            if let Some(v) = cell.filter(|v| v.is_finite()) {
                line.push_str(number.format_finite(v));
            }
            line.push(',');
        }
        line.pop();
        line.push('\n');
        out.write_all(line.as_bytes())?;
        if i % 10_000 == 9_999 {
            progress(i + 1);
        }
    }
    progress(log.len());
    Ok(())
}
