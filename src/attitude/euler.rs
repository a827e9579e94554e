//! Classic Euler angles (ψ heading, θ pitch, φ bank): the chart of normal flight.
//!
//! `R = Rz(ψ)·Ry(θ)·Rx(φ)` maps body (FRD) components to Earth (NED) components, `v_ned = R·v_body`
//! (docs/spec/formulas.md §2). The chart is singular at both verticals θ = ±π/2, where only σ = ψ + φ
//! (nose-down) or δ = ψ − φ (nose-up) is determined.

use std::f64::consts::{FRAC_PI_2, PI};

use nalgebra::{Matrix3, Vector3};

use super::angle::{POLE_TOLERANCE, sin_cos_near, wrap_degrees, wrap_half_turn, wrap_pi};
use super::chart::{Chart, ChartCoordinates, ChartSingular};
use super::nadir::Nadir;
use super::ode::OdeState;
use super::zenith::Zenith;

/// Euler angles in radians. `theta` may be non-canonical (outside [−π/2, π/2]) in a state that
/// is being integrated; [`Euler::canonical`] gives the canonical triple of the same attitude.
///
/// ```
/// use stereoflight::attitude::Euler;
///
/// let e = Euler::from_degrees(15.0, 30.0, 35.0);
/// // R = earth_from_body = Rz(ψ)·Ry(θ)·Rx(φ), and back.
/// let back = Euler::from_matrix(&e.earth_from_body());
/// assert!((back.theta - 30f64.to_radians()).abs() < 1e-15);
/// // The same attitude in nadir coordinates: σ = ψ + φ, Eq. (8).
/// let n = e.to_nadir().unwrap();
/// assert!((n.sigma - 50f64.to_radians()).abs() < 1e-15);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Euler {
    /// Heading ψ: longitude of the nose point A on S.
    pub psi: f64,
    /// Pitch angle θ: latitude of A on S.
    pub theta: f64,
    /// Bank φ: the angle of the wing vector u in its disc at A.
    pub phi: f64,
}

impl Euler {
    /// From ψ, θ, φ in radians (any values: θ need not be canonical).
    pub const fn new(psi: f64, theta: f64, phi: f64) -> Self {
        Self { psi, theta, phi }
    }

    /// From angles in degrees (the edge of the program: CLI, files, URL, JS API, UI). Each is
    /// first reduced exactly to (−180°, 180°] ([`wrap_degrees`]): converting 1e20° to radians
    /// first would lose every digit of its remainder, so 1e20° is −80°, as it must be.
    pub fn from_degrees(psi_deg: f64, theta_deg: f64, phi_deg: f64) -> Self {
        Self::new(
            wrap_degrees(psi_deg).to_radians(),
            wrap_degrees(theta_deg).to_radians(),
            wrap_degrees(phi_deg).to_radians(),
        )
    }

    /// `[ψ, θ, φ]` in degrees.
    pub fn to_degrees(&self) -> [f64; 3] {
        [
            self.psi.to_degrees(),
            self.theta.to_degrees(),
            self.phi.to_degrees(),
        ]
    }

    /// The same attitude with θ ∈ [−π/2, π/2] and ψ, φ ∈ (−π, π].
    ///
    /// A non-canonical θ is folded exactly: (ψ, θ, φ) and (ψ + π, π − θ, φ + π) are one attitude.
    /// At a vertical (within [`POLE_TOLERANCE`]) the split of the rotation about the vertical
    /// between ψ and φ is arbitrary; as docs/spec/formulas.md §4 asks we report φ = 0 and ψ = δ (nose-up)
    /// or ψ = σ (nose-down).
    pub fn canonical(&self) -> Self {
        let [psi, theta, phi] = canonical_in([self.psi, self.theta, self.phi], PI);
        Self::new(psi, theta, phi)
    }

    /// [`Euler::canonical`] done in degrees, so that angles typed in degrees come back as typed
    /// (15° stays 15, not 14.999999999999998 after a trip through radians).
    pub fn canonical_degrees(psi_deg: f64, theta_deg: f64, phi_deg: f64) -> [f64; 3] {
        canonical_in([psi_deg, theta_deg, phi_deg], 180.0)
    }

