//! One attitude type over the four representations that can be integrated, and the
//! conversions among them.
//!
//! Conversions take the most exact path there is: Euler → nadir/zenith by Eqs. (8) and (14)
//! directly, nadir ↔ zenith by inversion in the unit circle, quaternion ↔ nadir/zenith by the
//! complex half-angle formulas, and everything else through the rotation matrix R with the robust
//! inverse maps of docs/spec/formulas.md §4.

use nalgebra::{Matrix3, Vector3};

use crate::named_enum::named_enum;

use super::euler::Euler;
use super::nadir::Nadir;
use super::ode::OdeState;
use super::quaternion::Quaternion;
use super::zenith::Zenith;

/// The name of a chart (or of the quaternion), as shown to users and written in files.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Chart {
    /// Euler angles ψ, θ, φ: singular at both verticals.
    Euler,
    /// Nadir coordinates λ_n, μ_n, σ: singular nose-up.
    Nadir,
    /// Zenith coordinates λ_z, μ_z, δ: singular nose-down.
    Zenith,
    /// The unit quaternion: no singularity (the reference).
    Quaternion,
}

impl Chart {
    /// The attitude this chart cannot represent, in words.
    pub const fn pole(self) -> &'static str {
        match self {
            Chart::Euler => "the verticals θ = ±90°",
            Chart::Nadir => "nose-up (θ = +90°)",
            Chart::Zenith => "nose-down (θ = −90°)",
            Chart::Quaternion => "no attitude",
        }
    }
}

named_enum!(Chart, "chart", {
    Euler => "euler",
    Nadir => "nadir",
    Zenith => "zenith",
    Quaternion => "quaternion",
});

/// A chart was asked for the one attitude it cannot represent: its own pole.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
#[error("the {chart} chart is singular at {}: it has no coordinates for this attitude", .chart.pole())]
pub struct ChartSingular {
    /// The chart that was asked.
    pub chart: Chart,
}

/// What every integrable representation provides to the integrators and to the dynamics.
pub trait ChartCoordinates: OdeState {
    /// Which chart this is.
    const CHART: Chart;

    /// The kinematic right-hand side: the rate of each coordinate for body rates
    /// `omega_body = (p, q, r)` in rad/s.
    fn rate(&self, omega_body: &Vector3<f64>) -> Self;

    /// R, mapping body components to Earth (NED) components.
    fn earth_from_body(&self) -> Matrix3<f64>;

    /// The sines and cosines of the chart's angles (ψ, θ, φ; σ; δ; none for the quaternion).
    type Trig: Copy;

    /// The sines and cosines of the state's angles.
    fn trig(&self) -> Self::Trig;

    /// [`ChartCoordinates::trig`] of a state near `base` (an RK4 stage of the step that starts
    /// at `base`), from `base`'s by angle addition ([`sin_cos_near`](super::angle::sin_cos_near)).
    fn trig_near(&self, base: &Self, base_trig: &Self::Trig) -> Self::Trig;

    /// The sines and cosines the kinematic rate alone needs: fewer than [`ChartCoordinates::Trig`]
    /// for the Euler chart (θ and φ, not ψ).
    type RateTrig: Copy;

    /// The state's [`ChartCoordinates::RateTrig`].
    fn rate_trig(&self) -> Self::RateTrig;

    /// [`ChartCoordinates::rate_trig`] of a stage near `base`, by angle addition.
    fn rate_trig_near(&self, base: &Self, base_trig: &Self::RateTrig) -> Self::RateTrig;

    /// The kinematic rate from the given trigonometry: [`ChartCoordinates::rate`] without the
    /// sines and cosines, which the attitude-only RK4 step computes once a step and carries
    /// to its stages by angle addition.
    fn rate_with_trig(&self, omega_body: &Vector3<f64>, trig: &Self::RateTrig) -> Self;

    /// The kinematic rate and R together, from the chart's trigonometry: what one stage of the
    /// 6-DOF step asks of the chart.
    fn rate_and_earth_from_body_with(
        &self,
        omega_body: &Vector3<f64>,
        trig: &Self::Trig,
    ) -> (Self, Matrix3<f64>);

