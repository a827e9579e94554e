//! The geometry of the paper's sphere S and its two stereographic planes, in f64.
//!
//! S has **unit diameter** and is centred on the aircraft's c.g.; coordinates are Earth NED, so
//! the nadir pole N = (0, 0, +½) is below and the zenith pole Z = (0, 0, −½) above. The nose
//! point A is where the roll axis meets S (longitude ψ, latitude θ), and the wing vector u is the
//! starboard axis, tangent to S at A. The plane p_n is tangent at N (z = +½); projecting from Z
//! through A onto it gives A_n, whose (north, east) coordinates are exactly (λ_n, μ_n) of Eq. (8).
//! The plane p_z is tangent at Z (z = −½), projected onto from N: A_z = (λ_z, μ_z). Conformality
//! keeps the angle at A, so the projected wing vector points at σ + 90° on p_n and δ + 90° on p_z
//! (docs/spec/formulas.md §2).

use std::f64::consts::FRAC_PI_4;

use nalgebra::{Matrix3, Vector2, Vector3};

/// Radius of S (its diameter is one).
pub const RADIUS: f64 = 0.5;

/// The nadir pole N, the bottom of S and the origin of p_n.
pub fn nadir() -> Vector3<f64> {
    Vector3::new(0.0, 0.0, RADIUS)
}

/// The zenith pole Z, the top of S and the origin of p_z.
pub fn zenith() -> Vector3<f64> {
    Vector3::new(0.0, 0.0, -RADIUS)
}

/// The attitude symbol (A, u) on S.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Symbol {
    /// The nose point on S (NED, |A| = ½).
    pub a: Vector3<f64>,
    /// The starboard wing direction: a unit vector tangent to S at A.
    pub u: Vector3<f64>,
}

impl Symbol {
    /// From `earth_from_body`: A = ½ × (first column), u = second column.
    pub fn from_matrix(earth_from_body: &Matrix3<f64>) -> Self {
        Self {
            a: earth_from_body.column(0) * RADIUS,
            u: earth_from_body.column(1).into_owned(),
        }
    }
}

/// Which plane.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Plane {
    /// p_n, tangent at N, projected onto from Z.
    Nadir,
    /// p_z, tangent at Z, projected onto from N.
    Zenith,
}

impl Plane {
    /// The pole the projection is made from (the one point this plane cannot show).
    pub fn centre_of_projection(self) -> Vector3<f64> {
        match self {
            Plane::Nadir => zenith(),
            Plane::Zenith => nadir(),
        }
    }

    /// z of the plane in NED.
    pub fn height(self) -> f64 {
        match self {
            Plane::Nadir => RADIUS,
            Plane::Zenith => -RADIUS,
        }
    }

    /// Distance along z from the centre of projection to a point of S: the projection divides
    /// by it. Next to the centre of projection ½ ± z cancels; there it is computed as
    /// (x² + y²)/(½ ∓ z), equal on S and exact (the device of docs/spec/formulas.md §4).
    fn depth(self, p: &Vector3<f64>) -> f64 {
        let horizontal = p.x * p.x + p.y * p.y;
        match self {
            Plane::Nadir if p.z < 0.0 => horizontal / (RADIUS - p.z),
            Plane::Nadir => p.z + RADIUS,
            Plane::Zenith if p.z > 0.0 => horizontal / (RADIUS + p.z),
            Plane::Zenith => RADIUS - p.z,
        }
    }

    /// Stereographic projection of a point of S onto the plane, as (north, east): the ray from
    /// the centre of projection through `p` meets the plane at `p_xy / depth` (the plane is one
    /// diameter from the centre). `None` at the centre of projection itself.
    pub fn project(self, p: &Vector3<f64>) -> Option<Vector2<f64>> {
        let depth = self.depth(p);
        (depth > 1e-12).then(|| Vector2::new(p.x, p.y) / depth)
    }

    /// The projection's differential at `p` applied to a tangent vector `v`: where a small step
    /// along `v` on S goes on the plane.
    pub fn project_tangent(self, p: &Vector3<f64>, v: &Vector3<f64>) -> Option<Vector2<f64>> {
        let depth = self.depth(p);
        if depth <= 1e-12 {
            return None;
        }
        let dz = match self {
            Plane::Nadir => v.z,
            Plane::Zenith => -v.z,
        };
        Some(Vector2::new(v.x, v.y) / depth - Vector2::new(p.x, p.y) * (dz / (depth * depth)))
    }

