//! Zenith coordinates (λ_z, μ_z, δ): the chart of nose-up flight.
//!
//! The mirror of the nadir chart: A is projected from the nadir N onto the plane p_z tangent at
//! the zenith Z, giving A_z = (λ_z, μ_z) in (north, east) axes with |A_z| = f_z = tan(π/4 − θ/2);
//! u_z points at δ + 90°, δ = ψ − φ (Eqs. (14)–(15)). Singular only at nose-down.

use std::f64::consts::FRAC_PI_2;

use nalgebra::{Matrix3, Vector3};

use super::angle::{POLE_TOLERANCE, sin_cos_near, wrap_pi};
use super::chart::{Chart, ChartCoordinates, ChartSingular};
use super::euler::{Euler, zenith_delta_from_matrix};
use super::nadir::Nadir;
use super::ode::OdeState;

/// Zenith coordinates (λ_z, μ_z, δ), Eq. (14).
///
/// Nose straight up A_z is the centre of p_z and δ = ψ − φ holds exactly:
///
/// ```
/// use stereoflight::attitude::{Euler, Zenith};
///
/// let up = Euler::from_degrees(40.0, 90.0, 10.0).earth_from_body();
/// let z = Zenith::from_matrix(&up).unwrap();
/// assert!(z.lambda.hypot(z.mu) < 1e-15);
/// assert!((z.delta - 30f64.to_radians()).abs() < 1e-15);
/// // And back to Euler angles on the horizon, through the most exact path.
/// let level = Zenith::from_matrix(&Euler::from_degrees(40.0, 0.0, 10.0).earth_from_body());
/// assert!((level.unwrap().to_euler().psi - 40f64.to_radians()).abs() < 1e-14);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Zenith {
    /// North component of A_z on p_z.
    pub lambda: f64,
    /// East component of A_z on p_z.
    pub mu: f64,
    /// δ = ψ − φ, radians.
    pub delta: f64,
}

impl Zenith {
    /// From λ_z, μ_z and δ (radians).
    pub const fn new(lambda: f64, mu: f64, delta: f64) -> Self {
        Self { lambda, mu, delta }
    }

    /// f_z² = λ_z² + μ_z² = tan²(π/4 − θ/2) = 1/f_n².
    #[inline]
    pub fn f_squared(&self) -> f64 {
        self.lambda * self.lambda + self.mu * self.mu
    }

    /// D_z = 1 + λ_z² + μ_z² = 2 / (1 + sin θ).
    #[inline]
    pub fn d(&self) -> f64 {
        1.0 + self.f_squared()
    }

    /// The a_ij of Eq. (1) computed from the zenith coordinates (the nine formulas after Eq. (16)).
    pub fn earth_from_body(&self) -> Matrix3<f64> {
        self.earth_from_body_with(self.delta.sin_cos())
    }

    /// The a_ij with (sin δ, cos δ) already computed.
    #[inline]
    fn earth_from_body_with(&self, (s, c): (f64, f64)) -> Matrix3<f64> {
        let (l, m) = (self.lambda, self.mu);
        let d = self.d();
        let ll = 2.0 * l * l / d;
        let mm = 2.0 * m * m / d;
        let lm = 2.0 * l * m / d;
        Matrix3::new(
            2.0 * l / d,
            (-1.0 + ll) * s - lm * c,
            (1.0 - ll) * c - lm * s,
            2.0 * m / d,
            (1.0 - mm) * c + lm * s,
            (1.0 - mm) * s - lm * c,
            (-1.0 + self.f_squared()) / d,
            2.0 * (-l * s + m * c) / d,
            2.0 * (l * c + m * s) / d,
        )
    }

    /// Eqs. (18)–(19) with (sin δ, cos δ) already computed.
    #[inline(always)]
    fn rate_with(&self, omega_body: &Vector3<f64>, (s, c): (f64, f64)) -> Self {
        let (p, q, r) = (omega_body.x, omega_body.y, omega_body.z);
        let half_d = 0.5 * self.d();
        let eta = -self.lambda * s + self.mu * c;
        let zeta = self.lambda * c + self.mu * s;
        Self::new(
            -half_d * (q * c + r * s),
            -half_d * (q * s - r * c),
            -p + q * eta + r * zeta,
        )
    }

    /// Inverse of the a_ij (docs/spec/formulas.md §4): λ_z = a11/(1 − a31), μ_z = a21/(1 − a31),
    /// δ exact to its conditioning (see `zenith_delta_from_matrix`); for a31 > 0, 1 − a31 = (a11² + a21²)/(1 + a31).
    /// Fails only at nose-down.
    pub fn from_matrix(m: &Matrix3<f64>) -> Result<Self, ChartSingular> {
        let (a11, a21, a31) = (m[(0, 0)], m[(1, 0)], m[(2, 0)]);
        let horizontal_sq = a11 * a11 + a21 * a21;
        if a31 > 0.0 && horizontal_sq <= POLE_TOLERANCE * POLE_TOLERANCE {
            return Err(ChartSingular {
                chart: Chart::Zenith,
            });
        }
        let one_minus_a31 = if a31 > 0.0 {
            horizontal_sq / (1.0 + a31)
        } else {
            1.0 - a31
        };
        Ok(Self::new(
            a11 / one_minus_a31,
            a21 / one_minus_a31,
            zenith_delta_from_matrix(m),
        ))
    }

