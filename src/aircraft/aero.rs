//! Forces and moments on the aircraft over the whole envelope: aerodynamics valid to ±180° of α
//! and ±90° of β, the propeller (thrust falling with airspeed, reaction torque, gyroscopic
//! momentum) and its slipstream over the tail.
//!
//! Lift and drag blend the linear model into flat-plate behaviour with Beard & McLain's sigmoid
//! σ(α) (ch. 4, eqs. 4.9–4.10): C_L = (1 − σ)(C_L0 + C_Lα α) + σ·C_N90·sin α cos α,
//! C_D = (1 − σ)(C_D0 + K C_L,lin²) + σ(C_D0 + C_N90 sin²α) + C_Dβ sin²β. Static moments use
//! sin α and sin β so they stay bounded and periodic (a tailslide at α = 180° flips nose-down).
//! Elevator and rudder act with the tail's dynamic pressure, q_t = ½ρ(u|u| + 2T/(ρA)): the
//! far-wake slipstream of momentum theory (McCormick eq. 6.15), so the rudder still yaws the
//! aircraft at zero airspeed, and a reversed flow reverses the surfaces. Damping uses the local
//! speed: the slipstream at the tail for pitch and yaw, and √(V² + (bp/4)²) for roll, so it
//! stays finite at zero airspeed (the device of the hobby Extra model, docs/spec/aircraft.md §2b).

use std::f64::consts::PI;

use nalgebra::Vector3;

use super::controls::Surfaces;
use super::definition::Aircraft;
use crate::dynamics::atmosphere::isa_density;
use crate::dynamics::{Motion, Wrench};

/// Air data at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct AirData {
    /// m/s
    pub airspeed: f64,
    /// rad, atan2(w, u) ∈ (−π, π]
    pub alpha: f64,
    /// rad, asin(v/V) ∈ [−π/2, π/2]
    pub beta: f64,
    /// Pa
    pub dynamic_pressure: f64,
    /// kg/m³
    pub density: f64,
    /// Propeller thrust, N.
    pub thrust: f64,
    /// Dynamic pressure at the tail, slipstream included (negative in reversed flow), Pa.
    pub tail_pressure: f64,
}

/// α, β and airspeed of a body velocity (no wind).
pub fn air_angles(velocity_body: &Vector3<f64>) -> (f64, f64, f64) {
    let airspeed = velocity_body.norm();
    let alpha = velocity_body.z.atan2(velocity_body.x);
    let beta = if airspeed > 1e-9 {
        (velocity_body.y / airspeed).clamp(-1.0, 1.0).asin()
    } else {
        0.0
    };
    (airspeed, alpha, beta)
}

/// Beard & McLain's stall blending function σ(α) (eq. 4.10): 0 in the linear region, 1 beyond
/// ±α0, with transition sharpness M. With k = e^{Mα0} and x = e^{Mα} its two exponentials are k/x
/// and k·x: one exp.
pub fn stall_blend(alpha: f64, alpha0: f64, sharpness: f64) -> f64 {
    let k = (sharpness * alpha0).exp();
    let x = (sharpness * alpha).exp();
    let (a, b) = (k / x, k * x);
    let blend = (1.0 + a + b) / ((1.0 + a) * (1.0 + b));
    if blend.is_finite() { blend } else { 1.0 }
}

impl Aircraft {
    /// Propeller angular speed, rad/s (a constant-speed propeller).
    pub fn prop_omega(&self) -> f64 {
        self.propulsion.prop_rpm * 2.0 * PI / 60.0
    }

    /// Thrust at throttle δt and axial speed u: T = δt·ηP/√(u₊² + V0²), V0 = ηP/T_static, so
    /// T(0) = T_static·δt and T → δt·ηP/u when fast.
    pub fn thrust(&self, throttle: f64, axial_speed: f64) -> f64 {
        let p = &self.propulsion;
        let useful_power = p.efficiency * p.max_power_w;
        let v0 = useful_power / p.static_thrust_n;
        let u = axial_speed.max(0.0);
        throttle * useful_power / (u * u + v0 * v0).sqrt()
    }

    /// Lift and drag coefficients at α, β (the full-range blend).
    pub fn lift_drag(&self, alpha: f64, beta: f64) -> (f64, f64) {
        self.lift_drag_with(alpha, alpha.sin_cos(), beta.sin())
    }

    /// [`Aircraft::lift_drag`] with sin α, cos α and sin β already known.
    #[inline]
    fn lift_drag_with(&self, alpha: f64, (s, co): (f64, f64), sin_beta: f64) -> (f64, f64) {
        let c = &self.aero;
        let blend = stall_blend(alpha, c.alpha_stall_deg.to_radians(), c.stall_sharpness);
        let linear = c.lift_0 + c.lift_alpha * alpha;
        let linear_part = if blend < 1.0 { 1.0 - blend } else { 0.0 };
        let lift = linear_part * linear + blend * c.flat_plate_normal * s * co;
        let drag = linear_part * (c.drag_0 + c.drag_induced * linear * linear)
            + blend * (c.drag_0 + c.flat_plate_normal * s * s)
            + c.side_drag * sin_beta * sin_beta;
        (lift, drag)
    }

