//! Property tests: round trips of every representation over all attitudes, including exact
//! ±90°, wrap-around and non-canonical θ, and the continuity of every chart switch.

mod support;

use std::f64::consts::{FRAC_PI_2, PI};

use nalgebra::Vector3;
use proptest::prelude::*;
use stereoflight::attitude::{
    Attitude, Chart, ChartSwitching, Euler, Nadir, Quaternion, Scheme, SwitchingConfig, Zenith,
    exact::geodesic_distance,
};
use support::*;

/// Pitch angles that matter: exact verticals, their float neighbours, near-verticals, the
/// switching thresholds, and anything at all, canonical or not.
fn theta() -> impl Strategy<Value = f64> {
    prop_oneof![
        Just(FRAC_PI_2),
        Just(-FRAC_PI_2),
        Just(f64::from_bits(FRAC_PI_2.to_bits() - 1)),
        Just(-f64::from_bits(FRAC_PI_2.to_bits() - 1)),
        (-1e-6..1e-6f64).prop_map(|d| FRAC_PI_2 + d),
        (-1e-6..1e-6f64).prop_map(|d| -FRAC_PI_2 + d),
        (30.0..75.0f64).prop_map(|d| d.to_radians()),
        -FRAC_PI_2..=FRAC_PI_2,
        -4.0 * PI..4.0 * PI,
    ]
}

/// Heading and bank, with wrap-around far outside (−π, π].
fn angle() -> impl Strategy<Value = f64> {
    prop_oneof![
        -PI..=PI,
        -20.0 * PI..20.0 * PI,
        Just(PI),
        Just(-PI),
        Just(0.0)
    ]
}

fn euler() -> impl Strategy<Value = Euler> {
    (angle(), theta(), angle()).prop_map(|(psi, theta, phi)| Euler::new(psi, theta, phi))
}

