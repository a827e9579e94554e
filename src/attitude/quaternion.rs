//! Unit quaternions (Euler parameters): the singularity-free reference the charts are measured
//! against.
//!
//! Hamilton convention, scalar first (w, x, y, z), `q = qz(ψ) ⊗ qy(θ) ⊗ qx(φ)`, and
//! `q̇ = ½ q ⊗ (0, p, q, r)` (docs/spec/formulas.md §2). `q` and `−q` are the same attitude.

use std::f64::consts::FRAC_PI_2;

use nalgebra::{Matrix3, Vector3};

use super::angle::{POLE_TOLERANCE, wrap_pi};
use super::chart::{Chart, ChartCoordinates, ChartSingular};
use super::euler::Euler;
use super::nadir::Nadir;
use super::ode::OdeState;
use super::zenith::Zenith;

/// A Hamilton quaternion, scalar first; as an attitude, q = qz(ψ) ⊗ qy(θ) ⊗ qx(φ).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Quaternion {
    /// Scalar part.
    pub w: f64,
    /// First vector component (body x, roll).
    pub x: f64,
    /// Second vector component (body y, pitch).
    pub y: f64,
    /// Third vector component (body z, yaw).
    pub z: f64,
}

impl Quaternion {
    /// No rotation: level flight, heading north.
    pub const IDENTITY: Self = Self::new(1.0, 0.0, 0.0, 0.0);

    /// From its four components (not normalised).
    pub const fn new(w: f64, x: f64, y: f64, z: f64) -> Self {
        Self { w, x, y, z }
    }

    /// Its length (1 for an attitude).
    pub fn norm(&self) -> f64 {
        (self.w * self.w + self.x * self.x + self.y * self.y + self.z * self.z).sqrt()
    }

    /// The unit quaternion of the same direction (RK4 does not keep the norm; we renormalise
    /// after every step).
    #[inline]
    pub fn normalized(&self) -> Self {
        let inv = 1.0 / self.norm();
        Self::new(self.w * inv, self.x * inv, self.y * inv, self.z * inv)
    }

    /// The Hamilton product `self ⊗ other`: `other`'s rotation in `self`'s body axes.
    pub fn mul(&self, o: &Self) -> Self {
        Self::new(
            self.w * o.w - self.x * o.x - self.y * o.y - self.z * o.z,
            self.w * o.x + self.x * o.w + self.y * o.z - self.z * o.y,
            self.w * o.y - self.x * o.z + self.y * o.w + self.z * o.x,
            self.w * o.z + self.x * o.y - self.y * o.x + self.z * o.w,
        )
    }

    /// The rotation of `t` seconds at constant body rates ω, exp(½ t (0, ω)): exact, so that
    /// `q ⊗ body_rotation(ω, t)` is the attitude after it (docs/spec/formulas.md §2).
    pub fn body_rotation(omega: &Vector3<f64>, t: f64) -> Self {
        let half_angle = 0.5 * omega.norm() * t;
        if half_angle == 0.0 {
            return Self::IDENTITY;
        }
        let (sin, cos) = half_angle.sin_cos();
        let axis = omega / omega.norm();
        Self::new(cos, axis.x * sin, axis.y * sin, axis.z * sin)
    }

    /// The rotation angle between two unit quaternions' attitudes, radians in [0, π]: the
    /// geodesic distance on SO(3), as 2·atan2(|v|, |w|) of `self⁻¹ ⊗ other`, which stays
    /// accurate at 1e-16 rad where 2·acos|q·q′| would not.
    pub fn distance(&self, other: &Self) -> f64 {
        let conj = Self::new(self.w, -self.x, -self.y, -self.z);
        let d = conj.mul(other);
        let v = (d.x * d.x + d.y * d.y + d.z * d.z).sqrt();
        2.0 * v.atan2(d.w.abs())
    }

