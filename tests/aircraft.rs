//! The shipped aircraft: they load, trim, and behave physically over the whole envelope.

use nalgebra::Vector3;
use stereoflight::aircraft::{Aircraft, AircraftError, Surfaces, builtin_names};
use stereoflight::dynamics::Motion;

fn motion(velocity: Vector3<f64>) -> Motion {
    Motion {
        position_ned: Vector3::new(0.0, 0.0, -1000.0),
        velocity_body: velocity,
        omega_body: Vector3::zeros(),
    }
}

#[test]
fn every_builtin_aircraft_loads_and_trims_at_its_figure_speeds() {
    for name in builtin_names() {
        let aircraft = Aircraft::builtin(name).unwrap();
        let s = aircraft.speeds;
        for speed in [
            s.trim,
            s.loop_,
            s.hammerhead,
            s.vertical_roll,
            s.immelmann,
            s.cuban_eight,
        ] {
            let trim = aircraft
                .trim(speed, 1000.0, 0.3)
                .unwrap_or_else(|e| panic!("{e}"));
            assert!(
                trim.alpha.abs() < 0.2,
                "{name} at {speed}: α {}",
                trim.alpha
            );
            assert!((0.0..=1.0).contains(&trim.surfaces.throttle));
            let v = trim.state.velocity_ned();
            assert!(v.z.abs() < 1e-9, "{name}: trimmed flight is level, {v:?}");
            assert!((v.norm() - speed).abs() < 1e-9);
            assert!((v.y.atan2(v.x) - 0.3).abs() < 0.01, "{name}: heading");
        }
    }
}

#[test]
fn the_aerobatic_monoplane_has_the_power_of_its_class() {
    let extra = Aircraft::builtin("extra300").unwrap();
    let weight = extra.mass.mass * 9.80665;
    let static_ratio = extra.thrust(1.0, 0.0) / weight;
    assert!(
        static_ratio >= 0.5,
        "static thrust-to-weight {static_ratio}"
    );
    // Thrust falls with airspeed.
    assert!(extra.thrust(1.0, 80.0) < 0.5 * extra.thrust(1.0, 0.0));
    assert!(
        extra.trim(110.0, 1000.0, 0.0).is_err(),
        "faster than its top speed"
    );
    let err = extra.trim(25.0, 1000.0, 0.0).unwrap_err().to_string();
    assert!(err.contains("stall"), "{err}");
}

#[test]
fn aerodynamics_are_continuous_and_bounded_over_the_whole_sphere() {
    for name in builtin_names() {
        let aircraft = Aircraft::builtin(name).unwrap();
        let surfaces = Surfaces {
            throttle: 0.5,
            ..Surfaces::default()
        };
        let mut previous: Option<Vector3<f64>> = None;
        // Sweep α through ±180° at 30 m/s: forces change smoothly, with no jump at ±180°.
        for k in 0..=3600 {
            let alpha = (-180.0 + k as f64 * 0.1).to_radians();
            let v = Vector3::new(alpha.cos(), 0.0, alpha.sin()) * 30.0;
            let w = aircraft.wrench(&motion(v), &surfaces);
            assert!(
                w.force_body
                    .iter()
                    .chain(w.moment_body.iter())
                    .all(|x| x.is_finite())
            );
            if let Some(p) = previous {
                let jump = (w.force_body - p).norm();
                // Per 0.1° of α, less than 5% of q̄S: steep at the stall (the published M = 50
                // drops the Aerosonde's C_L by ~1.3 within ~5°), never a jump.
                let qs = 0.5 * 1.112 * 900.0 * aircraft.geometry.wing_area_m2;
                assert!(
                    jump < 0.05 * qs,
                    "{name}: force jumps {jump} N at α = {}°",
                    alpha.to_degrees()
                );
            }
            previous = Some(w.force_body);
        }
        // Sideslip to ±90°.
        for k in -90..=90 {
            let beta = (k as f64).to_radians();
            let v = Vector3::new(beta.cos(), beta.sin(), 0.0) * 30.0;
            let w = aircraft.wrench(&motion(v), &surfaces);
            assert!(
                w.force_body
                    .iter()
                    .chain(w.moment_body.iter())
                    .all(|x| x.is_finite())
            );
        }
        // At rest nothing is singular either.
        let w = aircraft.wrench(&motion(Vector3::zeros()), &surfaces);
        assert!(w.force_body.iter().all(|x| x.is_finite()));
    }
}

#[test]
fn the_rudder_yaws_the_aircraft_at_zero_airspeed_in_the_slipstream() {
    let extra = Aircraft::builtin("extra300").unwrap();
    let pedal = |throttle: f64| {
        let s = Surfaces {
            rudder: -0.4,
            throttle,
            ..Surfaces::default()
        };
        extra.wrench(&motion(Vector3::zeros()), &s).moment_body.z
    };
    // Right pedal (δr < 0) yaws right, from the propwash alone; with the engine idle, nothing.
    assert!(
        pedal(1.0) > 1000.0,
        "yaw moment at full power and 0 m/s: {}",
        pedal(1.0)
    );
    assert!(pedal(0.0).abs() < 1e-9);
}

#[test]
fn a_tailslide_flips_the_nose_down() {
    // Sliding backwards (α near 180°), the static pitching moment pushes α away from 180°,
    // toward the normal attitude: the nose falls through.
    let extra = Aircraft::builtin("extra300").unwrap();
    let idle = Surfaces::default();
    let just_below = (170f64).to_radians();
    let v = Vector3::new(just_below.cos(), 0.0, just_below.sin()) * 15.0;
    let m = extra.wrench(&motion(v), &idle).moment_body.y;
    assert!(m < 0.0, "pitching moment at α = 170°: {m}");
}

#[test]
fn bad_aircraft_definitions_are_named() {
    let err = Aircraft::builtin("cessna").unwrap_err();
    assert!(
        matches!(&err, AircraftError::Unknown(u) if u.value == "cessna"),
        "{err:?}"
    );
    assert!(err.to_string().contains("extra300") && err.to_string().contains("aerosonde"));
    let text = include_str!("../assets/aircraft/extra300.toml");
    let broken = text.replace("mass_kg = 870.0", "mass_kg = -870.0");
    let err = Aircraft::from_toml(&broken, "broken.toml")
        .unwrap_err()
        .to_string();
    assert!(err.contains("broken.toml") && err.contains("mass"), "{err}");
    let typo = text.replace("span_m = 8.0", "spam_m = 8.0");
    let err = Aircraft::from_toml(&typo, "typo.toml")
        .unwrap_err()
        .to_string();
    assert!(err.contains("spam_m"), "{err}");
    assert!(!err.contains('\n'));
    let err = Aircraft::load("missing.toml").unwrap_err().to_string();
    assert!(err.contains("missing.toml"), "{err}");
}

/// The built-in aircraft are embedded as JSON that build.rs converts from `assets/aircraft/`;
/// each must be exactly what its TOML file says.
#[test]
fn each_builtin_aircraft_is_its_asset_file() {
    for name in builtin_names() {
        let path = format!("{}/assets/aircraft/{name}.toml", env!("CARGO_MANIFEST_DIR"));
        let text = std::fs::read_to_string(&path).unwrap();
        let from_file = Aircraft::from_toml(&text, &path).unwrap();
        assert_eq!(Aircraft::builtin(name).unwrap(), from_file, "{name}");
    }
}
