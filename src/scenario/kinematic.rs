//! Kinematic scenario files: an initial attitude and segments of constant body rates.
//!
//! A *kinematic* scenario (for `stereoflight integrate`) is an initial attitude and a list of
//! segments of constant body rates:
//!
//! ```json
//! {"initial": {"euler_deg": [0, 0, 0.1]}, "dt": 0.01,
//!  "segments": [{"duration": 12.566370614359172, "body_rates": [0, 0.5, 0]}]}
//! ```
//!
//! `initial` holds exactly one of `euler_deg` [ψ, θ, φ], `matrix` (3 rows of 3, earth_from_body)
//! or `quaternion` [w, x, y, z]; each segment holds `duration` (s) and exactly one of
//! `body_rates` (rad/s) or `body_rates_deg_s` (°/s). A segment of duration T takes
//! n = max(1, round(T/dt)) equal steps. `scheme`, `threshold_deg` and `hysteresis_deg` may be
//! given too; command-line flags override them.

use nalgebra::{Matrix3, Vector3};
use serde::Deserialize;

use crate::attitude::{Attitude, Euler, Quaternion, Scheme};

/// A scenario file that could not be used, with where and why.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ScenarioError {
    #[error("line {line}, column {column}: {message}")]
    Syntax {
        line: usize,
        column: usize,
        message: String,
    },
    #[error("{0}")]
    Invalid(String),
}

/// A rotation matrix that is not one (not orthonormal, or a reflection), or a quaternion that is
/// not of unit length.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{0}")]
pub struct NotARotation(pub String);

/// How far a matrix may be from orthonormal and still be taken as a rotation: six decimals, the
/// precision people type.
pub const ROTATION_TOLERANCE: f64 = 1e-6;

/// Checks that `m` is a proper rotation (orthonormal within [`ROTATION_TOLERANCE`], det = +1).
pub fn check_rotation(m: &Matrix3<f64>) -> Result<(), NotARotation> {
    if m.iter().any(|v| !v.is_finite()) {
        return Err(NotARotation(format!(
            "matrix has a non-finite entry: {:?}",
            m.transpose().as_slice()
        )));
    }
    let deviation = (m.transpose() * m - Matrix3::identity()).abs().max();
    if deviation > ROTATION_TOLERANCE {
        return Err(NotARotation(format!(
            "matrix is not orthonormal (max |RᵀR − I| = {deviation:.3e}, allowed {ROTATION_TOLERANCE:e})"
        )));
    }
    if m.determinant() < 0.0 {
        return Err(NotARotation(
            "matrix has determinant −1: it is a reflection, not a rotation".into(),
        ));
    }
    Ok(())
}

/// A quaternion from four values, normalised; its norm must be 1 within 1e-3.
pub fn unit_quaternion(values: [f64; 4]) -> Result<Quaternion, NotARotation> {
    let [w, x, y, z] = values;
    let q = Quaternion::new(w, x, y, z);
    let norm = q.norm();
    if !norm.is_finite() || (norm - 1.0).abs() > 1e-3 {
        return Err(NotARotation(format!(
            "quaternion {values:?} has norm {norm}; a unit quaternion (norm 1) is expected"
        )));
    }
    Ok(q.normalized())
}

/// One segment of constant body rates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RateSegment {
    /// s
    pub duration: f64,
    /// (p, q, r), rad/s
    pub omega_body: Vector3<f64>,
}

/// A validated kinematic scenario.
#[derive(Debug, Clone, PartialEq)]
pub struct KinematicScenario {
    pub initial: Attitude,
    /// Default step, s (a command-line `--dt` overrides it).
    pub dt: f64,
    pub segments: Vec<RateSegment>,
    pub scheme: Option<Scheme>,
    pub threshold_deg: Option<f64>,
    pub hysteresis_deg: Option<f64>,
}

/// The most steps one run may take (10⁹ steps is minutes of work): a guard against a `dt` typo.
pub const MAX_STEPS: u64 = 1_000_000_000;

