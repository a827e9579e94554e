//! The rigid-body dynamics on its own: a torque-free tumbling body keeps its inertial angular
//! momentum and its kinetic energy.

use nalgebra::{Matrix3, Vector3};
use stereoflight::attitude::{Attitude, Chart, Euler, Scheme, SwitchingConfig};
use stereoflight::dynamics::{FlightState, MassProperties, RigidBodyIntegrator, Wrench};

/// slug·ft² → kg·m² (1 slug = 14.593 902 94 kg, 1 ft = 0.3048 m).
const SLUG_FT2: f64 = 14.593_902_94 * 0.3048 * 0.3048;

/// NASA's six-degree-of-freedom check case "tumbling brick" (NASA/TM-2015-218675, Atmospheric
/// and Space Flight Vehicle Coordinate Systems check-cases, case 2): a brick with
/// I = 0.00189 / 0.00621 / 0.00719 slug·ft² and initial body rates 10 / 20 / 30 °/s, no
/// aerodynamics. Its rotation about the intermediate axis flips it through every attitude.
fn brick(scheme: Scheme, dt: f64, theta0_deg: f64) -> (f64, f64, usize, bool) {
    let body = MassProperties::symmetric(
        0.155_404_754 * 14.593_902_94,
        0.001_894_220 * SLUG_FT2,
        0.006_211_019 * SLUG_FT2,
        0.007_194_665 * SLUG_FT2,
        0.0,
    )
    .unwrap();
    let omega0 = Vector3::new(10.0, 20.0, 30.0).map(f64::to_radians);
    let initial = FlightState::new(
        Vector3::new(0.0, 0.0, -9144.0),
        Vector3::zeros(),
        omega0,
        Attitude::Euler(Euler::from_degrees(0.0, theta0_deg, 0.0)),
    );
    let mut sim = RigidBodyIntegrator::new(initial, scheme, SwitchingConfig::default());
    let momentum = |s: &FlightState| s.attitude.earth_from_body() * (body.inertia * s.omega_body);
    let energy = |s: &FlightState| 0.5 * s.omega_body.dot(&(body.inertia * s.omega_body));
    let (h0, e0) = (momentum(sim.state()), energy(sim.state()));
    let steps = (60.0 / dt).round() as usize;
    let mut max_shadow = 0.0_f64;
    let mut visited_vertical = false;
    for _ in 0..steps {
        sim.step(&body, dt, |_| Wrench::default());
        max_shadow = max_shadow.max(sim.state().shadow_error());
        visited_vertical |= sim.state().attitude.chart() != Chart::Euler;
    }
    let s = sim.state();
    let dh = (momentum(s) - h0).norm() / h0.norm();
    let de = (energy(s) - e0).abs() / e0;
    assert!(
        max_shadow < 1e-8,
        "{scheme}: shadow quaternion drifted {max_shadow:e}"
    );
    (dh, de, sim.switches().len(), visited_vertical)
}

#[test]
fn tumbling_brick_keeps_momentum_and_energy() {
    for scheme in [Scheme::ThreeRegime, Scheme::Quaternion, Scheme::TwoRegime] {
        // From level (the check case), and from 80° nose-up so that the tumble runs through
        // the zenith chart and switches.
        for (theta0, dt) in [(0.0, 1.0 / 240.0), (0.0, 0.01), (80.0, 1.0 / 240.0)] {
            let (dh, de, switches, left_euler) = brick(scheme, dt, theta0);
            assert!(
                dh < 1e-8,
                "{scheme} dt={dt}: angular momentum off by {dh:e}"
            );
            assert!(de < 1e-8, "{scheme} dt={dt}: kinetic energy off by {de:e}");
            if scheme == Scheme::ThreeRegime && theta0 > 60.0 {
                assert!(
                    switches > 0 && left_euler,
                    "the tumble from 80° should switch charts"
                );
            }
        }
    }
}

#[test]
fn free_fall_follows_gravity_in_every_chart() {
    // Gravity enters through the chart's own a3j: a body falling from a nose-up, a nose-down and
    // a level attitude, with no rotation, falls at g in NED whatever the chart.
    let body = MassProperties::symmetric(2.0, 0.1, 0.2, 0.25, 0.01).unwrap();
    for theta_deg in [89.0, -89.0, 0.0, 70.0, -70.0] {
        let initial = FlightState::new(
            Vector3::zeros(),
            Vector3::zeros(),
            Vector3::zeros(),
            Attitude::Euler(Euler::from_degrees(30.0, theta_deg, 40.0)),
        );
        let mut sim =
            RigidBodyIntegrator::new(initial, Scheme::ThreeRegime, SwitchingConfig::default());
        for _ in 0..240 {
            sim.step(&body, 1.0 / 240.0, |_| Wrench::default());
        }
        let g = sim.gravity;
        let s = sim.state();
        let expected = Vector3::new(0.0, 0.0, 0.5 * g);
        assert!(
            (s.position_ned - expected).norm() < 1e-10,
            "θ={theta_deg}: {:?}",
            s.position_ned
        );
        assert!((s.velocity_ned() - Vector3::new(0.0, 0.0, g)).norm() < 1e-10);
    }
}

#[test]
fn products_of_inertia_couple_roll_and_yaw() {
    // With Ixz ≠ 0 a pure roll moment also accelerates yaw: ṙ = Ixz·L / (Ixx·Izz − Ixz²).
    let (ixx, izz, ixz) = (1015.0, 2144.0, 50.0);
    let body = MassProperties::symmetric(870.0, ixx, 1362.0, izz, ixz).unwrap();
    let initial = FlightState::new(
        Vector3::zeros(),
        Vector3::new(60.0, 0.0, 0.0),
        Vector3::zeros(),
        Attitude::Euler(Euler::new(0.0, 0.0, 0.0)),
    );
    let mut sim =
        RigidBodyIntegrator::new(initial, Scheme::ThreeRegime, SwitchingConfig::default());
    sim.gravity = 0.0;
    let roll_moment = 1000.0;
    let dt = 1e-4;
    sim.step(&body, dt, |_| Wrench {
        moment_body: Vector3::new(roll_moment, 0.0, 0.0),
        ..Wrench::default()
    });
    let det = ixx * izz - ixz * ixz;
    let expected = Vector3::new(izz * roll_moment / det, 0.0, ixz * roll_moment / det) * dt;
    assert!((sim.state().omega_body - expected).norm() < 1e-9 * expected.norm());
    // Physical inertia only.
    assert!(MassProperties::symmetric(1.0, 1.0, 1.0, 3.0, 0.0).is_err());
    assert!(MassProperties::symmetric(-1.0, 1.0, 1.0, 1.0, 0.0).is_err());
    assert!(
        MassProperties::new(
            1.0,
            Matrix3::new(1.0, 0.5, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0)
        )
        .is_err()
    );
}
