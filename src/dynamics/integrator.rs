//! One fixed-step RK4 over the whole rigid-body state, with chart switching after the step
//! exactly as in the attitude core (docs/spec/formulas.md §5).

use nalgebra::Vector3;

use super::rigid_body::{BodyState, MassProperties, Motion, Wrench};
use crate::attitude::{
    Attitude, ChartCoordinates, ChartSwitch, ChartSwitching, Quaternion, Scheme, SwitchingConfig,
    exact::geodesic_distance, rk4_step,
};

/// The rigid-body state with the attitude in whichever chart is active.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlightState {
    /// m, NED (altitude = −z).
    pub position_ned: Vector3<f64>,
    /// m/s, body axes (u, v, w).
    pub velocity_body: Vector3<f64>,
    /// rad/s, body axes (p, q, r).
    pub omega_body: Vector3<f64>,
    /// The attitude, in the chart the scheme holds it in.
    pub attitude: Attitude,
    /// The same rotation integrated as a quaternion from the same stage body rates.
    pub shadow: Quaternion,
}

impl FlightState {
    /// A state whose shadow quaternion starts equal to its attitude.
    pub fn new(
        position_ned: Vector3<f64>,
        velocity_body: Vector3<f64>,
        omega_body: Vector3<f64>,
        attitude: Attitude,
    ) -> Self {
        Self {
            position_ned,
            velocity_body,
            omega_body,
            attitude,
            shadow: attitude.to_quaternion(),
        }
    }

    /// Altitude, m (−z in NED).
    pub fn altitude(&self) -> f64 {
        -self.position_ned.z
    }

    /// Velocity in NED, m/s.
    pub fn velocity_ned(&self) -> Vector3<f64> {
        self.attitude.earth_from_body() * self.velocity_body
    }

    /// Geodesic distance (rad) between the chart attitude and its shadow quaternion.
    pub fn shadow_error(&self) -> f64 {
        geodesic_distance(
            &self.attitude.earth_from_body(),
            &self.shadow.earth_from_body(),
        )
    }

    /// The first quantity of the state (in this order: attitude, angular velocity, velocity,
    /// position) that is not finite, or `None` when all are.
    pub fn first_non_finite(&self) -> Option<&'static str> {
        let finite = |v: &Vector3<f64>| v.iter().all(|x| x.is_finite());
        if !self.attitude.is_finite() {
            Some("attitude")
        } else if !finite(&self.omega_body) {
            Some("angular velocity")
        } else if !finite(&self.velocity_body) {
            Some("velocity")
        } else if !finite(&self.position_ned) {
            Some("position")
        } else {
            None
        }
    }

    /// Whether every number of the state is finite (plain Euler angles can leave them).
    pub fn is_finite(&self) -> bool {
        self.position_ned.iter().all(|v| v.is_finite())
            && self.velocity_body.iter().all(|v| v.is_finite())
            && self.omega_body.iter().all(|v| v.is_finite())
            && self.attitude.is_finite()
    }

    fn with_chart<A: ChartCoordinates>(&self, attitude: A) -> BodyState<A> {
        BodyState {
            position_ned: self.position_ned,
            velocity_body: self.velocity_body,
            attitude,
            omega_body: self.omega_body,
            shadow: self.shadow,
        }
    }
}

/// Integrates a rigid body under a force model, switching charts as the scheme says.
#[derive(Debug, Clone)]
pub struct RigidBodyIntegrator {
    state: FlightState,
    switching: ChartSwitching,
    t: f64,
    steps: u64,
    /// m/s²
    pub gravity: f64,
    /// Integrate the shadow quaternion too (costs one quaternion rate per stage).
    pub with_shadow: bool,
}

