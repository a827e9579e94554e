//! The exact motion at constant body rates, and the distance between attitudes: the yardstick of
//! every accuracy test.

use nalgebra::{Matrix3, Vector3};

/// `[ω]×`, so that `dR/dt = R [ω]×` (docs/spec/formulas.md §2).
pub fn skew(omega: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(
        0.0, -omega.z, omega.y, omega.z, 0.0, -omega.x, -omega.y, omega.x, 0.0,
    )
}

/// `exp(t [ω]×)` by Rodrigues' formula: the body's rotation after `t` seconds at constant body
/// rates. `R(t) = R0 · exp(t [ω]×)`.
pub fn body_rotation(omega: &Vector3<f64>, t: f64) -> Matrix3<f64> {
    let rate = omega.norm();
    let angle = rate * t;
    if angle.abs() < 1e-300 {
        return Matrix3::identity();
    }
    let k = skew(&(omega / rate));
    Matrix3::identity() + k * angle.sin() + k * k * (1.0 - angle.cos())
}

/// The rotation angle (radians, in [0, π]) between two attitudes: the geodesic distance on
/// SO(3). Computed with atan2 of the skew and symmetric parts of `aᵀb`, so that it stays accurate
/// for angles of 1e-16 where acos((tr − 1)/2) would not.
pub fn geodesic_distance(a: &Matrix3<f64>, b: &Matrix3<f64>) -> f64 {
    let d = a.transpose() * b;
    let sin_vec = Vector3::new(
        d[(2, 1)] - d[(1, 2)],
        d[(0, 2)] - d[(2, 0)],
        d[(1, 0)] - d[(0, 1)],
    ) * 0.5;
    let cos = 0.5 * (d.trace() - 1.0);
    sin_vec.norm().atan2(cos)
}