    /// The attitude a fraction `u` of the way from `self` to `other` along the shorter great
    /// circle (spherical linear interpolation), for showing a log between its samples.
    pub fn slerp(&self, other: &Self, u: f64) -> Self {
        let dot = self.w * other.w + self.x * other.x + self.y * other.y + self.z * other.z;
        let (b, dot) = if dot < 0.0 {
            (Self::new(-other.w, -other.x, -other.y, -other.z), -dot)
        } else {
            (*other, dot)
        };
        let angle = (1.0 - dot * dot).max(0.0).sqrt().atan2(dot);
        let (wa, wb) = if angle < 1e-8 {
            (1.0 - u, u)
        } else {
            let s = angle.sin();
            (((1.0 - u) * angle).sin() / s, (u * angle).sin() / s)
        };
        Self::new(
            wa * self.w + wb * b.w,
            wa * self.x + wb * b.x,
            wa * self.y + wb * b.y,
            wa * self.z + wb * b.z,
        )
        .normalized()
    }

    /// The representative with a positive first non-zero component, for output and comparison.
    pub fn canonical_sign(&self) -> Self {
        let first = [self.w, self.x, self.y, self.z]
            .into_iter()
            .find(|c| *c != 0.0)
            .unwrap_or(1.0);
        if first < 0.0 {
            Self::new(-self.w, -self.x, -self.y, -self.z)
        } else {
            *self
        }
    }

    /// `qz(ψ) ⊗ qy(θ) ⊗ qx(φ)` with half-angle products.
    pub fn from_euler(e: &Euler) -> Self {
        let (sp, cp) = (0.5 * e.psi).sin_cos();
        let (st, ct) = (0.5 * e.theta).sin_cos();
        let (sf, cf) = (0.5 * e.phi).sin_cos();
        Self::new(
            cp * ct * cf + sp * st * sf,
            cp * ct * sf - sp * st * cf,
            cp * st * cf + sp * ct * sf,
            sp * ct * cf - cp * st * sf,
        )
    }

    /// `earth_from_body` of a unit quaternion.
    pub fn earth_from_body(&self) -> Matrix3<f64> {
        let Self { w, x, y, z } = *self;
        Matrix3::new(
            1.0 - 2.0 * (y * y + z * z),
            2.0 * (x * y - w * z),
            2.0 * (x * z + w * y),
            2.0 * (x * y + w * z),
            1.0 - 2.0 * (x * x + z * z),
            2.0 * (y * z - w * x),
            2.0 * (x * z - w * y),
            2.0 * (y * z + w * x),
            1.0 - 2.0 * (x * x + y * y),
        )
    }

    /// Shepperd's method: divide by the largest of 4w², 4x², 4y², 4z², so no division is by a
    /// small number.
    pub fn from_matrix(m: &Matrix3<f64>) -> Self {
        let (a11, a22, a33) = (m[(0, 0)], m[(1, 1)], m[(2, 2)]);
        let trace = a11 + a22 + a33;
        let q = if trace >= a11 && trace >= a22 && trace >= a33 {
            let s = 2.0 * (1.0 + trace).sqrt();
            Self::new(
                0.25 * s,
                (m[(2, 1)] - m[(1, 2)]) / s,
                (m[(0, 2)] - m[(2, 0)]) / s,
                (m[(1, 0)] - m[(0, 1)]) / s,
            )
        } else if a11 >= a22 && a11 >= a33 {
            let s = 2.0 * (1.0 + a11 - a22 - a33).sqrt();
            Self::new(
                (m[(2, 1)] - m[(1, 2)]) / s,
                0.25 * s,
                (m[(0, 1)] + m[(1, 0)]) / s,
                (m[(0, 2)] + m[(2, 0)]) / s,
            )
        } else if a22 >= a33 {
            let s = 2.0 * (1.0 + a22 - a11 - a33).sqrt();
            Self::new(
                (m[(0, 2)] - m[(2, 0)]) / s,
                (m[(0, 1)] + m[(1, 0)]) / s,
                0.25 * s,
                (m[(1, 2)] + m[(2, 1)]) / s,
            )
        } else {
            let s = 2.0 * (1.0 + a33 - a11 - a22).sqrt();
            Self::new(
                (m[(1, 0)] - m[(0, 1)]) / s,
                (m[(0, 2)] + m[(2, 0)]) / s,
                (m[(1, 2)] + m[(2, 1)]) / s,
                0.25 * s,
            )
        };
        q.normalized()
    }

