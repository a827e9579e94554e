//! Nadir coordinates (λ_n, μ_n, σ): the chart of nose-down flight.
//!
//! The nose point A on the unit-diameter sphere S is projected stereographically from the zenith
//! Z onto the plane p_n tangent at the nadir N, giving A_n = (λ_n, μ_n) in (north, east) axes;
//! the projected wing vector u_n points at σ + 90° from north, σ = ψ + φ (Eqs. (8)–(9)). The chart
//! covers every attitude except nose-up, where A_n runs off to infinity.

use std::f64::consts::FRAC_PI_2;

use nalgebra::{Matrix3, Vector3};

use super::angle::{POLE_TOLERANCE, sin_cos_near, wrap_pi};
use super::chart::{Chart, ChartCoordinates, ChartSingular};
use super::euler::{Euler, nadir_sigma_from_matrix};
use super::ode::OdeState;
use super::zenith::Zenith;

/// Nadir coordinates (λ_n, μ_n, σ), Eq. (8).
///
/// Nose straight down A_n is the centre of p_n and σ = ψ + φ holds exactly, where Euler
/// angles are singular:
///
/// ```
/// use stereoflight::attitude::{Euler, Nadir};
///
/// let down = Euler::from_degrees(10.0, -90.0, 20.0).earth_from_body();
/// let n = Nadir::from_matrix(&down).unwrap();
/// assert!(n.lambda.hypot(n.mu) < 1e-15);
/// assert!((n.sigma - 30f64.to_radians()).abs() < 1e-15);
/// // Nose-up is the nadir chart's own pole.
/// let up = Euler::from_degrees(0.0, 90.0, 0.0).earth_from_body();
/// assert!(Nadir::from_matrix(&up).is_err());
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Nadir {
    /// North component of A_n on p_n.
    pub lambda: f64,
    /// East component of A_n on p_n.
    pub mu: f64,
    /// σ = ψ + φ, radians: rotation of u_n from its reference direction (east).
    pub sigma: f64,
}

impl Nadir {
    /// From λ_n, μ_n and σ (radians).
    pub const fn new(lambda: f64, mu: f64, sigma: f64) -> Self {
        Self { lambda, mu, sigma }
    }

    /// f_n² = λ_n² + μ_n² = tan²(θ/2 + π/4): grows without bound as the nose comes up.
    #[inline]
    pub fn f_squared(&self) -> f64 {
        self.lambda * self.lambda + self.mu * self.mu
    }

    /// D_n = 1 + λ_n² + μ_n² = 2 / (1 − sin θ).
    #[inline]
    pub fn d(&self) -> f64 {
        1.0 + self.f_squared()
    }

    /// The a_ij of Eq. (1) computed from the nadir coordinates (the nine formulas after Eq. (10)).
    pub fn earth_from_body(&self) -> Matrix3<f64> {
        self.earth_from_body_with(self.sigma.sin_cos())
    }

    /// The a_ij with (sin σ, cos σ) already computed.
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
            (-1.0 + ll) * c + lm * s,
            2.0 * m / d,
            (1.0 - mm) * c + lm * s,
            (-1.0 + mm) * s + lm * c,
            (1.0 - self.f_squared()) / d,
            2.0 * (l * s - m * c) / d,
            2.0 * (l * c + m * s) / d,
        )
    }

    /// Eqs. (12)–(13) with (sin σ, cos σ) already computed.
    #[inline(always)]
    fn rate_with(&self, omega_body: &Vector3<f64>, (s, c): (f64, f64)) -> Self {
        let (p, q, r) = (omega_body.x, omega_body.y, omega_body.z);
        let half_d = 0.5 * self.d();
        let eta = self.lambda * s - self.mu * c;
        let zeta = self.lambda * c + self.mu * s;
        Self::new(
            half_d * (q * c - r * s),
            half_d * (q * s + r * c),
            p + q * eta + r * zeta,
        )
    }

    /// Inverse of the a_ij (docs/spec/formulas.md §4): λ_n = a11/(1 + a31), μ_n = a21/(1 + a31),
    /// σ exact to its conditioning (see `nadir_sigma_from_matrix`). For a31 < 0, 1 + a31 is
    /// computed as (a11² + a21²)/(1 − a31), which has no cancellation. Fails only at nose-up.
    pub fn from_matrix(m: &Matrix3<f64>) -> Result<Self, ChartSingular> {
        let (a11, a21, a31) = (m[(0, 0)], m[(1, 0)], m[(2, 0)]);
        let horizontal_sq = a11 * a11 + a21 * a21;
        if a31 < 0.0 && horizontal_sq <= POLE_TOLERANCE * POLE_TOLERANCE {
            return Err(ChartSingular {
                chart: Chart::Nadir,
            });
        }
        let one_plus_a31 = if a31 < 0.0 {
            horizontal_sq / (1.0 - a31)
        } else {
            1.0 + a31
        };
        Ok(Self::new(
            a11 / one_plus_a31,
            a21 / one_plus_a31,
            nadir_sigma_from_matrix(m),
        ))
    }

    /// ψ = atan2(μ, λ), θ = 2 atan √(λ² + μ²) − π/2, φ = σ − ψ (docs/spec/formulas.md §4); at the nadir
    /// itself (λ = μ = 0) θ = −π/2, ψ = σ, φ = 0. Total: every attitude has Euler angles, even
    /// where their rates (Eqs. (3)–(5)) do not exist.
    pub fn to_euler(&self) -> Euler {
        let f = self.f_squared().sqrt();
        if f == 0.0 {
            return Euler::new(wrap_pi(self.sigma), -FRAC_PI_2, 0.0);
        }
        let psi = self.mu.atan2(self.lambda);
        Euler::new(psi, 2.0 * f.atan() - FRAC_PI_2, wrap_pi(self.sigma - psi))
    }

    /// Inversion in the unit circle (docs/spec/formulas.md §4): (λ_z, μ_z) = (λ_n, μ_n)/(λ_n² + μ_n²),
    /// δ = 2 atan2(μ_n, λ_n) − σ. Fails only at nose-down (A_n at the origin).
    pub fn to_zenith(&self) -> Result<Zenith, ChartSingular> {
        let f_sq = self.f_squared();
        // Near nose-down f_n ≈ (distance from the pole)/2.
        if f_sq <= 0.25 * POLE_TOLERANCE * POLE_TOLERANCE {
            return Err(ChartSingular {
                chart: Chart::Zenith,
            });
        }
        if !f_sq.is_finite() {
            // |A| past 1e154: λ² overflows, but A/|A|² does not when scaled first.
            let f = self.lambda.hypot(self.mu);
            return Ok(Zenith::new(
                self.lambda / f / f,
                self.mu / f / f,
                wrap_pi(2.0 * self.mu.atan2(self.lambda) - self.sigma),
            ));
        }
        Ok(Zenith::new(
            self.lambda / f_sq,
            self.mu / f_sq,
            wrap_pi(2.0 * self.mu.atan2(self.lambda) - self.sigma),
        ))
    }
}