    /// [`ChartCoordinates::rate_and_earth_from_body_with`] with the trigonometry computed here.
    #[inline]
    fn rate_and_earth_from_body(&self, omega_body: &Vector3<f64>) -> (Self, Matrix3<f64>) {
        self.rate_and_earth_from_body_with(omega_body, &self.trig())
    }

    /// The Earth's down axis in body components, (a31, a32, a33): gravity in body axes is
    /// `g · down_in_body()` (docs/spec/formulas.md §2). Each chart computes it from its own a3j formulas.
    fn down_in_body(&self) -> Vector3<f64>;

    /// Canonical pitch angle θ ∈ [−π/2, π/2] of the state.
    fn theta(&self) -> f64;

    /// The state with its angles wrapped to (−π, π] (quaternion: renormalised). Called after
    /// each step, never inside one.
    fn wrapped(&self) -> Self;
}

/// An attitude held in one of the four representations.
///
/// ```
/// use stereoflight::attitude::{Attitude, Chart, Euler};
///
/// let a = Attitude::Euler(Euler::from_degrees(0.0, 75.0, 0.0));
/// assert_eq!(a.chart(), Chart::Euler);
/// // The same attitude in the zenith chart, and as a quaternion (scalar first).
/// let z = a.in_chart(Chart::Zenith).unwrap();
/// assert_eq!(z.chart(), Chart::Zenith);
/// assert!((z.theta() - 75f64.to_radians()).abs() < 1e-14);
/// let q = a.to_quaternion();
/// assert!((q.norm() - 1.0).abs() < 1e-15);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Attitude {
    /// In Euler angles.
    Euler(Euler),
    /// In nadir coordinates.
    Nadir(Nadir),
    /// In zenith coordinates.
    Zenith(Zenith),
    /// As a unit quaternion.
    Quaternion(Quaternion),
}

impl Attitude {
    /// The representation it is held in.
    pub fn chart(&self) -> Chart {
        match self {
            Attitude::Euler(_) => Chart::Euler,
            Attitude::Nadir(_) => Chart::Nadir,
            Attitude::Zenith(_) => Chart::Zenith,
            Attitude::Quaternion(_) => Chart::Quaternion,
        }
    }

    /// R = earth_from_body, Eq. (1) or the chart's own a_ij.
    pub fn earth_from_body(&self) -> Matrix3<f64> {
        match self {
            Attitude::Euler(e) => e.earth_from_body(),
            Attitude::Nadir(n) => n.earth_from_body(),
            Attitude::Zenith(z) => z.earth_from_body(),
            Attitude::Quaternion(q) => q.earth_from_body(),
        }
    }

    /// The Earth's down axis in body components (a31, a32, a33), from the chart's own formulas.
    pub fn down_in_body(&self) -> Vector3<f64> {
        match self {
            Attitude::Euler(e) => e.down_in_body(),
            Attitude::Nadir(n) => n.down_in_body(),
            Attitude::Zenith(z) => z.down_in_body(),
            Attitude::Quaternion(q) => q.down_in_body(),
        }
    }

    /// Canonical θ in radians.
    pub fn theta(&self) -> f64 {
        match self {
            Attitude::Euler(e) => e.theta(),
            Attitude::Nadir(n) => n.theta(),
            Attitude::Zenith(z) => z.theta(),
            Attitude::Quaternion(q) => q.theta(),
        }
    }

    /// Canonical Euler angles (docs/spec/formulas.md §4), always defined.
    pub fn to_euler(&self) -> Euler {
        match self {
            Attitude::Euler(e) => e.canonical(),
            Attitude::Nadir(n) => n.to_euler(),
            Attitude::Zenith(z) => z.to_euler(),
            Attitude::Quaternion(q) => q.to_euler(),
        }
    }

    /// In nadir coordinates, by the most exact path from this representation; fails only nose-up.
    pub fn to_nadir(&self) -> Result<Nadir, ChartSingular> {
        match self {
            Attitude::Euler(e) => e.to_nadir(),
            Attitude::Nadir(n) => Ok(*n),
            Attitude::Zenith(z) => z.to_nadir(),
            Attitude::Quaternion(q) => q.to_nadir(),
        }
    }