    /// The complex numbers A = (w − y) + i(z + x) and B = (w + y) + i(z − x) of docs/spec/formulas.md §4:
    /// |A|² = 1 − sin θ, |B|² = 1 + sin θ, arg A = σ/2, arg B = δ/2.
    #[inline]
    fn stereographic_pair(&self) -> ((f64, f64), (f64, f64)) {
        (
            (self.w - self.y, self.z + self.x),
            (self.w + self.y, self.z - self.x),
        )
    }

    fn from_stereographic_pair(a: (f64, f64), b: (f64, f64)) -> Self {
        Self::new(
            0.5 * (a.0 + b.0),
            0.5 * (a.1 - b.1),
            0.5 * (b.0 - a.0),
            0.5 * (a.1 + b.1),
        )
    }

    /// σ = 2 arg A, λ_n + iμ_n = B / conj(A) (docs/spec/formulas.md §4). Fails only at nose-up (A = 0).
    pub fn to_nadir(&self) -> Result<Nadir, ChartSingular> {
        let (a, b) = self.stereographic_pair();
        nadir_of_pair(a, b, a.1.atan2(a.0))
    }

    /// δ = 2 arg B, λ_z + iμ_z = A / conj(B). Fails only at nose-down (B = 0).
    pub fn to_zenith(&self) -> Result<Zenith, ChartSingular> {
        let (a, b) = self.stereographic_pair();
        zenith_of_pair(a, b, b.1.atan2(b.0))
    }

    /// Canonical Euler angles by the half-angle forms of docs/spec/formulas.md §4: with the
    /// stereographic pair A, B, σ = ψ + φ = 2 arg A and δ = ψ − φ = 2 arg B, so ψ = arg A + arg B
    /// and φ = arg A − arg B; |A|² = 1 − sin θ and |B|² = 1 + sin θ, so θ = atan2(|B|² − |A|²,
    /// 2|A||B|). No matrix, and ψ ∓ φ keep every digit beside the verticals. At an exact vertical
    /// (cos θ = |A||B| within [`POLE_TOLERANCE`], as [`Euler::from_matrix`] decides it) φ = 0 and
    /// ψ = δ nose-up, ψ = σ nose-down.
    pub fn to_euler(&self) -> Euler {
        let (a, b) = self.stereographic_pair();
        euler_of_pair(a, b, a.1.atan2(a.0), b.1.atan2(b.0))
    }

    /// Euler angles, nadir and zenith coordinates together, from one stereographic pair and its
    /// two arguments: the values [`Quaternion::to_euler`], [`Quaternion::to_nadir`] and
    /// [`Quaternion::to_zenith`] give, for a caller that wants every chart of many attitudes.
    #[allow(clippy::type_complexity)]
    pub fn to_every_chart(
        &self,
    ) -> (
        Euler,
        Result<Nadir, ChartSingular>,
        Result<Zenith, ChartSingular>,
    ) {
        let (a, b) = self.stereographic_pair();
        let (half_sigma, half_delta) = (a.1.atan2(a.0), b.1.atan2(b.0));
        (
            euler_of_pair(a, b, half_sigma, half_delta),
            nadir_of_pair(a, b, half_sigma),
            zenith_of_pair(a, b, half_delta),
        )
    }

    /// The inverse of [`Quaternion::to_nadir`]: A = √(2/D_n)·e^{iσ/2}, B = (λ_n + iμ_n)·conj(A).
    /// Exact and trigonometric only in σ/2; valid at the nadir itself.
    pub fn from_nadir(n: &Nadir) -> Self {
        let scale = (2.0 / n.d()).sqrt();
        let (s, c) = (0.5 * n.sigma).sin_cos();
        let a = (scale * c, scale * s);
        let b = (n.lambda * a.0 + n.mu * a.1, n.mu * a.0 - n.lambda * a.1);
        Self::from_stereographic_pair(a, b)
    }