impl OdeState for Nadir {
    #[inline(always)]
    fn add_scaled(&self, rate: &Self, h: f64) -> Self {
        Self::new(
            self.lambda + h * rate.lambda,
            self.mu + h * rate.mu,
            self.sigma + h * rate.sigma,
        )
    }
}

impl ChartCoordinates for Nadir {
    const CHART: Chart = Chart::Nadir;

    /// Eqs. (12)–(13): λ̇_n = D_n (q cos σ − r sin σ)/2, μ̇_n = D_n (q sin σ + r cos σ)/2,
    /// σ̇ = p + q(λ_n sin σ − μ_n cos σ) + r(λ_n cos σ + μ_n sin σ). Regular everywhere the chart
    /// is defined, including the nadir itself.
    #[inline(always)]
    fn rate(&self, omega_body: &Vector3<f64>) -> Self {
        self.rate_with(omega_body, self.sigma.sin_cos())
    }

    /// (sin, cos) of σ, as for [`ChartCoordinates::Trig`].
    type RateTrig = (f64, f64);

    #[inline(always)]
    fn rate_trig(&self) -> Self::RateTrig {
        self.sigma.sin_cos()
    }

    #[inline(always)]
    fn rate_trig_near(&self, base: &Self, base_trig: &Self::RateTrig) -> Self::RateTrig {
        sin_cos_near(self.sigma, base.sigma, *base_trig)
    }

    #[inline(always)]
    fn rate_with_trig(&self, omega_body: &Vector3<f64>, trig: &Self::RateTrig) -> Self {
        self.rate_with(omega_body, *trig)
    }

    /// (sin, cos) of σ.
    type Trig = (f64, f64);

    #[inline]
    fn trig(&self) -> Self::Trig {
        self.sigma.sin_cos()
    }

    #[inline]
    fn trig_near(&self, base: &Self, base_trig: &Self::Trig) -> Self::Trig {
        sin_cos_near(self.sigma, base.sigma, *base_trig)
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
        Nadir::earth_from_body(self)
    }

    /// (a31, a32, a33) from the nadir formulas: no sec θ or tan θ anywhere.
    #[inline]
    fn down_in_body(&self) -> Vector3<f64> {
        let (s, c) = self.sigma.sin_cos();
        let (l, m) = (self.lambda, self.mu);
        let f_sq = l * l + m * m;
        let d = 1.0 + f_sq;
        Vector3::new(
            (1.0 - f_sq) / d,
            2.0 * (l * s - m * c) / d,
            2.0 * (l * c + m * s) / d,
        )
    }

    /// θ = 2 atan f_n − π/2 (docs/spec/formulas.md §5).
    fn theta(&self) -> f64 {
        2.0 * self.f_squared().sqrt().atan() - FRAC_PI_2
    }

    #[inline]
    fn wrapped(&self) -> Self {
        Self::new(self.lambda, self.mu, wrap_pi(self.sigma))
    }
}