impl RigidBodyIntegrator {
    /// An integrator from `initial`, whose attitude it converts into the chart `scheme` holds it in.
    pub fn new(initial: FlightState, scheme: Scheme, config: SwitchingConfig) -> Self {
        let switching = ChartSwitching::new(scheme, config);
        let attitude = switching.initial(&initial.attitude);
        Self {
            state: FlightState {
                attitude,
                ..initial
            },
            switching,
            t: 0.0,
            steps: 0,
            gravity: crate::dynamics::atmosphere::G0,
            with_shadow: true,
        }
    }

    /// The state now.
    pub fn state(&self) -> &FlightState {
        &self.state
    }

    /// Time integrated so far, s.
    pub fn t(&self) -> f64 {
        self.t
    }

    /// Steps taken so far.
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// The chart switches so far, in order (in a very long run the first and the latest ones).
    pub fn switches(&self) -> &[ChartSwitch] {
        self.switching.log()
    }

    /// The bounded switch log, with the count of switches it let go.
    pub fn switch_log(&self) -> &crate::attitude::SwitchLog {
        self.switching.switch_log()
    }

    /// The scheme it integrates with.
    pub fn scheme(&self) -> Scheme {
        self.switching.scheme()
    }

    /// One RK4 step of `dt` over the whole state; `wrench` is evaluated at each of the four
    /// stages. Then the angles are wrapped, the shadow renormalised and the regime checked.
    pub fn step(
        &mut self,
        body: &MassProperties,
        dt: f64,
        mut wrench: impl FnMut(&Motion) -> Wrench,
    ) {
        let s = self.state;
        let (g, shadow) = (self.gravity, self.with_shadow);
        let mut next = match s.attitude {
            Attitude::Euler(a) => {
                let n = Self::advance(&s.with_chart(a), body, dt, g, shadow, &mut wrench);
                unpack(n, Attitude::Euler(n.attitude))
            }
            Attitude::Nadir(a) => {
                let n = Self::advance(&s.with_chart(a), body, dt, g, shadow, &mut wrench);
                unpack(n, Attitude::Nadir(n.attitude))
            }
            Attitude::Zenith(a) => {
                let n = Self::advance(&s.with_chart(a), body, dt, g, shadow, &mut wrench);
                unpack(n, Attitude::Zenith(n.attitude))
            }
            Attitude::Quaternion(a) => {
                let n = Self::advance(&s.with_chart(a), body, dt, g, shadow, &mut wrench);
                unpack(n, Attitude::Quaternion(n.attitude))
            }
        };
        self.t += dt;
        self.steps += 1;
        next.attitude = self.switching.settle(next.attitude, self.t);
        if self.with_shadow {
            next.shadow = next.shadow.normalized();
        }
        self.state = next;
    }

    #[inline]
    fn advance<A: ChartCoordinates>(
        y: &BodyState<A>,
        body: &MassProperties,
        dt: f64,
        g: f64,
        with_shadow: bool,
        wrench: &mut impl FnMut(&Motion) -> Wrench,
    ) -> BodyState<A> {
        // The chart's sines and cosines once a step; the stages get theirs by angle addition.
        let base_trig = y.attitude.trig();
        rk4_step(y, dt, |x| {
            let w = wrench(&x.motion());
            let trig = x.attitude.trig_near(&y.attitude, &base_trig);
            x.derivative_with(body, &w, g, with_shadow, &trig)
        })
    }

    /// Replaces the state (teach mode, reset), converting its attitude into the scheme's
    /// starting chart and restarting the shadow from it.
    pub fn reset(&mut self, state: FlightState, t: f64) {
        let attitude = self.switching.initial(&state.attitude);
        self.state = FlightState {
            attitude,
            shadow: attitude.to_quaternion(),
            ..state
        };
        self.t = t;
        self.steps = 0;
        self.switching.clear_log();
    }
}

fn unpack<A>(n: BodyState<A>, attitude: Attitude) -> FlightState {
    FlightState {
        position_ned: n.position_ned,
        velocity_body: n.velocity_body,
        omega_body: n.omega_body,
        attitude,
        shadow: n.shadow,
    }
}