    /// Rotation matrix `earth_from_body`, Eq. (1).
    pub fn earth_from_body(&self) -> Matrix3<f64> {
        earth_from_body_with(&[self.psi.sin_cos(), self.theta.sin_cos(), self.phi.sin_cos()])
    }

    /// Robust inverse of Eq. (1) (docs/spec/formulas.md §4).
    ///
    /// θ and ψ come from the first column. Away from the vertical (cos θ > ½) φ = atan2(a32, a33);
    /// nearer, φ is taken from the well-conditioned δ (nose-up) or σ (nose-down), so that
    /// `R → Euler → R` reproduces R to ~1e-15 even 1e-17 rad from the vertical. At an exact lock
    /// φ = 0.
    pub fn from_matrix(m: &Matrix3<f64>) -> Self {
        let (a11, a21, a31) = (m[(0, 0)], m[(1, 0)], m[(2, 0)]);
        let horizontal = a11.hypot(a21);
        let theta = (-a31).atan2(horizontal);
        if horizontal <= POLE_TOLERANCE {
            let about_vertical = if theta >= 0.0 {
                zenith_delta_from_matrix(m)
            } else {
                nadir_sigma_from_matrix(m)
            };
            return Self::new(wrap_pi(about_vertical), FRAC_PI_2.copysign(theta), 0.0);
        }
        let psi = a21.atan2(a11);
        let phi = if horizontal > 0.5 {
            m[(2, 1)].atan2(m[(2, 2)])
        } else if theta >= 0.0 {
            psi - zenith_delta_from_matrix(m)
        } else {
            nadir_sigma_from_matrix(m) - psi
        };
        Self::new(wrap_pi(psi), theta, wrap_pi(phi))
    }

    /// Nadir coordinates by Eqs. (8)–(9) directly, not through R, so σ = ψ + φ stays exact beside
    /// the poles. Fails only at nose-up, the nadir chart's pole.
    pub fn to_nadir(&self) -> Result<Nadir, ChartSingular> {
        if self.is_beyond_a_turn() {
            return self.canonical().to_nadir();
        }
        if self.is_at_pole(1.0) {
            return Err(ChartSingular {
                chart: Chart::Nadir,
            });
        }
        let f = (0.5 * self.theta + 0.25 * PI).tan();
        let (s_psi, c_psi) = self.psi.sin_cos();
        Ok(Nadir::new(
            f * c_psi,
            f * s_psi,
            wrap_pi(self.psi + self.phi),
        ))
    }

    /// Zenith coordinates by Eqs. (14)–(15) directly. Fails only at nose-down.
    pub fn to_zenith(&self) -> Result<Zenith, ChartSingular> {
        if self.is_beyond_a_turn() {
            return self.canonical().to_zenith();
        }
        if self.is_at_pole(-1.0) {
            return Err(ChartSingular {
                chart: Chart::Zenith,
            });
        }
        let f = (0.25 * PI - 0.5 * self.theta).tan();
        let (s_psi, c_psi) = self.psi.sin_cos();
        Ok(Zenith::new(
            f * c_psi,
            f * s_psi,
            wrap_pi(self.psi - self.phi),
        ))
    }

    /// Whether an angle is more than a turn out (1e20 rad, say), where θ/2 + π/4 would lose its
    /// π/4 and ψ + φ its digits: such angles go through [`Euler::canonical`], which reduces them
    /// exactly. (False for NaN, which stays NaN.)
    fn is_beyond_a_turn(&self) -> bool {
        [self.psi, self.theta, self.phi]
            .iter()
            .any(|a| a.abs() > std::f64::consts::TAU)
    }

    /// Whether the nose is at the vertical `sign` (+1 up, −1 down) up to rounding of θ, which
    /// grows with |θ| for a non-canonical θ.
    fn is_at_pole(&self, sign: f64) -> bool {
        let (s, c) = self.theta.sin_cos();
        s * sign > 0.0 && c.abs() <= POLE_TOLERANCE * self.theta.abs().max(1.0)
    }
}