impl KinematicScenario {
    /// Parses and validates JSON text.
    pub fn from_json(text: &str) -> Result<Self, ScenarioError> {
        // A byte-order mark (as some Windows editors write) is not part of the text.
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let file: KinematicFile =
            serde_json::from_str(text).map_err(|e| ScenarioError::Syntax {
                line: e.line(),
                column: e.column(),
                message: strip_position(&e.to_string()),
            })?;
        file.validate()
    }

    /// Steps a segment of `duration` takes at step `dt`: n = max(1, round(T/dt)).
    pub fn steps_in(duration: f64, dt: f64) -> u64 {
        ((duration / dt).round() as u64).max(1)
    }

    /// Total steps at step `dt`, if it is at most `limit`; otherwise the (0-based) index of the
    /// segment that takes the count past it. Summed with checked arithmetic: two segments of
    /// saturated counts (a 1e20 s segment) once wrapped the total below the limit, and the run
    /// never ended.
    pub fn total_steps(&self, dt: f64, limit: u64) -> Result<u64, usize> {
        let mut total: u64 = 0;
        for (i, s) in self.segments.iter().enumerate() {
            total = total
                .checked_add(Self::steps_in(s.duration, dt))
                .filter(|&t| t <= limit)
                .ok_or(i)?;
        }
        Ok(total)
    }

    /// Total duration, s.
    pub fn duration(&self) -> f64 {
        self.segments.iter().map(|s| s.duration).sum()
    }
}