    /// ψ = atan2(μ, λ), θ = π/2 − 2 atan √(λ² + μ²), φ = ψ − δ (docs/spec/formulas.md §4); at the zenith
    /// itself θ = π/2, ψ = δ, φ = 0.
    pub fn to_euler(&self) -> Euler {
        let f = self.f_squared().sqrt();
        if f == 0.0 {
            return Euler::new(wrap_pi(self.delta), FRAC_PI_2, 0.0);
        }
        let psi = self.mu.atan2(self.lambda);
        Euler::new(psi, FRAC_PI_2 - 2.0 * f.atan(), wrap_pi(psi - self.delta))
    }

    /// Inversion in the unit circle: (λ_n, μ_n) = (λ_z, μ_z)/(λ_z² + μ_z²),
    /// σ = 2 atan2(μ_z, λ_z) − δ. Fails only at nose-up (A_z at the origin).
    pub fn to_nadir(&self) -> Result<Nadir, ChartSingular> {
        let f_sq = self.f_squared();
        if f_sq <= 0.25 * POLE_TOLERANCE * POLE_TOLERANCE {
            return Err(ChartSingular {
                chart: Chart::Nadir,
            });
        }
        if !f_sq.is_finite() {
            // |A| past 1e154: λ² overflows, but A/|A|² does not when scaled first.
            let f = self.lambda.hypot(self.mu);
            return Ok(Nadir::new(
                self.lambda / f / f,
                self.mu / f / f,
                wrap_pi(2.0 * self.mu.atan2(self.lambda) - self.delta),
            ));
        }
        Ok(Nadir::new(
            self.lambda / f_sq,
            self.mu / f_sq,
            wrap_pi(2.0 * self.mu.atan2(self.lambda) - self.delta),
        ))
    }
}

impl OdeState for Zenith {
    #[inline(always)]
    fn add_scaled(&self, rate: &Self, h: f64) -> Self {
        Self::new(
            self.lambda + h * rate.lambda,
            self.mu + h * rate.mu,
            self.delta + h * rate.delta,
        )
    }
}

impl ChartCoordinates for Zenith {
    const CHART: Chart = Chart::Zenith;

    /// Eqs. (18)–(19) (with the dot on δ̇ that the OCR lost, docs/spec/formulas.md §1):
    /// λ̇_z = −D_z (q cos δ + r sin δ)/2, μ̇_z = −D_z (q sin δ − r cos δ)/2,
    /// δ̇ = −p + q(−λ_z sin δ + μ_z cos δ) + r(λ_z cos δ + μ_z sin δ).
    /// In a vertical roll (q = r = 0) only δ̇ = −p is left, which RK4 integrates exactly.
    #[inline(always)]
    fn rate(&self, omega_body: &Vector3<f64>) -> Self {
        self.rate_with(omega_body, self.delta.sin_cos())
    }

    /// (sin, cos) of δ, as for [`ChartCoordinates::Trig`].
    type RateTrig = (f64, f64);

    #[inline(always)]
    fn rate_trig(&self) -> Self::RateTrig {
        self.delta.sin_cos()
    }

    #[inline(always)]
    fn rate_trig_near(&self, base: &Self, base_trig: &Self::RateTrig) -> Self::RateTrig {
        sin_cos_near(self.delta, base.delta, *base_trig)
    }

    #[inline(always)]
    fn rate_with_trig(&self, omega_body: &Vector3<f64>, trig: &Self::RateTrig) -> Self {
        self.rate_with(omega_body, *trig)
    }

    /// (sin, cos) of δ.
    type Trig = (f64, f64);

    #[inline]
    fn trig(&self) -> Self::Trig {
        self.delta.sin_cos()
    }

    #[inline]
    fn trig_near(&self, base: &Self, base_trig: &Self::Trig) -> Self::Trig {
        sin_cos_near(self.delta, base.delta, *base_trig)
    }

    #[inline]
    fn rate_and_earth_from_body_with(
        &self,
        omega_body: &Vector3<f64>,
        trig: &Self::Trig,
    ) -> (Self, Matrix3<f64>) {
        (
            self.rate_with(omega_body, *trig),
            self.earth_from_body_with(*trig),
        )
    }

    fn earth_from_body(&self) -> Matrix3<f64> {
        Zenith::earth_from_body(self)
    }

    /// (a31, a32, a33) from the zenith formulas.
    #[inline]
    fn down_in_body(&self) -> Vector3<f64> {
        let (s, c) = self.delta.sin_cos();
        let (l, m) = (self.lambda, self.mu);
        let f_sq = l * l + m * m;
        let d = 1.0 + f_sq;
        Vector3::new(
            (-1.0 + f_sq) / d,
            2.0 * (-l * s + m * c) / d,
            2.0 * (l * c + m * s) / d,
        )
    }

    /// θ = π/2 − 2 atan f_z (docs/spec/formulas.md §5).
    fn theta(&self) -> f64 {
        FRAC_PI_2 - 2.0 * self.f_squared().sqrt().atan()
    }

    #[inline]
    fn wrapped(&self) -> Self {
        Self::new(self.lambda, self.mu, wrap_pi(self.delta))
    }
}