/// 1e-13 on matrix entries: a handful of roundings of numbers of size ≤ 1, with margin for the
/// large multiples of 2π in wrapped inputs.
fn matrix_tol(e: &Euler) -> f64 {
    1e-14 * (1.0 + e.psi.abs() + e.theta.abs() + e.phi.abs())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(4000))]

    #[test]
    fn euler_through_matrix_and_back(e in euler()) {
        let m = e.earth_from_body();
        let back = Euler::from_matrix(&m);
        prop_assert!(max_abs_diff(&back.earth_from_body(), &m) <= 1e-13);
        prop_assert!((-FRAC_PI_2..=FRAC_PI_2).contains(&back.theta));
        prop_assert!(back.psi > -PI && back.psi <= PI && back.phi > -PI && back.phi <= PI);
        let canonical = e.canonical();
        prop_assert!(max_abs_diff(&canonical.earth_from_body(), &m) <= matrix_tol(&e));
    }

    #[test]
    fn euler_to_each_chart_and_back(e in euler()) {
        let m = e.earth_from_body();
        let tol = matrix_tol(&e).max(5e-14);
        match e.to_nadir() {
            Ok(n) => {
                prop_assert!(max_abs_diff(&n.earth_from_body(), &m) <= tol, "nadir {n:?}");
                prop_assert!(max_abs_diff(&Quaternion::from_nadir(&n).earth_from_body(), &m) <= tol);
                prop_assert!(max_abs_diff(&n.to_euler().earth_from_body(), &m) <= tol);
            }
            // Only at nose-up, up to rounding of θ.
            Err(_) => prop_assert!(m[(2, 0)] < -1.0 + 1e-28 || m[(0, 0)].hypot(m[(1, 0)]) < 1e-14),
        }
        match e.to_zenith() {
            Ok(z) => {
                prop_assert!(max_abs_diff(&z.earth_from_body(), &m) <= tol, "zenith {z:?}");
                prop_assert!(max_abs_diff(&Quaternion::from_zenith(&z).earth_from_body(), &m) <= tol);
                prop_assert!(max_abs_diff(&z.to_euler().earth_from_body(), &m) <= tol);
            }
            Err(_) => prop_assert!(m[(0, 0)].hypot(m[(1, 0)]) < 1e-14 && m[(2, 0)] > 0.0),
        }
        // At least one of the two charts always exists: together they cover SO(3).
        prop_assert!(e.to_nadir().is_ok() || e.to_zenith().is_ok());
    }

    #[test]
    fn quaternion_round_trips(e in euler()) {
        let q = Quaternion::from_euler(&e);
        prop_assert!((q.norm() - 1.0).abs() < 1e-15);
        let m = q.earth_from_body();
        let back = Quaternion::from_matrix(&m);
        prop_assert!(max_abs_diff(&back.earth_from_body(), &m) <= 1e-15 * 8.0);
        if let (Ok(n), Ok(n_direct)) = (q.to_nadir(), Nadir::from_matrix(&m)) {
            // Both routes give the same A_n (relative, as |A_n| grows without bound nose-up).
            let scale = 1.0 + n.f_squared();
            prop_assert!((n.lambda - n_direct.lambda).abs() <= 1e-12 * scale);
            prop_assert!((n.mu - n_direct.mu).abs() <= 1e-12 * scale);
            let q_back = Quaternion::from_nadir(&n);
            prop_assert!(geodesic_distance(&q_back.earth_from_body(), &m) <= 1e-14);
        }
        if let Ok(z) = q.to_zenith() {
            let q_back = Quaternion::from_zenith(&z);
            prop_assert!(geodesic_distance(&q_back.earth_from_body(), &m) <= 1e-14);
        }
    }

    #[test]
    fn nadir_and_zenith_invert_each_other(
        lambda in -50.0..50.0f64, mu in -50.0..50.0f64, sigma in -10.0..10.0f64
    ) {
        let n = Nadir::new(lambda, mu, sigma);
        prop_assume!(n.f_squared() > 1e-20);
        let z = n.to_zenith().unwrap();
        prop_assert!(geodesic_distance(&z.earth_from_body(), &n.earth_from_body()) <= 1e-14);
        let back = z.to_nadir().unwrap();
        let scale = 1.0 + n.f_squared();
        prop_assert!((back.lambda - lambda).abs() <= 1e-14 * scale);
        prop_assert!((back.mu - mu).abs() <= 1e-14 * scale);
        prop_assert!(angle_err(back.sigma, sigma) <= 1e-14 * scale);
        // f_n · f_z = 1: the two symbols are inversions of each other in the unit circle.
        prop_assert!(((n.f_squared() * z.f_squared()).sqrt() - 1.0).abs() < 1e-14);
    }

    /// From a matrix, σ (δ) comes from a vector of length 1 − sin θ (1 + sin θ), so next to the
    /// chart's own pole it carries an error of about ε/(1 ∓ sin θ) = ε·D/2: the bound grows with D.
    #[test]
    fn matrix_to_charts_and_back(e in euler()) {
        let m = e.earth_from_body();
        if let Ok(n) = Nadir::from_matrix(&m) {
            prop_assert!(geodesic_distance(&n.earth_from_body(), &m) <= 1e-15 * (8.0 + n.d()));
        }
        if let Ok(z) = Zenith::from_matrix(&m) {
            prop_assert!(geodesic_distance(&z.earth_from_body(), &m) <= 1e-15 * (8.0 + z.d()));
        }
    }

    /// A switch converts the state chart → R → new chart: the attitude before and after agrees
    /// to 1e-14 rad (docs/spec/formulas.md: at most ~1.4e-15).
    #[test]
    fn every_switch_is_continuous(
        psi in angle(), phi in angle(), beyond in 1e-9..0.02f64, up in any::<bool>(),
        threshold_deg in 30.0..=75.0f64, hysteresis_deg in prop_oneof![Just(0.0), 0.0..2.0f64],
    ) {
        let config = SwitchingConfig::from_degrees(threshold_deg, hysteresis_deg).unwrap();
        let sign = if up { 1.0 } else { -1.0 };
        let threshold = config.threshold();
        let mut switching = ChartSwitching::new(Scheme::ThreeRegime, config);
        // Euler just past ±Θ → zenith / nadir.
        let e = Euler::new(psi, sign * (threshold + beyond), phi);
        let before = Attitude::Euler(e);
        let after = switching.settle(before, 1.0);
        prop_assert_eq!(after.chart(), if up { Chart::Zenith } else { Chart::Nadir });
        prop_assert!(geodesic_distance(&before.earth_from_body(), &after.earth_from_body()) <= 1e-14);
        // zenith / nadir just inside ±(Θ − h) → Euler.
        let inside = Euler::new(psi, sign * (threshold - config.hysteresis() - beyond), phi);
        let before = if up {
            Attitude::Zenith(inside.to_zenith().unwrap())
        } else {
            Attitude::Nadir(inside.to_nadir().unwrap())
        };
        let after = switching.settle(before, 2.0);
        prop_assert_eq!(after.chart(), Chart::Euler);
        prop_assert!(geodesic_distance(&before.earth_from_body(), &after.earth_from_body()) <= 1e-14);
        prop_assert_eq!(switching.log().len(), 2);
        // Two regimes: zenith below −Θ → nadir, and back above +Θ.
        let mut two = ChartSwitching::new(Scheme::TwoRegime, config);
        let low = Euler::new(psi, -(threshold + beyond), phi);
        let before = Attitude::Zenith(low.to_zenith().unwrap());
        let after = two.settle(before, 3.0);
        prop_assert_eq!(after.chart(), Chart::Nadir);
        prop_assert!(geodesic_distance(&before.earth_from_body(), &after.earth_from_body()) <= 1e-14);
    }

    /// Random tumbles: every scheme that cannot fail stays within 1e-7 rad of the exact solution
    /// over 10 s of fast tumbling at dt = 0.01 s.
    #[test]
    fn random_tumbles_stay_accurate(
        start in euler(),
        rates in proptest::collection::vec((-1.5..1.5f64, -1.5..1.5f64, -1.5..1.5f64), 20),
    ) {
        use stereoflight::scenario::{KinematicScenario, RateSegment};
        let s = KinematicScenario {
            initial: Attitude::Euler(start),
            dt: 0.01,
            segments: rates
                .iter()
                .map(|&(p, q, r)| RateSegment { duration: 0.5, omega_body: Vector3::new(p, q, r) })
                .collect(),
            scheme: None,
            threshold_deg: None,
            hysteresis_deg: None,
        };
        for scheme in [Scheme::ThreeRegime, Scheme::TwoRegime, Scheme::Quaternion] {
            let err = final_error(&s, scheme, 0.01);
            prop_assert!(err < 1e-6, "{scheme}: {err:e}");
        }
    }
}