    /// Air data at a state and throttle.
    pub fn air_data(&self, motion: &Motion, throttle: f64) -> AirData {
        let mut air = self.flow(motion, throttle);
        air.beta = air_angles(&motion.velocity_body).2;
        air
    }

    /// Air data without β (the force model needs only sin β, which is v/V).
    #[inline]
    fn flow(&self, motion: &Motion, throttle: f64) -> AirData {
        let density = isa_density(-motion.position_ned.z);
        let v = &motion.velocity_body;
        let airspeed = v.norm();
        let thrust = self.thrust(throttle, v.x);
        let disc = PI * 0.25 * self.propulsion.prop_diameter_m.powi(2);
        let tail_pressure = 0.5 * density * (v.x * v.x.abs() + 2.0 * thrust / (density * disc));
        AirData {
            airspeed,
            alpha: v.z.atan2(v.x),
            beta: 0.0,
            dynamic_pressure: 0.5 * density * airspeed * airspeed,
            density,
            thrust,
            tail_pressure,
        }
    }

    /// Forces and moments at `motion` with the surfaces at `surfaces` (gravity excluded).
    pub fn wrench(&self, motion: &Motion, surfaces: &Surfaces) -> Wrench {
        let air = self.flow(motion, surfaces.throttle);
        let c = &self.aero;
        let g = &self.geometry;
        let (area, span, chord) = (g.wing_area_m2, g.span_m, g.chord_m);
        let (p, q, r) = (
            motion.omega_body.x,
            motion.omega_body.y,
            motion.omega_body.z,
        );
        let v = &motion.velocity_body;
        // sin and cos of α and β from the velocity itself (no trigonometric calls).
        let symmetric_speed = (v.x * v.x + v.z * v.z).sqrt();
        let (sa, ca) = if symmetric_speed > 0.0 {
            (v.z / symmetric_speed, v.x / symmetric_speed)
        } else {
            (0.0, 1.0)
        };
        let (sb, cb) = if air.airspeed > 1e-9 {
            (v.y / air.airspeed, symmetric_speed / air.airspeed)
        } else {
            (0.0, 1.0)
        };
        let qs = air.dynamic_pressure * area;
        let qts = air.tail_pressure * area;

        let (cl, cd) = self.lift_drag_with(air.alpha, (sa, ca), sb);
        let cy = c.side_beta * sb * cb;
        let (lift, drag, side) = (qs * cl, qs * cd, qs * cy);
        let wind_x = Vector3::new(ca * cb, sb, sa * cb);
        let wind_y = Vector3::new(-ca * sb, cb, -sa * sb);
        let lift_dir = Vector3::new(sa, 0.0, -ca);
        let mut force = wind_x * (-drag) + wind_y * side + lift_dir * lift;
        force.x += air.thrust;
        force.y += qts * c.side_rudder * surfaces.rudder;
        force.z -= qts * c.lift_elevator * surfaces.elevator;

        // Local speeds for damping: the slipstream at the tail, the wingtip's own speed in roll.
        let tail_speed =
            (2.0 * air.tail_pressure.abs() / air.density + v.y * v.y + v.z * v.z).sqrt();
        let roll_speed = (air.airspeed * air.airspeed + (0.25 * span * p).powi(2)).sqrt();
        let damping = 0.25 * air.density * area;
        let prop = &self.propulsion;
        let reaction_torque =
            -prop.prop_spin * surfaces.throttle * prop.max_power_w / self.prop_omega();

        let roll = qs * span * (c.roll_beta * sb + c.roll_aileron * surfaces.aileron * ca)
            + qts * span * c.roll_rudder * surfaces.rudder
            + damping * span * span * (c.roll_p * roll_speed * p + c.roll_r * air.airspeed * r)
            + reaction_torque;
        let pitch = qs * chord * (c.pitch_0 + c.pitch_alpha * sa)
            + qts * chord * c.pitch_elevator * surfaces.elevator
            + damping * chord * chord * c.pitch_q * tail_speed * q;
        let yaw = qs * span * (c.yaw_beta * sb + c.yaw_aileron * surfaces.aileron)
            + qts * span * c.yaw_rudder * surfaces.rudder
            + damping * span * span * (c.yaw_p * air.airspeed * p + c.yaw_r * tail_speed * r);

        Wrench {
            force_body: force,
            moment_body: Vector3::new(roll, pitch, yaw),
            rotor_momentum_body: Vector3::new(
                prop.prop_spin * prop.prop_inertia_kgm2 * self.prop_omega(),
                0.0,
                0.0,
            ),
        }
    }
}