    /// The inverse of [`Quaternion::to_zenith`]: B = √(2/D_z)·e^{iδ/2}, A = (λ_z + iμ_z)·conj(B).
    pub fn from_zenith(z: &Zenith) -> Self {
        let scale = (2.0 / z.d()).sqrt();
        let (s, c) = (0.5 * z.delta).sin_cos();
        let b = (scale * c, scale * s);
        let a = (z.lambda * b.0 + z.mu * b.1, z.mu * b.0 - z.lambda * b.1);
        Self::from_stereographic_pair(a, b)
    }
}

/// The nadir coordinates of the stereographic pair (A, B), arg A given: σ = 2 arg A,
/// λ_n + iμ_n = B·A / |A|².
fn nadir_of_pair(a: (f64, f64), b: (f64, f64), half_sigma: f64) -> Result<Nadir, ChartSingular> {
    let a_sq = a.0 * a.0 + a.1 * a.1;
    // |A|² = 1 − sin θ ≈ (distance from the pole)²/2.
    if a_sq <= 0.5 * POLE_TOLERANCE * POLE_TOLERANCE {
        return Err(ChartSingular {
            chart: Chart::Nadir,
        });
    }
    Ok(Nadir::new(
        (b.0 * a.0 - b.1 * a.1) / a_sq,
        (b.0 * a.1 + b.1 * a.0) / a_sq,
        wrap_pi(2.0 * half_sigma),
    ))
}

/// The zenith coordinates of the pair, arg B given: δ = 2 arg B, λ_z + iμ_z = A·B / |B|².
fn zenith_of_pair(a: (f64, f64), b: (f64, f64), half_delta: f64) -> Result<Zenith, ChartSingular> {
    let b_sq = b.0 * b.0 + b.1 * b.1;
    if b_sq <= 0.5 * POLE_TOLERANCE * POLE_TOLERANCE {
        return Err(ChartSingular {
            chart: Chart::Zenith,
        });
    }
    Ok(Zenith::new(
        (a.0 * b.0 - a.1 * b.1) / b_sq,
        (a.0 * b.1 + a.1 * b.0) / b_sq,
        wrap_pi(2.0 * half_delta),
    ))
}

/// Canonical Euler angles of the pair, arg A and arg B given ([`Quaternion::to_euler`]).
fn euler_of_pair(a: (f64, f64), b: (f64, f64), half_sigma: f64, half_delta: f64) -> Euler {
    let a_sq = a.0 * a.0 + a.1 * a.1;
    let b_sq = b.0 * b.0 + b.1 * b.1;
    // |A|² + |B|² = 2|q|²: the scale of a quaternion not quite of unit length cancels.
    let scale = 0.5 * (a_sq + b_sq);
    let cos_theta = (a_sq * b_sq).sqrt();
    let theta = (0.5 * (b_sq - a_sq)).atan2(cos_theta);
    if cos_theta <= POLE_TOLERANCE * scale {
        let about_vertical = if theta >= 0.0 {
            2.0 * half_delta
        } else {
            2.0 * half_sigma
        };
        return Euler::new(wrap_pi(about_vertical), FRAC_PI_2.copysign(theta), 0.0);
    }
    Euler::new(
        wrap_pi(half_sigma + half_delta),
        theta,
        wrap_pi(half_sigma - half_delta),
    )
}

impl OdeState for Quaternion {
    #[inline(always)]
    fn add_scaled(&self, rate: &Self, h: f64) -> Self {
        Self::new(
            self.w + h * rate.w,
            self.x + h * rate.x,
            self.y + h * rate.y,
            self.z + h * rate.z,
        )
    }
}

impl ChartCoordinates for Quaternion {
    const CHART: Chart = Chart::Quaternion;

    /// `q̇ = ½ q ⊗ (0, p, q, r)`: polynomial, no trigonometry and no singularity.
    #[inline(always)]
    fn rate(&self, omega_body: &Vector3<f64>) -> Self {
        let (p, q, r) = (omega_body.x, omega_body.y, omega_body.z);
        let Self { w, x, y, z } = *self;
        Self::new(
            0.5 * (-x * p - y * q - z * r),
            0.5 * (w * p + y * r - z * q),
            0.5 * (w * q + z * p - x * r),
            0.5 * (w * r + x * q - y * p),
        )
    }

