//! Attitude-only integration at given body rates: the kinematics of the paper on its own, as the
//! `integrate` command and the accuracy studies use it.

use nalgebra::Vector3;

use super::chart::{Attitude, ChartCoordinates};
use super::switching::{ChartSwitch, ChartSwitching, Scheme, SwitchingConfig, rk4_chart_step_from};

/// Steps a carried trigonometry may serve before it is computed afresh with `sin_cos`.
///
/// Each step's end gets its sines and cosines from its start's by angle addition, within a few
/// ulps; carried on, those few ulps would add up step after step, so every eighth step starts
/// from `sin_cos` again. The error stays below about 2e-15 relative in the rates, which moves
/// the attitude by some 1e-17 rad a step, far below RK4's own error; and the `sin_cos` calls
/// the charts made at every step (a fifth of the three-regime step's time) are cut eightfold.
const CARRY_STEPS: u8 = 16;

/// One chart's RK4 step from its carried trigonometry, or from `sin_cos` (restarting the count
/// `carried_for`) when none may be used.
#[inline(always)]
fn chart_step<C: ChartCoordinates>(
    state: &C,
    carried: Option<C::RateTrig>,
    omega_body: &Vector3<f64>,
    dt: f64,
    carried_for: &mut u8,
) -> (C, C::RateTrig) {
    let trig = carried.unwrap_or_else(|| {
        *carried_for = 0;
        state.rate_trig()
    });
    rk4_chart_step_from(state, omega_body, dt, &trig)
}

/// The sines and cosines of the state's angles, as the chart's rate needs them.
#[derive(Debug, Clone, Copy)]
enum CarriedTrig {
    None,
    Euler(<super::Euler as ChartCoordinates>::RateTrig),
    Nadir(<super::Nadir as ChartCoordinates>::RateTrig),
    Zenith(<super::Zenith as ChartCoordinates>::RateTrig),
}

/// Integrates `dR/dt = R [ω]×` in the active chart of a [`Scheme`], switching as it goes.
#[derive(Debug, Clone)]
pub struct AttitudeIntegrator {
    attitude: Attitude,
    switching: ChartSwitching,
    t: f64,
    steps: u64,
    /// The state's trigonometry from the last step, and how many steps it has been carried.
    carried: CarriedTrig,
    carried_for: u8,
}

impl AttitudeIntegrator {
    /// Starts at `initial` (in any representation), converted into the scheme's starting chart.
    pub fn new(initial: &Attitude, scheme: Scheme, config: SwitchingConfig) -> Self {
        let switching = ChartSwitching::new(scheme, config);
        Self {
            attitude: switching.initial(initial),
            switching,
            t: 0.0,
            steps: 0,
            carried: CarriedTrig::None,
            carried_for: 0,
        }
    }

    /// One RK4 step of `dt` seconds at constant body rates `omega_body` (rad/s), then the regime
    /// check. Allocation-free except when a switch is logged. The chart's sines and cosines are
    /// carried from step to step, and computed afresh every 16th step (`CARRY_STEPS`).
    #[inline]
    pub fn step(&mut self, omega_body: &Vector3<f64>, dt: f64) {
        let usable = if self.carried_for >= CARRY_STEPS {
            CarriedTrig::None
        } else {
            self.carried
        };
        let carried_for = &mut self.carried_for;
        let (next, carried) = match &self.attitude {
            Attitude::Euler(e) => {
                let trig = match usable {
                    CarriedTrig::Euler(trig) => Some(trig),
                    _ => None,
                };
                let (next, trig) = chart_step(e, trig, omega_body, dt, carried_for);
                (Attitude::Euler(next), CarriedTrig::Euler(trig))
            }
            Attitude::Nadir(n) => {
                let trig = match usable {
                    CarriedTrig::Nadir(trig) => Some(trig),
                    _ => None,
                };
                let (next, trig) = chart_step(n, trig, omega_body, dt, carried_for);
                (Attitude::Nadir(next), CarriedTrig::Nadir(trig))
            }
            Attitude::Zenith(z) => {
                let trig = match usable {
                    CarriedTrig::Zenith(trig) => Some(trig),
                    _ => None,
                };
                let (next, trig) = chart_step(z, trig, omega_body, dt, carried_for);
                (Attitude::Zenith(next), CarriedTrig::Zenith(trig))
            }
            Attitude::Quaternion(q) => {
                // Nothing to carry.
                *carried_for = 0;
                let (next, ()) = rk4_chart_step_from(q, omega_body, dt, &());
                (Attitude::Quaternion(next), CarriedTrig::None)
            }
        };
        self.t += dt;
        self.steps += 1;
        let chart = next.chart();
        self.attitude = self.switching.settle(next, self.t);
        // Wrapping an angle by 2π keeps its sine and cosine; a switch of chart does not.
        if self.attitude.chart() == chart {
            self.carried = carried;
            self.carried_for = self.carried_for.saturating_add(1);
        } else {
            self.carried = CarriedTrig::None;
        }
    }

