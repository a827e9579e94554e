//! The geometry of S against docs/spec/formulas.md: A_n equals (λ_n, μ_n), A_z equals (λ_z, μ_z), and the
//! projected wing vectors point at σ + 90° and δ + 90°, for all attitudes.

use std::f64::consts::FRAC_PI_2;

use proptest::prelude::*;
use stereoflight::attitude::{Euler, angle::angle_difference};
use stereoflight::sphere::{self, Plane, Symbol};

fn attitude() -> impl Strategy<Value = Euler> {
    (
        -3.2..3.2f64,
        (-FRAC_PI_2 + 1e-4)..(FRAC_PI_2 - 1e-4),
        -3.2..3.2f64,
    )
        .prop_map(|(a, b, c)| Euler::new(a, b, c))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(3000))]

    #[test]
    fn nadir_projection_is_the_nadir_chart(e in attitude()) {
        let m = e.earth_from_body();
        let symbol = Symbol::from_matrix(&m);
        prop_assert!((symbol.a.norm() - 0.5).abs() < 1e-15);
        prop_assert!(symbol.a.dot(&symbol.u).abs() < 1e-15, "u is tangent at A");
        let n = e.to_nadir().unwrap();
        let (at, wing) = Plane::Nadir.symbol(&symbol).unwrap();
        let scale = 1.0 + n.f_squared();
        prop_assert!((at.x - n.lambda).abs() < 1e-13 * scale, "{at:?} vs {n:?}");
        prop_assert!((at.y - n.mu).abs() < 1e-13 * scale);
        // u_n at σ + 90° from north, to the precision the projection of A allows.
        let err = angle_difference(sphere::bearing(&wing), n.sigma + FRAC_PI_2).abs();
        prop_assert!(err < 1e-9 * scale, "u_n at {} vs σ + 90° = {}", sphere::bearing(&wing), n.sigma + FRAC_PI_2);
    }

    #[test]
    fn zenith_projection_is_the_zenith_chart(e in attitude()) {
        let symbol = Symbol::from_matrix(&e.earth_from_body());
        let z = e.to_zenith().unwrap();
        let (at, wing) = Plane::Zenith.symbol(&symbol).unwrap();
        let scale = 1.0 + z.f_squared();
        prop_assert!((at.x - z.lambda).abs() < 1e-13 * scale);
        prop_assert!((at.y - z.mu).abs() < 1e-13 * scale);
        let err = angle_difference(sphere::bearing(&wing), z.delta + FRAC_PI_2).abs();
        prop_assert!(err < 1e-9 * scale, "u_z");
    }

    #[test]
    fn the_projection_ray_passes_through_a(e in attitude()) {
        // Z, A and A_n are collinear; so are N, A and A_z.
        let symbol = Symbol::from_matrix(&e.earth_from_body());
        for plane in [Plane::Nadir, Plane::Zenith] {
            let image = plane.point(&plane.project(&symbol.a).unwrap());
            let from = plane.centre_of_projection();
            let cross = (symbol.a - from).cross(&(image - from)).norm();
            prop_assert!(cross < 1e-12 * (image - from).norm());
            prop_assert!((image.z - plane.height()).abs() < 1e-15);
        }
    }
}

#[test]
fn circles_map_where_the_paper_says() {
    // The horizon is the unit circle on both planes; nose-down is the origin of p_n.
    for psi in [0.0, 1.0, -2.5] {
        let horizon = sphere::point_on_sphere(psi, 0.0);
        assert!((Plane::Nadir.project(&horizon).unwrap().norm() - 1.0).abs() < 1e-15);
        assert!((Plane::Zenith.project(&horizon).unwrap().norm() - 1.0).abs() < 1e-15);
    }
    assert!(Plane::Nadir.project(&sphere::nadir()).unwrap().norm() < 1e-15);
    assert!(Plane::Nadir.project(&sphere::zenith()).is_none());
    assert!(Plane::Zenith.project(&sphere::nadir()).is_none());
    // A latitude circle projects to the circle of radius latitude_radius, f_n f_z = 1.
    for theta_deg in [-75.0, -60.0, -30.0, 30.0, 60.0, 75.0f64] {
        let theta = theta_deg.to_radians();
        for p in sphere::latitude_circle(theta, 12) {
            for plane in [Plane::Nadir, Plane::Zenith] {
                let r = plane.project(&p).unwrap().norm();
                assert!((r - plane.latitude_radius(theta)).abs() < 1e-13);
            }
        }
        assert!(
            (Plane::Nadir.latitude_radius(theta) * Plane::Zenith.latitude_radius(theta) - 1.0)
                .abs()
                < 1e-14
        );
    }
    // A_n runs off to infinity as the nose comes up.
    let near_up = sphere::point_on_sphere(0.3, 89.99_f64.to_radians());
    assert!(Plane::Nadir.project(&near_up).unwrap().norm() > 1e4);
    let arc = sphere::great_circle_arc(
        &sphere::point_on_sphere(0.2, 0.1),
        &nalgebra::Vector3::new(0.0, 1.0, 0.0),
        0.5,
        10,
    );
    assert!(arc.iter().all(|p| (p.norm() - 0.5).abs() < 1e-15));
}

/// The circles drawn on the planes: every point on the circle and where its angle puts it, to
/// 1e-12 of the radius, and the last point closes it.
#[test]
fn plane_circles_lie_on_their_circle_at_even_angles() {
    for (radius, n) in [(1.0, 128), (2.7, 120), (29_000.0, 360), (0.5, 3)] {
        let points = stereoflight::sphere::plane_circle(radius, n);
        assert_eq!(points.len(), n + 1);
        for (k, p) in points.iter().enumerate() {
            let a = std::f64::consts::TAU * k as f64 / n as f64;
            let want = nalgebra::Vector2::new(a.cos(), a.sin()) * radius;
            assert!(
                (p - want).norm() <= 1e-12 * radius,
                "r {radius}, n {n}, point {k}: {p:?} against {want:?}"
            );
        }
        assert_eq!(points[n], points[0]);
    }
}