    /// A point of the plane, (north, east), in NED.
    pub fn point(self, xy: &Vector2<f64>) -> Vector3<f64> {
        Vector3::new(xy.x, xy.y, self.height())
    }

    /// Radius on this plane of the latitude circle θ: tan(θ/2 + π/4) on p_n (f_n), and
    /// tan(π/4 − θ/2) on p_z (f_z). The horizon θ = 0 is the unit circle on both.
    pub fn latitude_radius(self, theta: f64) -> f64 {
        match self {
            Plane::Nadir => (0.5 * theta + FRAC_PI_4).tan(),
            Plane::Zenith => (FRAC_PI_4 - 0.5 * theta).tan(),
        }
    }

    /// The symbol on this plane: A_n (or A_z) and the unit direction of the projected wing
    /// vector. `None` at the plane's own singular attitude.
    pub fn symbol(self, symbol: &Symbol) -> Option<(Vector2<f64>, Vector2<f64>)> {
        let at = self.project(&symbol.a)?;
        let wing = self.project_tangent(&symbol.a, &symbol.u)?;
        let norm = wing.norm();
        (norm.is_finite() && norm > 0.0).then(|| (at, wing / norm))
    }
}

/// The point of S at longitude ψ and latitude θ (NED): ½(cos ψ cos θ, sin ψ cos θ, −sin θ).
pub fn point_on_sphere(psi: f64, theta: f64) -> Vector3<f64> {
    let (sp, cp) = psi.sin_cos();
    let (st, ct) = theta.sin_cos();
    Vector3::new(cp * ct, sp * ct, -st) * RADIUS
}

/// `n + 1` points of the great circle through `start` (on S) leaving in tangent direction
/// `direction`, over `angle` radians of arc.
pub fn great_circle_arc(
    start: &Vector3<f64>,
    direction: &Vector3<f64>,
    angle: f64,
    n: usize,
) -> Vec<Vector3<f64>> {
    let radial = start / RADIUS;
    let tangent = (direction - radial * radial.dot(direction)).normalize();
    (0..=n)
        .map(|k| {
            let t = angle * k as f64 / n.max(1) as f64;
            (radial * t.cos() + tangent * t.sin()) * RADIUS
        })
        .collect()
}

/// A closed latitude circle of S (`n` segments, first point repeated at the end).
pub fn latitude_circle(theta: f64, n: usize) -> Vec<Vector3<f64>> {
    (0..=n)
        .map(|k| point_on_sphere(std::f64::consts::TAU * k as f64 / n as f64, theta))
        .collect()
}

/// A meridian of S from the nadir to the zenith.
pub fn meridian(psi: f64, n: usize) -> Vec<Vector3<f64>> {
    (0..=n)
        .map(|k| {
            let theta = -std::f64::consts::FRAC_PI_2 + std::f64::consts::PI * k as f64 / n as f64;
            point_on_sphere(psi, theta)
        })
        .collect()
}

/// A closed circle of `radius` about the plane's origin, (north, east): `n + 1` points, the
/// last equal to the first. The views draw several every frame, so each point is the last one
/// turned by one step (a complex product; after 360 steps it is off by about 1e-13 of the
/// radius) instead of a sine and a cosine of its own.
pub fn plane_circle(radius: f64, n: usize) -> Vec<Vector2<f64>> {
    let n = n.max(1);
    let (sin, cos) = (std::f64::consts::TAU / n as f64).sin_cos();
    let mut p = Vector2::new(radius, 0.0);
    let mut points = Vec::with_capacity(n + 1);
    for _ in 0..n {
        points.push(p);
        p = Vector2::new(p.x * cos - p.y * sin, p.x * sin + p.y * cos);
    }
    points.push(points[0]);
    points
}

/// Bearing of a (north, east) vector, measured from north toward east, in (−π, π].
pub fn bearing(v: &Vector2<f64>) -> f64 {
    v.y.atan2(v.x)
}