/// The folding of [`Euler::canonical`] in units where a half turn is `half_turn` (π or 180).
fn canonical_in([psi, theta, phi]: [f64; 3], half_turn: f64) -> [f64; 3] {
    let quarter = 0.5 * half_turn;
    // Reduced first, so that the half-turn added below is not lost beside a huge ψ or φ.
    let (mut psi, mut theta_c, mut phi) = (
        wrap_half_turn(psi, half_turn),
        wrap_half_turn(theta, half_turn),
        wrap_half_turn(phi, half_turn),
    );
    if theta_c > quarter {
        theta_c = half_turn - theta_c;
        psi += half_turn;
        phi += half_turn;
    } else if theta_c < -quarter {
        theta_c = -half_turn - theta_c;
        psi += half_turn;
        phi += half_turn;
    }
    let to_radians = PI / half_turn;
    if (theta_c * to_radians).cos() <= POLE_TOLERANCE {
        let about_vertical = if theta_c > 0.0 { psi - phi } else { psi + phi };
        return [
            wrap_half_turn(about_vertical, half_turn),
            quarter.copysign(theta_c),
            0.0,
        ];
    }
    [
        wrap_half_turn(psi, half_turn),
        theta_c,
        wrap_half_turn(phi, half_turn),
    ]
}

/// Eq. (1) from the sines and cosines of ψ, θ, φ.
#[inline]
fn earth_from_body_with(
    &[(s_psi, c_psi), (s_theta, c_theta), (s_phi, c_phi)]: &[(f64, f64); 3],
) -> Matrix3<f64> {
    Matrix3::new(
        c_psi * c_theta,
        -s_psi * c_phi + c_psi * s_theta * s_phi,
        s_psi * s_phi + c_psi * s_theta * c_phi,
        s_psi * c_theta,
        c_psi * c_phi + s_psi * s_theta * s_phi,
        -c_psi * s_phi + s_psi * s_theta * c_phi,
        -s_theta,
        c_theta * s_phi,
        c_theta * c_phi,
    )
}

/// Eqs. (3)–(5) with the sines and cosines of θ and φ already computed.
#[inline(always)]
fn euler_rate(
    omega_body: &Vector3<f64>,
    (s_theta, c_theta): (f64, f64),
    (s_phi, c_phi): (f64, f64),
) -> Euler {
    let (p, q, r) = (omega_body.x, omega_body.y, omega_body.z);
    let turn = (q * s_phi + r * c_phi) / c_theta;
    Euler::new(turn, q * c_phi - r * s_phi, p + turn * s_theta)
}

/// δ = ψ − φ from the matrix, to its conditioning at every attitude (docs/spec/formulas.md §4).
/// Nose-up (a31 ≤ 0), atan2(a23 − a12, a22 + a13), whose two arguments have length 1 + sin θ ≥ 1.
/// Nose-down that length shrinks as 1 + sin θ ≈ d²/2 at a distance d from the pole, and the atan2
/// would lose every digit (an error of 2ε/d²); there δ = 2ψ − σ, with ψ = atan2(a21, a11) and σ
/// from its well-conditioned form, whose error 2ε/d is the conditioning of δ itself: a change of ε
/// in the matrix moves ψ, and so δ, by about that much.
pub(crate) fn zenith_delta_from_matrix(m: &Matrix3<f64>) -> f64 {
    if m[(2, 0)] > 0.0 {
        wrap_pi(2.0 * m[(1, 0)].atan2(m[(0, 0)]) - nadir_sigma_well_conditioned(m))
    } else {
        zenith_delta_well_conditioned(m)
    }
}

/// σ = ψ + φ from the matrix, to its conditioning at every attitude: the mirror image of
/// [`zenith_delta_from_matrix`]. Nose-down (a31 ≥ 0), atan2(−(a12 + a23), a22 − a13), of length
/// 1 − sin θ ≥ 1; nose-up, σ = 2ψ − δ.
pub(crate) fn nadir_sigma_from_matrix(m: &Matrix3<f64>) -> f64 {
    if m[(2, 0)] < 0.0 {
        wrap_pi(2.0 * m[(1, 0)].atan2(m[(0, 0)]) - zenith_delta_well_conditioned(m))
    } else {
        nadir_sigma_well_conditioned(m)
    }
}

