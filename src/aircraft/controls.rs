//! Control inputs (what the pilot or the autopilot asks for) and the control surfaces (what the
//! actuators deliver, within travel and rate limits).

use super::definition::ControlLimits;

/// Normalised commands, the one control path of manual flight and of the autopilot.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ControlInputs {
    /// −1…1, +1 = stick back (nose up).
    pub pitch: f64,
    /// −1…1, +1 = stick right (roll right).
    pub roll: f64,
    /// −1…1, +1 = right pedal (nose right).
    pub yaw: f64,
    /// 0…1
    pub throttle: f64,
}

impl ControlInputs {
    /// Clamped to the valid ranges; NaN becomes neutral (and zero throttle), never a deflection.
    pub fn clamped(&self) -> Self {
        let unit = |v: f64| if v.is_nan() { 0.0 } else { v.clamp(-1.0, 1.0) };
        Self {
            pitch: unit(self.pitch),
            roll: unit(self.roll),
            yaw: unit(self.yaw),
            throttle: if self.throttle.is_nan() {
                0.0
            } else {
                self.throttle.clamp(0.0, 1.0)
            },
        }
    }
}

/// Surface deflections (rad, Beard & McLain signs) and throttle.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Surfaces {
    /// δe, positive trailing edge down (nose down).
    pub elevator: f64,
    /// δa, positive rolls right.
    pub aileron: f64,
    /// δr, positive trailing edge left (nose left).
    pub rudder: f64,
    /// δt, 0…1.
    pub throttle: f64,
}

impl Surfaces {
    /// The deflections that `inputs` ask for, at full travel for ±1.
    pub fn commanded(inputs: &ControlInputs, limits: &ControlLimits) -> Self {
        let i = inputs.clamped();
        Self {
            elevator: -i.pitch * limits.elevator_max_deg.to_radians(),
            aileron: i.roll * limits.aileron_max_deg.to_radians(),
            rudder: -i.yaw * limits.rudder_max_deg.to_radians(),
            throttle: i.throttle,
        }
    }

    /// The normalised inputs that command these deflections.
    pub fn to_inputs(&self, limits: &ControlLimits) -> ControlInputs {
        ControlInputs {
            pitch: -self.elevator / limits.elevator_max_deg.to_radians(),
            roll: self.aileron / limits.aileron_max_deg.to_radians(),
            yaw: -self.rudder / limits.rudder_max_deg.to_radians(),
            throttle: self.throttle,
        }
        .clamped()
    }

    /// Moves toward `target` for `dt` seconds at the actuators' rate limits.
    pub fn slew_toward(&mut self, target: &Surfaces, limits: &ControlLimits, dt: f64) {
        let surface_step = limits.surface_rate_deg_s.to_radians() * dt;
        let toward =
            |current: f64, goal: f64, step: f64| current + (goal - current).clamp(-step, step);
        self.elevator = toward(self.elevator, target.elevator, surface_step);
        self.aileron = toward(self.aileron, target.aileron, surface_step);
        self.rudder = toward(self.rudder, target.rudder, surface_step);
        self.throttle = toward(
            self.throttle,
            target.throttle,
            limits.throttle_rate_per_s * dt,
        );
    }
}