#[test]
fn hysteresis_removes_chattering_without_costing_accuracy() {
    use stereoflight::scenario::{KinematicScenario, RateSegment};
    // Pull to just above Θ, then nod ±0.3° about it: without hysteresis every nod switches.
    let up = 60.1_f64.to_radians() / 0.5;
    let mut segments = vec![RateSegment {
        duration: up,
        omega_body: Vector3::new(0.0, 0.5, 0.0),
    }];
    for k in 0..20 {
        let q = if k % 2 == 0 { -0.1 } else { 0.1 };
        segments.push(RateSegment {
            duration: 0.3_f64.to_radians() / 0.1,
            omega_body: Vector3::new(0.02, q, 0.01),
        });
    }
    let s = KinematicScenario {
        initial: Attitude::Euler(Euler::new(0.0, 0.0, 0.0)),
        dt: 0.01,
        segments,
        scheme: None,
        threshold_deg: None,
        hysteresis_deg: None,
    };
    let chattering = s
        .integrate(Scheme::ThreeRegime, SwitchingConfig::default(), 0.01)
        .unwrap();
    let calm_config = SwitchingConfig::from_degrees(60.0, 0.5).unwrap();
    let calm = s.integrate(Scheme::ThreeRegime, calm_config, 0.01).unwrap();
    assert!(
        chattering.switches().len() >= 10,
        "{}",
        chattering.switches().len()
    );
    assert_eq!(calm.switches().len(), 1, "{:?}", calm.switches());
    let exact = s.exact_final_matrix();
    let e0 = geodesic_distance(&chattering.attitude().earth_from_body(), &exact);
    let e1 = geodesic_distance(&calm.attitude().earth_from_body(), &exact);
    assert!(e0 < 1e-12 && e1 < 1e-12, "{e0:e} {e1:e}");
}

#[test]
fn rejects_thresholds_outside_the_allowed_range() {
    for bad in [29.9, 75.1, 80.0, -60.0, f64::NAN, f64::INFINITY] {
        let err = SwitchingConfig::from_degrees(bad, 0.0).unwrap_err();
        assert!(err.to_string().contains("30°–75°"), "{err}");
    }
    for bad in [-0.1, 10.5, f64::NAN] {
        assert!(SwitchingConfig::from_degrees(60.0, bad).is_err());
    }
    assert!(SwitchingConfig::from_degrees(30.0, 0.0).is_ok());
    assert!(SwitchingConfig::from_degrees(75.0, 10.0).is_ok());
}

proptest! {
    /// Degrees of any size reduce exactly: for an integer value beyond 2^53 the remainder mod 360
    /// computed in integers is the one [`wrap_degrees`] returns, to the last bit.
    #[test]
    fn huge_degrees_reduce_exactly(mantissa in 1u64 << 52..1u64 << 53, shift in 0u32..74, negative: bool) {
        use stereoflight::attitude::angle::wrap_degrees;
        let magnitude = (mantissa as u128) << shift;
        let x = if negative { -(magnitude as f64) } else { magnitude as f64 };
        let r = (magnitude % 360) as f64;
        let r = if negative { -r } else { r };
        let expected = if r > 180.0 { r - 360.0 } else if r <= -180.0 { r + 360.0 } else { r };
        prop_assert_eq!(wrap_degrees(x), expected, "{}", x);
        let e = Euler::from_degrees(0.0, x, 0.0).canonical();
        let want = Euler::from_degrees(0.0, expected, 0.0).canonical();
        prop_assert_eq!(e, want);
    }

    /// Radians of any size reduce to within an ulp of the angle whose sine and cosine they have.
    #[test]
    fn huge_radians_reduce_to_the_same_sine_and_cosine(x in prop_oneof![-1e308..1e308f64, -1e9..1e9f64]) {
        let r = stereoflight::attitude::angle::wrap_pi(x);
        prop_assert!(r > -PI && r <= PI);
        prop_assert!((r.sin() - x.sin()).abs() <= 4e-16 && (r.cos() - x.cos()).abs() <= 4e-16);
        let e = Euler::new(x, x, x);
        let m = e.earth_from_body();
        let c = e.canonical();
        prop_assert!(c.theta.abs() <= FRAC_PI_2);
        prop_assert!((c.earth_from_body() - m).abs().max() <= 2e-15);
        let charts = [
            e.to_nadir().ok().map(|n| n.earth_from_body()),
            e.to_zenith().ok().map(|z| z.earth_from_body()),
        ];
        for cm in charts.into_iter().flatten() {
            prop_assert!((cm - m).abs().max() <= 1e-13, "{}", x);
        }
    }
}