    /// In zenith coordinates, by the most exact path; fails only nose-down.
    pub fn to_zenith(&self) -> Result<Zenith, ChartSingular> {
        match self {
            Attitude::Euler(e) => e.to_zenith(),
            Attitude::Nadir(n) => n.to_zenith(),
            Attitude::Zenith(z) => Ok(*z),
            Attitude::Quaternion(q) => q.to_zenith(),
        }
    }

    /// Unit quaternion with the canonical sign.
    pub fn to_quaternion(&self) -> Quaternion {
        let q = match self {
            Attitude::Euler(e) => Quaternion::from_euler(e),
            Attitude::Nadir(n) => Quaternion::from_nadir(n),
            Attitude::Zenith(z) => Quaternion::from_zenith(z),
            Attitude::Quaternion(q) => *q,
        };
        q.normalized().canonical_sign()
    }

    /// The same attitude in another chart.
    pub fn in_chart(&self, chart: Chart) -> Result<Attitude, ChartSingular> {
        Ok(match chart {
            Chart::Euler => Attitude::Euler(self.to_euler()),
            Chart::Nadir => Attitude::Nadir(self.to_nadir()?),
            Chart::Zenith => Attitude::Zenith(self.to_zenith()?),
            Chart::Quaternion => Attitude::Quaternion(self.to_quaternion()),
        })
    }

    /// The chart's coordinates as a list: [ψ, θ, φ], [λ_n, μ_n, σ], [λ_z, μ_z, δ] or [w, x, y, z].
    pub fn coordinates(&self) -> Vec<f64> {
        match self {
            Attitude::Euler(e) => vec![e.psi, e.theta, e.phi],
            Attitude::Nadir(n) => vec![n.lambda, n.mu, n.sigma],
            Attitude::Zenith(z) => vec![z.lambda, z.mu, z.delta],
            Attitude::Quaternion(q) => vec![q.w, q.x, q.y, q.z],
        }
    }

    /// Whether every coordinate is a finite number (plain Euler angles can leave them); no
    /// allocation, so the simulation can ask every step.
    pub fn is_finite(&self) -> bool {
        match self {
            Attitude::Euler(e) => e.psi.is_finite() && e.theta.is_finite() && e.phi.is_finite(),
            Attitude::Nadir(n) => n.lambda.is_finite() && n.mu.is_finite() && n.sigma.is_finite(),
            Attitude::Zenith(z) => z.lambda.is_finite() && z.mu.is_finite() && z.delta.is_finite(),
            Attitude::Quaternion(q) => {
                q.w.is_finite() && q.x.is_finite() && q.y.is_finite() && q.z.is_finite()
            }
        }
    }

    /// Every representation of this attitude at once, each by its most exact path.
    pub fn representations(&self) -> Representations {
        Representations {
            euler: self.to_euler(),
            nadir: self.to_nadir().ok(),
            zenith: self.to_zenith().ok(),
            quaternion: self.to_quaternion(),
            matrix: self.earth_from_body(),
        }
    }
}

/// One attitude in every representation (`None` where a chart is singular).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Representations {
    /// Canonical Euler angles (φ = 0 at an exact vertical).
    pub euler: Euler,
    /// Nadir coordinates; `None` nose-up.
    pub nadir: Option<Nadir>,
    /// Zenith coordinates; `None` nose-down.
    pub zenith: Option<Zenith>,
    /// The quaternion.
    pub quaternion: Quaternion,
    /// R = earth_from_body.
    pub matrix: Matrix3<f64>,
}

impl Representations {
    /// From a rotation matrix, with the robust inverse maps of docs/spec/formulas.md §4.
    pub fn from_matrix(matrix: &Matrix3<f64>) -> Self {
        Self {
            euler: Euler::from_matrix(matrix),
            nadir: Nadir::from_matrix(matrix).ok(),
            zenith: Zenith::from_matrix(matrix).ok(),
            quaternion: Quaternion::from_matrix(matrix).canonical_sign(),
            matrix: *matrix,
        }
    }
}