    fn earth_from_body(&self) -> Matrix3<f64> {
        Quaternion::earth_from_body(self)
    }

    /// The quaternion needs no trigonometry.
    type RateTrig = ();

    #[inline(always)]
    fn rate_trig(&self) -> Self::RateTrig {}

    #[inline(always)]
    fn rate_trig_near(&self, _base: &Self, _base_trig: &Self::RateTrig) -> Self::RateTrig {}

    #[inline(always)]
    fn rate_with_trig(&self, omega_body: &Vector3<f64>, _trig: &Self::RateTrig) -> Self {
        self.rate(omega_body)
    }

    /// The quaternion needs no trigonometry.
    type Trig = ();

    #[inline]
    fn trig(&self) -> Self::Trig {}

    #[inline]
    fn trig_near(&self, _base: &Self, _base_trig: &Self::Trig) -> Self::Trig {}

    #[inline]
    fn rate_and_earth_from_body_with(
        &self,
        omega_body: &Vector3<f64>,
        _trig: &Self::Trig,
    ) -> (Self, Matrix3<f64>) {
        (self.rate(omega_body), Quaternion::earth_from_body(self))
    }

    /// Third row of the rotation matrix.
    #[inline]
    fn down_in_body(&self) -> Vector3<f64> {
        let Self { w, x, y, z } = *self;
        Vector3::new(
            2.0 * (x * z - w * y),
            2.0 * (y * z + w * x),
            1.0 - 2.0 * (x * x + y * y),
        )
    }

    /// θ = atan2(−a31, √(a11² + a21²)), which stays accurate next to the vertical where asin
    /// would not.
    fn theta(&self) -> f64 {
        let Self { w, x, y, z } = *self;
        let a11 = 1.0 - 2.0 * (y * y + z * z);
        let a21 = 2.0 * (x * y + w * z);
        (-2.0 * (x * z - w * y)).atan2(a11.hypot(a21))
    }

    /// Renormalised: the quaternion's only "wrapping".
    #[inline]
    fn wrapped(&self) -> Self {
        self.normalized()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::attitude::exact;

    #[test]
    fn body_rotation_is_the_exact_motion_and_distance_measures_it() {
        let q0 = Quaternion::from_euler(&Euler::from_degrees(20.0, 70.0, -30.0));
        let omega = Vector3::new(0.3, -1.1, 0.7);
        let after = q0.mul(&Quaternion::body_rotation(&omega, 2.5));
        let exact = q0.earth_from_body() * exact::body_rotation(&omega, 2.5);
        assert!(exact::geodesic_distance(&after.earth_from_body(), &exact) < 1e-15);
        // The distance is the rotation angle, accurate far below acos's 1e-8, and composing
        // with q0 costs only the product's rounding.
        let tiny = Quaternion::body_rotation(&omega, 1e-14);
        let expected = omega.norm() * 1e-14;
        let measured = Quaternion::IDENTITY.distance(&tiny);
        assert!((measured - expected).abs() < 1e-28, "{measured}");
        assert!((q0.distance(&q0.mul(&tiny)) - expected).abs() < 3e-16);
        assert!(
            (q0.distance(&after) - (omega.norm() * 2.5 - 2.0 * std::f64::consts::PI).abs()).abs()
                < 1e-14
        );
        // q and −q are one attitude.
        let minus = Quaternion::new(-after.w, -after.x, -after.y, -after.z);
        assert!(after.distance(&minus) < 1e-15);
    }

    #[test]
    fn slerp_runs_along_the_shorter_great_circle() {
        let a = Quaternion::IDENTITY;
        let b = Quaternion::body_rotation(&Vector3::new(0.0, 1.0, 0.0), 1.2);
        let mid = a.slerp(&b, 0.5);
        let half = Quaternion::body_rotation(&Vector3::new(0.0, 1.0, 0.0), 0.6);
        assert!(mid.distance(&half) < 1e-15);
        let minus_b = Quaternion::new(-b.w, -b.x, -b.y, -b.z);
        assert!(a.slerp(&minus_b, 0.5).distance(&half) < 1e-15);
        assert!(a.slerp(&a, 0.3).distance(&a) == 0.0);
    }
}