/// atan2(a23 − a12, a22 + a13): δ where 1 + sin θ is not small.
fn zenith_delta_well_conditioned(m: &Matrix3<f64>) -> f64 {
    (m[(1, 2)] - m[(0, 1)]).atan2(m[(1, 1)] + m[(0, 2)])
}

/// atan2(−(a12 + a23), a22 − a13): σ where 1 − sin θ is not small.
fn nadir_sigma_well_conditioned(m: &Matrix3<f64>) -> f64 {
    (-(m[(0, 1)] + m[(1, 2)])).atan2(m[(1, 1)] - m[(0, 2)])
}

impl OdeState for Euler {
    #[inline(always)]
    fn add_scaled(&self, rate: &Self, h: f64) -> Self {
        Self::new(
            self.psi + h * rate.psi,
            self.theta + h * rate.theta,
            self.phi + h * rate.phi,
        )
    }
}

impl ChartCoordinates for Euler {
    const CHART: Chart = Chart::Euler;

    /// Eqs. (3)–(5): ψ̇ = (q sin φ + r cos φ) sec θ, θ̇ = q cos φ − r sin φ,
    /// φ̇ = p + (q sin φ + r cos φ) tan θ. Singular at cos θ = 0.
    #[inline(always)]
    fn rate(&self, omega_body: &Vector3<f64>) -> Self {
        euler_rate(omega_body, self.theta.sin_cos(), self.phi.sin_cos())
    }

    /// (sin, cos) of θ and φ.
    type RateTrig = [(f64, f64); 2];

    #[inline(always)]
    fn rate_trig(&self) -> Self::RateTrig {
        [self.theta.sin_cos(), self.phi.sin_cos()]
    }

    #[inline(always)]
    fn rate_trig_near(&self, base: &Self, [theta, phi]: &Self::RateTrig) -> Self::RateTrig {
        [
            sin_cos_near(self.theta, base.theta, *theta),
            sin_cos_near(self.phi, base.phi, *phi),
        ]
    }

    #[inline(always)]
    fn rate_with_trig(&self, omega_body: &Vector3<f64>, [theta, phi]: &Self::RateTrig) -> Self {
        euler_rate(omega_body, *theta, *phi)
    }

    /// (sin, cos) of ψ, θ, φ.
    type Trig = [(f64, f64); 3];

    #[inline]
    fn trig(&self) -> Self::Trig {
        [self.psi.sin_cos(), self.theta.sin_cos(), self.phi.sin_cos()]
    }

    #[inline]
    fn trig_near(&self, base: &Self, [psi, theta, phi]: &Self::Trig) -> Self::Trig {
        [
            sin_cos_near(self.psi, base.psi, *psi),
            sin_cos_near(self.theta, base.theta, *theta),
            sin_cos_near(self.phi, base.phi, *phi),
        ]
    }

    #[inline]
    fn rate_and_earth_from_body_with(
        &self,
        omega_body: &Vector3<f64>,
        trig: &Self::Trig,
    ) -> (Self, Matrix3<f64>) {
        (
            euler_rate(omega_body, trig[1], trig[2]),
            earth_from_body_with(trig),
        )
    }

    fn earth_from_body(&self) -> Matrix3<f64> {
        Euler::earth_from_body(self)
    }

    /// Third row of Eq. (1): (−sin θ, cos θ sin φ, cos θ cos φ).
    #[inline]
    fn down_in_body(&self) -> Vector3<f64> {
        let (s_theta, c_theta) = self.theta.sin_cos();
        let (s_phi, c_phi) = self.phi.sin_cos();
        Vector3::new(-s_theta, c_theta * s_phi, c_theta * c_phi)
    }

    /// θ = asin(sin θ), canonical even for a non-canonical state.
    fn theta(&self) -> f64 {
        self.theta.sin().asin()
    }

    #[inline]
    fn wrapped(&self) -> Self {
        Self::new(wrap_pi(self.psi), self.theta, wrap_pi(self.phi))
    }
}