    /// The attitude now, in the chart the scheme holds it in.
    pub fn attitude(&self) -> &Attitude {
        &self.attitude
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
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The count of carried steps stays within its bound in every scheme, the quaternion
    /// scheme (which carries nothing) included: past 255 a debug build panics.
    #[test]
    fn the_carried_step_count_stays_bounded() {
        let start = Attitude::Euler(Euler::from_degrees(10.0, 20.0, 30.0));
        for scheme in Scheme::ALL {
            let mut run = AttitudeIntegrator::new(&start, scheme, SwitchingConfig::default());
            for _ in 0..1000 {
                run.step(&Vector3::new(0.1, 0.2, 0.3), 0.001);
                assert!(
                    run.carried_for <= CARRY_STEPS,
                    "{scheme}: {}",
                    run.carried_for
                );
            }
        }
    }
    use crate::attitude::switching::rk4_chart_step;
    use crate::attitude::{ChartCoordinates, Euler, exact::geodesic_distance};

    /// The carried sines and cosines change the result by rounding only: 200 000 steps (2 000 s
    /// of a tumble in the Euler chart, and of a loop through both vertical charts) agree with
    /// steps that call `sin_cos` at every stage to 1e-12 rad.
    #[test]
    fn carried_trigonometry_costs_no_accuracy() {
        let dt = 0.01;
        for (scheme, omega) in [
            (Scheme::EulerOnly, Vector3::new(0.3, 0.2, -0.25)),
            (Scheme::ThreeRegime, Vector3::new(0.05, 2.0, 0.01)),
        ] {
            let start = Attitude::Euler(Euler::new(0.1, 0.2, 0.05));
            let mut carried = AttitudeIntegrator::new(&start, scheme, SwitchingConfig::default());
            let mut plain = ChartSwitching::new(scheme, SwitchingConfig::default());
            let mut attitude = plain.initial(&start);
            for i in 1..=200_000 {
                carried.step(&omega, dt);
                let stepped = match &attitude {
                    Attitude::Euler(e) => Attitude::Euler(exact_stages(e, &omega, dt)),
                    Attitude::Nadir(n) => Attitude::Nadir(exact_stages(n, &omega, dt)),
                    Attitude::Zenith(z) => Attitude::Zenith(exact_stages(z, &omega, dt)),
                    Attitude::Quaternion(q) => Attitude::Quaternion(rk4_chart_step(q, &omega, dt)),
                };
                attitude = plain.settle(stepped, i as f64 * dt);
            }
            let error = geodesic_distance(
                &carried.attitude().earth_from_body(),
                &attitude.earth_from_body(),
            );
            assert!(error < 1e-12, "{scheme}: {error:e} rad apart");
            assert!(carried.switches().len() == plain.log().len());
        }
    }

    /// RK4 with `sin_cos` at every stage: the reference the carried version is held to.
    fn exact_stages<C: ChartCoordinates>(state: &C, omega: &Vector3<f64>, dt: f64) -> C {
        crate::attitude::rk4_step(state, dt, |s| s.rate_with_trig(omega, &s.rate_trig()))
    }
}