/// serde_json appends " at line L column C"; we report the position in our own words.
pub(crate) fn strip_position(message: &str) -> String {
    match message.rfind(" at line ") {
        Some(i) => message[..i].to_string(),
        None => message.to_string(),
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct KinematicFile {
    #[serde(default)]
    #[allow(dead_code)]
    description: Option<String>,
    initial: InitialFile,
    dt: f64,
    segments: Vec<SegmentFile>,
    #[serde(default)]
    scheme: Option<String>,
    #[serde(default)]
    threshold_deg: Option<f64>,
    #[serde(default)]
    hysteresis_deg: Option<f64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct InitialFile {
    euler_deg: Option<[f64; 3]>,
    matrix: Option<[[f64; 3]; 3]>,
    quaternion: Option<[f64; 4]>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct SegmentFile {
    duration: f64,
    body_rates: Option<[f64; 3]>,
    body_rates_deg_s: Option<[f64; 3]>,
}

fn invalid(message: String) -> ScenarioError {
    ScenarioError::Invalid(message)
}

fn finite<const N: usize>(what: &str, values: &[f64; N]) -> Result<(), ScenarioError> {
    if values.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(invalid(format!(
            "{what} = {values:?} has a non-finite value"
        )))
    }
}

impl KinematicFile {
    fn validate(self) -> Result<KinematicScenario, ScenarioError> {
        let initial = self.initial.validate()?;
        if !(self.dt.is_finite() && self.dt > 0.0) {
            return Err(invalid(format!(
                "dt = {} must be a positive number of seconds",
                crate::number_text::Shown(self.dt)
            )));
        }
        if self.segments.is_empty() {
            return Err(invalid(
                "segments is empty: give at least one {\"duration\": s, \"body_rates\": [p, q, r]}"
                    .into(),
            ));
        }
        let segments = self
            .segments
            .iter()
            .enumerate()
            .map(|(i, s)| s.validate(i))
            .collect::<Result<Vec<_>, _>>()?;
        let scheme = self
            .scheme
            .map(|s| s.parse::<Scheme>().map_err(|e| invalid(e.to_string())))
            .transpose()?;
        let scenario = KinematicScenario {
            initial,
            dt: self.dt,
            segments,
            scheme,
            threshold_deg: self.threshold_deg,
            hysteresis_deg: self.hysteresis_deg,
        };
        Ok(scenario)
    }
}

impl InitialFile {
    fn validate(self) -> Result<Attitude, ScenarioError> {
        match (self.euler_deg, self.matrix, self.quaternion) {
            (Some(e), None, None) => {
                finite("initial.euler_deg", &e)?;
                Ok(Attitude::Euler(Euler::from_degrees(e[0], e[1], e[2])))
            }
            (None, Some(rows), None) => {
                let m = Matrix3::from_fn(|i, j| rows[i][j]);
                check_rotation(&m).map_err(|e| invalid(format!("initial.matrix: {e}")))?;
                Ok(Attitude::Quaternion(Quaternion::from_matrix(&m)))
            }
            (None, None, Some(q)) => unit_quaternion(q)
                .map(Attitude::Quaternion)
                .map_err(|e| invalid(format!("initial.quaternion: {e}"))),
            _ => Err(invalid(
                "initial must hold exactly one of euler_deg, matrix, quaternion".into(),
            )),
        }
    }
}

impl SegmentFile {
    fn validate(&self, index: usize) -> Result<RateSegment, ScenarioError> {
        if !(self.duration.is_finite() && self.duration >= 0.0) {
            return Err(invalid(format!(
                "segments[{index}].duration = {} must be a non-negative number of seconds",
                crate::number_text::Shown(self.duration)
            )));
        }
        let omega = match (self.body_rates, self.body_rates_deg_s) {
            (Some(r), None) => {
                finite(&format!("segments[{index}].body_rates"), &r)?;
                Vector3::from(r)
            }
            (None, Some(r)) => {
                finite(&format!("segments[{index}].body_rates_deg_s"), &r)?;
                Vector3::from(r).map(f64::to_radians)
            }
            _ => {
                return Err(invalid(format!(
                    "segments[{index}] must hold exactly one of body_rates (rad/s), body_rates_deg_s (°/s)"
                )));
            }
        };
        Ok(RateSegment {
            duration: self.duration,
            omega_body: omega,
        })
    }
}

/// The integration left the finite numbers: what plain Euler angles do at the vertical.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error(
    "the {chart} state became non-finite at t = {t:.6} s after {steps} steps (last finite θ = {theta_deg:.6}°): \
     Eqs. (3)–(5) divide by cos θ, so plain Euler angles cannot pass the vertical; use --scheme three-regime"
)]
pub struct IntegrationBlewUp {
    pub chart: crate::attitude::Chart,
    pub t: f64,
    pub steps: u64,
    pub theta_deg: f64,
}

impl KinematicScenario {
    /// Integrates the whole scenario at step `dt` (each segment in n = max(1, round(T/dt)) equal
    /// steps) with the given scheme.
    pub fn integrate(
        &self,
        scheme: Scheme,
        config: crate::attitude::SwitchingConfig,
        dt: f64,
    ) -> Result<crate::attitude::AttitudeIntegrator, IntegrationBlewUp> {
        let mut integrator =
            crate::attitude::AttitudeIntegrator::new(&self.initial, scheme, config);
        let mut last_finite_theta = integrator.attitude().theta();
        for segment in &self.segments {
            let n = Self::steps_in(segment.duration, dt);
            let h = segment.duration / n as f64;
            for _ in 0..n {
                integrator.step(&segment.omega_body, h);
            }
            let attitude = integrator.attitude();
            if !attitude.is_finite() {
                return Err(IntegrationBlewUp {
                    chart: attitude.chart(),
                    t: integrator.t(),
                    steps: integrator.steps(),
                    theta_deg: last_finite_theta.to_degrees(),
                });
            }
            last_finite_theta = attitude.theta();
        }
        Ok(integrator)
    }
}

impl KinematicScenario {
    /// The exact final attitude, `R0 · Π exp(T_i [ω_i]×)` (Rodrigues' formula per segment): the
    /// reference every scheme is measured against.
    pub fn exact_final_matrix(&self) -> Matrix3<f64> {
        self.segments
            .iter()
            .fold(self.initial.earth_from_body(), |r, s| {
                r * crate::attitude::exact::body_rotation(&s.omega_body, s.duration)
            })
    }
}
