//! The inner loop shared by every figure: body-rate commands to control-surface commands by
//! dynamic inversion of the aircraft's own moment model.
//!
//! Desired angular acceleration ω̇_d = K (ω_cmd − ω); required moment from Euler's equations
//! M = I ω̇_d + ω × (I ω + h_rotor); the model's moment is affine in the three deflections,
//! M(δ) = M0 + B δ, so δ = B⁻¹ (M − M0), found by damped least squares (B loses rank when there is
//! neither airspeed nor slipstream) and clamped to the travel. The result is expressed as the same
//! normalised stick and pedal inputs a pilot gives: the autopilot has no other path to the aircraft.

use nalgebra::{Matrix3, Vector3};

use crate::aircraft::{Aircraft, ControlInputs, Surfaces};
use crate::dynamics::FlightState;

/// Rate-loop bandwidths, 1/s: how fast a rate error is removed about each axis.
pub const RATE_GAINS: Vector3<f64> = Vector3::new(10.0, 6.0, 5.0);

/// Stick, pedal and throttle inputs that make the body rates approach `omega_cmd` (rad/s).
pub fn inputs_for_rates(
    aircraft: &Aircraft,
    state: &FlightState,
    omega_cmd: &Vector3<f64>,
    throttle: f64,
) -> ControlInputs {
    let motion = crate::dynamics::Motion {
        position_ned: state.position_ned,
        velocity_body: state.velocity_body,
        omega_body: state.omega_body,
    };
    let omega = state.omega_body;
    let neutral = Surfaces {
        throttle,
        ..Surfaces::default()
    };
    let base = aircraft.wrench(&motion, &neutral);
    let inertia = aircraft.mass.inertia;
    let desired_acceleration = (omega_cmd - omega).component_mul(&RATE_GAINS);
    let required =
        inertia * desired_acceleration + omega.cross(&(inertia * omega + base.rotor_momentum_body));
    let unit = 0.1;
    let column = |surfaces: Surfaces| {
        (aircraft.wrench(&motion, &surfaces).moment_body - base.moment_body) / unit
    };
    let b = Matrix3::from_columns(&[
        column(Surfaces {
            elevator: unit,
            ..neutral
        }),
        column(Surfaces {
            aileron: unit,
            ..neutral
        }),
        column(Surfaces {
            rudder: unit,
            ..neutral
        }),
    ]);
    let deficit = required - base.moment_body;
    // Damped least squares: exact where B is well conditioned, bounded where it is not.
    let damping = 1e-6 * (b.transpose() * b).trace().max(1e-12);
    let normal = b.transpose() * b + Matrix3::identity() * damping;
    let deflection = normal
        .try_inverse()
        .map(|inv| inv * b.transpose() * deficit)
        .unwrap_or_else(Vector3::zeros);
    let surfaces = Surfaces {
        elevator: deflection.x,
        aileron: deflection.y,
        rudder: deflection.z,
        throttle,
    };
    surfaces.to_inputs(&aircraft.controls)
}
