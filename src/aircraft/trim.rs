//! Trim for steady, straight, level flight at a given airspeed: the state the figures start
//! from.
//!
//! Unknowns: α, β, δe, δa, δr, δt, with θ = α and φ = 0 (then the velocity is horizontal for any
//! β). Residuals: the six body accelerations (u̇, v̇, ẇ, ṗ, q̇, ṙ) of the full 6-DOF model.
//! Newton's method on a finite-difference Jacobian; the propeller's reaction torque makes the
//! lateral trim (aileron, rudder, sideslip) non-zero.

use nalgebra::{SMatrix, SVector, Vector3};

use super::controls::Surfaces;
use super::definition::Aircraft;
use crate::attitude::{Attitude, Euler};
use crate::dynamics::atmosphere::{G0, isa};
use crate::dynamics::{BodyState, FlightState, Motion};

type Vector6 = SVector<f64, 6>;

/// A trimmed flight condition.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Trim {
    /// m/s
    pub airspeed: f64,
    /// m
    pub altitude: f64,
    /// rad
    pub heading: f64,
    /// Angle of attack, rad.
    pub alpha: f64,
    /// Sideslip, rad (zero in level flight).
    pub beta: f64,
    /// The surfaces and throttle that hold it.
    pub surfaces: Surfaces,
    /// The whole state of that flight.
    pub state: FlightState,
}

/// Why no trim was found.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TrimError {
    /// The speed is not a positive number.
    #[error("trim speed {} m/s must be a positive number", crate::number_text::Shown(*.0))]
    BadSpeed(f64),
    /// No level flight exists at that speed (too slow, or beyond the power).
    #[error("{aircraft} cannot fly level at {} m/s: {reason}", crate::number_text::Shown(*.airspeed))]
    Infeasible {
        /// The aircraft's title.
        aircraft: String,
        /// The speed asked for, m/s.
        airspeed: f64,
        /// What the solver ran into.
        reason: String,
    },
}

fn condition(
    x: &Vector6,
    airspeed: f64,
    altitude: f64,
    heading: f64,
) -> (BodyState<Euler>, Surfaces) {
    let (alpha, beta) = (x[0], x[1]);
    let velocity_body = Vector3::new(
        airspeed * alpha.cos() * beta.cos(),
        airspeed * beta.sin(),
        airspeed * alpha.sin() * beta.cos(),
    );
    let attitude = Euler::new(heading, alpha, 0.0);
    let state = BodyState {
        position_ned: Vector3::new(0.0, 0.0, -altitude),
        velocity_body,
        attitude,
        omega_body: Vector3::zeros(),
        shadow: crate::attitude::Quaternion::from_euler(&attitude),
    };
    let surfaces = Surfaces {
        elevator: x[2],
        aileron: x[3],
        rudder: x[4],
        throttle: x[5],
    };
    (state, surfaces)
}

impl Aircraft {
    fn trim_residual(&self, x: &Vector6, airspeed: f64, altitude: f64) -> Vector6 {
        let (state, surfaces) = condition(x, airspeed, altitude, 0.0);
        let motion: Motion = state.motion();
        let wrench = self.wrench(&motion, &surfaces);
        let d = state.derivative(&self.mass, &wrench, G0, false);
        Vector6::new(
            d.velocity_body.x,
            d.velocity_body.y,
            d.velocity_body.z,
            d.omega_body.x,
            d.omega_body.y,
            d.omega_body.z,
        )
    }

    /// Trims for level flight at `airspeed` (m/s) and `altitude` (m), heading `heading` (rad).
    pub fn trim(&self, airspeed: f64, altitude: f64, heading: f64) -> Result<Trim, TrimError> {
        if !(airspeed.is_finite() && airspeed > 0.0) {
            return Err(TrimError::BadSpeed(airspeed));
        }
        let infeasible = |reason: String| TrimError::Infeasible {
            aircraft: self.name.clone(),
            airspeed,
            reason,
        };
        let rho = isa(altitude).density;
        let qs = 0.5 * rho * airspeed * airspeed * self.geometry.wing_area_m2;
        let weight = self.mass.mass * G0;
        let alpha0 = (weight / qs - self.aero.lift_0) / self.aero.lift_alpha;
        let mut x = Vector6::new(alpha0.clamp(-0.3, 0.3), 0.0, 0.0, 0.0, 0.0, 0.4);
        let mut residual = self.trim_residual(&x, airspeed, altitude);
        for _ in 0..60 {
            if residual.norm() < 1e-10 {
                break;
            }
            let mut jacobian = SMatrix::<f64, 6, 6>::zeros();
            for k in 0..6 {
                let h = 1e-6;
                let mut plus = x;
                plus[k] += h;
                let mut minus = x;
                minus[k] -= h;
                let column = (self.trim_residual(&plus, airspeed, altitude)
                    - self.trim_residual(&minus, airspeed, altitude))
                    / (2.0 * h);
                jacobian.set_column(k, &column);
            }
            let Some(step) = jacobian.lu().solve(&(-residual)) else {
                return Err(infeasible("the trim equations are singular here".into()));
            };
            let scale = (0.2 / step.amax()).min(1.0);
            x += step * scale;
            residual = self.trim_residual(&x, airspeed, altitude);
        }
        if residual.norm().is_nan() || residual.norm() >= 1e-6 {
            return Err(infeasible(format!(
                "no equilibrium found (residual {:.2e})",
                residual.norm()
            )));
        }
        let limits = &self.controls;
        let checks = [
            (
                x[0].abs() < self.aero.alpha_stall_deg.to_radians(),
                format!("needs α = {:.1}°, past the stall", x[0].to_degrees()),
            ),
            (
                x[5] >= 0.0 && x[5] <= 1.0,
                format!("needs throttle {:.2} (0–1)", x[5]),
            ),
            (
                x[2].abs() <= limits.elevator_max_deg.to_radians(),
                format!(
                    "needs elevator {:.1}° (±{}°)",
                    x[2].to_degrees(),
                    limits.elevator_max_deg
                ),
            ),
            (
                x[3].abs() <= limits.aileron_max_deg.to_radians(),
                format!("needs aileron {:.1}°", x[3].to_degrees()),
            ),
            (
                x[4].abs() <= limits.rudder_max_deg.to_radians(),
                format!("needs rudder {:.1}°", x[4].to_degrees()),
            ),
        ];
        for (ok, reason) in checks {
            if !ok {
                return Err(infeasible(reason));
            }
        }
        let (state, surfaces) = condition(&x, airspeed, altitude, heading);
        Ok(Trim {
            airspeed,
            altitude,
            heading,
            alpha: x[0],
            beta: x[1],
            surfaces,
            state: FlightState::new(
                state.position_ned,
                state.velocity_body,
                state.omega_body,
                Attitude::Euler(state.attitude),
            ),
        })
    }
}
